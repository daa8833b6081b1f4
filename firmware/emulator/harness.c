/* The emulated board (harness.h): an ELF on the AT90CAN128 core, its pins, USARTs, ADC
 * inputs and faults brought out to C callers, in cycles of the emulated CPU.
 *
 * Notes on simavr 1.6 that shape this file:
 *  - avr_reset() clears the I/O registers (0x20..0xFF) but not the SRAM, so the paint laid
 *    after loading survives resets (as SRAM does on the part across a watchdog reset).
 *  - The ADC result is computed when ADCL (or ADCH first) is read, as
 *        ADC = min(1023, floor(mV * 1023 / Vref))           (avr_adc.c: reg * 0x3ff / vref)
 *    not the datasheet's floor(Vin * 1024 / Vref): 1 LSB lower over most of the range, never
 *    reaching 1024 codes. A count c round-trips exactly with mV = ceil(c * Vref / 1023) (Vref >=
 *    1023 mV): floor(ceil(c*V/1023) * 1023 / V) = c. Here the voltage is sampled at conversion
 *    start (the part's sample-and-hold), not at the read: emu_set_adc_mv() stores the value and
 *    the ADC_IRQ_OUT_TRIGGER hook hands it to simavr as each conversion starts.
 *  - A SLEEP jumps the cycle count to the next cycle timer. emu_run_until() arms a no-op timer
 *    at the end of each slice so that a sleep never carries the count past the target.
 *  - An invalid opcode is only logged by simavr 1.6; the core turns it into a crash. An
 *    interrupt with no ISR jumps through __bad_interrupt to address 0 and silently restarts the
 *    firmware: its first word is patched with an invalid opcode (unless the ELF defines
 *    BADISR_vect), so that it is reported as a crash naming the vector. */
#include <errno.h>
#include <fcntl.h>
#include <gelf.h>
#include <inttypes.h>
#include <libelf.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <sim_avr.h>
#include <sim_elf.h>
#include <avr_adc.h>
#include <avr_eeprom.h>
#include <sim_gdb.h>

#include "at90can128.h"
#include "harness.h"

#ifndef EM_AVR
#define EM_AVR 83
#endif

enum {
    PAINT = 0xA5,        /* free RAM pattern */
    GUARD_BYTES = 16,    /* just above __heap_start: the stack must never reach them */
    SLICE_MS = 1,        /* guard bytes checked at least this often (simulated time) */
    /* simavr runs instructions back to back inside one avr_run() for up to this many cycles,
       until a cycle timer is due or an interrupt is pending (run_cycle_limit): exact timing,
       without the per-instruction timer and call overhead (~20% of the emulator's time). SP is
       checked after each batch: a push moves it a byte in a cycle at most, so a stack
       collision is caught within 32 bytes; a profiler or gdb needs every instruction (1). */
    RUN_BATCH_CYCLES = 32,
};

struct elf_info {
    int have_heap, have_bad, have_vdefault, have_bss_end, have_noinit_end;
    uint32_t heap_start, bad_interrupt, vector_default, bss_end, noinit_end;
    uint32_t data_size, bss_size, noinit_size;
};

struct emu {
    avr_t *avr;
    emu_hooks_t hooks;
    uint32_t f_cpu;
    char *eeprom_path;
    uint32_t adc_mv[8];
    int allow_resets;
    int return_on_reset, reset_taken; /* emu_return_on_reset; a reset done since emu_took_reset */
    uint64_t reset_cycle;
    emu_fault_t fault;
    char fault_text[384];
    uint16_t heap_start, guard_end, sp_min, static_ram; /* heap_start: __heap_start or its stand-in */
    uint32_t bad_interrupt; /* byte address, 0: not patched */
    uint8_t pwm_level[EMU_PWM_CHANNELS];
    uint64_t slice_end;
    int gdb;             /* gdb's stub serves the core: its stops are not faults */
    emu_step_fn step_fn; /* a profiler's per-instruction hook, or NULL */
    void *step_ctx;
};

static avr_cycle_count_t slice_sentinel(avr_t *avr, avr_cycle_count_t when, void *param)
{
    (void)avr;
    (void)when;
    (void)param;
    return 0;
}

/* instructions back to back per avr_run(): one for a per-instruction hook or gdb's breakpoints */
static uint32_t run_limit(const emu_t *e) { return e->step_fn || e->gdb ? 1u : RUN_BATCH_CYCLES; }

static double cycle_ms(const emu_t *e, uint64_t cycle) { return (double)cycle * 1000.0 / (double)e->f_cpu; }

static void set_fault(emu_t *e, emu_fault_t f, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void set_fault(emu_t *e, emu_fault_t f, const char *fmt, ...)
{
    if (e->fault)
        return;
    e->fault = f;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->fault_text, sizeof e->fault_text, fmt, ap);
    va_end(ap);
}

/* ---- hooks from the core ------------------------------------------------------------------ */
static void on_uart_tx(void *ctx, int uart, uint8_t byte, uint64_t done)
{
    emu_t *e = ctx;
    if (e->hooks.uart_tx)
        e->hooks.uart_tx(e->hooks.ctx, uart, byte, done);
}

static void on_oc_edge(void *ctx, int timer, int comp, int level, uint64_t cycle)
{
    emu_t *e = ctx;
    int ch;
    if (timer == 1)
        ch = EMU_OC1A + comp;
    else if (timer == 3)
        ch = EMU_OC3A + comp;
    else
        return;
    if (e->pwm_level[ch] == level)
        return;
    e->pwm_level[ch] = (uint8_t)level;
    if (e->hooks.pwm_edge)
        e->hooks.pwm_edge(e->hooks.ctx, ch, level, cycle);
}

static int on_event(void *ctx, int kind, uint32_t pc, uint64_t cycle, const char *what)
{
    emu_t *e = ctx;
    switch (kind) {
    case AT90_EVENT_WATCHDOG_RESET:
        if (e->hooks.watchdog)
            e->hooks.watchdog(e->hooks.ctx, pc, cycle);
        if (e->allow_resets)
            return 0;
        set_fault(e, EMU_FAULT_WATCHDOG, "watchdog reset at PC 0x%04" PRIx32 ", cycle %" PRIu64 " (%.1f ms)",
                  pc, cycle, cycle_ms(e, cycle));
        return 1;
    case AT90_EVENT_RESET_DONE:
        e->reset_taken = 1;
        e->reset_cycle = cycle;
        /* the reset dropped every cycle timer: re-arm the end of the slice; and it put simavr's
           batch limit back to one instruction (avr_cycle_timer_reset) */
        if (e->slice_end > e->avr->cycle)
            avr_cycle_timer_register(e->avr, e->slice_end - e->avr->cycle, slice_sentinel, e);
        e->avr->run_cycle_limit = run_limit(e);
        return 0;
    case AT90_EVENT_CRASH:
        if (e->bad_interrupt && pc == e->bad_interrupt) {
            avr_int_table_p t = &e->avr->interrupts;
            int vec = t->running_ptr ? t->running[t->running_ptr - 1]->vector : -1;
            set_fault(e, EMU_FAULT_CRASH,
                      "unhandled interrupt: vector %d has no ISR (__bad_interrupt) at PC 0x%04" PRIx32
                      ", cycle %" PRIu64 " (%.1f ms)", vec, pc, cycle, cycle_ms(e, cycle));
        } else {
            set_fault(e, EMU_FAULT_CRASH, "%s at PC 0x%04" PRIx32 ", cycle %" PRIu64 " (%.1f ms)", what, pc,
                      cycle, cycle_ms(e, cycle));
        }
        return 1;
    }
    return 0;
}

/* A write handler, not avr_iomem_getirq(..., AVR_IOMEM_IRQ_ALL): simavr raises that IRQ on
   reads of the register too (IN, SBIS, and the read half of SBI/CBI). */
static void gpior0_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    emu_t *e = param;
    avr_core_watch_write(avr, addr, v);
    if (e->hooks.gpior0)
        e->hooks.gpior0(e->hooks.ctx, v, avr->cycle);
}

static void adc_trigger(struct avr_irq_t *irq, uint32_t value, void *param)
{
    emu_t *e = param;
    avr_t *avr = e->avr;
    union {
        avr_adc_mux_t mux;
        uint32_t v;
    } u;
    (void)irq;
    memset(&u, 0, sizeof u);
    u.v = value;
    int kind = u.mux.kind, src = u.mux.src, diff = u.mux.diff;
    if (kind != ADC_MUX_SINGLE && kind != ADC_MUX_DIFF)
        return;
    if (src < 8 && e->hooks.adc_start)
        e->hooks.adc_start(e->hooks.ctx, src, avr->cycle);
    /* sample and hold: the voltages as the conversion starts */
    if (src < 8)
        avr_raise_irq(avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + src), e->adc_mv[src]);
    if (kind == ADC_MUX_DIFF && diff < 8)
        avr_raise_irq(avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + diff), e->adc_mv[diff]);
}

/* ---- the ELF ------------------------------------------------------------------------------ */
/* Open an AVR ELF and show each section (name, size) and each symbol (name, value, size, type)
 * to the visitors; -1 with why in err if it is not an AVR ELF. */
typedef void (*section_fn)(void *ctx, const char *name, uint32_t size);
typedef void (*symbol_fn)(void *ctx, const char *name, uint32_t value, uint32_t size, int type, int bind);
static int elf_walk(const char *path, section_fn on_section, symbol_fn on_symbol, void *ctx, char *err, size_t errlen)
{
    if (elf_version(EV_CURRENT) == EV_NONE) {
        snprintf(err, errlen, "libelf is out of date");
        return -1;
    }
    int fd = open(path, O_RDONLY);
    if (fd < 0) {
        snprintf(err, errlen, "cannot open ELF %s: %s", path, strerror(errno));
        return -1;
    }
    Elf *elf = elf_begin(fd, ELF_C_READ, NULL);
    GElf_Ehdr eh;
    size_t shstrndx = 0;
    int rc = -1;
    if (!elf || elf_kind(elf) != ELF_K_ELF || !gelf_getehdr(elf, &eh)) {
        snprintf(err, errlen, "%s is not an ELF file", path);
        goto out;
    }
    if (eh.e_machine != EM_AVR) {
        snprintf(err, errlen, "%s is not an AVR ELF (machine %u)", path, (unsigned)eh.e_machine);
        goto out;
    }
    if (elf_getshdrstrndx(elf, &shstrndx) != 0) {
        snprintf(err, errlen, "%s: no section names", path);
        goto out;
    }
    for (Elf_Scn *scn = NULL; (scn = elf_nextscn(elf, scn)) != NULL;) {
        GElf_Shdr sh;
        if (!gelf_getshdr(scn, &sh))
            continue;
        const char *name = elf_strptr(elf, shstrndx, sh.sh_name);
        if (name && on_section)
            on_section(ctx, name, (uint32_t)sh.sh_size);
        if (sh.sh_type != SHT_SYMTAB || !sh.sh_entsize || !on_symbol)
            continue;
        Elf_Data *d = elf_getdata(scn, NULL);
        size_t n = sh.sh_size / sh.sh_entsize;
        for (size_t i = 0; d && i < n; i++) {
            GElf_Sym sym;
            if (!gelf_getsym(d, (int)i, &sym))
                continue;
            const char *s = elf_strptr(elf, sh.sh_link, sym.st_name);
            if (s && s[0])
                on_symbol(ctx, s, (uint32_t)sym.st_value, (uint32_t)sym.st_size, GELF_ST_TYPE(sym.st_info),
                          GELF_ST_BIND(sym.st_info));
        }
    }
    rc = 0;
out:
    if (elf)
        elf_end(elf);
    close(fd);
    return rc;
}

static void info_section(void *ctx, const char *name, uint32_t size)
{
    struct elf_info *out = ctx;
    if (!strcmp(name, ".data"))
        out->data_size = size;
    else if (!strcmp(name, ".bss"))
        out->bss_size = size;
    else if (!strcmp(name, ".noinit"))
        out->noinit_size = size;
}

static void info_symbol(void *ctx, const char *s, uint32_t value, uint32_t size, int type, int bind)
{
    struct elf_info *out = ctx;
    (void)size;
    (void)type;
    (void)bind;
    if (!strcmp(s, "__heap_start")) {
        out->heap_start = value & 0xFFFF; /* data space is at 0x800000 */
        out->have_heap = 1;
    } else if (!strcmp(s, "__bss_end")) {
        out->bss_end = value & 0xFFFF;
        out->have_bss_end = 1;
    } else if (!strcmp(s, "__noinit_end")) {
        out->noinit_end = value & 0xFFFF;
        out->have_noinit_end = 1;
    } else if (!strcmp(s, "__bad_interrupt")) {
        out->bad_interrupt = value;
        out->have_bad = 1;
    } else if (!strcmp(s, "__vector_default")) {
        out->vector_default = value;
        out->have_vdefault = 1;
    }
}

static int read_elf_info(const char *path, struct elf_info *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    return elf_walk(path, info_section, info_symbol, out, err, errlen);
}

struct func_visit {
    emu_function_fn fn;
    void *ctx;
};

static void func_symbol(void *ctx, const char *s, uint32_t value, uint32_t size, int type, int bind)
{
    struct func_visit *v = ctx;
    /* C functions, and libgcc's hand-written helpers (global, untyped, with a size) */
    int helper = type == STT_NOTYPE && bind == STB_GLOBAL && size > 0;
    if ((type == STT_FUNC || helper) && value < 0x800000u) /* code, not data space */
        v->fn(v->ctx, s, value, size);
}

int emu_elf_functions(const char *path, emu_function_fn fn, void *ctx, char *err, size_t errlen)
{
    struct func_visit v = {fn, ctx};
    return elf_walk(path, NULL, func_symbol, &v, err, errlen);
}

static void free_firmware(elf_firmware_t *fw)
{
    free(fw->flash);
    free(fw->eeprom);
    free(fw->fuse);
    free(fw->lockbits);
#if ELF_SYMBOLS
    for (uint32_t i = 0; i < fw->symbolcount; i++)
        free(fw->symbol[i]);
    free(fw->symbol);
#endif
}

static int load_eeprom(emu_t *e, char *err, size_t errlen)
{
    const uint32_t size = (uint32_t)at90can128_regs.e2end + 1u;
    struct stat st;
    if (stat(e->eeprom_path, &st) != 0) {
        if (errno == ENOENT)
            return 0; /* first run: erased */
        snprintf(err, errlen, "EEPROM image %s: %s", e->eeprom_path, strerror(errno));
        return -1;
    }
    if (!S_ISREG(st.st_mode) || (uint64_t)st.st_size != size) {
        snprintf(err, errlen, "EEPROM image %s is %lld bytes, not %" PRIu32 " (a raw AT90CAN128 EEPROM image)",
                 e->eeprom_path, (long long)st.st_size, size);
        return -1;
    }
    uint8_t *buf = malloc(size);
    FILE *f = fopen(e->eeprom_path, "rb");
    if (!buf || !f || fread(buf, 1, size, f) != size) {
        snprintf(err, errlen, "EEPROM image %s: cannot read it", e->eeprom_path);
        free(buf);
        if (f)
            fclose(f);
        return -1;
    }
    fclose(f);
    avr_eeprom_desc_t d = {.ee = buf, .offset = 0, .size = size};
    avr_ioctl(e->avr, AVR_IOCTL_EEPROM_SET, &d);
    free(buf);
    return 0;
}

static void save_eeprom(emu_t *e)
{
    const uint32_t size = (uint32_t)at90can128_regs.e2end + 1u;
    avr_eeprom_desc_t d = {.ee = NULL, .offset = 0, .size = size};
    if (avr_ioctl(e->avr, AVR_IOCTL_EEPROM_GET, &d) < -1 || !d.ee) {
        fprintf(stderr, "emu: cannot read the EEPROM to save it\n");
        return;
    }
    size_t n = strlen(e->eeprom_path) + 8;
    char *tmp = malloc(n);
    if (!tmp)
        return;
    snprintf(tmp, n, "%s.tmp", e->eeprom_path);
    FILE *f = fopen(tmp, "wb");
    if (!f || fwrite(d.ee, 1, size, f) != size || fclose(f) != 0 || rename(tmp, e->eeprom_path) != 0) {
        fprintf(stderr, "emu: cannot write the EEPROM image %s: %s\n", e->eeprom_path, strerror(errno));
        unlink(tmp);
    }
    free(tmp);
}

/* ---- open / close ------------------------------------------------------------------------- */
emu_t *emu_open(const emu_config_t *cfg, const emu_hooks_t *hooks, char *err, size_t errlen)
{
    char dummy[8];
    if (!err || !errlen) {
        err = dummy;
        errlen = sizeof dummy;
    }
    err[0] = 0;
    if (!cfg || !cfg->elf_path) {
        snprintf(err, errlen, "no ELF given");
        return NULL;
    }
    struct elf_info info;
    if (read_elf_info(cfg->elf_path, &info, err, errlen) != 0)
        return NULL;

    at90can128_install_logger();
    elf_firmware_t fw;
    memset(&fw, 0, sizeof fw);
    if (elf_read_firmware(cfg->elf_path, &fw) != 0) {
        snprintf(err, errlen, "simavr cannot load %s", cfg->elf_path);
        free_firmware(&fw);
        return NULL;
    }
    if (fw.flashbase + fw.flashsize > at90can128_regs.flashend + 1u) {
        snprintf(err, errlen, "%s: %" PRIu32 " bytes of flash do not fit the 128 KB part", cfg->elf_path,
                 fw.flashbase + fw.flashsize);
        free_firmware(&fw);
        return NULL;
    }

    emu_t *e = calloc(1, sizeof *e);
    if (!e) {
        snprintf(err, errlen, "out of memory");
        free_firmware(&fw);
        return NULL;
    }
    if (hooks)
        e->hooks = *hooks;
    e->f_cpu = cfg->f_cpu ? cfg->f_cpu : 16000000u;
    e->avr = at90can128_new(e->f_cpu);
    if (!e->avr) {
        snprintf(err, errlen, "cannot create the AT90CAN128 core");
        free_firmware(&fw);
        free(e);
        return NULL;
    }
    avr_t *avr = e->avr;
    avr_load_firmware(avr, &fw);
    free_firmware(&fw);
    /* the configuration wins over any .mmcu section (ours have none) */
    avr->frequency = e->f_cpu;
    avr->aref = cfg->aref_mv ? cfg->aref_mv : 3300;
    avr->avcc = cfg->avcc_mv ? cfg->avcc_mv : 5000;
    avr->vcc = avr->avcc;
    avr->run_cycle_limit = RUN_BATCH_CYCLES;

    if (cfg->eeprom_path) {
        e->eeprom_path = strdup(cfg->eeprom_path);
        if (!e->eeprom_path || load_eeprom(e, err, errlen) != 0) {
            if (!err[0])
                snprintf(err, errlen, "out of memory");
            free(e->eeprom_path);
            e->eeprom_path = NULL; /* never write back a file we refused */
            emu_close(e);
            return NULL;
        }
    }

    /* static RAM, the paint and the guard bytes */
    const uint16_t ramstart = at90can128_regs.ramstart, ramend = at90can128_regs.ramend;
    e->static_ram = (uint16_t)(info.data_size + info.bss_size + info.noinit_size);
    /* the linker script defines __heap_start only when something references it (malloc):
       else the end of .noinit, or of .bss (with the .noinit that follows it: the linker keeps
       no __noinit_end symbol nobody references), is where it would be */
    uint32_t heap = info.have_heap         ? info.heap_start
                    : info.have_noinit_end ? info.noinit_end
                    : info.have_bss_end    ? info.bss_end + info.noinit_size
                                           : (uint32_t)ramstart + e->static_ram;
    if (heap < ramstart || heap > ramend) {
        snprintf(err, errlen, "%s: __heap_start 0x%04" PRIx32 " is outside the SRAM", cfg->elf_path, heap);
        emu_close(e);
        return NULL;
    }
    e->heap_start = (uint16_t)heap;
    uint32_t free_ram = (uint32_t)ramend + 1u - heap;
    e->guard_end = (uint16_t)(heap + (free_ram / 2 < GUARD_BYTES ? free_ram / 2 : GUARD_BYTES));
    memset(avr->data + heap, PAINT, free_ram);
    e->sp_min = (uint16_t)(avr->data[R_SPL] | (avr->data[R_SPH] << 8));

    /* an interrupt without an ISR: report it instead of restarting at 0 */
    if (info.have_bad && (!info.have_vdefault || info.vector_default == 0) &&
        info.bad_interrupt + 1 < at90can128_regs.flashend) {
        e->bad_interrupt = info.bad_interrupt;
        avr->flash[info.bad_interrupt] = 0x01; /* opcode 0x0001: reserved, invalid in simavr */
        avr->flash[info.bad_interrupt + 1] = 0x00;
    }

    at90can128_hooks_t h = {.ctx = e, .uart_tx = on_uart_tx, .oc_edge = on_oc_edge, .event = on_event};
    at90can128_set_hooks(avr, &h);
    avr_register_io_write(avr, at90can128_regs.gpior0, gpior0_write, e);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER), adc_trigger, e);
    return e;
}

void emu_close(emu_t *e)
{
    if (!e)
        return;
    if (e->eeprom_path && e->avr)
        save_eeprom(e);
    at90can128_free(e->avr);
    free(e->eeprom_path);
    free(e);
}

/* ---- running ------------------------------------------------------------------------------ */
static void state_fault(emu_t *e, int state)
{
    avr_t *avr = e->avr;
    if (e->fault)
        return; /* the hook that stopped the core said why */
    if (state == cpu_Done) {
        set_fault(e, EMU_FAULT_SLEEP_DEAD,
                  "asleep with interrupts disabled (SLEEP with I = 0: only a reset can wake it) at PC 0x%04" PRIx32
                  ", cycle %" PRIu64 " (%.1f ms)", avr->pc, avr->cycle, cycle_ms(e, avr->cycle));
        return;
    }
    const char *last = at90can128_last_error(avr);
    set_fault(e, EMU_FAULT_CRASH, "simavr stopped the core (%s) at PC 0x%04" PRIx32 ", cycle %" PRIu64 " (%.1f ms)",
              last[0] ? last : "crash", avr->pc, avr->cycle, cycle_ms(e, avr->cycle));
}

static void check_guard(emu_t *e)
{
    const uint8_t *d = e->avr->data;
    for (uint16_t a = e->heap_start; a < e->guard_end; a++)
        if (d[a] != PAINT) {
            set_fault(e, EMU_FAULT_STACK,
                      "stack collision: the guard bytes above __heap_start (0x%04x..0x%04x) were written (0x%04x), "
                      "lowest SP 0x%04x, found by cycle %" PRIu64 " (%.1f ms), PC 0x%04" PRIx32,
                      e->heap_start, e->guard_end - 1, a, e->sp_min, e->avr->cycle, cycle_ms(e, e->avr->cycle),
                      e->avr->pc);
            return;
        }
}

/* avr-gcc moves SP with "out SPH, r; out SREG, r; out SPL, r": between the first and the last
 * SP has the new high byte and the old low byte, up to 255 below its final value. A new lowest
 * SP seen just after one of those two instructions is such a transient, not a stack depth; so
 * is one seen just before "out SREG" or "out SPL" (a batch ends at "out SREG" when it enables
 * interrupts, with SP half written). */
static uint16_t opcode(const avr_t *avr, uint32_t pc)
{
    return pc + 1 > avr->flashend ? 0 : (uint16_t)(avr->flash[pc] | (avr->flash[pc + 1] << 8));
}

static int sp_half_written(const avr_t *avr, uint32_t pc, uint32_t next_pc)
{
    uint16_t ran = opcode(avr, pc), next = opcode(avr, next_pc);
    return emu_op_out_to(ran, 0x3E) || emu_op_out_to(ran, 0x3F) || emu_op_out_to(next, 0x3F) || emu_op_out_to(next, 0x3D);
}

emu_fault_t emu_run_until(emu_t *e, uint64_t cycle)
{
    avr_t *avr = e->avr;
    const uint8_t *data = avr->data;
    const uint16_t sp_limit = e->heap_start;
    const uint64_t slice = (uint64_t)e->f_cpu / 1000u * SLICE_MS;
    while (!e->fault && avr->cycle < cycle && !(e->return_on_reset && e->reset_taken)) {
        e->slice_end = cycle - avr->cycle > slice ? avr->cycle + slice : cycle;
        /* a SLEEP jumps to the next cycle timer: this one bounds it to the slice */
        avr_cycle_timer_register(avr, e->slice_end - avr->cycle, slice_sentinel, e);
        uint16_t sp_min = e->sp_min;
        while (!e->fault && avr->cycle < e->slice_end && !(e->return_on_reset && e->reset_taken)) {
            uint32_t pc = avr->pc;
            uint64_t before = avr->cycle;
            int st = avr_run(avr);
            uint16_t sp = (uint16_t)(data[R_SPL] | (data[R_SPH] << 8));
            if (unlikely(e->step_fn != NULL) && (avr->cycle != before || avr->pc != pc)) /* (not gdb holding it) */
                e->step_fn(e->step_ctx, pc, avr->pc, sp, (uint32_t)(avr->cycle - before));
            if (unlikely(sp < sp_min) && !sp_half_written(avr, pc, avr->pc)) {
                sp_min = sp;
                if (sp < sp_limit) {
                    set_fault(e, EMU_FAULT_STACK,
                              "stack collision: SP 0x%04x fell below __heap_start 0x%04x (into .bss/.noinit) "
                              "at PC 0x%04" PRIx32 ", cycle %" PRIu64 " (%.1f ms)",
                              sp, sp_limit, pc, avr->cycle, cycle_ms(e, avr->cycle));
                    break;
                }
            }
            if (unlikely(st != cpu_Running && st != cpu_Sleeping) &&
                !(e->gdb && (st == cpu_Stopped || st == cpu_Step || st == cpu_StepDone))) { /* gdb holds it */
                state_fault(e, st);
                break;
            }
        }
        e->sp_min = sp_min;
        if (!e->fault)
            check_guard(e);
    }
    avr_cycle_timer_cancel(avr, slice_sentinel, e);
    return e->fault;
}

/* ---- accessors ---------------------------------------------------------------------------- */
uint64_t emu_cycle(const emu_t *e) { return e->avr->cycle; }
uint32_t emu_f_cpu(const emu_t *e) { return e->f_cpu; }
const char *emu_fault_text(const emu_t *e) { return e->fault_text; }

void emu_set_adc_mv(emu_t *e, int channel, uint32_t mv)
{
    if (channel >= 0 && channel < 8)
        e->adc_mv[channel] = mv > 0xFFFF ? 0xFFFF : mv; /* simavr keeps 16-bit millivolts */
}

void emu_uart_inject(emu_t *e, int uart, uint8_t byte, uint64_t start_cycle)
{
    at90can128_uart_inject(e->avr, uart, byte, start_cycle);
}

uint32_t emu_uart_frame_cycles(const emu_t *e, int uart) { return at90can128_uart_frame_cycles(e->avr, uart); }
uint64_t emu_timer1_start_cycle(const emu_t *e) { return at90can128_timer_start_cycle(e->avr, 1); }
uint64_t emu_sleep_cycles(const emu_t *e) { return at90can128_sleep_cycles(e->avr); }
uint16_t emu_static_ram(const emu_t *e) { return e->static_ram; }
uint32_t emu_watchdog_resets(const emu_t *e) { return at90can128_watchdog_resets(e->avr); }
void emu_allow_resets(emu_t *e, int allow) { e->allow_resets = allow; }
void emu_return_on_reset(emu_t *e, int on) { e->return_on_reset = on; }
uint64_t emu_last_reset_cycle(const emu_t *e) { return e->reset_cycle; }
void emu_reset_now(emu_t *e) { at90can128_reset_now(e->avr); }
void emu_uart_rx_flush(emu_t *e, int uart) { at90can128_uart_rx_flush(e->avr, uart); }

int emu_took_reset(emu_t *e)
{
    int r = e->reset_taken;
    e->reset_taken = 0;
    return r;
}
uint32_t emu_uart_rx_dropped(const emu_t *e, int uart) { return at90can128_uart_rx_dropped(e->avr, uart); }
uint32_t emu_uart_rx_overruns(const emu_t *e, int uart) { return at90can128_uart_rx_overruns(e->avr, uart); }
uint32_t emu_pc(const emu_t *e) { return e->avr->pc; }
struct avr_t *emu_avr(emu_t *e) { return e->avr; }
int emu_gdb_listen(emu_t *e, int port, char *err, size_t errlen)
{
    avr_t *avr = e->avr;
    void (*sleep)(avr_t *, avr_cycle_count_t) = avr->sleep;
    avr->gdb_port = port;
    if (avr_gdb_init(avr) != 0) {
        snprintf(err, errlen, "cannot listen for gdb on port %d (in use?)", port);
        return -1;
    }
    /* simavr's gdb sleep waits on the socket in wall time for as long as the CPU sleeps; the
       core's own sleep keeps the emulator as fast as without gdb between breakpoints */
    avr->sleep = sleep;
    avr->state = cpu_Stopped; /* until gdb says continue */
    e->gdb = 1;
    avr->run_cycle_limit = run_limit(e); /* breakpoints are checked between avr_run() calls */
    return 0;
}

const uint8_t *emu_flash(const emu_t *e, uint32_t *bytes)
{
    *bytes = e->avr->flashend + 1u;
    return e->avr->flash;
}

uint32_t emu_vectors_end(void) { return (uint32_t)at90can128_regs.vector_count * 4u; }

void emu_set_step_hook(emu_t *e, emu_step_fn fn, void *ctx)
{
    e->step_fn = fn;
    e->step_ctx = ctx;
    e->avr->run_cycle_limit = run_limit(e);
}

uint16_t emu_stack_peak(emu_t *e)
{
    /* the lowest byte of the paint that changed, and the lowest SP seen: whichever is deeper */
    const uint16_t ramend = at90can128_regs.ramend;
    const uint8_t *d = e->avr->data;
    uint16_t peak = (uint16_t)(ramend - e->sp_min);
    for (uint32_t a = e->heap_start; a <= ramend; a++)
        if (d[a] != PAINT) {
            uint16_t p = (uint16_t)(ramend + 1u - a);
            if (p > peak)
                peak = p;
            break;
        }
    return peak;
}

void emu_eeprom_write(emu_t *e, uint16_t addr, const uint8_t *data, uint16_t len)
{
    const uint32_t size = (uint32_t)at90can128_regs.e2end + 1u;
    if (!len || addr >= size)
        return;
    if ((uint32_t)addr + len > size)
        len = (uint16_t)(size - addr);
    avr_eeprom_desc_t d = {.ee = (uint8_t *)data, .offset = addr, .size = len};
    avr_ioctl(e->avr, AVR_IOCTL_EEPROM_SET, &d);
}

const char *emu_fault_name(emu_fault_t f)
{
    switch (f) {
    case EMU_OK: return "ok";
    case EMU_FAULT_WATCHDOG: return "watchdog";
    case EMU_FAULT_CRASH: return "crash";
    case EMU_FAULT_STACK: return "stack";
    case EMU_FAULT_SLEEP_DEAD: return "sleep_dead";
    }
    return "unknown";
}
