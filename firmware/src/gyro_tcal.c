/* The gyro bias's temperature calibration (gyro_tcal.h). Not in the fast loop's files: it runs
 * on the ground, or once in 64 ticks. */
#include "gyro_tcal.h"

#if FW_BOARD_HAS_MPU6000
#include "ahrs.h"
#include "params.h"
#include "statustext.h"

#define TCAL_FIRST 1     /* learning: waiting for the first still window */
#define TCAL_WARMING 2   /* ...has it, waiting for a window FW_GF_TCAL_RISE warmer */
#define TCAL_SAVING 3    /* ...learnt: the parameters set outside the fast loop (gyro_tcal_save) */
#define TCAL_DT_MAX 2048 /* TEMP_OUT LSB (6 K) a step at most: x the slope's int16 within 2^27 */
_Static_assert(FW_GF_TCAL_LOG2 >= 8 && FW_GF_TCAL_LOG2 <= 10,
               "a window's mean in Q4, its change in Q8; its sums within 32 bits, its count in cal_n's 16");

/* INS_TCAL1_GYR1_*: the bias moved with the die temperature since it was last moved (a few LSB a
 * step: the board warms ~8 K in its first 10 minutes). Exact: the slopes are Q20 counts a LSB. */
void gyro_tcal_step(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    int16_t dt = (int16_t)fix_clamp((int32_t)fc->mpu.raw[3] - a->tc_temp, -TCAL_DT_MAX, TCAL_DT_MAX);
    a->tc_temp = (int16_t)(a->tc_temp + dt);
    for (uint8_t i = 0; i < 3; i++)
        a->bias_q20[i] = fix_clamp(a->bias_q20[i] + fix_mul_ss(fc->gyro_gains.tc_q20[i], dt), -AHRS_BIAS_MAX_Q20, AHRS_BIAS_MAX_Q20);
}

/* The temperature calibration (MAV_CMD_PREFLIGHT_CALIBRATION param1 3, locked): windows of
 * 2^FW_GF_TCAL_LOG2 still samples; the first one's mean and temperature, then the first one
 * FW_GF_TCAL_RISE warmer: the slope between them, per axis, into INS_TCAL1_GYR1_* (stored in the
 * EEPROM), and that window's mean is the bias. A moved window counts for nothing. */
static void window(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    int16_t t = fc->mpu.raw[3];
    if (a->tcal == TCAL_FIRST) { /* the mean, rounded */
        for (uint8_t i = 0; i < 3; i++)
            a->tl.b0_q4[i] = (int16_t)fix_asr32(a->cal_sum[i] + (1L << (FW_GF_TCAL_LOG2 - 5)), FW_GF_TCAL_LOG2 - 4);
        a->tl.t0 = t;
        a->tcal = TCAL_WARMING;
        return;
    }
    int16_t rise = (int16_t)fix_clamp((int32_t)t - a->tl.t0, -TCAL_DT_MAX * 8, TCAL_DT_MAX * 8);
    if (rise < FW_GF_TCAL_RISE) return;
    uint8_t ok = 1;
    for (uint8_t i = 0; i < 3; i++) { /* each axis's slope in its own first window's place */
        /* the change, counts Q8 (within 2^19: 512 counts), x 2^12 / the rise: counts Q20 a LSB */
        int32_t d = fix_asr32(a->cal_sum[i], FW_GF_TCAL_LOG2 - 8) - (int32_t)a->tl.b0_q4[i] * 16;
        int32_t k = fix_clamp(d, -(1L << 19) + 1, (1L << 19) - 1) * 4096L / rise;
        if (k > FW_GF_TCAL_K_MAX || k < -FW_GF_TCAL_K_MAX) ok = 0; /* outside the parameters' range */
        a->tl.k_q20[i] = (int16_t)fix_clamp(k, -FW_GF_TCAL_K_MAX, FW_GF_TCAL_K_MAX);
    }
    /* all three, or none: saved by the parser's task (a parameter's set is its work, not a tick's) */
    a->tcal = ok ? TCAL_SAVING : 0;
    if (!ok) status_post(fc, EV_TCAL_FAILED, 0);
    ahrs_cal_take(fc, FW_GF_TCAL_LOG2); /* the freshest bias, at this temperature */
}

void gyro_tcal_save(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    if (a->tcal != TCAL_SAVING) return;
    uint8_t idx[3]; /* (stored one by one: an initialised array would keep its copy in RAM) */
    idx[0] = PARAM_INS_TCAL1_GYR1_X;
    idx[1] = PARAM_INS_TCAL1_GYR1_Y;
    idx[2] = PARAM_INS_TCAL1_GYR1_Z;
    float v[3];
    for (uint8_t i = 0; i < 3; i++) v[i] = (float)a->tl.k_q20[i] * FW_GF_TCAL_DPSK_PER;
    uint8_t ok = params_set_all(fc, idx, v, 3);
    for (uint8_t i = 0; i < 3; i++) params_mark(fc, idx[i]);
    a->tcal = 0;
    status_post(fc, ok ? EV_TCAL_DONE : EV_TCAL_FAILED, 0);
}

void gyro_tcal_sample(fc_t *fc, const int16_t g[3])
{
    ahrs_t *a = &fc->ahrs;
    if (a->tcal == TCAL_SAVING) return;
    if (fc->ticks - a->tl.began >= FW_GF_TCAL_GIVE_UP_TICKS) {
        a->tcal = 0;
        status_post(fc, EV_TCAL_FAILED, 0);
        ahrs_cal_restart(a);
        return;
    }
    if (ahrs_cal_add(a, g) && a->cal_n < (1U << FW_GF_TCAL_LOG2)) return;
    if (a->cal_n == (1U << FW_GF_TCAL_LOG2)) window(fc);
    ahrs_cal_restart(a);
}

uint8_t gyro_tcal_start(fc_t *fc)
{
    ahrs_t *a = &fc->ahrs;
    if (fc->phase != PHASE_LOCKED) return 0;
    if (!a->tcal) {
        a->tcal = TCAL_FIRST;
        a->tl.began = fc->ticks;
        if (a->cal_done) ahrs_cal_restart(a);
        status_post(fc, EV_TCAL_START, 0);
    }
    return 1;
}

#endif
