#include "failsafe.h"
#include "arming.h"
#include "input.h"

static uint8_t link_lost(const fc_t *fc)
{
    return fc->link_ever && TIME_AFTER(fc->now_us, fc->link_rx_us + FW_LINK_TIMEOUT_MS * 1000UL);
}

static uint8_t on_the_ground(const fc_t *fc)
{
    /* thrust-predicted |f_z| (counts x16) against the measured one */
    int64_t w2 = (int64_t)fc->collective_rpm * fc->collective_rpm;
    int32_t predicted = (int32_t)((w2 * FW_THRUST_COUNTS_X16_Q32) >> 32);
    int32_t measured = -fc->acc_x16[2];
    return measured > predicted + FW_TOUCHDOWN_MARGIN_X16;
}

void failsafe_step(fc_t *fc)
{
    uint8_t lost = link_lost(fc);
    if (fc->failsafe == FS_DESCENDING) {
        if (!lost) {
            fc->failsafe = FS_NONE;
            return;
        }
        input_clear(fc);
        fc->touchdown_ticks = on_the_ground(fc) ? (uint16_t)(fc->touchdown_ticks + 1) : 0;
        uint32_t ms = (fc->now_us - fc->failsafe_since_us) / 1000UL;
        if ((uint32_t)fc->touchdown_ticks * FW_CONTROL_DT_US >= FW_TOUCHDOWN_MS * 1000UL || ms >= FW_FS_LOCK_TIMEOUT_MS) {
            arming_lock(fc);
            fc->failsafe = FS_LOCKED;
        }
        return;
    }
    if (!lost) {
        if (fc->failsafe == FS_LOCKED && fc->phase != PHASE_LOCKED) fc->failsafe = FS_NONE;
        return;
    }
    if (fc->phase == PHASE_FLYING) {
        fc->failsafe = FS_DESCENDING;
        fc->failsafe_since_us = fc->now_us;
        fc->touchdown_ticks = 0;
        input_clear(fc);
    } else if (fc->phase != PHASE_LOCKED) {
        arming_lock(fc);
        fc->failsafe = FS_LOCKED;
    }
}
