/* Cycles of one 400 Hz control step on the AVR, measured in simavr: the portable src/ (not
 * main.c) against a do-nothing HAL, with Timer1 counting CPU cycles (clk/1) around each step.
 * Built for the ATmega1281 core simavr has (the same AVR5.1 core and cycle timings as the
 * AT90CAN128; only peripherals and vector numbers differ, and none are used here). The
 * result goes out on USART0, which simavr prints. */
#include "app.h"
#include "arming.h"
#include "hal/hal.h"
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdio.h>

static uint32_t fake_us;
void hal_init(void) {}
uint32_t hal_micros(void) { return fake_us; }
void hal_pwm_write(const uint16_t p[HAL_MOTORS]) { (void)p; }
uint16_t hal_adc_read(uint8_t ch) { return ch == 2 ? 409 : (uint16_t)(511 + (fake_us / 2500) % 2); }
uint16_t hal_uart_read(uint8_t *buf, uint16_t max) { (void)buf; (void)max; return 0; }
uint16_t hal_uart_write(const uint8_t *buf, uint16_t len) { (void)buf; return len; }
uint16_t hal_uart_tx_free(void) { return 255; }
uint16_t hal_uart_available(void) { return 0; }
/* the GPS's UART: no receiver on the bench */
void hal_gps_uart_begin(uint32_t baud) { (void)baud; }
uint16_t hal_gps_uart_read(uint8_t *buf, uint16_t max) { (void)buf; (void)max; return 0; }
uint16_t hal_gps_uart_available(void) { return 0; }
uint16_t hal_gps_uart_write(const uint8_t *buf, uint16_t len) { (void)buf; return len; }
uint16_t hal_gps_uart_tx_free(void) { return HAL_GPS_TX_RING; }
uint32_t hal_uart_baud(void) { return 57600; }
uint8_t hal_frame_mode(void) { return 0; }
uint8_t hal_vert_mode(void) { return 0; }
uint32_t hal_clock_hz(void) { return 16000000UL; }
uint8_t hal_clock_ok(void) { return 1; }
void hal_watchdog_kick(void) {}
void hal_reboot(void) {}
/* an erased EEPROM: the parameters' defaults */
uint8_t hal_eeprom_ready(void) { return 1; }
void hal_eeprom_read(uint16_t addr, uint8_t *buf, uint16_t n) { (void)addr; for (uint16_t i = 0; i < n; i++) buf[i] = 0xFF; }
void hal_eeprom_write_byte(uint16_t addr, uint8_t value) { (void)addr; (void)value; }
void hal_debug_mark(uint8_t what) { (void)what; }
/* no SPI parts on the bench: a part that is not there reads 0xFF */
void hal_spi_begin(uint8_t device, uint8_t speed) { (void)device; (void)speed; }
uint8_t hal_spi_transfer(uint8_t out) { (void)out; return 0xFF; }
void hal_spi_read(uint8_t *in, uint8_t n) { while (n--) *in++ = 0xFF; }
void hal_spi_end(void) {}
uint8_t hal_board_id(void) { return FW_BOARD_ID; }
void hal_wait(uint32_t wake_us) { (void)wake_us; }

static void out(const char *s)
{
    while (*s) {
        while (!(UCSR0A & _BV(UDRE0))) {
        }
        UDR0 = (uint8_t)*s++;
    }
}

int main(void)
{
    char line[96];
    UCSR0B = _BV(TXEN0);
    app_init();
    fc_t *fc = app_state();
    fc->phase = PHASE_FLYING;
    TCCR1A = 0;
    TCCR1B = _BV(CS10); /* clk/1: TCNT1 counts cycles */
    uint32_t total = 0, worst = 0;
    const uint16_t n = 800; /* two simulated seconds, a key held for half of them */
    for (uint16_t i = 0; i < n; i++) {
        fake_us += 2500;
        fc->now_us = fake_us;
        fc->in_axis[1] = (int16_t)((i / 200) % 2 ? 1000 : 0);
        uint16_t t0 = TCNT1;
        app_control_tick(fc);
        uint16_t dt = (uint16_t)(TCNT1 - t0);
        total += dt;
        if (dt > worst) worst = dt;
    }
    snprintf(line, sizeof line, "avr control step: mean %lu cycles, worst %lu, over %u steps\n",
             (unsigned long)(total / n), (unsigned long)worst, n);
    out(line);
    while (!(UCSR0A & _BV(TXC0))) {
    }
    cli();
    sleep_cpu(); /* simavr ends the run on sleep with interrupts off */
    for (;;) {
    }
}
