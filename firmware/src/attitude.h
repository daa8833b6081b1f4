/* Balance control (paper sec. 6) in fixed point.
 *
 * The ADXL335 gives roll and pitch where it can see gravity (the lab seat, or the ground).
 * In free flight it reads thrust, not gravity, so tilt is unobservable from it; the estimate
 * therefore runs an attitude model driven by the firmware's own commands (the airframe's
 * inertia and motor lag, generated from its TOML), and the accelerometer tilt pulls that
 * estimate at FW_ACC_K_Q16 per tick. A PD law moves the estimate to the target: level, or
 * tilted while a key is held. Yaw is a rate loop on the same model. */
#ifndef ATTITUDE_H
#define ATTITUDE_H

#include "fc.h"

/* Tilt from accelerometer counts (x16 about zero g), Q24 rad. */
void attitude_from_accel(const int32_t acc_x16[3], int32_t *roll_q24, int32_t *pitch_q24);
void attitude_reset(fc_t *fc);
/* One control tick: updates fc->att[*].u_rpm from the pilot's axes and the estimate. */
void attitude_step(fc_t *fc);

#endif
