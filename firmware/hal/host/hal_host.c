/* The host board as a process: the plant drives it over the lockstep protocol
 * (protocol/lockstep.md) on stdin/stdout or a shared-memory mailbox. The framing is
 * lockstep_endpoint.c (shared with the emulated AT90CAN128); the board itself is
 * host_board.c (shared with the in-process library).
 *
 * A reboot starts the portable firmware again from app_init, as a reset starts the AVR from its
 * reset vector and main() calls app_init after hal_init: on the SIL's REBOOT request at once,
 * after hal_reboot when the board's watchdog wait is over. hal_wait then returns to main's loop,
 * whose app_poll is the new boot's first pass (as main's first). */
#include "hal/hal.h"
#include "hal/host/host_board.h"
#include "hal/sim/lockstep_endpoint.h"
#include "app.h"
#include "generated/fw_params.h"
#include <stdlib.h>

static uint8_t reply_due;

static void reply(uint16_t type, uint64_t time_us, uint64_t wake_us, const uint8_t *tx, uint16_t n)
{
    lockstep_out_t out;
    host_board_out(&out);
    lockstep_reply(type, time_us, wake_us, &out, tx, n);
}

void hal_init(void)
{
    lockstep_request_in_t in;
    lockstep_open("hexsil-fw");
    lockstep_next(&in);
    host_board_configure(&in.hello);
    const char *image = getenv("HEXSIL_EEPROM"); /* the EEPROM image file, kept across runs */
    char why[256];
    if (image && *image && host_board_eeprom_file(image, why, sizeof why) != 0) lockstep_fail(LOCKSTEP_EXIT_LOAD, why);
    host_board_eeprom_load(FW_PARAMS_ADDR, in.hello.params, in.hello.params_n);
    host_board_input(in.time_us, &in.sense, NULL, 0);
    reply(LOCKSTEP_HELLO_ACK, host_board_time(), host_board_time(), NULL, 0);
}

void hal_wait(uint32_t wake_us)
{
    lockstep_request_in_t in;
    for (;;) {
        if (reply_due) { /* answer the STEP we ran to; the very first wait has none */
            static uint8_t tx[LOCKSTEP_MAX_BYTES];
            uint64_t wake;
            uint16_t n = host_board_output(wake_us, tx, sizeof tx, &wake);
            reply(LOCKSTEP_STEP_ACK, host_board_time(), wake, tx, n);
            reply_due = 0;
        }
        lockstep_next(&in);
        if (in.type == LOCKSTEP_REBOOT) { /* the SIL's reset: a reset now, the boot outside simulated time */
            host_board_restart(in.time_us);
            host_board_input(in.time_us, &in.sense, NULL, 0);
            reply(LOCKSTEP_REBOOT_ACK, in.time_us, in.time_us, NULL, 0);
            app_init();
            return;
        }
        uint64_t boot = host_board_boot_due(in.time_us);
        if (boot) host_board_restart(boot); /* the watchdog's reset is over: before this request's input */
        host_board_input(in.time_us, &in.sense, in.data, in.n);
        reply_due = 1;
        if (boot) {
            app_init();
            return;
        }
        if (!host_board_rebooting()) return;
        /* hal_reboot: the firmware waits for its watchdog; the board answers without it */
    }
}
