/* The host board as a process: the plant drives it over the lockstep protocol
 * (protocol/lockstep.md) on stdin/stdout. Only the framing lives here; the board itself
 * is host_board.c, shared with the in-process library. */
#include "hal/hal.h"
#include "host_board.h"
#include "../../../protocol/lockstep.h"
#include "../../src/generated/fw_config.h"
#include "shm_wait.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

_Static_assert(HOST_ADC_CHANNELS == LOCKSTEP_ADC_CHANNELS, "the board's ADC channels are the request's");
_Static_assert(HAL_MOTORS == LOCKSTEP_PWM_CHANNELS, "the board's PWM outputs are the reply's");

#define STR_(x) #x
#define STR(x) STR_(x)

static uint32_t seq;
static uint8_t reply_due;
/* transport: stdin/stdout frames, or the shared-memory mailbox when the plant hands one over */
static shm_mailbox_t *box;
static uint32_t box_seen;
static pid_t parent;

static void die(int status, const char *why)
{
    fprintf(stderr, "hexsil-fw: %s\n", why);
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

static void reply(uint16_t type, uint64_t wake, const uint8_t *data, uint16_t n)
{
    static uint8_t out[LOCKSTEP_REPLY_FRAME];
    const uint16_t *pwm = host_board_pwm();
    lockstep_reply_t r = {.magic = LOCKSTEP_MAGIC, .version = LOCKSTEP_VERSION, .type = type, .seq = seq,
                          .time_us = host_board_time(), .wake_us = wake, .n = n};
    for (int i = 0; i < LOCKSTEP_PWM_CHANNELS; i++) r.pulse[i] = pwm[i];
    lockstep_reply_pack(out, &r);
    if (n) memcpy(out + LOCKSTEP_REPLY_HEADER, data, n);
    send_frame(out, LOCKSTEP_REPLY_HEADER + (size_t)n);
}

static void error_reply(int status, const char *why)
{
    reply(LOCKSTEP_ERROR, 0, (const uint8_t *)why, (uint16_t)strlen(why));
    die(status, why);
}

static void parse_hello(const uint8_t *p, uint16_t n)
{
    char text[256];
    uint32_t baud = FW_DEFAULT_BAUD;
    uint8_t frame = FW_DEFAULT_FRAME_MODE;
    size_t len = n < sizeof text - 1 ? n : sizeof text - 1;
    memcpy(text, p, len);
    text[len] = 0;
    for (char *tok = strtok(text, " "); tok; tok = strtok(NULL, " ")) {
        if (strncmp(tok, "baud=", 5) == 0) {
            long b = strtol(tok + 5, NULL, 10);
            if (b < 1200 || b > 1000000) error_reply(LOCKSTEP_EXIT_VERSION, "HELLO: baud out of range 1200..1000000");
            baud = (uint32_t)b;
        } else if (strcmp(tok, "frame=x") == 0) {
            frame = 0;
        } else if (strcmp(tok, "frame=plus") == 0) {
            frame = 1;
        } /* unknown keys are ignored: newer plants may say more */
    }
    host_board_configure(baud, frame);
}

/* Read one request and hand its contents to the board; returns its type. */
static uint16_t next_request(void)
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
    if (q.magic != LOCKSTEP_MAGIC) error_reply(LOCKSTEP_EXIT_VERSION, "bad magic: not a lockstep frame");
    if (q.version != LOCKSTEP_VERSION) error_reply(LOCKSTEP_EXIT_VERSION, "lockstep version mismatch: firmware speaks " STR(LOCKSTEP_VERSION));
    uint16_t type = q.type;
    uint32_t s = q.seq;
    uint64_t t = q.time_us;
    uint16_t n = q.n;
    if (n > LOCKSTEP_MAX_BYTES) error_reply(LOCKSTEP_EXIT_SEQUENCE, "request payload too long");
    if (box == NULL) read_exact(pbuf, n);
    const uint16_t *adc = q.adc;
    if (type == LOCKSTEP_BYE) exit(0);
    if (type == LOCKSTEP_HELLO) {
        if (s != 0) error_reply(LOCKSTEP_EXIT_SEQUENCE, "HELLO must have seq 0");
        seq = 0;
        parse_hello(payload, n);
        host_board_input(t, adc, NULL, 0);
    } else if (type == LOCKSTEP_STEP) {
        if (s != seq + 1) {
            seq = s;
            error_reply(LOCKSTEP_EXIT_SEQUENCE, "frame lost or repeated (seq gap)");
        }
        seq = s;
        if (t < host_board_time()) error_reply(LOCKSTEP_EXIT_SEQUENCE, "time went back");
        host_board_input(t, adc, payload, n);
    } else {
        error_reply(LOCKSTEP_EXIT_SEQUENCE, "unknown request type");
    }
    return type;
}

void hal_init(void)
{
    const char *fd = getenv(LOCKSTEP_MAILBOX_ENV);
    if (fd != NULL) {
        void *m = mmap(NULL, sizeof(shm_mailbox_t), PROT_READ | PROT_WRITE, MAP_SHARED, atoi(fd), 0);
        if (m == MAP_FAILED) die(LOCKSTEP_EXIT_IO, "cannot map the lockstep mailbox");
        box = (shm_mailbox_t *)m;
        box_seen = 0; /* the mailbox starts zeroed: the first request is 1, maybe already there */
        parent = getppid();
    }
    if (next_request() != LOCKSTEP_HELLO) error_reply(LOCKSTEP_EXIT_SEQUENCE, "first request must be HELLO");
    reply(LOCKSTEP_HELLO_ACK, host_board_time(), NULL, 0);
}

void hal_wait(uint32_t wake_us)
{
    if (reply_due) { /* answer the STEP we ran to; the very first wait has none */
        static uint8_t tx[LOCKSTEP_MAX_BYTES];
        uint64_t wake;
        uint16_t n = host_board_output(wake_us, tx, sizeof tx, &wake);
        reply(LOCKSTEP_STEP_ACK, wake, tx, n);
    }
    next_request();
    reply_due = 1;
}
