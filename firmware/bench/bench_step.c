/* Host cost of one 400 Hz control step, flying, with telemetry: links the portable src/
 * (not main.c) against a do-nothing HAL. Wall-clock time is read here, in a benchmark only. */
#define _POSIX_C_SOURCE 200809L
#include "app.h"
#include "arming.h"
#include "hal/hal.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static uint32_t fake_us;
static volatile uint16_t sink;
void hal_init(void) {}
uint32_t hal_micros(void) { return fake_us; }
void hal_pwm_write(const uint16_t p[HAL_MOTORS]) { sink = p[0]; }
uint16_t hal_adc_read(uint8_t ch) { return ch == 2 ? 409 : 512; }
uint16_t hal_uart_read(uint8_t *buf, uint16_t max) { (void)buf; (void)max; return 0; }
uint16_t hal_uart_write(const uint8_t *buf, uint16_t len) { sink = buf[0]; return len; }
uint16_t hal_uart_tx_free(void) { return 255; }
uint16_t hal_uart_available(void) { return 0; }
/* the GPS's UART: no receiver on the bench */
void hal_gps_uart_begin(uint32_t baud) { (void)baud; }
uint16_t hal_gps_uart_read(uint8_t *buf, uint16_t max) { (void)buf; (void)max; return 0; }
uint16_t hal_gps_uart_available(void) { return 0; }
uint16_t hal_gps_uart_write(const uint8_t *buf, uint16_t len) { (void)buf; return len; }
uint16_t hal_gps_uart_tx_free(void) { return HAL_GPS_TX_RING; }
uint32_t hal_cycles(void) { return 0; }
void hal_cycles_model(uint16_t n) { (void)n; }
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

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void)
{
    app_init();
    fc_t *fc = app_state();
    fc->phase = PHASE_FLYING;
    fc->link_ever = 0;
    enum { N = 200000, RUNS = 7 };
    double ns[RUNS];
    for (int r = 0; r < RUNS; r++) {
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        for (int i = 0; i < N; i++) {
            fake_us += 2500;
            fc->now_us = fake_us;
            fc->in_axis[1] = (int16_t)((i / 400) % 2 ? 1000 : 0); /* a key every other second */
            app_control_tick(fc);
        }
        clock_gettime(CLOCK_MONOTONIC, &b);
        ns[r] = ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / N;
    }
    qsort(ns, RUNS, sizeof ns[0], cmp);
    printf("firmware host control step: %.0f ns median of %d runs x %d steps (flying, telemetry on)\n", ns[RUNS / 2], RUNS, N);
    return 0;
}
