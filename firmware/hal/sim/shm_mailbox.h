/* The lockstep protocol's shared-memory transport: the same frames as over the pipes
 * (protocol/lockstep.md), in a mailbox both processes map. Each side spins briefly for the
 * other's answer (a round trip costs ~1 us instead of a pipe's ~30 us), then sleeps on a
 * futex, so an idle SIL at real-time pacing costs no CPU. The mailbox's fields, the spin
 * counts and the environment variable that names it are in protocol/lockstep.toml, generated
 * into protocol/generated/c/lockstep_layout.h (lockstep_mailbox_t; the plant side in Python
 * writes fw_spin at LOCKSTEP_MAILBOX_FW_SPIN_OFFSET). */
#ifndef SHM_MAILBOX_H
#define SHM_MAILBOX_H

#include "protocol/lockstep.h"

typedef lockstep_mailbox_t shm_mailbox_t;

#endif
