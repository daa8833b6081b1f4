/* The host board as a shared library, for the SIL's fast in-process backend: the same
 * board (host_board.c) and the same portable code as the lockstep process, called directly. */
#include "hal/hal.h"
#include "hal/host/host_board.h"
#include "app.h"
#include "generated/fw_params.h"

void hal_init(void) {}
void hal_wait(uint32_t wake_us) { (void)wake_us; }

/* Exported: start (or restart) the firmware, on an erased EEPROM but for the parameter block
 * given (n bytes at FW_PARAMS_ADDR; n = 0: none, the defaults). */
void fw_start(uint32_t baud, uint8_t frame_mode, uint8_t vert_mode, const uint8_t *params, uint16_t n);
/* Exported: one lockstep STEP. Returns the wake-up time; fills pwm[6] and tx (n_tx). */
uint64_t fw_step(uint64_t time_us, const uint16_t adc[HOST_ADC_CHANNELS], const uint8_t *rx, uint16_t n_rx,
                 uint16_t pwm[HAL_MOTORS], uint8_t *tx, uint16_t tx_max, uint16_t *n_tx);
/* Exported: the SIL's reset (the lockstep REBOOT): the board reset at time_us, its EEPROM kept,
 * and the firmware started again from app_init, its clock 0 there. Returns the wake-up time. */
uint64_t fw_reboot(uint64_t time_us);

/* main.c's start: app_init, then its first pass before it first waits (the lockstep process runs
 * it at the boot's time with the ADC it had, so the library must too, or the two send different
 * telemetry) */
static void boot(void)
{
    app_init();
    app_poll();
    hal_watchdog_kick();
}

void fw_start(uint32_t baud, uint8_t frame_mode, uint8_t vert_mode, const uint8_t *params, uint16_t n)
{
    static const uint16_t zero[HOST_ADC_CHANNELS];
    host_board_configure(baud, frame_mode, vert_mode);
    if (params) host_board_eeprom_load(FW_PARAMS_ADDR, params, n);
    host_board_input(0, zero, 0, 0);
    boot();
}

uint64_t fw_reboot(uint64_t time_us)
{
    static const uint16_t zero[HOST_ADC_CHANNELS];
    host_board_restart(time_us);
    host_board_input(time_us, zero, 0, 0);
    boot();
    return time_us;
}

uint64_t fw_step(uint64_t time_us, const uint16_t adc[HOST_ADC_CHANNELS], const uint8_t *rx, uint16_t n_rx,
                 uint16_t pwm[HAL_MOTORS], uint8_t *tx, uint16_t tx_max, uint16_t *n_tx)
{
    uint64_t wake, boot_at = host_board_boot_due(time_us);
    if (boot_at) host_board_restart(boot_at); /* hal_reboot's watchdog wait is over */
    host_board_input(time_us, adc, rx, n_rx);
    if (boot_at) boot();
    else if (!host_board_rebooting()) {      /* (else the firmware waits for its watchdog) */
        app_poll();
        hal_watchdog_kick();
    }
    *n_tx = host_board_output(app_next_wake_us(), tx, tx_max, &wake);
    const uint16_t *p = host_board_pwm();
    for (int i = 0; i < HAL_MOTORS; i++) pwm[i] = p[i];
    return wake;
}
