/* A lost motor detected (motor_loss.h). */
#include "motor_loss.h"

#if FW_BOARD_HAS_MPU6000
#include "statustext.h"
#include <hexsil_keys.h>

/* a judgement every 4th tick (MOTOR_LOSS_TICK) */
#define JUDGEMENT_MS (4U * FW_CONTROL_DT_US / 1000U)
_Static_assert(4U * FW_CONTROL_DT_US % 1000U == 0, "a judgement is a whole number of ms");
_Static_assert(FW_ML_DECIDE_JUDGEMENTS >= 2 && FW_ML_DECIDE_JUDGEMENTS < 255, "ml_count counts to it");

/* the run's clock, from its first judgement over the excess (a marginal motor's may go on: it stops at 65.5 s) */
static void run_on(fc_t *fc)
{
    if (fc->ml_ms <= UINT16_MAX - JUDGEMENT_MS) fc->ml_ms = (uint16_t)(fc->ml_ms + JUDGEMENT_MS);
}

void motor_loss_reset(fc_t *fc)
{
    fc->ml_count = 0;
    fc->ml_lost = 0;
    fc->ml_ms = 0;
}

void motor_loss_step(fc_t *fc)
{
    if (fc->ml_lost) return;
    /* not a motor's loss: a key's own commands (and a tilt key's after), the takeoff's watch (a
     * lift-off from a slope levels as a key's start does), the ground under a leg (a touchdown
     * being judged), a rig that holds the craft (its integrators wind up against it) */
    if (fc->in_axis[IN_X] || fc->in_axis[IN_Y] || fc->in_axis[IN_R] || fc->ahrs.quiet_ticks < FW_GF_ACC_QUIET_TICKS ||
        fc->now_us - fc->phase_since_us < FW_TAKEOFF_WATCH_MS * 1000UL || fc->touchdown_ticks || fc->held) {
        fc->ml_count = 0;
        fc->ml_ms = 0;
        return;
    }
    uint8_t top = 0;
    uint16_t first = 0, second = 0;
    for (uint8_t i = 0; i < 6; i++) {
        uint16_t w = fc->rpm_cmd[i];
        if (w > first) {
            second = first;
            first = w;
            top = i;
        } else if (w > second) {
            second = w;
        }
    }
    if (first - second > FW_ML_EXCESS_RPM && (top == fc->ml_cand || fc->ml_count == 0)) {
        fc->ml_cand = top;
        run_on(fc);
        if (++fc->ml_count >= FW_ML_DECIDE_JUDGEMENTS) {
            fc->ml_lost = (uint8_t)(top + 1);
            status_post(fc, EV_THRUST_LOSS, fc->ml_lost);
        }
    } else if (fc->ml_count > 2) {
        fc->ml_count = (uint8_t)(fc->ml_count - 2);
        run_on(fc);
    } else {
        fc->ml_count = 0;
        fc->ml_ms = 0;
    }
}
#endif
