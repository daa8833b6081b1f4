/* Bring-up, settings and the watchdog of the AT90CAN128 flight-control board (idle sleep:
 * clock_avr.c). */
#include "board.h"
#include "hal/hal.h"
#include "hal/board_config.h"
#include "generated/fw_config.h"
#include <avr/eeprom.h>
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

static uint8_t frame_mode = FW_DEFAULT_FRAME_MODE;
static uint8_t vert_mode = FW_DEFAULT_VERT_MODE;

void hal_init(void)
{
    uint8_t block[BOARD_CONFIG_BYTES];
    uint32_t baud = FW_DEFAULT_BAUD;
    board_clock_check(); /* first: after a power-on it ends in the calibration reset */
    MCUSR = 0;
    wdt_enable(WDTO_60MS); /* a hung loop resets the board; the ESCs see no pulses and stop */
    eeprom_read_block(block, (const void *)BOARD_CONFIG_ADDR, sizeof block);
    if (!board_config_unpack(block, &baud, &frame_mode, &vert_mode)) { /* a blank or bad block: the defaults */
        baud = FW_DEFAULT_BAUD;
        frame_mode = FW_DEFAULT_FRAME_MODE;
        vert_mode = FW_DEFAULT_VERT_MODE;
    }
    board_spi_init(); /* before the PWM: SS (PB0) an output before anything else on port B */
    board_pwm_init();
    board_clock_init();
    board_adc_init();
    board_uart_init(baud);
    set_sleep_mode(SLEEP_MODE_IDLE);
    sei();
}

uint8_t hal_frame_mode(void) { return frame_mode; }
uint8_t hal_vert_mode(void) { return vert_mode; }

uint8_t hal_eeprom_ready(void) { return eeprom_is_ready() ? 1 : 0; }
void hal_eeprom_read(uint16_t addr, uint8_t *buf, uint16_t n) { eeprom_read_block(buf, (const void *)addr, n); }
void hal_eeprom_write_byte(uint16_t addr, uint8_t value) { eeprom_write_byte((uint8_t *)addr, value); }

void hal_watchdog_kick(void) { wdt_reset(); }

/* hal.h: the mark first (the emulator tells this reset from a hang by it), then the watchdog */
void hal_reboot(void)
{
    GPIOR0 = HAL_MARK_REBOOT;
    board_clock_reboot();
}

/* GPIOR0 is free I/O: one OUT instruction, and the emulator stamps every write with its cycle */
void hal_debug_mark(uint8_t what) { GPIOR0 = what; }
