#include "attitude.h"
#include "fixmath.h"
#include "mixer.h"

#define DT_Q24 ((int32_t)(((int64_t)FW_CONTROL_DT_US << 24) / 1000000))
#define RATE_MAX_Q24 (50L << 24)    /* 50 rad/s: past any rate a craft lives through */


/* PD gains in whole rpm per rad (per rad/s): 16-bit factors, so the law needs two 16x32 products
 * instead of 64-bit ones. They are the parameters' (axis_gains_t, fc->tune.gains: params.h, for
 * this frame mode), converted when set; tools/generate.py checks that the largest in range fit:
 * int16, and kp + kd under 2^16 (the PD's inputs are int16 Q13, +-4 rad (rad/s): 16x16
 * products, kp e - kd r fits an int32). Yaw has no integral: nothing on the paper's board
 * measures it, so its model agrees with itself. */
_Static_assert(FW_INTEGRAL_MAX_ROLL < FW_DELTA_MAX_ROLL && FW_INTEGRAL_MAX_PITCH < FW_DELTA_MAX_PITCH,
               "the integral leaves the law room to act");
_Static_assert(FW_DELTA_MAX_ROLL + FW_INTEGRAL_MAX_ROLL <= 4096 && FW_DELTA_MAX_PITCH + FW_INTEGRAL_MAX_PITCH <= 4096 &&
                   FW_DELTA_MAX_YAW < 4096,
               "pid clamps its PD to +-4096 rpm before the integral: it must not cut a reachable command");
/* int16 (a value out of range fails the build, -Woverflow): 16x32 products in the model */
static const int16_t torque_q44[2][3][6] = {FW_X_TORQUE_Q44, FW_PLUS_TORQUE_Q44};
_Static_assert(1023 * 16 + 8 - FW_ACC_ZERO_COUNT_X16 < 16384 && FW_ACC_ZERO_COUNT_X16 - 8 < 16384,
               "attitude_from_accel squares the counts in 16 bits");
_Static_assert(DT_Q24 < 65536 && FW_ACC_REST_K_Q16 < 65536, "fix_mul_u16 takes a 16-bit factor");

void attitude_from_accel(const int32_t acc_x16[3], int32_t *roll_q24, int32_t *pitch_q24)
{
    int32_t ax = acc_x16[0], ay = acc_x16[1], az = acc_x16[2];
    /* specific force of a body at rest is -g: level reads (0, 0, -1 g) */
    /* |counts x16| < 2^14 (a 10-bit count x16 around its zero): 16-bit atan2 inputs (their
     * negations too) and 16x16 squares, not 32x32 */
    int16_t ay16 = (int16_t)ay, az16 = (int16_t)az;
    *roll_q24 = fix_atan2_s16((int16_t)-ay16, (int16_t)-az16);
    /* sqrt(2 (2^14)^2) < 2^15: an int16 */
    uint16_t yz = (uint16_t)fix_isqrt((uint32_t)fix_mul_ss(ay16, ay16) + (uint32_t)fix_mul_ss(az16, az16));
    *pitch_q24 = fix_atan2_s16((int16_t)ax, (int16_t)yz);
}

void attitude_level(fc_t *fc)
{
    fc->att[AX_ROLL].angle_q24 = 0;
    fc->att[AX_PITCH].angle_q24 = 0;
}

void attitude_reset(fc_t *fc)
{
    for (uint8_t a = 0; a < 3; a++) {
        fc->att[a].rate_q24 = 0;
        fc->att[a].dist_q24 = 0;
        fc->att[a].integ_q16 = 0;
        fc->att[a].outside_ticks = 0;
        fc->att[a].u_rpm = 0;
    }
    for (uint8_t i = 0; i < 6; i++) fc->motor_d_q4[i] = 0;
    /* not flying: the craft is at rest, so the accelerometer sees gravity; follow it with a
     * short filter (one sample alone is +-1 count, about 0.5 degree) */
    fc->att[AX_ROLL].angle_q24 += fix_mul_u16(fc->roll_acc_q24 - fc->att[AX_ROLL].angle_q24, FW_ACC_REST_K_Q16, 16);
    fc->att[AX_PITCH].angle_q24 += fix_mul_u16(fc->pitch_acc_q24 - fc->att[AX_PITCH].angle_q24, FW_ACC_REST_K_Q16, 16);
    fc->att[AX_YAW].angle_q24 = 0;
}

/* Q24 -> Q13 (1.2e-4 rad: a count of the accelerometer is ~0.01 rad), clamped to +-4 rad (rad/s),
 * where the command has long saturated. q >> 11 = (q >> 16) * 32 + (low 16 bits >> 11): byte
 * moves and 16-bit shifts (-Os shifts an int32 one bit at a time). */
static int16_t pd_q13(int32_t q24)
{
    int16_t h = (int16_t)(q24 >> 16); /* exact: an int32 >> 16 fits 16 bits; 16-bit compares */
    if (h > 1023) return INT16_MAX;
    if (h < -1024) return INT16_MIN;
    return (int16_t)(h * 32 + ((uint16_t)q24 >> 11));
}

/* kp e - kd r + the integral, clamped to +-delta_max. The integral grows by ki e a tick within
 * +-integ_max, and not at all while the law is clamped in the direction e would push it
 * (conditional integration: a held tilt against the stops does not wind it up). Only while the
 * estimate is the truth's (held: the accelerometer sees gravity); in free flight the error it
 * would integrate is the model's own, and the integral would turn it into a steady torque. */
__attribute__((always_inline)) static inline int16_t pid(const axis_gains_t *g, axis_state_t *st, int32_t err_q24, int32_t rate_q24, uint8_t integrate)
{
    int16_t e = pd_q13(err_q24);
    int32_t u = fix_mul_ss(g->kp, e) - fix_mul_ss(g->kd, pd_q13(rate_q24)); /* Q13 rpm */
    /* u >> 13 the same way; past +-4096 rpm it saturates anyway (delta_max < 4096) */
    int16_t h = (int16_t)(u >> 16);
    int16_t v = h > 511 ? 4096 : h < -512 ? -4096 : (int16_t)(h * 8 + ((uint16_t)u >> 13));
    /* |v| <= 4096 and |integral| < delta_max < 4096: the sum fits, and past delta_max it clamps */
    v = (int16_t)(v + (int16_t)(st->integ_q16 >> 16));
    uint8_t high = v >= g->delta_max, low = v <= -g->delta_max;
    if (high) v = g->delta_max;
    if (low) v = -g->delta_max;
    if (integrate && g->ki && !(high && e > 0) && !(low && e < 0)) {
        int32_t lim = (int32_t)g->integ_max << 16;
        st->integ_q16 = fix_clamp(st->integ_q16 + fix_mul_ss(g->ki, e), -lim, lim);
    }
    return v;
}

/* the targets per unit of stick: the parameters ANGLE_MAX and PILOT_Y_RATE (params.h), 16-bit
 * factors over their whole ranges (tools/generate.py checks the largest) */

void attitude_control(fc_t *fc)
{
    const axis_gains_t *g = fc->tune.gains;
    /* targets: keys held -> tilt (forward = nose down), released -> level, yaw rate 0.
     * (per unit of stick, so an int32 multiply: no 64-bit divide on the AVR) */
    int32_t roll_t = fix_mul_ss(fc->tilt_per_unit, fc->in_axis[IN_Y]);
    int32_t pitch_t = fix_mul_ss((int16_t)-fc->tilt_per_unit, fc->in_axis[IN_X]);
    int32_t yaw_rate_t = fix_mul_ss(fc->yaw_per_unit, fc->in_axis[IN_R]);
    axis_state_t *r = &fc->att[AX_ROLL], *p = &fc->att[AX_PITCH], *y = &fc->att[AX_YAW];
    r->u_rpm = pid(&g[AX_ROLL], r, roll_t - r->angle_q24, r->rate_q24, fc->held);
    p->u_rpm = pid(&g[AX_PITCH], p, pitch_t - p->angle_q24, p->rate_q24, fc->held);
    y->u_rpm = pid(&g[AX_YAW], y, 0, y->rate_q24 - yaw_rate_t, 0);
}

void attitude_watch_takeoff(fc_t *fc)
{
    /* |f_z| in counts x16: the takeoff pulse lifts a free craft at ~3 g */
    if (fc->held && -fc->acc_x16[2] > FW_HELD_MAX_X16) {
        fc->held = 0;
        /* what was learnt held does not hold free: the model alone from here */
        for (uint8_t a = 0; a < 3; a++) {
            fc->att[a].dist_q24 = 0;
            fc->att[a].integ_q16 = 0;
        }
    }
}

/* Held, the accelerometer is the truth. Past the gate for FW_OBS_RESYNC_TICKS in a row (the
 * craft was upset further than the model can follow: a motor lost for a moment, a knock), the
 * estimate starts again from it: the angle it reads now, the rate it read over the excursion,
 * no disturbance and no integral. */
static void resync(axis_state_t *st, int32_t acc_q24)
{
    int32_t moved = fix_wrap_pi(acc_q24 - st->outside_from_q24); /* roll reads the whole circle */
    st->angle_q24 = acc_q24;
    st->rate_q24 = fix_mul_u16(moved, FW_RESYNC_RATE_K, 16) * (1L << FW_RESYNC_RATE_SHL); /* / the excursion's time */
    st->dist_q24 = 0;
    st->integ_q16 = 0;
    st->outside_ticks = 0;
}

/* inlined (twice a tick, in attitude_propagate): no call, and no registers saved for it */
__attribute__((always_inline)) static inline void correct(const tune_t *t, axis_state_t *st, int32_t acc_q24,
                                                          uint8_t held)
{
    int32_t e = acc_q24 - st->angle_q24;
    int32_t gate = held ? FW_HELD_GATE_Q24 : FW_ACC_GATE_Q24;
    if (e > gate || e < -gate) {
        if (!held) return;
        if (st->outside_ticks == 0) st->outside_from_q24 = acc_q24;
        if (++st->outside_ticks >= FW_OBS_RESYNC_TICKS) resync(st, acc_q24);
        return;
    }
    st->outside_ticks = 0;
    if (!held) {
        st->angle_q24 += fix_mul_u16(e, t->acc_k_q16, 16);
        return;
    }
    st->angle_q24 += fix_mul_u16(e, t->obs_l1_q16, 16);
    st->rate_q24 += fix_mul_u16(e, t->obs_l2_q16, 16);
    /* no larger than the differentials can answer: beyond that the craft is lost anyway, and
     * the bound keeps every sum in 32 bits */
    st->dist_q24 = fix_clamp(st->dist_q24 + fix_mul_u16(e, t->obs_l3_q24, 24), -FW_DIST_MAX_Q24, FW_DIST_MAX_Q24);
}
_Static_assert(FW_OBS_RESYNC_TICKS < 255, "outside_ticks counts to it");
/* the observer's gains (HX_OBS_BW) and the free flight's (AHRS_RP_P) are 16-bit factors by their
 * type (tune_t); tools/generate.py checks that the largest in range fit */

/* motor_d_q4 fits 16 bits, so the model's 18 products are 16x16. The lag keeps each motor
 * between its last value and its target (d + floor((t - d) K / 2^16) lies in [min, max] of d and
 * t for 0 <= K < 2^16), and d starts at 0, so |d| never exceeds the largest |target|, 16 times
 * |rpm_for_pulse(pulse) - c|. Flying, the pulse is the mixer's for w = c - q + d_i: |d_i| is at
 * most the sum of the axes' delta_max (the patterns are +-2 halves at most), the thrust correction
 * q at most D^2 / 2c + 1, the clamp to [idle, max] only moves w toward c (which lies inside), and
 * the pulse's round trip back to rpm moves it by at most CURVE_ROUND_TRIP_RPM. The last two are
 * checked for every rpm and pattern by tests/firmware/test_firmware_math.py. */
#define CURVE_ROUND_TRIP_RPM 16
#define MOTOR_D_MAX_RPM (FW_DELTA_MAX_ROLL + FW_DELTA_MAX_PITCH + FW_DELTA_MAX_YAW)
#define COLLECTIVE_MIN_RPM \
    (FW_HOVER_RPM - (FW_DESCENT_DELTA_RPM > FW_CLIMB_DELTA_RPM ? FW_DESCENT_DELTA_RPM : FW_CLIMB_DELTA_RPM))
#define MOTOR_D_MAX_Q4 \
    (16L * (MOTOR_D_MAX_RPM + (long)MOTOR_D_MAX_RPM * MOTOR_D_MAX_RPM / (2L * COLLECTIVE_MIN_RPM) + 1 + CURVE_ROUND_TRIP_RPM))
_Static_assert(MOTOR_D_MAX_Q4 < 32768L, "motor_d_q4 fits 16 bits");
_Static_assert(COLLECTIVE_MIN_RPM >= FW_IDLE_RPM && FW_HOVER_RPM + FW_CLIMB_DELTA_RPM <= FW_MAX_RPM,
               "the collective lies inside the mixer's clamp");

_Static_assert(FW_LAG_K_Q16 > 0 && FW_LAG_K_Q16 < 65536L, "the lag's K is a 16-bit factor");

/* one row of the model's torque: sum over i of k[f][a][i] d[i], for a frame mode f and axis a
 * known at compile time (each call below), so each factor is a constant: a zero factor's term
 * (its product 0) is left out, the others take the factor as an immediate. The same sum. */
#define TQ(f, a, i) torque_q44[f][a][i]
#define TORQUE_ROW(f, a, d) fix_dot6_ks(TQ(f, a, 0), TQ(f, a, 1), TQ(f, a, 2), TQ(f, a, 3), TQ(f, a, 4), TQ(f, a, 5), d)
/* the three sums for the frame mode: a function of their own, so that their registers are not
 * the model's (the frame mode picks a path; each path's factors are constants) */
__attribute__((noinline)) static void torque_sums(uint8_t frame_mode, const int16_t d[6], int32_t out[3])
{
    if (frame_mode) {
        out[0] = TORQUE_ROW(1, 0, d);
        out[1] = TORQUE_ROW(1, 1, d);
        out[2] = TORQUE_ROW(1, 2, d);
    } else {
        out[0] = TORQUE_ROW(0, 0, d);
        out[1] = TORQUE_ROW(0, 1, d);
        out[2] = TORQUE_ROW(0, 2, d);
    }
}

/* each motor follows the speed its quantised pulse settles at, with the motor lag: a function of
 * its own, its pointers and the collective held in registers through the loop */
__attribute__((noinline)) static void motor_lag(const uint16_t pulse[6], int16_t md[6], uint16_t c)
{
    for (uint8_t i = 0; i < 6; i++) {
        /* within +-MOTOR_D_MAX_Q4 (above): the 16-bit difference and shift are exact */
        int16_t target_q4 = (int16_t)((uint16_t)(mixer_rpm_for_pulse_inline(pulse[i]) - c) << 4);
        int16_t d = md[i];
        /* d + floor((target - d) K / 2^16), as the int32 product gives it: target - d lies within
         * +-2^16, so its high half is 0 or -1 (target < d) and that half's product 0 or -K; the low
         * half is the 16-bit difference. One 16x16 product; the sum is kept to its low 16 bits,
         * all the int16 result holds, so it is summed in 16 bits. */
        uint16_t diff_lo = (uint16_t)((uint16_t)target_q4 - (uint16_t)d);
        uint16_t step = (uint16_t)(fix_mul_uu(diff_lo, FW_LAG_K_Q16) >> 16);
        if (target_q4 < d) step = (uint16_t)(step - FW_LAG_K_Q16);
        md[i] = (int16_t)(uint16_t)((uint16_t)d + step);
    }
}

void attitude_propagate(fc_t *fc)
{
    uint16_t c = fc->collective_rpm;
    motor_lag(fc->pulse_halfus, fc->motor_d_q4, c);
    /* |k| < 2^15, |d| < 2^15: 16x16 products, six terms fit in 32 bits */
    int32_t sum[3];
    torque_sums(fc->frame_mode, fc->motor_d_q4, sum);
    for (uint8_t a = 0; a < 3; a++) {
        int32_t s = sum[a];
        axis_state_t *st = &fc->att[a];
        /* the estimate stays an attitude whatever the inputs (the fuzzer's ADC and timing): a
         * rate within +-RATE_MAX and an angle within +-pi, so every sum with it fits 32 bits */
        st->rate_q24 = fix_clamp(st->rate_q24 + fix_mul_u16(s, c, 24) + st->dist_q24, -RATE_MAX_Q24, RATE_MAX_Q24);
        st->angle_q24 = fix_wrap_pi(st->angle_q24 + fix_mul_u16(st->rate_q24, DT_Q24, 24));
    }
    /* the accelerometer's view corrects the model where it can see gravity */
    correct(&fc->tune, &fc->att[AX_ROLL], fc->roll_acc_q24, fc->held);
    correct(&fc->tune, &fc->att[AX_PITCH], fc->pitch_acc_q24, fc->held);
}
