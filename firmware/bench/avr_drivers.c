/* The gyro board's drivers on the AVR core with a modelled bus (make avr-bench-drivers): the
 * cycles of the MPU-6000's steps in the fast loop and of the MS5611's task, until the emulated
 * parts (hal/sim/) measure them in the real ELF. The bus model answers as the parts would, and
 * each byte waits its SCK time as SPIF would: 16 cycles at 8 MHz, 128 at 1 MHz. */
#include "app.h"
#include "hal/hal.h"
#include "mpu6000.h"
#include "ms5611.h"
#include "ms5611_calc.h"
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdio.h>
#include <string.h>

static uint32_t fake_us;
void hal_init(void) {}
uint32_t hal_micros(void) { return fake_us; }
void hal_pwm_write(const uint16_t p[HAL_MOTORS]) { (void)p; }
uint16_t hal_adc_read(uint8_t ch) { return ch == 2 ? 409 : 511; }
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
uint32_t hal_cycles(void) { return 0; }
void hal_cycles_model(uint16_t n) { (void)n; }
void hal_watchdog_kick(void) {}
void hal_reboot(void) {}
uint8_t hal_eeprom_ready(void) { return 1; }
void hal_eeprom_read(uint16_t addr, uint8_t *buf, uint16_t n) { (void)addr; for (uint16_t i = 0; i < n; i++) buf[i] = 0xFF; }
void hal_eeprom_write_byte(uint16_t addr, uint8_t value) { (void)addr; (void)value; }
void hal_debug_mark(uint8_t what) { (void)what; }
void hal_wait(uint32_t wake_us) { (void)wake_us; }
uint8_t hal_board_id(void) { return FW_BOARD_ID; }

/* the bus model: the datasheet's example PROM (MS5611-01BA03, its CRC put in), and a register file */
static uint16_t prom[8] = {0x0000, 40127, 36924, 23317, 23282, 33464, 28312, 0x0000};
static uint8_t regs[128], dev, nbyte, addr, cmd_last, speed_fast;
static uint16_t sample;

void hal_spi_begin(uint8_t device, uint8_t speed)
{
    dev = device;
    nbyte = 0;
    speed_fast = speed == HAL_SPI_FAST;
}
void hal_spi_end(void) {}

static uint8_t mpu_byte(uint8_t out)
{
    if (nbyte == 0) {
        addr = out;
        return 0xFF;
    }
    uint8_t reg = (uint8_t)((addr & 0x7F) + nbyte - 1);
    if (!(addr & 0x80)) {
        regs[reg & 0x7F] = out;
        return 0xFF;
    }
    if (reg == 0x75) return 0x68;
    if (reg >= 0x3B && reg <= 0x48) return (uint8_t)(sample * 7 + reg); /* a sample that changes */
    return regs[reg & 0x7F];
}

static uint8_t baro_byte(uint8_t out)
{
    if (nbyte == 0) {
        if (out != 0x00) cmd_last = out;
        addr = out;
        return 0xFE;
    }
    if (addr >= 0xA0 && addr <= 0xAE) {
        uint16_t w = prom[(addr - 0xA0) / 2];
        return nbyte == 1 ? (uint8_t)(w >> 8) : (uint8_t)w;
    }
    if (addr == 0x00) { /* the conversion the command before started: D1 or D2 of the example */
        static uint32_t d1 = 9085466UL;
        if (nbyte == 1 && cmd_last == 0x48) d1 ^= 1; /* a live part's noise: D1 changes read to read
                                                         (the driver fails one that does not) */
        uint32_t d = cmd_last == 0x48 ? d1 : 8569150UL;
        return (uint8_t)(d >> (8 * (3 - nbyte)));
    }
    return 0;
}

uint8_t hal_spi_transfer(uint8_t out)
{
    uint8_t in = dev == HAL_SPI_MPU6000 ? mpu_byte(out) : baro_byte(out);
    nbyte++;
    /* SPIF's wait: 8 bits at F_CPU/2 or F_CPU/16 (a 4-cycle loop) */
    for (volatile uint8_t k = speed_fast ? 2 : 20; k; k--) {
    }
    return in;
}

void hal_spi_read(uint8_t *in, uint8_t n)
{
    while (n--) *in++ = hal_spi_transfer(0x00);
}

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
    char line[128];
    UCSR0B = _BV(TXEN0);
    prom[7] = (uint16_t)((prom[7] & 0xFFF0u) | ms5611_crc4(prom));
    app_init();
    fc_t *fc = app_state();
    TCCR1A = 0;
    TCCR1B = _BV(CS10); /* clk/1: TCNT1 counts cycles */
    uint16_t mpu_cfg_max = 0, mpu_run_max = 0, baro_max[6] = {0};
    for (uint16_t i = 0; i < 600; i++) {
        fake_us += 2500;
        fc->now_us = fake_us;
        sample++;
        uint8_t running = mpu6000_ready(fc);
        uint16_t t0 = TCNT1;
        mpu6000_step(fc);
        uint16_t dt = (uint16_t)(TCNT1 - t0);
        if (running && dt > mpu_run_max) mpu_run_max = dt;
        if (!running && dt > mpu_cfg_max) mpu_cfg_max = dt;
        if (i % FW_BARO_EVERY_TICKS == 0) {
            uint8_t st = fc->baro.state;
            t0 = TCNT1;
            ms5611_task(fc);
            dt = (uint16_t)(TCNT1 - t0);
            if (st < 6 && dt > baro_max[st]) baro_max[st] = dt;
        }
    }
    /* the model's own cost a byte, to take out: the AVR's polled transfer is ~28 cycles at 8 MHz
     * (16 of SCK, the call, the poll's granularity) and ~140 at 1 MHz (hal/avr/spi_avr.c) */
    uint16_t fast_byte, slow_byte;
    hal_spi_begin(HAL_SPI_MPU6000, HAL_SPI_FAST);
    hal_spi_transfer(0x3B | 0x80);
    uint16_t t0 = TCNT1;
    for (uint8_t k = 0; k < 14; k++) hal_spi_transfer(0);
    fast_byte = (uint16_t)((TCNT1 - t0) / 14);
    hal_spi_begin(HAL_SPI_MPU6000, HAL_SPI_SLOW);
    hal_spi_transfer(0x75 | 0x80);
    t0 = TCNT1;
    for (uint8_t k = 0; k < 14; k++) hal_spi_transfer(0);
    slow_byte = (uint16_t)((TCNT1 - t0) / 14);
    snprintf(line, sizeof line, "model bus byte: %u cycles at 8 MHz, %u at 1 MHz (the AVR's: ~28, ~140)\n", fast_byte, slow_byte);
    out(line);
    snprintf(line, sizeof line, "mpu6000 step: bring-up worst %u cycles, burst worst %u; ready %u fail %u\n", mpu_cfg_max,
             mpu_run_max, mpu6000_ready(fc), fc->mpu.fail);
    out(line);
    snprintf(line, sizeof line, "ms5611 task: reset %u, prom %u, check %u, d2 %u, d1 %u cycles; P %ld Pa, T %d cdegC, fail %u\n",
             baro_max[0], baro_max[1], baro_max[2], baro_max[3], baro_max[4], (long)fc->baro.press_pa, fc->baro.temp_cdeg,
             fc->baro.fail);
    out(line);
    while (!(UCSR0A & _BV(TXC0))) {
    }
    cli();
    sleep_cpu(); /* simavr ends the run on sleep with interrupts off */
    for (;;) {
    }
}
