#include "failsafe.h"
#include "arming.h"
#include "input.h"
#include "statustext.h"

static uint8_t link_lost(const fc_t *fc)
{
    return fc->link_ever && TIME_AFTER(fc->now_us, fc->link_rx_us + fc->fs_timeout_us);
}

void failsafe_step(fc_t *fc)
{
    uint8_t lost = link_lost(fc);
    switch (fc->failsafe) {
    case FS_DESCENDING:
        if (!lost) {
            fc->failsafe = FS_NONE;
            status_post(fc, EV_FS_CLEARED, 0);
        } else if (fc->landed) {
            arming_lock(fc);
            fc->failsafe = FS_LOCKED;
            status_post(fc, EV_FS_LANDED, 0);
        } else {
            input_clear(fc);
        }
        return;
    case FS_LOCKED:
        if (!lost) {
            if (fc->phase != PHASE_LOCKED) fc->failsafe = FS_NONE;
            return;
        }
        break; /* still lost: whatever unlocks meanwhile is handled as below */
    default:
        if (!lost) return;
        break;
    }
    /* FS_GCS_ENABLE 0: nothing in flight (the keys expire, the height holds); but a craft seen
     * landed, its motors spinning on the ground, is locked as in standby, whatever the value */
    uint8_t in_air = (fc->phase == PHASE_FLYING || fc->phase == PHASE_TAKEOFF) && !(fc->landed && !fc->tune.fs_action);
    if (in_air) {
        if (!fc->tune.fs_action) return;
        fc->failsafe = FS_DESCENDING;
        fc->failsafe_since_us = fc->now_us;
        input_clear(fc);
        status_post(fc, EV_FS_DESCENT, 0);
    } else if (fc->phase != PHASE_LOCKED) {
        arming_lock(fc);
        fc->failsafe = FS_LOCKED;
        status_post(fc, EV_FS_GROUND, 0);
    }
}
