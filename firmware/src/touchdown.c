#include "touchdown.h"

static uint8_t more_than_thrust(const fc_t *fc)
{
    /* thrust-predicted |f_z| (counts x16) against the measured one */
    int64_t w2 = (int64_t)fc->collective_rpm * fc->collective_rpm;
    int32_t predicted = (int32_t)((w2 * FW_THRUST_COUNTS_X16_Q32) >> 32);
    int32_t measured = -fc->acc_x16[2];
    return measured > predicted + FW_TOUCHDOWN_MARGIN_X16;
}

void touchdown_step(fc_t *fc)
{
    if (fc->phase != PHASE_FLYING) {
        fc->touchdown_ticks = 0;
        fc->landed = fc->phase != PHASE_TAKEOFF; /* locked, ESC start, standby: on the ground */
        return;
    }
    if (fc->in_axis[IN_Z] > 0) { /* ascend: the pilot takes off again */
        fc->touchdown_ticks = 0;
        fc->landed = 0;
        return;
    }
    if (more_than_thrust(fc)) {
        if ((uint32_t)fc->touchdown_ticks * FW_CONTROL_DT_US < FW_TOUCHDOWN_MS * 1000UL) fc->touchdown_ticks++;
    } else {
        fc->touchdown_ticks = 0;
    }
    /* latched: standing at hover thrust the ground pushes back with nothing the accelerometer
     * can tell from hovering, so once down it stays down until the pilot ascends */
    if ((uint32_t)fc->touchdown_ticks * FW_CONTROL_DT_US >= FW_TOUCHDOWN_MS * 1000UL) fc->landed = 1;
}
