/* The gyro bias's temperature calibration (gyro_tcal.h). Not in the fast loop's files: it runs
 * on the ground, or once in 64 ticks. */
#include "gyro_tcal.h"

#if FW_BOARD_HAS_MPU6000
#include "ahrs.h"
#include "params.h"
#include "rom.h"
#include "statustext.h"

#define TCAL_FIRST 1     /* learning: waiting for the first still window */
#define TCAL_WARMING 2   /* ...has it, waiting for a window FW_GF_TCAL_RISE warmer */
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
    if (a->tcal == TCAL_FIRST) {
        for (uint8_t i = 0; i < 3; i++) a->tl.b0_q4[i] = (int16_t)fix_asr32(a->cal_sum[i], FW_GF_TCAL_LOG2 - 4);
        a->tl.t0 = t;
        a->tcal = TCAL_WARMING;
        return;
    }
    int16_t rise = (int16_t)fix_clamp((int32_t)t - a->tl.t0, -TCAL_DT_MAX * 8, TCAL_DT_MAX * 8);
    if (rise < FW_GF_TCAL_RISE) return;
    static const uint8_t param[3] ROM_TABLE = {PARAM_INS_TCAL1_GYR1_X, PARAM_INS_TCAL1_GYR1_Y, PARAM_INS_TCAL1_GYR1_Z};
    uint8_t ok = 1;
    for (uint8_t i = 0; i < 3; i++) {
        /* the change, counts Q8 (within 2^20: 512 counts), x 2^12 / the rise: counts Q20 a LSB */
        int32_t d = fix_asr32(a->cal_sum[i], FW_GF_TCAL_LOG2 - 8) - (int32_t)a->tl.b0_q4[i] * 16;
        int32_t k = fix_clamp(d, -(1L << 19), 1L << 19) * 4096L / rise;
        ok &= params_set(fc, ROM_U8(&param[i]), (float)k * FW_GF_TCAL_DPSK_PER);
        params_mark(fc, ROM_U8(&param[i]));
    }
    a->tcal = 0;
    status_post(fc, ok ? EV_TCAL_DONE : EV_TCAL_FAILED, 0);
    ahrs_cal_take(fc, FW_GF_TCAL_LOG2); /* the freshest bias, at this temperature */
}

void gyro_tcal_sample(fc_t *fc, const int16_t g[3])
{
    ahrs_t *a = &fc->ahrs;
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
