#include "hal/sim/lockstep_endpoint.h"
#include "generated/fw_config.h"
#include "shm_wait.h"
#include <stdio.h>
#include <stdlib.h>
#include <ctype.h>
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

void lockstep_reply(uint16_t type, uint64_t time_us, uint64_t wake_us, const uint16_t pulse[LOCKSTEP_PWM_CHANNELS],
                    const uint8_t *data, uint16_t n)
{
    static uint8_t out[LOCKSTEP_REPLY_FRAME];
    lockstep_reply_t r = {.magic = LOCKSTEP_MAGIC, .version = LOCKSTEP_VERSION, .type = type, .seq = seq,
                          .time_us = time_us, .wake_us = wake_us, .n = n};
    for (int i = 0; i < LOCKSTEP_PWM_CHANNELS; i++) r.pulse[i] = pulse ? pulse[i] : 0;
    lockstep_reply_pack(out, &r);
    if (n) memcpy(out + LOCKSTEP_REPLY_HEADER, data, n);
    send_frame(out, LOCKSTEP_REPLY_HEADER + (size_t)n);
}

void lockstep_fail(int status, const char *why)
{
    lockstep_reply(LOCKSTEP_ERROR, last_time, 0, NULL, (const uint8_t *)why, (uint16_t)strlen(why));
    die(status, why);
}

/* A mode's token, key=name: the name's code (its place in names, as protocol/setting_mode.py
 * numbers them) into *mode; another key or an unknown name leaves *mode alone */
static void mode_token(const char *tok, const char *key, const char *const names[2], uint8_t *mode)
{
    size_t k = strlen(key);
    if (strncmp(tok, key, k) != 0 || tok[k] != '=') return;
    for (uint8_t code = 0; code < 2; code++)
        if (strcmp(tok + k + 1, names[code]) == 0) *mode = code;
}

static void parse_hello(lockstep_request_in_t *in, const uint8_t *p, uint16_t n)
{
    static const char *const frames[2] = {"x", "plus"}, *const verts[2] = {"rate", "paper"};
    char text[256];
    size_t len = n < sizeof text - 1 ? n : sizeof text - 1;
    memcpy(text, p, len);
    text[len] = 0;
    in->baud = FW_DEFAULT_BAUD;
    in->frame_mode = FW_DEFAULT_FRAME_MODE;
    in->vert_mode = FW_DEFAULT_VERT_MODE;
    in->params_n = 0;
    for (char *tok = strtok(text, " "); tok; tok = strtok(NULL, " ")) {
        if (strncmp(tok, "baud=", 5) == 0) {
            long b = strtol(tok + 5, NULL, 10);
            if (b < 1200 || b > 1000000) lockstep_fail(LOCKSTEP_EXIT_VERSION, "HELLO: baud out of range 1200..1000000");
            in->baud = (uint32_t)b;
        } else if (strncmp(tok, "params=", 7) == 0) {
            const char *h = tok + 7;
            size_t digits = strlen(h);
            if (digits % 2 || digits / 2 > LOCKSTEP_PARAMS_MAX) lockstep_fail(LOCKSTEP_EXIT_VERSION, "HELLO: params= wants up to 64 bytes in hex");
            for (size_t i = 0; i < digits / 2; i++) {
                char pair[3] = {h[2 * i], h[2 * i + 1], 0}, *end;
                unsigned long v = strtoul(pair, &end, 16);
                if (*end || !isxdigit((unsigned char)pair[0])) lockstep_fail(LOCKSTEP_EXIT_VERSION, "HELLO: params= wants hex digits");
                in->params[i] = (uint8_t)v;
            }
            in->params_n = (uint8_t)(digits / 2);
        } else { /* unknown keys and values are ignored: newer plants may say more */
            mode_token(tok, "frame", frames, &in->frame_mode);
            mode_token(tok, "vert", verts, &in->vert_mode);
        }
    }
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
    memcpy(in->adc, q.adc, sizeof in->adc);
    in->data = payload;
    in->n = q.n;
    if (q.type == LOCKSTEP_HELLO) {
        if (q.seq != 0) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "HELLO must have seq 0");
        if (hello_seen) lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "a second HELLO: a physics reset needs a new process");
        seq = 0;
        hello_seen = 1;
        last_time = q.time_us;
        parse_hello(in, payload, q.n);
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
