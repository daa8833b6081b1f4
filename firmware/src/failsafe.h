/* The ground-link failsafe, as a state machine (ArduPilot's GCS failsafe), in simulated time:
 *
 *   NONE --link lost, flying--------------> DESCENDING   level (keys released), the vertical
 *   NONE --link lost, motors on the ground-> LOCKED        law's descent (vertical.h); a held craft
 *                                                          FW_DESCENT_DELTA_RPM below hover
 *   DESCENDING --link back----------------> NONE          the pilot has control again
 *   DESCENDING --touchdown (fc->landed)---> LOCKED        motors stop only on the ground (or on
 *                                                         a crash, which sets fc->landed: crash.h)
 *   LOCKED --unlocked again---------------> NONE
 *
 * FS_GCS_ENABLE (the parameter) chooses the flying branch: 1 or 5 (ArduPilot's "always land")
 * descend as above; 0 does nothing in flight (the pilot's keys expire, the height holds: the pilot
 * has the craft back when the link is). Whatever its value, motors spinning on the ground are
 * locked, a descent begun goes on to its touchdown, and nothing stops the motors in the air.
 *
 * "Link lost": no valid MAVLink frame for FS_GCS_TIMEOUT (the parameter, params.h: 5 s by
 * default, 1..60 s; fc->fs_timeout_us). It arms once a ground station's frame has been received: the
 * paper's keypad sends nothing between key runs, so its silence cannot mean link loss, and a
 * craft flown from raw keypad bytes alone has no link-loss failsafe. No timer ever stops the
 * motors in the air: a descent that never touches down goes on descending. */
#ifndef FAILSAFE_H
#define FAILSAFE_H

#include "fc.h"

void failsafe_step(fc_t *fc);

#endif
