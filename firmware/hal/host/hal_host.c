/* The host board as a process: the plant drives it over the lockstep protocol
 * (protocol/lockstep.md) on stdin/stdout or a shared-memory mailbox. The framing is
 * lockstep_endpoint.c (shared with the emulated AT90CAN128); the board itself is
 * host_board.c (shared with the in-process library). */
#include "hal/hal.h"
#include "host_board.h"
#include "../sim/lockstep_endpoint.h"
#include "../../src/generated/fw_params.h"
#include <stdlib.h>

_Static_assert(HOST_ADC_CHANNELS == LOCKSTEP_ADC_CHANNELS, "the board's ADC channels are the request's");
_Static_assert(HAL_MOTORS == LOCKSTEP_PWM_CHANNELS, "the board's PWM outputs are the reply's");

static uint8_t reply_due;

void hal_init(void)
{
    lockstep_request_in_t in;
    lockstep_open("hexsil-fw");
    lockstep_next(&in);
    host_board_configure(in.baud, in.frame_mode, in.vert_mode);
    const char *image = getenv("HEXSIL_EEPROM"); /* the EEPROM image file, kept across runs */
    char why[256];
    if (image && *image && host_board_eeprom_file(image, why, sizeof why) != 0) lockstep_fail(LOCKSTEP_EXIT_LOAD, why);
    host_board_eeprom_load(FW_PARAMS_ADDR, in.params, in.params_n);
    host_board_input(in.time_us, in.adc, NULL, 0);
    lockstep_reply(LOCKSTEP_HELLO_ACK, host_board_time(), host_board_time(), host_board_pwm(), NULL, 0);
}

void hal_wait(uint32_t wake_us)
{
    lockstep_request_in_t in;
    if (reply_due) { /* answer the STEP we ran to; the very first wait has none */
        static uint8_t tx[LOCKSTEP_MAX_BYTES];
        uint64_t wake;
        uint16_t n = host_board_output(wake_us, tx, sizeof tx, &wake);
        lockstep_reply(LOCKSTEP_STEP_ACK, host_board_time(), wake, host_board_pwm(), tx, n);
    }
    lockstep_next(&in);
    host_board_input(in.time_us, in.adc, in.data, in.n);
    reply_due = 1;
}
