/* Held and released keys, in simulated time (the rules are in input.h). */
#include "input.h"
#include "arming.h"
#include <hexsil_keys.h>

/* fc_t.raw_pending: the digit 1..9, or */
#define RAW_LOOSE 0x7Fu    /* a loose byte that is no digit alone: noise, a bad frame, a digit in a burst */
#define RAW_IN_FRAME 0x80u /* with: a frame began in its quiet time after, its outcome not known yet */

static const uint8_t key_axis[10] = KEY_AXIS_TABLE;
static const int8_t key_sign[10] = KEY_SIGN_TABLE;

static void update_keys(fc_t *fc)
{
    uint16_t keys = 0;
    for (uint8_t k = 1; k <= 8; k++) {
        int16_t v = fc->in_axis[key_axis[k]];
        if ((key_sign[k] > 0 && v > 0) || (key_sign[k] < 0 && v < 0)) keys |= (uint16_t)(1u << (k - 1));
    }
    fc->keys = keys;
}

static int16_t clamp_axis(int16_t v)
{
    if (v > KEY_AXIS_FULL_SCALE) return KEY_AXIS_FULL_SCALE;
    if (v < -KEY_AXIS_FULL_SCALE) return -KEY_AXIS_FULL_SCALE;
    return v;
}

void input_axes(fc_t *fc, int16_t x, int16_t y, int16_t z, int16_t r, uint32_t hold_us)
{
    /* INT16_MAX marks an unused axis in MAVLink */
    fc->in_axis[IN_X] = (x == INT16_MAX) ? 0 : clamp_axis(x);
    fc->in_axis[IN_Y] = (y == INT16_MAX) ? 0 : clamp_axis(y);
    fc->in_axis[IN_Z] = (z == INT16_MAX) ? 0 : clamp_axis(z);
    fc->in_axis[IN_R] = (r == INT16_MAX) ? 0 : clamp_axis(r);
    fc->in_until_us = fc->now_us + hold_us;
    update_keys(fc);
}

/* RC_CHANNELS_OVERRIDE's sticks (us) to the axes: 1500 is the centre, +-500 full scale, within
 * the dead band nothing (ArduCopter's default channel map and reversals: ch2 low is forward) */
static int16_t stick(uint16_t pwm, uint16_t dead, int8_t sign)
{
    if (pwm == 0 || pwm == UINT16_MAX) return 0; /* released or ignored: no input */
    int16_t d = (int16_t)((pwm > 2000 ? 2000 : pwm < 1000 ? 1000 : pwm) - 1500);
    if (d <= (int16_t)dead && d >= -(int16_t)dead) return 0;
    return (int16_t)(sign * 2 * d);
}

void input_rc_override(fc_t *fc, uint16_t ch1, uint16_t ch2, uint16_t ch3, uint16_t ch4)
{
    input_axes(fc, stick(ch2, RC_DEAD_US, -1), stick(ch1, RC_DEAD_US, 1), stick(ch3, RC_THR_DEAD_US, 1),
               stick(ch4, RC_DEAD_US, 1), fc->rc_hold_us);
}

static void run_end(fc_t *fc)
{
    fc->run_key = 0;
    fc->run_count = 0;
}

/* A motion key from a raw run: the axis it moves, until just after the run's next byte is due. */
static void motion_from_run(fc_t *fc, uint8_t key)
{
    for (uint8_t a = 0; a < 4; a++) fc->in_axis[a] = 0;
    fc->in_axis[key_axis[key]] = (int16_t)(key_sign[key] * KEY_AXIS_FULL_SCALE);
    fc->in_until_us = fc->now_us + KEY_RAW_GAP_MAX_MS * 1000UL;
    update_keys(fc);
}

static void lock_key_from_run(fc_t *fc, uint32_t run_ms)
{
    if (fc->run_acted == 0 && run_ms >= KEY_RAW_TOGGLE_RUN_MS) {
        fc->run_acted = 1;
        (void)arming_request(fc, fc->phase == PHASE_LOCKED, 0); /* refused in flight */
    }
    if (fc->run_acted == 1 && run_ms >= KEY_RAW_ESTOP_RUN_MS && arming_in_flight(fc)) {
        fc->run_acted = 2;
        (void)arming_request(fc, 0, 1); /* held for seconds: the pilot means it */
    }
}

/* A lone digit, confirmed at time t (its quiet time after has passed). */
static void lone_digit(fc_t *fc, uint8_t key, uint32_t t)
{
    uint32_t gap_ms = (t - fc->run_last_us) / 1000UL;
    uint32_t gap_max = fc->run_count == 1 ? KEY_RAW_FIRST_GAP_MAX_MS : KEY_RAW_GAP_MAX_MS;
    if (fc->run_key == key && gap_ms >= KEY_RAW_GAP_MIN_MS && gap_ms <= gap_max && fc->run_count < 0xFFFF) {
        fc->run_count++;
    } else {
        fc->run_key = key;
        fc->run_count = 1;
        fc->run_start_us = t;
        fc->run_acted = 0;
    }
    fc->run_last_us = t;
    if (key == KEY_UNLOCK_LOCK) lock_key_from_run(fc, (t - fc->run_start_us) / 1000UL);
    else if (fc->run_count >= KEY_RAW_MOTION_RUN) motion_from_run(fc, key);
}

/* The loose byte pending (fc.h: raw_pending) is decided once its quiet time after has passed
 * with no frame still open: a digit alone counts, the rest is forgotten. */
static uint8_t quiet_after_passed(const fc_t *fc)
{
    return TIME_AFTER(fc->now_us, fc->raw_pending_us + KEY_RAW_QUIET_MS * 1000UL);
}

static void decide(fc_t *fc)
{
    uint8_t key = fc->raw_pending;
    fc->raw_pending = 0;
    if (key != RAW_LOOSE) lone_digit(fc, key, fc->raw_pending_us); /* a keypad has no keepalive: no link timer */
}

/* Called before anything that came later acts, so the digits and the run's ends keep their order. */
static void settle(fc_t *fc)
{
    if (fc->raw_pending && !(fc->raw_pending & RAW_IN_FRAME) && quiet_after_passed(fc)) decide(fc);
}

/* A loose byte at t that is no digit alone (so far): whatever is pending is not alone either, and
 * the run ends; it is pending now, for the quiet time of the bytes after it. */
static void loose(fc_t *fc, uint32_t t)
{
    run_end(fc);
    fc->raw_pending = RAW_LOOSE;
    fc->raw_pending_us = t;
}

void input_idle_byte(fc_t *fc, uint8_t byte)
{
    settle(fc);
    if (byte >= '1' && byte <= '9' && fc->raw_pending == 0) { /* nothing loose in its quiet time before */
        fc->raw_pending = (uint8_t)(byte - '0');
        fc->raw_pending_us = fc->now_us;
    } else {
        loose(fc, fc->now_us); /* noise, or a digit in a burst */
    }
}

/* Every byte of every frame passes here: the common cases return at once (a leaf on the AVR). */
void input_frame_byte(fc_t *fc)
{
    uint8_t p = fc->raw_pending;
    if (p == 0 || (p & RAW_IN_FRAME)) return; /* nothing pending, or already waiting on this frame */
    if (quiet_after_passed(fc)) decide(fc);   /* the frame began after the quiet time */
    else fc->raw_pending = (uint8_t)(p | RAW_IN_FRAME); /* inside it: wait for the frame's outcome */
}

void input_frame_good(fc_t *fc)
{
    fc->raw_pending &= (uint8_t)~RAW_IN_FRAME;
    settle(fc);
}

void input_frame_bad(fc_t *fc, uint32_t last_us)
{
    loose(fc, last_us);
}

void input_poll(fc_t *fc)
{
    settle(fc);
    if (TIME_AFTER(fc->now_us, fc->in_until_us)) input_clear(fc);
}

void input_clear(fc_t *fc)
{
    for (uint8_t a = 0; a < 4; a++) fc->in_axis[a] = 0;
    fc->keys = 0;
}
