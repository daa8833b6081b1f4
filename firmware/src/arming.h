/* Unlock, ESC start, standby, takeoff, flying, lock (paper sec. 5.1), with ArduPilot's rules:
 *  - unlock is refused while the collective input is above minimum, always when the clock
 *    self-check failed (fc->clock_ok, hal_clock_ok: the ESC pulses would be mistimed), and while
 *    the board or its sensors refuse it (sensors.h: another board, a part missing or failed);
 *  - lock is refused while the craft flies (takeoff or flying) unless touchdown is detected
 *    (fc->landed) or the request is forced: COMMAND_LONG param2 = ARMING_FORCE_CODE, or the
 *    keypad's emergency stop ('9' held for KEY_RAW_ESTOP_RUN_MS);
 *  - an unlock that is not refused starts the ESC start and the level calibration (accel.h),
 *    which decides it: passed, standby follows the ESC start; refused, locked again;
 *  - the crash check (crash.h) locks without asking, and its cause (fc->crash) is cleared
 *    when the next unlock goes through: the level calibration passed, standby begins. */
#ifndef ARMING_H
#define ARMING_H

#include "fc.h"

#define ARMING_FORCE_CODE 21196 /* MAV_CMD_COMPONENT_ARM_DISARM param2: disarm even in flight */

/* Returns a MAV_RESULT: ACCEPTED or DENIED; for an unlock whose outcome the level calibration
 * decides later (it starts the ESC start now, or one is under way and undecided), IN_PROGRESS. */
uint8_t arming_request(fc_t *fc, uint8_t unlock, uint8_t force);
/* An unlock answered IN_PROGRESS over the link (link.c: arming_unlock_awaited) gets its final
 * COMMAND_ACK, to who asked (telemetry.c), when the calibration ends (app.c:
 * arming_level_decided): ACCEPTED, or DENIED, beside the STATUSTEXT that says why; FAILED if
 * the craft is locked before it ends (a lock, the failsafe). A keypad unlock has nobody to answer. */
enum { UNLOCK_ACK_NONE, UNLOCK_ACK_WAITING, UNLOCK_ACK_DUE };
void arming_unlock_awaited(fc_t *fc, uint8_t sysid, uint8_t compid);
void arming_level_decided(fc_t *fc, uint8_t passed);
void arming_lock(fc_t *fc);
void arming_step(fc_t *fc);
/* Flying, for the lock rule: the motors hold it in the air. */
uint8_t arming_in_flight(const fc_t *fc);

/* a reboot asked for by the ground is refused while unlocked, as a lock in flight (reboot.h) */
#include "reboot.h"

#endif
