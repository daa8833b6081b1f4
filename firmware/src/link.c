#include "link.h"
#include "gyro_tcal.h"
#include "arming.h"
#include "input.h"
#include "mavlink_cfg.h"
#include "params.h"
#include "statustext.h"
#include "telemetry.h"
#include <hexsil_keys.h>

#include <string.h>

void link_init(fc_t *fc)
{
    (void)fc;
    /* all of it: a restarted in-process firmware must parse exactly as a freshly booted one
     * (on the AVR this is what .bss already holds). mavlink_get_channel_status is static
     * inline with a static inside: this file's copy parses, telemetry.c's copy sends. */
    memset(mavlink_get_channel_status(MAVLINK_COMM_0), 0, sizeof(mavlink_status_t));
    memset(mavlink_get_channel_buffer(MAVLINK_COMM_0), 0, sizeof(mavlink_message_t));
    mavlink_reset_channel_status(MAVLINK_COMM_0);
}

static uint8_t for_us(uint8_t target) { return target == FC_SYSID || target == 0; }

/* The craft obeys one ground station, the bound one: SYSID_MYGCS (fc->gcs_bound). A frame from
 * any other that would command it (addressed to it: the caller has checked) is not obeyed, and
 * counted (HEXSIL_STATE.ignored_commands). No STATUSTEXT: a stranger's stream of them would
 * crowd the pilot's events out of the 4-deep queue. */
static uint8_t obeyed(fc_t *fc, const mavlink_message_t *msg)
{
    if (msg->sysid == fc->gcs_bound) return 1;
    if (fc->ignored_commands < UINT16_MAX) fc->ignored_commands++;
    return 0;
}

static void answer(fc_t *fc, const mavlink_message_t *msg, uint16_t command, uint8_t result)
{
    fc->ack_pending = 1;
    fc->ack_command = command;
    fc->ack_result = result;
    fc->gcs_sysid = msg->sysid;
    fc->gcs_compid = msg->compid;
}

/* MAV_CMD_REQUEST_MESSAGE, MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES: AUTOPILOT_VERSION, or one of
 * the periodic messages once (a parameter: PARAM_REQUEST_READ) */
static uint8_t request_message(fc_t *fc, float id)
{
    if (id == (float)MAVLINK_MSG_ID_AUTOPILOT_VERSION) {
        fc->version_pending = 1;
        return MAV_RESULT_ACCEPTED;
    }
    return id >= 0.0f && id < 16777216.0f && telemetry_request((uint32_t)id) ? MAV_RESULT_ACCEPTED : MAV_RESULT_UNSUPPORTED;
}

static void on_command_long(fc_t *fc, const mavlink_message_t *msg)
{
    mavlink_command_long_t cmd;
    mavlink_msg_command_long_decode(msg, &cmd);
    if (cmd.target_system != FC_SYSID && cmd.target_system != 0) return;
    /* another station may ask for a message (every listener hears it anyway), nothing more */
    if (cmd.command != MAV_CMD_REQUEST_MESSAGE && cmd.command != MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES &&
        !obeyed(fc, msg)) {
        if (!fc->ack_pending || fc->gcs_sysid != fc->gcs_bound) /* never over the bound one's answer */
            answer(fc, msg, cmd.command, MAV_RESULT_DENIED);
        return;
    }
    uint8_t result = MAV_RESULT_UNSUPPORTED;
    switch (cmd.command) {
    case MAV_CMD_COMPONENT_ARM_DISARM:
        if (cmd.param1 == 1.0f) result = arming_request(fc, 1, 0);
        else if (cmd.param1 == 0.0f) result = arming_request(fc, 0, cmd.param2 == (float)ARMING_FORCE_CODE);
        else result = MAV_RESULT_DENIED;
        if (result == MAV_RESULT_IN_PROGRESS) /* an unlock the level calibration decides: a second ACK follows */
            arming_unlock_awaited(fc, msg->sysid, msg->compid);
        break;
    case MAV_CMD_DO_MOTOR_TEST:
        /* only locked, on the ground; and there it is not built: nothing here spins a motor */
        if (fc->phase != PHASE_LOCKED) {
            status_post(fc, EV_MOTOR_TEST_REFUSED, 0);
            result = MAV_RESULT_DENIED;
        } else {
            status_post(fc, EV_MOTOR_TEST_NONE, 0);
        }
        break;
    case MAV_CMD_REQUEST_MESSAGE:
        result = request_message(fc, cmd.param1);
        break;
    case MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
        result = cmd.param1 == 1.0f ? request_message(fc, (float)MAVLINK_MSG_ID_AUTOPILOT_VERSION) : MAV_RESULT_DENIED;
        break;
    case MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN: /* reboot.h: ACK first, then the watchdog's reset */
        result = reboot_request(fc, cmd.param1, cmd.param6, cmd.target_component);
        break;
    case MAV_CMD_PREFLIGHT_STORAGE:
        /* param1 2: every parameter to its default (ArduPilot's reset), applied at once and written
         * back; only locked (on the ground): in the air it would change the gains and the bound
         * station under the pilot. Storage is always written back: 0 and 1 are not served */
        if (cmd.param1 != 2.0f) result = MAV_RESULT_UNSUPPORTED;
        else if (fc->phase != PHASE_LOCKED) result = MAV_RESULT_DENIED;
        else {
            params_reset(fc);
            result = MAV_RESULT_ACCEPTED;
        }
        break;
    case MAV_CMD_PREFLIGHT_CALIBRATION:
        /* param1 3: the gyro's temperature calibration (ahrs.h), locked only; nothing else is built */
#if FW_BOARD_HAS_MPU6000
        if (cmd.param1 == 3.0f && cmd.param2 == 0.0f && cmd.param3 == 0.0f && cmd.param4 == 0.0f &&
            cmd.param5 == 0.0f && cmd.param6 == 0.0f && cmd.param7 == 0.0f)
            result = gyro_tcal_start(fc) ? MAV_RESULT_ACCEPTED : MAV_RESULT_DENIED;
#endif
        break;
    case MAV_CMD_SET_MESSAGE_INTERVAL:
        result = cmd.param1 >= 0.0f && cmd.param1 < 16777216.0f && cmd.param2 == cmd.param2
                     ? telemetry_set_interval((uint32_t)cmd.param1, cmd.param2)
                     : MAV_RESULT_DENIED;
        break;
    default:
        break; /* everything else (GET_HOME_POSITION, ...) is answered UNSUPPORTED, so a ground
                  station stops waiting instead of retrying */
    }
    answer(fc, msg, cmd.command, result);
}

static void on_param(fc_t *fc, const mavlink_message_t *msg)
{
    switch (msg->msgid) {
    case MAVLINK_MSG_ID_PARAM_REQUEST_LIST:
        if (for_us(mavlink_msg_param_request_list_get_target_system(msg)))
            params_mark_all(fc);
        break;
    case MAVLINK_MSG_ID_PARAM_REQUEST_READ: {
        mavlink_param_request_read_t r;
        mavlink_msg_param_request_read_decode(msg, &r);
        if (!for_us(r.target_system)) break;
        int16_t i = r.param_index >= 0 ? r.param_index : params_find(r.param_id);
        if (i >= 0 && i < FW_PARAM_COUNT) params_mark(fc, (uint8_t)i);
        break;
    }
    default: { /* PARAM_SET: the value set, or unchanged if refused, comes back as PARAM_VALUE */
        mavlink_param_set_t s;
        mavlink_msg_param_set_decode(msg, &s);
        if (!for_us(s.target_system)) break;
        uint8_t obey = obeyed(fc, msg); /* another station may read the parameters, not set them */
        int8_t i = params_find(s.param_id);
        if (i < 0) break; /* no such parameter: nothing to answer (as ArduPilot) */
        if (obey && !params_set(fc, (uint8_t)i, s.param_value)) status_post(fc, EV_PARAM_RANGE, (uint8_t)i);
        params_mark(fc, (uint8_t)i);
        break;
    }
    }
}

static void on_frame(fc_t *fc, const mavlink_message_t *msg)
{
    if (msg->sysid == FC_SYSID) return; /* our own echo, or another craft with our id */
    fc->rx_frames++;
    if (msg->sysid == fc->gcs_bound) { /* the link-loss failsafe's clock: the bound station's frames only */
        fc->link_rx_us = fc->now_us;
        fc->link_ever = 1;
    }
    switch (msg->msgid) {
    case MAVLINK_MSG_ID_MANUAL_CONTROL: {
        mavlink_manual_control_t mc;
        mavlink_msg_manual_control_decode(msg, &mc);
        if (for_us(mc.target) && obeyed(fc, msg)) input_axes(fc, mc.x, mc.y, mc.z, mc.r, KEY_HOLD_TIMEOUT_MS * 1000UL);
        break;
    }
    case MAVLINK_MSG_ID_RC_CHANNELS_OVERRIDE: {
        mavlink_rc_channels_override_t rc;
        mavlink_msg_rc_channels_override_decode(msg, &rc);
        if (rc.target_system == FC_SYSID && obeyed(fc, msg))
            input_rc_override(fc, rc.chan1_raw, rc.chan2_raw, rc.chan3_raw, rc.chan4_raw);
        break;
    }
    case MAVLINK_MSG_ID_COMMAND_LONG:
        on_command_long(fc, msg);
        break;
    case MAVLINK_MSG_ID_PARAM_REQUEST_LIST:
    case MAVLINK_MSG_ID_PARAM_REQUEST_READ:
    case MAVLINK_MSG_ID_PARAM_SET:
        on_param(fc, msg);
        break;
    default:
        /* HEARTBEAT keeps the link alive (the bound station's, above). REQUEST_DATA_STREAM is
         * taken and changes nothing: the rates are fitted to the baud (telemetry.c; SET_MESSAGE_INTERVAL may slow one). SYSTEM_TIME,
         * TIMESYNC, MISSION_REQUEST_LIST: nothing here uses them. */
        break;
    }
}

/* A frame longer than any message here (a tool's FILE_TRANSFER_PROTOCOL, 254 B): its bytes still to
 * come from its length byte on, the CRC and a signature (incompat flag 1, in the next byte) too */
static uint16_t oversize_rest(const mavlink_status_t *chan, uint8_t len)
{
    uint8_t v1 = (chan->flags & MAVLINK_STATUS_FLAG_IN_MAVLINK1) != 0;
    return (uint16_t)((v1 ? 4u : 8u) + len + MAVLINK_NUM_CHECKSUM_BYTES);
}

/* The parser, fed byte by byte. Counted exactly, once per frame: a bad CRC (or an unknown
 * message, whose CRC cannot check), a length over what this dialect carries, and a frame cut
 * short: a half-received frame is dropped when FW_RX_FRAME_TIMEOUT_MS pass between two of its
 * bytes, so a truncated frame cannot swallow the next one. mavlink_frame_char (not
 * mavlink_parse_char) tells each outcome apart. */
void link_rx_byte(fc_t *fc, uint8_t byte)
{
    mavlink_status_t *chan = mavlink_get_channel_status(MAVLINK_COMM_0);
    uint8_t idle = chan->parse_state <= MAVLINK_PARSE_STATE_IDLE;
    uint8_t late = fc->rx_seen && TIME_AFTER(fc->now_us, fc->last_rx_us + FW_RX_FRAME_TIMEOUT_MS * 1000UL);
    if (fc->oversize_left) { /* a too-long frame's bytes: counted once it has all come, unbroken */
        if (late) {
            fc->oversize_left = 0; /* cut short: it was an error after all */
            fc->parse_errors++;
        } else {
            if (fc->oversize_v2_first && (byte & MAVLINK_IFLAG_SIGNED)) /* its incompat flags: signed */
                fc->oversize_left = (uint16_t)(fc->oversize_left + MAVLINK_SIGNATURE_BLOCK_LEN);
            fc->oversize_v2_first = 0;
            if (--fc->oversize_left == 0) fc->rx_unknown++;
        }
    }
    if (!idle && late) {
        mavlink_reset_channel_status(MAVLINK_COMM_0); /* cut short: start over on this byte */
        fc->parse_errors++;
        input_frame_bad(fc, fc->last_rx_us);
        idle = 1;
    }
    /* the keypad (input.h) is told what each byte was: a good frame's bytes do not end a run */
    if (idle && byte != MAVLINK_STX && byte != MAVLINK_STX_MAVLINK1) {
        input_idle_byte(fc, byte); /* a keypad digit, or noise (which ends a keypad run) */
        if (!(byte >= '1' && byte <= '9') && !fc->oversize_left) fc->rx_noise++; /* not a long frame's */
    } else {
        uint8_t overruns = chan->buffer_overrun;
        /* NULL outputs: the frame stays in the channel's own buffer (saves 300 B of RAM) */
        uint8_t r = mavlink_frame_char(MAVLINK_COMM_0, byte, NULL, NULL);
        if (r == MAVLINK_FRAMING_OK) {
            if (fc->oversize_left) { /* a good frame inside: the long "frame" was noise */
                fc->oversize_left = 0;
                fc->parse_errors++;
            }
            input_frame_good(fc);
            on_frame(fc, mavlink_get_channel_buffer(MAVLINK_COMM_0));
        } else if (chan->buffer_overrun != overruns) { /* longer than any message here: wait for its end */
            if (fc->oversize_left) fc->parse_errors++; /* one inside another's bytes: that one was noise */
            fc->oversize_left = oversize_rest(chan, byte);
            fc->oversize_v2_first = !(chan->flags & MAVLINK_STATUS_FLAG_IN_MAVLINK1);
            input_frame_bad(fc, fc->now_us); /* the rest of it comes as loose bytes */
        } else if (r == MAVLINK_FRAMING_BAD_CRC || r == MAVLINK_FRAMING_BAD_SIGNATURE) {
            /* a message outside the dialect cannot be checked (no CRC_EXTRA): counted apart, and
             * bad for the keypad all the same (noise can frame one) */
            if (r == MAVLINK_FRAMING_BAD_CRC && !mavlink_get_msg_entry(mavlink_get_channel_buffer(MAVLINK_COMM_0)->msgid))
                fc->rx_unknown++;
            else
                fc->parse_errors++;
            input_frame_bad(fc, fc->now_us);
        } else if (chan->parse_state <= MAVLINK_PARSE_STATE_IDLE) {
            input_frame_bad(fc, fc->now_us); /* dropped by the parser itself (an unknown incompat flag) */
        } else {
            input_frame_byte(fc);
        }
    }
    fc->last_rx_us = fc->now_us;
    fc->rx_seen = 1;
}
