/* Pilot input: MANUAL_CONTROL axes, and the paper's raw keypad bytes, in simulated time.
 *
 * MANUAL_CONTROL sets the four axes; they stay until KEY_HOLD_TIMEOUT_MS passes without
 * another one (the ground station resends at 20 Hz while a key is active).
 *
 * A raw digit '1'..'9' (protocol/keys.toml [raw]) counts only inside a RUN: the same digit,
 * each byte alone on the line (KEY_RAW_QUIET_MS of silence before and after), the gaps between
 * them at a keypad's or a terminal's auto-repeat cadence (KEY_RAW_GAP_MIN_MS..GAP_MAX_MS; the
 * first gap may be as long as a terminal's repeat delay, KEY_RAW_FIRST_GAP_MAX_MS). Another
 * digit, a noise byte, a bad frame, or a gap out of the window ends the run. So:
 *  - a lone byte does nothing at all;
 *  - a motion key acts once its run has KEY_RAW_MOTION_RUN bytes, and stays active while the
 *    run goes on (until KEY_RAW_GAP_MAX_MS after its last byte);
 *  - '9' toggles the lock once its run has lasted KEY_RAW_TOGGLE_RUN_MS (in flight the lock is
 *    refused), and in flight a run of KEY_RAW_ESTOP_RUN_MS is the emergency stop. */
#ifndef INPUT_H
#define INPUT_H

#include "fc.h"

/* MANUAL_CONTROL's axes (x forward, y right, z climb, r clockwise, +-1000), held for hold_us. */
void input_axes(fc_t *fc, int16_t x, int16_t y, int16_t z, int16_t r, uint32_t hold_us);
/* RC_CHANNELS_OVERRIDE (ArduCopter's channel map: 1 roll, 2 pitch, 3 throttle, 4 yaw; 1000-2000 us,
 * 1500 centre, ch2 low = forward): onto the same axes, held RC_OVERRIDE_TIME (fc->rc_hold_us).
 * Throttle's centre is the hover: above it climbs (key 7), below descends (8). Dead bands as
 * ArduCopter's defaults: +-RC_DEAD_US on the sticks, +-RC_THR_DEAD_US on the throttle. 0 or
 * UINT16_MAX (released, ignored) is no input. Nothing here unlocks. */
#define RC_DEAD_US 30
#define RC_THR_DEAD_US 100
void input_rc_override(fc_t *fc, uint16_t ch1, uint16_t ch2, uint16_t ch3, uint16_t ch4);
/* Every received byte passes here first. */
void input_rx_byte_seen(fc_t *fc);
/* A byte the MAVLink parser saw while idle: maybe a keypad byte. */
void input_idle_byte(fc_t *fc, uint8_t byte);
/* Noise on the line (a byte that is neither a digit nor in a good frame, a bad frame): it
 * ends any keypad run. A good frame (a ground station's heartbeat) does not. */
void input_noise(fc_t *fc);
void input_poll(fc_t *fc);
void input_clear(fc_t *fc);

#endif
