/* The firmware's end of the lockstep protocol (protocol/lockstep.md): reading and checking
 * requests, writing replies, on stdin/stdout or the shared-memory mailbox. One implementation
 * for both boards that speak it: the host HAL (hal_host.c) and the emulated AT90CAN128
 * (firmware/emulator/board.c), so the plant cannot tell them apart. */
#ifndef LOCKSTEP_ENDPOINT_H
#define LOCKSTEP_ENDPOINT_H

#include <stdint.h>
#include "protocol/lockstep.h"
#include "hal/sim/lockstep_hello.h"

typedef struct {
    uint16_t type;                      /* LOCKSTEP_HELLO, _STEP or _REBOOT (BYE and EOF exit 0) */
    uint64_t time_us;
    lockstep_sense_t sense;             /* what the board's sensors give: ADC counts, the parts' words */
    const uint8_t *data;                /* STEP: received UART bytes (valid until the next call) */
    uint16_t n;
    lockstep_hello_t hello;             /* HELLO: its key=value pairs (lockstep_hello.h) */
} lockstep_request_in_t;

/* Map the mailbox if the plant handed one over (else frames go over stdin/stdout). `who`
 * prefixes diagnostics on stderr. */
void lockstep_open(const char *who);
/* The next request, checked: magic, version, seq, time order, size; HELLO first. A bad one
 * gets an ERROR reply and exits with the protocol's status. */
void lockstep_next(lockstep_request_in_t *in);
/* out: the pulses and the parts' configuration (NULL: none, zeros) */
void lockstep_reply(uint16_t type, uint64_t time_us, uint64_t wake_us, const lockstep_out_t *out,
                    const uint8_t *data, uint16_t n);
/* An ERROR reply with this reason, then exit(status). */
void lockstep_fail(int status, const char *why) __attribute__((noreturn));

#endif
