#include "statustext.h"
#include "mavlink_cfg.h"
#include "params.h"
#include "rom.h"
#include <string.h>

/* The texts in one flash string: each a severity digit (MAV_SEVERITY), its text, a NUL; in the
 * order of the EV_ codes (statustext.h). The longest with a parameter's name fits 50 chars. */
#define T(sev, text) #sev text "\0"
static const char texts[] ROM_TABLE =
    T(5, "Unlocked: calibrating")      /* EV_UNLOCK, NOTICE */
    T(6, "Calibrated: standby")        /* EV_CALIBRATED, INFO */
    T(4, "Unlock refused: not level")        /* EV_LEVEL_REFUSED, WARNING */
    T(4, "Unlock refused: ascend")      /* EV_UNLOCK_ASCEND */
    T(3, "Unlock refused: clock")   /* EV_UNLOCK_CLOCK, ERROR */
    T(5, "Locked")                           /* EV_LOCKED */
    T(2, "Locked in flight")         /* EV_LOCK_FORCED, CRITICAL */
    T(4, "Lock refused: flying")             /* EV_LOCK_REFUSED */
    T(2, "Failsafe: landing")     /* EV_FS_DESCENT */
    T(2, "Failsafe: locked")      /* EV_FS_GROUND */
    T(2, "Failsafe: landed")         /* EV_FS_LANDED */
    T(5, "Failsafe cleared")      /* EV_FS_CLEARED */
    T(2, "Crash: impact")    /* EV_CRASH_IMPACT */
    T(2, "Crash: tipped over")      /* EV_CRASH_TIPPED */
    T(3, "Clock mismatch")      /* EV_CLOCK_MISMATCH */
    T(4, "Out of range: ")                   /* EV_PARAM_RANGE, then the name */
    T(4, "Motor test refused")   /* EV_MOTOR_TEST_REFUSED */
    T(4, "Motor test: none")            /* EV_MOTOR_TEST_NONE */
    T(4, "Reboot refused: unlocked")   /* EV_REBOOT_REFUSED */
    T(3, "Board mismatch: built for " FW_BOARD_NAME) /* EV_BOARD_MISMATCH */
    T(4, "Unlock refused: sensors")    /* EV_UNLOCK_SENSORS */
#if FW_BOARD_HAS_MPU6000
    T(2, "MPU6000: not found")         /* EV_MPU_WHOAMI */
    T(2, "MPU6000: config failed")     /* EV_MPU_CONFIG */
    T(2, "MPU6000: no data")           /* EV_MPU_DEAD */
    T(2, "MPU6000: frozen")            /* EV_MPU_FROZEN */
    T(4, "PreArm: Gyros not calibrated") /* EV_PREARM_GYRO_CAL, ArduPilot's words */
    T(4, "PreArm: AHRS not settled")   /* EV_PREARM_AHRS */
    T(4, "PreArm: temperature cal running") /* EV_PREARM_TCAL, ArduPilot's words */
    T(5, "TCAL: learning, keep still as it warms") /* EV_TCAL_START */
    T(5, "TCAL: learnt, INS_TCAL1_GYR1 saved") /* EV_TCAL_DONE */
    T(3, "TCAL: failed, not warm enough or out of range") /* EV_TCAL_FAILED */
    T(0, "Potential Thrust Loss (")    /* EV_THRUST_LOSS, EMERGENCY, ArduCopter's words; then N) */
#endif
#if FW_BOARD_HAS_MS5611
    T(2, "MS5611: not found")          /* EV_BARO_PROM */
    T(2, "MS5611: PROM CRC bad")       /* EV_BARO_CRC */
    T(2, "MS5611: no data")            /* EV_BARO_DEAD */
    T(2, "MS5611: frozen")             /* EV_BARO_FROZEN */
#endif
    ;
#undef T
_Static_assert(MAV_SEVERITY_EMERGENCY == 0 && MAV_SEVERITY_CRITICAL == 2 && MAV_SEVERITY_ERROR == 3 && MAV_SEVERITY_WARNING == 4 &&
                   MAV_SEVERITY_NOTICE == 5 && MAV_SEVERITY_INFO == 6, "the severity digits above");
_Static_assert(sizeof "Out of range: " - 1 + PARAM_ID_LEN <= 50, "the text and a name fit STATUSTEXT's 50 chars");

void status_post(fc_t *fc, uint8_t ev, uint8_t arg)
{
    if (fc->ev_n >= sizeof fc->ev_q) return;
    uint8_t at = (uint8_t)((fc->ev_head + fc->ev_n) % sizeof fc->ev_q);
    fc->ev_q[at] = ev;
    fc->ev_arg[at] = arg;
    fc->ev_n++;
}

uint8_t status_peek(const fc_t *fc, uint8_t *severity, char text[50])
{
    if (!fc->ev_n) return 0;
    uint8_t ev = fc->ev_q[fc->ev_head];
    const char *p = texts;
    for (uint8_t k = 0; k < ev; k++)
        while (ROM_U8(p++)) {}
    *severity = (uint8_t)(ROM_U8(p++) - '0');
    uint8_t n = 0;
    for (char c; (c = (char)ROM_U8(p)) != 0 && n < 50; p++) text[n++] = c;
    if (ev == EV_PARAM_RANGE) params_name(fc->ev_arg[fc->ev_head], text + n);
#if FW_BOARD_HAS_MPU6000
    if (ev == EV_THRUST_LOSS) { /* the motor, one digit */
        text[n++] = (char)('0' + fc->ev_arg[fc->ev_head] % 10);
        text[n] = ')';
    }
#endif
    return 1;
}

void status_pop(fc_t *fc)
{
    if (!fc->ev_n) return;
    fc->ev_head = (uint8_t)((fc->ev_head + 1) % sizeof fc->ev_q);
    fc->ev_n--;
}
