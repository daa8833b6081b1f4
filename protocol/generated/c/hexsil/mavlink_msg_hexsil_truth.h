#pragma once
// MESSAGE HEXSIL_TRUTH PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_HEXSIL_TRUTH 42902

MAVPACKED(
typedef struct __mavlink_hexsil_truth_t {
 uint64_t time_usec; /*< [us] Simulated time.*/
 float q[4]; /*<  Attitude quaternion w, x, y, z (body FRD to world NED).*/
 float x; /*< [m] Position north.*/
 float y; /*< [m] Position east.*/
 float z; /*< [m] Position down.*/
 float vx; /*< [m/s] Velocity north.*/
 float vy; /*< [m/s] Velocity east.*/
 float vz; /*< [m/s] Velocity down.*/
 float rollspeed; /*< [rad/s] Body rate p.*/
 float pitchspeed; /*< [rad/s] Body rate q.*/
 float yawspeed; /*< [rad/s] Body rate r.*/
 uint16_t rpm[6]; /*< [rpm] True rotor speeds m1..m6.*/
 uint8_t on_ground; /*<  1 while resting on the ground.*/
 int32_t lat; /*< [degE7] Latitude of the position (x, y from home: the SIL's --home; sil/plant/gps.py geodetic).*/
 int32_t lon; /*< [degE7] Longitude.*/
 int32_t alt; /*< [mm] Altitude above mean sea level.*/
}) mavlink_hexsil_truth_t;

#define MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN 85
#define MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN 73
#define MAVLINK_MSG_ID_42902_LEN 85
#define MAVLINK_MSG_ID_42902_MIN_LEN 73

#define MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC 250
#define MAVLINK_MSG_ID_42902_CRC 250

#define MAVLINK_MSG_HEXSIL_TRUTH_FIELD_Q_LEN 4
#define MAVLINK_MSG_HEXSIL_TRUTH_FIELD_RPM_LEN 6

#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_HEXSIL_TRUTH { \
    42902, \
    "HEXSIL_TRUTH", \
    16, \
    {  { "time_usec", NULL, MAVLINK_TYPE_UINT64_T, 0, 0, offsetof(mavlink_hexsil_truth_t, time_usec) }, \
         { "q", NULL, MAVLINK_TYPE_FLOAT, 4, 8, offsetof(mavlink_hexsil_truth_t, q) }, \
         { "x", NULL, MAVLINK_TYPE_FLOAT, 0, 24, offsetof(mavlink_hexsil_truth_t, x) }, \
         { "y", NULL, MAVLINK_TYPE_FLOAT, 0, 28, offsetof(mavlink_hexsil_truth_t, y) }, \
         { "z", NULL, MAVLINK_TYPE_FLOAT, 0, 32, offsetof(mavlink_hexsil_truth_t, z) }, \
         { "vx", NULL, MAVLINK_TYPE_FLOAT, 0, 36, offsetof(mavlink_hexsil_truth_t, vx) }, \
         { "vy", NULL, MAVLINK_TYPE_FLOAT, 0, 40, offsetof(mavlink_hexsil_truth_t, vy) }, \
         { "vz", NULL, MAVLINK_TYPE_FLOAT, 0, 44, offsetof(mavlink_hexsil_truth_t, vz) }, \
         { "rollspeed", NULL, MAVLINK_TYPE_FLOAT, 0, 48, offsetof(mavlink_hexsil_truth_t, rollspeed) }, \
         { "pitchspeed", NULL, MAVLINK_TYPE_FLOAT, 0, 52, offsetof(mavlink_hexsil_truth_t, pitchspeed) }, \
         { "yawspeed", NULL, MAVLINK_TYPE_FLOAT, 0, 56, offsetof(mavlink_hexsil_truth_t, yawspeed) }, \
         { "rpm", NULL, MAVLINK_TYPE_UINT16_T, 6, 60, offsetof(mavlink_hexsil_truth_t, rpm) }, \
         { "on_ground", NULL, MAVLINK_TYPE_UINT8_T, 0, 72, offsetof(mavlink_hexsil_truth_t, on_ground) }, \
         { "lat", NULL, MAVLINK_TYPE_INT32_T, 0, 73, offsetof(mavlink_hexsil_truth_t, lat) }, \
         { "lon", NULL, MAVLINK_TYPE_INT32_T, 0, 77, offsetof(mavlink_hexsil_truth_t, lon) }, \
         { "alt", NULL, MAVLINK_TYPE_INT32_T, 0, 81, offsetof(mavlink_hexsil_truth_t, alt) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_HEXSIL_TRUTH { \
    "HEXSIL_TRUTH", \
    16, \
    {  { "time_usec", NULL, MAVLINK_TYPE_UINT64_T, 0, 0, offsetof(mavlink_hexsil_truth_t, time_usec) }, \
         { "q", NULL, MAVLINK_TYPE_FLOAT, 4, 8, offsetof(mavlink_hexsil_truth_t, q) }, \
         { "x", NULL, MAVLINK_TYPE_FLOAT, 0, 24, offsetof(mavlink_hexsil_truth_t, x) }, \
         { "y", NULL, MAVLINK_TYPE_FLOAT, 0, 28, offsetof(mavlink_hexsil_truth_t, y) }, \
         { "z", NULL, MAVLINK_TYPE_FLOAT, 0, 32, offsetof(mavlink_hexsil_truth_t, z) }, \
         { "vx", NULL, MAVLINK_TYPE_FLOAT, 0, 36, offsetof(mavlink_hexsil_truth_t, vx) }, \
         { "vy", NULL, MAVLINK_TYPE_FLOAT, 0, 40, offsetof(mavlink_hexsil_truth_t, vy) }, \
         { "vz", NULL, MAVLINK_TYPE_FLOAT, 0, 44, offsetof(mavlink_hexsil_truth_t, vz) }, \
         { "rollspeed", NULL, MAVLINK_TYPE_FLOAT, 0, 48, offsetof(mavlink_hexsil_truth_t, rollspeed) }, \
         { "pitchspeed", NULL, MAVLINK_TYPE_FLOAT, 0, 52, offsetof(mavlink_hexsil_truth_t, pitchspeed) }, \
         { "yawspeed", NULL, MAVLINK_TYPE_FLOAT, 0, 56, offsetof(mavlink_hexsil_truth_t, yawspeed) }, \
         { "rpm", NULL, MAVLINK_TYPE_UINT16_T, 6, 60, offsetof(mavlink_hexsil_truth_t, rpm) }, \
         { "on_ground", NULL, MAVLINK_TYPE_UINT8_T, 0, 72, offsetof(mavlink_hexsil_truth_t, on_ground) }, \
         { "lat", NULL, MAVLINK_TYPE_INT32_T, 0, 73, offsetof(mavlink_hexsil_truth_t, lat) }, \
         { "lon", NULL, MAVLINK_TYPE_INT32_T, 0, 77, offsetof(mavlink_hexsil_truth_t, lon) }, \
         { "alt", NULL, MAVLINK_TYPE_INT32_T, 0, 81, offsetof(mavlink_hexsil_truth_t, alt) }, \
         } \
}
#endif

/**
 * @brief Pack a hexsil_truth message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_usec [us] Simulated time.
 * @param q  Attitude quaternion w, x, y, z (body FRD to world NED).
 * @param x [m] Position north.
 * @param y [m] Position east.
 * @param z [m] Position down.
 * @param vx [m/s] Velocity north.
 * @param vy [m/s] Velocity east.
 * @param vz [m/s] Velocity down.
 * @param rollspeed [rad/s] Body rate p.
 * @param pitchspeed [rad/s] Body rate q.
 * @param yawspeed [rad/s] Body rate r.
 * @param rpm [rpm] True rotor speeds m1..m6.
 * @param on_ground  1 while resting on the ground.
 * @param lat [degE7] Latitude of the position (x, y from home: the SIL's --home; sil/plant/gps.py geodetic).
 * @param lon [degE7] Longitude.
 * @param alt [mm] Altitude above mean sea level.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_truth_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint64_t time_usec, const float *q, float x, float y, float z, float vx, float vy, float vz, float rollspeed, float pitchspeed, float yawspeed, const uint16_t *rpm, uint8_t on_ground, int32_t lat, int32_t lon, int32_t alt)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_float(buf, 24, x);
    _mav_put_float(buf, 28, y);
    _mav_put_float(buf, 32, z);
    _mav_put_float(buf, 36, vx);
    _mav_put_float(buf, 40, vy);
    _mav_put_float(buf, 44, vz);
    _mav_put_float(buf, 48, rollspeed);
    _mav_put_float(buf, 52, pitchspeed);
    _mav_put_float(buf, 56, yawspeed);
    _mav_put_uint8_t(buf, 72, on_ground);
    _mav_put_int32_t(buf, 73, lat);
    _mav_put_int32_t(buf, 77, lon);
    _mav_put_int32_t(buf, 81, alt);
    _mav_put_float_array(buf, 8, q, 4);
    _mav_put_uint16_t_array(buf, 60, rpm, 6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
#else
    mavlink_hexsil_truth_t packet;
    packet.time_usec = time_usec;
    packet.x = x;
    packet.y = y;
    packet.z = z;
    packet.vx = vx;
    packet.vy = vy;
    packet.vz = vz;
    packet.rollspeed = rollspeed;
    packet.pitchspeed = pitchspeed;
    packet.yawspeed = yawspeed;
    packet.on_ground = on_ground;
    packet.lat = lat;
    packet.lon = lon;
    packet.alt = alt;
    mav_array_memcpy(packet.q, q, sizeof(float)*4);
    mav_array_memcpy(packet.rpm, rpm, sizeof(uint16_t)*6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_TRUTH;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
}

/**
 * @brief Pack a hexsil_truth message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_usec [us] Simulated time.
 * @param q  Attitude quaternion w, x, y, z (body FRD to world NED).
 * @param x [m] Position north.
 * @param y [m] Position east.
 * @param z [m] Position down.
 * @param vx [m/s] Velocity north.
 * @param vy [m/s] Velocity east.
 * @param vz [m/s] Velocity down.
 * @param rollspeed [rad/s] Body rate p.
 * @param pitchspeed [rad/s] Body rate q.
 * @param yawspeed [rad/s] Body rate r.
 * @param rpm [rpm] True rotor speeds m1..m6.
 * @param on_ground  1 while resting on the ground.
 * @param lat [degE7] Latitude of the position (x, y from home: the SIL's --home; sil/plant/gps.py geodetic).
 * @param lon [degE7] Longitude.
 * @param alt [mm] Altitude above mean sea level.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_truth_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint64_t time_usec, const float *q, float x, float y, float z, float vx, float vy, float vz, float rollspeed, float pitchspeed, float yawspeed, const uint16_t *rpm, uint8_t on_ground, int32_t lat, int32_t lon, int32_t alt)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_float(buf, 24, x);
    _mav_put_float(buf, 28, y);
    _mav_put_float(buf, 32, z);
    _mav_put_float(buf, 36, vx);
    _mav_put_float(buf, 40, vy);
    _mav_put_float(buf, 44, vz);
    _mav_put_float(buf, 48, rollspeed);
    _mav_put_float(buf, 52, pitchspeed);
    _mav_put_float(buf, 56, yawspeed);
    _mav_put_uint8_t(buf, 72, on_ground);
    _mav_put_int32_t(buf, 73, lat);
    _mav_put_int32_t(buf, 77, lon);
    _mav_put_int32_t(buf, 81, alt);
    _mav_put_float_array(buf, 8, q, 4);
    _mav_put_uint16_t_array(buf, 60, rpm, 6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
#else
    mavlink_hexsil_truth_t packet;
    packet.time_usec = time_usec;
    packet.x = x;
    packet.y = y;
    packet.z = z;
    packet.vx = vx;
    packet.vy = vy;
    packet.vz = vz;
    packet.rollspeed = rollspeed;
    packet.pitchspeed = pitchspeed;
    packet.yawspeed = yawspeed;
    packet.on_ground = on_ground;
    packet.lat = lat;
    packet.lon = lon;
    packet.alt = alt;
    mav_array_memcpy(packet.q, q, sizeof(float)*4);
    mav_array_memcpy(packet.rpm, rpm, sizeof(uint16_t)*6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_TRUTH;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
#endif
}

/**
 * @brief Pack a hexsil_truth message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param time_usec [us] Simulated time.
 * @param q  Attitude quaternion w, x, y, z (body FRD to world NED).
 * @param x [m] Position north.
 * @param y [m] Position east.
 * @param z [m] Position down.
 * @param vx [m/s] Velocity north.
 * @param vy [m/s] Velocity east.
 * @param vz [m/s] Velocity down.
 * @param rollspeed [rad/s] Body rate p.
 * @param pitchspeed [rad/s] Body rate q.
 * @param yawspeed [rad/s] Body rate r.
 * @param rpm [rpm] True rotor speeds m1..m6.
 * @param on_ground  1 while resting on the ground.
 * @param lat [degE7] Latitude of the position (x, y from home: the SIL's --home; sil/plant/gps.py geodetic).
 * @param lon [degE7] Longitude.
 * @param alt [mm] Altitude above mean sea level.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_truth_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint64_t time_usec,const float *q,float x,float y,float z,float vx,float vy,float vz,float rollspeed,float pitchspeed,float yawspeed,const uint16_t *rpm,uint8_t on_ground,int32_t lat,int32_t lon,int32_t alt)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_float(buf, 24, x);
    _mav_put_float(buf, 28, y);
    _mav_put_float(buf, 32, z);
    _mav_put_float(buf, 36, vx);
    _mav_put_float(buf, 40, vy);
    _mav_put_float(buf, 44, vz);
    _mav_put_float(buf, 48, rollspeed);
    _mav_put_float(buf, 52, pitchspeed);
    _mav_put_float(buf, 56, yawspeed);
    _mav_put_uint8_t(buf, 72, on_ground);
    _mav_put_int32_t(buf, 73, lat);
    _mav_put_int32_t(buf, 77, lon);
    _mav_put_int32_t(buf, 81, alt);
    _mav_put_float_array(buf, 8, q, 4);
    _mav_put_uint16_t_array(buf, 60, rpm, 6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
#else
    mavlink_hexsil_truth_t packet;
    packet.time_usec = time_usec;
    packet.x = x;
    packet.y = y;
    packet.z = z;
    packet.vx = vx;
    packet.vy = vy;
    packet.vz = vz;
    packet.rollspeed = rollspeed;
    packet.pitchspeed = pitchspeed;
    packet.yawspeed = yawspeed;
    packet.on_ground = on_ground;
    packet.lat = lat;
    packet.lon = lon;
    packet.alt = alt;
    mav_array_memcpy(packet.q, q, sizeof(float)*4);
    mav_array_memcpy(packet.rpm, rpm, sizeof(uint16_t)*6);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_TRUTH;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
}

/**
 * @brief Encode a hexsil_truth struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_truth C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_truth_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_hexsil_truth_t* hexsil_truth)
{
    return mavlink_msg_hexsil_truth_pack(system_id, component_id, msg, hexsil_truth->time_usec, hexsil_truth->q, hexsil_truth->x, hexsil_truth->y, hexsil_truth->z, hexsil_truth->vx, hexsil_truth->vy, hexsil_truth->vz, hexsil_truth->rollspeed, hexsil_truth->pitchspeed, hexsil_truth->yawspeed, hexsil_truth->rpm, hexsil_truth->on_ground, hexsil_truth->lat, hexsil_truth->lon, hexsil_truth->alt);
}

/**
 * @brief Encode a hexsil_truth struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_truth C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_truth_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_hexsil_truth_t* hexsil_truth)
{
    return mavlink_msg_hexsil_truth_pack_chan(system_id, component_id, chan, msg, hexsil_truth->time_usec, hexsil_truth->q, hexsil_truth->x, hexsil_truth->y, hexsil_truth->z, hexsil_truth->vx, hexsil_truth->vy, hexsil_truth->vz, hexsil_truth->rollspeed, hexsil_truth->pitchspeed, hexsil_truth->yawspeed, hexsil_truth->rpm, hexsil_truth->on_ground, hexsil_truth->lat, hexsil_truth->lon, hexsil_truth->alt);
}

/**
 * @brief Encode a hexsil_truth struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_truth C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_truth_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_hexsil_truth_t* hexsil_truth)
{
    return mavlink_msg_hexsil_truth_pack_status(system_id, component_id, _status, msg,  hexsil_truth->time_usec, hexsil_truth->q, hexsil_truth->x, hexsil_truth->y, hexsil_truth->z, hexsil_truth->vx, hexsil_truth->vy, hexsil_truth->vz, hexsil_truth->rollspeed, hexsil_truth->pitchspeed, hexsil_truth->yawspeed, hexsil_truth->rpm, hexsil_truth->on_ground, hexsil_truth->lat, hexsil_truth->lon, hexsil_truth->alt);
}

/**
 * @brief Send a hexsil_truth message
 * @param chan MAVLink channel to send the message
 *
 * @param time_usec [us] Simulated time.
 * @param q  Attitude quaternion w, x, y, z (body FRD to world NED).
 * @param x [m] Position north.
 * @param y [m] Position east.
 * @param z [m] Position down.
 * @param vx [m/s] Velocity north.
 * @param vy [m/s] Velocity east.
 * @param vz [m/s] Velocity down.
 * @param rollspeed [rad/s] Body rate p.
 * @param pitchspeed [rad/s] Body rate q.
 * @param yawspeed [rad/s] Body rate r.
 * @param rpm [rpm] True rotor speeds m1..m6.
 * @param on_ground  1 while resting on the ground.
 * @param lat [degE7] Latitude of the position (x, y from home: the SIL's --home; sil/plant/gps.py geodetic).
 * @param lon [degE7] Longitude.
 * @param alt [mm] Altitude above mean sea level.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_hexsil_truth_send(mavlink_channel_t chan, uint64_t time_usec, const float *q, float x, float y, float z, float vx, float vy, float vz, float rollspeed, float pitchspeed, float yawspeed, const uint16_t *rpm, uint8_t on_ground, int32_t lat, int32_t lon, int32_t alt)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_float(buf, 24, x);
    _mav_put_float(buf, 28, y);
    _mav_put_float(buf, 32, z);
    _mav_put_float(buf, 36, vx);
    _mav_put_float(buf, 40, vy);
    _mav_put_float(buf, 44, vz);
    _mav_put_float(buf, 48, rollspeed);
    _mav_put_float(buf, 52, pitchspeed);
    _mav_put_float(buf, 56, yawspeed);
    _mav_put_uint8_t(buf, 72, on_ground);
    _mav_put_int32_t(buf, 73, lat);
    _mav_put_int32_t(buf, 77, lon);
    _mav_put_int32_t(buf, 81, alt);
    _mav_put_float_array(buf, 8, q, 4);
    _mav_put_uint16_t_array(buf, 60, rpm, 6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_TRUTH, buf, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
#else
    mavlink_hexsil_truth_t packet;
    packet.time_usec = time_usec;
    packet.x = x;
    packet.y = y;
    packet.z = z;
    packet.vx = vx;
    packet.vy = vy;
    packet.vz = vz;
    packet.rollspeed = rollspeed;
    packet.pitchspeed = pitchspeed;
    packet.yawspeed = yawspeed;
    packet.on_ground = on_ground;
    packet.lat = lat;
    packet.lon = lon;
    packet.alt = alt;
    mav_array_memcpy(packet.q, q, sizeof(float)*4);
    mav_array_memcpy(packet.rpm, rpm, sizeof(uint16_t)*6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_TRUTH, (const char *)&packet, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
#endif
}

/**
 * @brief Send a hexsil_truth message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_hexsil_truth_send_struct(mavlink_channel_t chan, const mavlink_hexsil_truth_t* hexsil_truth)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_hexsil_truth_send(chan, hexsil_truth->time_usec, hexsil_truth->q, hexsil_truth->x, hexsil_truth->y, hexsil_truth->z, hexsil_truth->vx, hexsil_truth->vy, hexsil_truth->vz, hexsil_truth->rollspeed, hexsil_truth->pitchspeed, hexsil_truth->yawspeed, hexsil_truth->rpm, hexsil_truth->on_ground, hexsil_truth->lat, hexsil_truth->lon, hexsil_truth->alt);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_TRUTH, (const char *)hexsil_truth, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
#endif
}

#if MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_hexsil_truth_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint64_t time_usec, const float *q, float x, float y, float z, float vx, float vy, float vz, float rollspeed, float pitchspeed, float yawspeed, const uint16_t *rpm, uint8_t on_ground, int32_t lat, int32_t lon, int32_t alt)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_float(buf, 24, x);
    _mav_put_float(buf, 28, y);
    _mav_put_float(buf, 32, z);
    _mav_put_float(buf, 36, vx);
    _mav_put_float(buf, 40, vy);
    _mav_put_float(buf, 44, vz);
    _mav_put_float(buf, 48, rollspeed);
    _mav_put_float(buf, 52, pitchspeed);
    _mav_put_float(buf, 56, yawspeed);
    _mav_put_uint8_t(buf, 72, on_ground);
    _mav_put_int32_t(buf, 73, lat);
    _mav_put_int32_t(buf, 77, lon);
    _mav_put_int32_t(buf, 81, alt);
    _mav_put_float_array(buf, 8, q, 4);
    _mav_put_uint16_t_array(buf, 60, rpm, 6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_TRUTH, buf, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
#else
    mavlink_hexsil_truth_t *packet = (mavlink_hexsil_truth_t *)msgbuf;
    packet->time_usec = time_usec;
    packet->x = x;
    packet->y = y;
    packet->z = z;
    packet->vx = vx;
    packet->vy = vy;
    packet->vz = vz;
    packet->rollspeed = rollspeed;
    packet->pitchspeed = pitchspeed;
    packet->yawspeed = yawspeed;
    packet->on_ground = on_ground;
    packet->lat = lat;
    packet->lon = lon;
    packet->alt = alt;
    mav_array_memcpy(packet->q, q, sizeof(float)*4);
    mav_array_memcpy(packet->rpm, rpm, sizeof(uint16_t)*6);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_TRUTH, (const char *)packet, MAVLINK_MSG_ID_HEXSIL_TRUTH_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN, MAVLINK_MSG_ID_HEXSIL_TRUTH_CRC);
#endif
}
#endif

#endif

// MESSAGE HEXSIL_TRUTH UNPACKING


/**
 * @brief Get field time_usec from hexsil_truth message
 *
 * @return [us] Simulated time.
 */
static inline uint64_t mavlink_msg_hexsil_truth_get_time_usec(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint64_t(msg,  0);
}

/**
 * @brief Get field q from hexsil_truth message
 *
 * @return  Attitude quaternion w, x, y, z (body FRD to world NED).
 */
static inline uint16_t mavlink_msg_hexsil_truth_get_q(const mavlink_message_t* msg, float *q)
{
    return _MAV_RETURN_float_array(msg, q, 4,  8);
}

/**
 * @brief Get field x from hexsil_truth message
 *
 * @return [m] Position north.
 */
static inline float mavlink_msg_hexsil_truth_get_x(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  24);
}

/**
 * @brief Get field y from hexsil_truth message
 *
 * @return [m] Position east.
 */
static inline float mavlink_msg_hexsil_truth_get_y(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  28);
}

/**
 * @brief Get field z from hexsil_truth message
 *
 * @return [m] Position down.
 */
static inline float mavlink_msg_hexsil_truth_get_z(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  32);
}

/**
 * @brief Get field vx from hexsil_truth message
 *
 * @return [m/s] Velocity north.
 */
static inline float mavlink_msg_hexsil_truth_get_vx(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  36);
}

/**
 * @brief Get field vy from hexsil_truth message
 *
 * @return [m/s] Velocity east.
 */
static inline float mavlink_msg_hexsil_truth_get_vy(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  40);
}

/**
 * @brief Get field vz from hexsil_truth message
 *
 * @return [m/s] Velocity down.
 */
static inline float mavlink_msg_hexsil_truth_get_vz(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  44);
}

/**
 * @brief Get field rollspeed from hexsil_truth message
 *
 * @return [rad/s] Body rate p.
 */
static inline float mavlink_msg_hexsil_truth_get_rollspeed(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  48);
}

/**
 * @brief Get field pitchspeed from hexsil_truth message
 *
 * @return [rad/s] Body rate q.
 */
static inline float mavlink_msg_hexsil_truth_get_pitchspeed(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  52);
}

/**
 * @brief Get field yawspeed from hexsil_truth message
 *
 * @return [rad/s] Body rate r.
 */
static inline float mavlink_msg_hexsil_truth_get_yawspeed(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  56);
}

/**
 * @brief Get field rpm from hexsil_truth message
 *
 * @return [rpm] True rotor speeds m1..m6.
 */
static inline uint16_t mavlink_msg_hexsil_truth_get_rpm(const mavlink_message_t* msg, uint16_t *rpm)
{
    return _MAV_RETURN_uint16_t_array(msg, rpm, 6,  60);
}

/**
 * @brief Get field on_ground from hexsil_truth message
 *
 * @return  1 while resting on the ground.
 */
static inline uint8_t mavlink_msg_hexsil_truth_get_on_ground(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  72);
}

/**
 * @brief Get field lat from hexsil_truth message
 *
 * @return [degE7] Latitude of the position (x, y from home: the SIL's --home; sil/plant/gps.py geodetic).
 */
static inline int32_t mavlink_msg_hexsil_truth_get_lat(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int32_t(msg,  73);
}

/**
 * @brief Get field lon from hexsil_truth message
 *
 * @return [degE7] Longitude.
 */
static inline int32_t mavlink_msg_hexsil_truth_get_lon(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int32_t(msg,  77);
}

/**
 * @brief Get field alt from hexsil_truth message
 *
 * @return [mm] Altitude above mean sea level.
 */
static inline int32_t mavlink_msg_hexsil_truth_get_alt(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int32_t(msg,  81);
}

/**
 * @brief Decode a hexsil_truth message into a struct
 *
 * @param msg The message to decode
 * @param hexsil_truth C-struct to decode the message contents into
 */
static inline void mavlink_msg_hexsil_truth_decode(const mavlink_message_t* msg, mavlink_hexsil_truth_t* hexsil_truth)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    hexsil_truth->time_usec = mavlink_msg_hexsil_truth_get_time_usec(msg);
    mavlink_msg_hexsil_truth_get_q(msg, hexsil_truth->q);
    hexsil_truth->x = mavlink_msg_hexsil_truth_get_x(msg);
    hexsil_truth->y = mavlink_msg_hexsil_truth_get_y(msg);
    hexsil_truth->z = mavlink_msg_hexsil_truth_get_z(msg);
    hexsil_truth->vx = mavlink_msg_hexsil_truth_get_vx(msg);
    hexsil_truth->vy = mavlink_msg_hexsil_truth_get_vy(msg);
    hexsil_truth->vz = mavlink_msg_hexsil_truth_get_vz(msg);
    hexsil_truth->rollspeed = mavlink_msg_hexsil_truth_get_rollspeed(msg);
    hexsil_truth->pitchspeed = mavlink_msg_hexsil_truth_get_pitchspeed(msg);
    hexsil_truth->yawspeed = mavlink_msg_hexsil_truth_get_yawspeed(msg);
    mavlink_msg_hexsil_truth_get_rpm(msg, hexsil_truth->rpm);
    hexsil_truth->on_ground = mavlink_msg_hexsil_truth_get_on_ground(msg);
    hexsil_truth->lat = mavlink_msg_hexsil_truth_get_lat(msg);
    hexsil_truth->lon = mavlink_msg_hexsil_truth_get_lon(msg);
    hexsil_truth->alt = mavlink_msg_hexsil_truth_get_alt(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN? msg->len : MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN;
        memset(hexsil_truth, 0, MAVLINK_MSG_ID_HEXSIL_TRUTH_LEN);
    memcpy(hexsil_truth, _MAV_PAYLOAD(msg), len);
#endif
}
