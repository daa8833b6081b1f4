/* Touchdown: is the craft standing on the ground? The accelerometer reads more than the
 * thrust alone explains (the ground pushes back) by FW_TOUCHDOWN_MARGIN_X16 for
 * FW_TOUCHDOWN_MS; that needs a collective below hover (descending, or the failsafe's
 * descent). Once detected it holds until the pilot ascends again. Runs every tick; the
 * failsafe and the lock rule ("no lock in flight unless landed") read fc->landed. */
#ifndef TOUCHDOWN_H
#define TOUCHDOWN_H

#include "fc.h"

void touchdown_step(fc_t *fc);

#endif
