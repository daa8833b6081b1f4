/* The gyro board's attitude estimate (ahrs.h). */
#include "ahrs.h"

#if FW_BOARD_HAS_MPU6000
#include "mpu6000.h"
#include "gyro_tcal.h"
#include "statustext.h"

#define CAL_N (1U << FW_GF_CAL_LOG2)
#define ONE_Q30 (1L << 30)
#define LEVEL_N (1U << FW_LEVEL_SAMPLES_LOG2)
_Static_assert(FW_GF_CAL_LOG2 <= 16 && FW_LEVEL_SAMPLES_LOG2 <= 16, "the sums of 16-bit samples fit 32 bits");
_Static_assert((FW_BOARD_MPU6000_SIGN_X) == 1, "a mounting keeps the sensor's x forward");

/* the part's axes into body FRD (the board file's axis_signs: body = sign x sensor) */
static int16_t body(int16_t s, int8_t sign) { return sign < 0 ? (int16_t)(s == INT16_MIN ? INT16_MAX : -s) : s; }

static void gyro_body(const fc_t *fc, int16_t g[3])
{
    g[0] = fc->mpu.raw[4];
    g[1] = body(fc->mpu.raw[5], FW_BOARD_MPU6000_SIGN_Y);
    g[2] = body(fc->mpu.raw[6], FW_BOARD_MPU6000_SIGN_Z);
}

void ahrs_cal_restart(ahrs_t *a)
{
    a->cal_n = 0;
    for (uint8_t i = 0; i < 3; i++) {
        a->cal_sum[i] = 0;
        a->cal_min[i] = INT16_MAX;
        a->cal_max[i] = INT16_MIN;
    }
}

uint8_t ahrs_cal_add(ahrs_t *a, const int16_t g[3])
{
    for (uint8_t i = 0; i < 3; i++) {
        a->cal_sum[i] += g[i];
        if (g[i] < a->cal_min[i]) a->cal_min[i] = g[i];
        if (g[i] > a->cal_max[i]) a->cal_max[i] = g[i];
        if ((int32_t)a->cal_max[i] - a->cal_min[i] > FW_GF_CAL_SPREAD) return 0;
    }
    a->cal_n++;
    return 1;
}

void ahrs_cal_take(fc_t *fc, uint8_t log2n)
{
    ahrs_t *a = &fc->ahrs;
    for (uint8_t i = 0; i < 3; i++) {
        a->bias_q20[i] = a->cal_sum[i] * (1L << (20 - log2n));
        a->bias_q8[i] = fix_asr32(a->bias_q20[i] + 2048, 12);
    }
    a->tc_temp = fc->mpu.raw[3]; /* the bias as it is at this temperature (gyro_tcal_step) */
}

void ahrs_init(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    ahrs_cal_restart(a);
    a->cal_done = 0;
    a->running = 0;
    a->g_counts = FW_GF_ACC_LSB_PER_G;
    a->quiet_ticks = UINT16_MAX; /* no tilt key held since the boot */
    a->a_int = (uint8_t)(FW_GF_G_Q26 / FW_GF_ACC_LSB_PER_G >> 16);
    a->a_frac = (uint16_t)(FW_GF_G_Q26 / FW_GF_ACC_LSB_PER_G);
}

/* v from the accelerometer's down alone, normalised (once, after the calibration: a 32-bit
 * divide and a square root) */
static void begin_from_accel(ahrs_t *a)
{
    int16_t d[3] = {(int16_t)-a->acc[0], (int16_t)-a->acc[1], (int16_t)-a->acc[2]};
    uint32_t n2 = 0;
    for (uint8_t i = 0; i < 3; i++) n2 += (uint32_t)fix_mul_ss(d[i], d[i]);
    uint32_t n = fix_isqrt(n2);
    if (n < FW_GF_ACC_LSB_PER_G / 4) return; /* free fall, or no data: wait */
    uint32_t r = fix_udiv(ONE_Q30, n);       /* d_i r <= 2^30: |d_i| <= n */
    for (uint8_t i = 0; i < 3; i++) a->v[i] = (int32_t)d[i] * (int32_t)r;
    a->heading_q24 = 0;
    a->running = 1;
    a->settled_ticks = 0;
}

/* roll and pitch from v, for telemetry only (fc->att[*].angle_q24): atan2 on v's Q14 */
static void euler(fc_t *fc)
{
    int16_t x = ahrs_v14(fc, 0), y = ahrs_v14(fc, 1), z = ahrs_v14(fc, 2);
    fc->att[AX_ROLL].angle_q24 = fix_atan2_s16(y, z);
    uint16_t yz = (uint16_t)fix_isqrt((uint32_t)fix_mul_ss(y, y) + (uint32_t)fix_mul_ss(z, z));
    fc->att[AX_PITCH].angle_q24 = fix_atan2_s16((int16_t)-x, (int16_t)yz);
}

/* The accelerometer's pull: e = d x v (Q26 of sin of the angle between them, d's counts taken as
 * Q12 of a g), or none where it cannot be trusted. */
static uint8_t accel_error(fc_t *fc, int32_t e[3])
{
    ahrs_t *a = &fc->ahrs;
    int16_t d[3] = {(int16_t)-a->acc[0], (int16_t)-a->acc[1], (int16_t)-a->acc[2]};
    uint32_t n2 = 0;
    for (uint8_t i = 0; i < 3; i++) n2 += (uint32_t)fix_mul_ss(d[i], d[i]);
    int16_t v0 = ahrs_v14(fc, 0), v1 = ahrs_v14(fc, 1), v2 = ahrs_v14(fc, 2);
    e[0] = fix_mul_ss(d[1], v2) - fix_mul_ss(d[2], v1);
    e[1] = fix_mul_ss(d[2], v0) - fix_mul_ss(d[0], v2);
    e[2] = fix_mul_ss(d[0], v1) - fix_mul_ss(d[1], v0);
    if (n2 < FW_GF_ACC_GATE_LO || n2 > FW_GF_ACC_GATE_HI) return 0;
    for (uint8_t i = 0; i < 3; i++) e[i] = fix_clamp(e[i], -FW_GF_ACC_E_MAX, FW_GF_ACC_E_MAX);
    return 1;
}

/* the pre-arm's "settled": the accelerometer agrees (e: its error, before the gate's clamp) */
static void settle(fc_t *fc, const int32_t e[3], uint8_t trusted)
{
    ahrs_t *a = &fc->ahrs;
    int32_t ex = e[0] < 0 ? -e[0] : e[0], ey = e[1] < 0 ? -e[1] : e[1];
    if (trusted && ex < FW_GF_SETTLED_E && ey < FW_GF_SETTLED_E) {
        if (a->settled_ticks < UINT16_MAX) a->settled_ticks++;
    } else {
        a->settled_ticks = 0;
    }
}

static void read_accel(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    a->acc[0] = (int16_t)fix_clamp((int32_t)fc->mpu.raw[0] - a->acc_off[0], -32767, 32767); /* full scale stays full */
    a->acc[1] = (int16_t)fix_clamp((int32_t)body(fc->mpu.raw[1], FW_BOARD_MPU6000_SIGN_Y) - a->acc_off[1], -32767, 32767);
    a->acc[2] = body(fc->mpu.raw[2], FW_BOARD_MPU6000_SIGN_Z);
}

/* the mean of the even tick's rate and this one's, counts Q2, its odd bit carried (inlined for each axis) */
__attribute__((always_inline)) static inline void pair_mean(ahrs_t *a, int16_t w[3], uint8_t i)
{
    int32_t t = (int32_t)a->w_even_q2[i] + a->w_q2[i] + (int32_t)((a->pair_carry >> i) & 1U);
    w[i] = (int16_t)fix_asr32(t, 1);
    a->pair_carry = (uint8_t)((a->pair_carry & ~(1U << i)) | ((uint8_t)t & 1U) << i);
}

/* v += v x (w G 2 dt), w the pair's mean in Q2 counts: the cross product of v's Q14 and w (16x16 products: v's
 * rounding moves only the tick's small increment, by 6e-5 of it), then G dt in */
static void turn(ahrs_t *a, const int16_t v14[3], const int16_t w[3])
{
    int32_t c0 = fix_mul_ss(v14[1], w[2]) - fix_mul_ss(v14[2], w[1]);
    int32_t c1 = fix_mul_ss(v14[2], w[0]) - fix_mul_ss(v14[0], w[2]);
    int32_t c2 = fix_mul_ss(v14[0], w[1]) - fix_mul_ss(v14[1], w[0]);
    a->v[0] += fix_mul_u16(c0, FW_GF_DTHETA_K, 16);
    a->v[1] += fix_mul_u16(c1, FW_GF_DTHETA_K, 16);
    a->v[2] += fix_mul_u16(c2, FW_GF_DTHETA_K, 16);
}

/* back to unit length: v (3 - |v|^2) / 2 to first order, |v|^2 from the Q14 parts (every
 * correction: a tick's step changes |v| by ~1e-9) */
static void normalise(ahrs_t *a)
{
    int16_t x = (int16_t)(a->v[0] >> 16), y = (int16_t)(a->v[1] >> 16), z = (int16_t)(a->v[2] >> 16);
    int32_t n2 = fix_mul_ss(x, x) + fix_mul_ss(y, y) + fix_mul_ss(z, z); /* Q28 (a floor: the parts truncated) */
    int16_t err = (int16_t)fix_clamp(((1L << 28) - n2) >> 8, -32767, 32767); /* Q20 */
    for (uint8_t i = 0; i < 3; i++) a->v[i] += ahrs_mul_s32s16(a->v[i], err, 21); /* v err / 2 */
}

/* The accelerometer's pull, every FW_GF_CORRECT_EVERY ticks: its rate held between, the bias's
 * step that many ticks' */
static void correct(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    int32_t e[3];
    uint8_t trusted = accel_error(fc, e) && a->quiet_ticks >= FW_GF_ACC_QUIET_TICKS;
    settle(fc, e, trusted);
    for (uint8_t i = 0; i < 3; i++) {
        a->corr_q8[i] = 0;
        if (trusted) {
            a->corr_q8[i] = (int16_t)fix_mul_u16(e[i], fc->gyro_gains.acc_kp_q24, 24);
            /* Q20: the floor's half-LSB a step stays far under the bias's own noise (Q16's would not) */
            a->bias_q20[i] = fix_clamp(a->bias_q20[i] - fix_mul_u16(e[i], FW_GF_BIAS_KI, 20), -AHRS_BIAS_MAX_Q20, AHRS_BIAS_MAX_Q20);
        }
        a->bias_q8[i] = fix_asr32(a->bias_q20[i] + 2048, 12);
    }
    normalise(a);
}

/* an axis's rate this tick, counts Q8 into Q2 with the remainder carried (the estimate turns by
 * the Q8 sum on average), and in Q24 rad/s; inlined for each axis */
__attribute__((always_inline)) static inline void rate_of(fc_t *fc, const int16_t g[3], uint8_t i)
{
    ahrs_t *a = &fc->ahrs;
    int32_t t = (int32_t)g[i] * 256 - a->bias_q8[i] + a->corr_q8[i] + a->resid[i];
    int32_t q = fix_asr32(t, 6);
    a->resid[i] = (uint8_t)(t - q * 64);
    a->w_q2[i] = (int16_t)fix_clamp(q, -32767, 32767); /* +-8192 counts, 500 deg/s: past it, a crash */
    fc->att[i].rate_q24 = fix_mul_su(a->w_q2[i], FW_GF_RATE_K);
}

void ahrs_step(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    if (!mpu6000_ready(fc)) {
        if (!a->cal_done) ahrs_cal_restart(a);
        /* the last attitude stays (a part that fails in flight is reported, not flown on), but no
         * rate: the rate loop must not hold against a phantom one */
        for (uint8_t i = 0; i < 3; i++) {
            a->w_q2[i] = 0;
            fc->att[i].rate_q24 = 0;
        }
        return;
    }
    int16_t g[3];
    gyro_body(fc, g);
    /* the accelerometer where it is read: the correction (ticks 1 mod 4) and the height filter
     * (odd ticks: height.c); every tick until the estimate runs */
    if ((fc->ticks & 1U) || !a->running) read_accel(fc);
    if (!a->cal_done) { /* boot: the craft still, as ArduPilot's gyro calibration */
        if (!ahrs_cal_add(a, g)) {
            ahrs_cal_restart(a);
            return;
        }
        if (a->cal_n < CAL_N) return;
        ahrs_cal_take(fc, FW_GF_CAL_LOG2);
        ahrs_cal_restart(a); /* the temperature calibration's windows start from nothing */
        a->cal_done = 1;
        return;
    }
    if (a->tcal) gyro_tcal_sample(fc, g);
    if (!a->running) {
        begin_from_accel(a);
        return;
    }
    if (fc->in_axis[IN_X] || fc->in_axis[IN_Y]) a->quiet_ticks = 0;
    else if (a->quiet_ticks < UINT16_MAX) a->quiet_ticks++;
    /* the slower work on ticks apart (the angle loop runs on the even ones, stabilize.c), so that
     * no tick carries two: the correction on ticks 1 mod 4, roll and pitch for telemetry 3 mod 16 */
    if ((fc->ticks & (FW_GF_CORRECT_EVERY - 1U)) == 1) correct(fc);
    rate_of(fc, g, 0);
    rate_of(fc, g, 1);
    rate_of(fc, g, 2);
    /* the estimate turns every other tick (half its cycles; the angle loop reads it at 200 Hz), by
     * the pair's mean rate (its odd bit carried: it turns by the exact sum) over two ticks */
    if (!(fc->ticks & 1U)) {
        for (uint8_t i = 0; i < 3; i++) a->w_even_q2[i] = a->w_q2[i];
    } else {
        int16_t w[3];
        pair_mean(a, w, 0);
        pair_mean(a, w, 1);
        pair_mean(a, w, 2);
        int16_t v14[3] = {ahrs_v14(fc, 0), ahrs_v14(fc, 1), ahrs_v14(fc, 2)};
        turn(a, v14, w);
        /* the heading: the rate about the vertical, w . v */
        int32_t up = fix_mul_ss(w[0], v14[0]) + fix_mul_ss(w[1], v14[1]) + fix_mul_ss(w[2], v14[2]);
        a->heading_q24 = fix_wrap_pi(a->heading_q24 + fix_mul_u16(up, FW_GF_HEADING_K, 24));
        fc->att[AX_YAW].angle_q24 = a->heading_q24;
    }
    if ((fc->ticks & 15U) == 3) euler(fc); /* 25 Hz: ATTITUDE goes at 10 (telemetry.c) */
    else if ((fc->ticks & 63U) == 7) gyro_tcal_step(fc);
}

void ahrs_level_sample(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    if (!mpu6000_ready(fc)) {
        a->lvl_n = 0; /* a sample missed: this calibration is no good (ahrs_level_done) */
        return;
    }
    if (fc->level_n == 1) { /* the level calibration's first sample (accel.c counted it just now) */
        ahrs_cal_restart(a);
        for (uint8_t i = 0; i < 3; i++) a->lvl_acc[i] = 0;
        a->lvl_n = 0;
    }
    a->lvl_n++;
    int16_t g[3];
    gyro_body(fc, g);
    if (a->cal_n != 0xFFFFU && !ahrs_cal_add(a, g)) a->cal_n = 0xFFFFU; /* moved: the boot's bias stays */
    a->lvl_acc[0] += fc->mpu.raw[0];
    a->lvl_acc[1] += body(fc->mpu.raw[1], FW_BOARD_MPU6000_SIGN_Y);
    a->lvl_acc[2] += body(fc->mpu.raw[2], FW_BOARD_MPU6000_SIGN_Z);
}

uint8_t ahrs_level_done(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    /* every sample of the ESC start, the craft still through them (the gyro's spread) */
    if (a->lvl_n != LEVEL_N || a->cal_n != LEVEL_N) {
        a->cal_n = 0;
        return 0;
    }
    /* the offsets, and 1 g as the part reads it: the means of the ESC start's samples */
    a->acc_off[0] = (int16_t)fix_asr32(a->lvl_acc[0] + (int32_t)(LEVEL_N / 2), FW_LEVEL_SAMPLES_LOG2);
    a->acc_off[1] = (int16_t)fix_asr32(a->lvl_acc[1] + (int32_t)(LEVEL_N / 2), FW_LEVEL_SAMPLES_LOG2);
    int32_t gz = -fix_asr32(a->lvl_acc[2] + (int32_t)(LEVEL_N / 2), FW_LEVEL_SAMPLES_LOG2);
    if (gz > FW_GF_ACC_LSB_PER_G / 2 && gz < 2 * FW_GF_ACC_LSB_PER_G) {
        a->g_counts = (int16_t)gz;
        uint32_t k = fix_udiv(FW_GF_G_Q26, (uint32_t)gz); /* 9.80665 2^26 / 1 g's counts: counts Q14 -> Q24 */
        a->a_int = (uint8_t)(k >> 16);
        a->a_frac = (uint16_t)k;
    }
    ahrs_cal_take(fc, FW_LEVEL_SAMPLES_LOG2); /* still through the ESC start: the freshest bias */
    a->cal_n = 0;
    /* level, by definition, as the ADXL335's calibration defines it */
    a->v[0] = 0;
    a->v[1] = 0;
    a->v[2] = ONE_Q30;
    a->heading_q24 = 0;
    for (uint8_t i = 0; i < 3; i++) a->resid[i] = 0;
    a->pair_carry = 0;
    read_accel(fc);
    return 1;
}

uint8_t ahrs_unlock_refusal(const fc_t *fc)
{
    const ahrs_t *a = &fc->ahrs;
    if (!a->cal_done) return EV_PREARM_GYRO_CAL;
    if (a->tcal) return EV_PREARM_TCAL; /* gyro_tcal.h */
    if (!a->running || a->settled_ticks < FW_GF_SETTLED_TICKS / FW_GF_CORRECT_EVERY) return EV_PREARM_AHRS;
    return 0;
}

int32_t ahrs_accel_up_q24(const fc_t *fc)
{
    const ahrs_t *a = &fc->ahrs;
    /* f . v: the specific force along world-down (counts x Q14); at rest -1 g */
    int32_t f_down = fix_mul_ss(a->acc[0], ahrs_v14(fc, 0)) + fix_mul_ss(a->acc[1], ahrs_v14(fc, 1)) +
                     fix_mul_ss(a->acc[2], ahrs_v14(fc, 2));
    /* counts Q14, up positive; within +-2^28 (16 g: the part's full scale is 8) so that a_int (<= 4:
     * 1 g reads at least half its nominal counts) times it fits */
    int32_t up = fix_clamp(-f_down - (int32_t)a->g_counts * 16384L, -(1L << 28), 1L << 28);
    return up * a->a_int + fix_mul_u16(up, a->a_frac, 16);
}
#endif
