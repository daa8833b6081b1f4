/* Link-loss failsafe, timed in simulated time:
 *  - no valid command, heartbeat or raw key for FW_LINK_TIMEOUT_MS while flying: level the
 *    craft (keys released) and fly the collective FW_DESCENT_DELTA_RPM below hover;
 *  - lock once the accelerometer says it is on the ground (|f_z| above what the thrust
 *    alone explains, for FW_TOUCHDOWN_MS), or after FW_FS_LOCK_TIMEOUT_MS regardless;
 *  - link loss before flying (ESC start, standby, takeoff) locks at once;
 *  - the link coming back ends the descent and gives control back to the pilot.
 * The link is the MAVLink one: it arms once a ground station's frame has been received.
 * The paper's keypad sends nothing between presses, so its silence cannot mean link loss;
 * a craft flown from raw keypad bytes alone has no link-loss failsafe. */
#ifndef FAILSAFE_H
#define FAILSAFE_H

#include "fc.h"

void failsafe_step(fc_t *fc);

#endif
