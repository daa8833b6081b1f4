/* The gyro board's control (stabilize.h). */
#include "stabilize.h"

#if FW_BOARD_HAS_MPU6000
#include "ahrs.h"
#include "fixmath.h"
#include <hexsil_keys.h>

/* the bounds, for an axis known at compile time (each call below): folded to immediates, no table */
#define RATE_MAX(i) (((const int32_t[3])FW_GF_RATE_MAX_Q24)[i])
#define OUT_MAX(i) (((const int16_t[3])FW_GF_OUT_MAX)[i])
#define INTEG_MAX(i) (((const int16_t[3])FW_GF_INTEG_MAX)[i])
_Static_assert(2047L << 20 < 0x7FFFFFFFL, "the integral's bound, Q20, fits 32 bits");

void stabilize_reset(fc_t *fc)
{
    stab_t *s = &fc->stab;
    for (uint8_t i = 0; i < 3; i++) {
        s->integ_q20[i] = 0;
        s->last_rate_q24[i] = fc->att[i].rate_q24;
        s->d_q24[i] = 0;
        s->rate_t_q13[i] = 0;
        fc->att[i].u_rpm = 0;
    }
    s->yaw_hold_q24 = fc->ahrs.heading_q24;
}

static int16_t sat16(int32_t x) { return (int16_t)fix_clamp(x, -32767, 32767); }

/* sin and cos of x (Q24 rad, |x| < 0.5), Q14: their series to x^5 and x^4 */
static void sincos14(int32_t x, int16_t *s, int16_t *c)
{
    int16_t x14 = (int16_t)fix_asr32(x, 10);
    int16_t x2 = (int16_t)fix_asr32(fix_mul_ss(x14, x14), 14);
    int16_t x3 = (int16_t)fix_asr32(fix_mul_ss(x14, x2), 14);
    int16_t x4 = (int16_t)fix_asr32(fix_mul_ss(x2, x2), 14);
    int16_t x5 = (int16_t)fix_asr32(fix_mul_ss(x3, x2), 14);
    *s = (int16_t)(x14 - (int16_t)fix_asr32(fix_mul_ss(x3, 2731), 14) + (int16_t)fix_asr32(fix_mul_ss(x5, 137), 14));
    *c = (int16_t)(16384 - x2 / 2 + (int16_t)fix_asr32(fix_mul_ss(x4, 683), 14));
}
_Static_assert(FW_TILT_PER_UNIT_PER_CDEG * 2500.0f * 1000.0f < 0.5f * 16777216.0f, "ANGLE_MAX's largest tilt is within sincos14's range");

static int16_t q13(int32_t q24) { return sat16(fix_asr32(q24, 11)); } /* +-4 rad/s */

/* the angle loop: the body rates asked, Q13 rad/s */
static void angle_loop(fc_t *fc, int16_t rt13[3])
{
    int32_t rt[3];
    const gyro_gains_t *g = &fc->gyro_gains;
    stab_t *s = &fc->stab;
    int32_t roll_t = fix_mul_ss(fc->tilt_per_unit, fc->in_axis[IN_Y]);
    int32_t pitch_t = fix_mul_ss((int16_t)-fc->tilt_per_unit, fc->in_axis[IN_X]); /* forward: nose down */
    if (roll_t && pitch_t) { /* both keys: the lean, not each axis, within ANGLE_MAX (as ArduPilot) */
        int16_t r14 = (int16_t)fix_asr32(roll_t, 10), p14 = (int16_t)fix_asr32(pitch_t, 10);
        int32_t max14 = fix_asr32(fix_mul_ss(fc->tilt_per_unit, KEY_AXIS_FULL_SCALE), 10);
        uint32_t n2 = (uint32_t)fix_mul_ss(r14, r14) + (uint32_t)fix_mul_ss(p14, p14);
        if (n2 > (uint32_t)(max14 * max14)) {
            uint16_t k = (uint16_t)fix_udiv((uint32_t)max14 << 15, fix_isqrt(n2)); /* Q15, < 1 */
            roll_t = fix_mul_u16(roll_t, k, 15 + 1) * 2;
            pitch_t = fix_mul_u16(pitch_t, k, 15 + 1) * 2;
        }
    }
    int16_t vt[3] = {0, 0, 16384};
    if (roll_t || pitch_t) { /* down as seen by a body rolled, then pitched, so */
        int16_t sr, cr, sp, cp;
        sincos14(roll_t, &sr, &cr);
        sincos14(pitch_t, &sp, &cp);
        vt[0] = (int16_t)-sp;
        vt[1] = (int16_t)fix_asr32(fix_mul_ss(sr, cp), 14);
        vt[2] = (int16_t)fix_asr32(fix_mul_ss(cr, cp), 14);
    }
    int16_t v0 = ahrs_v14(fc, 0), v1 = ahrs_v14(fc, 1), v2 = ahrs_v14(fc, 2);
    /* v_t x v: the body rotation that takes v to v_t, Q28 */
    int32_t ex = fix_mul_ss(vt[1], v2) - fix_mul_ss(vt[2], v1);
    int32_t ey = fix_mul_ss(vt[2], v0) - fix_mul_ss(vt[0], v2);
    rt[0] = fix_mul_u16(ex, g->ang_q12[0], 16);
    rt[1] = fix_mul_u16(ey, g->ang_q12[1], 16);
    /* the rate about the vertical: the pilot's, or the heading's hold */
    int32_t up;
    if (fc->in_axis[IN_R]) {
        up = fix_mul_ss(fc->yaw_per_unit, fc->in_axis[IN_R]);
        s->yaw_hold_q24 = fc->ahrs.heading_q24;
    } else {
        up = fix_mul_u16(fix_wrap_pi(s->yaw_hold_q24 - fc->ahrs.heading_q24), g->ang_q12[2], 16) * 16;
    }
    up = fix_clamp(up, -RATE_MAX(2), RATE_MAX(2));
    rt[0] += ahrs_mul_s32s16(up, v0, 16) * 4; /* along v: Q24 x Q14 >> 14 */
    rt[1] += ahrs_mul_s32s16(up, v1, 16) * 4;
    rt[2] = ahrs_mul_s32s16(up, v2, 16) * 4;
    rt[0] = fix_clamp(rt[0], -RATE_MAX(0), RATE_MAX(0));
    rt[1] = fix_clamp(rt[1], -RATE_MAX(1), RATE_MAX(1));
    rt[2] = fix_clamp(rt[2], -RATE_MAX(2), RATE_MAX(2));
    for (uint8_t i = 0; i < 3; i++) rt13[i] = q13(rt[i]);
}

/* one axis's rate PID, inlined for each axis (its index and bounds constants) */
__attribute__((always_inline)) static inline void rate_pid(fc_t *fc, uint8_t i, int16_t out_max, int16_t integ_max)
{
    const gyro_gains_t *g = &fc->gyro_gains;
    stab_t *s = &fc->stab;
    int32_t rate = fc->att[i].rate_q24;
    int16_t e = sat16((int32_t)s->rate_t_q13[i] - fix_asr32(rate, 11)); /* the rate unsaturated: past 4 rad/s too */
    int32_t u = fix_asr32(fix_mul_ss(g->kp[i], e), 13) + fix_asr32(s->integ_q20[i], 20);
    if (g->kd[i]) { /* the D term's filter runs while it has a gain (yaw's is 0 by default); set later, from rest */
        s->d_q24[i] += fix_mul_u16(rate - s->last_rate_q24[i] - s->d_q24[i], FW_GF_D_K_Q16, 16);
        u -= fix_asr32(fix_mul_ss(g->kd[i], sat16(fix_asr32(s->d_q24[i], 13))), 9);
    } else {
        s->d_q24[i] = 0;
    }
    s->last_rate_q24[i] = rate;
    uint8_t high = u >= out_max, low = u <= -out_max;
    if (high) u = out_max;
    if (low) u = -out_max;
    if (!(high && e > 0) && !(low && e < 0)) {
        int32_t lim = (int32_t)integ_max << 20;
        s->integ_q20[i] = fix_clamp(s->integ_q20[i] + fix_mul_ss(g->ki[i], e), -lim, lim);
    }
    fc->att[i].u_rpm = (int16_t)u;
}

void stabilize_step(fc_t *fc)
{
    /* the angle loop at half the rate (200 Hz, ten times its bandwidth): its targets held between */
    if (fc->ml_lost) fc->stab.yaw_hold_q24 = fc->ahrs.heading_q24; /* on four motors yaw is given up (mixer.h) */
    if (!(fc->ticks & 1U)) angle_loop(fc, fc->stab.rate_t_q13);
    rate_pid(fc, 0, OUT_MAX(0), INTEG_MAX(0));
    rate_pid(fc, 1, OUT_MAX(1), INTEG_MAX(1));
    rate_pid(fc, 2, OUT_MAX(2), INTEG_MAX(2));
}
#endif
