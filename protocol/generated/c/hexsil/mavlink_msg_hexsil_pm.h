#pragma once
// MESSAGE HEXSIL_PM PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_HEXSIL_PM 42905


typedef struct __mavlink_hexsil_pm_t {
 uint32_t time_boot_ms; /*< [ms] Firmware time.*/
 uint16_t load; /*< [d%] The whole tick's mean over the tick period (SYS_STATUS.load).*/
 uint16_t fast_mean; /*<  The fast loop's mean cycles.*/
 uint16_t fast_max; /*<  The fast loop's worst cycles.*/
 uint16_t fast_runs; /*<  Fast loops (ticks) in the window.*/
 uint16_t tick_mean; /*<  The whole tick's mean cycles: the fast loop, the tasks and the scheduler's bookkeeping, interrupts included.*/
 uint16_t tick_max; /*<  The whole tick's worst cycles.*/
 uint16_t late_ticks; /*<  Fast loops that started more than 100 us after their tick's time, since boot (saturates).*/
 uint16_t late_max_us; /*< [us] The latest fast loop's start after its tick's time, in the window.*/
 uint16_t task_mean[5]; /*<  Each task's mean cycles a run.*/
 uint16_t task_max[5]; /*<  Each task's worst cycles.*/
 uint16_t task_runs[5]; /*<  Each task's runs in the window.*/
 uint16_t task_overruns[5]; /*<  Each task's runs past its budget, since boot (saturates): ArduPilot's long loops.*/
 uint8_t n_tasks; /*<  Tasks in the table (the arrays' entries used). Never 0: it keeps the frame's length fixed.*/
} mavlink_hexsil_pm_t;

#define MAVLINK_MSG_ID_HEXSIL_PM_LEN 61
#define MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN 61
#define MAVLINK_MSG_ID_42905_LEN 61
#define MAVLINK_MSG_ID_42905_MIN_LEN 61

#define MAVLINK_MSG_ID_HEXSIL_PM_CRC 121
#define MAVLINK_MSG_ID_42905_CRC 121

#define MAVLINK_MSG_HEXSIL_PM_FIELD_TASK_MEAN_LEN 5
#define MAVLINK_MSG_HEXSIL_PM_FIELD_TASK_MAX_LEN 5
#define MAVLINK_MSG_HEXSIL_PM_FIELD_TASK_RUNS_LEN 5
#define MAVLINK_MSG_HEXSIL_PM_FIELD_TASK_OVERRUNS_LEN 5

#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_HEXSIL_PM { \
    42905, \
    "HEXSIL_PM", \
    14, \
    {  { "time_boot_ms", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_pm_t, time_boot_ms) }, \
         { "load", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_hexsil_pm_t, load) }, \
         { "fast_mean", NULL, MAVLINK_TYPE_UINT16_T, 0, 6, offsetof(mavlink_hexsil_pm_t, fast_mean) }, \
         { "fast_max", NULL, MAVLINK_TYPE_UINT16_T, 0, 8, offsetof(mavlink_hexsil_pm_t, fast_max) }, \
         { "fast_runs", NULL, MAVLINK_TYPE_UINT16_T, 0, 10, offsetof(mavlink_hexsil_pm_t, fast_runs) }, \
         { "tick_mean", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_hexsil_pm_t, tick_mean) }, \
         { "tick_max", NULL, MAVLINK_TYPE_UINT16_T, 0, 14, offsetof(mavlink_hexsil_pm_t, tick_max) }, \
         { "late_ticks", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_hexsil_pm_t, late_ticks) }, \
         { "late_max_us", NULL, MAVLINK_TYPE_UINT16_T, 0, 18, offsetof(mavlink_hexsil_pm_t, late_max_us) }, \
         { "task_mean", NULL, MAVLINK_TYPE_UINT16_T, 5, 20, offsetof(mavlink_hexsil_pm_t, task_mean) }, \
         { "task_max", NULL, MAVLINK_TYPE_UINT16_T, 5, 30, offsetof(mavlink_hexsil_pm_t, task_max) }, \
         { "task_runs", NULL, MAVLINK_TYPE_UINT16_T, 5, 40, offsetof(mavlink_hexsil_pm_t, task_runs) }, \
         { "task_overruns", NULL, MAVLINK_TYPE_UINT16_T, 5, 50, offsetof(mavlink_hexsil_pm_t, task_overruns) }, \
         { "n_tasks", NULL, MAVLINK_TYPE_UINT8_T, 0, 60, offsetof(mavlink_hexsil_pm_t, n_tasks) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_HEXSIL_PM { \
    "HEXSIL_PM", \
    14, \
    {  { "time_boot_ms", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_hexsil_pm_t, time_boot_ms) }, \
         { "load", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_hexsil_pm_t, load) }, \
         { "fast_mean", NULL, MAVLINK_TYPE_UINT16_T, 0, 6, offsetof(mavlink_hexsil_pm_t, fast_mean) }, \
         { "fast_max", NULL, MAVLINK_TYPE_UINT16_T, 0, 8, offsetof(mavlink_hexsil_pm_t, fast_max) }, \
         { "fast_runs", NULL, MAVLINK_TYPE_UINT16_T, 0, 10, offsetof(mavlink_hexsil_pm_t, fast_runs) }, \
         { "tick_mean", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_hexsil_pm_t, tick_mean) }, \
         { "tick_max", NULL, MAVLINK_TYPE_UINT16_T, 0, 14, offsetof(mavlink_hexsil_pm_t, tick_max) }, \
         { "late_ticks", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_hexsil_pm_t, late_ticks) }, \
         { "late_max_us", NULL, MAVLINK_TYPE_UINT16_T, 0, 18, offsetof(mavlink_hexsil_pm_t, late_max_us) }, \
         { "task_mean", NULL, MAVLINK_TYPE_UINT16_T, 5, 20, offsetof(mavlink_hexsil_pm_t, task_mean) }, \
         { "task_max", NULL, MAVLINK_TYPE_UINT16_T, 5, 30, offsetof(mavlink_hexsil_pm_t, task_max) }, \
         { "task_runs", NULL, MAVLINK_TYPE_UINT16_T, 5, 40, offsetof(mavlink_hexsil_pm_t, task_runs) }, \
         { "task_overruns", NULL, MAVLINK_TYPE_UINT16_T, 5, 50, offsetof(mavlink_hexsil_pm_t, task_overruns) }, \
         { "n_tasks", NULL, MAVLINK_TYPE_UINT8_T, 0, 60, offsetof(mavlink_hexsil_pm_t, n_tasks) }, \
         } \
}
#endif

/**
 * @brief Pack a hexsil_pm message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param load [d%] The whole tick's mean over the tick period (SYS_STATUS.load).
 * @param fast_mean  The fast loop's mean cycles.
 * @param fast_max  The fast loop's worst cycles.
 * @param fast_runs  Fast loops (ticks) in the window.
 * @param tick_mean  The whole tick's mean cycles: the fast loop, the tasks and the scheduler's bookkeeping, interrupts included.
 * @param tick_max  The whole tick's worst cycles.
 * @param late_ticks  Fast loops that started more than 100 us after their tick's time, since boot (saturates).
 * @param late_max_us [us] The latest fast loop's start after its tick's time, in the window.
 * @param task_mean  Each task's mean cycles a run.
 * @param task_max  Each task's worst cycles.
 * @param task_runs  Each task's runs in the window.
 * @param task_overruns  Each task's runs past its budget, since boot (saturates): ArduPilot's long loops.
 * @param n_tasks  Tasks in the table (the arrays' entries used). Never 0: it keeps the frame's length fixed.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_pm_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t time_boot_ms, uint16_t load, uint16_t fast_mean, uint16_t fast_max, uint16_t fast_runs, uint16_t tick_mean, uint16_t tick_max, uint16_t late_ticks, uint16_t late_max_us, const uint16_t *task_mean, const uint16_t *task_max, const uint16_t *task_runs, const uint16_t *task_overruns, uint8_t n_tasks)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_PM_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t(buf, 4, load);
    _mav_put_uint16_t(buf, 6, fast_mean);
    _mav_put_uint16_t(buf, 8, fast_max);
    _mav_put_uint16_t(buf, 10, fast_runs);
    _mav_put_uint16_t(buf, 12, tick_mean);
    _mav_put_uint16_t(buf, 14, tick_max);
    _mav_put_uint16_t(buf, 16, late_ticks);
    _mav_put_uint16_t(buf, 18, late_max_us);
    _mav_put_uint8_t(buf, 60, n_tasks);
    _mav_put_uint16_t_array(buf, 20, task_mean, 5);
    _mav_put_uint16_t_array(buf, 30, task_max, 5);
    _mav_put_uint16_t_array(buf, 40, task_runs, 5);
    _mav_put_uint16_t_array(buf, 50, task_overruns, 5);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
#else
    mavlink_hexsil_pm_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.load = load;
    packet.fast_mean = fast_mean;
    packet.fast_max = fast_max;
    packet.fast_runs = fast_runs;
    packet.tick_mean = tick_mean;
    packet.tick_max = tick_max;
    packet.late_ticks = late_ticks;
    packet.late_max_us = late_max_us;
    packet.n_tasks = n_tasks;
    mav_array_memcpy(packet.task_mean, task_mean, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_max, task_max, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_runs, task_runs, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_overruns, task_overruns, sizeof(uint16_t)*5);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_PM;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
}

/**
 * @brief Pack a hexsil_pm message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param load [d%] The whole tick's mean over the tick period (SYS_STATUS.load).
 * @param fast_mean  The fast loop's mean cycles.
 * @param fast_max  The fast loop's worst cycles.
 * @param fast_runs  Fast loops (ticks) in the window.
 * @param tick_mean  The whole tick's mean cycles: the fast loop, the tasks and the scheduler's bookkeeping, interrupts included.
 * @param tick_max  The whole tick's worst cycles.
 * @param late_ticks  Fast loops that started more than 100 us after their tick's time, since boot (saturates).
 * @param late_max_us [us] The latest fast loop's start after its tick's time, in the window.
 * @param task_mean  Each task's mean cycles a run.
 * @param task_max  Each task's worst cycles.
 * @param task_runs  Each task's runs in the window.
 * @param task_overruns  Each task's runs past its budget, since boot (saturates): ArduPilot's long loops.
 * @param n_tasks  Tasks in the table (the arrays' entries used). Never 0: it keeps the frame's length fixed.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_pm_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t time_boot_ms, uint16_t load, uint16_t fast_mean, uint16_t fast_max, uint16_t fast_runs, uint16_t tick_mean, uint16_t tick_max, uint16_t late_ticks, uint16_t late_max_us, const uint16_t *task_mean, const uint16_t *task_max, const uint16_t *task_runs, const uint16_t *task_overruns, uint8_t n_tasks)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_PM_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t(buf, 4, load);
    _mav_put_uint16_t(buf, 6, fast_mean);
    _mav_put_uint16_t(buf, 8, fast_max);
    _mav_put_uint16_t(buf, 10, fast_runs);
    _mav_put_uint16_t(buf, 12, tick_mean);
    _mav_put_uint16_t(buf, 14, tick_max);
    _mav_put_uint16_t(buf, 16, late_ticks);
    _mav_put_uint16_t(buf, 18, late_max_us);
    _mav_put_uint8_t(buf, 60, n_tasks);
    _mav_put_uint16_t_array(buf, 20, task_mean, 5);
    _mav_put_uint16_t_array(buf, 30, task_max, 5);
    _mav_put_uint16_t_array(buf, 40, task_runs, 5);
    _mav_put_uint16_t_array(buf, 50, task_overruns, 5);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
#else
    mavlink_hexsil_pm_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.load = load;
    packet.fast_mean = fast_mean;
    packet.fast_max = fast_max;
    packet.fast_runs = fast_runs;
    packet.tick_mean = tick_mean;
    packet.tick_max = tick_max;
    packet.late_ticks = late_ticks;
    packet.late_max_us = late_max_us;
    packet.n_tasks = n_tasks;
    mav_array_memcpy(packet.task_mean, task_mean, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_max, task_max, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_runs, task_runs, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_overruns, task_overruns, sizeof(uint16_t)*5);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_PM;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
#endif
}

/**
 * @brief Pack a hexsil_pm message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param time_boot_ms [ms] Firmware time.
 * @param load [d%] The whole tick's mean over the tick period (SYS_STATUS.load).
 * @param fast_mean  The fast loop's mean cycles.
 * @param fast_max  The fast loop's worst cycles.
 * @param fast_runs  Fast loops (ticks) in the window.
 * @param tick_mean  The whole tick's mean cycles: the fast loop, the tasks and the scheduler's bookkeeping, interrupts included.
 * @param tick_max  The whole tick's worst cycles.
 * @param late_ticks  Fast loops that started more than 100 us after their tick's time, since boot (saturates).
 * @param late_max_us [us] The latest fast loop's start after its tick's time, in the window.
 * @param task_mean  Each task's mean cycles a run.
 * @param task_max  Each task's worst cycles.
 * @param task_runs  Each task's runs in the window.
 * @param task_overruns  Each task's runs past its budget, since boot (saturates): ArduPilot's long loops.
 * @param n_tasks  Tasks in the table (the arrays' entries used). Never 0: it keeps the frame's length fixed.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_hexsil_pm_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t time_boot_ms,uint16_t load,uint16_t fast_mean,uint16_t fast_max,uint16_t fast_runs,uint16_t tick_mean,uint16_t tick_max,uint16_t late_ticks,uint16_t late_max_us,const uint16_t *task_mean,const uint16_t *task_max,const uint16_t *task_runs,const uint16_t *task_overruns,uint8_t n_tasks)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_PM_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t(buf, 4, load);
    _mav_put_uint16_t(buf, 6, fast_mean);
    _mav_put_uint16_t(buf, 8, fast_max);
    _mav_put_uint16_t(buf, 10, fast_runs);
    _mav_put_uint16_t(buf, 12, tick_mean);
    _mav_put_uint16_t(buf, 14, tick_max);
    _mav_put_uint16_t(buf, 16, late_ticks);
    _mav_put_uint16_t(buf, 18, late_max_us);
    _mav_put_uint8_t(buf, 60, n_tasks);
    _mav_put_uint16_t_array(buf, 20, task_mean, 5);
    _mav_put_uint16_t_array(buf, 30, task_max, 5);
    _mav_put_uint16_t_array(buf, 40, task_runs, 5);
    _mav_put_uint16_t_array(buf, 50, task_overruns, 5);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
#else
    mavlink_hexsil_pm_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.load = load;
    packet.fast_mean = fast_mean;
    packet.fast_max = fast_max;
    packet.fast_runs = fast_runs;
    packet.tick_mean = tick_mean;
    packet.tick_max = tick_max;
    packet.late_ticks = late_ticks;
    packet.late_max_us = late_max_us;
    packet.n_tasks = n_tasks;
    mav_array_memcpy(packet.task_mean, task_mean, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_max, task_max, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_runs, task_runs, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_overruns, task_overruns, sizeof(uint16_t)*5);
        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_HEXSIL_PM;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
}

/**
 * @brief Encode a hexsil_pm struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_pm C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_pm_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_hexsil_pm_t* hexsil_pm)
{
    return mavlink_msg_hexsil_pm_pack(system_id, component_id, msg, hexsil_pm->time_boot_ms, hexsil_pm->load, hexsil_pm->fast_mean, hexsil_pm->fast_max, hexsil_pm->fast_runs, hexsil_pm->tick_mean, hexsil_pm->tick_max, hexsil_pm->late_ticks, hexsil_pm->late_max_us, hexsil_pm->task_mean, hexsil_pm->task_max, hexsil_pm->task_runs, hexsil_pm->task_overruns, hexsil_pm->n_tasks);
}

/**
 * @brief Encode a hexsil_pm struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_pm C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_pm_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_hexsil_pm_t* hexsil_pm)
{
    return mavlink_msg_hexsil_pm_pack_chan(system_id, component_id, chan, msg, hexsil_pm->time_boot_ms, hexsil_pm->load, hexsil_pm->fast_mean, hexsil_pm->fast_max, hexsil_pm->fast_runs, hexsil_pm->tick_mean, hexsil_pm->tick_max, hexsil_pm->late_ticks, hexsil_pm->late_max_us, hexsil_pm->task_mean, hexsil_pm->task_max, hexsil_pm->task_runs, hexsil_pm->task_overruns, hexsil_pm->n_tasks);
}

/**
 * @brief Encode a hexsil_pm struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param hexsil_pm C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_hexsil_pm_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_hexsil_pm_t* hexsil_pm)
{
    return mavlink_msg_hexsil_pm_pack_status(system_id, component_id, _status, msg,  hexsil_pm->time_boot_ms, hexsil_pm->load, hexsil_pm->fast_mean, hexsil_pm->fast_max, hexsil_pm->fast_runs, hexsil_pm->tick_mean, hexsil_pm->tick_max, hexsil_pm->late_ticks, hexsil_pm->late_max_us, hexsil_pm->task_mean, hexsil_pm->task_max, hexsil_pm->task_runs, hexsil_pm->task_overruns, hexsil_pm->n_tasks);
}

/**
 * @brief Send a hexsil_pm message
 * @param chan MAVLink channel to send the message
 *
 * @param time_boot_ms [ms] Firmware time.
 * @param load [d%] The whole tick's mean over the tick period (SYS_STATUS.load).
 * @param fast_mean  The fast loop's mean cycles.
 * @param fast_max  The fast loop's worst cycles.
 * @param fast_runs  Fast loops (ticks) in the window.
 * @param tick_mean  The whole tick's mean cycles: the fast loop, the tasks and the scheduler's bookkeeping, interrupts included.
 * @param tick_max  The whole tick's worst cycles.
 * @param late_ticks  Fast loops that started more than 100 us after their tick's time, since boot (saturates).
 * @param late_max_us [us] The latest fast loop's start after its tick's time, in the window.
 * @param task_mean  Each task's mean cycles a run.
 * @param task_max  Each task's worst cycles.
 * @param task_runs  Each task's runs in the window.
 * @param task_overruns  Each task's runs past its budget, since boot (saturates): ArduPilot's long loops.
 * @param n_tasks  Tasks in the table (the arrays' entries used). Never 0: it keeps the frame's length fixed.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_hexsil_pm_send(mavlink_channel_t chan, uint32_t time_boot_ms, uint16_t load, uint16_t fast_mean, uint16_t fast_max, uint16_t fast_runs, uint16_t tick_mean, uint16_t tick_max, uint16_t late_ticks, uint16_t late_max_us, const uint16_t *task_mean, const uint16_t *task_max, const uint16_t *task_runs, const uint16_t *task_overruns, uint8_t n_tasks)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_HEXSIL_PM_LEN];
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t(buf, 4, load);
    _mav_put_uint16_t(buf, 6, fast_mean);
    _mav_put_uint16_t(buf, 8, fast_max);
    _mav_put_uint16_t(buf, 10, fast_runs);
    _mav_put_uint16_t(buf, 12, tick_mean);
    _mav_put_uint16_t(buf, 14, tick_max);
    _mav_put_uint16_t(buf, 16, late_ticks);
    _mav_put_uint16_t(buf, 18, late_max_us);
    _mav_put_uint8_t(buf, 60, n_tasks);
    _mav_put_uint16_t_array(buf, 20, task_mean, 5);
    _mav_put_uint16_t_array(buf, 30, task_max, 5);
    _mav_put_uint16_t_array(buf, 40, task_runs, 5);
    _mav_put_uint16_t_array(buf, 50, task_overruns, 5);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_PM, buf, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
#else
    mavlink_hexsil_pm_t packet;
    packet.time_boot_ms = time_boot_ms;
    packet.load = load;
    packet.fast_mean = fast_mean;
    packet.fast_max = fast_max;
    packet.fast_runs = fast_runs;
    packet.tick_mean = tick_mean;
    packet.tick_max = tick_max;
    packet.late_ticks = late_ticks;
    packet.late_max_us = late_max_us;
    packet.n_tasks = n_tasks;
    mav_array_memcpy(packet.task_mean, task_mean, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_max, task_max, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_runs, task_runs, sizeof(uint16_t)*5);
    mav_array_memcpy(packet.task_overruns, task_overruns, sizeof(uint16_t)*5);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_PM, (const char *)&packet, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
#endif
}

/**
 * @brief Send a hexsil_pm message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_hexsil_pm_send_struct(mavlink_channel_t chan, const mavlink_hexsil_pm_t* hexsil_pm)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_hexsil_pm_send(chan, hexsil_pm->time_boot_ms, hexsil_pm->load, hexsil_pm->fast_mean, hexsil_pm->fast_max, hexsil_pm->fast_runs, hexsil_pm->tick_mean, hexsil_pm->tick_max, hexsil_pm->late_ticks, hexsil_pm->late_max_us, hexsil_pm->task_mean, hexsil_pm->task_max, hexsil_pm->task_runs, hexsil_pm->task_overruns, hexsil_pm->n_tasks);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_PM, (const char *)hexsil_pm, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
#endif
}

#if MAVLINK_MSG_ID_HEXSIL_PM_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_hexsil_pm_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t time_boot_ms, uint16_t load, uint16_t fast_mean, uint16_t fast_max, uint16_t fast_runs, uint16_t tick_mean, uint16_t tick_max, uint16_t late_ticks, uint16_t late_max_us, const uint16_t *task_mean, const uint16_t *task_max, const uint16_t *task_runs, const uint16_t *task_overruns, uint8_t n_tasks)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, time_boot_ms);
    _mav_put_uint16_t(buf, 4, load);
    _mav_put_uint16_t(buf, 6, fast_mean);
    _mav_put_uint16_t(buf, 8, fast_max);
    _mav_put_uint16_t(buf, 10, fast_runs);
    _mav_put_uint16_t(buf, 12, tick_mean);
    _mav_put_uint16_t(buf, 14, tick_max);
    _mav_put_uint16_t(buf, 16, late_ticks);
    _mav_put_uint16_t(buf, 18, late_max_us);
    _mav_put_uint8_t(buf, 60, n_tasks);
    _mav_put_uint16_t_array(buf, 20, task_mean, 5);
    _mav_put_uint16_t_array(buf, 30, task_max, 5);
    _mav_put_uint16_t_array(buf, 40, task_runs, 5);
    _mav_put_uint16_t_array(buf, 50, task_overruns, 5);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_PM, buf, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
#else
    mavlink_hexsil_pm_t *packet = (mavlink_hexsil_pm_t *)msgbuf;
    packet->time_boot_ms = time_boot_ms;
    packet->load = load;
    packet->fast_mean = fast_mean;
    packet->fast_max = fast_max;
    packet->fast_runs = fast_runs;
    packet->tick_mean = tick_mean;
    packet->tick_max = tick_max;
    packet->late_ticks = late_ticks;
    packet->late_max_us = late_max_us;
    packet->n_tasks = n_tasks;
    mav_array_memcpy(packet->task_mean, task_mean, sizeof(uint16_t)*5);
    mav_array_memcpy(packet->task_max, task_max, sizeof(uint16_t)*5);
    mav_array_memcpy(packet->task_runs, task_runs, sizeof(uint16_t)*5);
    mav_array_memcpy(packet->task_overruns, task_overruns, sizeof(uint16_t)*5);
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_HEXSIL_PM, (const char *)packet, MAVLINK_MSG_ID_HEXSIL_PM_MIN_LEN, MAVLINK_MSG_ID_HEXSIL_PM_LEN, MAVLINK_MSG_ID_HEXSIL_PM_CRC);
#endif
}
#endif

#endif

// MESSAGE HEXSIL_PM UNPACKING


/**
 * @brief Get field time_boot_ms from hexsil_pm message
 *
 * @return [ms] Firmware time.
 */
static inline uint32_t mavlink_msg_hexsil_pm_get_time_boot_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field load from hexsil_pm message
 *
 * @return [d%] The whole tick's mean over the tick period (SYS_STATUS.load).
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_load(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  4);
}

/**
 * @brief Get field fast_mean from hexsil_pm message
 *
 * @return  The fast loop's mean cycles.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_fast_mean(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  6);
}

/**
 * @brief Get field fast_max from hexsil_pm message
 *
 * @return  The fast loop's worst cycles.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_fast_max(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  8);
}

/**
 * @brief Get field fast_runs from hexsil_pm message
 *
 * @return  Fast loops (ticks) in the window.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_fast_runs(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  10);
}

/**
 * @brief Get field tick_mean from hexsil_pm message
 *
 * @return  The whole tick's mean cycles: the fast loop, the tasks and the scheduler's bookkeeping, interrupts included.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_tick_mean(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  12);
}

/**
 * @brief Get field tick_max from hexsil_pm message
 *
 * @return  The whole tick's worst cycles.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_tick_max(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  14);
}

/**
 * @brief Get field late_ticks from hexsil_pm message
 *
 * @return  Fast loops that started more than 100 us after their tick's time, since boot (saturates).
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_late_ticks(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  16);
}

/**
 * @brief Get field late_max_us from hexsil_pm message
 *
 * @return [us] The latest fast loop's start after its tick's time, in the window.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_late_max_us(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  18);
}

/**
 * @brief Get field task_mean from hexsil_pm message
 *
 * @return  Each task's mean cycles a run.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_task_mean(const mavlink_message_t* msg, uint16_t *task_mean)
{
    return _MAV_RETURN_uint16_t_array(msg, task_mean, 5,  20);
}

/**
 * @brief Get field task_max from hexsil_pm message
 *
 * @return  Each task's worst cycles.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_task_max(const mavlink_message_t* msg, uint16_t *task_max)
{
    return _MAV_RETURN_uint16_t_array(msg, task_max, 5,  30);
}

/**
 * @brief Get field task_runs from hexsil_pm message
 *
 * @return  Each task's runs in the window.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_task_runs(const mavlink_message_t* msg, uint16_t *task_runs)
{
    return _MAV_RETURN_uint16_t_array(msg, task_runs, 5,  40);
}

/**
 * @brief Get field task_overruns from hexsil_pm message
 *
 * @return  Each task's runs past its budget, since boot (saturates): ArduPilot's long loops.
 */
static inline uint16_t mavlink_msg_hexsil_pm_get_task_overruns(const mavlink_message_t* msg, uint16_t *task_overruns)
{
    return _MAV_RETURN_uint16_t_array(msg, task_overruns, 5,  50);
}

/**
 * @brief Get field n_tasks from hexsil_pm message
 *
 * @return  Tasks in the table (the arrays' entries used). Never 0: it keeps the frame's length fixed.
 */
static inline uint8_t mavlink_msg_hexsil_pm_get_n_tasks(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  60);
}

/**
 * @brief Decode a hexsil_pm message into a struct
 *
 * @param msg The message to decode
 * @param hexsil_pm C-struct to decode the message contents into
 */
static inline void mavlink_msg_hexsil_pm_decode(const mavlink_message_t* msg, mavlink_hexsil_pm_t* hexsil_pm)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    hexsil_pm->time_boot_ms = mavlink_msg_hexsil_pm_get_time_boot_ms(msg);
    hexsil_pm->load = mavlink_msg_hexsil_pm_get_load(msg);
    hexsil_pm->fast_mean = mavlink_msg_hexsil_pm_get_fast_mean(msg);
    hexsil_pm->fast_max = mavlink_msg_hexsil_pm_get_fast_max(msg);
    hexsil_pm->fast_runs = mavlink_msg_hexsil_pm_get_fast_runs(msg);
    hexsil_pm->tick_mean = mavlink_msg_hexsil_pm_get_tick_mean(msg);
    hexsil_pm->tick_max = mavlink_msg_hexsil_pm_get_tick_max(msg);
    hexsil_pm->late_ticks = mavlink_msg_hexsil_pm_get_late_ticks(msg);
    hexsil_pm->late_max_us = mavlink_msg_hexsil_pm_get_late_max_us(msg);
    mavlink_msg_hexsil_pm_get_task_mean(msg, hexsil_pm->task_mean);
    mavlink_msg_hexsil_pm_get_task_max(msg, hexsil_pm->task_max);
    mavlink_msg_hexsil_pm_get_task_runs(msg, hexsil_pm->task_runs);
    mavlink_msg_hexsil_pm_get_task_overruns(msg, hexsil_pm->task_overruns);
    hexsil_pm->n_tasks = mavlink_msg_hexsil_pm_get_n_tasks(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_HEXSIL_PM_LEN? msg->len : MAVLINK_MSG_ID_HEXSIL_PM_LEN;
        memset(hexsil_pm, 0, MAVLINK_MSG_ID_HEXSIL_PM_LEN);
    memcpy(hexsil_pm, _MAV_PAYLOAD(msg), len);
#endif
}
