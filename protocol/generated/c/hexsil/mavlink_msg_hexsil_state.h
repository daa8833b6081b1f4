#pragma once
// MESSAGE HEXSIL_STATE PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_HEXSIL_STATE 42901

MAVPACKED(
typedef struct __mavlink_hexsil_state_t {
 uint32_t time_boot_ms; /*< [ms] Firmware time.*/
 uint32_t parse_errors; /*<  Bad frames dropped by the parser: bad CRC, oversize, or cut short (inter-byte timeout). Frames, not bytes. Frames of messages outside the dialect are counted in rx_unknown instead.*/
 uint32_t rx_noise; /*<  Bytes outside any frame that are no keypad digit.*/
 uint32_t rx_frames; /*<  Valid frames received.*/
 uint16_t collective_rpm; /*< [rpm] Collective rotor speed.*/
 int16_t roll_est_cdeg; /*< [cdeg] Roll estimate.*/
 int16_t pitch_est_cdeg; /*< [cdeg] Pitch estimate.*/
 int16_t roll_acc_cdeg; /*< [cdeg] Roll seen by the accelerometer alone.*/
 int16_t pitch_acc_cdeg; /*< [cdeg] Pitch seen by the accelerometer alone.*/
 uint16_t keys; /*<  Active motion keys: bit k-1 for key k.*/
 uint16_t link_age_ms; /*< [ms] Time since the last valid frame from the bound ground station (SYSID_MYGCS): the link-loss failsafe's clock. 65535: none yet.*/
 uint16_t lock_refusals; /*<  Locks refused in flight (no force code, no touchdown).*/
 uint16_t tx_dropped; /*<  Telemetry messages skipped for lack of bandwidth.*/
 uint8_t landed; /*<  1: touchdown detected (the lock is allowed).*/
 uint8_t phase; /*<  Arming phase.*/
 uint8_t failsafe; /*<  Failsafe state.*/
 uint8_t frame_mode; /*<  0 quasi-* (X), 1 * (+).*/
 uint32_t clock_hz; /*< [Hz] CPU clock the board measured at start against its watchdog oscillator, rounded to 100 kHz (the simulated boards report the nominal clock).*/
 uint8_t clock_ok; /*<  1: the measured clock is the one the firmware was built for. 0: a mismatch (fuses not set, wrong crystal): unlock is refused and the ESCs get no pulses.*/
 uint8_t held; /*<  1: the accelerometer sees gravity (standing, or flying held by the lab seat or a rig, judged at takeoff): the tilt is measured and a weak motor is found. 0: free flight: the tilt is the model's, the accelerometer cannot see it (docs/firmware.md, the limits).*/
 uint16_t level_refusals; /*<  Unlocks refused by the level calibration: the craft was not standing level, or the accelerometer is past its datasheet limits.*/
 uint8_t vert_mode; /*<  0 rate: keys 7/8 command a climb rate of +-1 m/s and a released key holds the height. 1 paper: the paper's open-loop collective.*/
 int16_t climb_est_cms; /*< [cm/s] Climb rate the firmware estimates (up positive): the accelerometer's vertical specific force integrated since the flight began (firmware/src/vertical.h); it drifts.*/
 int16_t height_est_dm; /*< [dm] Height above the takeoff point the firmware estimates, the climb rate integrated; it drifts.*/
 uint8_t vert_state; /*<  What the vertical law is doing.*/
 int16_t trim_rpm; /*< [rpm] The vertical law's trim: the rpm over the airframe model's hover the craft needs (its motors, propellers, ESCs and load; a weak motor shows here).*/
 uint8_t crash; /*<  The crash check's last cause (firmware/src/crash.h: the motors stopped at once), reported until the next unlock that goes through (the level calibration passed).*/
 uint16_t crash_count; /*<  Crashes detected since start.*/
 uint32_t rx_unknown; /*<  Frames of messages outside this dialect (a tool's request the firmware has no use for): well framed, but their CRC cannot be checked here, or longer than any message here. Counted apart from parse_errors; also SYS_STATUS.errors_count1.*/
 uint16_t ignored_commands; /*<  Frames from a station other than the bound one (the parameter SYSID_MYGCS) that would command this craft, not obeyed: COMMAND_LONG (answered DENIED) but the requests of a message, PARAM_SET, MANUAL_CONTROL, RC_CHANNELS_OVERRIDE, addressed to this craft or to every system. A watching station's heartbeats and reads are not counted. Stops at 65535.*/
 uint8_t board; /*<  The board the firmware was built for (sil/airframe/boards/*.toml id): 0 paper, 1 gyro. With the fields after it (0 on the paper's board), last, so that the paper board's zeros are truncated (MAVLink 2) and its frames keep their bytes.*/
 uint8_t motor_lost; /*<  The motor the firmware found lost this flight (1-6, firmware/src/motor_loss.h: the gyro board), flown on the other four with yaw given up until it is locked; 0: none. STATUSTEXT says it once ("Potential Thrust Loss (N)"); this says it at every state.*/
 uint16_t motor_loss_ms; /*< [ms] How long the firmware took to name it: from the first judgement the motor stood out (its command far above every other's) to the naming. What the fault's start to that first judgement took, the firmware cannot know. 0 while none is named.*/
}) mavlink_hexsil_state_t;

#define MAVLINK_MSG_ID_HEXSIL_STATE_LEN 67
#define MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN 38
#define MAVLINK_MSG_ID_42901_LEN 67
#define MAVLINK_MSG_ID_42901_MIN_LEN 38

#define MAVLINK_MSG_ID_HEXSIL_STATE_CRC 102
#define MAVLINK_MSG_ID_42901_CRC 102



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_HEXSIL_STATE { \
    42901, \
    "HEXSIL_STATE", \
    33, \
    {  { "time_boot_ms", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_state_t, time_boot_ms) }, \
         { "collective_rpm", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_hexsil_state_t, collective_rpm) }, \
         { "roll_est_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 18, offsetof(mavlink_hexsil_state_t, roll_est_cdeg) }, \
         { "pitch_est_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 20, offsetof(mavlink_hexsil_state_t, pitch_est_cdeg) }, \
         { "roll_acc_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 22, offsetof(mavlink_hexsil_state_t, roll_acc_cdeg) }, \
         { "pitch_acc_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 24, offsetof(mavlink_hexsil_state_t, pitch_acc_cdeg) }, \
         { "keys", NULL, MAVLINK_TYPE_UINT16_T, 0, 26, offsetof(mavlink_hexsil_state_t, keys) }, \
         { "link_age_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 28, offsetof(mavlink_hexsil_state_t, link_age_ms) }, \
         { "parse_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 4, offsetof(mavlink_hexsil_state_t, parse_errors) }, \
         { "rx_noise", NULL, MAVLINK_TYPE_UINT32_T, 0, 8, offsetof(mavlink_hexsil_state_t, rx_noise) }, \
         { "rx_frames", NULL, MAVLINK_TYPE_UINT32_T, 0, 12, offsetof(mavlink_hexsil_state_t, rx_frames) }, \
         { "lock_refusals", NULL, MAVLINK_TYPE_UINT16_T, 0, 30, offsetof(mavlink_hexsil_state_t, lock_refusals) }, \
         { "landed", NULL, MAVLINK_TYPE_UINT8_T, 0, 34, offsetof(mavlink_hexsil_state_t, landed) }, \
         { "tx_dropped", NULL, MAVLINK_TYPE_UINT16_T, 0, 32, offsetof(mavlink_hexsil_state_t, tx_dropped) }, \
         { "phase", NULL, MAVLINK_TYPE_UINT8_T, 0, 35, offsetof(mavlink_hexsil_state_t, phase) }, \
         { "failsafe", NULL, MAVLINK_TYPE_UINT8_T, 0, 36, offsetof(mavlink_hexsil_state_t, failsafe) }, \
         { "frame_mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 37, offsetof(mavlink_hexsil_state_t, frame_mode) }, \
         { "clock_hz", NULL, MAVLINK_TYPE_UINT32_T, 0, 38, offsetof(mavlink_hexsil_state_t, clock_hz) }, \
         { "clock_ok", NULL, MAVLINK_TYPE_UINT8_T, 0, 42, offsetof(mavlink_hexsil_state_t, clock_ok) }, \
         { "held", NULL, MAVLINK_TYPE_UINT8_T, 0, 43, offsetof(mavlink_hexsil_state_t, held) }, \
         { "level_refusals", NULL, MAVLINK_TYPE_UINT16_T, 0, 44, offsetof(mavlink_hexsil_state_t, level_refusals) }, \
         { "vert_mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 46, offsetof(mavlink_hexsil_state_t, vert_mode) }, \
         { "climb_est_cms", NULL, MAVLINK_TYPE_INT16_T, 0, 47, offsetof(mavlink_hexsil_state_t, climb_est_cms) }, \
         { "height_est_dm", NULL, MAVLINK_TYPE_INT16_T, 0, 49, offsetof(mavlink_hexsil_state_t, height_est_dm) }, \
         { "vert_state", NULL, MAVLINK_TYPE_UINT8_T, 0, 51, offsetof(mavlink_hexsil_state_t, vert_state) }, \
         { "trim_rpm", NULL, MAVLINK_TYPE_INT16_T, 0, 52, offsetof(mavlink_hexsil_state_t, trim_rpm) }, \
         { "crash", NULL, MAVLINK_TYPE_UINT8_T, 0, 54, offsetof(mavlink_hexsil_state_t, crash) }, \
         { "crash_count", NULL, MAVLINK_TYPE_UINT16_T, 0, 55, offsetof(mavlink_hexsil_state_t, crash_count) }, \
         { "rx_unknown", NULL, MAVLINK_TYPE_UINT32_T, 0, 57, offsetof(mavlink_hexsil_state_t, rx_unknown) }, \
         { "ignored_commands", NULL, MAVLINK_TYPE_UINT16_T, 0, 61, offsetof(mavlink_hexsil_state_t, ignored_commands) }, \
         { "board", NULL, MAVLINK_TYPE_UINT8_T, 0, 63, offsetof(mavlink_hexsil_state_t, board) }, \
         { "motor_lost", NULL, MAVLINK_TYPE_UINT8_T, 0, 64, offsetof(mavlink_hexsil_state_t, motor_lost) }, \
         { "motor_loss_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 65, offsetof(mavlink_hexsil_state_t, motor_loss_ms) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_HEXSIL_STATE { \
    "HEXSIL_STATE", \
    33, \
    {  { "time_boot_ms", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_state_t, time_boot_ms) }, \
         { "collective_rpm", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_hexsil_state_t, collective_rpm) }, \
         { "roll_est_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 18, offsetof(mavlink_hexsil_state_t, roll_est_cdeg) }, \
         { "pitch_est_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 20, offsetof(mavlink_hexsil_state_t, pitch_est_cdeg) }, \
         { "roll_acc_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 22, offsetof(mavlink_hexsil_state_t, roll_acc_cdeg) }, \
         { "pitch_acc_cdeg", NULL, MAVLINK_TYPE_INT16_T, 0, 24, offsetof(mavlink_hexsil_state_t, pitch_acc_cdeg) }, \
         { "keys", NULL, MAVLINK_TYPE_UINT16_T, 0, 26, offsetof(mavlink_hexsil_state_t, keys) }, \
         { "link_age_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 28, offsetof(mavlink_hexsil_state_t, link_age_ms) }, \
         { "parse_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 4, offsetof(mavlink_hexsil_state_t, parse_errors) }, \
         { "rx_noise", NULL, MAVLINK_TYPE_UINT32_T, 0, 8, offsetof(mavlink_hexsil_state_t, rx_noise) }, \
         { "rx_frames", NULL, MAVLINK_TYPE_UINT32_T, 0, 12, offsetof(mavlink_hexsil_state_t, rx_frames) }, \
         { "lock_refusals", NULL, MAVLINK_TYPE_UINT16_T, 0, 30, offsetof(mavlink_hexsil_state_t, lock_refusals) }, \
         { "landed", NULL, MAVLINK_TYPE_UINT8_T, 0, 34, offsetof(mavlink_hexsil_state_t, landed) }, \
         { "tx_dropped", NULL, MAVLINK_TYPE_UINT16_T, 0, 32, offsetof(mavlink_hexsil_state_t, tx_dropped) }, \
         { "phase", NULL, MAVLINK_TYPE_UINT8_T, 0, 35, offsetof(mavlink_hexsil_state_t, phase) }, \
         { "failsafe", NULL, MAVLINK_TYPE_UINT8_T, 0, 36, offsetof(mavlink_hexsil_state_t, failsafe) }, \
         { "frame_mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 37, offsetof(mavlink_hexsil_state_t, frame_mode) }, \
         { "clock_hz", NULL, MAVLINK_TYPE_UINT32_T, 0, 38, offsetof(mavlink_hexsil_state_t, clock_hz) }, \
         { "clock_ok", NULL, MAVLINK_TYPE_UINT8_T, 0, 42, offsetof(mavlink_hexsil_state_t, clock_ok) }, \
         { "held", NULL, MAVLINK_TYPE_UINT8_T, 0, 43, offsetof(mavlink_hexsil_state_t, held) }, \
         { "level_refusals", NULL, MAVLINK_TYPE_UINT16_T, 0, 44, offsetof(mavlink_hexsil_state_t, level_refusals) }, \
         { "vert_mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 46, offsetof(mavlink_hexsil_state_t, vert_mode) }, \
         { "climb_est_cms", NULL, MAVLINK_TYPE_INT16_T, 0, 47, offsetof(mavlink_hexsil_state_t, climb_est_cms) }, \
         { "height_est_dm", NULL, MAVLINK_TYPE_INT16_T, 0, 49, offsetof(mavlink_hexsil_state_t, height_est_dm) }, \
         { "vert_state", NULL, MAVLINK_TYPE_UINT8_T, 0, 51, offsetof(mavlink_hexsil_state_t, vert_state) }, \
         { "trim_rpm", NULL, MAVLINK_TYPE_INT16_T, 0, 52, offsetof(mavlink_hexsil_state_t, trim_rpm) }, \
         { "crash", NULL, MAVLINK_TYPE_UINT8_T, 0, 54, offsetof(mavlink_hexsil_state_t, crash) }, \
         { "crash_count", NULL, MAVLINK_TYPE_UINT16_T, 0, 55, offsetof(mavlink_hexsil_state_t, crash_count) }, \
         { "rx_unknown", NULL, MAVLINK_TYPE_UINT32_T, 0, 57, offsetof(mavlink_hexsil_state_t, rx_unknown) }, \
         { "ignored_commands", NULL, MAVLINK_TYPE_UINT16_T, 0, 61, offsetof(mavlink_hexsil_state_t, ignored_commands) }, \
         { "board", NULL, MAVLINK_TYPE_UINT8_T, 0, 63, offsetof(mavlink_hexsil_state_t, board) }, \
         { "motor_lost", NULL, MAVLINK_TYPE_UINT8_T, 0, 64, offsetof(mavlink_hexsil_state_t, motor_lost) }, \
         { "motor_loss_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 65, offsetof(mavlink_hexsil_state_t, motor_loss_ms) }, \
         } \
}
#endif

/**
 * @brief Pack a hexsil_state message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param collective_rpm [rpm] Collective rotor speed.
 * @param roll_est_cdeg [cdeg] Roll estimate.
 * @param pitch_est_cdeg [cdeg] Pitch estimate.
 * @param roll_acc_cdeg [cdeg] Roll seen by the accelerometer alone.
 * @param pitch_acc_cdeg [cdeg] Pitch seen by the accelerometer alone.
 * @param keys  Active motion keys: bit k-1 for key k.
 * @param link_age_ms [ms] Time since the last valid frame from the bound ground station (SYSID_MYGCS): the link-loss failsafe's clock. 65535: none yet.
 * @param parse_errors  Bad frames dropped by the parser: bad CRC, oversize, or cut short (inter-byte timeout). Frames, not bytes. Frames of messages outside the dialect are counted in rx_unknown instead.
 * @param rx_noise  Bytes outside any frame that are no keypad digit.
 * @param rx_frames  Valid frames received.
 * @param lock_refusals  Locks refused in flight (no force code, no touchdown).
 * @param landed  1: touchdown detected (the lock is allowed).
 * @param tx_dropped  Telemetry messages skipped for lack of bandwidth.
 * @param phase  Arming phase.
 * @param failsafe  Failsafe state.
 * @param frame_mode  0 quasi-* (X), 1 * (+).
 * @param clock_hz [Hz] CPU clock the board measured at start against its watchdog oscillator, rounded to 100 kHz (the simulated boards report the nominal clock).
 * @param clock_ok  1: the measured clock is the one the firmware was built for. 0: a mismatch (fuses not set, wrong crystal): unlock is refused and the ESCs get no pulses.
 * @param held  1: the accelerometer sees gravity (standing, or flying held by the lab seat or a rig, judged at takeoff): the tilt is measured and a weak motor is found. 0: free flight: the tilt is the model's, the accelerometer cannot see it (docs/firmware.md, the limits).
 * @param level_refusals  Unlocks refused by the level calibration: the craft was not standing level, or the accelerometer is past its datasheet limits.
 * @param vert_mode  0 rate: keys 7/8 command a climb rate of +-1 m/s and a released key holds the height. 1 paper: the paper's open-loop collective.
 * @param climb_est_cms [cm/s] Climb rate the firmware estimates (up positive): the accelerometer's vertical specific force integrated since the flight began (firmware/src/vertical.h); it drifts.
 * @param height_est_dm [dm] Height above the takeoff point the firmware estimates, the climb rate integrated; it drifts.
 * @param vert_state  What the vertical law is doing.
 * @param trim_rpm [rpm] The vertical law's trim: the rpm over the airframe model's hover the craft needs (its motors, propellers, ESCs and load; a weak motor shows here).
 * @param crash  The crash check's last cause (firmware/src/crash.h: the motors stopped at once), reported until the next unlock that goes through (the level calibration passed).
 * @param crash_count  Crashes detected since start.
 * @param rx_unknown  Frames of messages outside this dialect (a tool's request the firmware has no use for): well framed, but their CRC cannot be checked here, or longer than any message here. Counted apart from parse_errors; also SYS_STATUS.errors_count1.
 * @param ignored_commands  Frames from a station other than the bound one (the parameter SYSID_MYGCS) that would command this craft, not obeyed: COMMAND_LONG (answered DENIED) but the requests of a message, PARAM_SET, MANUAL_CONTROL, RC_CHANNELS_OVERRIDE, addressed to this craft or to every system. A watching station's heartbeats and reads are not counted. Stops at 65535.
 * @param board  The board the firmware was built for (sil/airframe/boards/*.toml id): 0 paper, 1 gyro. With the fields after it (0 on the paper's board), last, so that the paper board's zeros are truncated (MAVLink 2) and its frames keep their bytes.
 * @param motor_lost  The motor the firmware found lost this flight (1-6, firmware/src/motor_loss.h: the gyro board), flown on the other four with yaw given up until it is locked; 0: none. STATUSTEXT says it once ("Potential Thrust Loss (N)"); this says it at every state.
 * @param motor_loss_ms [ms] How long the firmware took to name it: from the first judgement the motor stood out (its command far above every other's) to the naming. What the fault's start to that first judgement took, the firmware cannot know. 0 while none is named.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_state_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t time_boot_ms, uint16_t collective_rpm, int16_t roll_est_cdeg, int16_t pitch_est_cdeg, int16_t roll_acc_cdeg, int16_t pitch_acc_cdeg, uint16_t keys, uint16_t link_age_ms, uint32_t parse_errors, uint32_t rx_noise, uint32_t rx_frames, uint16_t lock_refusals, uint8_t landed, uint16_t tx_dropped, uint8_t phase, uint8_t failsafe, uint8_t frame_mode, uint32_t clock_hz, uint8_t clock_ok, uint8_t held, uint16_t level_refusals, uint8_t vert_mode, int16_t climb_est_cms, int16_t height_est_dm, uint8_t vert_state, int16_t trim_rpm, uint8_t crash, uint16_t crash_count, uint32_t rx_unknown, uint16_t ignored_commands, uint8_t board, uint8_t motor_lost, uint16_t motor_loss_ms)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_STATE_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint32_t(buf, 4, parse_errors);
    _mav_put_uint32_t(buf, 8, rx_noise);
    _mav_put_uint32_t(buf, 12, rx_frames);
    _mav_put_uint16_t(buf, 16, collective_rpm);
    _mav_put_int16_t(buf, 18, roll_est_cdeg);
    _mav_put_int16_t(buf, 20, pitch_est_cdeg);
    _mav_put_int16_t(buf, 22, roll_acc_cdeg);
    _mav_put_int16_t(buf, 24, pitch_acc_cdeg);
    _mav_put_uint16_t(buf, 26, keys);
    _mav_put_uint16_t(buf, 28, link_age_ms);
    _mav_put_uint16_t(buf, 30, lock_refusals);
    _mav_put_uint16_t(buf, 32, tx_dropped);
    _mav_put_uint8_t(buf, 34, landed);
    _mav_put_uint8_t(buf, 35, phase);
    _mav_put_uint8_t(buf, 36, failsafe);
    _mav_put_uint8_t(buf, 37, frame_mode);
    _mav_put_uint32_t(buf, 38, clock_hz);
    _mav_put_uint8_t(buf, 42, clock_ok);
    _mav_put_uint8_t(buf, 43, held);
    _mav_put_uint16_t(buf, 44, level_refusals);
    _mav_put_uint8_t(buf, 46, vert_mode);
    _mav_put_int16_t(buf, 47, climb_est_cms);
    _mav_put_int16_t(buf, 49, height_est_dm);
    _mav_put_uint8_t(buf, 51, vert_state);
    _mav_put_int16_t(buf, 52, trim_rpm);
    _mav_put_uint8_t(buf, 54, crash);
    _mav_put_uint16_t(buf, 55, crash_count);
    _mav_put_uint32_t(buf, 57, rx_unknown);
    _mav_put_uint16_t(buf, 61, ignored_commands);
    _mav_put_uint8_t(buf, 63, board);
    _mav_put_uint8_t(buf, 64, motor_lost);
    _mav_put_uint16_t(buf, 65, motor_loss_ms);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
#else
    mavlink_hexsil_state_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.parse_errors = parse_errors;
    packet.rx_noise = rx_noise;
    packet.rx_frames = rx_frames;
    packet.collective_rpm = collective_rpm;
    packet.roll_est_cdeg = roll_est_cdeg;
    packet.pitch_est_cdeg = pitch_est_cdeg;
    packet.roll_acc_cdeg = roll_acc_cdeg;
    packet.pitch_acc_cdeg = pitch_acc_cdeg;
    packet.keys = keys;
    packet.link_age_ms = link_age_ms;
    packet.lock_refusals = lock_refusals;
    packet.tx_dropped = tx_dropped;
    packet.landed = landed;
    packet.phase = phase;
    packet.failsafe = failsafe;
    packet.frame_mode = frame_mode;
    packet.clock_hz = clock_hz;
    packet.clock_ok = clock_ok;
    packet.held = held;
    packet.level_refusals = level_refusals;
    packet.vert_mode = vert_mode;
    packet.climb_est_cms = climb_est_cms;
    packet.height_est_dm = height_est_dm;
    packet.vert_state = vert_state;
    packet.trim_rpm = trim_rpm;
    packet.crash = crash;
    packet.crash_count = crash_count;
    packet.rx_unknown = rx_unknown;
    packet.ignored_commands = ignored_commands;
    packet.board = board;
    packet.motor_lost = motor_lost;
    packet.motor_loss_ms = motor_loss_ms;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_STATE;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
}

/**
 * @brief Pack a hexsil_state message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param collective_rpm [rpm] Collective rotor speed.
 * @param roll_est_cdeg [cdeg] Roll estimate.
 * @param pitch_est_cdeg [cdeg] Pitch estimate.
 * @param roll_acc_cdeg [cdeg] Roll seen by the accelerometer alone.
 * @param pitch_acc_cdeg [cdeg] Pitch seen by the accelerometer alone.
 * @param keys  Active motion keys: bit k-1 for key k.
 * @param link_age_ms [ms] Time since the last valid frame from the bound ground station (SYSID_MYGCS): the link-loss failsafe's clock. 65535: none yet.
 * @param parse_errors  Bad frames dropped by the parser: bad CRC, oversize, or cut short (inter-byte timeout). Frames, not bytes. Frames of messages outside the dialect are counted in rx_unknown instead.
 * @param rx_noise  Bytes outside any frame that are no keypad digit.
 * @param rx_frames  Valid frames received.
 * @param lock_refusals  Locks refused in flight (no force code, no touchdown).
 * @param landed  1: touchdown detected (the lock is allowed).
 * @param tx_dropped  Telemetry messages skipped for lack of bandwidth.
 * @param phase  Arming phase.
 * @param failsafe  Failsafe state.
 * @param frame_mode  0 quasi-* (X), 1 * (+).
 * @param clock_hz [Hz] CPU clock the board measured at start against its watchdog oscillator, rounded to 100 kHz (the simulated boards report the nominal clock).
 * @param clock_ok  1: the measured clock is the one the firmware was built for. 0: a mismatch (fuses not set, wrong crystal): unlock is refused and the ESCs get no pulses.
 * @param held  1: the accelerometer sees gravity (standing, or flying held by the lab seat or a rig, judged at takeoff): the tilt is measured and a weak motor is found. 0: free flight: the tilt is the model's, the accelerometer cannot see it (docs/firmware.md, the limits).
 * @param level_refusals  Unlocks refused by the level calibration: the craft was not standing level, or the accelerometer is past its datasheet limits.
 * @param vert_mode  0 rate: keys 7/8 command a climb rate of +-1 m/s and a released key holds the height. 1 paper: the paper's open-loop collective.
 * @param climb_est_cms [cm/s] Climb rate the firmware estimates (up positive): the accelerometer's vertical specific force integrated since the flight began (firmware/src/vertical.h); it drifts.
 * @param height_est_dm [dm] Height above the takeoff point the firmware estimates, the climb rate integrated; it drifts.
 * @param vert_state  What the vertical law is doing.
 * @param trim_rpm [rpm] The vertical law's trim: the rpm over the airframe model's hover the craft needs (its motors, propellers, ESCs and load; a weak motor shows here).
 * @param crash  The crash check's last cause (firmware/src/crash.h: the motors stopped at once), reported until the next unlock that goes through (the level calibration passed).
 * @param crash_count  Crashes detected since start.
 * @param rx_unknown  Frames of messages outside this dialect (a tool's request the firmware has no use for): well framed, but their CRC cannot be checked here, or longer than any message here. Counted apart from parse_errors; also SYS_STATUS.errors_count1.
 * @param ignored_commands  Frames from a station other than the bound one (the parameter SYSID_MYGCS) that would command this craft, not obeyed: COMMAND_LONG (answered DENIED) but the requests of a message, PARAM_SET, MANUAL_CONTROL, RC_CHANNELS_OVERRIDE, addressed to this craft or to every system. A watching station's heartbeats and reads are not counted. Stops at 65535.
 * @param board  The board the firmware was built for (sil/airframe/boards/*.toml id): 0 paper, 1 gyro. With the fields after it (0 on the paper's board), last, so that the paper board's zeros are truncated (MAVLink 2) and its frames keep their bytes.
 * @param motor_lost  The motor the firmware found lost this flight (1-6, firmware/src/motor_loss.h: the gyro board), flown on the other four with yaw given up until it is locked; 0: none. STATUSTEXT says it once ("Potential Thrust Loss (N)"); this says it at every state.
 * @param motor_loss_ms [ms] How long the firmware took to name it: from the first judgement the motor stood out (its command far above every other's) to the naming. What the fault's start to that first judgement took, the firmware cannot know. 0 while none is named.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_state_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t time_boot_ms, uint16_t collective_rpm, int16_t roll_est_cdeg, int16_t pitch_est_cdeg, int16_t roll_acc_cdeg, int16_t pitch_acc_cdeg, uint16_t keys, uint16_t link_age_ms, uint32_t parse_errors, uint32_t rx_noise, uint32_t rx_frames, uint16_t lock_refusals, uint8_t landed, uint16_t tx_dropped, uint8_t phase, uint8_t failsafe, uint8_t frame_mode, uint32_t clock_hz, uint8_t clock_ok, uint8_t held, uint16_t level_refusals, uint8_t vert_mode, int16_t climb_est_cms, int16_t height_est_dm, uint8_t vert_state, int16_t trim_rpm, uint8_t crash, uint16_t crash_count, uint32_t rx_unknown, uint16_t ignored_commands, uint8_t board, uint8_t motor_lost, uint16_t motor_loss_ms)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_STATE_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint32_t(buf, 4, parse_errors);
    _mav_put_uint32_t(buf, 8, rx_noise);
    _mav_put_uint32_t(buf, 12, rx_frames);
    _mav_put_uint16_t(buf, 16, collective_rpm);
    _mav_put_int16_t(buf, 18, roll_est_cdeg);
    _mav_put_int16_t(buf, 20, pitch_est_cdeg);
    _mav_put_int16_t(buf, 22, roll_acc_cdeg);
    _mav_put_int16_t(buf, 24, pitch_acc_cdeg);
    _mav_put_uint16_t(buf, 26, keys);
    _mav_put_uint16_t(buf, 28, link_age_ms);
    _mav_put_uint16_t(buf, 30, lock_refusals);
    _mav_put_uint16_t(buf, 32, tx_dropped);
    _mav_put_uint8_t(buf, 34, landed);
    _mav_put_uint8_t(buf, 35, phase);
    _mav_put_uint8_t(buf, 36, failsafe);
    _mav_put_uint8_t(buf, 37, frame_mode);
    _mav_put_uint32_t(buf, 38, clock_hz);
    _mav_put_uint8_t(buf, 42, clock_ok);
    _mav_put_uint8_t(buf, 43, held);
    _mav_put_uint16_t(buf, 44, level_refusals);
    _mav_put_uint8_t(buf, 46, vert_mode);
    _mav_put_int16_t(buf, 47, climb_est_cms);
    _mav_put_int16_t(buf, 49, height_est_dm);
    _mav_put_uint8_t(buf, 51, vert_state);
    _mav_put_int16_t(buf, 52, trim_rpm);
    _mav_put_uint8_t(buf, 54, crash);
    _mav_put_uint16_t(buf, 55, crash_count);
    _mav_put_uint32_t(buf, 57, rx_unknown);
    _mav_put_uint16_t(buf, 61, ignored_commands);
    _mav_put_uint8_t(buf, 63, board);
    _mav_put_uint8_t(buf, 64, motor_lost);
    _mav_put_uint16_t(buf, 65, motor_loss_ms);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
#else
    mavlink_hexsil_state_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.parse_errors = parse_errors;
    packet.rx_noise = rx_noise;
    packet.rx_frames = rx_frames;
    packet.collective_rpm = collective_rpm;
    packet.roll_est_cdeg = roll_est_cdeg;
    packet.pitch_est_cdeg = pitch_est_cdeg;
    packet.roll_acc_cdeg = roll_acc_cdeg;
    packet.pitch_acc_cdeg = pitch_acc_cdeg;
    packet.keys = keys;
    packet.link_age_ms = link_age_ms;
    packet.lock_refusals = lock_refusals;
    packet.tx_dropped = tx_dropped;
    packet.landed = landed;
    packet.phase = phase;
    packet.failsafe = failsafe;
    packet.frame_mode = frame_mode;
    packet.clock_hz = clock_hz;
    packet.clock_ok = clock_ok;
    packet.held = held;
    packet.level_refusals = level_refusals;
    packet.vert_mode = vert_mode;
    packet.climb_est_cms = climb_est_cms;
    packet.height_est_dm = height_est_dm;
    packet.vert_state = vert_state;
    packet.trim_rpm = trim_rpm;
    packet.crash = crash;
    packet.crash_count = crash_count;
    packet.rx_unknown = rx_unknown;
    packet.ignored_commands = ignored_commands;
    packet.board = board;
    packet.motor_lost = motor_lost;
    packet.motor_loss_ms = motor_loss_ms;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_STATE;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
#endif
}

/**
 * @brief Pack a hexsil_state message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param time_boot_ms [ms] Firmware time.
 * @param collective_rpm [rpm] Collective rotor speed.
 * @param roll_est_cdeg [cdeg] Roll estimate.
 * @param pitch_est_cdeg [cdeg] Pitch estimate.
 * @param roll_acc_cdeg [cdeg] Roll seen by the accelerometer alone.
 * @param pitch_acc_cdeg [cdeg] Pitch seen by the accelerometer alone.
 * @param keys  Active motion keys: bit k-1 for key k.
 * @param link_age_ms [ms] Time since the last valid frame from the bound ground station (SYSID_MYGCS): the link-loss failsafe's clock. 65535: none yet.
 * @param parse_errors  Bad frames dropped by the parser: bad CRC, oversize, or cut short (inter-byte timeout). Frames, not bytes. Frames of messages outside the dialect are counted in rx_unknown instead.
 * @param rx_noise  Bytes outside any frame that are no keypad digit.
 * @param rx_frames  Valid frames received.
 * @param lock_refusals  Locks refused in flight (no force code, no touchdown).
 * @param landed  1: touchdown detected (the lock is allowed).
 * @param tx_dropped  Telemetry messages skipped for lack of bandwidth.
 * @param phase  Arming phase.
 * @param failsafe  Failsafe state.
 * @param frame_mode  0 quasi-* (X), 1 * (+).
 * @param clock_hz [Hz] CPU clock the board measured at start against its watchdog oscillator, rounded to 100 kHz (the simulated boards report the nominal clock).
 * @param clock_ok  1: the measured clock is the one the firmware was built for. 0: a mismatch (fuses not set, wrong crystal): unlock is refused and the ESCs get no pulses.
 * @param held  1: the accelerometer sees gravity (standing, or flying held by the lab seat or a rig, judged at takeoff): the tilt is measured and a weak motor is found. 0: free flight: the tilt is the model's, the accelerometer cannot see it (docs/firmware.md, the limits).
 * @param level_refusals  Unlocks refused by the level calibration: the craft was not standing level, or the accelerometer is past its datasheet limits.
 * @param vert_mode  0 rate: keys 7/8 command a climb rate of +-1 m/s and a released key holds the height. 1 paper: the paper's open-loop collective.
 * @param climb_est_cms [cm/s] Climb rate the firmware estimates (up positive): the accelerometer's vertical specific force integrated since the flight began (firmware/src/vertical.h); it drifts.
 * @param height_est_dm [dm] Height above the takeoff point the firmware estimates, the climb rate integrated; it drifts.
 * @param vert_state  What the vertical law is doing.
 * @param trim_rpm [rpm] The vertical law's trim: the rpm over the airframe model's hover the craft needs (its motors, propellers, ESCs and load; a weak motor shows here).
 * @param crash  The crash check's last cause (firmware/src/crash.h: the motors stopped at once), reported until the next unlock that goes through (the level calibration passed).
 * @param crash_count  Crashes detected since start.
 * @param rx_unknown  Frames of messages outside this dialect (a tool's request the firmware has no use for): well framed, but their CRC cannot be checked here, or longer than any message here. Counted apart from parse_errors; also SYS_STATUS.errors_count1.
 * @param ignored_commands  Frames from a station other than the bound one (the parameter SYSID_MYGCS) that would command this craft, not obeyed: COMMAND_LONG (answered DENIED) but the requests of a message, PARAM_SET, MANUAL_CONTROL, RC_CHANNELS_OVERRIDE, addressed to this craft or to every system. A watching station's heartbeats and reads are not counted. Stops at 65535.
 * @param board  The board the firmware was built for (sil/airframe/boards/*.toml id): 0 paper, 1 gyro. With the fields after it (0 on the paper's board), last, so that the paper board's zeros are truncated (MAVLink 2) and its frames keep their bytes.
 * @param motor_lost  The motor the firmware found lost this flight (1-6, firmware/src/motor_loss.h: the gyro board), flown on the other four with yaw given up until it is locked; 0: none. STATUSTEXT says it once ("Potential Thrust Loss (N)"); this says it at every state.
 * @param motor_loss_ms [ms] How long the firmware took to name it: from the first judgement the motor stood out (its command far above every other's) to the naming. What the fault's start to that first judgement took, the firmware cannot know. 0 while none is named.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_state_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t time_boot_ms,uint16_t collective_rpm,int16_t roll_est_cdeg,int16_t pitch_est_cdeg,int16_t roll_acc_cdeg,int16_t pitch_acc_cdeg,uint16_t keys,uint16_t link_age_ms,uint32_t parse_errors,uint32_t rx_noise,uint32_t rx_frames,uint16_t lock_refusals,uint8_t landed,uint16_t tx_dropped,uint8_t phase,uint8_t failsafe,uint8_t frame_mode,uint32_t clock_hz,uint8_t clock_ok,uint8_t held,uint16_t level_refusals,uint8_t vert_mode,int16_t climb_est_cms,int16_t height_est_dm,uint8_t vert_state,int16_t trim_rpm,uint8_t crash,uint16_t crash_count,uint32_t rx_unknown,uint16_t ignored_commands,uint8_t board,uint8_t motor_lost,uint16_t motor_loss_ms)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_STATE_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint32_t(buf, 4, parse_errors);
    _mav_put_uint32_t(buf, 8, rx_noise);
    _mav_put_uint32_t(buf, 12, rx_frames);
    _mav_put_uint16_t(buf, 16, collective_rpm);
    _mav_put_int16_t(buf, 18, roll_est_cdeg);
    _mav_put_int16_t(buf, 20, pitch_est_cdeg);
    _mav_put_int16_t(buf, 22, roll_acc_cdeg);
    _mav_put_int16_t(buf, 24, pitch_acc_cdeg);
    _mav_put_uint16_t(buf, 26, keys);
    _mav_put_uint16_t(buf, 28, link_age_ms);
    _mav_put_uint16_t(buf, 30, lock_refusals);
    _mav_put_uint16_t(buf, 32, tx_dropped);
    _mav_put_uint8_t(buf, 34, landed);
    _mav_put_uint8_t(buf, 35, phase);
    _mav_put_uint8_t(buf, 36, failsafe);
    _mav_put_uint8_t(buf, 37, frame_mode);
    _mav_put_uint32_t(buf, 38, clock_hz);
    _mav_put_uint8_t(buf, 42, clock_ok);
    _mav_put_uint8_t(buf, 43, held);
    _mav_put_uint16_t(buf, 44, level_refusals);
    _mav_put_uint8_t(buf, 46, vert_mode);
    _mav_put_int16_t(buf, 47, climb_est_cms);
    _mav_put_int16_t(buf, 49, height_est_dm);
    _mav_put_uint8_t(buf, 51, vert_state);
    _mav_put_int16_t(buf, 52, trim_rpm);
    _mav_put_uint8_t(buf, 54, crash);
    _mav_put_uint16_t(buf, 55, crash_count);
    _mav_put_uint32_t(buf, 57, rx_unknown);
    _mav_put_uint16_t(buf, 61, ignored_commands);
    _mav_put_uint8_t(buf, 63, board);
    _mav_put_uint8_t(buf, 64, motor_lost);
    _mav_put_uint16_t(buf, 65, motor_loss_ms);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
#else
    mavlink_hexsil_state_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.parse_errors = parse_errors;
    packet.rx_noise = rx_noise;
    packet.rx_frames = rx_frames;
    packet.collective_rpm = collective_rpm;
    packet.roll_est_cdeg = roll_est_cdeg;
    packet.pitch_est_cdeg = pitch_est_cdeg;
    packet.roll_acc_cdeg = roll_acc_cdeg;
    packet.pitch_acc_cdeg = pitch_acc_cdeg;
    packet.keys = keys;
    packet.link_age_ms = link_age_ms;
    packet.lock_refusals = lock_refusals;
    packet.tx_dropped = tx_dropped;
    packet.landed = landed;
    packet.phase = phase;
    packet.failsafe = failsafe;
    packet.frame_mode = frame_mode;
    packet.clock_hz = clock_hz;
    packet.clock_ok = clock_ok;
    packet.held = held;
    packet.level_refusals = level_refusals;
    packet.vert_mode = vert_mode;
    packet.climb_est_cms = climb_est_cms;
    packet.height_est_dm = height_est_dm;
    packet.vert_state = vert_state;
    packet.trim_rpm = trim_rpm;
    packet.crash = crash;
    packet.crash_count = crash_count;
    packet.rx_unknown = rx_unknown;
    packet.ignored_commands = ignored_commands;
    packet.board = board;
    packet.motor_lost = motor_lost;
    packet.motor_loss_ms = motor_loss_ms;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_STATE;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
}

/**
 * @brief Encode a hexsil_state struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_state C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_state_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_hexsil_state_t* hexsil_state)
{
    return mavlink_msg_hexsil_state_pack(system_id, component_id, msg, hexsil_state->time_boot_ms, hexsil_state->collective_rpm, hexsil_state->roll_est_cdeg, hexsil_state->pitch_est_cdeg, hexsil_state->roll_acc_cdeg, hexsil_state->pitch_acc_cdeg, hexsil_state->keys, hexsil_state->link_age_ms, hexsil_state->parse_errors, hexsil_state->rx_noise, hexsil_state->rx_frames, hexsil_state->lock_refusals, hexsil_state->landed, hexsil_state->tx_dropped, hexsil_state->phase, hexsil_state->failsafe, hexsil_state->frame_mode, hexsil_state->clock_hz, hexsil_state->clock_ok, hexsil_state->held, hexsil_state->level_refusals, hexsil_state->vert_mode, hexsil_state->climb_est_cms, hexsil_state->height_est_dm, hexsil_state->vert_state, hexsil_state->trim_rpm, hexsil_state->crash, hexsil_state->crash_count, hexsil_state->rx_unknown, hexsil_state->ignored_commands, hexsil_state->board, hexsil_state->motor_lost, hexsil_state->motor_loss_ms);
}

/**
 * @brief Encode a hexsil_state struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_state C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_state_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_hexsil_state_t* hexsil_state)
{
    return mavlink_msg_hexsil_state_pack_chan(system_id, component_id, chan, msg, hexsil_state->time_boot_ms, hexsil_state->collective_rpm, hexsil_state->roll_est_cdeg, hexsil_state->pitch_est_cdeg, hexsil_state->roll_acc_cdeg, hexsil_state->pitch_acc_cdeg, hexsil_state->keys, hexsil_state->link_age_ms, hexsil_state->parse_errors, hexsil_state->rx_noise, hexsil_state->rx_frames, hexsil_state->lock_refusals, hexsil_state->landed, hexsil_state->tx_dropped, hexsil_state->phase, hexsil_state->failsafe, hexsil_state->frame_mode, hexsil_state->clock_hz, hexsil_state->clock_ok, hexsil_state->held, hexsil_state->level_refusals, hexsil_state->vert_mode, hexsil_state->climb_est_cms, hexsil_state->height_est_dm, hexsil_state->vert_state, hexsil_state->trim_rpm, hexsil_state->crash, hexsil_state->crash_count, hexsil_state->rx_unknown, hexsil_state->ignored_commands, hexsil_state->board, hexsil_state->motor_lost, hexsil_state->motor_loss_ms);
}

/**
 * @brief Encode a hexsil_state struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_state C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_state_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_hexsil_state_t* hexsil_state)
{
    return mavlink_msg_hexsil_state_pack_status(system_id, component_id, _status, msg,  hexsil_state->time_boot_ms, hexsil_state->collective_rpm, hexsil_state->roll_est_cdeg, hexsil_state->pitch_est_cdeg, hexsil_state->roll_acc_cdeg, hexsil_state->pitch_acc_cdeg, hexsil_state->keys, hexsil_state->link_age_ms, hexsil_state->parse_errors, hexsil_state->rx_noise, hexsil_state->rx_frames, hexsil_state->lock_refusals, hexsil_state->landed, hexsil_state->tx_dropped, hexsil_state->phase, hexsil_state->failsafe, hexsil_state->frame_mode, hexsil_state->clock_hz, hexsil_state->clock_ok, hexsil_state->held, hexsil_state->level_refusals, hexsil_state->vert_mode, hexsil_state->climb_est_cms, hexsil_state->height_est_dm, hexsil_state->vert_state, hexsil_state->trim_rpm, hexsil_state->crash, hexsil_state->crash_count, hexsil_state->rx_unknown, hexsil_state->ignored_commands, hexsil_state->board, hexsil_state->motor_lost, hexsil_state->motor_loss_ms);
}

/**
 * @brief Send a hexsil_state message
 * @param chan MAVLink channel to send the message
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param collective_rpm [rpm] Collective rotor speed.
 * @param roll_est_cdeg [cdeg] Roll estimate.
 * @param pitch_est_cdeg [cdeg] Pitch estimate.
 * @param roll_acc_cdeg [cdeg] Roll seen by the accelerometer alone.
 * @param pitch_acc_cdeg [cdeg] Pitch seen by the accelerometer alone.
 * @param keys  Active motion keys: bit k-1 for key k.
 * @param link_age_ms [ms] Time since the last valid frame from the bound ground station (SYSID_MYGCS): the link-loss failsafe's clock. 65535: none yet.
 * @param parse_errors  Bad frames dropped by the parser: bad CRC, oversize, or cut short (inter-byte timeout). Frames, not bytes. Frames of messages outside the dialect are counted in rx_unknown instead.
 * @param rx_noise  Bytes outside any frame that are no keypad digit.
 * @param rx_frames  Valid frames received.
 * @param lock_refusals  Locks refused in flight (no force code, no touchdown).
 * @param landed  1: touchdown detected (the lock is allowed).
 * @param tx_dropped  Telemetry messages skipped for lack of bandwidth.
 * @param phase  Arming phase.
 * @param failsafe  Failsafe state.
 * @param frame_mode  0 quasi-* (X), 1 * (+).
 * @param clock_hz [Hz] CPU clock the board measured at start against its watchdog oscillator, rounded to 100 kHz (the simulated boards report the nominal clock).
 * @param clock_ok  1: the measured clock is the one the firmware was built for. 0: a mismatch (fuses not set, wrong crystal): unlock is refused and the ESCs get no pulses.
 * @param held  1: the accelerometer sees gravity (standing, or flying held by the lab seat or a rig, judged at takeoff): the tilt is measured and a weak motor is found. 0: free flight: the tilt is the model's, the accelerometer cannot see it (docs/firmware.md, the limits).
 * @param level_refusals  Unlocks refused by the level calibration: the craft was not standing level, or the accelerometer is past its datasheet limits.
 * @param vert_mode  0 rate: keys 7/8 command a climb rate of +-1 m/s and a released key holds the height. 1 paper: the paper's open-loop collective.
 * @param climb_est_cms [cm/s] Climb rate the firmware estimates (up positive): the accelerometer's vertical specific force integrated since the flight began (firmware/src/vertical.h); it drifts.
 * @param height_est_dm [dm] Height above the takeoff point the firmware estimates, the climb rate integrated; it drifts.
 * @param vert_state  What the vertical law is doing.
 * @param trim_rpm [rpm] The vertical law's trim: the rpm over the airframe model's hover the craft needs (its motors, propellers, ESCs and load; a weak motor shows here).
 * @param crash  The crash check's last cause (firmware/src/crash.h: the motors stopped at once), reported until the next unlock that goes through (the level calibration passed).
 * @param crash_count  Crashes detected since start.
 * @param rx_unknown  Frames of messages outside this dialect (a tool's request the firmware has no use for): well framed, but their CRC cannot be checked here, or longer than any message here. Counted apart from parse_errors; also SYS_STATUS.errors_count1.
 * @param ignored_commands  Frames from a station other than the bound one (the parameter SYSID_MYGCS) that would command this craft, not obeyed: COMMAND_LONG (answered DENIED) but the requests of a message, PARAM_SET, MANUAL_CONTROL, RC_CHANNELS_OVERRIDE, addressed to this craft or to every system. A watching station's heartbeats and reads are not counted. Stops at 65535.
 * @param board  The board the firmware was built for (sil/airframe/boards/*.toml id): 0 paper, 1 gyro. With the fields after it (0 on the paper's board), last, so that the paper board's zeros are truncated (MAVLink 2) and its frames keep their bytes.
 * @param motor_lost  The motor the firmware found lost this flight (1-6, firmware/src/motor_loss.h: the gyro board), flown on the other four with yaw given up until it is locked; 0: none. STATUSTEXT says it once ("Potential Thrust Loss (N)"); this says it at every state.
 * @param motor_loss_ms [ms] How long the firmware took to name it: from the first judgement the motor stood out (its command far above every other's) to the naming. What the fault's start to that first judgement took, the firmware cannot know. 0 while none is named.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_hexsil_state_send(mavlink_channel_t chan, uint32_t time_boot_ms, uint16_t collective_rpm, int16_t roll_est_cdeg, int16_t pitch_est_cdeg, int16_t roll_acc_cdeg, int16_t pitch_acc_cdeg, uint16_t keys, uint16_t link_age_ms, uint32_t parse_errors, uint32_t rx_noise, uint32_t rx_frames, uint16_t lock_refusals, uint8_t landed, uint16_t tx_dropped, uint8_t phase, uint8_t failsafe, uint8_t frame_mode, uint32_t clock_hz, uint8_t clock_ok, uint8_t held, uint16_t level_refusals, uint8_t vert_mode, int16_t climb_est_cms, int16_t height_est_dm, uint8_t vert_state, int16_t trim_rpm, uint8_t crash, uint16_t crash_count, uint32_t rx_unknown, uint16_t ignored_commands, uint8_t board, uint8_t motor_lost, uint16_t motor_loss_ms)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_STATE_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint32_t(buf, 4, parse_errors);
    _mav_put_uint32_t(buf, 8, rx_noise);
    _mav_put_uint32_t(buf, 12, rx_frames);
    _mav_put_uint16_t(buf, 16, collective_rpm);
    _mav_put_int16_t(buf, 18, roll_est_cdeg);
    _mav_put_int16_t(buf, 20, pitch_est_cdeg);
    _mav_put_int16_t(buf, 22, roll_acc_cdeg);
    _mav_put_int16_t(buf, 24, pitch_acc_cdeg);
    _mav_put_uint16_t(buf, 26, keys);
    _mav_put_uint16_t(buf, 28, link_age_ms);
    _mav_put_uint16_t(buf, 30, lock_refusals);
    _mav_put_uint16_t(buf, 32, tx_dropped);
    _mav_put_uint8_t(buf, 34, landed);
    _mav_put_uint8_t(buf, 35, phase);
    _mav_put_uint8_t(buf, 36, failsafe);
    _mav_put_uint8_t(buf, 37, frame_mode);
    _mav_put_uint32_t(buf, 38, clock_hz);
    _mav_put_uint8_t(buf, 42, clock_ok);
    _mav_put_uint8_t(buf, 43, held);
    _mav_put_uint16_t(buf, 44, level_refusals);
    _mav_put_uint8_t(buf, 46, vert_mode);
    _mav_put_int16_t(buf, 47, climb_est_cms);
    _mav_put_int16_t(buf, 49, height_est_dm);
    _mav_put_uint8_t(buf, 51, vert_state);
    _mav_put_int16_t(buf, 52, trim_rpm);
    _mav_put_uint8_t(buf, 54, crash);
    _mav_put_uint16_t(buf, 55, crash_count);
    _mav_put_uint32_t(buf, 57, rx_unknown);
    _mav_put_uint16_t(buf, 61, ignored_commands);
    _mav_put_uint8_t(buf, 63, board);
    _mav_put_uint8_t(buf, 64, motor_lost);
    _mav_put_uint16_t(buf, 65, motor_loss_ms);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_STATE, buf, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
#else
    mavlink_hexsil_state_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.parse_errors = parse_errors;
    packet.rx_noise = rx_noise;
    packet.rx_frames = rx_frames;
    packet.collective_rpm = collective_rpm;
    packet.roll_est_cdeg = roll_est_cdeg;
    packet.pitch_est_cdeg = pitch_est_cdeg;
    packet.roll_acc_cdeg = roll_acc_cdeg;
    packet.pitch_acc_cdeg = pitch_acc_cdeg;
    packet.keys = keys;
    packet.link_age_ms = link_age_ms;
    packet.lock_refusals = lock_refusals;
    packet.tx_dropped = tx_dropped;
    packet.landed = landed;
    packet.phase = phase;
    packet.failsafe = failsafe;
    packet.frame_mode = frame_mode;
    packet.clock_hz = clock_hz;
    packet.clock_ok = clock_ok;
    packet.held = held;
    packet.level_refusals = level_refusals;
    packet.vert_mode = vert_mode;
    packet.climb_est_cms = climb_est_cms;
    packet.height_est_dm = height_est_dm;
    packet.vert_state = vert_state;
    packet.trim_rpm = trim_rpm;
    packet.crash = crash;
    packet.crash_count = crash_count;
    packet.rx_unknown = rx_unknown;
    packet.ignored_commands = ignored_commands;
    packet.board = board;
    packet.motor_lost = motor_lost;
    packet.motor_loss_ms = motor_loss_ms;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_STATE, (const char *)&packet, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
#endif
}

/**
 * @brief Send a hexsil_state message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_hexsil_state_send_struct(mavlink_channel_t chan, const mavlink_hexsil_state_t* hexsil_state)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_hexsil_state_send(chan, hexsil_state->time_boot_ms, hexsil_state->collective_rpm, hexsil_state->roll_est_cdeg, hexsil_state->pitch_est_cdeg, hexsil_state->roll_acc_cdeg, hexsil_state->pitch_acc_cdeg, hexsil_state->keys, hexsil_state->link_age_ms, hexsil_state->parse_errors, hexsil_state->rx_noise, hexsil_state->rx_frames, hexsil_state->lock_refusals, hexsil_state->landed, hexsil_state->tx_dropped, hexsil_state->phase, hexsil_state->failsafe, hexsil_state->frame_mode, hexsil_state->clock_hz, hexsil_state->clock_ok, hexsil_state->held, hexsil_state->level_refusals, hexsil_state->vert_mode, hexsil_state->climb_est_cms, hexsil_state->height_est_dm, hexsil_state->vert_state, hexsil_state->trim_rpm, hexsil_state->crash, hexsil_state->crash_count, hexsil_state->rx_unknown, hexsil_state->ignored_commands, hexsil_state->board, hexsil_state->motor_lost, hexsil_state->motor_loss_ms);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_STATE, (const char *)hexsil_state, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
#endif
}

#if MAVLINK_MSG_ID_HEXSIL_STATE_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_hexsil_state_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t time_boot_ms, uint16_t collective_rpm, int16_t roll_est_cdeg, int16_t pitch_est_cdeg, int16_t roll_acc_cdeg, int16_t pitch_acc_cdeg, uint16_t keys, uint16_t link_age_ms, uint32_t parse_errors, uint32_t rx_noise, uint32_t rx_frames, uint16_t lock_refusals, uint8_t landed, uint16_t tx_dropped, uint8_t phase, uint8_t failsafe, uint8_t frame_mode, uint32_t clock_hz, uint8_t clock_ok, uint8_t held, uint16_t level_refusals, uint8_t vert_mode, int16_t climb_est_cms, int16_t height_est_dm, uint8_t vert_state, int16_t trim_rpm, uint8_t crash, uint16_t crash_count, uint32_t rx_unknown, uint16_t ignored_commands, uint8_t board, uint8_t motor_lost, uint16_t motor_loss_ms)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint32_t(buf, 4, parse_errors);
    _mav_put_uint32_t(buf, 8, rx_noise);
    _mav_put_uint32_t(buf, 12, rx_frames);
    _mav_put_uint16_t(buf, 16, collective_rpm);
    _mav_put_int16_t(buf, 18, roll_est_cdeg);
    _mav_put_int16_t(buf, 20, pitch_est_cdeg);
    _mav_put_int16_t(buf, 22, roll_acc_cdeg);
    _mav_put_int16_t(buf, 24, pitch_acc_cdeg);
    _mav_put_uint16_t(buf, 26, keys);
    _mav_put_uint16_t(buf, 28, link_age_ms);
    _mav_put_uint16_t(buf, 30, lock_refusals);
    _mav_put_uint16_t(buf, 32, tx_dropped);
    _mav_put_uint8_t(buf, 34, landed);
    _mav_put_uint8_t(buf, 35, phase);
    _mav_put_uint8_t(buf, 36, failsafe);
    _mav_put_uint8_t(buf, 37, frame_mode);
    _mav_put_uint32_t(buf, 38, clock_hz);
    _mav_put_uint8_t(buf, 42, clock_ok);
    _mav_put_uint8_t(buf, 43, held);
    _mav_put_uint16_t(buf, 44, level_refusals);
    _mav_put_uint8_t(buf, 46, vert_mode);
    _mav_put_int16_t(buf, 47, climb_est_cms);
    _mav_put_int16_t(buf, 49, height_est_dm);
    _mav_put_uint8_t(buf, 51, vert_state);
    _mav_put_int16_t(buf, 52, trim_rpm);
    _mav_put_uint8_t(buf, 54, crash);
    _mav_put_uint16_t(buf, 55, crash_count);
    _mav_put_uint32_t(buf, 57, rx_unknown);
    _mav_put_uint16_t(buf, 61, ignored_commands);
    _mav_put_uint8_t(buf, 63, board);
    _mav_put_uint8_t(buf, 64, motor_lost);
    _mav_put_uint16_t(buf, 65, motor_loss_ms);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_STATE, buf, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
#else
    mavlink_hexsil_state_t *packet = (mavlink_hexsil_state_t *)msgbuf;
    packet->time_boot_ms = time_boot_ms;
    packet->parse_errors = parse_errors;
    packet->rx_noise = rx_noise;
    packet->rx_frames = rx_frames;
    packet->collective_rpm = collective_rpm;
    packet->roll_est_cdeg = roll_est_cdeg;
    packet->pitch_est_cdeg = pitch_est_cdeg;
    packet->roll_acc_cdeg = roll_acc_cdeg;
    packet->pitch_acc_cdeg = pitch_acc_cdeg;
    packet->keys = keys;
    packet->link_age_ms = link_age_ms;
    packet->lock_refusals = lock_refusals;
    packet->tx_dropped = tx_dropped;
    packet->landed = landed;
    packet->phase = phase;
    packet->failsafe = failsafe;
    packet->frame_mode = frame_mode;
    packet->clock_hz = clock_hz;
    packet->clock_ok = clock_ok;
    packet->held = held;
    packet->level_refusals = level_refusals;
    packet->vert_mode = vert_mode;
    packet->climb_est_cms = climb_est_cms;
    packet->height_est_dm = height_est_dm;
    packet->vert_state = vert_state;
    packet->trim_rpm = trim_rpm;
    packet->crash = crash;
    packet->crash_count = crash_count;
    packet->rx_unknown = rx_unknown;
    packet->ignored_commands = ignored_commands;
    packet->board = board;
    packet->motor_lost = motor_lost;
    packet->motor_loss_ms = motor_loss_ms;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_STATE, (const char *)packet, MAVLINK_MSG_ID_HEXSIL_STATE_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_LEN, MAVLINK_MSG_ID_HEXSIL_STATE_CRC);
#endif
}
#endif

#endif

// MESSAGE HEXSIL_STATE UNPACKING


/**
 * @brief Get field time_boot_ms from hexsil_state message
 *
 * @return [ms] Firmware time.
 */
static inline uint32_t mavlink_msg_hexsil_state_get_time_boot_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field collective_rpm from hexsil_state message
 *
 * @return [rpm] Collective rotor speed.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_collective_rpm(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  16);
}

/**
 * @brief Get field roll_est_cdeg from hexsil_state message
 *
 * @return [cdeg] Roll estimate.
 */
static inline int16_t mavlink_msg_hexsil_state_get_roll_est_cdeg(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  18);
}

/**
 * @brief Get field pitch_est_cdeg from hexsil_state message
 *
 * @return [cdeg] Pitch estimate.
 */
static inline int16_t mavlink_msg_hexsil_state_get_pitch_est_cdeg(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  20);
}

/**
 * @brief Get field roll_acc_cdeg from hexsil_state message
 *
 * @return [cdeg] Roll seen by the accelerometer alone.
 */
static inline int16_t mavlink_msg_hexsil_state_get_roll_acc_cdeg(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  22);
}

/**
 * @brief Get field pitch_acc_cdeg from hexsil_state message
 *
 * @return [cdeg] Pitch seen by the accelerometer alone.
 */
static inline int16_t mavlink_msg_hexsil_state_get_pitch_acc_cdeg(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  24);
}

/**
 * @brief Get field keys from hexsil_state message
 *
 * @return  Active motion keys: bit k-1 for key k.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_keys(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  26);
}

/**
 * @brief Get field link_age_ms from hexsil_state message
 *
 * @return [ms] Time since the last valid frame from the bound ground station (SYSID_MYGCS): the link-loss failsafe's clock. 65535: none yet.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_link_age_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  28);
}

/**
 * @brief Get field parse_errors from hexsil_state message
 *
 * @return  Bad frames dropped by the parser: bad CRC, oversize, or cut short (inter-byte timeout). Frames, not bytes. Frames of messages outside the dialect are counted in rx_unknown instead.
 */
static inline uint32_t mavlink_msg_hexsil_state_get_parse_errors(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  4);
}

/**
 * @brief Get field rx_noise from hexsil_state message
 *
 * @return  Bytes outside any frame that are no keypad digit.
 */
static inline uint32_t mavlink_msg_hexsil_state_get_rx_noise(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  8);
}

/**
 * @brief Get field rx_frames from hexsil_state message
 *
 * @return  Valid frames received.
 */
static inline uint32_t mavlink_msg_hexsil_state_get_rx_frames(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  12);
}

/**
 * @brief Get field lock_refusals from hexsil_state message
 *
 * @return  Locks refused in flight (no force code, no touchdown).
 */
static inline uint16_t mavlink_msg_hexsil_state_get_lock_refusals(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  30);
}

/**
 * @brief Get field landed from hexsil_state message
 *
 * @return  1: touchdown detected (the lock is allowed).
 */
static inline uint8_t mavlink_msg_hexsil_state_get_landed(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  34);
}

/**
 * @brief Get field tx_dropped from hexsil_state message
 *
 * @return  Telemetry messages skipped for lack of bandwidth.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_tx_dropped(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  32);
}

/**
 * @brief Get field phase from hexsil_state message
 *
 * @return  Arming phase.
 */
static inline uint8_t mavlink_msg_hexsil_state_get_phase(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  35);
}

/**
 * @brief Get field failsafe from hexsil_state message
 *
 * @return  Failsafe state.
 */
static inline uint8_t mavlink_msg_hexsil_state_get_failsafe(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  36);
}

/**
 * @brief Get field frame_mode from hexsil_state message
 *
 * @return  0 quasi-* (X), 1 * (+).
 */
static inline uint8_t mavlink_msg_hexsil_state_get_frame_mode(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  37);
}

/**
 * @brief Get field clock_hz from hexsil_state message
 *
 * @return [Hz] CPU clock the board measured at start against its watchdog oscillator, rounded to 100 kHz (the simulated boards report the nominal clock).
 */
static inline uint32_t mavlink_msg_hexsil_state_get_clock_hz(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  38);
}

/**
 * @brief Get field clock_ok from hexsil_state message
 *
 * @return  1: the measured clock is the one the firmware was built for. 0: a mismatch (fuses not set, wrong crystal): unlock is refused and the ESCs get no pulses.
 */
static inline uint8_t mavlink_msg_hexsil_state_get_clock_ok(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  42);
}

/**
 * @brief Get field held from hexsil_state message
 *
 * @return  1: the accelerometer sees gravity (standing, or flying held by the lab seat or a rig, judged at takeoff): the tilt is measured and a weak motor is found. 0: free flight: the tilt is the model's, the accelerometer cannot see it (docs/firmware.md, the limits).
 */
static inline uint8_t mavlink_msg_hexsil_state_get_held(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  43);
}

/**
 * @brief Get field level_refusals from hexsil_state message
 *
 * @return  Unlocks refused by the level calibration: the craft was not standing level, or the accelerometer is past its datasheet limits.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_level_refusals(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  44);
}

/**
 * @brief Get field vert_mode from hexsil_state message
 *
 * @return  0 rate: keys 7/8 command a climb rate of +-1 m/s and a released key holds the height. 1 paper: the paper's open-loop collective.
 */
static inline uint8_t mavlink_msg_hexsil_state_get_vert_mode(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  46);
}

/**
 * @brief Get field climb_est_cms from hexsil_state message
 *
 * @return [cm/s] Climb rate the firmware estimates (up positive): the accelerometer's vertical specific force integrated since the flight began (firmware/src/vertical.h); it drifts.
 */
static inline int16_t mavlink_msg_hexsil_state_get_climb_est_cms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  47);
}

/**
 * @brief Get field height_est_dm from hexsil_state message
 *
 * @return [dm] Height above the takeoff point the firmware estimates, the climb rate integrated; it drifts.
 */
static inline int16_t mavlink_msg_hexsil_state_get_height_est_dm(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  49);
}

/**
 * @brief Get field vert_state from hexsil_state message
 *
 * @return  What the vertical law is doing.
 */
static inline uint8_t mavlink_msg_hexsil_state_get_vert_state(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  51);
}

/**
 * @brief Get field trim_rpm from hexsil_state message
 *
 * @return [rpm] The vertical law's trim: the rpm over the airframe model's hover the craft needs (its motors, propellers, ESCs and load; a weak motor shows here).
 */
static inline int16_t mavlink_msg_hexsil_state_get_trim_rpm(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  52);
}

/**
 * @brief Get field crash from hexsil_state message
 *
 * @return  The crash check's last cause (firmware/src/crash.h: the motors stopped at once), reported until the next unlock that goes through (the level calibration passed).
 */
static inline uint8_t mavlink_msg_hexsil_state_get_crash(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  54);
}

/**
 * @brief Get field crash_count from hexsil_state message
 *
 * @return  Crashes detected since start.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_crash_count(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  55);
}

/**
 * @brief Get field rx_unknown from hexsil_state message
 *
 * @return  Frames of messages outside this dialect (a tool's request the firmware has no use for): well framed, but their CRC cannot be checked here, or longer than any message here. Counted apart from parse_errors; also SYS_STATUS.errors_count1.
 */
static inline uint32_t mavlink_msg_hexsil_state_get_rx_unknown(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  57);
}

/**
 * @brief Get field ignored_commands from hexsil_state message
 *
 * @return  Frames from a station other than the bound one (the parameter SYSID_MYGCS) that would command this craft, not obeyed: COMMAND_LONG (answered DENIED) but the requests of a message, PARAM_SET, MANUAL_CONTROL, RC_CHANNELS_OVERRIDE, addressed to this craft or to every system. A watching station's heartbeats and reads are not counted. Stops at 65535.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_ignored_commands(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  61);
}

/**
 * @brief Get field board from hexsil_state message
 *
 * @return  The board the firmware was built for (sil/airframe/boards/*.toml id): 0 paper, 1 gyro. With the fields after it (0 on the paper's board), last, so that the paper board's zeros are truncated (MAVLink 2) and its frames keep their bytes.
 */
static inline uint8_t mavlink_msg_hexsil_state_get_board(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  63);
}

/**
 * @brief Get field motor_lost from hexsil_state message
 *
 * @return  The motor the firmware found lost this flight (1-6, firmware/src/motor_loss.h: the gyro board), flown on the other four with yaw given up until it is locked; 0: none. STATUSTEXT says it once ("Potential Thrust Loss (N)"); this says it at every state.
 */
static inline uint8_t mavlink_msg_hexsil_state_get_motor_lost(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  64);
}

/**
 * @brief Get field motor_loss_ms from hexsil_state message
 *
 * @return [ms] How long the firmware took to name it: from the first judgement the motor stood out (its command far above every other's) to the naming. What the fault's start to that first judgement took, the firmware cannot know. 0 while none is named.
 */
static inline uint16_t mavlink_msg_hexsil_state_get_motor_loss_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  65);
}

/**
 * @brief Decode a hexsil_state message into a struct
 *
 * @param msg The message to decode
 * @param hexsil_state C-struct to decode the message contents into
 */
static inline void mavlink_msg_hexsil_state_decode(const mavlink_message_t* msg, mavlink_hexsil_state_t* hexsil_state)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    hexsil_state->time_boot_ms = mavlink_msg_hexsil_state_get_time_boot_ms(msg);
    hexsil_state->parse_errors = mavlink_msg_hexsil_state_get_parse_errors(msg);
    hexsil_state->rx_noise = mavlink_msg_hexsil_state_get_rx_noise(msg);
    hexsil_state->rx_frames = mavlink_msg_hexsil_state_get_rx_frames(msg);
    hexsil_state->collective_rpm = mavlink_msg_hexsil_state_get_collective_rpm(msg);
    hexsil_state->roll_est_cdeg = mavlink_msg_hexsil_state_get_roll_est_cdeg(msg);
    hexsil_state->pitch_est_cdeg = mavlink_msg_hexsil_state_get_pitch_est_cdeg(msg);
    hexsil_state->roll_acc_cdeg = mavlink_msg_hexsil_state_get_roll_acc_cdeg(msg);
    hexsil_state->pitch_acc_cdeg = mavlink_msg_hexsil_state_get_pitch_acc_cdeg(msg);
    hexsil_state->keys = mavlink_msg_hexsil_state_get_keys(msg);
    hexsil_state->link_age_ms = mavlink_msg_hexsil_state_get_link_age_ms(msg);
    hexsil_state->lock_refusals = mavlink_msg_hexsil_state_get_lock_refusals(msg);
    hexsil_state->tx_dropped = mavlink_msg_hexsil_state_get_tx_dropped(msg);
    hexsil_state->landed = mavlink_msg_hexsil_state_get_landed(msg);
    hexsil_state->phase = mavlink_msg_hexsil_state_get_phase(msg);
    hexsil_state->failsafe = mavlink_msg_hexsil_state_get_failsafe(msg);
    hexsil_state->frame_mode = mavlink_msg_hexsil_state_get_frame_mode(msg);
    hexsil_state->clock_hz = mavlink_msg_hexsil_state_get_clock_hz(msg);
    hexsil_state->clock_ok = mavlink_msg_hexsil_state_get_clock_ok(msg);
    hexsil_state->held = mavlink_msg_hexsil_state_get_held(msg);
    hexsil_state->level_refusals = mavlink_msg_hexsil_state_get_level_refusals(msg);
    hexsil_state->vert_mode = mavlink_msg_hexsil_state_get_vert_mode(msg);
    hexsil_state->climb_est_cms = mavlink_msg_hexsil_state_get_climb_est_cms(msg);
    hexsil_state->height_est_dm = mavlink_msg_hexsil_state_get_height_est_dm(msg);
    hexsil_state->vert_state = mavlink_msg_hexsil_state_get_vert_state(msg);
    hexsil_state->trim_rpm = mavlink_msg_hexsil_state_get_trim_rpm(msg);
    hexsil_state->crash = mavlink_msg_hexsil_state_get_crash(msg);
    hexsil_state->crash_count = mavlink_msg_hexsil_state_get_crash_count(msg);
    hexsil_state->rx_unknown = mavlink_msg_hexsil_state_get_rx_unknown(msg);
    hexsil_state->ignored_commands = mavlink_msg_hexsil_state_get_ignored_commands(msg);
    hexsil_state->board = mavlink_msg_hexsil_state_get_board(msg);
    hexsil_state->motor_lost = mavlink_msg_hexsil_state_get_motor_lost(msg);
    hexsil_state->motor_loss_ms = mavlink_msg_hexsil_state_get_motor_loss_ms(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_HEXSIL_STATE_LEN? msg->len : MAVLINK_MSG_ID_HEXSIL_STATE_LEN;
        memset(hexsil_state, 0, MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
    memcpy(hexsil_state, _MAV_PAYLOAD(msg), len);
#endif
}
