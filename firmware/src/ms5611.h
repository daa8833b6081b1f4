/* The MS5611 driver (gyro board): portable, over hal.h's SPI door, a task of the scheduler
 * (tasks.c: first after the fast loop, every FW_BARO_EVERY_TICKS ticks). MS5611-01BA03 datasheet:
 *  - a call's work: the RESET (0x1E; 2.8 ms to reload the PROM), then the PROM (0xA0-0xAE, eight
 *    words), then AN520's CRC-4 over it, then the D2/D1 cycle: each call reads the ADC (0x00) of the
 *    conversion started by the call before and starts the next, read then command in the same
 *    call, so every conversion has the call period (10 ms) against its 9.04 ms maximum;
 *  - the OSR: firmware/config.toml [gyro_board] baro_osr (4096) says which and why; fw_config.h
 *    gives its commands (FW_BARO_CMD_D1, _D2: 0x48, 0x58), its maximum conversion time and the
 *    call period (FW_BARO_EVERY_TICKS: the conversion or the reset's 2.8 ms, + 0.9 ms, in ticks);
 *  - D2 gives TEMP, OFF and SENS (ms5611_calc.h); the D1 after it the pressure: the 64-bit work
 *    split over the two calls, so neither carries it all;
 *  - failures, reported and refusing the unlock: a PROM of all 0x0000 / 0xFFFF (no part) or a bad
 *    CRC after BARO_RESETS resets, BARO_DEAD_READS ADC reads in a row of 0 (the part returns 0
 *    for a read with no finished conversion) or 0xFFFFFF (MISO undriven). */
#ifndef MS5611_H
#define MS5611_H

#include "fc.h"

#if FW_BOARD_HAS_MS5611
#define BARO_RESETS 3
/* zero reads counted leakily as the MPU-6000's dead bursts (mpu6000.h): +BARO_BAD_STEP each, -1 a
 * good one, failed at BARO_BAD_STEP x BARO_DEAD_READS; ready needs the count at 0 */
#define BARO_DEAD_READS 5
#define BARO_BAD_STEP 4

enum { BARO_FAIL_NONE, BARO_FAIL_PROM, BARO_FAIL_CRC, BARO_FAIL_DEAD, BARO_FAIL_FROZEN };
/* D1 (the pressure's raw count) the same this many reads in a row: a frozen part. A live one's
 * noise at OSR 4096 (about 1.2 Pa rms, some 60 counts) never repeats a count for long. */
#define BARO_FROZEN_READS 25

void ms5611_init(fc_t *fc);         /* app_init: the state only, no bus */
void ms5611_task(fc_t *fc);         /* the scheduler's task */
uint8_t ms5611_ready(const fc_t *fc);
uint8_t ms5611_failed(const fc_t *fc);
/* still coming up (the reset, the PROM, the first pressure): not yet in use */
uint8_t ms5611_starting(const fc_t *fc);
#endif

#endif
