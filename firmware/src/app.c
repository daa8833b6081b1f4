#include "app.h"
#include "gps.h"
#include "accel.h"
#include "ahrs.h"
#include "height.h"
#include "stabilize.h"
#include "motor_loss.h"
#include "arming.h"
#include "attitude.h"
#include "crash.h"
#include "failsafe.h"
#include "touchdown.h"
#include "vertical.h"
#include "hal/hal.h"
#include "input.h"
#include "link.h"
#include "mixer.h"
#include "params.h"
#include "reboot.h"
#include "scheduler.h"
#include "sensors.h"
#include "statustext.h"
#include "tasks.h"
#include "telemetry.h"
#include <hexsil_keys.h>
#include <string.h>

static fc_t fc;

fc_t *app_state(void) { return &fc; }

void app_init(void)
{
    memset(&fc, 0, sizeof fc);
    /* ticks fall on whole control periods of the board's clock: the AVR gets here some time
     * after its timer starts (the host at 0), and both tick first at 2500 us, then every
     * period, with sensors that have had time to convert */
    fc.now_us = hal_micros() / FW_CONTROL_DT_US * FW_CONTROL_DT_US;
    fc.next_tick_us = fc.now_us + FW_CONTROL_DT_US;
    /* the ESCs' start pulse first: on the AVR the rest of the start (the parameters' check, the
     * drivers' state) can outlast the first PWM frame, which then carries it all the same */
    for (uint8_t i = 0; i < 6; i++) fc.pulse_halfus[i] = FW_PULSE_START_HALFUS;
    hal_pwm_write(fc.pulse_halfus);
    fc.frame_mode = hal_frame_mode();
    fc.vert_mode = hal_vert_mode();
    fc.clock_hz = hal_clock_hz();
    fc.clock_ok = hal_clock_ok();
    params_init(&fc);
    if (!fc.clock_ok) status_post(&fc, EV_CLOCK_MISMATCH, 0);
    sensors_init(&fc); /* the strap; the parts are met in the ticks (sensors.h) */
    arming_lock(&fc);
    link_init(&fc);
    telemetry_init(&fc, hal_uart_baud());
    sched_init();
}

static void set_all(fc_t *f, uint16_t halfus, uint16_t rpm)
{
    for (uint8_t i = 0; i < 6; i++) {
        f->pulse_halfus[i] = halfus;
        f->rpm_cmd[i] = rpm;
    }
}

/* On the ground, before a flight: the estimate and the law from zero (the paper board's attitude
 * follows its accelerometer; the gyro board's estimate runs on, its control's integrals emptied, its
 * barometer's reference following the reading) */
static void ground_reset(fc_t *f)
{
#if FW_BOARD_HAS_MPU6000
    stabilize_reset(f);
    motor_loss_reset(f);
#else
    attitude_reset(f);
#endif
#if FW_BOARD_HAS_MS5611
    height_ground(f);
#endif
    vertical_reset(f);
}

#if FW_BOARD_HAS_MPU6000
/* the gyro board's airborne estimate: the trim learns (vertical.h), the height filter runs (height.h) */
static void airborne_estimate(fc_t *f)
{
#if FW_BOARD_HAS_MS5611
    vertical_learn(f);
    height_step(f);
#else
    vertical_estimate(f);
#endif
}
#endif

/* The fast loop: first in every tick (scheduler.h). The inputs first: the UART's bytes there now
 * (parsed by the parser task after this loop: a frame acts from the next tick), the keys' hold
 * and the keypad's runs, the accelerometer. */
void app_control_tick(fc_t *f)
{
    tasks_rx_snapshot();
#if FW_BOARD_HAS_NEO6M
    gps_rx_snapshot();
#endif
    input_poll(f);
#if FW_BOARD_HAS_MPU6000
    /* a motor lost (motor_loss.h): down, as 8 held, unless the pilot holds 7 (the landing's law,
     * the touchdown's and its lock as a pilot's); HX_ML_ACTION 1: the pilot's keys alone */
    if (f->ml_lost && !f->tune.ml_hold && f->in_axis[IN_Z] <= 0) f->in_axis[IN_Z] = -KEY_AXIS_FULL_SCALE;
#endif
    accel_read(f);
    sensors_fast(f);
    crash_step(f); /* first: a crash's lock writes stopped pulses in this very tick */
    touchdown_step(f);
    failsafe_step(f);
    arming_step(f);
    switch (f->phase) {
    case PHASE_ESC_START: /* the motors stand still: the time to find the sensor's level */
        switch (accel_level_step(f)) { /* it posts its outcome */
        case LEVEL_DONE: {
#if FW_BOARD_HAS_MPU6000
            ahrs_level_sample(f);
#endif
#if FW_BOARD_HAS_SPI
            uint8_t why = sensors_unlock_refusal(f); /* a part that failed while the level was found */
            if (why) {                               /* no standby on it: the motors still stand */
                status_post(f, why, 0);
                arming_level_decided(f, 0); /* ...DENIED */
                arming_lock(f);
                break;
            }
#endif
#if FW_BOARD_HAS_MPU6000
            if (!ahrs_level_done(f)) { /* the MPU-6000 missed samples, or the gyro saw the craft move */
                status_post(f, EV_LEVEL_REFUSED, 0);
                if (f->level_refusals < UINT16_MAX) f->level_refusals++;
                arming_level_decided(f, 0); /* ...DENIED */
                arming_lock(f);
                break;
            }
#else
            attitude_level(f);
#endif
            arming_level_decided(f, 1); /* the unlock's final answer: ACCEPTED */
            break;
        }
#if FW_BOARD_HAS_MPU6000
        case LEVEL_RUNNING:
            ahrs_level_sample(f);
            break;
#endif
        case LEVEL_FAILED:
            arming_level_decided(f, 0); /* ...DENIED */
            arming_lock(f);
            break;
        default: break;
        }
        /* fall through */
    case PHASE_LOCKED:
        f->collective_rpm = 0;
        set_all(f, FW_PULSE_START_HALFUS, 0);
        ground_reset(f);
        f->held = 1; /* standing */
        break;
    case PHASE_STANDBY:
        f->collective_rpm = FW_IDLE_RPM;
        set_all(f, FW_PULSE_STANDBY_HALFUS, FW_IDLE_RPM);
        ground_reset(f);
        f->held = 1; /* standing: until the takeoff shows otherwise */
        break;
    case PHASE_TAKEOFF:
        f->collective_rpm = FW_HOVER_RPM;
        set_all(f, FW_PULSE_TAKEOFF_HALFUS, FW_TAKEOFF_RPM);
#if FW_BOARD_HAS_MPU6000
        stabilize_reset(f);
        attitude_watch_takeoff(f);
        if (!f->held) airborne_estimate(f); /* held: nothing climbs */
#else
        attitude_reset(f);
        attitude_watch_takeoff(f);
        if (!f->held) vertical_estimate(f); /* held: nothing climbs */
#endif
        break;
    default: /* flying */
        /* the motors reach their takeoff speed as the phase ends: watch the climb a while more */
        if (f->now_us - f->phase_since_us < FW_TAKEOFF_WATCH_MS * 1000UL) attitude_watch_takeoff(f);
#if FW_BOARD_HAS_MPU6000
        if (!f->held && !f->landed) airborne_estimate(f); /* landed: the barometer's reference follows (below) */
        f->collective_rpm = vertical_flying_collective(f);
        if (f->landed) {
            stabilize_reset(f); /* on the ground at idle: nothing to integrate */
#if FW_BOARD_HAS_MS5611
            height_ground(f);
#endif
        } else {
            stabilize_step(f);
        }
#else
        if (!f->held) vertical_estimate(f);
        f->collective_rpm = vertical_flying_collective(f);
        attitude_control(f);
#endif
        int16_t u[3] = {f->att[AX_ROLL].u_rpm, f->att[AX_PITCH].u_rpm, f->att[AX_YAW].u_rpm};
#if FW_BOARD_HAS_MPU6000
        if (f->ml_lost && !f->frame_mode) mixer_mix_lost(f->ml_lost, f->collective_rpm, u, f->rpm_cmd); /* on four */
        else
#endif
            mixer_mix(f->frame_mode, f->collective_rpm, u, f->rpm_cmd);
        mixer_pulses(f->rpm_cmd, f->pulse_halfus);
#if FW_BOARD_HAS_MPU6000
        if (f->landed) f->ml_count = 0; /* down: nothing judged; a motor named stays named (ground_reset clears it) */
        else if (!f->frame_mode && MOTOR_LOSS_TICK(f->ticks)) motor_loss_step(f);
#else
        attitude_propagate(f);
#endif
        break;
    }
    vertical_follow(f, f->phase == PHASE_TAKEOFF ? FW_TAKEOFF_RPM : f->collective_rpm);
    hal_pwm_write(f->pulse_halfus);
    f->ticks++;
}

/* Everything happens in control ticks, at the tick's nominal time: the fast loop and the tasks
 * (scheduler.h) run with fc.now_us = the tick's time. The AVR wakes a few microseconds after
 * that time (and from every interrupt in between), the host exactly on it; working at the
 * nominal time, and deciding on nominal budgets, makes both compute the same thing, bit for bit. */
uint8_t app_poll(void)
{
    uint8_t ticks = 0;
    while (TIME_AFTER(hal_micros(), fc.next_tick_us)) {
        fc.now_us = fc.next_tick_us;
        if (reboot_due(&fc)) { /* first in the tick: the AVR's watchdog then bites at the same tick as the host's */
            hal_reboot();      /* the AVR does not come back; the host boards hold the firmware until its boot */
            return ticks;
        }
        sched_tick(&fc, app_control_tick);
        fc.next_tick_us += FW_CONTROL_DT_US;
        hal_debug_mark(HAL_MARK_IDLE);
        ticks++;
    }
    return ticks;
}

uint32_t app_next_wake_us(void) { return fc.next_tick_us; }
