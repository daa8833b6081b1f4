/* The lockstep protocol's shared-memory transport: the same frames as over the pipes
 * (protocol/lockstep.md), in a mailbox both processes map. Each side spins briefly for the
 * other's answer (a round trip costs ~1 us instead of a pipe's ~30 us), then sleeps on a
 * futex, so an idle SIL at real-time pacing costs no CPU. */
#ifndef SHM_MAILBOX_H
#define SHM_MAILBOX_H

#include <stddef.h>
#include <stdint.h>
#include "../../../protocol/lockstep.h"

#define SHM_MAILBOX_ENV "HEXSIL_LOCKSTEP_SHM_FD"
/* Spins before a side naps on its futex. The firmware waits through the plant's physics and
 * Python between exchanges, so it spins longer (a few hundred us): a nap costs a wake-up of
 * ~50 us on a VM. The plant waits only for the firmware's ~1 us of work. */
#define SHM_PLANT_SPIN 20000
#define SHM_FW_SPIN 400000   /* what the plant asks for when it runs as fast as it can */

typedef struct {
    uint32_t req_seq;        /* plant -> firmware: bumped after a request is written */
    uint32_t rep_seq;        /* firmware -> plant: set to req_seq after a reply is written */
    uint32_t fw_sleeping;    /* the firmware sleeps on req_seq */
    uint32_t plant_sleeping; /* the plant sleeps on rep_seq */
    uint32_t req_len, rep_len;
    uint32_t fw_spin;        /* set by the plant: spins before the firmware naps (0: nap at once) */
    uint8_t pad[36];
    uint8_t req[LOCKSTEP_REQ_HEADER + LOCKSTEP_MAX_BYTES];
    uint8_t rep[LOCKSTEP_REPLY_HEADER + LOCKSTEP_MAX_BYTES];
} shm_mailbox_t;

/* sil/lockstep.py writes fw_spin at this offset */
_Static_assert(offsetof(shm_mailbox_t, fw_spin) == 24, "fw_spin moved: update SHM_FW_SPIN_OFFSET");

#endif
