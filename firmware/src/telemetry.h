/* Telemetry, scheduled to fit the UART: a rate table scaled to the configured baud at start,
 * and a byte budget (token bucket) that the scheduler never overdraws. It only ever writes
 * what fits in the TX ring, so it never blocks the control loop. */
#ifndef TELEMETRY_H
#define TELEMETRY_H

#include "fc.h"

void telemetry_init(fc_t *fc, uint32_t baud);
/* The telemetry task (tasks.c): the credit, the periodic messages' countdowns, and one frame a
 * call at most: a COMMAND_ACK, else the first periodic message due that fits, else with
 * nothing periodic due one on demand (STATUSTEXT, PARAM_VALUE, AUTOPILOT_VERSION). */
void telemetry_tick(fc_t *fc);
/* The rate divisor chosen for this baud (1 = full rates). */
uint8_t telemetry_rate_divisor(void);
/* MAV_CMD_REQUEST_MESSAGE for a periodic message: send it once, next. 0: not one of them. */
uint8_t telemetry_request(uint32_t msgid);
/* MAV_CMD_SET_MESSAGE_INTERVAL: a MAV_RESULT. -1 off, 0 the default, else the interval in us,
 * never faster than the rate fitted to the baud (asked faster, it gets that rate); the
 * heartbeat stays at 1 Hz. Not one of the periodic messages: UNSUPPORTED. */
uint8_t telemetry_set_interval(uint32_t msgid, float interval_us);

#endif
