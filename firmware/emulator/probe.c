/* hexsil-avr-probe: run an AVR ELF on the emulated AT90CAN128 board and print what it did,
 * one event per line on stdout (tests/emulator parse them):
 *
 *   pwm <channel 0-5> <level 0|1> <cycle>      OC1A/B/C, OC3A/B/C pin edges
 *   tx <uart> <byte, decimal> <done_cycle>      a byte left USART n; its stop bit ends then
 *   gpior0 <value> <cycle>                      the firmware wrote GPIOR0 (a cycle marker)
 *   adc <channel> <cycle>                       an ADC conversion started on that channel
 *   reset watchdog <pc, hex> <cycle>            the watchdog timed out there
 *   spi <part> <mosi> <miso> <start_cycle> <end_cycle> <sck_hz>
 *                                               with --parts: a byte on the SPI bus (part -1:
 *                                               none selected), SPDR write and SPIF cycles
 *   spi_early <n>                               with --parts, after the end line: slave answers
 *                                               that came before a transfer's end (0)
 *   end <cycle> fault=<name> sleep=<cycles> stack_peak=<bytes> static_ram=<bytes> resets=<n>
 *       rx_dropped=<uart0>,<uart1> rx_overruns=<uart0>,<uart1> timer1_start=<cycle>  (one line)
 *
 * fault is ok, watchdog, crash, stack or sleep_dead; its text goes to stderr.
 * Exit status: 0 the run ended without a fault, 1 a fault, 2 a usage or load error. */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "spi_bus.h"
#include "at90can128.h"

#define PROG "hexsil-avr-probe"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: " PROG " [options] ELF\n"
            "  --us N              simulated run time in microseconds (default 100000)\n"
            "  --f-cpu HZ          CPU clock (default 16000000)\n"
            "  --adc CH=MV         ADC input CH (0-7) at MV millivolts (repeatable)\n"
            "  --aref MV           AREF in millivolts (default 3300)\n"
            "  --avcc MV           AVCC in millivolts (default 5000)\n"
            "  --rx UART:HEX@US    inject the bytes HEX (e.g. 48656c6c6f) into USART 0 or 1, the\n"
            "                      first start bit at US microseconds, back to back (repeatable)\n"
            "  --eeprom FILE       raw 4096-byte EEPROM image: loaded if it exists, saved at the end\n"
            "  --allow-resets      a watchdog reset is counted, not a fault\n"
            "  --parts ID          the board's SPI parts (hal/sim/spi_parts.h) for board id ID (1: gyro,\n"
            "                      MPU-6000 CS PB0, MS5611 CS PG1; strap PA0, PA1), powered on at 0\n"
            "  --prom HEX          the MS5611's eight PROM words (32 hex digits, word 0 first)\n"
            "  --imu A,B,...       the seven MPU-6000 data words (decimal, 0-65535)\n"
            "  --baro D1,D2        the MS5611's D1 and D2 (decimal, 24-bit)\n"
            "  --alive MASK        the parts that answer (bit 0 MPU-6000, bit 1 MS5611; default 3)\n"
            "exit status: 0 no fault, 1 fault, 2 usage or load error\n");
}

static void die_usage(const char *fmt, const char *arg)
{
    fprintf(stderr, PROG ": error: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see --help)\n");
    exit(2);
}

static int parse_u64(const char *s, uint64_t *out)
{
    char *end;
    if (!s || !*s || *s == '-')
        return -1;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno || *end)
        return -1;
    *out = v;
    return 0;
}

static int parse_u32(const char *s, uint32_t *out)
{
    uint64_t v;
    if (parse_u64(s, &v) || v > UINT32_MAX)
        return -1;
    *out = (uint32_t)v;
    return 0;
}

struct rx_spec {
    int uart;
    uint64_t us;
    uint8_t *bytes;
    size_t n;
};

static int hexval(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

static int parse_rx(const char *s, struct rx_spec *r)
{
    /* UART:HEXBYTES@US */
    if ((s[0] != '0' && s[0] != '1') || s[1] != ':')
        return -1;
    r->uart = s[0] - '0';
    const char *hex = s + 2, *at = strchr(hex, '@');
    if (!at || at == hex || (at - hex) % 2)
        return -1;
    r->n = (size_t)(at - hex) / 2;
    r->bytes = malloc(r->n);
    if (!r->bytes)
        return -1;
    for (size_t i = 0; i < r->n; i++) {
        int hi = hexval(hex[2 * i]), lo = hexval(hex[2 * i + 1]);
        if (hi < 0 || lo < 0)
            return -1;
        r->bytes[i] = (uint8_t)(hi << 4 | lo);
    }
    return parse_u64(at + 1, &r->us);
}

static void on_pwm(void *ctx, int ch, int level, uint64_t cycle)
{
    (void)ctx;
    printf("pwm %d %d %" PRIu64 "\n", ch, level, cycle);
}

static void on_tx(void *ctx, int uart, uint8_t b, uint64_t done)
{
    (void)ctx;
    printf("tx %d %u %" PRIu64 "\n", uart, b, done);
}

static void on_gpior0(void *ctx, uint8_t v, uint64_t cycle)
{
    (void)ctx;
    printf("gpior0 %u %" PRIu64 "\n", v, cycle);
}

static void on_adc(void *ctx, int ch, uint64_t cycle)
{
    (void)ctx;
    printf("adc %d %" PRIu64 "\n", ch, cycle);
}

static void on_watchdog(void *ctx, uint32_t pc, uint64_t cycle)
{
    (void)ctx;
    printf("reset watchdog 0x%04" PRIx32 " %" PRIu64 "\n", pc, cycle);
}

static void on_spi(void *ctx, int part, uint8_t mosi, uint8_t miso, uint64_t start, uint64_t end, uint32_t sck)
{
    (void)ctx;
    printf("spi %d %u %u %" PRIu64 " %" PRIu64 " %" PRIu32 "\n", part, mosi, miso, start, end, sck);
}

static int parse_list(const char *s, uint32_t *out, int n)
{
    for (int i = 0; i < n; i++) {
        char *end;
        if (!s || *s < '0' || *s > '9')
            return -1;
        errno = 0;
        unsigned long v = strtoul(s, &end, 10);
        if (errno || v > 0xFFFFFFFFul)
            return -1;
        out[i] = (uint32_t)v;
        if (i + 1 < n) {
            if (*end != ',')
                return -1;
            s = end + 1;
        } else if (*end) {
            return -1;
        }
    }
    return 0;
}

static int cmp_rx(const void *a, const void *b)
{
    const struct rx_spec *x = a, *y = b;
    return x->us < y->us ? -1 : x->us > y->us ? 1 : 0;
}

int main(int argc, char **argv)
{
    emu_config_t cfg = {0};
    uint64_t run_us = 100000;
    uint32_t adc_mv[8] = {0};
    int allow_resets = 0;
    struct rx_spec *rx = NULL;
    size_t nrx = 0;
    int parts = -1;
    uint16_t prom[8] = {0};
    uint16_t imu[7] = {0};
    uint32_t baro[2] = {0}, alive = 3;

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--allow-resets")) {
            allow_resets = 1;
        } else if (!strcmp(a, "--us")) {
            if (parse_u64(v, &run_us))
                die_usage("--us wants a number of microseconds, got '%s'", v ? v : "");
            i++;
        } else if (!strcmp(a, "--f-cpu")) {
            if (parse_u32(v, &cfg.f_cpu) || cfg.f_cpu < 1000000)
                die_usage("--f-cpu wants a clock in Hz (at least 1000000), got '%s'", v ? v : "");
            i++;
        } else if (!strcmp(a, "--aref")) {
            if (parse_u32(v, &cfg.aref_mv) || !cfg.aref_mv)
                die_usage("--aref wants millivolts, got '%s'", v ? v : "");
            i++;
        } else if (!strcmp(a, "--avcc")) {
            if (parse_u32(v, &cfg.avcc_mv) || !cfg.avcc_mv)
                die_usage("--avcc wants millivolts, got '%s'", v ? v : "");
            i++;
        } else if (!strcmp(a, "--adc")) {
            uint32_t mv;
            if (!v || v[0] < '0' || v[0] > '7' || v[1] != '=' || parse_u32(v + 2, &mv) || mv > 65535)
                die_usage("--adc wants CH=MV with CH 0-7 and MV 0-65535, got '%s'", v ? v : "");
            adc_mv[v[0] - '0'] = mv;
            i++;
        } else if (!strcmp(a, "--rx")) {
            struct rx_spec r = {0};
            if (!v || parse_rx(v, &r))
                die_usage("--rx wants UART:HEXBYTES@US (e.g. 0:4142@1000), got '%s'", v ? v : "");
            struct rx_spec *n = realloc(rx, (nrx + 1) * sizeof *rx);
            if (!n)
                die_usage("out of memory at '%s'", v);
            rx = n;
            rx[nrx++] = r;
            i++;
        } else if (!strcmp(a, "--parts")) {
            uint32_t id;
            if (parse_u32(v, &id) || id > 3)
                die_usage("--parts wants a board id 0-3, got '%s'", v ? v : "");
            parts = (int)id;
            i++;
        } else if (!strcmp(a, "--prom")) {
            if (!v || strlen(v) != 32)
                die_usage("--prom wants 32 hex digits, got '%s'", v ? v : "");
            for (int k = 0; k < 32; k++) {
                int h = hexval(v[k]);
                if (h < 0)
                    die_usage("--prom wants 32 hex digits, got '%s'", v);
                prom[k / 4] = (uint16_t)(prom[k / 4] << 4 | h);
            }
            i++;
        } else if (!strcmp(a, "--imu")) {
            uint32_t w[7];
            if (parse_list(v, w, 7))
                die_usage("--imu wants seven words A,B,C,D,E,F,G, got '%s'", v ? v : "");
            for (int k = 0; k < 7; k++)
                imu[k] = (uint16_t)w[k];
            i++;
        } else if (!strcmp(a, "--baro")) {
            if (parse_list(v, baro, 2))
                die_usage("--baro wants D1,D2, got '%s'", v ? v : "");
            i++;
        } else if (!strcmp(a, "--alive")) {
            if (parse_u32(v, &alive) || alive > 3)
                die_usage("--alive wants a mask 0-3, got '%s'", v ? v : "");
            i++;
        } else if (!strcmp(a, "--eeprom")) {
            if (!v || !*v)
                die_usage("--eeprom wants a file name%s", "");
            cfg.eeprom_path = v;
            i++;
        } else if (a[0] == '-' && a[1]) {
            die_usage("unknown option '%s'", a);
        } else if (cfg.elf_path) {
            die_usage("one ELF only: '%s' is a second one", a);
        } else {
            cfg.elf_path = a;
        }
    }
    if (!cfg.elf_path)
        die_usage("no ELF given%s", "");

    static char outbuf[1 << 16];
    setvbuf(stdout, outbuf, _IOFBF, sizeof outbuf);

    emu_hooks_t hooks = {.pwm_edge = on_pwm, .uart_tx = on_tx, .gpior0 = on_gpior0, .adc_start = on_adc,
                         .watchdog = on_watchdog};
    char err[512];
    emu_t *e = emu_open(&cfg, &hooks, err, sizeof err);
    if (!e) {
        fprintf(stderr, PROG ": error: %s\n", err);
        return 2;
    }
    emu_allow_resets(e, allow_resets);
    if (parts >= 0) {
        const spi_bus_pin_t cs[SPI_PARTS_COUNT] = {{'B', 0}, {'G', 1}}, strap[2] = {{'A', 0}, {'A', 1}};
        if (spi_bus_attach(e, cs, strap, (uint8_t)parts)) {
            fprintf(stderr, PROG ": error: the core has no SPI or port for the parts\n");
            return 2;
        }
        spi_bus_set_monitor(on_spi, NULL);
        spi_parts_attach((uint8_t)parts, prom);
        spi_parts_sense(0, imu, baro, (uint8_t)alive);
    }
    for (int ch = 0; ch < 8; ch++)
        emu_set_adc_mv(e, ch, adc_mv[ch]);
    uint32_t f = emu_f_cpu(e);
    if (nrx)
        qsort(rx, nrx, sizeof *rx, cmp_rx);
    for (size_t i = 0; i < nrx; i++) {
        uint64_t start = rx[i].us * f / 1000000u;
        for (size_t k = 0; k < rx[i].n; k++) /* the next ones start at the previous one's end */
            emu_uart_inject(e, rx[i].uart, rx[i].bytes[k], start);
        free(rx[i].bytes);
    }
    free(rx);

    emu_fault_t fault = emu_run_until(e, run_us * f / 1000000u);
    printf("end %" PRIu64 " fault=%s sleep=%" PRIu64 " stack_peak=%u static_ram=%u resets=%" PRIu32
           " rx_dropped=%" PRIu32 ",%" PRIu32 " rx_overruns=%" PRIu32 ",%" PRIu32 " timer1_start=%" PRIu64 "\n",
           emu_cycle(e), emu_fault_name(fault), emu_sleep_cycles(e), emu_stack_peak(e), emu_static_ram(e),
           emu_watchdog_resets(e), emu_uart_rx_dropped(e, 0), emu_uart_rx_dropped(e, 1),
           emu_uart_rx_overruns(e, 0), emu_uart_rx_overruns(e, 1), emu_timer1_start_cycle(e));
    if (parts >= 0) /* the end line's last field, with --parts only */
        printf("spi_early %" PRIu32 "\n", at90can128_spi_early_answers(emu_avr(e)));
    fflush(stdout);
    if (fault)
        fprintf(stderr, PROG ": fault: %s\n", emu_fault_text(e));
    emu_close(e);
    return fault ? 1 : 0;
}
