/* The host board: a process driven by the plant over the lockstep protocol on stdin/stdout.
 * Time, ADC values and received bytes come in each frame; PWM and sent bytes go back. The
 * UART shifts bytes out at the configured baud, in simulated time, as the real one does. */
#include "hal/hal.h"
#include "../../../protocol/lockstep.h"
#include "../../src/generated/fw_config.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define RX_CAP 4096
#define TX_CAP 256 /* as the AVR build's TX ring */

static uint64_t now_us;
static uint16_t adc[LOCKSTEP_ADC_CHANNELS];
static uint16_t pwm[HAL_MOTORS];
static uint8_t rx[RX_CAP];
static uint16_t rx_len, rx_pos;
static uint8_t tx[TX_CAP];
static uint16_t tx_len;
static uint32_t baud = FW_DEFAULT_BAUD;
static uint8_t frame_mode = FW_DEFAULT_FRAME_MODE;
static uint32_t seq;
static uint8_t reply_due;
static uint64_t tx_credit_bits; /* bit times available to the UART shifter */
static uint64_t last_time_us;

static void die(int status, const char *why)
{
    fprintf(stderr, "hexsil-fw: %s\n", why);
    exit(status);
}

static void read_exact(uint8_t *p, size_t n)
{
    while (n) {
        ssize_t r = read(0, p, n);
        if (r == 0) exit(0); /* the plant went away: nothing left to do */
        if (r < 0) die(LOCKSTEP_EXIT_IO, "read from the plant failed");
        p += r;
        n -= (size_t)r;
    }
}

static void write_exact(const uint8_t *p, size_t n)
{
    while (n) {
        ssize_t w = write(1, p, n);
        if (w <= 0) die(LOCKSTEP_EXIT_IO, "write to the plant failed");
        p += w;
        n -= (size_t)w;
    }
}

static void put16(uint8_t *p, uint16_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }
static void put32(uint8_t *p, uint32_t v) { put16(p, (uint16_t)v); put16(p + 2, (uint16_t)(v >> 16)); }
static void put64(uint8_t *p, uint64_t v) { put32(p, (uint32_t)v); put32(p + 4, (uint32_t)(v >> 32)); }
static uint16_t get16(const uint8_t *p) { return (uint16_t)(p[0] | (p[1] << 8)); }
static uint32_t get32(const uint8_t *p) { return get16(p) | ((uint32_t)get16(p + 2) << 16); }
static uint64_t get64(const uint8_t *p) { return get32(p) | ((uint64_t)get32(p + 4) << 32); }

static void reply(uint16_t type, uint64_t wake, const uint8_t *data, uint16_t n)
{
    static uint8_t out[LOCKSTEP_REPLY_HEADER + LOCKSTEP_MAX_BYTES];
    put32(out, LOCKSTEP_MAGIC);
    put16(out + 4, LOCKSTEP_VERSION);
    put16(out + 6, type);
    put32(out + 8, seq);
    put64(out + 12, now_us);
    put64(out + 20, wake);
    for (int i = 0; i < HAL_MOTORS; i++) put16(out + 28 + 2 * i, pwm[i]);
    put16(out + 40, n);
    if (n) memcpy(out + LOCKSTEP_REPLY_HEADER, data, n);
    write_exact(out, LOCKSTEP_REPLY_HEADER + (size_t)n);
}

static void error_reply(int status, const char *why)
{
    reply(LOCKSTEP_ERROR, 0, (const uint8_t *)why, (uint16_t)strlen(why));
    die(status, why);
}

static void parse_hello(const uint8_t *p, uint16_t n)
{
    char text[256];
    size_t len = n < sizeof text - 1 ? n : sizeof text - 1;
    memcpy(text, p, len);
    text[len] = 0;
    for (char *tok = strtok(text, " "); tok; tok = strtok(NULL, " ")) {
        if (strncmp(tok, "baud=", 5) == 0) {
            long b = strtol(tok + 5, NULL, 10);
            if (b < 1200 || b > 1000000) error_reply(LOCKSTEP_EXIT_VERSION, "HELLO: baud out of range 1200..1000000");
            baud = (uint32_t)b;
        } else if (strcmp(tok, "frame=x") == 0) {
            frame_mode = 0;
        } else if (strcmp(tok, "frame=plus") == 0) {
            frame_mode = 1;
        } /* unknown keys are ignored: newer plants may say more */
    }
}

/* Read one request; returns its type. */
static uint16_t next_request(void)
{
    uint8_t h[LOCKSTEP_REQ_HEADER];
    read_exact(h, sizeof h);
    if (get32(h) != LOCKSTEP_MAGIC) error_reply(LOCKSTEP_EXIT_VERSION, "bad magic: not a lockstep frame");
    if (get16(h + 4) != LOCKSTEP_VERSION) error_reply(LOCKSTEP_EXIT_VERSION, "lockstep version mismatch: firmware speaks 1");
    uint16_t type = get16(h + 6);
    uint32_t s = get32(h + 8);
    uint64_t t = get64(h + 12);
    uint16_t n = get16(h + 36);
    if (n > LOCKSTEP_MAX_BYTES) error_reply(LOCKSTEP_EXIT_SEQUENCE, "request payload too long");
    uint8_t payload[LOCKSTEP_MAX_BYTES];
    read_exact(payload, n);
    if (type == LOCKSTEP_BYE) exit(0);
    if (type == LOCKSTEP_HELLO) {
        if (s != 0) error_reply(LOCKSTEP_EXIT_SEQUENCE, "HELLO must have seq 0");
        seq = 0;
        parse_hello(payload, n);
    } else if (type == LOCKSTEP_STEP) {
        if (s != seq + 1) {
            seq = s;
            error_reply(LOCKSTEP_EXIT_SEQUENCE, "frame lost or repeated (seq gap)");
        }
        seq = s;
        if (t < now_us) error_reply(LOCKSTEP_EXIT_SEQUENCE, "time went back");
        if ((size_t)rx_len + n > RX_CAP) n = (uint16_t)(RX_CAP - rx_len); /* UART overrun: drop */
        memcpy(rx + rx_len, payload, n);
        rx_len = (uint16_t)(rx_len + n);
    } else {
        error_reply(LOCKSTEP_EXIT_SEQUENCE, "unknown request type");
    }
    now_us = t;
    for (int i = 0; i < LOCKSTEP_ADC_CHANNELS; i++) adc[i] = get16(h + 20 + 2 * i);
    return type;
}

void hal_init(void)
{
    if (next_request() != LOCKSTEP_HELLO) error_reply(LOCKSTEP_EXIT_SEQUENCE, "first request must be HELLO");
    last_time_us = now_us;
    reply(LOCKSTEP_HELLO_ACK, now_us, NULL, 0);
}

uint32_t hal_micros(void) { return (uint32_t)now_us; }

void hal_pwm_write(const uint16_t pulse_halfus[HAL_MOTORS]) { memcpy(pwm, pulse_halfus, sizeof pwm); }

uint16_t hal_adc_read(uint8_t channel) { return channel < LOCKSTEP_ADC_CHANNELS ? adc[channel] : 0; }

uint16_t hal_uart_read(uint8_t *buf, uint16_t max)
{
    uint16_t n = (uint16_t)(rx_len - rx_pos);
    if (n > max) n = max;
    memcpy(buf, rx + rx_pos, n);
    rx_pos = (uint16_t)(rx_pos + n);
    if (rx_pos == rx_len) rx_pos = rx_len = 0;
    return n;
}

uint16_t hal_uart_tx_free(void) { return (uint16_t)(TX_CAP - tx_len); }

uint16_t hal_uart_write(const uint8_t *buf, uint16_t len)
{
    uint16_t n = len < hal_uart_tx_free() ? len : hal_uart_tx_free();
    memcpy(tx + tx_len, buf, n);
    tx_len = (uint16_t)(tx_len + n);
    return n;
}

uint32_t hal_uart_baud(void) { return baud; }
uint8_t hal_frame_mode(void) { return frame_mode; }
void hal_watchdog_kick(void) {}

void hal_wait(uint32_t wake_us)
{
    /* shift out what the UART has had time to send since the last frame (10 bits a byte) */
    tx_credit_bits += (now_us - last_time_us) * baud;
    last_time_us = now_us;
    uint64_t can = tx_credit_bits / 10000000ULL;
    uint16_t n = (uint16_t)(can < tx_len ? can : tx_len);
    if (tx_len == 0) tx_credit_bits = 0; /* an idle line banks no credit */
    else tx_credit_bits -= (uint64_t)n * 10000000ULL;
    uint64_t wake = (now_us & ~0xFFFFFFFFULL) | wake_us;
    if (wake < now_us) wake += 1ULL << 32;
    if (n < tx_len) { /* bytes still queued: come back when the next has shifted out */
        uint64_t next = now_us + (10000000ULL - tx_credit_bits + baud - 1) / baud;
        if (next < wake) wake = next;
    }
    if (reply_due) { /* answer the STEP we ran to; the very first wait has none */
        reply(LOCKSTEP_STEP_ACK, wake, tx, n);
        memmove(tx, tx + n, (size_t)(tx_len - n));
        tx_len = (uint16_t)(tx_len - n);
    }
    next_request();
    reply_due = 1;
}
