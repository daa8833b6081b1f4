#include "attitude.h"
#include "fixmath.h"

#define DT_Q24 ((int32_t)(((int64_t)FW_CONTROL_DT_US << 24) / 1000000))

typedef struct {
    int32_t g_q40, kp_q8, kd_q8;
    int16_t delta_max;
} axis_gains_t;

static const axis_gains_t gains[2][3] = {
    {{FW_X_G_ROLL_Q40, FW_X_KP_ROLL, FW_X_KD_ROLL, FW_DELTA_MAX_ROLL},
     {FW_X_G_PITCH_Q40, FW_X_KP_PITCH, FW_X_KD_PITCH, FW_DELTA_MAX_PITCH},
     {FW_X_G_YAW_Q40, FW_X_KP_YAW, FW_X_KD_YAW, FW_DELTA_MAX_YAW}},
    {{FW_PLUS_G_ROLL_Q40, FW_PLUS_KP_ROLL, FW_PLUS_KD_ROLL, FW_DELTA_MAX_ROLL},
     {FW_PLUS_G_PITCH_Q40, FW_PLUS_KP_PITCH, FW_PLUS_KD_PITCH, FW_DELTA_MAX_PITCH},
     {FW_PLUS_G_YAW_Q40, FW_PLUS_KP_YAW, FW_PLUS_KD_YAW, FW_DELTA_MAX_YAW}},
};

void attitude_from_accel(const int32_t acc_x16[3], int32_t *roll_q24, int32_t *pitch_q24)
{
    int32_t ax = acc_x16[0], ay = acc_x16[1], az = acc_x16[2];
    /* specific force of a body at rest is -g: level reads (0, 0, -1 g) */
    *roll_q24 = fix_atan2(-ay, -az);
    uint32_t yz = fix_isqrt((uint32_t)(ay * ay + az * az)); /* |counts x16| < 2^14 */
    *pitch_q24 = fix_atan2(ax, (int32_t)yz);
}

void attitude_reset(fc_t *fc)
{
    for (uint8_t a = 0; a < 3; a++) {
        fc->att[a].rate_q24 = 0;
        fc->att[a].u_eff_q8 = 0;
        fc->att[a].u_rpm = 0;
    }
    fc->att[AX_ROLL].angle_q24 = fc->roll_acc_q24;
    fc->att[AX_PITCH].angle_q24 = fc->pitch_acc_q24;
    fc->att[AX_YAW].angle_q24 = 0;
}

static int16_t pd(const axis_gains_t *g, int32_t err_q24, int32_t rate_q24)
{
    int64_t u = ((int64_t)g->kp_q8 * err_q24 - (int64_t)g->kd_q8 * rate_q24) >> 32;
    if (u > g->delta_max) u = g->delta_max;
    if (u < -g->delta_max) u = -g->delta_max;
    return (int16_t)u;
}

static void propagate(const axis_gains_t *g, axis_state_t *s, uint16_t collective)
{
    /* motors follow the command with the first-order lag the airframe declares */
    s->u_eff_q8 += fix_mul_shift((int32_t)s->u_rpm * 256 - s->u_eff_q8, FW_LAG_K_Q16, 16);
    int64_t d_rate = ((int64_t)collective * s->u_eff_q8 * g->g_q40) >> 24;
    s->rate_q24 += (int32_t)d_rate;
    s->angle_q24 += fix_mul_shift(s->rate_q24, DT_Q24, 24);
}

void attitude_step(fc_t *fc)
{
    const axis_gains_t *g = gains[fc->frame_mode ? 1 : 0];
    /* targets: keys held -> tilt (forward = nose down), released -> level, yaw rate 0 */
    int32_t roll_t = (int32_t)(((int64_t)FW_TILT_TARGET_Q24 * fc->in_axis[IN_Y]) / 1000);
    int32_t pitch_t = (int32_t)(-((int64_t)FW_TILT_TARGET_Q24 * fc->in_axis[IN_X]) / 1000);
    int32_t yaw_rate_t = (int32_t)(((int64_t)FW_YAW_RATE_TARGET_Q24 * fc->in_axis[IN_R]) / 1000);

    axis_state_t *r = &fc->att[AX_ROLL], *p = &fc->att[AX_PITCH], *y = &fc->att[AX_YAW];
    /* the accelerometer's view corrects the model where it can see gravity */
    r->angle_q24 += fix_mul_shift(fc->roll_acc_q24 - r->angle_q24, FW_ACC_K_Q16, 16);
    p->angle_q24 += fix_mul_shift(fc->pitch_acc_q24 - p->angle_q24, FW_ACC_K_Q16, 16);

    r->u_rpm = pd(&g[AX_ROLL], roll_t - r->angle_q24, r->rate_q24);
    p->u_rpm = pd(&g[AX_PITCH], pitch_t - p->angle_q24, p->rate_q24);
    y->u_rpm = pd(&g[AX_YAW], 0, y->rate_q24 - yaw_rate_t);

    for (uint8_t a = 0; a < 3; a++) propagate(&g[a], &fc->att[a], fc->collective_rpm);
}
