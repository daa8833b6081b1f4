/* MAVLink configured for a 4 KB part: one channel,
 * no signing, the lean hexsil dialect only. Include this, never the generated headers. */
#ifndef MAVLINK_CFG_H
#define MAVLINK_CFG_H

#define MAVLINK_COMM_NUM_BUFFERS 1
#define MAVLINK_NO_SIGN_PACKET
#define MAVLINK_NO_SIGNATURE_CHECK
/* The largest message this dialect carries has a 64 B payload or less; longer frames (a
 * ground station's FILE_TRANSFER_PROTOCOL, say) are rejected by the parser as errors.
 * This shrinks each message buffer from 291 B to about 100 B. */
#define MAVLINK_MAX_PAYLOAD_LEN 64

/* the generated headers are on the -isystem path: their own warnings are mavgen's */
#include <hexsil/mavlink.h>

_Static_assert(MAVLINK_MSG_ID_SYS_STATUS_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");
_Static_assert(MAVLINK_MSG_ID_SERVO_OUTPUT_RAW_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");
_Static_assert(MAVLINK_MSG_ID_COMMAND_LONG_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "payload limit too small");

#define FC_SYSID 1
#define FC_COMPID MAV_COMP_ID_AUTOPILOT1

#endif
