/* The gyro board's control, as a pilot expects it (ArduPilot's AC_AttitudeControl, in fixed point):
 *  - the angle loop: the tilt keys ask for a tilt (ANGLE_MAX at full stick), as a target down
 *    vector v_t; the error is v_t x v (body axes, sin of the angle), and the roll and pitch rates
 *    asked are ATC_ANG_RLL_P, _PIT_P times it (bounded by rate_max_dps). Released, the target is
 *    level. The yaw keys ask for a rate about the vertical (PILOT_Y_RATE); released, the heading
 *    where they were released is held (ATC_ANG_YAW_P times its error). That rate about the
 *    vertical is added to the body rates along v.
 *  - the rate loop: a PID on each body rate from the gyro (ATC_RAT_{RLL,PIT,YAW}_{P,I,D}, in
 *    angular acceleration per rad/s: the airframe's inertia and geometry turn it into rpm, so
 *    the gains mean the same in X and +), the derivative on the measured rate, low-passed;
 *    the integral only in flight, and not while the output is at its bound in the error's
 *    direction (conditional integration).
 * The differentials go to the mixer (mixer.h) about the vertical law's collective. */
#ifndef STABILIZE_H
#define STABILIZE_H

#include "fc.h"

#if FW_BOARD_HAS_MPU6000
/* on the ground (and landed): the integrals empty, the heading held where it is */
void stabilize_reset(fc_t *fc);
/* flying: fc->att[*].u_rpm */
void stabilize_step(fc_t *fc);
#endif

#endif
