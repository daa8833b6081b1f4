/* The gyro board's height: the MS5611's pressure and the MPU-6000's vertical acceleration in a
 * third-order complementary filter, as ArduPilot's AP_InertialNav (INAV_TC_Z): the height, the
 * climb rate and the accelerometer's vertical bias, each corrected by the barometer's error
 * (k1 = 3/tau, k2 = 3/tau^2, k3 = 1/tau^3; tau = height_time_constant_s). It writes the vertical
 * law's estimate (fc->vz_q24, fc->h_u: vertical.h), which then holds, climbs and lands on it.
 *
 * The pressure's height over the reference: the standard atmosphere's, to second order,
 * h = S dp (1 + (1 - n)/2 dp/p0) with S = (R/g) T0/p0, T0 the standard temperature at the
 * reference's pressure altitude (within 2 cm a 100 m; the air's true temperature against the
 * standard's is a scale error, ~0.35% a kelvin, that only the height shown sees). On the ground
 * (before the takeoff, and landed) the reference follows the reading (baro_ref_time_constant_s):
 * every flight's height starts at 0 where it took off.
 *
 * A barometer that fails in flight: the filter runs on the accelerometer alone, and the vertical
 * law's descent takes its fallback again (height_usable: vertical.c), as the paper's board. */
#ifndef HEIGHT_H
#define HEIGHT_H

#include "fc.h"

#if FW_BOARD_HAS_MS5611
void height_init(fc_t *fc);
/* every tick on the ground: the reference follows the barometer */
void height_ground(fc_t *fc);
/* every airborne tick (not held): the filter */
void height_step(fc_t *fc);
/* the barometer answers, and a reference was taken */
uint8_t height_usable(const fc_t *fc);
#endif

#endif
