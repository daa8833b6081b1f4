/* Held and released keys, in simulated time:
 *  - MANUAL_CONTROL sets the four axes; they stay until KEY_HOLD_TIMEOUT_MS passes without
 *    another one (the ground station resends at 20 Hz while a key is active), then all
 *    return to 0: the key is released.
 *  - A raw keypad byte '1'..'9' that arrives alone (KEY_RAW_QUIET_MS of silence before and
 *    after) counts as a press held for KEY_RAW_PRESS_MS; repeats extend it. Bytes in a burst
 *    (garbage, or a frame) are never keys, so line noise cannot unlock the craft. */
#include "input.h"
#include "arming.h"
#include "../../protocol/generated/c/hexsil_keys.h"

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

void input_manual_control(fc_t *fc, int16_t x, int16_t y, int16_t z, int16_t r)
{
    /* INT16_MAX marks an unused axis in MAVLink */
    fc->in_axis[IN_X] = (x == INT16_MAX) ? 0 : clamp_axis(x);
    fc->in_axis[IN_Y] = (y == INT16_MAX) ? 0 : clamp_axis(y);
    fc->in_axis[IN_Z] = (z == INT16_MAX) ? 0 : clamp_axis(z);
    fc->in_axis[IN_R] = (r == INT16_MAX) ? 0 : clamp_axis(r);
    fc->in_until_us = fc->now_us + KEY_HOLD_TIMEOUT_MS * 1000UL;
    update_keys(fc);
}

void input_key_press(fc_t *fc, uint8_t key)
{
    if (key == KEY_UNLOCK_LOCK) {
        arming_toggle(fc);
        return;
    }
    if (key < 1 || key > 8) return;
    for (uint8_t a = 0; a < 4; a++) fc->in_axis[a] = 0;
    fc->in_axis[key_axis[key]] = (int16_t)(key_sign[key] * KEY_AXIS_FULL_SCALE);
    fc->in_until_us = fc->now_us + KEY_RAW_PRESS_MS * 1000UL;
    update_keys(fc);
}

void input_rx_byte_seen(fc_t *fc)
{
    if (fc->raw_pending && !TIME_AFTER(fc->now_us, fc->raw_pending_us + KEY_RAW_QUIET_MS * 1000UL))
        fc->raw_pending = 0; /* another byte too soon: it was not a lone keypress */
}

void input_idle_byte(fc_t *fc, uint8_t byte)
{
    uint8_t quiet_before = !fc->rx_seen || TIME_AFTER(fc->now_us, fc->last_rx_us + KEY_RAW_QUIET_MS * 1000UL);
    if (byte >= '1' && byte <= '9' && quiet_before) {
        fc->raw_pending = byte;
        fc->raw_pending_us = fc->now_us;
    }
}

void input_poll(fc_t *fc)
{
    if (fc->raw_pending && TIME_AFTER(fc->now_us, fc->raw_pending_us + KEY_RAW_QUIET_MS * 1000UL)) {
        uint8_t key = (uint8_t)(fc->raw_pending - '0');
        fc->raw_pending = 0;
        input_key_press(fc, key); /* a keypad has no keepalive: it does not feed the link timer */
    }
    if (TIME_AFTER(fc->now_us, fc->in_until_us)) input_clear(fc);
}

void input_clear(fc_t *fc)
{
    for (uint8_t a = 0; a < 4; a++) fc->in_axis[a] = 0;
    fc->keys = 0;
}
