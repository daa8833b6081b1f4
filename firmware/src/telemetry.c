#include "telemetry.h"

#include <string.h>
#include "fixmath.h"
#include "hal/hal.h"
#include "mavlink_cfg.h"
#include "arming.h"
#include "params.h"
#include "scheduler.h"
#include "sensors.h"
#include "gps.h"
#include "statustext.h"
#include "vertical.h"

/* The gyro board adds its own at the end: the paper's board keeps its table, and its bytes */
enum {
    T_HEARTBEAT, T_ATTITUDE, T_ROTORS, T_STATE, T_VFR_HUD, T_SYS_STATUS, T_RAW_IMU, T_SERVO, T_PM,
#if FW_BOARD_HAS_SPI
    T_SCALED_IMU2, T_SCALED_PRESSURE,
#endif
#if FW_BOARD_HAS_NEO6M
    T_GPS_RAW_INT, T_GLOBAL_POSITION_INT, T_HOME_POSITION,
#endif
    T_COUNT
};
/* HEXSIL_STATE's last fields are the board and a lost motor's (extensions): the paper board's
 * zeros there (4 B) are truncated on the wire, so its frame is as long as it was before them, and
 * the rates it fits stay */
#define STATE_WIRE_LEN (MAVLINK_MSG_ID_HEXSIL_STATE_LEN - (FW_BOARD_ID == 0 ? 4 : 0))

#if FW_BOARD_HAS_MPU6000
#define MOTOR_LOST(fc) ((fc)->ml_lost)
#define MOTOR_LOSS_MS(fc) ((fc)->ml_lost ? (fc)->ml_ms : 0U)
#else
#define MOTOR_LOST(fc) 0U
#define MOTOR_LOSS_MS(fc) 0U
#endif

#define TICKS_PER_S (1000000UL / FW_CONTROL_DT_US)
_Static_assert(FW_CONTROL_DT_US % 500 == 0, "a tick is a whole number of half milliseconds");
/* The most the budget lets out at once: less than the UART's 255-byte TX ring, and the budget
 * is below the line rate, so the ring never refuses what the budget allows. The ring's exact
 * room at a tick differs between the AVR (its control step ends ~1.5 ms into the tick) and the
 * host; this keeps the messages sent the same on both. */
#define TX_BURST_MAX 240U

/* full-rate periods in control ticks, and the worst-case frame length in bytes */
static const uint16_t base_period[T_COUNT] = {
    TICKS_PER_S, TICKS_PER_S / 10, TICKS_PER_S / 10, TICKS_PER_S / 5, TICKS_PER_S / 2, TICKS_PER_S, TICKS_PER_S / 5,
    TICKS_PER_S / 5, TICKS_PER_S,
#if FW_BOARD_HAS_SPI
    /* the ADXL335 at 2 Hz (the second IMU, for a look), the baro at 5 Hz (a height to watch):
     * 72 + 140 B/s more, ~2,030 of the 3,456 B/s that 60% of 57600 baud gives; cut at 9600 */
    TICKS_PER_S / 2, TICKS_PER_S / 5,
#endif
#if FW_BOARD_HAS_NEO6M
    /* the GPS at 2 Hz (ArduPilot's default for its stream): 128 B/s at most; the position as much
     * (40 B/s); the home every 5 s once it is set (and on request) */
    TICKS_PER_S / 2, TICKS_PER_S / 2, TICKS_PER_S * 5,
#endif
};
/* their message ids, for MAV_CMD_SET_MESSAGE_INTERVAL and MAV_CMD_REQUEST_MESSAGE */
static const uint16_t msg_id[T_COUNT] = {MAVLINK_MSG_ID_HEARTBEAT, MAVLINK_MSG_ID_ATTITUDE, MAVLINK_MSG_ID_HEXSIL_ROTORS,
    MAVLINK_MSG_ID_HEXSIL_STATE, MAVLINK_MSG_ID_VFR_HUD, MAVLINK_MSG_ID_SYS_STATUS, MAVLINK_MSG_ID_RAW_IMU,
    MAVLINK_MSG_ID_SERVO_OUTPUT_RAW, MAVLINK_MSG_ID_HEXSIL_PM,
#if FW_BOARD_HAS_SPI
    MAVLINK_MSG_ID_SCALED_IMU2, MAVLINK_MSG_ID_SCALED_PRESSURE,
#endif
#if FW_BOARD_HAS_NEO6M
    MAVLINK_MSG_ID_GPS_RAW_INT, MAVLINK_MSG_ID_GLOBAL_POSITION_INT, MAVLINK_MSG_ID_HOME_POSITION,
#endif
};
/* a message longer than the burst could never be sent, and would block those after it */
#define FITS(len) _Static_assert((len) + MAVLINK_NUM_NON_PAYLOAD_BYTES < TX_BURST_MAX, "a telemetry frame exceeds TX_BURST_MAX")
FITS(MAVLINK_MSG_ID_HEARTBEAT_LEN);
FITS(MAVLINK_MSG_ID_ATTITUDE_LEN);
FITS(MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN);
FITS(MAVLINK_MSG_ID_HEXSIL_STATE_LEN);
FITS(MAVLINK_MSG_ID_SYS_STATUS_LEN);
FITS(MAVLINK_MSG_ID_RAW_IMU_LEN);
FITS(MAVLINK_MSG_ID_SERVO_OUTPUT_RAW_LEN);
FITS(MAVLINK_MSG_ID_COMMAND_ACK_LEN);
FITS(MAVLINK_MSG_ID_VFR_HUD_LEN);
FITS(MAVLINK_MSG_ID_STATUSTEXT_LEN);
FITS(MAVLINK_MSG_ID_PARAM_VALUE_LEN);
FITS(MAVLINK_MSG_ID_AUTOPILOT_VERSION_LEN);
FITS(MAVLINK_MSG_ID_HEXSIL_PM_LEN);
FITS(MAVLINK_MSG_ID_SCALED_IMU2_LEN);
FITS(MAVLINK_MSG_ID_SCALED_PRESSURE_LEN);
FITS(MAVLINK_MSG_ID_GPS_RAW_INT_LEN);
FITS(MAVLINK_MSG_ID_GLOBAL_POSITION_INT_LEN);
FITS(MAVLINK_MSG_ID_HOME_POSITION_LEN);
_Static_assert(MAVLINK_MSG_ID_HEXSIL_PM_LEN <= MAVLINK_MAX_PAYLOAD_LEN, "HEXSIL_PM fits the firmware's payload buffer");
_Static_assert(sizeof(((mavlink_hexsil_pm_t *)0)->task_mean) / sizeof(uint16_t) == SCHED_MAX_TASKS, "HEXSIL_PM has a slot a task");
#undef FITS
_Static_assert((int)CRASH_NONE == (int)HEXSIL_CRASH_NONE && (int)CRASH_IMPACT == (int)HEXSIL_CRASH_IMPACT &&
                   (int)CRASH_TIPPED == (int)HEXSIL_CRASH_TIPPED,
               "fc.h's crash causes are the dialect's HEXSIL_CRASH");

static const uint8_t frame_len[T_COUNT] = {
    MAVLINK_MSG_ID_HEARTBEAT_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_ATTITUDE_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_HEXSIL_ROTORS_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    STATE_WIRE_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_VFR_HUD_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_SYS_STATUS_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_RAW_IMU_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_SERVO_OUTPUT_RAW_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_HEXSIL_PM_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
#if FW_BOARD_HAS_SPI
    MAVLINK_MSG_ID_SCALED_IMU2_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_SCALED_PRESSURE_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
#endif
#if FW_BOARD_HAS_NEO6M
    MAVLINK_MSG_ID_GPS_RAW_INT_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_GLOBAL_POSITION_INT_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
    MAVLINK_MSG_ID_HOME_POSITION_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES,
#endif
};

/* What is sent on demand (STATUSTEXT, PARAM_VALUE, AUTOPILOT_VERSION) goes only when nothing
 * periodic is due and the credit keeps this much after it: the longest periodic frame, so it
 * takes only the budget's spare and never delays the rates above (COMMAND_ACK, short and
 * awaited, goes first) */
#define ON_DEMAND_RESERVE (STATE_WIRE_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES)
_Static_assert(MAVLINK_MSG_ID_HEXSIL_PM_LEN <= STATE_WIRE_LEN && MAVLINK_MSG_ID_SCALED_IMU2_LEN <= STATE_WIRE_LEN &&
                   MAVLINK_MSG_ID_GPS_RAW_INT_LEN <= STATE_WIRE_LEN && MAVLINK_MSG_ID_HOME_POSITION_LEN <= STATE_WIRE_LEN,
               "HEXSIL_STATE is the longest periodic frame");
_Static_assert(ON_DEMAND_RESERVE + MAVLINK_MSG_ID_AUTOPILOT_VERSION_LEN + MAVLINK_NUM_NON_PAYLOAD_BYTES <= TX_BURST_MAX,
               "an on-demand frame can be sent under the credit's cap");

static uint16_t period[T_COUNT];    /* 0: switched off (MAV_CMD_SET_MESSAGE_INTERVAL -1) */
static uint16_t countdown[T_COUNT];
static uint16_t due;                 /* bit i: message i is due */
_Static_assert(T_COUNT <= 16, "due is 16 bits");
static uint8_t divisor = 1;
/* The send credit and the budget a tick adds, as whole bytes and TICKS_PER_S-ths of a byte:
 * 8-bit compares, where bytes x TICKS_PER_S took a 32-bit multiply for each message a tick */
static uint16_t budget_bytes, budget_frac;
static uint16_t credit, credit_frac;
static uint8_t txbuf[MAVLINK_MAX_PACKET_LEN];

uint8_t telemetry_rate_divisor(void) { return divisor; }

static uint16_t fitted_period(uint8_t i)
{
    return (uint16_t)(i == T_HEARTBEAT ? base_period[i] : base_period[i] * divisor);
}

static int8_t slot_of(uint32_t id)
{
    for (uint8_t i = 0; i < T_COUNT; i++)
        if (msg_id[i] == id) return (int8_t)i;
    return -1;
}

uint8_t telemetry_request(uint32_t id)
{
    int8_t i = slot_of(id);
    if (i < 0) return 0;
    due |= (uint16_t)(1u << i);
    return 1;
}

uint8_t telemetry_set_interval(uint32_t id, float interval_us)
{
    int8_t i = slot_of(id);
    if (i < 0) return MAV_RESULT_UNSUPPORTED;
    if (!(interval_us >= -1.0f && interval_us < 2e9f)) return MAV_RESULT_DENIED; /* NaN too */
    int32_t us = (int32_t)interval_us;
    uint16_t fit = fitted_period((uint8_t)i), p = fit; /* 0: the default */
    if (us == -1) p = 0;                                /* off */
    else if (us > 0) {                                  /* never faster than the baud allows */
        uint32_t ticks = (uint32_t)us / FW_CONTROL_DT_US;
        p = ticks >= 65535UL ? 65535u : ticks <= fit ? fit : (uint16_t)ticks;
    }
    if (i == T_HEARTBEAT && p != fit) return MAV_RESULT_DENIED; /* the link's keepalive stays at 1 Hz */
    period[i] = p;
    countdown[i] = p ? p : 1;
    return MAV_RESULT_ACCEPTED;
}

void telemetry_init(fc_t *fc, uint32_t baud)
{
    (void)fc;
    /* this file's copy of the channel status holds the send sequence (see link_init): a
     * restarted in-process firmware starts at 0, as a freshly booted one does */
    memset(mavlink_get_channel_status(MAVLINK_COMM_0), 0, sizeof(mavlink_status_t));
    uint32_t budget = baud / 10UL * FW_TX_BUDGET_PERCENT / 100UL; /* bytes per second */
    uint32_t hb = (uint32_t)frame_len[T_HEARTBEAT];
    uint32_t demand = 0;
    for (uint8_t i = 1; i < T_COUNT; i++) demand += (uint32_t)frame_len[i] * (TICKS_PER_S / base_period[i]);
    divisor = 1;
    /* a tenth of the budget spare: at 99% of it the scheduler drops a message at every jitter */
    uint32_t room = (budget - hb) - (budget - hb) / 10U;
    while (budget > hb && demand / divisor > room && divisor < 100) divisor++;
    for (uint8_t i = 0; i < T_COUNT; i++) {
        period[i] = fitted_period(i);
        countdown[i] = (uint16_t)(1 + i); /* stagger the first sends */
    }
    due = 0;
    budget_bytes = (uint16_t)(budget / TICKS_PER_S);
    budget_frac = (uint16_t)(budget % TICKS_PER_S);
    credit = 0;
    credit_frac = 0;
}

/* Q24 to float, the same bits on the AVR and the host: an integer of at most 24 bits converts
 * exactly (avr-libc's int32 -> float conversion rounds otherwise unlike the host's), and the
 * scale is a power of two. 2^-16 rad is plenty for telemetry. */
static float q24_to_float(int32_t q)
{
    float f = (float)(int32_t)(q >> 8);
    uint32_t bits;
    memcpy(&bits, &f, sizeof bits);
    /* x 2^-16 in the exponent: the product's exact bits (|f| >= 1, no underflow) without the
     * AVR's ~150-cycle float multiply; 0 stays 0 */
    if (bits & 0x7F800000UL) bits -= 16UL << 23;
    memcpy(&f, &bits, sizeof f);
    return f;
}

/* height units to dm: x 10 / FW_H_UNITS_PER_M as (x K) >> 33 */
#define H_DM_K ((uint16_t)((10ULL << 33) / FW_H_UNITS_PER_M + 1))
_Static_assert(FW_H_UNITS_PER_M == 1638400, "H_DM_K is exact to 1e-5 for this unit");

/* HEARTBEAT.custom_mode (HEXSIL_MODE): ArduCopter's numbers where the behaviour matches */
static uint8_t custom_mode(const fc_t *fc)
{
    if (fc->failsafe == FS_DESCENDING) return HEXSIL_MODE_LAND;
    /* a craft flying held (the seat, a rig; judged by the end of the takeoff's watch) flies the
     * paper's collective in either vert_mode (app.c) */
    uint8_t held_flying = fc->held && fc->phase == PHASE_FLYING &&
                          fc->now_us - fc->phase_since_us >= FW_TAKEOFF_WATCH_MS * 1000UL;
    return fc->vert_mode == VERT_RATE && !held_flying ? HEXSIL_MODE_ALT_HOLD : HEXSIL_MODE_STABILIZE;
}

/* throttle percent = collective x 100 / the top speed, as (rpm x K) >> 16 */
#define THROTTLE_K_Q16 ((uint16_t)((100UL << 16) / FW_MAX_RPM))
_Static_assert(FW_MAX_RPM > 100, "THROTTLE_K_Q16 fits 16 bits");

/* a product by a 16-bit constant, out of line: fix_mul_u16 is always inlined, and telemetry
 * calls it often, never in a hurry */
__attribute__((noinline)) static int16_t scaled(int32_t a, uint16_t b, uint8_t shift) { return (int16_t)fix_mul_u16(a, b, shift); }
/* Q24 rad -> centidegrees: x * 18000 / pi / 2^24 (18000/pi, x1) */
static int16_t cdeg(int32_t q24) { return scaled(q24, 5730, 24); }

#if FW_BOARD_HAS_SPI
/* ADXL335 counts x16 to mg: x 1000 / FW_ACC_COUNTS_PER_G_X16, as (x K) >> 16 */
#define ACC_MG_K_Q16 ((uint16_t)((1000UL << 16) / FW_ACC_COUNTS_PER_G_X16))
_Static_assert((1000UL << 16) / FW_ACC_COUNTS_PER_G_X16 < 65536UL, "ACC_MG_K_Q16 fits 16 bits");
#endif
#if FW_BOARD_HAS_MPU6000
/* RAW_IMU.temperature, cdegC: TEMP_OUT / 340 + 36.53 degC (register map sec. 4.18), as
 * raw x 100 / 340 + 3653 = (raw x 19275) >> 16 + 3653; 0 is sent as 1 (MAVLink: 0 is none) */
static int16_t mpu_cdeg(const fc_t *fc)
{
    int16_t c = (int16_t)(scaled(fc->mpu.raw[3], 19275, 16) + 3653);
    return c ? c : 1;
}
#endif

/* HEXSIL_STATE.link_age_ms: one 32-bit divide (it was two, ~600 cycles each) */
static uint16_t link_age_ms(const fc_t *fc)
{
    uint32_t age_us = fc->now_us - fc->link_rx_us;
    if (!fc->link_ever || age_us >= 65535000UL) return 65535U;
    return (uint16_t)(age_us / 1000UL);
}

/* out of line (gcc would inline it): its registers would make every tick save them all */
__attribute__((noinline)) static uint16_t pack(fc_t *fc, uint8_t which, mavlink_message_t *m)
{
    uint32_t ms = fc->ticks * (FW_CONTROL_DT_US / 500) >> 1; /* no ~600-cycle divide */
    switch (which) {
    case T_HEARTBEAT: {
        uint8_t armed = fc->phase != PHASE_LOCKED;
        uint8_t status = fc->failsafe == FS_DESCENDING ? MAV_STATE_CRITICAL
                       : fc->phase == PHASE_FLYING ? MAV_STATE_ACTIVE : MAV_STATE_STANDBY;
        mavlink_msg_heartbeat_pack(FC_SYSID, FC_COMPID, m, MAV_TYPE_HEXAROTOR, MAV_AUTOPILOT_GENERIC,
                                   (uint8_t)(MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | MAV_MODE_FLAG_MANUAL_INPUT_ENABLED |
                                             (armed ? MAV_MODE_FLAG_SAFETY_ARMED : 0)),
                                   custom_mode(fc), status);
        break;
    }
    case T_ATTITUDE: {
        mavlink_msg_attitude_pack(FC_SYSID, FC_COMPID, m, ms, q24_to_float(fc->att[AX_ROLL].angle_q24),
                                  q24_to_float(fc->att[AX_PITCH].angle_q24), q24_to_float(fc->att[AX_YAW].angle_q24),
                                  q24_to_float(fc->att[AX_ROLL].rate_q24), q24_to_float(fc->att[AX_PITCH].rate_q24),
                                  q24_to_float(fc->att[AX_YAW].rate_q24));
        break;
    }
    case T_ROTORS: {
        uint16_t us[6];
        for (uint8_t i = 0; i < 6; i++) us[i] = (uint16_t)(fc->pulse_halfus[i] / 2);
        mavlink_msg_hexsil_rotors_pack(FC_SYSID, FC_COMPID, m, ms, fc->rpm_cmd, us);
        break;
    }
    case T_STATE: {
        mavlink_msg_hexsil_state_pack(FC_SYSID, FC_COMPID, m, ms, fc->collective_rpm,
            cdeg(fc->att[AX_ROLL].angle_q24), cdeg(fc->att[AX_PITCH].angle_q24), cdeg(fc->roll_acc_q24), cdeg(fc->pitch_acc_q24),
            fc->keys, link_age_ms(fc),
            fc->parse_errors, fc->rx_noise, fc->rx_frames, fc->lock_refusals, fc->landed, fc->tx_dropped, fc->phase,
            fc->failsafe, fc->frame_mode, fc->clock_hz, fc->clock_ok, fc->held, fc->level_refusals, fc->vert_mode,
            /* |climb| <= 100 m/s (vertical.c) and |height| < 2^31 units (1,310 m): both fit 16 bits */
            scaled(fc->vz_q24, 100, 24), scaled(fc->h_u, H_DM_K, 33), fc->vert_state,
            (int16_t)(fc->trim_q20 >> 20), fc->crash, fc->crash_count, fc->rx_unknown, fc->ignored_commands, FW_BOARD_ID,
            MOTOR_LOST(fc), MOTOR_LOSS_MS(fc));
        break;
    }
    case T_VFR_HUD: {
        /* the firmware's own estimates (vertical.h): height over the takeoff point, climb rate;
         * heading from the yaw model (relative to where the flight began); throttle the
         * collective's share of the motors' top speed */
        int16_t heading = scaled(fc->att[AX_YAW].angle_q24, 917, 28); /* x 180/pi/2^24 (917/2^4 = 57.31): degrees */
        if (heading < 0) heading = (int16_t)(heading + 360);
        uint16_t throttle = (uint16_t)(((uint32_t)fc->collective_rpm * THROTTLE_K_Q16) >> 16);
        mavlink_msg_vfr_hud_pack(FC_SYSID, FC_COMPID, m, 0.0f, 0.0f, heading, throttle,
                                 (float)scaled(fc->h_u, H_DM_K, 33) * 0.1f, q24_to_float(fc->vz_q24));
        break;
    }
    case T_SYS_STATUS: {
#if FW_BOARD_HAS_SPI
        uint32_t present, enabled, health;
        sensors_sys_status(fc, &present, &enabled, &health);
#else
        const uint32_t present = MAV_SYS_STATUS_SENSOR_3D_ACCEL, enabled = present, health = present;
#endif
        /* health: the sensors', and no fence breached (there is none; MAVProxy says "fence
         * breach" for a health bit clear, present or not) */
        mavlink_msg_sys_status_pack(FC_SYSID, FC_COMPID, m, present, enabled, health | MAV_SYS_STATUS_GEOFENCE, sched_load_permille(), UINT16_MAX, -1, -1, 0,
                                    (uint16_t)(fc->parse_errors > 0xFFFFu ? 0xFFFFu : fc->parse_errors),
                                    (uint16_t)(fc->rx_unknown > 0xFFFFu ? 0xFFFFu : fc->rx_unknown), 0, 0, 0, 0, 0, 0);
        break;
    }
#if FW_BOARD_HAS_MPU6000
    case T_RAW_IMU: { /* the MPU-6000's counts as read (sensor axes), and its temperature */
        const int16_t *r = fc->mpu.raw;
        mavlink_msg_raw_imu_pack(FC_SYSID, FC_COMPID, m, (uint64_t)ms * 1000ULL, r[0], r[1], r[2], r[4], r[5], r[6],
                                 0, 0, 0, 0, mpu_cdeg(fc));
        break;
    }
#else
    case T_RAW_IMU:
        mavlink_msg_raw_imu_pack(FC_SYSID, FC_COMPID, m, (uint64_t)ms * 1000ULL, (int16_t)fc->adc_raw[0],
                                 (int16_t)fc->adc_raw[1], (int16_t)fc->adc_raw[2], 0, 0, 0, 0, 0, 0, 0, 0);
        break;
#endif
#if FW_BOARD_HAS_SPI
    case T_SCALED_IMU2: /* the ADXL335 in body axes, mg about its calibrated zero */
        mavlink_msg_scaled_imu2_pack(FC_SYSID, FC_COMPID, m, ms, scaled(fc->acc_x16[0], ACC_MG_K_Q16, 16),
                                     scaled(fc->acc_x16[1], ACC_MG_K_Q16, 16), scaled(fc->acc_x16[2], ACC_MG_K_Q16, 16),
                                     0, 0, 0, 0, 0, 0, 0);
        break;
    case T_SCALED_PRESSURE:
#if FW_BOARD_HAS_MS5611
        /* Pa to hPa: an integer under 2^24 converts exactly on both compilers */
        mavlink_msg_scaled_pressure_pack(FC_SYSID, FC_COMPID, m, ms, (float)fc->baro.press_pa * 0.01f, 0.0f,
                                         fc->baro.temp_cdeg, 0);
#endif
        break;
#endif
#if FW_BOARD_HAS_NEO6M
    case T_GPS_RAW_INT: { /* the receiver's last epoch, as it gave it (gps.h); pDOP for HDOP, as ArduPilot
                           * takes NAV-SOL's when it has no NAV-DOP */
        const gps_fix_t *g = &fc->gps.f;
        uint8_t fix = gps_fix_type(fc), ok = fix == 3;
        mavlink_msg_gps_raw_int_pack(FC_SYSID, FC_COMPID, m, (uint64_t)ms * 1000U, fix, g->lat, g->lon, g->alt_mm,
                                     ok ? g->pdop : UINT16_MAX, UINT16_MAX, ok ? g->gspeed_cms : UINT16_MAX,
                                     ok ? (uint16_t)(g->cog_e5 / 1000U) : UINT16_MAX, ok ? g->sats : UINT8_MAX, g->alt_mm, g->hacc_mm,
                                     g->vacc_mm, (uint32_t)g->sacc_cms * 10U, 0, 0);
        break;
    }
    case T_GLOBAL_POSITION_INT: { /* the GPS's position and velocity as they are (no estimate fuses them
                                   * yet), the height over home the firmware's (vertical.h); no
                                   * heading without a compass */
        const gps_fix_t *g = &fc->gps.f;
        int32_t rel_mm = (int32_t)scaled(fc->h_u, H_DM_K, 33) * 100;
        mavlink_msg_global_position_int_pack(FC_SYSID, FC_COMPID, m, ms, g->lat, g->lon, g->alt_mm, rel_mm,
                                             g->vel_cms[0], g->vel_cms[1], g->vel_cms[2], UINT16_MAX);
        break;
    }
    case T_HOME_POSITION: {
        const float level[4] = {1.0f, 0.0f, 0.0f, 0.0f}; /* on the stack: a const table is RAM on the AVR */
        if (!fc->gps.home_set) return 0; /* nothing yet: no frame (send takes none as sent) */
        mavlink_msg_home_position_pack(FC_SYSID, FC_COMPID, m, fc->gps.home_lat, fc->gps.home_lon, fc->gps.home_alt_mm,
                                       0.0f, 0.0f, 0.0f, level, 0.0f, 0.0f, 0.0f, (uint64_t)ms * 1000U);
        break;
    }
#endif
    case T_PM: { /* the loop statistics (scheduler.h), as ArduPilot's PM log */
        uint16_t mean[SCHED_MAX_TASKS], max[SCHED_MAX_TASKS], runs[SCHED_MAX_TASKS], over[SCHED_MAX_TASKS];
        uint8_t n = sched_task_count();
        for (uint8_t i = 0; i < SCHED_MAX_TASKS; i++) {
            const sched_row_t *r = sched_row((uint8_t)(SCHED_ROW_TASK0 + i));
            uint8_t in = i < n;
            mean[i] = in ? r->mean : 0;
            max[i] = in ? r->max : 0;
            runs[i] = in ? r->runs : 0;
            over[i] = sched_overruns(i);
        }
        const sched_row_t *fast = sched_row(SCHED_ROW_FAST), *tick = sched_row(SCHED_ROW_TICK(n));
        mavlink_msg_hexsil_pm_pack(FC_SYSID, FC_COMPID, m, ms, sched_load_permille(), fast->mean, fast->max, fast->runs,
                                   tick->mean, tick->max, sched_late_ticks(), sched_late_max_us(), mean, max, runs, over, n);
        break;
    }
    default: {
        uint16_t us[6];
        for (uint8_t i = 0; i < 6; i++) us[i] = (uint16_t)(fc->pulse_halfus[i] / 2);
        mavlink_msg_servo_output_raw_pack(FC_SYSID, FC_COMPID, m, (uint32_t)(ms * 1000UL), 0, us[0], us[1], us[2],
                                          us[3], us[4], us[5], 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
        break;
    }
    }
    return mavlink_msg_to_send_buffer(txbuf, m);
}

static uint8_t send(uint16_t len)
{
    if (len > credit || hal_uart_tx_free() < len) return 0; /* credit_frac < a byte */
    credit -= len;
    hal_uart_write(txbuf, len);
    return 1;
}

#ifndef FW_BUILD_HASH
#define FW_BUILD_HASH "unknown"
#endif
#ifdef __AVR__
#define BOARD_NAME "AT90C128"
#define BOARD_VERSION 128UL
#else
#define BOARD_NAME "HOST"
#define BOARD_VERSION 1UL
#endif
/* board_version: the MCU (or the host) in the low 16 bits, the board id above, as ArduPilot puts
 * a board's subtype over its type; os_custom_version: the board's name, but on the paper's board
 * the MCU's as before (its bytes unchanged) */
#define BOARD_VERSION_ID (BOARD_VERSION | ((uint32_t)FW_BOARD_ID << 16))
#if FW_BOARD_ID == 0
#define BOARD_OS_NAME BOARD_NAME
#else
#define BOARD_OS_NAME FW_BOARD_NAME
#endif

static mavlink_message_t msg; /* the frame being packed */

/* One on-demand message, if the credit leaves ON_DEMAND_RESERVE after it: a STATUSTEXT, then
 * AUTOPILOT_VERSION, then a PARAM_VALUE; only when nothing periodic is due. */
static void on_demand(fc_t *fc, mavlink_message_t *m)
{
    char text[50];
    uint8_t severity, what, len, i = 0;
    if (fc->ev_n) {
        what = 0;
        len = MAVLINK_MSG_ID_STATUSTEXT_LEN;
    } else if (fc->version_pending) { /* one message, before a list of them (a tool waits on it) */
        what = 2;
        len = MAVLINK_MSG_ID_AUTOPILOT_VERSION_LEN;
    } else if ((i = params_first_pending(fc)) < FW_PARAM_COUNT) {
        what = 1;
        len = MAVLINK_MSG_ID_PARAM_VALUE_LEN;
    } else {
        return;
    }
    if (credit < (uint16_t)(len + MAVLINK_NUM_NON_PAYLOAD_BYTES + ON_DEMAND_RESERVE)) return;
    memset(text, 0, sizeof text);
    if (what == 0) {
        (void)status_peek(fc, &severity, text);
        mavlink_msg_statustext_pack(FC_SYSID, FC_COMPID, m, severity, text, 0, 0);
    } else if (what == 1) {
        params_name(i, text);
        mavlink_msg_param_value_pack(FC_SYSID, FC_COMPID, m, text, params_get(i), MAV_PARAM_TYPE_REAL32,
                                     FW_PARAM_COUNT, i);
    } else {
        /* flight_custom_version: the git commit built (8 chars); os_custom_version: the board */
        static const char hash[] = FW_BUILD_HASH, board[] = BOARD_OS_NAME;
        for (uint8_t k = 0; k < 8 && hash[k]; k++) text[k] = hash[k];
        for (uint8_t k = 0; k < 8 && board[k]; k++) text[16 + k] = board[k];
        mavlink_msg_autopilot_version_pack(FC_SYSID, FC_COMPID, m,
            MAV_PROTOCOL_CAPABILITY_PARAM_FLOAT | MAV_PROTOCOL_CAPABILITY_MAVLINK2, FW_SW_VERSION, 0, 0,
            BOARD_VERSION_ID, (const uint8_t *)text, (const uint8_t *)text + 8, (const uint8_t *)text + 16, 0, 0, 0);
    }
    if (!send(mavlink_msg_to_send_buffer(txbuf, m))) return;
    if (what == 0) status_pop(fc);
    else if (what == 1) params_sent(fc, i);
    else fc->version_pending = 0;
}

/* One frame a call at most: a COMMAND_ACK first, else the first periodic message due that the
 * credit allows (priority order), else with nothing due one on demand. */
void telemetry_tick(fc_t *fc)
{
    mavlink_message_t *m = &msg;
    credit_frac += budget_frac;
    if (credit_frac >= TICKS_PER_S) {
        credit_frac -= TICKS_PER_S;
        credit++;
    }
    credit += budget_bytes;
    if (credit >= TX_BURST_MAX) { /* the cap, TX_BURST_MAX whole bytes */
        credit = TX_BURST_MAX;
        credit_frac = 0;
    }
    uint16_t bit = 1;
    if (!fc->reboot_pending) /* a reboot waits (reboot.h): only ACKs go out, the UART empties */
        for (uint8_t i = 0; i < T_COUNT; i++, bit <<= 1) {
            if (period[i] && --countdown[i] == 0) {
                countdown[i] = period[i];
                if (due & bit) fc->tx_dropped++; /* still unsent from last time: skip one */
                due |= bit;
            }
        }
    if (fc->ack_pending) {
        mavlink_msg_command_ack_pack(FC_SYSID, FC_COMPID, m, fc->ack_command, fc->ack_result, 0, 0,
                                     fc->gcs_sysid, fc->gcs_compid);
        if (send(mavlink_msg_to_send_buffer(txbuf, m))) fc->ack_pending = 0;
        return;
    }
    if (fc->unlock_ack == UNLOCK_ACK_DUE) { /* an unlock's outcome, after its IN_PROGRESS (arming.h) */
        mavlink_msg_command_ack_pack(FC_SYSID, FC_COMPID, m, MAV_CMD_COMPONENT_ARM_DISARM, fc->unlock_result, 0, 0,
                                     fc->unlock_sysid, fc->unlock_compid);
        if (send(mavlink_msg_to_send_buffer(txbuf, m))) fc->unlock_ack = UNLOCK_ACK_NONE;
        return;
    }
    if (fc->reboot_pending) return;
    bit = 1;
    for (uint8_t i = 0; due >= bit && i < T_COUNT; i++, bit <<= 1) { /* most ticks: none due */
        if (!(due & bit)) continue;
        if (frame_len[i] > credit) return; /* keep priority order */
        if (send(pack(fc, i, m))) due &= (uint16_t)~bit;
        return;
    }
    if (!due) on_demand(fc, m);
}
