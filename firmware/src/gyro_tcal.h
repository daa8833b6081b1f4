/* The gyro bias's temperature calibration, ArduPilot's INS_TCAL to first order (the gyro board).
 *
 * The MPU-6000's zero-rate output moves with its die temperature (datasheet: +-20 deg/s over
 * -40..85 degC), and the board warms ~8 K in its first 10 minutes from power-on: most of a first
 * flight. The Mahony bias (ahrs.h) follows that only slowly (a hovering craft's accelerometer
 * hardly sees a tilt), and the craft leans by what it has not yet learnt.
 *  - In flight and on the ground: each calibration's bias (the boot's, the ESC start's) is moved
 *    by INS_TCAL1_GYR1_X/_Y/_Z (deg/s per degC, body axes) as TEMP_OUT changes from the
 *    temperature it was measured at, on ticks 7 mod 64. The parameters are 0 by default: no change.
 *  - Learning them: MAV_CMD_PREFLIGHT_CALIBRATION param1 3 (MAVLink's gyro temperature
 *    calibration), locked, on a cold board left still as it warms. The means of windows of
 *    tcal_window_samples still samples: the first, then the first tcal_learn_rise_c warmer; the
 *    slope between them per axis, all three within the parameters' range or none, is set and
 *    stored (EEPROM) by the parser's task, and that window's mean becomes the bias. "TCAL: learnt" then, or "TCAL: failed" after tcal_give_up_s (the board never warmed
 *    that much) or for a slope outside the parameters' range. A window the craft moved in counts
 *    for nothing. An unlock is refused while it learns ("PreArm: temperature cal running", as
 *    ArduPilot's); a reboot abandons it. */
#ifndef GYRO_TCAL_H
#define GYRO_TCAL_H

#include "fc.h"

#if FW_BOARD_HAS_MPU6000
/* MAV_CMD_PREFLIGHT_CALIBRATION param1 3: 1 begun (or already under way), 0 refused (not locked) */
uint8_t gyro_tcal_start(fc_t *fc);
/* a still sample while learning (ahrs_step, after the boot calibration) */
void gyro_tcal_sample(fc_t *fc, const int16_t g[3]);
/* the bias moved to the die temperature now */
void gyro_tcal_step(fc_t *fc);
/* the slopes learnt into INS_TCAL1_GYR1_* (set, sent, stored), from the parser's task: a set's
 * derivation is float work no control tick carries */
void gyro_tcal_save(fc_t *fc);
#endif

#endif
