/* The ADXL335: its counts into body axes (the airframe's mounting, generated), the level
 * calibration at unlock, and the tilt it sees.
 *
 * The part's 0 g output varies by up to +-0.5 g on x and y and +-1 g on z from one part to the
 * next (datasheet), tens of degrees of tilt. At unlock the craft stands level (on the ground or
 * the lab seat) with its motors stopped for the ESC start, so the mean of FW_LEVEL_SAMPLES
 * readings less the level reading (0, 0, -1 g) is the offset. Past FW_LEVEL_MAX_X16 the craft
 * is not level, or the sensor is broken: the unlock is refused. */
#ifndef ACCEL_H
#define ACCEL_H

#include "fc.h"

/* Read the three channels: fc->adc_raw, fc->acc_x16 (body axes, calibrated) and the tilt. */
void accel_read(fc_t *fc);
/* Start a calibration (at unlock): it runs on the next FW_LEVEL_SAMPLES reads. */
void accel_level_begin(fc_t *fc);
enum { LEVEL_RUNNING, LEVEL_DONE, LEVEL_READY, LEVEL_FAILED };
/* One calibration sample from the last read; it posts its outcome's STATUSTEXT ("Calibrated:
 * standby", or "Unlock refused: not level" and counts fc->level_refusals). LEVEL_DONE: this sample finished it, and
 * fc->acc_x16 and the tilt are already the calibrated ones; LEVEL_READY: finished earlier. */
uint8_t accel_level_step(fc_t *fc);

#endif
