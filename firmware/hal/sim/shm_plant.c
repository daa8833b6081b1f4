/* The plant's side of the shared-memory lockstep transport, as a small library the SIL calls
 * through ctypes and from its compiled loop. step() has the in-process fw_step's signature,
 * so the compiled loop drives a firmware process exactly as it drives the library. */
#include "shm_wait.h"
#include <poll.h>
#include <string.h>

typedef struct {
    shm_mailbox_t *box;
    int alive_fd;       /* the child's stdout: POLLHUP when it dies */
    uint32_t seq;        /* mailbox exchanges */
    uint32_t proto_seq;  /* the lockstep frame counter: HELLO 0, then STEPs 1, 2, ... */
    double timeout_s;
    int error;          /* 0 ok, else LOCKSTEP_PLANTSIDE_DIED, _HUNG or _BROKE (protocol/lockstep.toml) */
    int bad_field;      /* with _BROKE: what was wrong, one of LOCKSTEP_PLANTSIDE_BAD_* */
} shm_ctx_t;

static shm_ctx_t *current;

/* Exported API */
void shm_select(shm_ctx_t *ctx);
int shm_exchange(shm_ctx_t *ctx, const uint8_t *req, uint32_t len, uint8_t *rep, uint32_t max);
uint64_t shm_step(uint64_t time_us, const uint8_t sense[LOCKSTEP_SENSE_BYTES], const uint8_t *rx, uint16_t n_rx,
                  uint8_t out[LOCKSTEP_OUT_BYTES], uint8_t *tx, uint16_t tx_max, uint16_t *n_tx);
int shm_error(shm_ctx_t *ctx);
int shm_bad_field(shm_ctx_t *ctx);
uint32_t shm_proto_seq(shm_ctx_t *ctx);
uint32_t shm_take_seq(shm_ctx_t *ctx);
uint32_t shm_ctx_size(void);
void shm_init(shm_ctx_t *ctx, void *box, int alive_fd, double timeout_s);
void shm_post(shm_ctx_t *ctx, const uint8_t *req, uint32_t len);

uint32_t shm_ctx_size(void) { return sizeof(shm_ctx_t); }

void shm_init(shm_ctx_t *ctx, void *box, int alive_fd, double timeout_s)
{
    memset(ctx, 0, sizeof *ctx);
    ctx->box = (shm_mailbox_t *)box;
    ctx->alive_fd = alive_fd;
    ctx->timeout_s = timeout_s;
}

void shm_select(shm_ctx_t *ctx) { current = ctx; }
int shm_error(shm_ctx_t *ctx) { return ctx->error; }
int shm_bad_field(shm_ctx_t *ctx) { return ctx->bad_field; }

static uint64_t broke(shm_ctx_t *ctx, int field)
{
    ctx->error = LOCKSTEP_PLANTSIDE_BROKE;
    ctx->bad_field = field;
    return UINT64_MAX;
}
uint32_t shm_proto_seq(shm_ctx_t *ctx) { return ctx->proto_seq; }
/* The next frame counter, for a request the plant sends through shm_exchange (REBOOT): the
 * STEPs after it go on from there. */
uint32_t shm_take_seq(shm_ctx_t *ctx) { return ++ctx->proto_seq; }

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int child_dead(int fd)
{
    struct pollfd p = {fd, POLLIN, 0};
    return poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR));
}

/* Publish a request that gets no reply (BYE). */
void shm_post(shm_ctx_t *ctx, const uint8_t *req, uint32_t len)
{
    shm_mailbox_t *b = ctx->box;
    memcpy(b->req, req, len);
    b->req_len = len;
    shm_store(&b->req_seq, ++ctx->seq);
    shm_futex_wake(&b->req_seq);
}

/* Publish a request and wait for its reply; returns the reply's length, or -1 (ctx->error). */
int shm_exchange(shm_ctx_t *ctx, const uint8_t *req, uint32_t len, uint8_t *rep, uint32_t max)
{
    shm_mailbox_t *b = ctx->box;
    uint32_t seq = ++ctx->seq;
    memcpy(b->req, req, len);
    b->req_len = len;
    shm_store(&b->req_seq, seq);
    if (shm_load(&b->fw_sleeping)) shm_futex_wake(&b->req_seq);
    for (long i = 0; i < LOCKSTEP_MAILBOX_PLANT_SPIN; i++)
        if (shm_load(&b->rep_seq) == seq) goto got;
    double deadline = now_s() + ctx->timeout_s;
    while (shm_load(&b->rep_seq) != seq) {
        uint32_t old = shm_load(&b->rep_seq);
        if (old == seq) break;
        shm_futex_nap(&b->rep_seq, old, &b->plant_sleeping);
        if (shm_load(&b->rep_seq) == seq) break;
        if (child_dead(ctx->alive_fd)) { ctx->error = LOCKSTEP_PLANTSIDE_DIED; return -1; }
        if (now_s() > deadline) { ctx->error = LOCKSTEP_PLANTSIDE_HUNG; return -1; }
    }
got:
    if (b->rep_len > max) { broke(ctx, LOCKSTEP_PLANTSIDE_BAD_SIZE); return -1; }
    memcpy(rep, b->rep, b->rep_len);
    return (int)b->rep_len;
}


/* One STEP for the current context (shm_select); UINT64_MAX on failure (see shm_error). */
uint64_t shm_step(uint64_t time_us, const uint8_t sense[LOCKSTEP_SENSE_BYTES], const uint8_t *rx, uint16_t n_rx,
                  uint8_t out[LOCKSTEP_OUT_BYTES], uint8_t *tx, uint16_t tx_max, uint16_t *n_tx)
{
    static uint8_t req[LOCKSTEP_REQ_FRAME];
    static uint8_t rep[LOCKSTEP_REPLY_FRAME];
    shm_ctx_t *ctx = current;
    if (ctx == NULL) return UINT64_MAX; /* nobody selected a firmware process */
    if (n_rx > LOCKSTEP_MAX_BYTES) n_rx = LOCKSTEP_MAX_BYTES;
    lockstep_request_t q = {.magic = LOCKSTEP_MAGIC, .version = LOCKSTEP_VERSION, .type = LOCKSTEP_STEP,
                            .seq = ++ctx->proto_seq, .time_us = time_us, .n = n_rx};
    lockstep_request_pack(req, &q);
    memcpy(req + LOCKSTEP_SENSE_AT, sense, LOCKSTEP_SENSE_BYTES); /* the block, as it sits in the frame */
    if (n_rx) memcpy(req + LOCKSTEP_REQ_HEADER, rx, n_rx);
    int n = shm_exchange(ctx, req, LOCKSTEP_REQ_HEADER + n_rx, rep, sizeof rep);
    if (n < 0) return UINT64_MAX;
    if (n < LOCKSTEP_REPLY_HEADER) return broke(ctx, LOCKSTEP_PLANTSIDE_BAD_SHORT);
    lockstep_reply_t r;
    lockstep_reply_unpack(rep, &r);
    if (r.magic != LOCKSTEP_MAGIC || r.version != LOCKSTEP_VERSION) return broke(ctx, LOCKSTEP_PLANTSIDE_BAD_MAGIC);
    if (r.type == LOCKSTEP_ERROR) return broke(ctx, LOCKSTEP_PLANTSIDE_BAD_ERROR_REPLY);
    if (r.type != LOCKSTEP_STEP_ACK) return broke(ctx, LOCKSTEP_PLANTSIDE_BAD_TYPE);
    if (r.seq != q.seq) return broke(ctx, LOCKSTEP_PLANTSIDE_BAD_SEQ);
    if (r.time_us != time_us) return broke(ctx, LOCKSTEP_PLANTSIDE_BAD_TIME);
    if (r.n > tx_max || LOCKSTEP_REPLY_HEADER + r.n > n) return broke(ctx, LOCKSTEP_PLANTSIDE_BAD_SIZE);
    memcpy(out, rep + LOCKSTEP_OUT_AT, LOCKSTEP_OUT_BYTES);
    if (r.n) memcpy(tx, rep + LOCKSTEP_REPLY_HEADER, r.n);
    *n_tx = r.n;
    return r.wake_us;
}
