/* The one door to hardware. Portable code in src/ includes this and nothing board-specific.
 * Two boards stand behind it: hal/avr (the AT90CAN128) and hal/host (a process that speaks
 * the lockstep protocol of protocol/lockstep.md with the plant). */
#ifndef HAL_H
#define HAL_H

#include <stdint.h>

#define HAL_MOTORS 6
#define HAL_ADC_CHANNELS 8

void hal_init(void);

/* Microseconds since start; wraps after 2^32 us. Compare with (int32_t)(a - b). */
uint32_t hal_micros(void);

/* Six ESC pulse widths in 0.5 us steps (940 us = 1880), 400 Hz frames, m1..m6. */
void hal_pwm_write(const uint16_t pulse_halfus[HAL_MOTORS]);

/* 10-bit ADC conversion of one channel. */
uint16_t hal_adc_read(uint8_t channel);

/* The radio UART (XBee). Both never block: read returns what is there, write what fits. */
uint16_t hal_uart_read(uint8_t *buf, uint16_t max);
uint16_t hal_uart_write(const uint8_t *buf, uint16_t len);
uint16_t hal_uart_tx_free(void);
uint32_t hal_uart_baud(void);
/* Received bytes waiting now (that hal_uart_read would return). Counted first thing in a tick,
 * so that a parser that runs later in the tick reads only those: on the AVR more arrive as it
 * runs, which the host board's tick never sees (src/app.c, hal/sim/uart_timing.h). */
uint16_t hal_uart_available(void);

/* The GPS's UART (USART1, the gyro board's u-blox; a board without one: nothing either way).
 * Interrupt-driven rings as the radio's, smaller (HAL_GPS_RX_RING, HAL_GPS_TX_RING bytes): the
 * driver reads every few ticks and writes only its configuration. begin sets the rate (8N1) and
 * empties both rings; until it is called nothing is received. available counts the bytes there
 * at the start of the tick (called first thing in it, as hal_uart_available). */
#define HAL_GPS_RX_RING 63
#define HAL_GPS_TX_RING 31
void hal_gps_uart_begin(uint32_t baud);
uint16_t hal_gps_uart_read(uint8_t *buf, uint16_t max);
uint16_t hal_gps_uart_available(void);
uint16_t hal_gps_uart_write(const uint8_t *buf, uint16_t len);
uint16_t hal_gps_uart_tx_free(void);

/* CPU cycles since start, wrapping at 2^32; compare differences. For the loop statistics
 * (src/scheduler.h) only: nothing decides on it. The AT90CAN128 reads Timer1 (8-cycle steps).
 * The host boards have no CPU to count and model it: the current tick's time (in cycles of
 * FW_F_CPU) plus what hal_cycles_model has spent since, never behind that, so a modelled tick
 * that runs past its period makes the next one start late as a real one would. */
uint32_t hal_cycles(void);
/* The host boards' model: n cycles spent (a piece of work's nominal cost); the AVR ignores it. */
void hal_cycles_model(uint16_t n);

/* The CPU clock the board measured at start, in Hz rounded to 100 kHz, and whether it is the
 * clock the firmware was built for (FW_F_CPU). On a mismatch the AVR board sends no ESC
 * pulses and src/ refuses to unlock. The host boards report the nominal clock. */
uint32_t hal_clock_hz(void);
uint8_t hal_clock_ok(void);

/* 0 = quasi-* (X), 1 = * (+). */
uint8_t hal_frame_mode(void);

/* What keys 7/8 command (protocol/vert_mode.py): 0 = rate, a climb rate, a released key holds
 * the height; 1 = paper, the paper's open-loop collective. */
uint8_t hal_vert_mode(void);

/* The EEPROM (4 KB on the AT90CAN128): the settings block (hal/board_config.h) and the
 * parameters (src/params.h). A read returns at once when the EEPROM is ready; a write takes one
 * byte, only when ready (the part programs a byte for 8.5 ms): nothing here waits. The host
 * boards keep an image in memory (erased at start), and the lockstep process a file too. */
uint8_t hal_eeprom_ready(void);
void hal_eeprom_read(uint16_t addr, uint8_t *buf, uint16_t n);
void hal_eeprom_write_byte(uint16_t addr, uint8_t value);

void hal_watchdog_kick(void);

/* Reboot the board through its watchdog, as a hung loop would be reset, so the firmware starts
 * again from its reset vector (MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN, src/reboot.h). Call it at the
 * start of a control tick with nothing left to send. On the AT90CAN128 it never returns: it
 * marks HAL_MARK_REBOOT, turns interrupts off and waits in the clock check's calibration loop
 * with the watchdog at its shortest period (WDTO_15MS, 16.4 ms), so the next boot measures the
 * clock from that wait without the calibration reset of a power-on (hal/avr/clock_check.c). On
 * the host boards it returns at once and the caller must go straight back to its main loop: the
 * board then holds the firmware as the AVR's loop would (outputs held, nothing received), resets
 * its outputs when the watchdog would bite (16.384 ms later) and starts the firmware from
 * app_init at the first control tick after that (hal/host/host_board.c). The EEPROM keeps its
 * contents across the reboot on every board. */
void hal_reboot(void);

/* The SPI bus (the gyro board's MPU-6000 and MS5611; docs/bring-up.md wires it). One device at a
 * time: begin pulls its chip select low and sets the clock, transfer clocks one byte out and
 * returns the byte that came in (it waits for the transfer's end, SPIF), end pulls the chip
 * select high. A device the board lacks, or one that does not answer, reads 0xFF. */
#define HAL_SPI_MPU6000 0
#define HAL_SPI_MS5611 1
#define HAL_SPI_SLOW 0 /* 1 MHz SCK (F_CPU/16): the MPU-6000's configuration writes (<= 1 MHz) */
#define HAL_SPI_FAST 1 /* 8 MHz SCK (F_CPU/2, SPI2X): data reads, the MS5611 */
void hal_spi_begin(uint8_t device, uint8_t speed);
uint8_t hal_spi_transfer(uint8_t out);
/* n bytes in (n >= 1) while 0x00 goes out: a burst read, each byte's transfer started as soon as
 * the last one ends (on the AVR the store of one overlaps the next's clocking) */
void hal_spi_read(uint8_t *in, uint8_t n);
void hal_spi_end(void);

/* The board id strap (two pins pulled up, a pin tied to ground is a 1 bit: paper 0, gyro 1); the
 * host boards answer the HELLO's board= */
uint8_t hal_board_id(void);

/* A marker for profilers (HAL_MARK_*): the AVR writes it to GPIOR0, where the emulator stamps
 * it with the cycle count; the host boards ignore it. */
#define HAL_MARK_IDLE 0
#define HAL_MARK_TICK 1
#define HAL_MARK_REBOOT 2 /* hal_reboot: the watchdog reset that follows is asked for, not a hang */
#define HAL_MARK_FAST_DONE 3 /* the fast loop is done: the scheduler's bookkeeping, until a task's mark */
#define HAL_MARK_TASK0 16 /* HAL_MARK_TASK0 + i: scheduled task i begins (src/tasks.c) */
void hal_debug_mark(uint8_t what);

/* Idle until wake_us, the next time the firmware must run: on the board asleep, through the
 * interrupts that come meanwhile (hal/avr/clock_avr.c); on the host, the next lockstep frame. */
void hal_wait(uint32_t wake_us);

#endif
