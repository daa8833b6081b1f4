/* Events told to the ground as STATUSTEXT: a short queue of event codes (4), the texts in
 * flash. telemetry.c sends one when the budget has room to spare (it never delays the
 * periodic messages); a full queue drops the newest. */
#ifndef STATUSTEXT_H
#define STATUSTEXT_H

#include "fc.h"

enum {
    EV_UNLOCK,            /* an unlock went through: ESC start, level calibration */
    EV_CALIBRATED,        /* the level calibration passed: motor standby */
    EV_LEVEL_REFUSED,     /* ...or refused the unlock: locked again */
    EV_UNLOCK_ASCEND,     /* unlock refused: the ascend input is held */
    EV_UNLOCK_CLOCK,      /* unlock refused: the clock self-check failed */
    EV_LOCKED,            /* locked on request (on the ground, or after touchdown) */
    EV_LOCK_FORCED,       /* locked in flight: the force code, or the keypad's emergency stop */
    EV_LOCK_REFUSED,      /* lock refused in flight */
    EV_FS_DESCENT,        /* link lost in flight: the failsafe's descent */
    EV_FS_GROUND,         /* link lost with the motors on the ground: locked */
    EV_FS_LANDED,         /* the failsafe's descent touched down: locked */
    EV_FS_CLEARED,        /* the link came back during the descent */
    EV_CRASH_IMPACT,      /* the crash check stopped the motors (crash.h) */
    EV_CRASH_TIPPED,
    EV_CLOCK_MISMATCH,    /* at start: the clock self-check failed */
    EV_PARAM_RANGE,       /* a PARAM_SET out of range (arg: the parameter) */
    EV_MOTOR_TEST_REFUSED,/* MAV_CMD_DO_MOTOR_TEST while not locked on the ground */
    EV_MOTOR_TEST_NONE,   /* ...locked: the motor test is not built */
    EV_REBOOT_REFUSED,    /* MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN while unlocked, without the force code */
    EV_BOARD_MISMATCH,    /* the strap names another board than the build's (at start, and at each unlock refused) */
    EV_UNLOCK_SENSORS,    /* unlock refused: a sensor failed, or is still coming up (sensors.h) */
#if FW_BOARD_HAS_MPU6000
    EV_MPU_WHOAMI,        /* in MPU_FAIL_* order (mpu6000.h): WHO_AM_I wrong, no part */
    EV_MPU_CONFIG,        /* a configuration register did not read back */
    EV_MPU_DEAD,          /* bursts of all 0x00 or 0xFF */
    EV_MPU_FROZEN,        /* the same sample, read after read */
    EV_PREARM_GYRO_CAL,   /* unlock refused: the gyro's boot calibration is not done (keep the craft still; ahrs.h) */
    EV_PREARM_AHRS,       /* unlock refused: the attitude estimate has not settled */
    EV_PREARM_TCAL,       /* unlock refused: the gyro's temperature calibration is learning */
    EV_TCAL_START,        /* MAV_CMD_PREFLIGHT_CALIBRATION param1 3 accepted: learning as the board warms */
    EV_TCAL_DONE,         /* ...learnt: INS_TCAL1_GYR1_* set and stored */
    EV_TCAL_FAILED,       /* ...given up: the board did not warm enough, or the slope is out of range */
    EV_THRUST_LOSS,       /* a motor lost (motor_loss.h; arg: the motor, 1..6) */
#endif
#if FW_BOARD_HAS_MS5611
    EV_BARO_PROM,         /* in BARO_FAIL_* order (ms5611.h): a PROM of all 0 or all 1, no part */
    EV_BARO_CRC,          /* the PROM's CRC-4 is wrong */
    EV_BARO_DEAD,         /* no conversion results */
    EV_BARO_FROZEN,       /* the same pressure count, read after read */
#endif
    EV_COUNT
};

void status_post(fc_t *fc, uint8_t ev, uint8_t arg);
/* The next event's STATUSTEXT: its severity, and its text into text (50 chars, zeroed by the
 * caller); 0 when none waits. */
uint8_t status_peek(const fc_t *fc, uint8_t *severity, char text[50]);
void status_pop(fc_t *fc);

#endif
