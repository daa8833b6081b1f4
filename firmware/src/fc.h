/* The flight controller's whole state, in one static struct owned by app.c. Every module
 * takes a pointer to it, so the host tests can drive each piece through the same code. */
#ifndef FC_H
#define FC_H

#include <stdint.h>
#include "generated/fw_config.h"
#include "generated/fw_params.h"
#include "fw_board.h"

enum { AX_ROLL = 0, AX_PITCH = 1, AX_YAW = 2 };
enum { IN_X = 0, IN_Y = 1, IN_Z = 2, IN_R = 3 };

enum { PHASE_LOCKED, PHASE_ESC_START, PHASE_STANDBY, PHASE_TAKEOFF, PHASE_FLYING };
enum { FS_NONE, FS_DESCENDING, FS_LOCKED };
enum { CRASH_NONE, CRASH_IMPACT, CRASH_TIPPED }; /* HEXSIL_CRASH (protocol/hexsil.xml) */

typedef struct {
    int32_t angle_q24;   /* attitude estimate, rad (yaw: relative to where flight began) */
    int32_t rate_q24;    /* rate estimate, rad/s */
    int32_t dist_q24;    /* disturbance the model lacks (a weak motor, an offset centre of mass):
                            its rate change per tick, rad/s; roll and pitch only (attitude.c) */
    int32_t integ_q16;   /* the control law's integral, rpm Q16 (roll and pitch) */
    int16_t u_rpm;       /* differential rpm the control law asks for this tick */
    uint8_t outside_ticks; /* held: ticks in a row the accelerometer disagreed past the gate */
    int32_t outside_from_q24; /* ...and what it read when that began */
} axis_state_t;

/* The balance law's gains of one axis (attitude.c), derived from the parameters (params.h) */
typedef struct {
    int16_t kp, kd;      /* whole rpm per rad (per rad/s): 16-bit factors, two 16x32 products */
    int16_t ki;          /* rpm Q16 per tick per Q13 rad of error */
    int16_t delta_max;
    int16_t integ_max;   /* anti-windup: the integral's bound, rpm */
} axis_gains_t;

/* What the tunable parameters drive, converted once when set (params.h: params_derive) */
typedef struct {
    axis_gains_t gains[3];          /* ATC_ANG_*_P, HX_RAT_*_BW, HX_ANG_*_I, for this frame mode */
    uint16_t obs_l1_q16, obs_l2_q16, obs_l3_q24; /* HX_OBS_BW: the held observer's gains */
    uint16_t acc_k_q16;             /* AHRS_RP_P: free flight's pull of the accelerometer */
    uint16_t vz_up_per_stick_q24;   /* PILOT_SPEED_UP: Q24 m/s per unit of stick */
    uint16_t vz_dn_per_stick_q24;   /* PILOT_SPEED_DN */
    int32_t descent_q24;            /* LAND_SPEED_HIGH: the failsafe's descent, Q24 m/s */
    int32_t landing_q24;            /* LAND_SPEED: every descent below the landing height */
    uint8_t fs_action;              /* FS_GCS_ENABLE: 1 the failsafe lands in flight, 0 it does nothing there */
    uint8_t ml_hold;                /* HX_ML_ACTION: 1 a lost motor's craft holds (the pilot flies on), 0 it lands */
} tune_t;

#if FW_BOARD_HAS_MPU6000
/* The MPU-6000 (mpu6000.h): its driver's state and the last sample, as the part gives it */
typedef struct {
    int16_t raw[7];       /* ACCEL_X, _Y, _Z, TEMP, GYRO_X, _Y, _Z: the sensor's axes (0x3B-0x48) */
    uint32_t since_us;    /* the current step began (the waits) */
    uint8_t state;        /* MPU_* (mpu6000.c) */
    uint8_t step;         /* the configuration's register, or the probes tried */
    uint8_t bad_reads;    /* bursts of all 0x00 or all 0xFF, counted leakily (mpu6000.h: MPU_BAD_STEP) */
    uint8_t same_reads;   /* bursts in a row equal to the one before */
    uint8_t fail;         /* MPU_FAIL_*: why it failed (0: it has not) */
    uint8_t samples;      /* good bursts since the configuration (saturating): ready at 1 */
} mpu_state_t;
#endif
#if FW_BOARD_HAS_MS5611
/* The MS5611 (ms5611.h): its calibration, the D1/D2 cycle, the compensated results */
typedef struct {
    uint16_t prom[8];     /* PROM words 0-7 as read (C1..C6 in 1-6; the CRC-4 in 7's low nibble) */
    int64_t off, sens;    /* the last D2's offset and sensitivity (first and second order) */
    int32_t press_pa;     /* compensated pressure, Pa (the datasheet's 0.01 mbar) */
    int16_t temp_cdeg;    /* compensated temperature, 0.01 degC */
    uint8_t state;        /* BARO_* (ms5611.c) */
    uint8_t tries;        /* resets tried for a good PROM */
    uint8_t zero_reads;   /* ADC reads of 0 (no conversion) or 0xFFFFFF, counted leakily (ms5611.h) */
    uint8_t same_d1;      /* D1 reads in a row equal to the one before (ms5611.h: BARO_FROZEN_READS) */
    uint32_t last_d1;
    uint8_t fail;         /* BARO_FAIL_*: why it failed (0: it has not) */
    uint8_t have_t;       /* a D2 compensated: a D1 can be */
    uint8_t samples;      /* pressures computed (saturating): ready at 1 */
    uint8_t seq;          /* pressures computed (wrapping): the height filter's "a new one" */
} baro_state_t;
#endif

#if FW_BOARD_HAS_MPU6000
/* The gyro board's attitude estimate (ahrs.h) */
typedef struct {
    int32_t v[3];          /* world-down in body axes, Q30: a unit vector, the roll and pitch */
    int32_t heading_q24;   /* the gyro's yaw about the vertical, rad (+-pi), from where the unlock levelled it */
    int32_t bias_q20[3];   /* the gyro's bias, body axes, counts Q20 */
    int16_t w_q2[3];       /* this tick's body rate, less the bias, with the accelerometer's pull: counts Q2 */
    int16_t w_even_q2[3];  /* ...the even tick's, for the turn on the odd one after it (ahrs.c) */
    uint8_t pair_carry;    /* ...what the pairs' mean left (a bit an axis), carried to the next */
    int32_t bias_q8[3];    /* the bias, counts Q8, as the rates take it (from bias_q20 at each correction) */
    int16_t corr_q8[3];    /* the accelerometer's pull, counts Q8 (every FW_GF_CORRECT_EVERY ticks, held between) */
    uint8_t resid[3];      /* ...what the Q2 left of the Q8 sum, carried to the next tick (exact on average) */
    int16_t acc[3];        /* the MPU-6000's accelerometer, body axes, less the level's offsets on x, y (counts) */
    int16_t acc_off[2];    /* ...those offsets (the last level calibration) */
    int16_t g_counts;      /* ...and its -f_z there: what 1 g reads */
    uint16_t a_frac;       /* counts Q14 -> Q24 m/s^2: a_int + a_frac / 2^16 (from g_counts) */
    uint8_t a_int;
    uint8_t cal_done;      /* the boot calibration of the gyro's bias is done */
    uint8_t running;       /* the estimate runs (begun from the accelerometer after the calibration) */
    uint16_t cal_n;        /* still samples so far (boot calibration, or the level's) */
    int32_t cal_sum[3];
    int16_t cal_min[3], cal_max[3];
    union {                /* never both: an unlock is refused while the temperature calibration learns */
        int32_t lvl_acc[3];/* the level calibration's sums (ESC start), beside the ADXL335's */
        struct {           /* the temperature calibration's first still window: */
            union {
                int16_t b0_q4[3];  /* ...its mean rate, counts Q4 */
                int16_t k_q20[3];  /* ...then the slopes learnt, counts Q20 a TEMP_OUT LSB, to be saved */
            };
            int16_t t0;        /* ...its TEMP_OUT */
            uint32_t began;    /* fc->ticks at the command (it gives up FW_GF_TCAL_GIVE_UP_TICKS later) */
        } tl;
    };
    int16_t tc_temp;       /* the TEMP_OUT the bias was last moved to (INS_TCAL1_GYR1_*: ahrs.h) */
    uint8_t tcal;          /* the temperature calibration: 0 not learning, TCAL_FIRST, _WARMING, _SAVING (gyro_tcal.c) */
    uint16_t lvl_n;        /* ...its samples (every one needed) */
    uint16_t settled_ticks; /* the accelerometer agrees with the estimate, ticks in a row */
    uint16_t quiet_ticks;  /* ticks since a tilt key was last held (saturating) */
} ahrs_t;

/* The gyro board's control (stabilize.h): the rate loop's state */
typedef struct {
    int32_t integ_q20[3];  /* rpm Q20 */
    int32_t last_rate_q24[3];
    int32_t d_q24[3];      /* the rate's change a tick, low-passed */
    int32_t yaw_hold_q24;  /* the heading held while the yaw keys are released */
    int16_t rate_t_q13[3]; /* the rates the angle loop asks, Q13 rad/s (+-4), held between its runs */
} stab_t;

/* ...its gains, from the parameters (params.c) */
typedef struct {
    int16_t kp[3], ki[3], kd[3]; /* rpm per Q13 rad/s; rpm Q20 a tick per Q13 rad/s; rpm per Q11 rad/s a tick */
    uint16_t ang_q12[3];    /* ATC_ANG_RLL_P, _PIT_P, _YAW_P x 2^12 */
    uint16_t acc_kp_q24;    /* HX_GYR_ACC_P: counts Q8 per Q26 of error, x 2^24 */
    int16_t tc_q20[3];      /* INS_TCAL1_GYR1_*: the bias's counts Q20 a TEMP_OUT LSB */
} gyro_gains_t;
#endif
#if FW_BOARD_HAS_MS5611
/* The gyro board's height filter (height.h) */
typedef struct {
    int32_t p0_q8;         /* the reference pressure (where the flight began), Pa Q8 */
    uint32_t s_u;          /* h units a Pa there */
    uint16_t k2;           /* the standard atmosphere's second order: (1 - n) / 2 / p0, x 2^32 */
    uint8_t seq;           /* the barometer's pressures seen (ms5611's seq) */
    uint8_t ref_ok;        /* a reference taken */
    int32_t h_baro_u;      /* the last pressure's height over the reference, h units */
    int32_t e_u;           /* ...less the estimate's then: the filter's correction */
    int32_t bias_q24;      /* the accelerometer's vertical bias, m/s^2 Q24 (the filter's third state) */
    uint8_t usable_last;   /* the barometer was usable the tick before */
    uint8_t lost;          /* ...and is not this tick */
} height_t;
#endif

#if FW_BOARD_HAS_NEO6M
/* The GPS (gps.h): the last epoch's solution, as its NAV messages give it */
typedef struct {
    int32_t lat, lon;        /* 1e-7 deg */
    int32_t alt_mm;          /* above mean sea level */
    int16_t vel_cms[3];      /* north, east, down */
    uint16_t gspeed_cms;     /* ground speed */
    uint32_t cog_e5;         /* course over ground, 1e-5 deg */
    uint16_t hacc_mm, vacc_mm, sacc_cms; /* its accuracy estimates (65535: that or worse) */
    uint16_t pdop;           /* 0.01 */
    uint8_t fix, sats;       /* NAV-SOL's gpsFix (3: 3D, with gpsFixOK), numSV */
    uint32_t itow;           /* GPS time of week of the epoch, ms */
    uint32_t at_us;          /* the firmware's time its last message came */
} gps_fix_t;

#define GPS_PAYLOAD_KEPT 36  /* the longest payload kept (NAV-VELNED's; NAV-SOL's needed bytes fold in) */
typedef struct {
    gps_fix_t f;
    uint8_t have;            /* the NAV messages of f.itow come so far (bits), all three: an epoch */
    uint16_t epochs;         /* epochs complete since boot (wraps) */
    uint8_t st, cls, id, ck_a, ck_b; /* the parser */
    uint16_t len, pos;
    uint8_t buf[GPS_PAYLOAD_KEPT];
    uint8_t state;           /* the bring-up (gps.c) */
    uint8_t heard;           /* ...what it heard this call: bit 0 a UBX frame, 1 a NAV one, 2 an NMEA line */
    uint16_t wait;           /* ...calls left in this state */
    uint8_t send_at;         /* ...the next byte of its configuration to send */
    int32_t home_lat, home_lon, home_alt_mm; /* HOME_POSITION: the last 3D fix while locked */
    uint8_t home_set;
} gps_t;
#endif

typedef struct {
    /* time */
    uint32_t now_us;
    uint32_t next_tick_us;
    uint32_t ticks;
    uint8_t frame_mode;
    uint8_t vert_mode;        /* what keys 7/8 command (hal_vert_mode): 0 rate, 1 paper's collective */
    uint32_t clock_hz;        /* the CPU clock the board measured at start (hal_clock_hz) */
    uint8_t clock_ok;         /* ...is the one the firmware was built for: else no unlock */

    /* pilot input, as MANUAL_CONTROL axes -1000..1000 */
    int16_t in_axis[4];
    uint32_t in_until_us;     /* the held axes expire here */
    uint16_t keys;            /* active keys, bit k-1 for key k */
    uint8_t raw_pending;      /* the last loose byte (outside a good frame, input.h), until its quiet
                                 time after has passed (input.c): 1..9 a digit alone so far, RAW_LOOSE anything
                                 else (noise, a bad frame, a digit not alone), 0 none;
                                 | RAW_IN_FRAME: a frame began in that quiet time, its outcome unknown */
    uint32_t raw_pending_us;  /* ...when it came */
    uint8_t run_key;          /* the keypad run (input.h): its digit 1..9, 0 none */
    uint8_t run_acted;        /* a '9' run: 0 not yet, 1 toggled, 2 emergency stop */
    uint16_t run_count;
    uint32_t run_start_us, run_last_us;

    /* link */
    uint32_t last_rx_us;      /* the last byte received (link.c: a frame's inter-byte timeout) */
    uint8_t rx_seen;
    uint32_t link_rx_us;      /* last valid frame from the bound ground station (SYSID_MYGCS), or raw key */
    uint8_t link_ever;
    uint32_t parse_errors;    /* bad frames: CRC, oversize, cut short (inter-byte timeout) */
    uint32_t rx_noise;        /* bytes outside any frame that are no keypad digit */
    uint32_t rx_frames;
    uint16_t tx_dropped;
    uint32_t rx_unknown;      /* well-framed frames of messages outside the dialect (not errors) */
    uint16_t oversize_left;   /* a frame longer than any here: its bytes still to come (link.c) */
    uint8_t oversize_v2_first; /* ...the next is its incompat flags (a signature adds 13) */
    uint8_t gcs_bound;        /* SYSID_MYGCS: the one ground station obeyed (link.c) */
    uint16_t ignored_commands; /* frames from any other station that would command us, not obeyed */
    uint8_t gcs_sysid, gcs_compid; /* whom the COMMAND_ACK below answers */
    uint8_t ack_pending;
    uint16_t ack_command;
    uint8_t ack_result;
    uint8_t unlock_ack;       /* UNLOCK_ACK_* (arming.h): an unlock answered IN_PROGRESS, its outcome */
    uint8_t unlock_result;    /* ...the final MAV_RESULT, once decided */
    uint8_t unlock_sysid, unlock_compid; /* ...and who asked */
    uint8_t param_pending[FW_PARAM_PENDING_BYTES]; /* bit i: PARAM_VALUE of parameter i to send (params.h) */
    uint8_t param_pending_n;  /* ...how many bits are set: 0, the common case, is one compare */
    uint8_t version_pending;  /* AUTOPILOT_VERSION asked for */
    uint8_t ev_q[4], ev_arg[4]; /* STATUSTEXT events waiting to be sent (statustext.h) */
    uint8_t ev_head, ev_n;
    uint8_t reboot_pending;   /* MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN accepted (reboot.h) */
    uint16_t reboot_wait;     /* ...ticks still to give the UART once its ACK went out */

    /* what the parameters drive (params.h: params_apply) */
    uint32_t fs_timeout_us;   /* FS_GCS_TIMEOUT */
    uint32_t rc_hold_us;      /* RC_OVERRIDE_TIME */
    int16_t tilt_per_unit;    /* ANGLE_MAX: Q24 rad per unit of stick */
    int16_t yaw_per_unit;     /* PILOT_Y_RATE: Q24 rad/s per unit of stick */
    tune_t tune;              /* the gains, the rates, the failsafe's action */

    /* arming and failsafe */
    uint8_t phase;
    uint32_t phase_since_us;
    uint8_t failsafe;
    uint32_t failsafe_since_us;
    uint16_t touchdown_ticks;
    uint8_t landed;           /* touchdown detected (touchdown.h): the lock is allowed */
    uint16_t lock_refusals;   /* locks refused in flight */

    /* the crash check (crash.h) */
    uint8_t crash;            /* CRASH_*: the last cause, until the next unlock that goes through */
    uint16_t crash_count;
    uint8_t crash_reads;      /* reads in a row at full scale */
    uint16_t tip_ticks;       /* ticks in a row tipped past the angle */

    /* attitude */
    axis_state_t att[3];
    int16_t motor_d_q4[6];    /* each motor's speed above the collective, as it has followed (lag);
                                 16 bits by its bound (attitude.c) */
    uint8_t held;             /* the accelerometer sees gravity: standing, or flying held by the lab
                                 seat or a rig (judged at takeoff, attitude.h) */
    int32_t roll_acc_q24, pitch_acc_q24;
    int32_t acc_x16[3];       /* accelerometer in body axes, counts x16 about its calibrated zero */
    uint16_t adc_raw[3];

    /* level calibration (accel.h): the offsets found at the last unlock */
    int16_t acc_offset_x16[3];
    int32_t level_sum[3];
    uint16_t level_n;
    uint8_t level_ok;         /* the calibration of this unlock finished within its limits */
    uint16_t level_refusals;  /* unlocks refused: not level, or a sensor past its limits */

    /* vertical (vertical.h): the estimate, the climb-rate law, the descent's fallback */
    int32_t vz_q24;           /* climb rate estimate, m/s Q24, up positive */
    int32_t h_u;              /* height above where the flight began, FW_H_UNITS_PER_M a metre */
    int32_t drift_v_q24;      /* how far the climb rate estimate may be off (the worst bias since the takeoff)... */
    int32_t drift_h_u;        /* ...and the height */
    int16_t vz_fix_q24;       /* what the level calibration's rounding (to 1/16 count) leaves on z, a tick */
    int32_t trim_q20;         /* the trim: rpm over the model's hover the craft needs, Q20 */
    int32_t c_lag_q8;         /* the collective as the motors follow it (their lag), rpm Q8 */
    int32_t predicted_x16;    /* the thrust model's |f_z| this tick (vertical_predicted_x16), counts x16 */
    uint32_t predicted_tick;  /* ...computed at this tick */
    uint8_t predicted_valid;
    int32_t vz_target_q24;    /* the climb rate the law asks for this tick */
    int32_t h_hold_u;         /* the height held, no key pressed */
    uint8_t vert_state;       /* VS_*: what the law is doing */
    uint8_t vert_p_clamped;   /* the law's P term is at its clamp this tick */
    uint32_t vert_since_us;   /* ...since */
    int16_t fb_trim_rpm;      /* the fallback: the trim at the descent's start (whole rpm over hover)... */
    int32_t fb_v_q24;         /* ...the thrust model's climb rate since (never the accelerometer's) */
    int32_t descent_i_q20;    /* ...and its error integrated, rpm Q20 (never above 0) */
    int32_t fb_h_u;           /* ...and its height */
    uint16_t fb_probe_ticks;  /* ...and where its probe is, under the ground */

    /* outputs */
    uint16_t collective_rpm;
    uint16_t rpm_cmd[6];
    uint16_t pulse_halfus[6];

    /* the board and its SPI parts (sensors.h): last, so that the paper board's fields keep their
     * offsets, its code and its cycles (the AVR's golden traces hold when each byte goes out) */
    uint8_t board_id;         /* the board id strap read at start (hal_board_id) */
    uint8_t board_ok;         /* ...is the board the firmware was built for (FW_BOARD_ID): else no unlock */
#if FW_BOARD_HAS_MPU6000
    mpu_state_t mpu;
#endif
#if FW_BOARD_HAS_MS5611
    baro_state_t baro;
    height_t height;
#endif
#if FW_BOARD_HAS_MPU6000
    ahrs_t ahrs;
    stab_t stab;
    gyro_gains_t gyro_gains;
    uint8_t ml_cand;    /* motor_loss.h: the motor on top (0..5) */
    uint8_t ml_count;   /* ...judgements it has stayed there, far above the rest */
    uint8_t ml_lost;    /* ...the motor named lost (1..6), 0: none this flight */
    uint16_t ml_ms;     /* ...how long the count has run (ms); once named, the time it took */
#endif
#if FW_BOARD_HAS_NEO6M
    gps_t gps;
#endif
} fc_t;

#define TIME_AFTER(a, b) ((int32_t)((a) - (b)) >= 0)

#endif
