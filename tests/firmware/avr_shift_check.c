/* fixmath.h's inline asm against plain C, on the AVR (the asm runs there only; the host takes the
 * C): fix_asr32 / fix_lsr32 against C's shift for every count 0..31, fix_mac_ss (s + a b)
 * against the 32-bit sum of the product, fix_mul_s32u16_hi against the 64-bit product's bits
 * 16..47, and fix_dot6_ss (and fix_dot6_ks, its factors constants) against C's sum of six
 * products. Values from a linear congruential sequence and the edges, through a volatile so
 * nothing folds at compile time. Prints
 * "fixmath check: N bad of M" on USART0 (simavr shows it), then sleeps with interrupts off. */
#include "fixmath.h"
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdio.h>

static volatile uint32_t src;
static uint32_t bad, checked;

#define ONE(n) \
    do { \
        int32_t x = (int32_t)src; \
        uint32_t u = src; \
        if (fix_asr32(x, (n)) != (x >> (n))) bad++; \
        if (fix_lsr32(u, (n)) != (u >> (n))) bad++; \
        checked += 2; \
    } while (0)
/* a sum that stays within int32 (|s| < 2^30, |a b| <= 2^30), as the firmware's sums do */
static void mac(uint32_t r)
{
    int16_t a = (int16_t)r, b = (int16_t)(r >> 16);
    int32_t s0 = (int32_t)(src >> 2) - 0x20000000L;
    if (fix_mac_ss(s0, a, b) != s0 + (int32_t)a * b) bad++;
    checked++;
}
/* floor(a b / 2^16) against the 64-bit product, a any int32, b any uint16 */
static void mul_hi(uint32_t r, uint16_t b)
{
    int32_t a = (int32_t)r;
    if (fix_mul_s32u16_hi(a, b) != (int32_t)(((int64_t)a * b) >> 16)) bad++;
    checked++;
}
/* six products summed against C's sum: factors within +-2^14, so any six fit int32 */
static void dot6(uint32_t r)
{
    int16_t k[6], d[6];
    int32_t want = 0;
    for (uint8_t i = 0; i < 6; i++) {
        r = r * 1664525UL + 1013904223UL;
        k[i] = (int16_t)((int16_t)(r >> 8) >> 1);
        d[i] = (int16_t)((int16_t)(r >> 16) >> 1);
        want += (int32_t)k[i] * d[i];
    }
    if (fix_dot6_ss(k, d) != want) bad++;
    checked++;
}
/* fix_dot6_ks (six factors known at compile time, zeros left out) against C's sum: the
 * factor sets below (both frames' torque rows' kind: zeros, signs, repeats; the int16 ends) */
#define DOT6K(k0, k1, k2, k3, k4, k5, d) \
    do { \
        int32_t want = (int32_t)(k0) * (d)[0] + (int32_t)(k1) * (d)[1] + (int32_t)(k2) * (d)[2] + \
                       (int32_t)(k3) * (d)[3] + (int32_t)(k4) * (d)[4] + (int32_t)(k5) * (d)[5]; \
        if (fix_dot6_ks((k0), (k1), (k2), (k3), (k4), (k5), (d)) != want) bad++; \
        checked++; \
    } while (0)
static void dot6k(const int16_t d[6])
{
    DOT6K(-9196, -18392, -9196, 9196, 18392, 9196, d);
    DOT6K(16201, 0, -16201, 16201, 0, -16201, d);
    DOT6K(0, -15928, -15928, 15928, 15928, 0, d);
    DOT6K(18707, 9353, -9353, 9353, -9353, -18707, d);
    DOT6K(2116, -2116, 2116, -2116, 2116, -2116, d);
    DOT6K(0, 0, 0, 0, 0, 0, d);
    DOT6K(1, -1, 255, 256, -255, -256, d);
    DOT6K(16384, -16384, 0, 16383, 0, -16383, d);
}
/* factors within +-2^14 (the sets above), d within +-2^14: any six products fit int32 */
static void dot6k_random(uint32_t r)
{
    int16_t d[6];
    for (uint8_t i = 0; i < 6; i++) {
        r = r * 1664525UL + 1013904223UL;
        d[i] = (int16_t)((int16_t)(r >> 16) >> 1);
    }
    dot6k(d);
}
#define EIGHT(b) ONE(b); ONE((b) + 1); ONE((b) + 2); ONE((b) + 3); ONE((b) + 4); ONE((b) + 5); ONE((b) + 6); ONE((b) + 7)

static void out(const char *s)
{
    while (*s) {
        while (!(UCSR0A & _BV(UDRE0))) {
        }
        UDR0 = (uint8_t)*s++;
    }
}

int main(void)
{
    static const uint32_t edges[] = {0, 1, 0xFFFFFFFFUL, 0x80000000UL, 0x7FFFFFFFUL, 0x00FF00FFUL, 0xFF00FF00UL, 0x12345678UL};
    char line[64];
    UCSR0B = _BV(TXEN0);
    uint32_t s = 12345;
    for (uint16_t i = 0; i < 4000; i++) {
        s = s * 1664525UL + 1013904223UL;
        src = i < sizeof edges / sizeof edges[0] ? edges[i] : s;
        EIGHT(0);
        EIGHT(8);
        EIGHT(16);
        EIGHT(24);
        mac(i < sizeof edges / sizeof edges[0] ? edges[i] : s ^ 0x5A5AA5A5UL);
        mul_hi(src, (uint16_t)(s >> 7));
        dot6(s ^ 0x3C3CC3C3UL);
        if (i < 500) dot6k_random(s ^ 0x6C6CC6C6UL);
    }
    {   /* the extremes: d +-2^14 each way and the small ends */
        static const int16_t ext[] = {16384, -16384, 16383, -16383, 0, 1, -1};
        for (uint8_t j = 0; j < sizeof ext / sizeof ext[0]; j++) {
            int16_t d[6];
            for (uint8_t m = 0; m < 6; m++) d[m] = ext[(j + 3 * m) % (sizeof ext / sizeof ext[0])];
            dot6k(d);
        }
    }
    static const uint16_t bs[] = {0, 1, 0x7FFF, 0x8000, 0xFFFF, 0x00FF, 0xFF00, 41943U, 3196U};
    for (uint8_t i = 0; i < sizeof edges / sizeof edges[0]; i++)
        for (uint8_t j = 0; j < sizeof bs / sizeof bs[0]; j++) mul_hi(edges[i], bs[j]);
    {   /* the extremes of six terms: +-2^14 each way (the sum stays within int32) */
        static const int16_t ext[] = {16384, -16384, 16383, -16383, 0, 1, -1};
        for (uint8_t i = 0; i < sizeof ext / sizeof ext[0]; i++)
            for (uint8_t j = 0; j < sizeof ext / sizeof ext[0]; j++) {
                int16_t k[6], d[6];
                int32_t want = 0;
                for (uint8_t m = 0; m < 6; m++) {
                    k[m] = ext[(i + m) % (sizeof ext / sizeof ext[0])];
                    d[m] = ext[(j + 2 * m) % (sizeof ext / sizeof ext[0])];
                    want += (int32_t)k[m] * d[m];
                }
                if (fix_dot6_ss(k, d) != want) bad++;
                checked++;
            }
    }
    static const int16_t ends[] = {0, 1, -1, INT16_MAX, INT16_MIN, 255, 256, -256, -255};
    for (uint8_t i = 0; i < sizeof ends / sizeof ends[0]; i++)
        for (uint8_t j = 0; j < sizeof ends / sizeof ends[0]; j++) mac((uint16_t)ends[i] | (uint32_t)(uint16_t)ends[j] << 16);
    snprintf(line, sizeof line, "fixmath check: %lu bad of %lu\n", (unsigned long)bad, (unsigned long)checked);
    out(line);
    while (!(UCSR0A & _BV(TXC0))) {
    }
    cli();
    sleep_cpu();
    for (;;) {
    }
}
