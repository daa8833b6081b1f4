/* Balance control (paper sec. 6) in fixed point.
 *
 * The ADXL335 gives roll and pitch where it can see gravity (the lab seat, or the ground).
 * In free flight it reads thrust, not gravity, so tilt is unobservable from it. The estimate
 * therefore runs a model of the airframe driven by what actually leaves the pins: each
 * motor's speed from its quantised pulse, through the motor lag, into torques by the
 * geometry and over the inertia (all generated from the airframe's TOML). The accelerometer
 * tilt pulls the estimate at FW_ACC_K_Q16 per tick. A PD law moves the estimate to the
 * target: level, or tilted while a key is held. Yaw is a rate loop on the same model. */
#ifndef ATTITUDE_H
#define ATTITUDE_H

#include "fc.h"

/* Tilt from accelerometer counts (x16 about zero g), Q24 rad. */
void attitude_from_accel(const int32_t acc_x16[3], int32_t *roll_q24, int32_t *pitch_q24);
void attitude_reset(fc_t *fc);
/* The PD: fc->att[*].u_rpm from the pilot's axes and the estimate. */
void attitude_control(fc_t *fc);
/* The model: advance the estimate one tick with the pulses just written. */
void attitude_propagate(fc_t *fc);

#endif
