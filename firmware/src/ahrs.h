/* The gyro board's attitude estimate: the MPU-6000's gyro, corrected by its accelerometer where
 * that can be trusted (a Mahony filter, in fixed point), with the gyro's bias estimated.
 *
 * The state is world-down seen in body axes, v (a unit vector): it turns against the body's rate,
 * dv/dt = v x w, each tick. No Euler angles in the loop (the paper board's two atan2 a tick):
 * the control works on v (stabilize.c), and roll and pitch are worked out for telemetry only,
 * every 16th tick. The accelerometer's down, d = -f, pulls v toward itself by a rate
 * Kp (d x v) (HX_GYR_ACC_P) and the bias by Ki (d x v) (gyro_bias_i), while |f| is within
 * acc_gate_g of 1 g and no tilt key has been held for acc_quiet_after_stick_s: a craft that
 * accelerates reads its thrust along its own z, and a tilted one would read "level". On average a
 * hovering craft does not accelerate, so its accelerometer sees gravity.
 *
 * Yaw: the gyro's rate about the vertical (w . v) integrated, the heading. Nothing observes it:
 * it drifts by the bias the boot calibration left (docs/firmware.md gives the figure).
 *
 * Before flight (ArduPilot's pre-arm checks): the gyro's bias calibrated at boot from
 * gyro_cal_samples still samples (every axis within gyro_cal_spread_dps: else the craft moved,
 * and it starts again), then the estimate begun from the accelerometer; settled once the
 * accelerometer agrees within settled_deg for settled_s. An unlock is refused before (sensors.c).
 * At each unlock the level calibration (accel.h) also takes the MPU-6000's x, y offsets and its
 * 1 g, and the gyro's bias again (the motors stand still for the ESC start).

 * The bias follows the die temperature between calibrations: gyro_tcal.h. */
#ifndef AHRS_H
#define AHRS_H

#include "fc.h"
#include "fixmath.h"

#if FW_BOARD_HAS_MPU6000
void ahrs_init(fc_t *fc);
/* every tick after the MPU-6000's burst: the calibration, then the estimate */
void ahrs_step(fc_t *fc);
/* the ESC start's samples (a tick each), and the level calibration's end: level is v = down */
void ahrs_level_sample(fc_t *fc);
uint8_t ahrs_level_done(fc_t *fc); /* 0: a sample missed, or the craft moved: the unlock is refused */
/* 0: ready for an unlock; else the STATUSTEXT event that says why not */
uint8_t ahrs_unlock_refusal(const fc_t *fc);
/* The still-sample calibrations' sums (the boot's, the ESC start's, gyro_tcal's windows): start
 * again; one sample in (0: the spread says the craft moved); their means the bias (2^log2n
 * samples), as it is at this TEMP_OUT */
void ahrs_cal_restart(ahrs_t *a);
uint8_t ahrs_cal_add(ahrs_t *a, const int16_t g[3]);
void ahrs_cal_take(fc_t *fc, uint8_t log2n);
#define AHRS_BIAS_MAX_Q20 (512L << 20) /* the learnt bias within 512 counts (31 deg/s: the part's +-20 and its drift) */
/* a_up, Q24 m/s^2: the vertical acceleration (specific force along v, less the calibrated 1 g) */
int32_t ahrs_accel_up_q24(const fc_t *fc);
/* v's components, Q14 (rounded) */
static inline int16_t ahrs_v14(const fc_t *fc, uint8_t i) { return (int16_t)((fc->ahrs.v[i] + (1L << 15)) >> 16); }
/* a x b for a signed 32-bit a and a signed 16-bit b, >> shift (16..47, a constant): fixmath's 32x16
 * product of |b|, the sign after (so it rounds toward zero's side for b < 0: the same on both builds) */
__attribute__((always_inline)) static inline int32_t ahrs_mul_s32s16(int32_t a, int16_t b, uint8_t shift)
{
    return b < 0 ? -fix_mul_u16(a, (uint16_t)(-(int32_t)b), shift) : fix_mul_u16(a, (uint16_t)b, shift);
}
#endif

#endif
