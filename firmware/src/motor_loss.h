/* A lost motor detected (the gyro board; issue 31's first part): which motor the mixer asks
 * far more of than of any other, for long enough, named in a STATUSTEXT as ArduCopter's
 * "Potential Thrust Loss (N)" (AP_MotorsMatrix's lost motor is the one with the highest output).
 *
 * A rotor that gives less thrust than it is asked for leaves its side low: the rate loop asks
 * more of it, and of it alone, until it is saturated. So the signal is the top motor's command
 * above the second's, from the mixer's own output (no simulator flag): a full loss reaches the
 * maximum within ~0.1 s (some 2,400 rpm above the second), half a motor's thrust ~860 rpm; a 5%
 * weak motor stays under 50, and the pure yaw and pitch patterns raise motors in twos and
 * threes (no excess). A roll command raises one motor above the rest (~800 rpm at a full tilt
 * key's start): while a key is held, and for the accelerometer's quiet time after a tilt key
 * (ahrs.h), nothing is counted. Judged every 4th tick (100 Hz, ticks 2 mod 4): a count that rises
 * while the same motor stays on top by more than motor_loss_excess_rpm and falls twice as fast
 * otherwise; at motor_loss_decide_s, the motor is named, once a flight (latched until on the
 * ground). Reported only: the flight on the other five is the next part. */
#ifndef MOTOR_LOSS_H
#define MOTOR_LOSS_H

#include "fc.h"

#if FW_BOARD_HAS_MPU6000
/* after the mixer, flying (not landed), on ticks 2 mod 4 (the caller's test: no call on the others) */
void motor_loss_step(fc_t *fc);
#define MOTOR_LOSS_TICK(ticks) (((ticks) & 3U) == 2U)
/* on the ground: ready for the next flight */
void motor_loss_reset(fc_t *fc);
#endif

#endif
