/* The u-blox driver (gps.h). */
#include "gps.h"

#if FW_BOARD_HAS_NEO6M
#include "hal/hal.h"
#include "rom.h"
#include <string.h>

#define SYNC1 0xB5
#define SYNC2 0x62
#define CLS_NAV 0x01
#define CLS_ACK 0x05
#define ID_POSLLH 0x02
#define ID_SOL 0x06
#define ID_VELNED 0x12
#define HAVE_ALL 7U
/* NAV-SOL's payload is 52 bytes; what is kept of it: gpsFix, flags (10, 11) where they are, pDOP
 * and numSV (44, 45, 47) folded to 32, 33, 35 */
#define SOL_PDOP_AT 44U
#define SOL_KEPT_PDOP 32U
#define HEARD_UBX 1U
#define HEARD_NAV 2U
#define HEARD_NMEA 4U

/* the bring-up's states (gps.h) */
enum { LISTEN_SET, LISTEN_FACTORY, PRT_SENT, WAIT_ACK, SEND_NAV, RUN };

static const uint8_t cfg_prt[FW_GPS_CFG_PRT_LEN] ROM_TABLE = FW_GPS_CFG_PRT;
static const uint8_t cfg_nav[FW_GPS_CFG_NAV_LEN] ROM_TABLE = FW_GPS_CFG_NAV;
_Static_assert(FW_GPS_CFG_PRT_LEN <= HAL_GPS_TX_RING, "CFG-PRT goes into the TX ring at once");
/* a call's bytes keep up with the line, and what arrives between two calls fits the RX ring */
_Static_assert(GPS_PARSE_MAX * 100UL * 10UL > FW_GPS_BAUD, "the parser keeps up with the GPS's rate");
_Static_assert(FW_GPS_BAUD / 10UL / 100UL + 8UL < HAL_GPS_RX_RING, "a call's bytes fit the RX ring");
_Static_assert(GPS_PAYLOAD_KEPT >= 36 && SOL_KEPT_PDOP + 3 < GPS_PAYLOAD_KEPT, "the kept payloads fit");

static uint16_t rx_left;

void gps_rx_snapshot(void) { rx_left = hal_gps_uart_available(); }

static void enter(gps_t *g, uint8_t state, uint16_t calls)
{
    g->state = state;
    g->wait = calls;
    if (state == LISTEN_SET) hal_gps_uart_begin(FW_GPS_BAUD);
    if (state == LISTEN_FACTORY) hal_gps_uart_begin(FW_BOARD_NEO6M_FACTORY_BAUD);
}

void gps_init(fc_t *fc)
{
    memset(&fc->gps, 0, sizeof fc->gps);
    enter(&fc->gps, LISTEN_SET, FW_GPS_LISTEN_CALLS);
}

/* UBX is little-endian, as both boards are (the AVR, x86-64): a copy is the decode */
static int32_t le32(const uint8_t *p)
{
    int32_t v;
    memcpy(&v, p, sizeof v);
    return v;
}
_Static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "UBX's fields are copied as they are");
static uint16_t sat16(uint32_t v) { return v > 0xFFFFU ? 0xFFFFU : (uint16_t)v; }

/* a NAV frame whose checksum is right: its fields into the solution; three of one iTOW: an epoch */
static void nav(fc_t *fc)
{
    gps_t *g = &fc->gps;
    gps_fix_t *f = &g->f;
    const uint8_t *p = g->buf;
    uint32_t itow = (uint32_t)le32(p);
    if (itow != f->itow) {
        f->itow = itow;
        g->have = 0;
    }
    f->at_us = fc->now_us;
    switch (g->id) {
    case ID_POSLLH:
        f->lon = le32(p + 4);
        f->lat = le32(p + 8);
        f->alt_mm = le32(p + 16);
        f->hacc_mm = sat16((uint32_t)le32(p + 20));
        f->vacc_mm = sat16((uint32_t)le32(p + 24));
        g->have |= 1U;
        break;
    case ID_VELNED: {
        for (uint8_t i = 0; i < 3; i++) f->vel_cms[i] = (int16_t)le32(p + 4 + 4 * i);
        f->gspeed_cms = sat16((uint32_t)le32(p + 20));
        f->cog_e5 = (uint32_t)le32(p + 24); /* its divide to cdeg where it is sent, at 2 Hz (~600 cycles) */
        f->sacc_cms = sat16((uint32_t)le32(p + 28));
        g->have |= 2U;
        break;
    }
    default: /* NAV-SOL */
        f->fix = (p[11] & 1U) ? p[10] : 0; /* gpsFixOK: the fix within its limits */
        f->pdop = (uint16_t)(p[SOL_KEPT_PDOP] | p[SOL_KEPT_PDOP + 1] << 8);
        f->sats = p[SOL_KEPT_PDOP + 3];
        g->have |= 4U;
        break;
    }
    if (g->have == HAVE_ALL) {
        g->have = 0xFF; /* counted once */
        g->epochs++;
        /* home: where the craft stands, the first fix on, until it is unlocked (then it stays where
         * the flight began: ArduPilot sets it at arming) */
        if (f->fix >= 3 && fc->phase == PHASE_LOCKED) {
            g->home_lat = f->lat;
            g->home_lon = f->lon;
            g->home_alt_mm = f->alt_mm;
            g->home_set = 1;
        }
    }
}

/* the payload's bytes [pos, pos + n) that are kept, into buf (gps_t: NAV-SOL's folded) */
static void keep(gps_t *g, const uint8_t *q, uint16_t pos, uint16_t n)
{
    uint16_t end = (uint16_t)(pos + n);
    if (pos < GPS_PAYLOAD_KEPT) memcpy(g->buf + pos, q, (end < GPS_PAYLOAD_KEPT ? end : GPS_PAYLOAD_KEPT) - pos);
    if (g->id != ID_SOL) return;
    for (uint16_t at = pos > SOL_PDOP_AT ? pos : SOL_PDOP_AT; at < end && at < SOL_PDOP_AT + 4U; at++)
        g->buf[at - SOL_PDOP_AT + SOL_KEPT_PDOP] = q[at - pos];
}

/* The parser, over a call's bytes: UBX frames, and NMEA lines noticed. Its state in locals for
 * the call (the AVR keeps them in registers), and the payload, most of the bytes, all that is
 * here at once: a checksum loop and a copy of what is kept (a call a byte cost ~150 cycles) */
static void parse(fc_t *fc, const uint8_t *p, uint16_t n)
{
    gps_t *g = &fc->gps;
    uint8_t st = g->st, a = g->ck_a, c = g->ck_b;
    uint16_t i = 0;
    while (i < n) {
        uint8_t b = p[i++];
        switch (st) {
        case 0:
            if (b == SYNC1) st = 1;
            else if (b == '$') st = 20;
            continue;
        case 1:
            st = b == SYNC2 ? 2 : (b == SYNC1 ? 1 : 0);
            continue;
        case 20: /* an NMEA line: its end */
            if (b == '\n') {
                g->heard |= HEARD_NMEA;
                st = 0;
            } else if (b == SYNC1) {
                st = 1;
            }
            continue;
        case 2:
            g->cls = b;
            a = c = b;
            st = 3;
            continue;
        case 3: g->id = b; break;
        case 4: g->len = b; break;
        case 5:
            g->len = (uint16_t)(g->len | (uint16_t)b << 8);
            g->pos = 0;
            a = (uint8_t)(a + b);
            c = (uint8_t)(c + a);
            st = g->len ? 6 : 7;
            continue;
        case 6: { /* the payload: the rest of it that is here, at once */
            const uint8_t *q = p + i - 1;
            uint16_t take = (uint16_t)(n - i + 1), pos = g->pos;
            if (take > g->len - pos) take = (uint16_t)(g->len - pos);
            for (uint16_t k = 0; k < take; k++) {
                a = (uint8_t)(a + q[k]);
                c = (uint8_t)(c + a);
            }
            keep(g, q, pos, take);
            g->pos = (uint16_t)(pos + take);
            i = (uint16_t)(i - 1 + take);
            if (g->pos >= g->len) st = 7;
            continue;
        }
        case 7: /* CK_A */
            st = b == a ? 8 : 0;
            continue;
        default: /* 8: CK_B */
            st = 0;
            if (b != c) continue;
            g->heard |= HEARD_UBX;
            if (g->cls == CLS_NAV && (g->id == ID_POSLLH || g->id == ID_VELNED || g->id == ID_SOL) &&
                g->len == (g->id == ID_POSLLH ? 28U : g->id == ID_SOL ? 52U : 36U)) {
                g->heard |= HEARD_NAV;
                nav(fc);
            }
            continue;
        }
        a = (uint8_t)(a + b); /* the id and the length's first byte */
        c = (uint8_t)(c + a);
        st++;
    }
    g->st = st;
    g->ck_a = a;
    g->ck_b = c;
}

/* the next bytes of the NAV configuration, as the TX ring takes them; 1 once all are out */
static uint8_t send_nav(gps_t *g)
{
    uint8_t chunk[HAL_GPS_TX_RING];
    uint16_t n = hal_gps_uart_tx_free();
    uint16_t left = (uint16_t)(FW_GPS_CFG_NAV_LEN - g->send_at);
    if (n > left) n = left;
    if (n > sizeof chunk) n = sizeof chunk;
    ROM_COPY(chunk, cfg_nav + g->send_at, n);
    g->send_at = (uint8_t)(g->send_at + hal_gps_uart_write(chunk, n));
    return g->send_at >= FW_GPS_CFG_NAV_LEN;
}

void gps_task(fc_t *fc)
{
    gps_t *g = &fc->gps;
    uint8_t buf[GPS_PARSE_MAX];
    uint16_t n = hal_gps_uart_read(buf, rx_left < GPS_PARSE_MAX ? rx_left : GPS_PARSE_MAX);
    rx_left = (uint16_t)(rx_left - n);
    g->heard = 0;
    parse(fc, buf, n);
    if (g->wait) g->wait--;
    switch (g->state) {
    case LISTEN_SET: /* a receiver already set: NAV frames; one that answers but sends none: set it */
        if (g->heard & HEARD_NAV) enter(g, RUN, FW_GPS_LOST_CALLS);
        else if (g->heard & HEARD_UBX) {
            g->send_at = 0;
            enter(g, SEND_NAV, FW_GPS_LISTEN_CALLS);
        } else if (!g->wait) enter(g, LISTEN_FACTORY, FW_GPS_LISTEN_CALLS);
        break;
    case LISTEN_FACTORY: /* heard at the factory rate: its port to ours, in the quiet after what it sent */
        if (g->heard) {
            uint8_t prt[FW_GPS_CFG_PRT_LEN];
            ROM_COPY(prt, cfg_prt, sizeof prt);
            hal_gps_uart_write(prt, sizeof prt);
            enter(g, PRT_SENT, 5); /* 28 bytes at 9600: 29 ms; then ours, at its new rate */
        } else if (!g->wait) {
            enter(g, LISTEN_SET, FW_GPS_LISTEN_CALLS);
        }
        break;
    case PRT_SENT:
        if (!g->wait) {
            enter(g, LISTEN_SET, FW_GPS_LISTEN_CALLS); /* the ACK, at its next epoch, at the new rate */
            g->state = WAIT_ACK;
        }
        break;
    case WAIT_ACK:
        if (g->heard & HEARD_UBX) {
            g->send_at = 0;
            enter(g, SEND_NAV, FW_GPS_LISTEN_CALLS);
        } else if (!g->wait) {
            enter(g, LISTEN_FACTORY, FW_GPS_LISTEN_CALLS);
        }
        break;
    case SEND_NAV:
        if (send_nav(g)) enter(g, RUN, FW_GPS_LOST_CALLS);
        break;
    default: /* RUN */
        if (g->heard & HEARD_NAV) g->wait = FW_GPS_LOST_CALLS;
        else if (!g->wait) {
            g->f.fix = 0;
            enter(g, LISTEN_SET, FW_GPS_LISTEN_CALLS);
        }
        break;
    }
}

uint8_t gps_fix_type(const fc_t *fc)
{
    const gps_t *g = &fc->gps;
    if (g->state != RUN) return 0;
    return g->f.fix >= 3 ? 3 : 1;
}
#endif
