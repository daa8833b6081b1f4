/* MAVLink configured for a 4 KB part: one channel,
 * no signing, the lean hexsil dialect only. Include this, never the generated headers. */
#ifndef MAVLINK_CFG_H
#define MAVLINK_CFG_H

#define MAVLINK_COMM_NUM_BUFFERS 1
#define MAVLINK_NO_SIGN_PACKET
#define MAVLINK_NO_SIGNATURE_CHECK
/* The largest message this dialect carries has a 68 B payload or less (HEXSIL_STATE's 67 since
 * issue 31's lost-motor fields); longer frames (a ground station's FILE_TRANSFER_PROTOCOL, say) are
 * rejected by the parser as errors. This shrinks each message buffer from 291 B to about 100 B;
 * 68 keeps the payload's 8-byte words at the 9 of 64 (mavlink_types.h: payload + CRC, rounded up). */
#define MAVLINK_MAX_PAYLOAD_LEN 68

/* On the AVR, avr-libc's CRC-CCITT step: the same CRC-16/MCRF4XX update as MAVLink's C
 * (avr-libc documents that C as its equivalent), in ~1/3 of the cycles a byte */
#ifdef __AVR__
#include <stdint.h>
#include <util/crc16.h>
#define HAVE_CRC_ACCUMULATE
static inline void crc_accumulate(uint8_t data, uint16_t *crcAccum) { *crcAccum = _crc_ccitt_update(*crcAccum, data); }
#endif

/* The parser's CRC_EXTRA table holds only the messages the firmware takes from a ground station
 * (mavgen's holds every message of the dialect, 10 B each, in RAM): one definition for both boards,
 * so both tell a frame they cannot check (rx_unknown) the same way. */
#ifndef MAVLINK_CFG_FULL_CRC_TABLE /* a test harness that parses the firmware's telemetry: mavgen's table */
#include <mavlink_types.h>
#define MAVLINK_GET_MSG_ENTRY
static inline const mavlink_msg_entry_t *mavlink_get_msg_entry(uint32_t msgid);
#endif

/* the generated headers are on the -isystem path: their own warnings are mavgen's */
#include <hexsil/mavlink.h>
#include "rom.h"

#ifndef MAVLINK_CFG_FULL_CRC_TABLE
#define MAVLINK_RX_ENTRY(N) \
    {MAVLINK_MSG_ID_##N, MAVLINK_MSG_ID_##N##_CRC, MAVLINK_MSG_ID_##N##_MIN_LEN, MAVLINK_MSG_ID_##N##_LEN, 0, 0, 0}
static inline const mavlink_msg_entry_t *mavlink_get_msg_entry(uint32_t msgid)
{
    static const mavlink_msg_entry_t rx[] ROM_TABLE = {
        MAVLINK_RX_ENTRY(HEARTBEAT), MAVLINK_RX_ENTRY(SYSTEM_TIME), MAVLINK_RX_ENTRY(PARAM_REQUEST_READ),
        MAVLINK_RX_ENTRY(PARAM_REQUEST_LIST), MAVLINK_RX_ENTRY(PARAM_SET), MAVLINK_RX_ENTRY(MISSION_REQUEST_LIST),
        MAVLINK_RX_ENTRY(REQUEST_DATA_STREAM), MAVLINK_RX_ENTRY(MANUAL_CONTROL), MAVLINK_RX_ENTRY(RC_CHANNELS_OVERRIDE),
        MAVLINK_RX_ENTRY(COMMAND_LONG), MAVLINK_RX_ENTRY(TIMESYNC),
    };
    static mavlink_msg_entry_t e;
    for (uint8_t i = 0; i < sizeof rx / sizeof rx[0]; i++) {
        uint32_t id;
        ROM_COPY(&id, &rx[i].msgid, sizeof id); /* the id first: the whole entry only on a match */
        if (id == msgid) {
            ROM_COPY(&e, &rx[i], sizeof e);
            return &e;
        }
    }
    return NULL;
}
#undef MAVLINK_RX_ENTRY
#endif

_Static_assert(MAVLINK_MSG_ID_SYS_STATUS_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");
_Static_assert(MAVLINK_MSG_ID_SERVO_OUTPUT_RAW_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");
_Static_assert(MAVLINK_MSG_ID_COMMAND_LONG_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");
_Static_assert(MAVLINK_MSG_ID_HEXSIL_STATE_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");
_Static_assert(MAVLINK_MSG_ID_GPS_RAW_INT_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");
_Static_assert((MAVLINK_MAX_PAYLOAD_LEN + 2 + 7) / 8 == (64 + 2 + 7) / 8, "the message buffers keep their size");

#define FC_SYSID 1
#define FC_COMPID MAV_COMP_ID_AUTOPILOT1

#endif
