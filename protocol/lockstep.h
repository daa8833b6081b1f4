/* The lockstep protocol's C definitions: constants, frame layout, header pack/unpack and the
 * shared-memory mailbox, all generated from protocol/lockstep.toml (the one definition; what
 * it means: protocol/lockstep.md). Python reads the same file through
 * hexsil.protocol.generated.lockstep_layout. */
#ifndef LOCKSTEP_H
#define LOCKSTEP_H

#include "generated/c/lockstep_layout.h"

#endif
