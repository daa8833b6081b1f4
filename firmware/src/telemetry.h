/* Telemetry, scheduled to fit the UART: a rate table scaled to the configured baud at start,
 * and a byte budget (token bucket) that the scheduler never overdraws. It only ever writes
 * what fits in the TX ring, so it never blocks the control loop. */
#ifndef TELEMETRY_H
#define TELEMETRY_H

#include "fc.h"

void telemetry_init(fc_t *fc, uint32_t baud);
void telemetry_tick(fc_t *fc);
/* The rate divisor chosen for this baud (1 = full rates). */
uint8_t telemetry_rate_divisor(void);

#endif
