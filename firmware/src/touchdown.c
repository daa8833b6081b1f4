#include "touchdown.h"

#include "vertical.h"

static uint8_t more_than_thrust(fc_t *fc)
{
    return -fc->acc_x16[2] > vertical_predicted_x16(fc) + FW_TOUCHDOWN_MARGIN_X16;
}

/* ticks * DT < T  <=>  ticks < ceil(T / DT): a compare with a constant, no product */
#define TOUCHDOWN_TICKS ((FW_TOUCHDOWN_MS * 1000UL + FW_CONTROL_DT_US - 1UL) / FW_CONTROL_DT_US)
_Static_assert(TOUCHDOWN_TICKS < 65535UL, "touchdown_ticks counts up to it");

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
    /* judged only in a descent (8, the failsafe): a hover or a gust that reads like the ground must
     * not take the collective to idle in the air; once down it stays down (below) */
    if (fc->in_axis[IN_Z] == 0 && fc->failsafe != FS_DESCENDING) {
        fc->touchdown_ticks = 0;
        return;
    }
    if (more_than_thrust(fc)) {
        if (fc->touchdown_ticks < TOUCHDOWN_TICKS) fc->touchdown_ticks++;
    } else {
        fc->touchdown_ticks = 0;
    }
    /* latched: standing at hover thrust the ground pushes back with nothing the accelerometer
     * can tell from hovering, so once down it stays down until the pilot ascends */
    if (fc->touchdown_ticks >= TOUCHDOWN_TICKS) fc->landed = 1;
}
