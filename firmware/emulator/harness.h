/* The emulated AT90CAN128 board: simavr running an unmodified ELF on the at90can128 core
 * (at90can128.c), with its pins, UARTs, ADC inputs and faults brought out to C callers.
 * Two programs use it: board.c (the lockstep board the SIL drives, protocol/lockstep.md) and
 * probe.c (runs a test ELF and prints what its pins did, for tests/emulator).
 *
 * Time is cycles of the emulated CPU (16 MHz: 16 a microsecond). Nothing here reads a clock. */
#ifndef EMU_HARNESS_H
#define EMU_HARNESS_H

#include <stddef.h>
#include <stdint.h>

/* The six ESC outputs, in motor order m1..m6 (firmware/hal/avr/pwm_avr.c). */
enum { EMU_OC1A, EMU_OC1B, EMU_OC1C, EMU_OC3A, EMU_OC3B, EMU_OC3C, EMU_PWM_CHANNELS };

typedef enum {
    EMU_OK = 0,
    EMU_FAULT_WATCHDOG,   /* the watchdog reset the part */
    EMU_FAULT_CRASH,      /* simavr stopped the core: an illegal opcode, a jump outside flash, ... */
    EMU_FAULT_STACK,      /* the stack ran into .bss/.data (the guard bytes above __heap_start changed,
                             or SP fell below __heap_start) */
    EMU_FAULT_SLEEP_DEAD, /* asleep with interrupts off: nothing can ever wake it */
} emu_fault_t;

typedef struct {
    const char *elf_path;
    uint32_t f_cpu;          /* 0: 16000000 */
    uint32_t aref_mv;        /* 0: 3300 (the ADXL335 supply, tied to AREF on the paper's board) */
    uint32_t avcc_mv;        /* 0: 5000 */
    const char *eeprom_path; /* NULL: erased EEPROM (0xFF) every run. Else loaded if the file
                                exists, and written back by emu_close(). */
} emu_config_t;

typedef struct {
    void *ctx;
    /* a compare-output pin changed level (edges only: simavr's repeated same-level IRQs are
       filtered out) */
    void (*pwm_edge)(void *ctx, int channel, int level, uint64_t cycle);
    /* a byte left USART n (0 or 1): done_cycle is when its stop bit ends on the line */
    void (*uart_tx)(void *ctx, int uart, uint8_t byte, uint64_t done_cycle);
    /* the firmware wrote GPIOR0 (a cycle marker, issue 13 profiles with it) */
    void (*gpior0)(void *ctx, uint8_t value, uint64_t cycle);
    /* an ADC conversion started on this mux channel (0-7) */
    void (*adc_start)(void *ctx, int channel, uint64_t cycle);
    /* (added) the watchdog timed out at pc (byte address) and cycle; called whether or not
       resets are allowed (if not, emu_run_until then returns EMU_FAULT_WATCHDOG) */
    void (*watchdog)(void *ctx, uint32_t pc, uint64_t cycle);
} emu_hooks_t;

typedef struct emu emu_t;

/* Load the ELF onto a fresh core and paint the free RAM. NULL on failure, with why in err. */
emu_t *emu_open(const emu_config_t *cfg, const emu_hooks_t *hooks, char *err, size_t errlen);
void emu_close(emu_t *e);     /* saves the EEPROM image if asked, frees all */

uint64_t emu_cycle(const emu_t *e);
uint32_t emu_f_cpu(const emu_t *e);

/* Run until the cycle count reaches `cycle` (or just past it: an instruction is not split), or
 * a fault. Returns EMU_OK or the fault; after a fault emu_fault_text() says what, where and
 * when, e.g. "watchdog reset at PC 0x01a4, cycle 1234567 (77.2 ms)". A fault is sticky. */
emu_fault_t emu_run_until(emu_t *e, uint64_t cycle);
const char *emu_fault_text(const emu_t *e);

/* The voltage on ADC input `channel` (0-7) from now on, until set again. */
void emu_set_adc_mv(emu_t *e, int channel, uint32_t mv);

/* Receive `byte` on USART n: its start bit begins at start_cycle (>= now), RXC rises when its
 * stop bit ends, one frame time later at the rate the UART's UBRR/U2X/UCSRnC give. Bytes are
 * queued in order; a byte whose start is before the previous one's end starts at that end. */
void emu_uart_inject(emu_t *e, int uart, uint8_t byte, uint64_t start_cycle);
/* One frame (start, data, parity, stop bits) of USART n in cycles, from its registers now. */
uint32_t emu_uart_frame_cycles(const emu_t *e, int uart);

/* The cycle at which Timer1 was started (TCCR1B got a clock select) since the last reset, or 0 if not yet. */
uint64_t emu_timer1_start_cycle(const emu_t *e);

/* Cycles the CPU has spent asleep since emu_open. */
uint64_t emu_sleep_cycles(const emu_t *e);
/* The deepest the stack has been (bytes below RAMEND+1, from the paint), and the static RAM
 * (.data + .bss + .noinit) the ELF uses. */
uint16_t emu_stack_peak(emu_t *e);
uint16_t emu_static_ram(const emu_t *e);
/* Watchdog resets seen so far (the SIL treats the first as a fault; the probe counts them). */
uint32_t emu_watchdog_resets(const emu_t *e);
/* Write bytes into the EEPROM (the board's settings block, before the firmware boots). */
void emu_eeprom_write(emu_t *e, uint16_t addr, const uint8_t *data, uint16_t len);
/* Make watchdog resets non-fatal (the probe's watchdog test counts them instead). */
void emu_allow_resets(emu_t *e, int allow);
/* With `on`, emu_run_until returns EMU_OK as soon as a reset is done (the core at its reset
 * vector), so the caller can boot the part on its own terms; emu_took_reset then says so once. */
void emu_return_on_reset(emu_t *e, int on);
int emu_took_reset(emu_t *e);
/* The cycle of the last reset (a watchdog timeout's, or emu_reset_now's). */
uint64_t emu_last_reset_cycle(const emu_t *e);
/* Reset the part now, as its watchdog would (WDRF set): the SIL's reset. Not counted in
 * emu_watchdog_resets. */
void emu_reset_now(emu_t *e);
/* Drop what was queued to arrive on USART n (sent into a reset: the line's bytes are lost). */
void emu_uart_rx_flush(emu_t *e, int uart);

/* ---- additions (harness.c) ---- */
/* Bytes that reached USART n while its receiver was off (RXEN = 0: lost, as on the part),
 * and bytes lost because the two-byte FIFO and the shift register were full (DOR). */
uint32_t emu_uart_rx_dropped(const emu_t *e, int uart);
uint32_t emu_uart_rx_overruns(const emu_t *e, int uart);
/* The fault's name: "ok", "watchdog", "crash", "stack", "sleep_dead". */
const char *emu_fault_name(emu_fault_t f);
/* The program counter (byte address) now. */
uint32_t emu_pc(const emu_t *e);
/* The simavr core, for callers that need more than this API (at90can128.h). */
struct avr_t *emu_avr(emu_t *e);


/* Called after every instruction while set (a profiler): the PC it ran at (byte address), the
 * PC now, SP now, and the cycles it took (an interrupt's entry counts with the instruction it
 * followed). NULL removes it. */
typedef void (*emu_step_fn)(void *ctx, uint32_t pc, uint32_t next_pc, uint16_t sp, uint32_t cycles);
void emu_set_step_hook(emu_t *e, emu_step_fn fn, void *ctx);
/* Serve gdb's remote protocol on TCP `port` (simavr's stub): the core stops until gdb attaches
 * and continues; emu_run_until then waits, without advancing a cycle, while gdb holds it.
 * -1 with why in err if the port cannot be opened. */
int emu_gdb_listen(emu_t *e, int port, char *err, size_t errlen);
/* Is the opcode an OUT to this I/O address (0x3D SPL, 0x3E SPH, 0x3F SREG)? OUT A, Rr is
 * 1011 1AAr rrrr AAAA. avr-gcc moves SP with "out SPH; out SREG; out SPL": in between, SP has
 * the new high byte and the old low one, which the stack checks and the profiler must not
 * take for a depth. */
static inline int emu_op_out_to(uint16_t op, unsigned io)
{
    return (op & 0xF800) == 0xB800 && (((op >> 5) & 0x30u) | (op & 0x0Fu)) == io;
}
/* The program memory as loaded (bytes), and the byte address past the vector table. */
const uint8_t *emu_flash(const emu_t *e, uint32_t *bytes);
uint32_t emu_vectors_end(void);
/* Each function symbol of an AVR ELF: name, byte address, size (0 if the symbol has none).
 * -1 with why in err if the file is not an AVR ELF. */
typedef void (*emu_function_fn)(void *ctx, const char *name, uint32_t addr, uint32_t size);
int emu_elf_functions(const char *path, emu_function_fn fn, void *ctx, char *err, size_t errlen);

#endif
