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
 * (ahrs.h), nothing is counted; nor in the takeoff's watch, while a touchdown is being judged,
 * or held by a rig. A steady roll trim within the rate loop's integral (integral_max_rpm, 400)
 * stays under motor_loss_excess_rpm (650); past it the craft cannot hold level anyway. Judged
 * every 4th tick (100 Hz, ticks 2 mod 4): a count that rises while the same motor stays on top by
 * more than the excess and falls twice as fast otherwise; at motor_loss_decide_s' worth of
 * judgements the motor is named, once, and stays named until the craft is locked or at standby
 * (ground_reset): the mixer then flies on four (mixer.h) and the craft descends (app.c). The X
 * frame only: in + mode nothing is judged (no four-motor patterns for it yet). A second motor
 * lost after the first is neither seen nor flown. */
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
