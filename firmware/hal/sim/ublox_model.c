/* The u-blox NEO-6M's UART side (ublox_model.h).
 *
 * Sources: u-blox 6 Receiver Description including Protocol Specification (GPS.G6-SW-10018),
 * sections "UBX Protocol" (the frame: 0xB5 0x62, class, id, a 16-bit little-endian length, the
 * payload, and an 8-bit Fletcher checksum CK_A, CK_B over class to payload), "ACK" (ACK-ACK 0x05
 * 0x01 and ACK-NAK 0x05 0x00, their payload the class and id of the message answered), "CFG-PRT"
 * (0x06 0x00), "CFG-MSG" (0x06 0x01), "CFG-RATE" (0x06 0x08), "NAV-POSLLH" (0x01 0x02), "NAV-SOL"
 * (0x01 0x06), "NAV-VELNED" (0x01 0x12); the NEO-6 data sheet (GPS.G6-HW-09005): the factory
 * port, 9600 baud 8N1, NMEA out at 1 Hz.
 *
 * What is modelled:
 *  - The port. Factory: 9600 baud, UBX and NMEA in, UBX and NMEA out, NMEA GGA once a second
 *    (the factory's other NMEA sentences are left out), no UBX message on. A byte sent at another
 *    rate is lost (counted); one sent by the receiver is lost to a USART1 at another rate (the
 *    boards: ublox_heard_at).
 *  - When it acts: a CFG frame received is taken at the next navigation epoch, the answers go
 *    out then, before that epoch's messages (the part answers within its navigation cycle). The
 *    SIL's choice, for determinism: a frame's last byte ends ~1 ms later on the AVR than on the
 *    host board (the AVR writes it later in its tick), and an epoch is the one clock both share.
 *  - CFG-PRT for port 1 (UART; 20 bytes): its baud rate (4800-115200 as the receiver takes) and
 *    its protocol masks, in force from that epoch: its ACK already at the new rate (the spec does
 *    not say which; a driver's only proof that the change took). CFG-MSG (3 bytes: the
 *    current port; 8: the six ports', port 1's taken): a message's rate in navigation epochs, for
 *    the three NAV messages and NMEA GGA. CFG-RATE (6 bytes): the navigation period, 200 ms (the
 *    part's top 5 Hz) or a multiple. Each is answered ACK-ACK when taken, ACK-NAK when not (a
 *    length or value it does not take); another CFG message gets ACK-NAK; a poll (an empty
 *    payload) too (polls are not modelled). A frame with a wrong checksum is dropped unanswered.
 *  - The output. The plant solves at 5 Hz; an epoch whose time is a multiple of the navigation
 *    period is put out: GGA (with NMEA out), then NAV-POSLLH, NAV-SOL, NAV-VELNED (with UBX out),
 *    each at its rate. A message that would overflow the receiver's TX buffer (its bytes still on
 *    the line, at the port's rate) is dropped, as the part drops it.
 *  - The content, from the solution (sil/plant/gps.py): position, velocity, the fix, satellites,
 *    pDOP, the accuracy estimates; NAV-SOL's ECEF by WGS-84; VELNED's heading of motion and its
 *    accuracy; GPS time from UBLOX_START_WEEK, week and time of week set (TOWSET, WKNSET).
 *  - Not modelled: the RTC, polls, other ports, the power modes, NMEA input. */
#include "hal/sim/ublox_model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TXBUF 1024U          /* bytes the receiver holds for its port (a choice: the sheet gives none) */
#define RXMAX 64U            /* the longest CFG payload taken; longer frames are read through and dropped */
#define MS_PER_WEEK 604800000UL
#define NAV_PERIOD_MS FW_NEO6M_NAV_PERIOD_MS /* the plant's epochs: 5 Hz */
#define PROTO_UBX 1U
#define PROTO_NMEA 2U
#define CLS_NAV 0x01
#define CLS_ACK 0x05
#define CLS_CFG 0x06
#define CLS_NMEA 0xF0
#define WGS84_A 6378137.0
#define WGS84_E2 (0.0066943799901413165) /* f (2 - f), f = 1 / 298.257223563 */

enum { M_POSLLH, M_SOL, M_VELNED, M_GGA, M_COUNT };
static const uint8_t msg_cls[M_COUNT] = {CLS_NAV, CLS_NAV, CLS_NAV, CLS_NMEA};
static const uint8_t msg_id[M_COUNT] = {0x02, 0x06, 0x12, 0x00};

static uint32_t baud;
static uint8_t in_proto, out_proto;
static uint16_t meas_ms;
static uint8_t rate[M_COUNT];
static uint8_t alive;
static uint32_t last_epoch_ms;
static uint64_t line_free_ns; /* when the bytes put out so far have left, at the port's rate */
static uint8_t q[TXBUF];
static uint16_t q_len;
static ublox_stats_t stats;
/* the parser of what the firmware sends */
static uint8_t rx_state, rx_cls, rx_id, rx_ck_a, rx_ck_b;
static uint16_t rx_len, rx_pos;
static uint8_t rx_buf[RXMAX];
/* CFG frames received, waiting for the next epoch */
#define CFG_WAIT 16
static struct {
    uint8_t id, len;
    uint8_t p[20];
} waiting[CFG_WAIT];
static uint8_t n_waiting;

static uint64_t frame_ns(uint32_t b) { return 10000000000ULL / b; }

void ublox_power_on(uint64_t t_ns)
{
    baud = UBLOX_FACTORY_BAUD;
    in_proto = out_proto = PROTO_UBX | PROTO_NMEA;
    n_waiting = 0;
    meas_ms = 1000;
    memset(rate, 0, sizeof rate);
    rate[M_GGA] = 1;
    alive = 0;
    last_epoch_ms = 0;
    line_free_ns = t_ns;
    q_len = 0;
    memset(&stats, 0, sizeof stats);
    rx_state = 0;
}

uint32_t ublox_baud(void) { return baud; }
uint16_t ublox_meas_ms(void) { return meas_ms; }
const ublox_stats_t *ublox_stats(void) { return &stats; }

static uint8_t rates_agree(uint32_t a, uint32_t b)
{
    uint32_t d = a > b ? a - b : b - a;
    return (uint64_t)d * 100U <= (uint64_t)UBLOX_BAUD_TOLERANCE_PCT * b;
}

uint8_t ublox_heard_at(uint32_t b) { return rates_agree(b, baud); }

/* ---- output ------------------------------------------------------------------------------ */

/* n bytes onto the line at t_ns, if the TX buffer has room for all of them (else dropped) */
static void put(uint64_t t_ns, const uint8_t *b, uint16_t n)
{
    uint64_t busy = line_free_ns > t_ns ? line_free_ns - t_ns : 0;
    uint64_t backlog = busy / frame_ns(baud);
    if (backlog + n > TXBUF || q_len + n > TXBUF) {
        stats.dropped += n;
        return;
    }
    memcpy(q + q_len, b, n);
    q_len = (uint16_t)(q_len + n);
    line_free_ns = (line_free_ns > t_ns ? line_free_ns : t_ns) + (uint64_t)n * frame_ns(baud);
}

static void ubx(uint64_t t_ns, uint8_t cls, uint8_t id, const uint8_t *payload, uint16_t len)
{
    uint8_t f[8 + 96];
    f[0] = 0xB5;
    f[1] = 0x62;
    f[2] = cls;
    f[3] = id;
    f[4] = (uint8_t)len;
    f[5] = (uint8_t)(len >> 8);
    memcpy(f + 6, payload, len);
    uint8_t a = 0, b = 0;
    for (uint16_t i = 2; i < 6 + len; i++) {
        a = (uint8_t)(a + f[i]);
        b = (uint8_t)(b + a);
    }
    f[6 + len] = a;
    f[7 + len] = b;
    put(t_ns, f, (uint16_t)(len + 8));
}

static void u16le(uint8_t *p, uint16_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }
static void u32le(uint8_t *p, uint32_t v) { u16le(p, (uint16_t)v); u16le(p + 2, (uint16_t)(v >> 16)); }
static int32_t round_i32(double v) { return (int32_t)lround(v); }

static void ack(uint64_t t_ns, uint8_t ok, uint8_t cls, uint8_t id)
{
    uint8_t p[2] = {cls, id};
    ubx(t_ns, CLS_ACK, ok ? 0x01 : 0x00, p, 2);
    if (ok) stats.acks++;
    else stats.naks++;
}

typedef struct {
    int32_t lat, lon, h_mm, vel_mms[3];
    uint32_t itow;
    uint16_t week;
    uint16_t acc[3];
    uint8_t fix, sats, pdop10;
} solution_t;

static void out_posllh(uint64_t t, const solution_t *s)
{
    uint8_t p[28];
    u32le(p, s->itow);
    u32le(p + 4, (uint32_t)s->lon);
    u32le(p + 8, (uint32_t)s->lat);
    u32le(p + 12, (uint32_t)s->h_mm);   /* above the ellipsoid: the geoid's separation taken as 0 */
    u32le(p + 16, (uint32_t)s->h_mm);   /* above mean sea level */
    u32le(p + 20, s->acc[0]);
    u32le(p + 24, s->acc[1]);
    ubx(t, CLS_NAV, 0x02, p, sizeof p);
}

static void out_sol(uint64_t t, const solution_t *s)
{
    uint8_t p[52];
    memset(p, 0, sizeof p);
    double lat = s->lat * 1e-7 * M_PI / 180.0, lon = s->lon * 1e-7 * M_PI / 180.0, h = s->h_mm * 1e-3;
    double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
    double n = WGS84_A / sqrt(1.0 - WGS84_E2 * sl * sl);
    double x = (n + h) * cl * co, y = (n + h) * cl * so, z = (n * (1.0 - WGS84_E2) + h) * sl;
    /* NED velocity into ECEF: v = -sl co vN - so vE - cl co vD, ... (the NED axes in ECEF) */
    double vn = s->vel_mms[0] * 1e-3, ve = s->vel_mms[1] * 1e-3, vd = s->vel_mms[2] * 1e-3;
    double vx = -sl * co * vn - so * ve - cl * co * vd;
    double vy = -sl * so * vn + co * ve - cl * so * vd;
    double vz = cl * vn - sl * vd;
    u32le(p, s->itow);
    u32le(p + 4, 0);                                    /* fTOW: the epochs fall on whole ms */
    u16le(p + 8, s->week);
    p[10] = s->fix;
    p[11] = (uint8_t)((s->fix ? 0x01 : 0) | 0x04 | 0x08); /* gpsFixOK, WKNSET, TOWSET */
    if (s->fix) {
        u32le(p + 12, (uint32_t)round_i32(x * 100.0));
        u32le(p + 16, (uint32_t)round_i32(y * 100.0));
        u32le(p + 20, (uint32_t)round_i32(z * 100.0));
        u32le(p + 28, (uint32_t)round_i32(vx * 100.0));
        u32le(p + 32, (uint32_t)round_i32(vy * 100.0));
        u32le(p + 36, (uint32_t)round_i32(vz * 100.0));
    }
    double pacc = sqrt((double)s->acc[0] * s->acc[0] + (double)s->acc[1] * s->acc[1]) / 10.0;
    u32le(p + 24, (uint32_t)lround(pacc));              /* cm */
    u32le(p + 40, (uint32_t)((s->acc[2] + 5U) / 10U));  /* cm/s */
    u16le(p + 44, (uint16_t)(s->pdop10 * 10U));         /* 0.01 */
    p[47] = s->sats;
    ubx(t, CLS_NAV, 0x06, p, sizeof p);
}

static int32_t cm(int32_t mm) { return mm >= 0 ? (mm + 5) / 10 : -((-mm + 5) / 10); }

static void out_velned(uint64_t t, const solution_t *s)
{
    uint8_t p[36];
    int32_t vn = cm(s->vel_mms[0]), ve = cm(s->vel_mms[1]), vd = cm(s->vel_mms[2]);
    double g = sqrt((double)vn * vn + (double)ve * ve);
    double sp = sqrt(g * g + (double)vd * vd);
    double hdg = atan2((double)ve, (double)vn) * 180.0 / M_PI;
    if (hdg < 0.0) hdg += 360.0;
    uint32_t sacc = (s->acc[2] + 5U) / 10U;
    /* the heading's accuracy: the speed's error across the motion, as an angle (180 deg at rest) */
    double cacc = g > 0.0 ? atan2((double)sacc, g) * 180.0 / M_PI : 180.0;
    u32le(p, s->itow);
    u32le(p + 4, (uint32_t)vn);
    u32le(p + 8, (uint32_t)ve);
    u32le(p + 12, (uint32_t)vd);
    u32le(p + 16, (uint32_t)lround(sp));
    u32le(p + 20, (uint32_t)lround(g));
    u32le(p + 24, (uint32_t)round_i32(hdg * 1e5));
    u32le(p + 28, sacc);
    u32le(p + 32, (uint32_t)lround(cacc * 1e5));
    ubx(t, CLS_NAV, 0x12, p, sizeof p);
}

static void out_gga(uint64_t t, const solution_t *s)
{
    char line[128], body[112];
    uint32_t ms = s->itow % 86400000UL;
    double alat = fabs(s->lat * 1e-7), alon = fabs(s->lon * 1e-7);
    int dlat = (int)alat, dlon = (int)alon;
    if (s->fix)
        snprintf(body, sizeof body, "GPGGA,%02u%02u%02u.%02u,%02d%08.5f,%c,%03d%08.5f,%c,1,%02u,%.2f,%.1f,M,0.0,M,,",
                 (unsigned)(ms / 3600000UL), (unsigned)(ms / 60000UL % 60U), (unsigned)(ms / 1000U % 60U),
                 (unsigned)(ms % 1000U / 10U), dlat, (alat - dlat) * 60.0, s->lat < 0 ? 'S' : 'N', dlon,
                 (alon - dlon) * 60.0, s->lon < 0 ? 'W' : 'E', s->sats, s->pdop10 / 10.0, s->h_mm * 1e-3);
    else
        snprintf(body, sizeof body, "GPGGA,%02u%02u%02u.%02u,,,,,0,00,99.99,,,,,,", (unsigned)(ms / 3600000UL),
                 (unsigned)(ms / 60000UL % 60U), (unsigned)(ms / 1000U % 60U), (unsigned)(ms % 1000U / 10U));
    uint8_t cs = 0;
    for (const char *c = body; *c; c++) cs ^= (uint8_t)*c;
    int n = snprintf(line, sizeof line, "$%s*%02X\r\n", body, cs);
    put(t, (const uint8_t *)line, (uint16_t)n);
}

static void cfg(uint64_t t_ns, uint8_t id, const uint8_t *p, uint16_t len);

void ublox_sense(uint64_t t_ns, const lockstep_sense_t *s)
{
    alive = (s->parts & 4U) != 0;
    uint32_t e = s->gps_epoch_ms;
    if (!alive || e == 0 || e == last_epoch_ms) return;
    last_epoch_ms = e;
    for (uint8_t i = 0; i < n_waiting; i++) cfg(t_ns, waiting[i].id, waiting[i].p, waiting[i].len);
    n_waiting = 0;
    if (e % meas_ms) return;
    uint32_t n = e / meas_ms;
    solution_t sol = {.lat = (int32_t)s->gps_pos[0], .lon = (int32_t)s->gps_pos[1], .h_mm = (int32_t)s->gps_pos[2],
                      .itow = e % MS_PER_WEEK, .week = (uint16_t)(UBLOX_START_WEEK + e / MS_PER_WEEK),
                      .fix = s->gps_fix[0], .sats = s->gps_fix[1], .pdop10 = s->gps_fix[2]};
    for (int i = 0; i < 3; i++) {
        sol.vel_mms[i] = (int32_t)s->gps_vel[i];
        sol.acc[i] = s->gps_acc[i];
    }
    stats.epochs_out++;
    if ((out_proto & PROTO_NMEA) && rate[M_GGA] && n % rate[M_GGA] == 0) out_gga(t_ns, &sol);
    if (out_proto & PROTO_UBX) {
        if (rate[M_POSLLH] && n % rate[M_POSLLH] == 0) out_posllh(t_ns, &sol);
        if (rate[M_SOL] && n % rate[M_SOL] == 0) out_sol(t_ns, &sol);
        if (rate[M_VELNED] && n % rate[M_VELNED] == 0) out_velned(t_ns, &sol);
    }
}

uint16_t ublox_tx(uint8_t *buf, uint16_t max)
{
    uint16_t n = q_len < max ? q_len : max;
    memcpy(buf, q, n);
    memmove(q, q + n, (size_t)(q_len - n));
    q_len = (uint16_t)(q_len - n);
    return n;
}

/* ---- input ------------------------------------------------------------------------------- */

static uint32_t get32(const uint8_t *p) { return p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }

static uint8_t take_rate(uint8_t cls, uint8_t id, uint8_t r)
{
    for (int m = 0; m < M_COUNT; m++) {
        if (msg_cls[m] == cls && msg_id[m] == id) {
            rate[m] = r;
            return 1;
        }
    }
    return 0;
}

/* a whole CFG frame (checksum right), at its epoch: taken or not; answered */
static void cfg(uint64_t t_ns, uint8_t id, const uint8_t *p, uint16_t len)
{
    uint8_t ok = 0;
    if (id == 0x00 && len == 20 && p[0] == 1) {          /* CFG-PRT, port 1 (UART) */
        uint32_t b = get32(p + 8);
        uint16_t inp = (uint16_t)(p[12] | p[13] << 8), outp = (uint16_t)(p[14] | p[15] << 8);
        if (b >= 4800 && b <= 115200 && (outp & (PROTO_UBX | PROTO_NMEA))) {
            baud = b;
            in_proto = (uint8_t)(inp & (PROTO_UBX | PROTO_NMEA));
            out_proto = (uint8_t)(outp & (PROTO_UBX | PROTO_NMEA));
            line_free_ns = t_ns;
            ok = 1;
        }
    } else if (id == 0x01 && (len == 3 || len == 8)) {   /* CFG-MSG: the current port's rate, or port 1's of six */
        ok = take_rate(p[0], p[1], len == 3 ? p[2] : p[2 + 1]);
    } else if (id == 0x08 && len == 6) {                 /* CFG-RATE */
        uint16_t m = (uint16_t)(p[0] | p[1] << 8), nav = (uint16_t)(p[2] | p[3] << 8);
        if (m >= NAV_PERIOD_MS && m % NAV_PERIOD_MS == 0 && nav == 1) {
            meas_ms = m;
            ok = 1;
        }
    }
    ack(t_ns, ok, CLS_CFG, id);
}

void ublox_rx(uint8_t byte, uint32_t sender_baud)
{
    if (!alive) return;
    if (!rates_agree(sender_baud, baud)) {
        stats.wrong_rate++;
        rx_state = 0;
        return;
    }
    switch (rx_state) {
    case 0: rx_state = byte == 0xB5 ? 1 : 0; return;
    case 1: rx_state = byte == 0x62 ? 2 : byte == 0xB5 ? 1 : 0; return;
    case 2: rx_cls = byte; rx_ck_a = byte; rx_ck_b = byte; rx_state = 3; return;
    case 3: rx_id = byte; break;
    case 4: rx_len = byte; break;
    case 5: rx_len = (uint16_t)(rx_len | byte << 8); rx_pos = 0; break;
    case 6:
        if (rx_pos < RXMAX) rx_buf[rx_pos] = byte;
        rx_pos++;
        break;
    case 7:
        if (byte != rx_ck_a) {
            stats.bad_checksum++;
            rx_state = 0;
        } else {
            rx_state = 8;
        }
        return;
    default:
        rx_state = 0;
        if (byte != rx_ck_b) {
            stats.bad_checksum++;
            return;
        }
        stats.frames_in++;
        if ((in_proto & PROTO_UBX) && rx_cls == CLS_CFG) {
            if (n_waiting == CFG_WAIT) return; /* more than the part would queue in an epoch: dropped */
            waiting[n_waiting].id = rx_id;
            waiting[n_waiting].len = rx_len > sizeof waiting[0].p ? 0xFF : (uint8_t)rx_len;
            memcpy(waiting[n_waiting].p, rx_buf, rx_len < sizeof waiting[0].p ? rx_len : sizeof waiting[0].p);
            n_waiting++;
        }
        return;
    }
    rx_ck_a = (uint8_t)(rx_ck_a + byte);
    rx_ck_b = (uint8_t)(rx_ck_b + rx_ck_a);
    if (rx_state == 3) rx_state = 4;
    else if (rx_state == 4) rx_state = 5;
    else if (rx_state == 5) rx_state = rx_len ? 6 : 7;
    else if (rx_state == 6 && rx_pos >= rx_len) rx_state = 7;
}
