/* The MS5611's arithmetic (ms5611_calc.h). The datasheet writes "/ 2^n": here arithmetic
 * shifts (a floor), the same on both compilers; TEMP and the products stay inside the ranges
 * the datasheet's table gives (dT 25 bits, OFF and SENS 41 bits, D1 x SENS 58 bits: int64, but
 * built from 32x16 products, the AVR's 64-bit multiply taking ~1,000 cycles). */
#include "ms5611_calc.h"
#include "fixmath.h"

uint8_t ms5611_crc4(const uint16_t prom[8])
{
    uint16_t rem = 0;
    for (uint8_t i = 0; i < 16; i++) {
        uint16_t w = prom[i >> 1];
        if (i == 15) w &= 0xFF00u; /* the CRC's own nibble (and word 7's low byte) out of the sum */
        rem ^= (i & 1) ? (uint16_t)(w & 0x00FFu) : (uint16_t)(w >> 8);
        for (uint8_t b = 0; b < 8; b++) rem = (rem & 0x8000u) ? (uint16_t)((rem << 1) ^ 0x3000u) : (uint16_t)(rem << 1);
    }
    return (uint8_t)((rem >> 12) & 0x0F);
}

uint8_t ms5611_prom_ok(const uint16_t prom[8])
{
    uint16_t all_or = 0, all_and = 0xFFFFu;
    for (uint8_t i = 0; i < 8; i++) {
        all_or |= prom[i];
        all_and &= prom[i];
    }
    if (all_or == 0 || all_and == 0xFFFFu) return 0;
    return ms5611_crc4(prom) == (prom[7] & 0x0F);
}

/* a b for a 32-bit a (|a b| < 2^47) and a 16-bit b: floor(a b / 2^16), and the low 16 bits in
 * lo; fixmath.h's 32x16 product on the AVR, so that the products below need no 64-bit multiply */
static int32_t mul_hi(int32_t a, uint16_t b, uint16_t *lo)
{
    *lo = (uint16_t)fix_mul_uu((uint16_t)a, b);
    return fix_mul_s32u16_hi(a, b);
}

#define TEMP_MIN (-4000) /* the part's range, -40..85 degC: past it the second order's squares would */
#define TEMP_MAX 8500    /* leave 32 bits, and a reading there is a fault anyway */

int16_t ms5611_temperature(const uint16_t prom[8], uint32_t d2, int64_t *off, int64_t *sens)
{
    uint16_t lo;
    /* dT = D2 - C5 x 2^8; TEMP = 2000 + dT x C6 / 2^23 */
    int32_t dt = (int32_t)d2 - ((int32_t)prom[5] << 8);
    int32_t temp = 2000 + (mul_hi(dt, prom[6], &lo) >> 7);
    /* OFF = C2 x 2^16 + C4 x dT / 2^7 = (C2 x 2^7 + hi) x 2^9 + lo / 2^7, hi and lo the product's
     * parts: the floor of the whole, exactly; SENS = C1 x 2^15 + C3 x dT / 2^8 in the same way */
    int32_t hi = mul_hi(dt, prom[4], &lo);
    int64_t o = (int64_t)((int32_t)prom[2] * 128 + hi) * 512 + (lo >> 7);
    hi = mul_hi(dt, prom[3], &lo);
    int64_t s = (int64_t)((int32_t)prom[1] * 128 + hi) * 256 + (lo >> 8);
    if (temp < TEMP_MIN) temp = TEMP_MIN;
    if (temp > TEMP_MAX) temp = TEMP_MAX;
    if (temp < 2000) { /* the second order: T2 = dT^2 / 2^31, OFF2 = 5 (TEMP - 2000)^2 / 2, SENS2 = 5 (..)^2 / 4 */
        int32_t t2 = (int32_t)(((int64_t)dt * dt) >> 31);
        int32_t d = temp - 2000, sq = d * d; /* <= 6000^2: 5 sq fits 31 bits */
        int32_t off2 = (5 * sq) >> 1, sens2 = (5 * sq) >> 2;
        if (temp < -1500) { /* OFF2 += 7 (TEMP + 1500)^2, SENS2 += 11 (TEMP + 1500)^2 / 2 */
            d = temp + 1500;
            sq = d * d;
            off2 += 7 * sq;
            sens2 += (11 * sq) >> 1;
        }
        temp -= t2;
        o -= off2;
        s -= sens2;
    }
    *off = o;
    *sens = s;
    return (int16_t)temp;
}

int32_t ms5611_pressure(uint32_t d1, int64_t off, int64_t sens)
{
    return (int32_t)(((((int64_t)d1 * sens) >> 21) - off) >> 15);
}
