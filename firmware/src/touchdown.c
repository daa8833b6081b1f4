#include "touchdown.h"

#include "vertical.h"

#if FW_BOARD_HAS_MS5611
#define STILL_Q24 (FW_GF_LAND_VZ_MAX_MMS * 16777L) /* the height filter's |climb| under this: stopped */
#endif

static uint8_t more_than_thrust(fc_t *fc)
{
#if FW_BOARD_HAS_MS5611
    /* the height filter's land detector beside it (ArduPilot's: no climb or descent): a gust in a
     * descent can read as the ground for 300 ms; a craft still descending by the barometer is not down.
     * A barometer lost in flight leaves the accelerometer's filter, its bias learnt: still the better
     * judge (a fallback's probe push read as the ground stopped the motors at 26 m) */
    /* on four motors (motor_loss.h) stiller still: its thrust model (made for six) may be a few
     * percent off, and a descent held slower than asked, ~0.24 m/s at 2 m, read as the ground */
    int32_t still = fc->ml_lost ? STILL_Q24 / 2 : STILL_Q24;
    if (fc->vz_q24 > still || fc->vz_q24 < -still) return 0;
#endif
    return -fc->acc_x16[2] > vertical_predicted_x16(fc) + FW_TOUCHDOWN_MARGIN_X16;
}

/* The gyro board judges every other tick (the even ones: its height filter has the odd, and the
 * climb it reads moves at 200 Hz), the paper board every tick */
#if FW_BOARD_HAS_MS5611
#define JUDGE_EVERY 2U
#else
#define JUDGE_EVERY 1U
#endif
/* judgements * EVERY * DT < T  <=>  judgements < ceil(T / (EVERY DT)): a compare with a constant, no product */
#define TICKS_FOR(ms) ((uint16_t)(((ms) * 1000UL + JUDGE_EVERY * FW_CONTROL_DT_US - 1UL) / (JUDGE_EVERY * FW_CONTROL_DT_US)))
#define TOUCHDOWN_TICKS TICKS_FOR(FW_TOUCHDOWN_MS)
#define GROUND_TICKS TICKS_FOR(FW_GROUND_MS)
_Static_assert(FW_TOUCHDOWN_MS <= FW_GROUND_MS && GROUND_TICKS < 65535UL, "touchdown_ticks counts up to GROUND_TICKS");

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
    if (JUDGE_EVERY > 1U && (fc->ticks & (JUDGE_EVERY - 1U))) return;
    if (more_than_thrust(fc)) {
        if (fc->touchdown_ticks < GROUND_TICKS) fc->touchdown_ticks++;
    } else {
        fc->touchdown_ticks = 0;
    }
    /* in a descent (8, the failsafe) after TOUCHDOWN_MS; anywhere else (a hold that sank unseen, a
     * takeoff that never left) after the longer GROUND_MS, so a gust in a hover cannot idle the
     * motors in the air. Latched: standing at hover thrust the ground pushes back with nothing the
     * accelerometer can tell from hovering, so once down it stays down until the pilot ascends */
    uint8_t descent = fc->in_axis[IN_Z] < 0 || fc->failsafe == FS_DESCENDING;
    if (fc->touchdown_ticks >= (descent ? TOUCHDOWN_TICKS : GROUND_TICKS)) fc->landed = 1;
}
