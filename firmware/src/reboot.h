/* MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN (246): the ground asks the autopilot to reboot, as ArduPilot
 * takes it (GCS_MAVLINK::handle_preflight_reboot): param1 = 1 (REBOOT_SHUTDOWN_ACTION_REBOOT)
 * reboots; any other action is UNSUPPORTED (this board has no shutdown and no bootloader to
 * stay in). Refused while unlocked (any phase but LOCKED), unless param6 is
 * REBOOT_SHUTDOWN_CONDITIONS_FORCE (20190226, ArduPilot's magic_force_reboot_value): ArduPilot
 * answers FAILED there; this firmware answers DENIED, as it does a lock refused in flight. A
 * reboot aimed at another component (target_component not 0 nor ours) is DENIED, as ArduPilot.
 *
 * Accepted, the COMMAND_ACK goes out first (telemetry.c sends nothing else while a reboot
 * waits, and link input is dropped, as ArduPilot ignores MAVLink while its reboot delay runs);
 * then the board's UART is given the time its whole TX ring takes at the baud, and at the start
 * of the next tick app_poll calls hal_reboot(): the watchdog resets the board and the firmware
 * starts from its reset vector, its time since boot from 0. */
#ifndef REBOOT_H
#define REBOOT_H

#include "fc.h"

#define REBOOT_FORCE_CODE 20190226.0f /* exact in a float: even, and under 2^25 */

/* The COMMAND_LONG's action (param1), conditions (param6) and target component: MAV_RESULT. */
uint8_t reboot_request(fc_t *fc, float action, float conditions, uint8_t target_component);
/* At the start of each tick: 1 when the reboot is due now (the caller then calls hal_reboot). */
uint8_t reboot_due(fc_t *fc);

#endif
