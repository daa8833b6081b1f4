/* The libFuzzer harness over the GPS's input path (firmware/src/gps.c, the gyro board's build):
 * whatever bytes come in on USART1, in whatever slices a call takes them, through the driver's
 * parser, its NAV decoding and its bring-up. ASan and UBSan watch every access and every
 * integer; on top, after each call:
 *   G1 the bring-up's state is one of its six, its wait within the longest it sets;
 *   G2 the parser's position is within the frame's length, its state one the parser has;
 *   G3 an epoch is counted only when NAV-POSLLH, -SOL and -VELNED of one iTOW have come, with
 *      their checksums right (the harness counts them itself), and never twice for one iTOW;
 *   G4 what the driver writes to the receiver is only its configuration (CFG-PRT, then the NAV
 *      set), byte for byte in order from the start of a frame;
 *   G5 a fix is reported only from a NAV-SOL with gpsFixOK.
 * Input: a byte that sets how many bytes each call may find (1..64), then the bytes. */
#include "gps.h"
#include "hal/hal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(FW_BOARD_HAS_NEO6M, "the harness is built for the gyro board (fw_board_gyro.h)");

static const uint8_t *in;
static size_t in_len, in_pos, slice;
static uint8_t sent[4096];
static size_t n_sent;

void hal_gps_uart_begin(uint32_t baud) { (void)baud; }
uint16_t hal_gps_uart_available(void)
{
    size_t left = in_len - in_pos;
    return (uint16_t)(left < slice ? left : slice);
}
uint16_t hal_gps_uart_read(uint8_t *buf, uint16_t max)
{
    uint16_t n = hal_gps_uart_available();
    if (n > max) n = max;
    memcpy(buf, in + in_pos, n);
    in_pos += n;
    return n;
}
uint16_t hal_gps_uart_write(const uint8_t *buf, uint16_t len)
{
    if (n_sent + len <= sizeof sent) memcpy(sent + n_sent, buf, len);
    n_sent += len;
    return len;
}
uint16_t hal_gps_uart_tx_free(void) { return HAL_GPS_TX_RING; }

static void fail(const char *what)
{
    fprintf(stderr, "hexsil fuzz gps: invariant %s broken\n", what);
    abort();
}

/* the harness's own count of epochs: the three NAV messages of one iTOW, checksums right */
typedef struct {
    uint8_t st, cls, id, a, b;
    uint16_t len, pos;
    uint8_t p[64];
    uint32_t itow;
    uint8_t have;
    uint16_t epochs;
    uint8_t fix_ok_seen; /* a NAV-SOL with gpsFixOK and gpsFix 3 has come */
} shadow_t;

static void shadow_byte(shadow_t *s, uint8_t x)
{
    switch (s->st) {
    case 0: s->st = x == 0xB5; return;
    case 1: s->st = x == 0x62 ? 2 : x == 0xB5; return;
    case 2: s->cls = x; s->a = s->b = x; s->st = 3; return;
    case 7: s->st = x == s->a ? 8 : 0; return;
    case 8: {
        s->st = 0;
        if (x != s->b || s->cls != 1) return;
        uint16_t want = s->id == 0x02 ? 28 : s->id == 0x06 ? 52 : s->id == 0x12 ? 36 : 0;
        if (!want || s->len != want) return;
        uint32_t itow;
        memcpy(&itow, s->p, 4);
        if (itow != s->itow) {
            s->itow = itow;
            s->have = 0;
        }
        if (s->have == 0xFF) return;
        s->have |= (uint8_t)(s->id == 0x02 ? 1 : s->id == 0x06 ? 4 : 2);
        if (s->id == 0x06 && (s->p[11] & 1) && s->p[10] >= 3) s->fix_ok_seen = 1;
        if (s->have == 7) {
            s->have = 0xFF;
            s->epochs++;
        }
        return;
    }
    case 3: s->id = x; break;
    case 4: s->len = x; break;
    case 5: s->len = (uint16_t)(s->len | x << 8); s->pos = 0; break;
    default:
        if (s->pos < sizeof s->p) s->p[s->pos] = x;
        s->pos++;
        break;
    }
    s->a = (uint8_t)(s->a + x);
    s->b = (uint8_t)(s->b + s->a);
    if (s->st == 5) s->st = s->len ? 6 : 7;
    else if (s->st == 6) s->st = s->pos >= s->len ? 7 : 6;
    else s->st++;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static fc_t fc;
    static const uint8_t prt[] = FW_GPS_CFG_PRT, nav[] = FW_GPS_CFG_NAV;
    if (size < 1) return 0;
    slice = 1 + data[0] % 64;
    in = data + 1;
    in_len = size - 1;
    in_pos = 0;
    n_sent = 0;
    memset(&fc, 0, sizeof fc);
    gps_init(&fc);
    shadow_t sh;
    memset(&sh, 0, sizeof sh);
    size_t shadowed = 0;
    /* all the bytes, then long enough for every wait of the bring-up to run out (its longest: 2 s) */
    for (uint32_t after = 0; after < 2U * FW_GPS_LOST_CALLS;) {
        if (in_pos >= in_len) after++;
        fc.now_us += 10000;
        gps_rx_snapshot();
        gps_task(&fc);
        for (; shadowed < in_pos; shadowed++) shadow_byte(&sh, in[shadowed]);
        const gps_t *g = &fc.gps;
        if (g->state > 5 || g->wait > FW_GPS_LOST_CALLS) fail("G1");
        if ((g->st == 6 && g->pos > g->len) || !(g->st <= 8 || g->st == 20)) fail("G2");
        if (g->epochs != sh.epochs) fail("G3");
        if (g->f.fix >= 3 && !sh.fix_ok_seen) fail("G5");
    }
    /* G4: the bytes written, frame by frame, are the configuration's, each whole, from its start */
    if (n_sent > sizeof sent) fail("G4");
    for (size_t i = 0; i < n_sent;) {
        int is_prt = i + 3 < n_sent && sent[i + 2] == 0x06 && sent[i + 3] == 0x00;
        const uint8_t *want = is_prt ? prt : nav;
        size_t n = is_prt ? sizeof prt : sizeof nav;
        if (i + n > n_sent || memcmp(sent + i, want, n) != 0) fail("G4");
        i += n;
    }
    return 0;
}
