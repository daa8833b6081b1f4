#include "hal/sim/lockstep_endpoint.h"
#include "generated/fw_config.h"
#include "shm_wait.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#define STR_(x) #x
#define STR(x) STR_(x)

static const char *name = "lockstep";
static uint32_t seq;
static uint64_t last_time;
static uint8_t hello_seen;
/* transport: stdin/stdout frames, or the shared-memory mailbox when the plant hands one over */
static shm_mailbox_t *box;
static uint32_t box_seen;
static pid_t parent;

static void die(int status, const char *why) __attribute__((noreturn));
static void die(int status, const char *why)
{
    fprintf(stderr, "%s: %s\n", name, why);
    exit(status);
}

static void read_exact(uint8_t *p, size_t n)
{
    while (n) {
        ssize_t r = read(0, p, n);
        if (r == 0) exit(0); /* the plant went away: nothing left to do */
        if (r < 0) die(LOCKSTEP_EXIT_IO, "read from the plant failed");
        p += r;
        n -= (size_t)r;
    }
}

static void write_exact(const uint8_t *p, size_t n)
{
    while (n) {
        ssize_t w = write(1, p, n);
        if (w <= 0) die(LOCKSTEP_EXIT_IO, "write to the plant failed");
        p += w;
        n -= (size_t)w;
    }
}

static void send_frame(const uint8_t *frame, size_t len)
{
    if (box == NULL) {
        write_exact(frame, len);
        return;
    }
    memcpy(box->rep, frame, len);
    box->rep_len = (uint32_t)len;
    shm_store(&box->rep_seq, box_seen);
    if (shm_load(&box->plant_sleeping)) shm_futex_wake(&box->rep_seq);
}

/* Wait for the next request in the mailbox; returns it (header and payload). */
static const uint8_t *wait_box(void)
{
    for (long i = 0;; i++) {
        uint32_t s = shm_load(&box->req_seq);
        if (s != box_seen) {
            box_seen = s;
            return box->req;
        }
        if (i >= (long)shm_load(&box->fw_spin)) { /* a paced plant asks for none: it sleeps anyway */
            shm_futex_nap(&box->req_seq, s, &box->fw_sleeping);
            if (getppid() != parent) exit(0); /* the plant went away */
        }
    }
}

void lockstep_open(const char *who)
{
    name = who;
    const char *fd = getenv(LOCKSTEP_MAILBOX_ENV);
    if (fd != NULL) {
        void *m = mmap(NULL, sizeof(shm_mailbox_t), PROT_READ | PROT_WRITE, MAP_SHARED, atoi(fd), 0);
        if (m == MAP_FAILED) die(LOCKSTEP_EXIT_IO, "cannot map the lockstep mailbox");
        box = (shm_mailbox_t *)m;
        box_seen = 0; /* the mailbox starts zeroed: the first request is 1, maybe already there */
        parent = getppid();
    }
}

void lockstep_reply(uint16_t type, uint64_t time_us, uint64_t wake_us, const lockstep_out_t *o,
                    const uint8_t *data, uint16_t n)
{
    static uint8_t out[LOCKSTEP_REPLY_FRAME];
    static const lockstep_out_t none;
    lockstep_reply_t r = {.magic = LOCKSTEP_MAGIC, .version = LOCKSTEP_VERSION, .type = type, .seq = seq,
                          .time_us = time_us, .wake_us = wake_us, .n = n};
    lockstep_reply_pack(out, &r);
    lockstep_out_pack(out + LOCKSTEP_OUT_AT, o ? o : &none);
    if (n) memcpy(out + LOCKSTEP_REPLY_HEADER, data, n);
    send_frame(out, LOCKSTEP_REPLY_HEADER + (size_t)n);
}

void lockstep_fail(int status, const char *why)
{
    lockstep_reply(LOCKSTEP_ERROR, last_time, 0, NULL, (const uint8_t *)why, (uint16_t)strlen(why));
    die(status, why);
}

void lockstep_next(lockstep_request_in_t *in)
{
    static uint8_t hbuf[LOCKSTEP_REQ_HEADER];
    static uint8_t pbuf[LOCKSTEP_MAX_BYTES];
    const uint8_t *h = hbuf, *payload = pbuf;
    if (box != NULL) {
        h = wait_box();
        payload = h + LOCKSTEP_REQ_HEADER;
    } else {
        read_exact(hbuf, sizeof hbuf);
    }
    lockstep_request_t q;
    lockstep_request_unpack(h, &q);
    if (q.magic != LOCKSTEP_MAGIC) lockstep_fail(LOCKSTEP_EXIT_VERSION, "bad magic: not a lockstep frame");
    if (q.version != LOCKSTEP_VERSION)
        lockstep_fail(LOCKSTEP_EXIT_VERSION, "lockstep version mismatch: firmware speaks " STR(LOCKSTEP_VERSION));
    if (q.n > LOCKSTEP_MAX_BYTES) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "request payload too long");
    if (box == NULL) read_exact(pbuf, q.n);
    if (q.type == LOCKSTEP_BYE) exit(0);
    in->type = q.type;
    in->time_us = q.time_us;
    lockstep_sense_unpack(h + LOCKSTEP_SENSE_AT, &in->sense);
    in->data = payload;
    in->n = q.n;
    if (q.type == LOCKSTEP_HELLO) {
        if (q.seq != 0) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "HELLO must have seq 0");
        if (hello_seen) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "a second HELLO: a physics reset needs a new process");
        seq = 0;
        hello_seen = 1;
        last_time = q.time_us;
        const char *why = lockstep_hello_parse(&in->hello, payload, q.n);
        if (why) lockstep_fail(LOCKSTEP_EXIT_VERSION, why);
        in->n = 0;
    } else if (q.type == LOCKSTEP_STEP || q.type == LOCKSTEP_REBOOT) {
        if (!hello_seen) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "first request must be HELLO");
        if (q.seq != seq + 1) {
            seq = q.seq;
            lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "frame lost or repeated (seq gap)");
        }
        seq = q.seq;
        if (q.time_us < last_time) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "time went back");
        last_time = q.time_us;
    } else {
        if (!hello_seen) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "first request must be HELLO");
        lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "unknown request type");
    }
}
