/* AT90CAN128 board facts shared by the hal/avr files. */
#ifndef BOARD_H
#define BOARD_H

#include <avr/io.h>

#include "generated/fw_config.h"

#define BOARD_F_CPU FW_F_CPU /* firmware/config.toml [board] f_cpu */
#if F_CPU != FW_F_CPU
#error "the Makefile's -DF_CPU differs from firmware/config.toml's [board] f_cpu"
#endif
/* Timer1 and Timer3 at clk/8: 0.5 us per count; TOP = 4999 gives 2.5 ms (400 Hz) */
#define BOARD_PWM_TOP 4999U

void board_clock_init(void);
/* The clock self-check (clock_check.c): at a power-on it resets the part once (the calibration
 * boot); then it knows the CPU clock, and the clock the UART is to be set up for. */
void board_clock_check(void);
uint32_t board_clock_uart_hz(void);
/* hal_reboot: interrupts off, then the calibration's wait until the watchdog resets the part */
void board_clock_reboot(void) __attribute__((noreturn));
void board_pwm_init(void);
void board_adc_init(void);
void board_adc_frame_start(void); /* from the Timer1 overflow */
void board_uart_init(uint32_t baud);
void board_spi_init(void); /* spi_avr.c: the strap's pull-ups, and the SPI master where the board has parts */

#endif
