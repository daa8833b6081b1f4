/* Bring-up, watchdog and idle sleep for the AT90CAN128 flight-control board. */
#include "board.h"
#include "hal/hal.h"
#include "../../src/generated/fw_config.h"
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

void hal_init(void)
{
    MCUSR = 0;
    wdt_enable(WDTO_60MS); /* a hung loop resets the board; the ESCs see no pulses and stop */
    board_pwm_init();
    board_clock_init();
    board_adc_init();
    board_uart_init(FW_DEFAULT_BAUD);
    set_sleep_mode(SLEEP_MODE_IDLE);
    sei();
}

uint8_t hal_frame_mode(void) { return FW_DEFAULT_FRAME_MODE; }

void hal_watchdog_kick(void) { wdt_reset(); }

void hal_wait(uint32_t wake_us)
{
    /* idle sleep: the Timer1 overflow (every 2.5 ms) or a UART byte wakes us */
    cli();
    if ((int32_t)(wake_us - hal_micros()) > 0) {
        sleep_enable();
        sei();
        sleep_cpu();
        sleep_disable();
    }
    sei();
}
