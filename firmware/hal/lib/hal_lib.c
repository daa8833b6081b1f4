/* The host board as a shared library, for the SIL's fast in-process backend: the same
 * board (host_board.c) and the same portable code as the lockstep process, called directly. */
#include "hal/hal.h"
#include "hal/host/host_board.h"
#include "hal/lib/hal_lib.h"
#include "app.h"
#include "generated/fw_params.h"

void hal_init(void) {}
void hal_wait(uint32_t wake_us) { (void)wake_us; }

/* main.c's start: app_init, then its first pass before it first waits (the lockstep process runs
 * it at the boot's time with the ADC it had, so the library must too, or the two send different
 * telemetry) */
static void boot(void)
{
    app_init();
    app_poll();
    hal_watchdog_kick();
}

const char *fw_start(const uint8_t *hello, uint16_t n)
{
    static lockstep_hello_t h;
    const char *why = lockstep_hello_parse(&h, hello, n);
    if (why) return why;
    host_board_configure(&h);
    host_board_eeprom_load(FW_PARAMS_ADDR, h.params, h.params_n);
    host_board_input(0, NULL, 0, 0);
    boot();
    return NULL;
}

uint64_t fw_reboot(uint64_t time_us)
{
    host_board_restart(time_us);
    host_board_input(time_us, NULL, 0, 0);
    boot();
    return time_us;
}

uint64_t fw_step(uint64_t time_us, const uint8_t sense[LOCKSTEP_SENSE_BYTES], const uint8_t *rx, uint16_t n_rx,
                 uint8_t out[LOCKSTEP_OUT_BYTES], uint8_t *tx, uint16_t tx_max, uint16_t *n_tx)
{
    lockstep_sense_t s;
    lockstep_out_t o;
    uint64_t wake, boot_at = host_board_boot_due(time_us);
    lockstep_sense_unpack(sense, &s);
    if (boot_at) host_board_restart(boot_at); /* hal_reboot's watchdog wait is over */
    host_board_input(time_us, &s, rx, n_rx);
    if (boot_at) boot();
    else if (!host_board_rebooting()) {      /* (else the firmware waits for its watchdog) */
        app_poll();
        hal_watchdog_kick();
    }
    *n_tx = host_board_output(app_next_wake_us(), tx, tx_max, &wake);
    host_board_out(&o);
    lockstep_out_pack(out, &o);
    return wake;
}
