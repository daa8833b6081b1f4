/* Touchdown: is the craft standing on the ground? The accelerometer reads more than the
 * thrust model explains (the ground pushes back) by FW_TOUCHDOWN_MARGIN_X16, for FW_TOUCHDOWN_MS
 * in a descent (8 held, the failsafe) and for the longer FW_GROUND_MS in every other flying tick
 * (a hands-off hold that sank unseen, a paper-mode hover, a takeoff that never left), so a craft
 * resting on the ground is seen as landed whatever the vertical mode. The model is trimmed to the
 * hover the craft has flown (vertical.h), and the trim stops learning while a touchdown is
 * suspected (touchdown_ticks), so the ground cannot be learned away. While it is suspected in a
 * descent the collective stays at the fallback's push (vertical.c): a contact is never answered
 * by a lift. Once detected it holds until the pilot ascends again, and the collective is idle in
 * every mode (app.c). Runs every tick; the failsafe, the lock rule ("no lock in flight unless
 * landed") and the vertical law read fc->landed. */
#ifndef TOUCHDOWN_H
#define TOUCHDOWN_H

#include "fc.h"

void touchdown_step(fc_t *fc);

#endif
