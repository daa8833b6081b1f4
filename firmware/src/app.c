#include "app.h"
#include "accel.h"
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
#include "statustext.h"
#include "telemetry.h"
#include <hexsil_keys.h>
#include <string.h>

static fc_t fc;

/* Climb rpm per unit of stick, Q20, just above the true ratio: (|z| M) >> 20 is exactly
 * |z| CLIMB / 1000 truncated for |z| <= 1000 (its excess, under 1000 / 2^20, never reaches the
 * next multiple of 1/1000), without an int32 divide (~650 cycles) */
#define CLIMB_PER_UNIT_Q20 (((uint32_t)FW_CLIMB_DELTA_RPM << 20) / 1000UL + 1UL)
_Static_assert(KEY_AXIS_FULL_SCALE <= 1000 && FW_CLIMB_DELTA_RPM < 4096, "CLIMB_PER_UNIT_Q20 is exact");

fc_t *app_state(void) { return &fc; }

void app_init(void)
{
    memset(&fc, 0, sizeof fc);
    /* ticks fall on whole control periods of the board's clock: the AVR gets here some time
     * after its timer starts (the host at 0), and both tick first at 2500 us, then every
     * period, with sensors that have had time to convert */
    fc.now_us = hal_micros() / FW_CONTROL_DT_US * FW_CONTROL_DT_US;
    fc.next_tick_us = fc.now_us + FW_CONTROL_DT_US;
    fc.frame_mode = hal_frame_mode();
    fc.vert_mode = hal_vert_mode();
    fc.clock_hz = hal_clock_hz();
    fc.clock_ok = hal_clock_ok();
    params_init(&fc);
    if (!fc.clock_ok) status_post(&fc, EV_CLOCK_MISMATCH, 0);
    arming_lock(&fc);
    link_init(&fc);
    telemetry_init(&fc, hal_uart_baud());
    for (uint8_t i = 0; i < 6; i++) fc.pulse_halfus[i] = FW_PULSE_START_HALFUS;
    hal_pwm_write(fc.pulse_halfus);
}

static void set_all(fc_t *f, uint16_t halfus, uint16_t rpm)
{
    for (uint8_t i = 0; i < 6; i++) {
        f->pulse_halfus[i] = halfus;
        f->rpm_cmd[i] = rpm;
    }
}

/* The flying collective: the vertical law for a free craft (vertical.h); the paper's open loop
 * for a held one (the seat, a rig: nothing to climb), and for the pilot in vert_mode "paper" */
static uint16_t collective(fc_t *f)
{
    if (!f->held && (f->vert_mode == VERT_RATE || f->failsafe == FS_DESCENDING)) return vertical_collective(f);
    vertical_leave(f);
    if (f->landed) return FW_IDLE_RPM; /* down, in every mode: nothing lifts it but the pilot's ascend */
    if (f->failsafe == FS_DESCENDING) return FW_HOVER_RPM - FW_DESCENT_DELTA_RPM;
    int32_t z = f->in_axis[IN_Z];
    uint16_t dz = (uint16_t)(((uint32_t)(z < 0 ? -z : z) * CLIMB_PER_UNIT_Q20) >> 16) >> 4; /* >> 20: bytes, then 4 */
    return (uint16_t)(z < 0 ? FW_HOVER_RPM - dz : FW_HOVER_RPM + dz);
}

void app_control_tick(fc_t *f)
{
    accel_read(f);
    crash_step(f); /* first: a crash's lock writes stopped pulses in this very tick */
    if (f->crash_count != f->crash_seen) {
        f->crash_seen = f->crash_count;
        status_post(f, f->crash == CRASH_TIPPED ? EV_CRASH_TIPPED : EV_CRASH_IMPACT, 0);
    }
    touchdown_step(f);
    failsafe_step(f);
    arming_step(f);
    switch (f->phase) {
    case PHASE_ESC_START: /* the motors stand still: the time to find the sensor's level */
        switch (accel_level_step(f)) {
        case LEVEL_DONE:
            attitude_level(f);
            status_post(f, EV_CALIBRATED, 0);
            arming_level_decided(f, 1); /* the unlock's final answer: ACCEPTED */
            break;
        case LEVEL_FAILED:
            status_post(f, EV_LEVEL_REFUSED, 0);
            if (f->level_refusals < UINT16_MAX) f->level_refusals++;
            arming_level_decided(f, 0); /* ...DENIED */
            arming_lock(f);
            break;
        default: break;
        }
        /* fall through */
    case PHASE_LOCKED:
        f->collective_rpm = 0;
        set_all(f, FW_PULSE_START_HALFUS, 0);
        attitude_reset(f);
        vertical_reset(f);
        f->held = 1; /* standing */
        break;
    case PHASE_STANDBY:
        f->collective_rpm = FW_IDLE_RPM;
        set_all(f, FW_PULSE_STANDBY_HALFUS, FW_IDLE_RPM);
        attitude_reset(f);
        vertical_reset(f);
        f->held = 1; /* standing: until the takeoff shows otherwise */
        break;
    case PHASE_TAKEOFF:
        f->collective_rpm = FW_HOVER_RPM;
        set_all(f, FW_PULSE_TAKEOFF_HALFUS, FW_TAKEOFF_RPM);
        attitude_reset(f);
        attitude_watch_takeoff(f);
        if (!f->held) vertical_estimate(f); /* held: nothing climbs */
        break;
    default: /* flying */
        /* the motors reach their takeoff speed as the phase ends: watch the climb a while more */
        if (f->now_us - f->phase_since_us < FW_TAKEOFF_WATCH_MS * 1000UL) attitude_watch_takeoff(f);
        if (!f->held) vertical_estimate(f);
        f->collective_rpm = collective(f);
        attitude_control(f);
        int16_t u[3] = {f->att[AX_ROLL].u_rpm, f->att[AX_PITCH].u_rpm, f->att[AX_YAW].u_rpm};
        mixer_mix(f->frame_mode, f->collective_rpm, u, f->rpm_cmd);
        for (uint8_t i = 0; i < 6; i++) f->pulse_halfus[i] = mixer_pulse_for_rpm(f->rpm_cmd[i]);
        attitude_propagate(f);
        break;
    }
    vertical_follow(f, f->phase == PHASE_TAKEOFF ? FW_TAKEOFF_RPM : f->collective_rpm);
    hal_pwm_write(f->pulse_halfus);
    telemetry_tick(f);
    params_tick();
    f->ticks++;
}

/* More than a tick's bytes at 230400 baud (58); a backlog waits for the next tick. */
#define RX_PER_TICK 64
/* ...at the fastest rate a board accepts (hal/board_config.h: 230400 baud, 10 bits a byte) */
_Static_assert((uint32_t)RX_PER_TICK * 10UL * (1000000UL / FW_CONTROL_DT_US) >= 230400UL,
               "a tick's read must keep up with the fastest UART rate");

/* Everything happens in control ticks, at the tick's nominal time: the UART is read, the keys
 * decoded and the control law run with fc.now_us = the tick's time. The AVR wakes a few
 * microseconds after that time (and from every interrupt in between), the host exactly on it;
 * working at the nominal time makes both compute the same thing, bit for bit. */
uint8_t app_poll(void)
{
    uint8_t buf[RX_PER_TICK];
    uint8_t ticks = 0;
    while (TIME_AFTER(hal_micros(), fc.next_tick_us)) {
        fc.now_us = fc.next_tick_us;
        if (reboot_due(&fc)) { /* first in the tick: the AVR's watchdog then bites at the same tick as the host's */
            hal_reboot();      /* the AVR does not come back; the host boards hold the firmware until its boot */
            return ticks;
        }
        hal_debug_mark(HAL_MARK_TICK);
        /* one read: the bytes there when the tick began (on the AVR more arrive while it parses);
         * while a reboot waits they are dropped, as ArduPilot ignores MAVLink during its reboot */
        uint16_t n = hal_uart_read(buf, sizeof buf);
        if (!fc.reboot_pending)
            for (uint16_t i = 0; i < n; i++) link_rx_byte(&fc, buf[i]);
        input_poll(&fc);
        app_control_tick(&fc);
        fc.next_tick_us += FW_CONTROL_DT_US;
        hal_debug_mark(HAL_MARK_IDLE);
        ticks++;
    }
    return ticks;
}

uint32_t app_next_wake_us(void) { return fc.next_tick_us; }
