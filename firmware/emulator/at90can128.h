/* An AT90CAN128 core for simavr 1.6, written outside simavr's tree against its public headers
 * (Debian libsimavr-dev). Register addresses and vector numbers come from avr-libc's
 * <avr/iocan128.h>; nothing is typed by hand.
 *
 * The core uses simavr's modules for the ports, timers, ADC, USART register files, SPI, TWI,
 * analog comparator, EEPROM storage, self-programming and external interrupts, and replaces the
 * parts of simavr 1.6 that do not follow the AT90CAN128 datasheet:
 *   - USART timing: a frame is start + data + parity (only if UPMn1) + stop bits of
 *     (UBRR+1) x 16 (x 8 with U2X) cycles (simavr always counts a parity bit and only
 *     recomputes on a UBRRnL write). TX has the datasheet's two stages (UDRn buffer + shift
 *     register: UDRE is set again as soon as the shifter takes a byte); RX delivers injected
 *     bytes at exactly start + one frame into the two-byte receive FIFO.
 *   - the watchdog: 16K << WDP cycles of the 1 MHz watchdog oscillator (WDTO_60MS = 65.536 ms,
 *     the datasheet's 65 ms typical at 5 V; simavr's generic model uses 64 ms), the WDCE timed
 *     sequence, and no WDT re-arm after a watchdog reset (WDTCR resets to 0 on this part).
 *   - OCRnx double buffering in the PWM modes (a new width starts at the next BOTTOM, as on the
 *     part; simavr applies it at once and can emit a second pulse in the same frame), 16-bit
 *     writes through TEMP, ICRn writes that change TOP of a running timer, and fast PWM with
 *     TOP = ICRn (mode 14) mapped to AVR_TIMER_WGM_ICFASTPWM().
 *   - EEPROM writes keep EEWE set for the 8.5 ms programming time (67,584 cycles of the 8 MHz
 *     calibrated RC oscillator); EE_READY fires when it clears.
 *   - the CAN controller: a register-level stub (general registers, 15 paged MObs, CANMSG with
 *     auto-increment). ENASTB sets ENFG at once; a TX MOb completes at once with TXOK (as if an
 *     acknowledging node were on the bus); RX MObs never receive. No wait on it can hang.
 *   - interrupt flags: writing one to a TIFRn bit clears only that flag (simavr clears all of
 *     the timer's), writing one to EIFR clears (simavr stored it), writing one to ADIF clears it
 *     and zero leaves it (simavr stored ADCSRA as written: ADCSRA |= ADSC kept ADIF set).
 *   - SPI master transfers take 8 SCK periods from SPR1:0 and SPI2X (simavr: 100 us).
 *   - the output-compare pins are reported as pin levels (DDR, COMnx, PORT) with exact cycle
 *     stamps (the timer's BOTTOM or compare cycle: simavr raises them after the instruction
 *     in progress, 0-4 cycles late, or one cycle into a sleep).
 *   - sleep: a no-op that counts the cycles slept (simavr's default usleeps to wall time).
 *   - the logger: warnings and errors to stderr, the rest dropped; an invalid opcode or an
 *     interrupt nesting overflow stops the core as a crash (simavr 1.6 only logs them).
 * Not modelled (simavr 1.6 limits): the phase-correct PWM modes (1-3, 8-11: simavr warns
 * "unsupported timer mode"), ADC auto-trigger sources other than free running, sleep-mode
 * differences (every sleep mode behaves as idle), SE (SLEEP sleeps even with SE = 0), the
 * WDTON fuse. */
#ifndef AT90CAN128_H
#define AT90CAN128_H

#include <stdint.h>

#include <sim_avr.h>
#include <avr_uart.h>
#include <avr_timer.h>
#include <avr_adc.h>

/* Data-space addresses the harness needs, from <avr/iocan128.h>. */
typedef struct {
    uint16_t gpior0, mcusr, wdtcr, smcr, eecr;
    uint16_t tccr1b, tccr3b, icr1l, ocr1al;
    uint16_t ucsr0a, ucsr0b, ucsr0c, ubrr0l, udr0;
    uint16_t cangcon, cangsta;
    uint16_t ramstart, ramend, e2end;
    uint32_t flashend;
    uint8_t mcusr_wdrf, mcusr_porf, smcr_se;
    uint8_t vector_count; /* _VECTORS_SIZE / 4 */
} at90can128_regs_t;
extern const at90can128_regs_t at90can128_regs;

/* Events the core reports. */
enum {
    AT90_EVENT_WATCHDOG_RESET = 1, /* the watchdog timed out; the part resets at once */
    AT90_EVENT_CRASH,              /* invalid opcode or interrupt nesting overflow: core stopped */
    AT90_EVENT_RESET_DONE,         /* the watchdog reset has been performed (cycle timers cleared) */
};

typedef struct {
    void *ctx;
    /* a byte entered USART n's transmitter; done_cycle is when its last stop bit ends */
    void (*uart_tx)(void *ctx, int uart, uint8_t byte, uint64_t done_cycle);
    /* an output-compare pin (timer 0-3, comp 0-2 = A-C) changed level on the pin: the timer's
       OCnx level if DDR is set and COMnx connects it, else the PORT bit if DDR is set, else 0.
       cycle is exact: the timer's BOTTOM or compare cycle, or the register write that changed it. */
    void (*oc_edge)(void *ctx, int timer, int comp, int level, uint64_t cycle);
    /* AT90_EVENT_*: pc is a byte address, cycle when it happened. For the watchdog it is called
       at the timeout, before the reset: return nonzero to stop the core there instead (its
       state is then cpu_Stopped, with RAM and registers as at the timeout); return 0 and the
       part resets (MCUSR = WDRF) and runs on from the reset vector. Crashes stop the core
       (cpu_Crashed) whatever it returns. */
    int (*event)(void *ctx, int kind, uint32_t pc, uint64_t cycle, const char *what);
} at90can128_hooks_t;

/* Route simavr's global logger: errors and warnings to stderr, the rest dropped (the ELF
   loader logs before any core exists: call this first). at90can128_new() calls it too. */
void at90can128_install_logger(void);
/* A fresh, reset AT90CAN128 at f_cpu Hz (16 MHz if 0). The global simavr logger is set. */
avr_t *at90can128_new(uint32_t f_cpu);
void at90can128_free(avr_t *avr);
void at90can128_set_hooks(avr_t *avr, const at90can128_hooks_t *hooks);

avr_uart_t *at90can128_uart(avr_t *avr, int n);     /* n = 0, 1 */
avr_timer_t *at90can128_timer(avr_t *avr, int n);   /* n = 0..3 */
avr_adc_t *at90can128_adc(avr_t *avr);

/* One frame of USART n in cycles from its registers now (start + data + parity + stop bits). */
uint32_t at90can128_uart_frame_cycles(avr_t *avr, int n);
/* A byte whose start bit begins at start_cycle (clamped to now, and to the end of the previous
   queued byte) reaches USART n's receive FIFO one frame later (RXC rises), the frame taken from
   the registers when its start bit begins. If RXEN is 0 then, it is dropped (the receiver is
   off); if the FIFO and the shift register are full, it is lost with DOR set. */
void at90can128_uart_inject(avr_t *avr, int n, uint8_t byte, uint64_t start_cycle);
uint32_t at90can128_uart_rx_dropped(avr_t *avr, int n); /* arrived while RXEN = 0 */
uint32_t at90can128_uart_rx_overruns(avr_t *avr, int n);

/* The cycle timer n (0-3) first got a non-zero clock select, 0 if never. */
uint64_t at90can128_timer_start_cycle(avr_t *avr, int n);
uint64_t at90can128_sleep_cycles(avr_t *avr);
/* The last error simavr logged for this core ("" if none), e.g. an invalid data address. */
const char *at90can128_last_error(avr_t *avr);
uint32_t at90can128_watchdog_resets(avr_t *avr);
/* A reset now, as the watchdog's (WDRF set, the AT90_EVENT_RESET_DONE event), not counted in
 * at90can128_watchdog_resets: the SIL's reset of the board (firmware/emulator/board.c). */
void at90can128_reset_now(avr_t *avr);
/* Drop the bytes queued for USART n's line and the one on it (what the plant sent into a reset). */
void at90can128_uart_rx_flush(avr_t *avr, int n);
/* The watchdog timeout now in CPU cycles (0 if disabled). */
uint64_t at90can128_watchdog_period(avr_t *avr);

/* SPI (master): slave answers that arrived while a transfer was still shifting (they would set
 * SPIF early: none from emulator/spi_bus.c, which answers at the transfer's timed end), and the
 * last transfer's SPDR-write and timed-end (SPIF) cycles. */
uint32_t at90can128_spi_early_answers(avr_t *avr);
void at90can128_spi_last_transfer(avr_t *avr, uint64_t *start_cycle, uint64_t *end_cycle);

#endif
