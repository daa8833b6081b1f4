/* Touchdown: is the craft standing on the ground? The accelerometer reads more than the
 * thrust model explains (the ground pushes back) by FW_TOUCHDOWN_MARGIN_X16 for FW_TOUCHDOWN_MS.
 * The model is trimmed to the hover the craft has flown (vertical.h), so a descent on the ground
 * (its collective under the trim) shows it. Judged only in a descent (8 held, the failsafe): a
 * hover or a gust must not take the collective to idle in the air. Once detected it holds until
 * the pilot ascends again. Runs every tick; the failsafe, the lock rule ("no lock in flight
 * unless landed") and the vertical law (idle once down) read fc->landed. */
#ifndef TOUCHDOWN_H
#define TOUCHDOWN_H

#include "fc.h"

void touchdown_step(fc_t *fc);

#endif
