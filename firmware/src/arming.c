#include "arming.h"
#include "accel.h"
#include "hal/hal.h"
#include "mavlink_cfg.h"
#include "sensors.h"
#include "statustext.h"

static void enter(fc_t *fc, uint8_t phase)
{
    fc->phase = phase;
    fc->phase_since_us = fc->now_us;
}

void arming_unlock_awaited(fc_t *fc, uint8_t sysid, uint8_t compid)
{
    fc->unlock_ack = UNLOCK_ACK_WAITING;
    fc->unlock_sysid = sysid;
    fc->unlock_compid = compid;
}

static void unlock_decided(fc_t *fc, uint8_t result)
{
    if (fc->unlock_ack != UNLOCK_ACK_WAITING) return; /* a keypad unlock: nobody waits */
    fc->unlock_ack = UNLOCK_ACK_DUE;
    fc->unlock_result = result;
}

void arming_level_decided(fc_t *fc, uint8_t passed)
{
    unlock_decided(fc, passed ? MAV_RESULT_ACCEPTED : MAV_RESULT_DENIED);
}

void arming_lock(fc_t *fc)
{
    /* locked with the calibration still running (a lock, the failsafe): that unlock failed */
    if (fc->phase == PHASE_ESC_START) unlock_decided(fc, MAV_RESULT_FAILED);
    enter(fc, PHASE_LOCKED);
    /* the stopped pulses at once, wherever the lock is taken: in the fast loop (the crash check,
     * the failsafe) or in the parser task after it (a lock or forced stop by command), so a
     * lock never holds the running pulses until the next tick's fast loop, on either board */
    for (uint8_t i = 0; i < 6; i++) {
        fc->pulse_halfus[i] = FW_PULSE_START_HALFUS;
        fc->rpm_cmd[i] = 0;
    }
    hal_pwm_write(fc->pulse_halfus);
}

uint8_t arming_in_flight(const fc_t *fc)
{
    return (fc->phase == PHASE_FLYING || fc->phase == PHASE_TAKEOFF) && !fc->landed;
}

uint8_t arming_request(fc_t *fc, uint8_t unlock, uint8_t force)
{
    if (!unlock) {
        if (arming_in_flight(fc) && !force) {
            fc->lock_refusals++;
            status_post(fc, EV_LOCK_REFUSED, 0);
            return MAV_RESULT_DENIED; /* a lone command must not drop the craft */
        }
        if (fc->phase != PHASE_LOCKED) status_post(fc, arming_in_flight(fc) ? EV_LOCK_FORCED : EV_LOCKED, 0);
        arming_lock(fc);
        if (fc->failsafe == FS_DESCENDING) fc->failsafe = FS_NONE;
        return MAV_RESULT_ACCEPTED;
    }
    if (fc->phase == PHASE_ESC_START && !fc->level_ok) return MAV_RESULT_IN_PROGRESS; /* still calibrating */
    if (fc->phase != PHASE_LOCKED) return MAV_RESULT_ACCEPTED; /* already unlocked */
    if (!fc->clock_ok) { /* wrong clock: wrong pulse widths */
        status_post(fc, EV_UNLOCK_CLOCK, 0);
        return MAV_RESULT_DENIED;
    }
    uint8_t why = sensors_unlock_refusal(fc); /* another board, a part missing, failed or not up yet */
    if (why) {
        status_post(fc, why, 0);
        return MAV_RESULT_DENIED;
    }
    if (fc->in_axis[IN_Z] > 0) { /* collective not at minimum */
        status_post(fc, EV_UNLOCK_ASCEND, 0);
        return MAV_RESULT_DENIED;
    }
    status_post(fc, EV_UNLOCK, 0);
    fc->failsafe = FS_NONE;
    accel_level_begin(fc);
    enter(fc, PHASE_ESC_START);
    return MAV_RESULT_IN_PROGRESS; /* the level calibration decides (app.c) */
}

void arming_step(fc_t *fc)
{
    /* in microseconds: the same test as whole milliseconds, without a ~600-cycle divide */
    uint32_t in_phase_us = fc->now_us - fc->phase_since_us;
    switch (fc->phase) {
    case PHASE_ESC_START:
        if (in_phase_us >= FW_ESC_START_MS * 1000UL && fc->level_ok) {
            fc->crash = CRASH_NONE; /* the unlock went through: a crash's cause is shown until now */
            enter(fc, PHASE_STANDBY);
        }
        break;
    case PHASE_STANDBY:
        if (fc->in_axis[IN_Z] > 0) enter(fc, PHASE_TAKEOFF); /* first ascend */
        break;
    case PHASE_TAKEOFF:
        if (in_phase_us >= FW_TAKEOFF_MS * 1000UL) enter(fc, PHASE_FLYING);
        break;
    default:
        break;
    }
}
