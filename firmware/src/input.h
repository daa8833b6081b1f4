/* Pilot input: MANUAL_CONTROL axes, and the paper's raw keypad bytes, in simulated time.
 *
 * MANUAL_CONTROL sets the four axes; they stay until KEY_HOLD_TIMEOUT_MS passes without
 * another one (the ground station resends at 20 Hz while a key is active).
 *
 * A raw digit '1'..'9' (protocol/keys.toml [raw]) counts only inside a RUN: the same digit,
 * each byte alone on the line, the gaps between them at a keypad's or a terminal's auto-repeat
 * cadence (KEY_RAW_GAP_MIN_MS..GAP_MAX_MS; the first gap may be as long as a terminal's repeat
 * delay, KEY_RAW_FIRST_GAP_MAX_MS). ALONE: no loose byte within KEY_RAW_QUIET_MS before or
 * after it; LOOSE is every byte outside a good frame (a digit, a noise byte, each byte of a bad
 * frame). A GOOD frame is one whose CRC checked (a ground station's heartbeat): it may begin
 * inside a digit's quiet time after, or end inside its quiet time before, and the digit is
 * still alone. A BAD frame: a bad CRC, cut short, too long for this dialect, or a message
 * outside it (link.c's rx_unknown: its CRC cannot be checked here, so a random burst can make
 * one). A digit whose quiet time after passes while a frame is still coming waits for that
 * frame's outcome: good, the digit counts; bad, the run ends. All in the order the bytes came
 * (a digit whose quiet time has passed counts before the next byte acts), in simulated time.
 * What ends a run, and nothing else: another digit, a digit not alone, a noise byte, a bad
 * frame wherever it falls, a gap out of the window. So:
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
/* The receive side (link.c) says what each byte it got was, in order, at fc->now_us: */
/* a byte outside any frame: a keypad digit, or noise */
void input_idle_byte(fc_t *fc, uint8_t byte);
/* a byte of a frame whose outcome is not known yet (from its first, STX) */
void input_frame_byte(fc_t *fc);
/* the last byte of a good frame */
void input_frame_good(fc_t *fc);
/* a frame that turned out bad: its bytes were noise, the last of them at last_us (now, or the
 * last byte of a frame cut short); it ends any keypad run */
void input_frame_bad(fc_t *fc, uint32_t last_us);
void input_poll(fc_t *fc);
void input_clear(fc_t *fc);

#endif
