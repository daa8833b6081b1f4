#include "link.h"
#include "arming.h"
#include "input.h"
#include "mavlink_cfg.h"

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

static void on_command_long(fc_t *fc, const mavlink_message_t *msg)
{
    mavlink_command_long_t cmd;
    mavlink_msg_command_long_decode(msg, &cmd);
    if (cmd.target_system != FC_SYSID && cmd.target_system != 0) return;
    uint8_t result = MAV_RESULT_UNSUPPORTED;
    if (cmd.command == MAV_CMD_COMPONENT_ARM_DISARM) {
        if (cmd.param1 == 1.0f) result = arming_request(fc, 1, 0);
        else if (cmd.param1 == 0.0f) result = arming_request(fc, 0, cmd.param2 == (float)ARMING_FORCE_CODE);
        else result = MAV_RESULT_DENIED;
    }
    /* everything else (MAVProxy's REQUEST_MESSAGE, SET_MESSAGE_INTERVAL, ...) is answered
     * UNSUPPORTED, so a ground station stops waiting instead of retrying */
    fc->ack_pending = 1;
    fc->ack_command = cmd.command;
    fc->ack_result = result;
    fc->gcs_sysid = msg->sysid;
    fc->gcs_compid = msg->compid;
}

static void on_frame(fc_t *fc, const mavlink_message_t *msg)
{
    if (msg->sysid == FC_SYSID) return; /* our own echo, or another craft with our id */
    fc->rx_frames++;
    fc->link_rx_us = fc->now_us;
    fc->link_ever = 1;
    switch (msg->msgid) {
    case MAVLINK_MSG_ID_MANUAL_CONTROL: {
        mavlink_manual_control_t mc;
        mavlink_msg_manual_control_decode(msg, &mc);
        if (mc.target == FC_SYSID || mc.target == 0)
            input_manual_control(fc, mc.x, mc.y, mc.z, mc.r);
        break;
    }
    case MAVLINK_MSG_ID_COMMAND_LONG:
        on_command_long(fc, msg);
        break;
    default:
        break; /* HEARTBEAT keeps the link alive; the rest is ignored harmlessly */
    }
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
    if (!idle && fc->rx_seen && TIME_AFTER(fc->now_us, fc->last_rx_us + FW_RX_FRAME_TIMEOUT_MS * 1000UL)) {
        mavlink_reset_channel_status(MAVLINK_COMM_0); /* cut short: start over on this byte */
        fc->parse_errors++;
        input_noise(fc);
        idle = 1;
    }
    input_rx_byte_seen(fc);
    if (idle && byte != MAVLINK_STX && byte != MAVLINK_STX_MAVLINK1) {
        input_idle_byte(fc, byte); /* a keypad digit, or noise (which ends a keypad run) */
        if (!(byte >= '1' && byte <= '9')) fc->rx_noise++;
    } else {
        uint8_t overruns = chan->buffer_overrun;
        /* NULL outputs: the frame stays in the channel's own buffer (saves 300 B of RAM) */
        uint8_t r = mavlink_frame_char(MAVLINK_COMM_0, byte, NULL, NULL);
        if (r == MAVLINK_FRAMING_OK) {
            on_frame(fc, mavlink_get_channel_buffer(MAVLINK_COMM_0));
        } else if (r == MAVLINK_FRAMING_BAD_CRC || r == MAVLINK_FRAMING_BAD_SIGNATURE ||
                   chan->buffer_overrun != overruns) { /* bad, unknown, or longer than any message here */
            fc->parse_errors++;
            input_noise(fc);
        }
    }
    fc->last_rx_us = fc->now_us;
    fc->rx_seen = 1;
}
