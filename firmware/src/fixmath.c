#include "fixmath.h"

#include "generated/fw_config.h"

#include "rom.h"

/* atan(k / FW_ATAN_N), k = 0..FW_ATAN_N, Q16 rad */
static const uint16_t atan_q16[FW_ATAN_N + 1] ROM_TABLE = FW_ATAN_Q16;
_Static_assert(FW_ATAN_N == 64, "the interpolation below takes 6 index bits and 10 fraction bits");

#define Q24_PI 52707179L
#define Q24_HALF_PI 26353589L

/* 2^32 / h - 2^16 - 2 (at least 0) at h = 2^15 + 128 j, j = 0..256 (tools/generate.py) */
static const uint16_t recip_q16[257] ROM_TABLE = FW_RECIP_Q16;

/* lo * 2^16 / hi rounded to nearest, for lo <= hi, 2^15 <= hi < 2^16: the quotient from the
 * reciprocal table (interpolated, never above 2^32 / hi - 2^16, within 3 of it), so at most 4
 * below floor(lo * 2^16 / hi), then raised by the exact remainder until it is that floor. The
 * same result as a 16-step shift-and-subtract divide, for ~1/3 of its cycles. */
static uint32_t ratio_q16(uint16_t lo, uint16_t hi)
{
    if (lo >= hi) return 65536UL;
    uint8_t j = (uint8_t)(hi >> 7), f = (uint8_t)(hi & 127U); /* (hi >> 7) - 256, mod 2^8 */
    uint16_t s0 = ROM_U16(&recip_q16[j]);
    uint16_t d = (uint16_t)(s0 - ROM_U16(&recip_q16[j + 1])); /* <= 511: d f < 2^16 */
    uint16_t s = (uint16_t)(s0 - (uint16_t)(d * f) / 128U);
    uint16_t q = (uint16_t)(lo + (uint16_t)(fix_mul_uu(lo, s) >> 16)); /* <= the floor < 2^16 */
    uint32_t r = ((uint32_t)lo << 16) - fix_mul_uu(q, hi); /* the remainder, < 5 hi */
    while (r >= hi) {
        r -= hi;
        q++;
    }
    return (uint32_t)q + (r >= (uint16_t)(hi - (uint16_t)r)); /* 2 r >= hi: round up */
}

/* The angle of (lo, hi), 0 < hi, lo <= hi < 2^16, then to its octant: steep, x < 0, y < 0.
 * Scaled up for a full-precision ratio: a byte, then a nibble, where at least that many bits
 * are to go (h16 < 2^(16 - n)), then a bit at a time: the same shifts as bit by bit alone. */
__attribute__((always_inline)) static inline int32_t atan2_octant(uint16_t h16, uint16_t l16, uint8_t steep, uint8_t xneg, uint8_t yneg)
{
    if (h16 < 256U) {
        h16 = (uint16_t)(h16 << 8);
        l16 = (uint16_t)(l16 << 8);
    }
    if (h16 < 4096U) {
        h16 = (uint16_t)(h16 << 4);
        l16 = (uint16_t)(l16 << 4);
    }
    while (h16 < 32768U) {
        h16 = (uint16_t)(h16 << 1);
        l16 = (uint16_t)(l16 << 1);
    }
    uint32_t t = ratio_q16(l16, h16);
    /* (t >> 8) >> 2 and the like: -Os shifts a 32-bit value bit by bit, a byte for free */
    uint8_t k = (uint8_t)((uint16_t)(t >> 8) >> 2);
    uint16_t f = (uint16_t)(t & 1023U);
    uint16_t a16 = ROM_U16(&atan_q16[k]); /* angle in [0, pi/4], Q16: < 2^16 with its step */
    if (f) { /* t = 1 has k = FW_ATAN_N and f = 0: no entry past the table */
        uint16_t a1 = ROM_U16(&atan_q16[k + 1]);
        uint32_t d = fix_mul_uu((uint16_t)(a1 - a16), f) + 512U; /* < 2^20 */
        a16 = (uint16_t)(a16 + ((uint16_t)(d >> 8) >> 2)); /* <= a1 */
    }
    int32_t a = (int32_t)((uint32_t)a16 << 8); /* Q24 */
    if (steep) a = Q24_HALF_PI - a;
    if (xneg) a = Q24_PI - a;
    return yneg ? -a : a;
}

/* Octant reduction to t = min/max in [0, 1], then the table: no multiply-heavy CORDIC (its 32
 * shifts by a variable count cost ~3,200 cycles a call on the AVR) */
int32_t fix_atan2(int32_t y, int32_t x)
{
    if (x == 0 && y == 0) return 0;
    uint32_t ax = x < 0 ? 0UL - (uint32_t)x : (uint32_t)x, ay = y < 0 ? 0UL - (uint32_t)y : (uint32_t)y;
    uint8_t steep = ay > ax;
    uint32_t hi = steep ? ay : ax, lo = steep ? ax : ay;
    while (hi >= 65536UL) { /* only inputs far above accelerometer sizes lose low bits */
        hi >>= 1;
        lo >>= 1;
    }
    /* lo <= hi < 2^16: 16-bit shifts from here */
    return atan2_octant((uint16_t)hi, (uint16_t)lo, steep, x < 0, y < 0);
}

/* fix_atan2 of 16-bit inputs: the same steps in 16 bits (|v| < 2^16 never loses a bit there) */
int32_t fix_atan2_s16(int16_t y, int16_t x)
{
    if (x == 0 && y == 0) return 0;
    uint16_t ax = x < 0 ? (uint16_t)(0U - (uint16_t)x) : (uint16_t)x, ay = y < 0 ? (uint16_t)(0U - (uint16_t)y) : (uint16_t)y;
    uint8_t steep = ay > ax;
    return atan2_octant(steep ? ay : ax, steep ? ax : ay, steep, x < 0, y < 0);
}

/* sqrt(j * 256), j = 64..256, Q7: <= 32768 */
static const uint16_t sqrt_q7[193] ROM_TABLE = FW_SQRT_Q7;

/* one result bit a step: only for v >= 2^30, far above accelerometer sizes */
static uint32_t isqrt_bits(uint32_t v)
{
    uint32_t r = 0, bit = 1UL << 30;
    while (bit) {
        if (v >= r + bit) { v -= r + bit; r = (r >> 1) + bit; }
        else r >>= 1;
        bit >>= 2;
    }
    return r;
}

/* v = m 4^h with a 16-bit mantissa m in [2^14, 2^16) (h < 0 shifts v up, exactly), sqrt(m)
 * from the table interpolated on m's low byte, scaled back: a seed within a few units of
 * sqrt(v), then corrected by squares until r^2 <= v < (r + 1)^2. Exact for every v whatever the
 * seed; the seed only decides how many steps that takes (~200 cycles instead of ~600). */
uint32_t fix_isqrt(uint32_t v)
{
    if (v >= (1UL << 30)) return isqrt_bits(v);
    if (v == 0) return 0;
    int8_t h = 0;
    uint16_t m;
    if (v < (1UL << 14)) {
        m = (uint16_t)v;
        while (m < (1U << 14)) {
            m = (uint16_t)(m << 2);
            h--;
        }
    } else {
        uint32_t t = v;
        if (t >= (1UL << 24)) { /* a byte move */
            t >>= 8;
            h = 4;
        }
        while (t >= 65536UL) {
            t >>= 2;
            h++;
        }
        m = (uint16_t)t;
    }
    uint8_t j = (uint8_t)((m >> 8) - 64U), f = (uint8_t)m;
    uint16_t s0 = ROM_U16(&sqrt_q7[j]);
    uint8_t ds = (uint8_t)(ROM_U16(&sqrt_q7[j + 1]) - s0); /* <= 128 */
    uint16_t s = (uint16_t)(s0 + (uint8_t)((uint16_t)(ds * f) >> 8)); /* sqrt(m), Q7 */
    uint16_t r = h >= 7 ? s : (uint16_t)(s >> (uint8_t)(7 - h)); /* h <= 7: v < 2^30 */
    uint32_t sq = fix_mul_uu(r, r);
    while (sq > v) {
        r--;
        sq -= 2UL * r + 1UL;
    }
    while (v - sq > 2UL * r) {
        sq += 2UL * r + 1UL;
        r++;
    }
    return r;
}

uint32_t fix_udiv(uint32_t n, uint32_t d)
{
    uint32_t q = 0;
    uint8_t k = 0;
    if (n < d) return 0;
    while (d <= (n >> 1)) { /* align: d * 2^k <= n < d * 2^(k+1) */
        d <<= 1;
        k++;
    }
    for (;;) {
        q <<= 1;
        if (n >= d) {
            n -= d;
            q |= 1;
        }
        if (k == 0) return q;
        d >>= 1;
        k--;
    }
}
