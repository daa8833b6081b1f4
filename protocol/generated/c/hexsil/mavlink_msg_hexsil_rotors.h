#pragma once
// MESSAGE HEXSIL_ROTORS PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_HEXSIL_ROTORS 42900


typedef struct __mavlink_hexsil_rotors_t {
 uint32_t time_boot_ms; /*< [ms] Firmware time.*/
 uint16_t rpm_cmd[6]; /*< [rpm] Commanded rotor speed.*/
 uint16_t pulse_us[6]; /*< [us] ESC pulse width.*/
} mavlink_hexsil_rotors_t;

#define MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN 28
#define MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN 28
#define MAVLINK_MSG_ID_42900_LEN 28
#define MAVLINK_MSG_ID_42900_MIN_LEN 28

#define MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC 163
#define MAVLINK_MSG_ID_42900_CRC 163

#define MAVLINK_MSG_HEXSIL_ROTORS_FIELD_RPM_CMD_LEN 6
#define MAVLINK_MSG_HEXSIL_ROTORS_FIELD_PULSE_US_LEN 6

#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_HEXSIL_ROTORS { \
    42900, \
    "HEXSIL_ROTORS", \
    3, \
    {  { "time_boot_ms", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_rotors_t, time_boot_ms) }, \
         { "rpm_cmd", NULL, MAVLINK_TYPE_UINT16_T, 6, 4, offsetof(mavlink_hexsil_rotors_t, rpm_cmd) }, \
         { "pulse_us", NULL, MAVLINK_TYPE_UINT16_T, 6, 16, offsetof(mavlink_hexsil_rotors_t, pulse_us) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_HEXSIL_ROTORS { \
    "HEXSIL_ROTORS", \
    3, \
    {  { "time_boot_ms", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_rotors_t, time_boot_ms) }, \
         { "rpm_cmd", NULL, MAVLINK_TYPE_UINT16_T, 6, 4, offsetof(mavlink_hexsil_rotors_t, rpm_cmd) }, \
         { "pulse_us", NULL, MAVLINK_TYPE_UINT16_T, 6, 16, offsetof(mavlink_hexsil_rotors_t, pulse_us) }, \
         } \
}
#endif

/**
 * @brief Pack a hexsil_rotors message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param rpm_cmd [rpm] Commanded rotor speed.
 * @param pulse_us [us] ESC pulse width.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_rotors_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t time_boot_ms, const uint16_t *rpm_cmd, const uint16_t *pulse_us)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t_array(buf, 4, rpm_cmd, 6);
    _mav_put_uint16_t_array(buf, 16, pulse_us, 6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
#else
    mavlink_hexsil_rotors_t packet;
    packet.time_boot_ms = time_boot_ms;
    mav_array_memcpy(packet.rpm_cmd, rpm_cmd, sizeof(uint16_t)*6);
    mav_array_memcpy(packet.pulse_us, pulse_us, sizeof(uint16_t)*6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_ROTORS;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
}

/**
 * @brief Pack a hexsil_rotors message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param rpm_cmd [rpm] Commanded rotor speed.
 * @param pulse_us [us] ESC pulse width.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_rotors_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t time_boot_ms, const uint16_t *rpm_cmd, const uint16_t *pulse_us)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t_array(buf, 4, rpm_cmd, 6);
    _mav_put_uint16_t_array(buf, 16, pulse_us, 6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
#else
    mavlink_hexsil_rotors_t packet;
    packet.time_boot_ms = time_boot_ms;
    mav_array_memcpy(packet.rpm_cmd, rpm_cmd, sizeof(uint16_t)*6);
    mav_array_memcpy(packet.pulse_us, pulse_us, sizeof(uint16_t)*6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_ROTORS;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
#endif
}

/**
 * @brief Pack a hexsil_rotors message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param time_boot_ms [ms] Firmware time.
 * @param rpm_cmd [rpm] Commanded rotor speed.
 * @param pulse_us [us] ESC pulse width.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_rotors_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t time_boot_ms,const uint16_t *rpm_cmd,const uint16_t *pulse_us)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t_array(buf, 4, rpm_cmd, 6);
    _mav_put_uint16_t_array(buf, 16, pulse_us, 6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
#else
    mavlink_hexsil_rotors_t packet;
    packet.time_boot_ms = time_boot_ms;
    mav_array_memcpy(packet.rpm_cmd, rpm_cmd, sizeof(uint16_t)*6);
    mav_array_memcpy(packet.pulse_us, pulse_us, sizeof(uint16_t)*6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_ROTORS;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
}

/**
 * @brief Encode a hexsil_rotors struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_rotors C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_rotors_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_hexsil_rotors_t* hexsil_rotors)
{
    return mavlink_msg_hexsil_rotors_pack(system_id, component_id, msg, hexsil_rotors->time_boot_ms, hexsil_rotors->rpm_cmd, hexsil_rotors->pulse_us);
}

/**
 * @brief Encode a hexsil_rotors struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_rotors C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_rotors_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_hexsil_rotors_t* hexsil_rotors)
{
    return mavlink_msg_hexsil_rotors_pack_chan(system_id, component_id, chan, msg, hexsil_rotors->time_boot_ms, hexsil_rotors->rpm_cmd, hexsil_rotors->pulse_us);
}

/**
 * @brief Encode a hexsil_rotors struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_rotors C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_rotors_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_hexsil_rotors_t* hexsil_rotors)
{
    return mavlink_msg_hexsil_rotors_pack_status(system_id, component_id, _status, msg,  hexsil_rotors->time_boot_ms, hexsil_rotors->rpm_cmd, hexsil_rotors->pulse_us);
}

/**
 * @brief Send a hexsil_rotors message
 * @param chan MAVLink channel to send the message
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param rpm_cmd [rpm] Commanded rotor speed.
 * @param pulse_us [us] ESC pulse width.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_hexsil_rotors_send(mavlink_channel_t chan, uint32_t time_boot_ms, const uint16_t *rpm_cmd, const uint16_t *pulse_us)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t_array(buf, 4, rpm_cmd, 6);
    _mav_put_uint16_t_array(buf, 16, pulse_us, 6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_ROTORS, buf, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
#else
    mavlink_hexsil_rotors_t packet;
    packet.time_boot_ms = time_boot_ms;
    mav_array_memcpy(packet.rpm_cmd, rpm_cmd, sizeof(uint16_t)*6);
    mav_array_memcpy(packet.pulse_us, pulse_us, sizeof(uint16_t)*6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_ROTORS, (const char *)&packet, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
#endif
}

/**
 * @brief Send a hexsil_rotors message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_hexsil_rotors_send_struct(mavlink_channel_t chan, const mavlink_hexsil_rotors_t* hexsil_rotors)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_hexsil_rotors_send(chan, hexsil_rotors->time_boot_ms, hexsil_rotors->rpm_cmd, hexsil_rotors->pulse_us);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_ROTORS, (const char *)hexsil_rotors, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
#endif
}

#if MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_hexsil_rotors_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t time_boot_ms, const uint16_t *rpm_cmd, const uint16_t *pulse_us)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t_array(buf, 4, rpm_cmd, 6);
    _mav_put_uint16_t_array(buf, 16, pulse_us, 6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_ROTORS, buf, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
#else
    mavlink_hexsil_rotors_t *packet = (mavlink_hexsil_rotors_t *)msgbuf;
    packet->time_boot_ms = time_boot_ms;
    mav_array_memcpy(packet->rpm_cmd, rpm_cmd, sizeof(uint16_t)*6);
    mav_array_memcpy(packet->pulse_us, pulse_us, sizeof(uint16_t)*6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_ROTORS, (const char *)packet, MAVLINK_MSG_ID_HEXSIL_ROTORS_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN, MAVLINK_MSG_ID_HEXSIL_ROTORS_CRC);
#endif
}
#endif

#endif

// MESSAGE HEXSIL_ROTORS UNPACKING


/**
 * @brief Get field time_boot_ms from hexsil_rotors message
 *
 * @return [ms] Firmware time.
 */
static inline uint32_t mavlink_msg_hexsil_rotors_get_time_boot_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field rpm_cmd from hexsil_rotors message
 *
 * @return [rpm] Commanded rotor speed.
 */
static inline uint16_t mavlink_msg_hexsil_rotors_get_rpm_cmd(const mavlink_message_t* msg, uint16_t *rpm_cmd)
{
    return _MAV_RETURN_uint16_t_array(msg, rpm_cmd, 6,  4);
}

/**
 * @brief Get field pulse_us from hexsil_rotors message
 *
 * @return [us] ESC pulse width.
 */
static inline uint16_t mavlink_msg_hexsil_rotors_get_pulse_us(const mavlink_message_t* msg, uint16_t *pulse_us)
{
    return _MAV_RETURN_uint16_t_array(msg, pulse_us, 6,  16);
}

/**
 * @brief Decode a hexsil_rotors message into a struct
 *
 * @param msg The message to decode
 * @param hexsil_rotors C-struct to decode the message contents into
 */
static inline void mavlink_msg_hexsil_rotors_decode(const mavlink_message_t* msg, mavlink_hexsil_rotors_t* hexsil_rotors)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    hexsil_rotors->time_boot_ms = mavlink_msg_hexsil_rotors_get_time_boot_ms(msg);
    mavlink_msg_hexsil_rotors_get_rpm_cmd(msg, hexsil_rotors->rpm_cmd);
    mavlink_msg_hexsil_rotors_get_pulse_us(msg, hexsil_rotors->pulse_us);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN? msg->len : MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN;
        memset(hexsil_rotors, 0, MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
    memcpy(hexsil_rotors, _MAV_PAYLOAD(msg), len);
#endif
}
