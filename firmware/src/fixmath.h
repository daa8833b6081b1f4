/* Fixed-point helpers: identical results on the AVR and the host (no float anywhere). */
#ifndef FIXMATH_H
#define FIXMATH_H

#include <stdint.h>

#define Q24_ONE ((int32_t)1 << 24)

/* atan2(y, x) in Q24 radians (-pi..pi], by 16-step CORDIC. |error| < 4e-5 rad. */
int32_t fix_atan2(int32_t y, int32_t x);
/* floor(sqrt(v)) */
uint32_t fix_isqrt(uint32_t v);
int32_t fix_clamp(int32_t v, int32_t lo, int32_t hi);
/* (a * b) >> shift with a 64-bit product, rounding toward -infinity */
static inline int32_t fix_mul_shift(int32_t a, int32_t b, uint8_t shift)
{
    return (int32_t)(((int64_t)a * (int64_t)b) >> shift);
}

#endif
