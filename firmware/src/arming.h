/* Unlock, ESC start, standby, takeoff, flying, lock (paper sec. 5.1). */
#ifndef ARMING_H
#define ARMING_H

#include "fc.h"

/* Returns a MAV_RESULT: unlock is refused while the collective input is above minimum. */
uint8_t arming_request(fc_t *fc, uint8_t unlock);
void arming_toggle(fc_t *fc);
void arming_lock(fc_t *fc);
void arming_step(fc_t *fc);

#endif
