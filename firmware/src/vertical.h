/* Vertical: a climb-rate estimate, and the law that holds a climb rate or a height, and lands.
 *
 * The estimate. The paper's board has one sensor, the ADXL335, and in free flight it reads the
 * specific force: thrust and drag, not gravity. Its body z axis, turned to the vertical by the
 * attitude estimate (cos roll cos pitch) and less the 1 g the level calibration defined, is the
 * vertical acceleration; integrated, the climb rate; integrated again, the height above the
 * point the flight began. Nothing bounds their drift: a bias of one ADC count (9.8 mg) is
 * 0.096 m/s^2. Where the sensor clips (the takeoff pulse reads ~4.5 g), the firmware's own
 * thrust model (the collective through the motor lag, the airframe's c_T) stands in.
 *
 * The law (vert_mode "rate", the default): 7 / 8 ask for +-FW climb rate (per unit of stick);
 * released, the law brakes to zero climb and holds the height where it stopped. A PI on the climb
 * rate, its integral the trim (the rpm over the model's hover the real craft needs), into the
 * collective by the model's thrust slope at hover. vert_mode "paper" keeps the paper's open-loop
 * collective for the pilot (hover +- 300 rpm); a held craft (the seat, a rig) always flies it.
 *
 * A descent (8 held, or the failsafe in either mode) asks for its rate, and the landing rate below
 * landing_height_m. Its fallback does not trust the estimate: the thrust model's own climb rate,
 * from the collective against the trim frozen at the descent's start, plus the accelerometer's
 * worst bias (through the trim) against it, bounds the true one from above (to first order: the
 * model is the thrust's tangent at the hover, and has no drag), starting from the estimate plus
 * its worst drift since the takeoff; it must stay at or below -floor. While it is not, the
 * collective is pushed under the trim; once it is, it may rise over the trim by brake_rpm at most.
 * Once the model's own height is under the ground (the craft is down, or the bound broke), the cap
 * pushes in probes the touchdown can see, and the floor grows with the depth (by the estimate's,
 * in a landing, to floor_max; by the model's to floor_top). So the craft cannot
 * climb away and comes down, whatever
 * the estimate says; the motors stop only at touchdown (touchdown.h). */
#ifndef VERTICAL_H
#define VERTICAL_H

#include "fc.h"

enum { VERT_RATE = 0, VERT_PAPER = 1 };
enum { VS_BRAKE, VS_HOLD, VS_CLIMB, VS_DESCENT, VS_LANDED };

/* On the ground before a flight: estimate, trim and law from zero. */
void vertical_reset(fc_t *fc);
/* Every airborne tick (takeoff and flying), after the accelerometer's read. */
void vertical_estimate(fc_t *fc);
#if FW_BOARD_HAS_MS5611
/* The gyro board's airborne tick: the trim's learning alone (the estimate is height.h's) */
void vertical_learn(fc_t *fc);
/* ...and, the barometer lost, the fallback's bounds on the estimate's drift grow (vertical_estimate's) */
void vertical_drift(fc_t *fc);
#endif
/* A flying, free craft: the collective, rpm. */
uint16_t vertical_collective(fc_t *fc);
/* A free craft flown by the paper's collective this tick (vert_mode paper, no failsafe): the law's
 * descent, if one was running, is over (the next one starts afresh). */
void vertical_leave(fc_t *fc);
/* Every tick, with the collective the motors were given (their lag, for the thrust model). */
void vertical_follow(fc_t *fc, uint16_t flown_rpm);
/* The thrust model's |f_z| now, counts x16: the lagged collective's, trimmed so that the learned
 * hover reads 1 g (touchdown.c compares the accelerometer with it). */
int32_t vertical_predicted_x16(fc_t *fc);
/* A flying craft's collective, rpm: the law above for a free craft (vert_mode rate, or the
 * failsafe's descent), else the paper's open loop (a held craft, vert_mode paper). */
uint16_t vertical_flying_collective(fc_t *fc);

#endif
