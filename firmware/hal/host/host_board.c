#include "host_board.h"
#include "hal/hal.h"
#include "../../src/generated/fw_config.h"
#include <string.h>

#define RX_CAP 4096
#define TX_CAP 256 /* as the AVR build's TX ring */

static uint64_t now_us, last_shift_us;
static uint16_t adc[HOST_ADC_CHANNELS];
static uint16_t pwm[HAL_MOTORS];
static uint8_t rx[RX_CAP];
static uint16_t rx_len, rx_pos;
static uint8_t tx[TX_CAP];
static uint16_t tx_len;
static uint32_t baud = FW_DEFAULT_BAUD;
static uint8_t frame_mode = FW_DEFAULT_FRAME_MODE;
static uint64_t tx_credit_bits; /* bit-times x 1e6 the shifter has had */

void host_board_configure(uint32_t b, uint8_t mode)
{
    baud = b;
    frame_mode = mode;
    now_us = last_shift_us = 0;
    rx_len = rx_pos = tx_len = 0;
    tx_credit_bits = 0;
    memset(adc, 0, sizeof adc);
}

uint16_t host_board_input(uint64_t time_us, const uint16_t a[HOST_ADC_CHANNELS], const uint8_t *data, uint16_t n)
{
    now_us = time_us;
    memcpy(adc, a, sizeof adc);
    if ((uint32_t)rx_len + n > RX_CAP) n = (uint16_t)(RX_CAP - rx_len); /* UART overrun: drop */
    if (n) memcpy(rx + rx_len, data, n);
    rx_len = (uint16_t)(rx_len + n);
    return n;
}

uint16_t host_board_output(uint32_t app_wake_us, uint8_t *out, uint16_t max, uint64_t *wake_us)
{
    /* shift out what the UART has had time to send since last time (10 bits a byte) */
    tx_credit_bits += (now_us - last_shift_us) * baud;
    last_shift_us = now_us;
    uint64_t can = tx_credit_bits / 10000000ULL;
    uint16_t n = (uint16_t)(can < tx_len ? can : tx_len);
    if (n > max) n = max;
    if (tx_len == 0) tx_credit_bits = 0; /* an idle line banks no credit */
    else tx_credit_bits -= (uint64_t)n * 10000000ULL;
    uint64_t wake = (now_us & ~0xFFFFFFFFULL) | app_wake_us;
    if (wake < now_us) wake += 1ULL << 32;
    if (n) memcpy(out, tx, n);
    memmove(tx, tx + n, (size_t)(tx_len - n));
    tx_len = (uint16_t)(tx_len - n);
    *wake_us = wake;
    return n;
}

uint64_t host_board_time(void) { return now_us; }
const uint16_t *host_board_pwm(void) { return pwm; }

uint32_t hal_micros(void) { return (uint32_t)now_us; }

void hal_pwm_write(const uint16_t pulse_halfus[HAL_MOTORS]) { memcpy(pwm, pulse_halfus, sizeof pwm); }

uint16_t hal_adc_read(uint8_t channel) { return channel < HOST_ADC_CHANNELS ? adc[channel] : 0; }

uint16_t hal_uart_read(uint8_t *buf, uint16_t max)
{
    uint16_t n = (uint16_t)(rx_len - rx_pos);
    if (n > max) n = max;
    if (n) memcpy(buf, rx + rx_pos, n);
    rx_pos = (uint16_t)(rx_pos + n);
    if (rx_pos == rx_len) rx_pos = rx_len = 0;
    return n;
}

uint16_t hal_uart_tx_free(void) { return (uint16_t)(TX_CAP - tx_len); }

uint16_t hal_uart_write(const uint8_t *buf, uint16_t len)
{
    uint16_t n = len < hal_uart_tx_free() ? len : hal_uart_tx_free();
    if (n) memcpy(tx + tx_len, buf, n);
    tx_len = (uint16_t)(tx_len + n);
    return n;
}

uint32_t hal_uart_baud(void) { return baud; }
uint8_t hal_frame_mode(void) { return frame_mode; }
void hal_watchdog_kick(void) {}
