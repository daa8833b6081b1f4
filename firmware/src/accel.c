#include "accel.h"

#include "attitude.h"
#include "hal/hal.h"
#include "statustext.h"

#define LEVEL_SAMPLES (1U << FW_LEVEL_SAMPLES_LOG2)
static const int16_t level_max_x16[3] = FW_LEVEL_MAX_X16;
/* x16 counts lie within +-2^14, so LEVEL_SAMPLES of them sum in an int32 */
_Static_assert(FW_LEVEL_SAMPLES_LOG2 <= 16, "the level sum fits 32 bits");
_Static_assert((FW_ACC_SIGN_Y == 1 || FW_ACC_SIGN_Y == -1) && (FW_ACC_SIGN_Z == 1 || FW_ACC_SIGN_Z == -1),
               "the mounting flips an axis or not");
static const int8_t sign[3] = {1, FW_ACC_SIGN_Y, FW_ACC_SIGN_Z};

/* the reading before calibration, in body axes: a count stands for [n, n+1), so take its
 * middle, or 0 g (exactly 512.0) reads -0.5. In 16 bits (no 32-bit shift loop) */
static int16_t body_x16(fc_t *f, uint8_t a)
{
    uint16_t n = f->adc_raw[a] > 1023U ? 1023U : f->adc_raw[a];
    int16_t v = (int16_t)(uint16_t)(n * 16U + 8U) - (int16_t)FW_ACC_ZERO_COUNT_X16;
    return sign[a] < 0 ? (int16_t)-v : v;
}

/* the three axes written out: each axis's sign a constant (no table read, no branch) */
static void convert(fc_t *f)
{
    f->acc_x16[0] = (int32_t)body_x16(f, 0) - f->acc_offset_x16[0];
    f->acc_x16[1] = (int32_t)body_x16(f, 1) - f->acc_offset_x16[1];
    f->acc_x16[2] = (int32_t)body_x16(f, 2) - f->acc_offset_x16[2];
#if !FW_BOARD_HAS_MPU6000 /* the gyro board's estimate needs no tilt from the ADXL335 (ahrs.h) */
    attitude_from_accel(f->acc_x16, &f->roll_acc_q24, &f->pitch_acc_q24);
#endif
}

void accel_read(fc_t *f)
{
    for (uint8_t a = 0; a < 3; a++) f->adc_raw[a] = hal_adc_read(a);
    convert(f);
}

void accel_level_begin(fc_t *f)
{
    for (uint8_t a = 0; a < 3; a++) f->level_sum[a] = 0;
    f->level_n = 0;
    f->level_ok = 0;
}

uint8_t accel_level_step(fc_t *f)
{
    if (f->level_ok) return LEVEL_READY;
    for (uint8_t a = 0; a < 3; a++) f->level_sum[a] += body_x16(f, a);
    if (++f->level_n < LEVEL_SAMPLES) return LEVEL_RUNNING;
    /* level reads (0, 0, -1 g): what is left is the offset */
    static const int16_t level_x16[3] = {0, 0, -(int16_t)FW_ACC_COUNTS_PER_G_X16};
    int16_t off[3];
    for (uint8_t a = 0; a < 3; a++) {
        int32_t mean = (f->level_sum[a] + (int32_t)(LEVEL_SAMPLES / 2)) >> FW_LEVEL_SAMPLES_LOG2;
        int32_t o = mean - level_x16[a];
        if (o > level_max_x16[a] || o < -level_max_x16[a]) {
            accel_level_begin(f); /* the next unlock starts afresh */
            status_post(f, EV_LEVEL_REFUSED, 0);
            if (f->level_refusals < UINT16_MAX) f->level_refusals++;
            return LEVEL_FAILED;
        }
        off[a] = (int16_t)o;
    }
    for (uint8_t a = 0; a < 3; a++) f->acc_offset_x16[a] = off[a];
    f->level_ok = 1;
    convert(f);
    status_post(f, EV_CALIBRATED, 0);
    return LEVEL_DONE;
}
