#pragma once
// MESSAGE HEXSIL_SIM_COMMAND PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND 42903


typedef struct __mavlink_hexsil_sim_command_t {
 uint32_t request_id; /*<  Chosen by the sender; the answer carries it back.*/
 float value; /*<  SET_PARAM: its value.*/
 uint16_t keys; /*<  KEYS (reserved): bit k-1 held for key k (1-9).*/
 uint8_t command; /*<  What to do.*/
 uint8_t flags; /*<  HEXSIL_SIM_FLAG_*.*/
 char param_id[16]; /*<  SET_PARAM: the parameter's name (SIM_WIND_SPD, ...).*/
} mavlink_hexsil_sim_command_t;

#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN 28
#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN 28
#define MAVLINK_MSG_ID_42903_LEN 28
#define MAVLINK_MSG_ID_42903_MIN_LEN 28

#define MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC 252
#define MAVLINK_MSG_ID_42903_CRC 252

#define MAVLINK_MSG_HEXSIL_SIM_COMMAND_FIELD_PARAM_ID_LEN 16

#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_HEXSIL_SIM_COMMAND { \
    42903, \
    "HEXSIL_SIM_COMMAND", \
    6, \
    {  { "request_id", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_sim_command_t, request_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 10, offsetof(mavlink_hexsil_sim_command_t, command) }, \
         { "flags", NULL, MAVLINK_TYPE_UINT8_T, 0, 11, offsetof(mavlink_hexsil_sim_command_t, flags) }, \
         { "param_id", NULL, MAVLINK_TYPE_CHAR, 16, 12, offsetof(mavlink_hexsil_sim_command_t, param_id) }, \
         { "value", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_hexsil_sim_command_t, value) }, \
         { "keys", NULL, MAVLINK_TYPE_UINT16_T, 0, 8, offsetof(mavlink_hexsil_sim_command_t, keys) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_HEXSIL_SIM_COMMAND { \
    "HEXSIL_SIM_COMMAND", \
    6, \
    {  { "request_id", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_sim_command_t, request_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 10, offsetof(mavlink_hexsil_sim_command_t, command) }, \
         { "flags", NULL, MAVLINK_TYPE_UINT8_T, 0, 11, offsetof(mavlink_hexsil_sim_command_t, flags) }, \
         { "param_id", NULL, MAVLINK_TYPE_CHAR, 16, 12, offsetof(mavlink_hexsil_sim_command_t, param_id) }, \
         { "value", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_hexsil_sim_command_t, value) }, \
         { "keys", NULL, MAVLINK_TYPE_UINT16_T, 0, 8, offsetof(mavlink_hexsil_sim_command_t, keys) }, \
         } \
}
#endif

/**
 * @brief Pack a hexsil_sim_command message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param request_id  Chosen by the sender; the answer carries it back.
 * @param command  What to do.
 * @param flags  HEXSIL_SIM_FLAG_*.
 * @param param_id  SET_PARAM: the parameter's name (SIM_WIND_SPD, ...).
 * @param value  SET_PARAM: its value.
 * @param keys  KEYS (reserved): bit k-1 held for key k (1-9).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t request_id, uint8_t command, uint8_t flags, const char *param_id, float value, uint16_t keys)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, request_id);
    _mav_put_float(buf, 4, value);
    _mav_put_uint16_t(buf, 8, keys);
    _mav_put_uint8_t(buf, 10, command);
    _mav_put_uint8_t(buf, 11, flags);
    _mav_put_char_array(buf, 12, param_id, 16);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
#else
    mavlink_hexsil_sim_command_t packet;
    packet.request_id = request_id;
    packet.value = value;
    packet.keys = keys;
    packet.command = command;
    packet.flags = flags;
    mav_array_memcpy(packet.param_id, param_id, sizeof(char)*16);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
}

/**
 * @brief Pack a hexsil_sim_command message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param request_id  Chosen by the sender; the answer carries it back.
 * @param command  What to do.
 * @param flags  HEXSIL_SIM_FLAG_*.
 * @param param_id  SET_PARAM: the parameter's name (SIM_WIND_SPD, ...).
 * @param value  SET_PARAM: its value.
 * @param keys  KEYS (reserved): bit k-1 held for key k (1-9).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t request_id, uint8_t command, uint8_t flags, const char *param_id, float value, uint16_t keys)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, request_id);
    _mav_put_float(buf, 4, value);
    _mav_put_uint16_t(buf, 8, keys);
    _mav_put_uint8_t(buf, 10, command);
    _mav_put_uint8_t(buf, 11, flags);
    _mav_put_char_array(buf, 12, param_id, 16);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
#else
    mavlink_hexsil_sim_command_t packet;
    packet.request_id = request_id;
    packet.value = value;
    packet.keys = keys;
    packet.command = command;
    packet.flags = flags;
    mav_array_memcpy(packet.param_id, param_id, sizeof(char)*16);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
#endif
}

/**
 * @brief Pack a hexsil_sim_command message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param request_id  Chosen by the sender; the answer carries it back.
 * @param command  What to do.
 * @param flags  HEXSIL_SIM_FLAG_*.
 * @param param_id  SET_PARAM: the parameter's name (SIM_WIND_SPD, ...).
 * @param value  SET_PARAM: its value.
 * @param keys  KEYS (reserved): bit k-1 held for key k (1-9).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t request_id,uint8_t command,uint8_t flags,const char *param_id,float value,uint16_t keys)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, request_id);
    _mav_put_float(buf, 4, value);
    _mav_put_uint16_t(buf, 8, keys);
    _mav_put_uint8_t(buf, 10, command);
    _mav_put_uint8_t(buf, 11, flags);
    _mav_put_char_array(buf, 12, param_id, 16);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
#else
    mavlink_hexsil_sim_command_t packet;
    packet.request_id = request_id;
    packet.value = value;
    packet.keys = keys;
    packet.command = command;
    packet.flags = flags;
    mav_array_memcpy(packet.param_id, param_id, sizeof(char)*16);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
}

/**
 * @brief Encode a hexsil_sim_command struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_sim_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_hexsil_sim_command_t* hexsil_sim_command)
{
    return mavlink_msg_hexsil_sim_command_pack(system_id, component_id, msg, hexsil_sim_command->request_id, hexsil_sim_command->command, hexsil_sim_command->flags, hexsil_sim_command->param_id, hexsil_sim_command->value, hexsil_sim_command->keys);
}

/**
 * @brief Encode a hexsil_sim_command struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_sim_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_hexsil_sim_command_t* hexsil_sim_command)
{
    return mavlink_msg_hexsil_sim_command_pack_chan(system_id, component_id, chan, msg, hexsil_sim_command->request_id, hexsil_sim_command->command, hexsil_sim_command->flags, hexsil_sim_command->param_id, hexsil_sim_command->value, hexsil_sim_command->keys);
}

/**
 * @brief Encode a hexsil_sim_command struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_sim_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_hexsil_sim_command_t* hexsil_sim_command)
{
    return mavlink_msg_hexsil_sim_command_pack_status(system_id, component_id, _status, msg,  hexsil_sim_command->request_id, hexsil_sim_command->command, hexsil_sim_command->flags, hexsil_sim_command->param_id, hexsil_sim_command->value, hexsil_sim_command->keys);
}

/**
 * @brief Send a hexsil_sim_command message
 * @param chan MAVLink channel to send the message
 *
 * @param request_id  Chosen by the sender; the answer carries it back.
 * @param command  What to do.
 * @param flags  HEXSIL_SIM_FLAG_*.
 * @param param_id  SET_PARAM: the parameter's name (SIM_WIND_SPD, ...).
 * @param value  SET_PARAM: its value.
 * @param keys  KEYS (reserved): bit k-1 held for key k (1-9).
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_hexsil_sim_command_send(mavlink_channel_t chan, uint32_t request_id, uint8_t command, uint8_t flags, const char *param_id, float value, uint16_t keys)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, request_id);
    _mav_put_float(buf, 4, value);
    _mav_put_uint16_t(buf, 8, keys);
    _mav_put_uint8_t(buf, 10, command);
    _mav_put_uint8_t(buf, 11, flags);
    _mav_put_char_array(buf, 12, param_id, 16);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND, buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
#else
    mavlink_hexsil_sim_command_t packet;
    packet.request_id = request_id;
    packet.value = value;
    packet.keys = keys;
    packet.command = command;
    packet.flags = flags;
    mav_array_memcpy(packet.param_id, param_id, sizeof(char)*16);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND, (const char *)&packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
#endif
}

/**
 * @brief Send a hexsil_sim_command message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_hexsil_sim_command_send_struct(mavlink_channel_t chan, const mavlink_hexsil_sim_command_t* hexsil_sim_command)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_hexsil_sim_command_send(chan, hexsil_sim_command->request_id, hexsil_sim_command->command, hexsil_sim_command->flags, hexsil_sim_command->param_id, hexsil_sim_command->value, hexsil_sim_command->keys);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND, (const char *)hexsil_sim_command, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
#endif
}

#if MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_hexsil_sim_command_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t request_id, uint8_t command, uint8_t flags, const char *param_id, float value, uint16_t keys)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, request_id);
    _mav_put_float(buf, 4, value);
    _mav_put_uint16_t(buf, 8, keys);
    _mav_put_uint8_t(buf, 10, command);
    _mav_put_uint8_t(buf, 11, flags);
    _mav_put_char_array(buf, 12, param_id, 16);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND, buf, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
#else
    mavlink_hexsil_sim_command_t *packet = (mavlink_hexsil_sim_command_t *)msgbuf;
    packet->request_id = request_id;
    packet->value = value;
    packet->keys = keys;
    packet->command = command;
    packet->flags = flags;
    mav_array_memcpy(packet->param_id, param_id, sizeof(char)*16);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND, (const char *)packet, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_CRC);
#endif
}
#endif

#endif

// MESSAGE HEXSIL_SIM_COMMAND UNPACKING


/**
 * @brief Get field request_id from hexsil_sim_command message
 *
 * @return  Chosen by the sender; the answer carries it back.
 */
static inline uint32_t mavlink_msg_hexsil_sim_command_get_request_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field command from hexsil_sim_command message
 *
 * @return  What to do.
 */
static inline uint8_t mavlink_msg_hexsil_sim_command_get_command(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  10);
}

/**
 * @brief Get field flags from hexsil_sim_command message
 *
 * @return  HEXSIL_SIM_FLAG_*.
 */
static inline uint8_t mavlink_msg_hexsil_sim_command_get_flags(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  11);
}

/**
 * @brief Get field param_id from hexsil_sim_command message
 *
 * @return  SET_PARAM: the parameter's name (SIM_WIND_SPD, ...).
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_get_param_id(const mavlink_message_t* msg, char *param_id)
{
    return _MAV_RETURN_char_array(msg, param_id, 16,  12);
}

/**
 * @brief Get field value from hexsil_sim_command message
 *
 * @return  SET_PARAM: its value.
 */
static inline float mavlink_msg_hexsil_sim_command_get_value(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field keys from hexsil_sim_command message
 *
 * @return  KEYS (reserved): bit k-1 held for key k (1-9).
 */
static inline uint16_t mavlink_msg_hexsil_sim_command_get_keys(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  8);
}

/**
 * @brief Decode a hexsil_sim_command message into a struct
 *
 * @param msg The message to decode
 * @param hexsil_sim_command C-struct to decode the message contents into
 */
static inline void mavlink_msg_hexsil_sim_command_decode(const mavlink_message_t* msg, mavlink_hexsil_sim_command_t* hexsil_sim_command)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    hexsil_sim_command->request_id = mavlink_msg_hexsil_sim_command_get_request_id(msg);
    hexsil_sim_command->value = mavlink_msg_hexsil_sim_command_get_value(msg);
    hexsil_sim_command->keys = mavlink_msg_hexsil_sim_command_get_keys(msg);
    hexsil_sim_command->command = mavlink_msg_hexsil_sim_command_get_command(msg);
    hexsil_sim_command->flags = mavlink_msg_hexsil_sim_command_get_flags(msg);
    mavlink_msg_hexsil_sim_command_get_param_id(msg, hexsil_sim_command->param_id);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN? msg->len : MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN;
        memset(hexsil_sim_command, 0, MAVLINK_MSG_ID_HEXSIL_SIM_COMMAND_LEN);
    memcpy(hexsil_sim_command, _MAV_PAYLOAD(msg), len);
#endif
}
