/* The simulated board behind both host HALs (the lockstep process and the in-process
 * library). It models what the AT90CAN128 board does with time, so that the host build and
 * the real ELF in the emulator (firmware/emulator/board.c) fly the same flight:
 *  - the UART at its real, UBRR-quantised rate (hal/uart_rate.h), bytes on the line one frame
 *    time each, received bytes timed by uart_timing.h;
 *  - the PWM timers' double-buffered compare registers: a width written during a frame is
 *    output from the next frame on (the reply carries the frame in progress);
 *  - ADC inputs held from one lockstep frame to the next;
 *  - a reboot (hal_reboot) as the AVR's watchdog does it: the firmware stops, the outputs hold
 *    until the watchdog resets the board WDT_REBOOT_US later, then no pulse, and the firmware
 *    starts again from app_init at the first control tick after the reset, its clock 0 there. */
#include "hal/host/host_board.h"
#include "hal/hal.h"
#include "hal/uart_rate.h"
#include "hal/sim/uart_timing.h"
#include "hal/sim/spi_parts.h"
#include "hal/host/spi_host.h"
#include "hal/host/gps_host.h"
#include "generated/fw_config.h"
#include <stdio.h>
#include <string.h>

#define RX_CAP 4096
#define TX_RING 255   /* the AVR build's TX ring holds 255 bytes (hal/avr/uart_avr.c) */
#define TX_CAP 16384  /* the ring, UDR, the shifter, and what has left but the plant has not taken yet */
#define PWM_FRAME_US FW_CONTROL_DT_US /* Timer1/3 frame (hal/avr/board.h: 400 Hz, the control rate) */
/* WDTO_15MS, the shortest period: 16K cycles of the 1 MHz watchdog oscillator (its nominal rate,
 * as the emulated part times it; the datasheet's typical 16.3 ms at 5 V) */
#define WDT_REBOOT_US 16384U

static uint64_t now_us;
static uint64_t boot_us;      /* the simulated time this boot began: hal_micros() counts from it */
static uint32_t model_cycles; /* hal.h: the modelled cycle counter, FW_F_CPU / 1e6 cycles a us of the board's clock */
static uint64_t wdt_reset_us; /* hal_reboot: the watchdog resets the board at this time (0: not asked) */
static uint16_t adc[HOST_ADC_CHANNELS];
_Static_assert(HOST_ADC_CHANNELS == LOCKSTEP_ADC_CHANNELS, "the board's ADC channels are the request's");
_Static_assert(HAL_MOTORS == LOCKSTEP_PWM_CHANNELS, "the board's PWM outputs are the reply's");
static uint16_t pwm_written[HAL_MOTORS], pwm_frame[HAL_MOTORS];
static uint64_t pwm_frame_index;
static uint8_t rx[RX_CAP];
static uint64_t rx_done[RX_CAP];
static uint16_t rx_len, rx_pos;
static uint64_t rx_last_done_ns;
static uint8_t tx[TX_CAP];
static uint64_t tx_done[TX_CAP];
static uint16_t tx_len;
static uint64_t tx_last_done_ns;
static uint32_t baud = FW_DEFAULT_BAUD;
static uint64_t frame_ns;
static uint8_t frame_mode = FW_DEFAULT_FRAME_MODE;
static uint8_t vert_mode = FW_DEFAULT_VERT_MODE;
static uint8_t eeprom[HOST_EEPROM_BYTES];
static const char *eeprom_path;

void host_board_configure(const lockstep_hello_t *h)
{
    baud = h->baud;
    frame_ns = uart_frame_ns(FW_F_CPU, h->baud);
    frame_mode = h->frame_mode;
    vert_mode = h->vert_mode;
    /* the board's SPI parts power on with it (once: a reboot of the AVR leaves them as they are) */
    static const uint16_t no_prom[LOCKSTEP_PROM_WORDS];
    host_board_set_board(h->board_id);
    spi_parts_attach(h->board_id, h->prom_given ? h->prom : no_prom);
    gps_host_attach(h->board_id);
    now_us = boot_us = wdt_reset_us = 0;
    model_cycles = 0;
    rx_len = rx_pos = tx_len = 0;
    rx_last_done_ns = tx_last_done_ns = 0;
    memset(adc, 0, sizeof adc);
    memset(pwm_written, 0, sizeof pwm_written);
    memset(pwm_frame, 0, sizeof pwm_frame); /* the first frame runs before anything is written: no pulse */
    pwm_frame_index = 0;
    memset(eeprom, 0xFF, sizeof eeprom); /* an erased part: the firmware's defaults */
    eeprom_path = NULL;
}

void host_board_eeprom_load(uint16_t addr, const uint8_t *data, uint16_t n)
{
    for (uint16_t i = 0; i < n && (uint32_t)addr + i < HOST_EEPROM_BYTES; i++) eeprom[addr + i] = data[i];
}

int host_board_eeprom_file(const char *path, char *why, unsigned why_len)
{
    FILE *f = fopen(path, "rb");
    if (f) {
        size_t got = fread(eeprom, 1, sizeof eeprom, f);
        int extra = fgetc(f) != EOF;
        fclose(f);
        if (got != sizeof eeprom || extra) {
            snprintf(why, why_len, "EEPROM image %s is not %d bytes (a raw AT90CAN128 EEPROM image)", path, HOST_EEPROM_BYTES);
            memset(eeprom, 0xFF, sizeof eeprom);
            return -1;
        }
    }
    eeprom_path = path;
    return 0;
}

static void eeprom_save(void)
{
    char tmp[4096 + 8];
    if (!eeprom_path || (size_t)snprintf(tmp, sizeof tmp, "%s.tmp", eeprom_path) >= sizeof tmp) return;
    FILE *f = fopen(tmp, "wb");
    int ok = f != NULL;
    if (f) {
        ok = fwrite(eeprom, 1, sizeof eeprom, f) == sizeof eeprom;
        ok = fclose(f) == 0 && ok;
    }
    if (!ok || rename(tmp, eeprom_path) != 0)
        fprintf(stderr, "hexsil-fw: cannot write the EEPROM image %s\n", eeprom_path); /* the flight goes on */
}

uint8_t hal_eeprom_ready(void) { return 1; }

void hal_eeprom_read(uint16_t addr, uint8_t *buf, uint16_t n)
{
    for (uint16_t i = 0; i < n; i++) buf[i] = (uint32_t)addr + i < HOST_EEPROM_BYTES ? eeprom[addr + i] : 0xFF;
}

void hal_eeprom_write_byte(uint16_t addr, uint8_t value)
{
    if (addr >= HOST_EEPROM_BYTES) return;
    eeprom[addr] = value;
    eeprom_save();
}

void host_board_restart(uint64_t time_us)
{
    now_us = boot_us = time_us;
    wdt_reset_us = 0;
    model_cycles = 0;
    rx_len = rx_pos = tx_len = 0; /* what the UART held and what was on its lines: lost */
    rx_last_done_ns = tx_last_done_ns = 0;
    gps_host_restart();
    memset(pwm_written, 0, sizeof pwm_written); /* the pins released: no pulse in this frame */
    memset(pwm_frame, 0, sizeof pwm_frame);
    pwm_frame_index = time_us / PWM_FRAME_US;
}

void hal_reboot(void)
{
    wdt_reset_us = now_us + WDT_REBOOT_US;
    /* interrupts off on the AVR: the ring stops draining; the byte shifting out and the one in
     * UDR still finish. (reboot.c waits until the ring is empty, so this is for the rule's sake) */
    uint16_t keep = 0;
    while (keep < tx_len && tx_done[keep] - frame_ns <= now_us * 1000ULL) keep++; /* begun */
    if (keep < tx_len) keep++;                                                      /* in UDR */
    tx_len = keep;
}

uint8_t host_board_rebooting(void) { return wdt_reset_us != 0; }

uint64_t host_board_boot_due(uint64_t time_us)
{
    if (!wdt_reset_us) return 0;
    uint64_t boot = (wdt_reset_us + PWM_FRAME_US - 1) / PWM_FRAME_US * PWM_FRAME_US; /* the first tick from the reset */
    return time_us >= boot ? boot : 0;
}

uint16_t host_board_input(uint64_t time_us, const lockstep_sense_t *sense, const uint8_t *data, uint16_t n)
{
    now_us = time_us;
    if (wdt_reset_us && time_us >= wdt_reset_us) memset(pwm_written, 0, sizeof pwm_written); /* reset: pins released */
    uint64_t frame = time_us / PWM_FRAME_US;
    if (frame != pwm_frame_index) { /* the compare registers load at the frame's start */
        memcpy(pwm_frame, pwm_written, sizeof pwm_frame);
        pwm_frame_index = frame;
    }
    static const lockstep_sense_t none;
    if (!sense) sense = &none;
    memcpy(adc, sense->adc, sizeof adc);
    spi_parts_sense(time_us * 1000ULL, sense->imu, sense->baro, (uint8_t)sense->parts); /* from now on */
    gps_host_input(time_us, sense);
    if (rx_pos) { /* drop what the firmware has read */
        memmove(rx, rx + rx_pos, (size_t)(rx_len - rx_pos));
        memmove(rx_done, rx_done + rx_pos, (size_t)(rx_len - rx_pos) * sizeof rx_done[0]);
        rx_len = (uint16_t)(rx_len - rx_pos);
        rx_pos = 0;
    }
    if ((uint32_t)rx_len + n > RX_CAP) n = (uint16_t)(RX_CAP - rx_len); /* UART overrun: drop */
    for (uint16_t i = 0; i < n; i++) {
        rx_last_done_ns = uart_rx_done_ns(rx_last_done_ns, time_us * 1000ULL, frame_ns);
        rx[rx_len] = data[i];
        rx_done[rx_len++] = rx_last_done_ns;
    }
    return n;
}

uint16_t host_board_output(uint32_t app_wake_us, uint8_t *out, uint16_t max, uint64_t *wake_us)
{
    /* the bytes whose stop bit has ended by now */
    uint16_t n = 0;
    while (n < tx_len && n < max && tx_done[n] <= now_us * 1000ULL) n++;
    if (n) memcpy(out, tx, n);
    memmove(tx, tx + n, (size_t)(tx_len - n));
    memmove(tx_done, tx_done + n, (size_t)(tx_len - n) * sizeof tx_done[0]);
    tx_len = (uint16_t)(tx_len - n);
    uint64_t since = now_us - boot_us; /* the firmware's clock, widened to 64 bits */
    uint64_t wake = (since & ~0xFFFFFFFFULL) | app_wake_us;
    if (wake < since) wake += 1ULL << 32;
    /* waiting for the watchdog: the next frame, as the emulated board asks for every tick */
    *wake_us = wdt_reset_us ? (now_us / PWM_FRAME_US + 1) * PWM_FRAME_US : boot_us + wake;
    return n;
}

uint64_t host_board_time(void) { return now_us; }
void host_board_out(lockstep_out_t *out)
{
    memset(out, 0, sizeof *out);
    memcpy(out->pulse, pwm_frame, sizeof out->pulse);
    spi_parts_config(out->part_cfg);
}

uint32_t hal_micros(void) { return (uint32_t)(now_us - boot_us); }

void hal_pwm_write(const uint16_t pulse_halfus[HAL_MOTORS]) { memcpy(pwm_written, pulse_halfus, sizeof pwm_written); }

uint16_t hal_adc_read(uint8_t channel) { return channel < HOST_ADC_CHANNELS ? adc[channel] : 0; }

uint16_t hal_uart_available(void)
{
    uint64_t tick_ns = now_us / PWM_FRAME_US * PWM_FRAME_US * 1000ULL;
    uint16_t n = 0;
    while (rx_pos + n < rx_len && rx_done[rx_pos + n] <= tick_ns) n++;
    return n;
}

uint32_t hal_cycles(void)
{
    /* from the tick the firmware works in (the last due by now, as hal_uart_read): a request
     * that comes late runs its tick then, and the model must not count that as the firmware's */
    uint32_t clock = hal_micros() / PWM_FRAME_US * PWM_FRAME_US * (uint32_t)(FW_F_CPU / 1000000UL);
    if ((int32_t)(model_cycles - clock) < 0) model_cycles = clock; /* idle until now */
    return model_cycles;
}
void hal_cycles_model(uint16_t n) { model_cycles = hal_cycles() + n; }

uint16_t hal_uart_read(uint8_t *buf, uint16_t max)
{
    /* the firmware reads at a tick: the last one due by now (a request that comes late runs
     * its tick then, as the AVR ran it on time) */
    uint64_t tick_ns = now_us / PWM_FRAME_US * PWM_FRAME_US * 1000ULL;
    uint16_t n = 0;
    while (n < max && rx_pos < rx_len && rx_done[rx_pos] <= tick_ns) buf[n++] = rx[rx_pos++];
    return n;
}

/* The ring's free room: bytes the shifter has not started, less the one in UDR. */
uint16_t hal_uart_tx_free(void)
{
    uint16_t waiting = 0;
    for (uint16_t i = tx_len; i > 0 && tx_done[i - 1] - frame_ns > now_us * 1000ULL; i--) waiting++;
    if (waiting) waiting--; /* one sits in UDR */
    uint16_t room = (uint16_t)(waiting >= TX_RING ? 0 : TX_RING - waiting);
    /* a plant that skips its wake-ups for seconds leaves sent bytes here: never cut a frame */
    return (uint16_t)(TX_CAP - tx_len < room ? TX_CAP - tx_len : room);
}

uint16_t hal_uart_write(const uint8_t *buf, uint16_t len)
{
    uint16_t room = hal_uart_tx_free();
    uint16_t n = len < room ? len : room;
    if (n > TX_CAP - tx_len) n = (uint16_t)(TX_CAP - tx_len);
    for (uint16_t i = 0; i < n; i++) {
        tx_last_done_ns = uart_tx_done_ns(tx_last_done_ns, now_us * 1000ULL, frame_ns);
        tx[tx_len] = buf[i];
        tx_done[tx_len++] = tx_last_done_ns;
    }
    return n;
}

uint32_t hal_uart_baud(void) { return uart_actual_baud(FW_F_CPU, baud); }
uint8_t hal_frame_mode(void) { return frame_mode; }
uint8_t hal_vert_mode(void) { return vert_mode; }
uint32_t hal_clock_hz(void) { return FW_F_CPU; } /* the nominal clock, as the AVR measures it at 16 MHz */
uint8_t hal_clock_ok(void) { return 1; }
void hal_watchdog_kick(void) {}
void hal_debug_mark(uint8_t what) { (void)what; }
