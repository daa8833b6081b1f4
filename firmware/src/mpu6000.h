/* The MPU-6000 driver (gyro board): portable, over hal.h's SPI door, stepped from the fast loop.
 *  - Bring-up, one step a tick, never in app_init (the host runs a tick at once, the AVR over
 *    ~2 ms: only ticks keep the two alike): the power-on wait, WHO_AM_I (0x68), DEVICE_RESET,
 *    SIGNAL_PATH_RESET, then PLL clock, I2C_IF_DIS and the configuration below, each register
 *    written at 1 MHz SCK and read back (register map RM-MPU-6000A rev. 4.2 sec. 4.28-4.30:
 *    every register at <= 1 MHz; the sequence for SPI in 4.28's note).
 *  - Then every tick a 14-byte burst from ACCEL_XOUT_H (0x3B) at 8 MHz (sensor registers up to
 *    20 MHz): one sampling instant, as the burst reads the user-facing copy (sec. 4.17).
 *  - Failures, reported (STATUSTEXT, SYS_STATUS health) and refusing the unlock: WHO_AM_I
 *    wrong (a missing part reads 0xFF), a register that does not read back, bursts of all 0x00
 *    or all 0xFF (a dead part), a sample frozen for MPU_FROZEN_READS reads. */
#ifndef MPU6000_H
#define MPU6000_H

#include "fc.h"

#if FW_BOARD_HAS_MPU6000
/* The configuration (register map sec. 4.2-4.5): firmware/config.toml [gyro_board] says which and
 * why; fw_config.h gives the registers' bytes (FW_MPU_SMPLRT_DIV, _CONFIG, _GYRO_CONFIG,
 * _ACCEL_CONFIG, _PWR_MGMT_1) and the LSB sizes (FW_MPU_GYRO_LSB_PER_DPS_X10, _ACCEL_LSB_PER_G). */
#define MPU_FROZEN_READS 40   /* 100 ms of bursts all alike: the noise alone never does that */
/* Dead bursts (all 0x00 or all 0xFF) counted leakily: +MPU_BAD_STEP each, -1 for a good one; the
 * part has failed at MPU_BAD_STEP x MPU_DEAD_READS (8 in a row, or a part dead most of the time:
 * one that comes back between its dead bursts is no better). Ready needs the count at 0. */
#define MPU_DEAD_READS 8
#define MPU_BAD_STEP 4

enum { MPU_FAIL_NONE, MPU_FAIL_WHOAMI, MPU_FAIL_CONFIG, MPU_FAIL_DEAD, MPU_FAIL_FROZEN };

void mpu6000_init(fc_t *fc);   /* app_init: the state only, no bus */
void mpu6000_step(fc_t *fc);   /* the fast loop: a bring-up step, or the burst */
uint8_t mpu6000_ready(const fc_t *fc);   /* configured, a good sample in fc->mpu.raw */
uint8_t mpu6000_failed(const fc_t *fc);
/* still coming up (the start-up waits, the probe, the configuration): not yet in use */
uint8_t mpu6000_starting(const fc_t *fc);
#endif

#endif
