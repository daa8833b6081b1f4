/* The board's sensors as one whole: which board the firmware sits on (the strap, at start), the
 * SPI parts' drivers (mpu6000.h, ms5611.h), what SYS_STATUS says of them, and whether they let
 * an unlock through. A missing or failed part is reported, not flown: the unlock is refused
 * (arming.c), the motors never stop for it in flight (DESIGN.md's safety rules). */
#ifndef SENSORS_H
#define SENSORS_H

#include "fc.h"

void sensors_init(fc_t *fc);       /* app_init: the strap (a pin, not a part), the drivers' state */
/* 0: the sensors let an unlock through; else the STATUSTEXT event that says why not */
uint8_t sensors_unlock_refusal(const fc_t *fc);
#if FW_BOARD_HAS_SPI
/* the fast loop's part: the MPU-6000's step (on the paper's board nothing, not even a call) */
void sensors_fast(fc_t *fc);
/* SYS_STATUS's onboard_control_sensors_present, _enabled, _health (telemetry.c; the paper's
 * board keeps its constants there) */
void sensors_sys_status(const fc_t *fc, uint32_t *present, uint32_t *enabled, uint32_t *health);
#else
static inline void sensors_fast(fc_t *fc) { (void)fc; }
#endif

#endif
