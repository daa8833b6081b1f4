#pragma once
// MESSAGE HEXSIL_SIM_COMMAND_ACK PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK 42904


typedef struct __mavlink_hexsil_sim_command_ack_t {
 uint64_t time_usec; /*< [us] Simulated time at which it was applied or refused.*/
 uint32_t request_id; /*<  The request's.*/
 uint8_t command; /*<  The request's.*/
 uint8_t result; /*<  ACCEPTED: done. DENIED: refused, text says why (unlocked, an unknown name, a value out of range). UNSUPPORTED: a command this SIL does not do.*/
 char text[50]; /*<  What was done, or why not.*/
} mavlink_hexsil_sim_command_ack_t;

#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN 64
#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN 64
#define MAVLINK_MSG_ID_42904_LEN 64
#define MAVLINK_MSG_ID_42904_MIN_LEN 64

#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC 81
#define MAVLINK_MSG_ID_42904_CRC 81

#define MAVLINK_MSG_HEXSIL_SIM_COMMAND_ACK_FIELD_TEXT_LEN 50

#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_HEXSIL_SIM_COMMAND_ACK { \
    42904, \
    "HEXSIL_SIM_COMMAND_ACK", \
    5, \
    {  { "request_id", NULL, MAVLINK_TYPE_UINT32_T, 0, 8, offsetof(mavlink_hexsil_sim_command_ack_t, request_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 12, offsetof(mavlink_hexsil_sim_command_ack_t, command) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 13, offsetof(mavlink_hexsil_sim_command_ack_t, result) }, \
         { "time_usec", NULL, MAVLINK_TYPE_UINT64_T, 0, 0, offsetof(mavlink_hexsil_sim_command_ack_t, time_usec) }, \
         { "text", NULL, MAVLINK_TYPE_CHAR, 50, 14, offsetof(mavlink_hexsil_sim_command_ack_t, text) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_HEXSIL_SIM_COMMAND_ACK { \
    "HEXSIL_SIM_COMMAND_ACK", \
    5, \
    {  { "request_id", NULL, MAVLINK_TYPE_UINT32_T, 0, 8, offsetof(mavlink_hexsil_sim_command_ack_t, request_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 12, offsetof(mavlink_hexsil_sim_command_ack_t, command) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 13, offsetof(mavlink_hexsil_sim_command_ack_t, result) }, \
         { "time_usec", NULL, MAVLINK_TYPE_UINT64_T, 0, 0, offsetof(mavlink_hexsil_sim_command_ack_t, time_usec) }, \
         { "text", NULL, MAVLINK_TYPE_CHAR, 50, 14, offsetof(mavlink_hexsil_sim_command_ack_t, text) }, \
         } \
}
#endif

/**
 * @brief Pack a hexsil_sim_command_ack message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param request_id  The request's.
 * @param command  The request's.
 * @param result  ACCEPTED: done. DENIED: refused, text says why (unlocked, an unknown name, a value out of range). UNSUPPORTED: a command this SIL does not do.
 * @param time_usec [us] Simulated time at which it was applied or refused.
 * @param text  What was done, or why not.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_ack_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t request_id, uint8_t command, uint8_t result, uint64_t time_usec, const char *text)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, request_id);
    _mav_put_uint8_t(buf, 12, command);
    _mav_put_uint8_t(buf, 13, result);
    _mav_put_char_array(buf, 14, text, 50);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
#else
    mavlink_hexsil_sim_command_ack_t packet;
    packet.time_usec = time_usec;
    packet.request_id = request_id;
    packet.command = command;
    packet.result = result;
    mav_array_memcpy(packet.text, text, sizeof(char)*50);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
}

/**
 * @brief Pack a hexsil_sim_command_ack message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param request_id  The request's.
 * @param command  The request's.
 * @param result  ACCEPTED: done. DENIED: refused, text says why (unlocked, an unknown name, a value out of range). UNSUPPORTED: a command this SIL does not do.
 * @param time_usec [us] Simulated time at which it was applied or refused.
 * @param text  What was done, or why not.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_ack_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t request_id, uint8_t command, uint8_t result, uint64_t time_usec, const char *text)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, request_id);
    _mav_put_uint8_t(buf, 12, command);
    _mav_put_uint8_t(buf, 13, result);
    _mav_put_char_array(buf, 14, text, 50);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
#else
    mavlink_hexsil_sim_command_ack_t packet;
    packet.time_usec = time_usec;
    packet.request_id = request_id;
    packet.command = command;
    packet.result = result;
    mav_array_memcpy(packet.text, text, sizeof(char)*50);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
#endif
}

/**
 * @brief Pack a hexsil_sim_command_ack message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param request_id  The request's.
 * @param command  The request's.
 * @param result  ACCEPTED: done. DENIED: refused, text says why (unlocked, an unknown name, a value out of range). UNSUPPORTED: a command this SIL does not do.
 * @param time_usec [us] Simulated time at which it was applied or refused.
 * @param text  What was done, or why not.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_ack_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t request_id,uint8_t command,uint8_t result,uint64_t time_usec,const char *text)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, request_id);
    _mav_put_uint8_t(buf, 12, command);
    _mav_put_uint8_t(buf, 13, result);
    _mav_put_char_array(buf, 14, text, 50);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
#else
    mavlink_hexsil_sim_command_ack_t packet;
    packet.time_usec = time_usec;
    packet.request_id = request_id;
    packet.command = command;
    packet.result = result;
    mav_array_memcpy(packet.text, text, sizeof(char)*50);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
}

/**
 * @brief Encode a hexsil_sim_command_ack struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_sim_command_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_ack_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_hexsil_sim_command_ack_t* hexsil_sim_command_ack)
{
    return mavlink_msg_hexsil_sim_command_ack_pack(system_id, component_id, msg, hexsil_sim_command_ack->request_id, hexsil_sim_command_ack->command, hexsil_sim_command_ack->result, hexsil_sim_command_ack->time_usec, hexsil_sim_command_ack->text);
}

/**
 * @brief Encode a hexsil_sim_command_ack struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_sim_command_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_ack_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_hexsil_sim_command_ack_t* hexsil_sim_command_ack)
{
    return mavlink_msg_hexsil_sim_command_ack_pack_chan(system_id, component_id, chan, msg, hexsil_sim_command_ack->request_id, hexsil_sim_command_ack->command, hexsil_sim_command_ack->result, hexsil_sim_command_ack->time_usec, hexsil_sim_command_ack->text);
}

/**
 * @brief Encode a hexsil_sim_command_ack struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_sim_command_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_ack_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_hexsil_sim_command_ack_t* hexsil_sim_command_ack)
{
    return mavlink_msg_hexsil_sim_command_ack_pack_status(system_id, component_id, _status, msg,  hexsil_sim_command_ack->request_id, hexsil_sim_command_ack->command, hexsil_sim_command_ack->result, hexsil_sim_command_ack->time_usec, hexsil_sim_command_ack->text);
}

/**
 * @brief Send a hexsil_sim_command_ack message
 * @param chan MAVLink channel to send the message
 *
 * @param request_id  The request's.
 * @param command  The request's.
 * @param result  ACCEPTED: done. DENIED: refused, text says why (unlocked, an unknown name, a value out of range). UNSUPPORTED: a command this SIL does not do.
 * @param time_usec [us] Simulated time at which it was applied or refused.
 * @param text  What was done, or why not.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_hexsil_sim_command_ack_send(mavlink_channel_t chan, uint32_t request_id, uint8_t command, uint8_t result, uint64_t time_usec, const char *text)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, request_id);
    _mav_put_uint8_t(buf, 12, command);
    _mav_put_uint8_t(buf, 13, result);
    _mav_put_char_array(buf, 14, text, 50);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK, buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
#else
    mavlink_hexsil_sim_command_ack_t packet;
    packet.time_usec = time_usec;
    packet.request_id = request_id;
    packet.command = command;
    packet.result = result;
    mav_array_memcpy(packet.text, text, sizeof(char)*50);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK, (const char *)&packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
#endif
}

/**
 * @brief Send a hexsil_sim_command_ack message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_hexsil_sim_command_ack_send_struct(mavlink_channel_t chan, const mavlink_hexsil_sim_command_ack_t* hexsil_sim_command_ack)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_hexsil_sim_command_ack_send(chan, hexsil_sim_command_ack->request_id, hexsil_sim_command_ack->command, hexsil_sim_command_ack->result, hexsil_sim_command_ack->time_usec, hexsil_sim_command_ack->text);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK, (const char *)hexsil_sim_command_ack, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
#endif
}

#if MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_hexsil_sim_command_ack_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t request_id, uint8_t command, uint8_t result, uint64_t time_usec, const char *text)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, request_id);
    _mav_put_uint8_t(buf, 12, command);
    _mav_put_uint8_t(buf, 13, result);
    _mav_put_char_array(buf, 14, text, 50);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK, buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
#else
    mavlink_hexsil_sim_command_ack_t *packet = (mavlink_hexsil_sim_command_ack_t *)msgbuf;
    packet->time_usec = time_usec;
    packet->request_id = request_id;
    packet->command = command;
    packet->result = result;
    mav_array_memcpy(packet->text, text, sizeof(char)*50);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK, (const char *)packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_CRC);
#endif
}
#endif

#endif

// MESSAGE HEXSIL_SIM_COMMAND_ACK UNPACKING


/**
 * @brief Get field request_id from hexsil_sim_command_ack message
 *
 * @return  The request's.
 */
static inline uint32_t mavlink_msg_hexsil_sim_command_ack_get_request_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  8);
}

/**
 * @brief Get field command from hexsil_sim_command_ack message
 *
 * @return  The request's.
 */
static inline uint8_t mavlink_msg_hexsil_sim_command_ack_get_command(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  12);
}

/**
 * @brief Get field result from hexsil_sim_command_ack message
 *
 * @return  ACCEPTED: done. DENIED: refused, text says why (unlocked, an unknown name, a value out of range). UNSUPPORTED: a command this SIL does not do.
 */
static inline uint8_t mavlink_msg_hexsil_sim_command_ack_get_result(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  13);
}

/**
 * @brief Get field time_usec from hexsil_sim_command_ack message
 *
 * @return [us] Simulated time at which it was applied or refused.
 */
static inline uint64_t mavlink_msg_hexsil_sim_command_ack_get_time_usec(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint64_t(msg,  0);
}

/**
 * @brief Get field text from hexsil_sim_command_ack message
 *
 * @return  What was done, or why not.
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_ack_get_text(const mavlink_message_t* msg, char *text)
{
    return _MAV_RETURN_char_array(msg, text, 50,  14);
}

/**
 * @brief Decode a hexsil_sim_command_ack message into a struct
 *
 * @param msg The message to decode
 * @param hexsil_sim_command_ack C-struct to decode the message contents into
 */
static inline void mavlink_msg_hexsil_sim_command_ack_decode(const mavlink_message_t* msg, mavlink_hexsil_sim_command_ack_t* hexsil_sim_command_ack)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    hexsil_sim_command_ack->time_usec = mavlink_msg_hexsil_sim_command_ack_get_time_usec(msg);
    hexsil_sim_command_ack->request_id = mavlink_msg_hexsil_sim_command_ack_get_request_id(msg);
    hexsil_sim_command_ack->command = mavlink_msg_hexsil_sim_command_ack_get_command(msg);
    hexsil_sim_command_ack->result = mavlink_msg_hexsil_sim_command_ack_get_result(msg);
    mavlink_msg_hexsil_sim_command_ack_get_text(msg, hexsil_sim_command_ack->text);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN? msg->len : MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN;
        memset(hexsil_sim_command_ack, 0, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_ACK_LEN);
    memcpy(hexsil_sim_command_ack, _MAV_PAYLOAD(msg), len);
#endif
}
