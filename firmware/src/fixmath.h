/* Fixed-point helpers: identical results on the AVR and the host (no float anywhere). */
#ifndef FIXMATH_H
#define FIXMATH_H

#include <stdint.h>

#define Q24_ONE ((int32_t)1 << 24)

/* 16x16 -> 32 products. On the AVR by MUL inline (four 8x8 products, ~15 cycles) instead of a
 * call to libgcc's __umulhisi3 / __usmulhisi3 / __mulhisi3 (~30-45 cycles with the call and its
 * fixed registers); on the host the plain C product. Both give the exact product (it always fits
 * 32 bits), so the two builds agree bit for bit by construction.
 * MUL leaves its result in r1:r0: r0 (__tmp_reg__) is free for asm to use, r1 (__zero_reg__)
 * must be zero again when the asm ends (clr). A signed factor is taken as unsigned, then
 * corrected: a = ua - 2^16 when a < 0, so a b = ua b - 2^16 b (mod 2^32). */
#ifdef __AVR__
#define FIX_MUL_UU_ASM \
    "clr %[z]\n\t" \
    "mul %A[a], %A[b]\n\t" \
    "movw %A[p], __tmp_reg__\n\t" \
    "mul %B[a], %B[b]\n\t" \
    "movw %C[p], __tmp_reg__\n\t" \
    "mul %A[a], %B[b]\n\t" \
    "add %B[p], __tmp_reg__\n\t" \
    "adc %C[p], __zero_reg__\n\t" \
    "adc %D[p], %[z]\n\t" \
    "mul %B[a], %A[b]\n\t" \
    "add %B[p], __tmp_reg__\n\t" \
    "adc %C[p], __zero_reg__\n\t" \
    "adc %D[p], %[z]\n\t" \
    "clr __zero_reg__\n\t"
/* p -= 2^16 b if a < 0 (a's sign bit) */
#define FIX_MUL_FIX_A_ASM \
    "sbrs %B[a], 7\n\t" \
    "rjmp 1f\n\t" \
    "sub %C[p], %A[b]\n\t" \
    "sbc %D[p], %B[b]\n\t" \
    "1:\n\t"
/* p -= 2^16 a if b < 0 */
#define FIX_MUL_FIX_B_ASM \
    "sbrs %B[b], 7\n\t" \
    "rjmp 2f\n\t" \
    "sub %C[p], %A[a]\n\t" \
    "sbc %D[p], %B[a]\n\t" \
    "2:\n\t"
__attribute__((always_inline)) static inline uint32_t fix_mul_uu(uint16_t a, uint16_t b)
{
    uint32_t p;
    uint8_t z;
    __asm__(FIX_MUL_UU_ASM : [p] "=&r"(p), [z] "=&r"(z) : [a] "r"(a), [b] "r"(b));
    return p;
}
__attribute__((always_inline)) static inline int32_t fix_mul_su(int16_t a, uint16_t b)
{
    int32_t p;
    uint8_t z;
    __asm__(FIX_MUL_UU_ASM FIX_MUL_FIX_A_ASM : [p] "=&r"(p), [z] "=&r"(z) : [a] "r"(a), [b] "r"(b));
    return p;
}
__attribute__((always_inline)) static inline int32_t fix_mul_ss(int16_t a, int16_t b)
{
    int32_t p;
    uint8_t z;
    __asm__(FIX_MUL_UU_ASM FIX_MUL_FIX_A_ASM FIX_MUL_FIX_B_ASM
            : [p] "=&r"(p), [z] "=&r"(z) : [a] "r"(a), [b] "r"(b));
    return p;
}
/* s + a b, a sum of signed 16x16 products (it must fit 32 bits, as in C): the AVR's signed
 * multiplies (MULS, MULSU) added into the sum in place, no sign corrections and no product in
 * between. MULSU leaves the product's sign in C: "sbc high, zero" extends it into the top byte. */
__attribute__((always_inline)) static inline int32_t fix_mac_ss(int32_t s, int16_t a, int16_t b)
{
    uint8_t z;
    __asm__("clr %[z]\n\t"
            "muls %B[a], %B[b]\n\t"
            "add %C[s], __tmp_reg__\n\t"
            "adc %D[s], __zero_reg__\n\t"
            "mul %A[a], %A[b]\n\t"
            "add %A[s], __tmp_reg__\n\t"
            "adc %B[s], __zero_reg__\n\t"
            "adc %C[s], %[z]\n\t"
            "adc %D[s], %[z]\n\t"
            "mulsu %B[a], %A[b]\n\t"
            "sbc %D[s], %[z]\n\t"
            "add %B[s], __tmp_reg__\n\t"
            "adc %C[s], __zero_reg__\n\t"
            "adc %D[s], %[z]\n\t"
            "mulsu %B[b], %A[a]\n\t"
            "sbc %D[s], %[z]\n\t"
            "add %B[s], __tmp_reg__\n\t"
            "adc %C[s], __zero_reg__\n\t"
            "adc %D[s], %[z]\n\t"
            "clr __zero_reg__\n\t"
            : [s] "+r"(s), [z] "=&r"(z) : [a] "a"(a), [b] "a"(b));
    return s;
}
/* floor(a b / 2^16) for a signed 32-bit a and an unsigned 16-bit b (|a b| < 2^47: it fits 32
 * bits), exactly the 64-bit product's bits 16..47: the eight 8x8 products of a's four bytes and b's
 * two, unsigned, added into place (the lowest byte, a0 b0's low half, carries nothing and is
 * dropped), then the sign: a = ua - 2^32 when a < 0, so a b = ua b - 2^32 b. */
__attribute__((always_inline)) static inline int32_t fix_mul_s32u16_hi(int32_t a, uint16_t b)
{
    int32_t p;
    uint8_t z, t;
    __asm__("clr %[z]\n\t"
            "mul %A[a], %A[b]\n\t"
            "mov %[t], __zero_reg__\n\t"
            "mul %B[a], %B[b]\n\t"
            "movw %A[p], __tmp_reg__\n\t"
            "mul %D[a], %B[b]\n\t"
            "movw %C[p], __tmp_reg__\n\t"
            "mul %A[a], %B[b]\n\t"
            "add %[t], __tmp_reg__\n\t"
            "adc %A[p], __zero_reg__\n\t"
            "adc %B[p], %[z]\n\t"
            "adc %C[p], %[z]\n\t"
            "adc %D[p], %[z]\n\t"
            "mul %B[a], %A[b]\n\t"
            "add %[t], __tmp_reg__\n\t"
            "adc %A[p], __zero_reg__\n\t"
            "adc %B[p], %[z]\n\t"
            "adc %C[p], %[z]\n\t"
            "adc %D[p], %[z]\n\t"
            "mul %C[a], %A[b]\n\t"
            "add %A[p], __tmp_reg__\n\t"
            "adc %B[p], __zero_reg__\n\t"
            "adc %C[p], %[z]\n\t"
            "adc %D[p], %[z]\n\t"
            "mul %C[a], %B[b]\n\t"
            "add %B[p], __tmp_reg__\n\t"
            "adc %C[p], __zero_reg__\n\t"
            "adc %D[p], %[z]\n\t"
            "mul %D[a], %A[b]\n\t"
            "add %B[p], __tmp_reg__\n\t"
            "adc %C[p], __zero_reg__\n\t"
            "adc %D[p], %[z]\n\t"
            "clr __zero_reg__\n\t"
            "sbrs %D[a], 7\n\t"
            "rjmp 1f\n\t"
            "sub %C[p], %A[b]\n\t"
            "sbc %D[p], %B[b]\n\t"
            "1:\n\t"
            : [p] "=&r"(p), [z] "=&r"(z), [t] "=&r"(t) : [a] "r"(a), [b] "r"(b));
    return p;
}
/* the sum of six signed 16x16 products k[i] d[i] (it must fit 32 bits, as in C): fix_mac_ss's
 * body six times, the factors read by post-increment (no reloads of the pointers between terms) */
#define FIX_MAC_ASM \
    "ld %[k0], %a[kp]+\n\t" \
    "ld %[k1], %a[kp]+\n\t" \
    "ld %[d0], %a[dp]+\n\t" \
    "ld %[d1], %a[dp]+\n\t" \
    "muls %[k1], %[d1]\n\t" \
    "add %C[s], __tmp_reg__\n\t" \
    "adc %D[s], __zero_reg__\n\t" \
    "mul %[k0], %[d0]\n\t" \
    "add %A[s], __tmp_reg__\n\t" \
    "adc %B[s], __zero_reg__\n\t" \
    "adc %C[s], %[z]\n\t" \
    "adc %D[s], %[z]\n\t" \
    "mulsu %[k1], %[d0]\n\t" \
    "sbc %D[s], %[z]\n\t" \
    "add %B[s], __tmp_reg__\n\t" \
    "adc %C[s], __zero_reg__\n\t" \
    "adc %D[s], %[z]\n\t" \
    "mulsu %[d1], %[k0]\n\t" \
    "sbc %D[s], %[z]\n\t" \
    "add %B[s], __tmp_reg__\n\t" \
    "adc %C[s], __zero_reg__\n\t" \
    "adc %D[s], %[z]\n\t"
__attribute__((always_inline)) static inline int32_t fix_dot6_ss(const int16_t k[6], const int16_t d[6])
{
    int32_t s;
    uint8_t z, k0, k1, d0, d1;
    __asm__("clr %[z]\n\t"
            "clr %A[s]\n\t"
            "clr %B[s]\n\t"
            "movw %C[s], %A[s]\n\t"
            FIX_MAC_ASM FIX_MAC_ASM FIX_MAC_ASM FIX_MAC_ASM FIX_MAC_ASM FIX_MAC_ASM
            "clr __zero_reg__\n\t"
            : [s] "=&r"(s), [z] "=&r"(z), [k0] "=&a"(k0), [k1] "=&a"(k1), [d0] "=&a"(d0), [d1] "=&a"(d1),
              [kp] "+e"(k), [dp] "+e"(d)
            : "m"(*(const int16_t(*)[6])k), "m"(*(const int16_t(*)[6])d));
    return s;
}
#undef FIX_MAC_ASM
/* the same sum for six factors known at compile time (the "n" operands: the caller's constants,
 * folded where it is inlined): each factor is an immediate (LDI), d[i] read at its displacement
 * from one pointer, and a zero factor's term (its product 0) left out by the assembler (.if) */
#define FIX_MACK_ASM(n) \
    ".if %[k" #n "]\n\t" \
    "ldd %[d0], %a[dp]+2*" #n "\n\t" \
    "ldd %[d1], %a[dp]+2*" #n "+1\n\t" \
    "ldi %[c0], lo8(%[k" #n "])\n\t" \
    "ldi %[c1], hi8(%[k" #n "])\n\t" \
    "muls %[c1], %[d1]\n\t" \
    "add %C[s], __tmp_reg__\n\t" \
    "adc %D[s], __zero_reg__\n\t" \
    "mul %[c0], %[d0]\n\t" \
    "add %A[s], __tmp_reg__\n\t" \
    "adc %B[s], __zero_reg__\n\t" \
    "adc %C[s], %[z]\n\t" \
    "adc %D[s], %[z]\n\t" \
    "mulsu %[c1], %[d0]\n\t" \
    "sbc %D[s], %[z]\n\t" \
    "add %B[s], __tmp_reg__\n\t" \
    "adc %C[s], __zero_reg__\n\t" \
    "adc %D[s], %[z]\n\t" \
    "mulsu %[d1], %[c0]\n\t" \
    "sbc %D[s], %[z]\n\t" \
    "add %B[s], __tmp_reg__\n\t" \
    "adc %C[s], __zero_reg__\n\t" \
    "adc %D[s], %[z]\n\t" \
    ".endif\n\t"
__attribute__((always_inline)) static inline int32_t fix_dot6_ks(int16_t k0, int16_t k1, int16_t k2, int16_t k3, int16_t k4,
                                                                 int16_t k5, const int16_t d[6])
{
    int32_t s;
    uint8_t z, c0, c1, d0, d1;
    __asm__("clr %[z]\n\t"
            "clr %A[s]\n\t"
            "clr %B[s]\n\t"
            "movw %C[s], %A[s]\n\t"
            FIX_MACK_ASM(0) FIX_MACK_ASM(1) FIX_MACK_ASM(2) FIX_MACK_ASM(3) FIX_MACK_ASM(4) FIX_MACK_ASM(5)
            "clr __zero_reg__\n\t"
            : [s] "=&r"(s), [z] "=&r"(z), [c0] "=&a"(c0), [c1] "=&a"(c1), [d0] "=&a"(d0), [d1] "=&a"(d1)
            : [dp] "b"(d), "m"(*(const int16_t(*)[6])d), [k0] "n"(k0), [k1] "n"(k1), [k2] "n"(k2), [k3] "n"(k3),
              [k4] "n"(k4), [k5] "n"(k5));
    return s;
}
#undef FIX_MACK_ASM
#else
__attribute__((always_inline)) static inline int32_t fix_mul_s32u16_hi(int32_t a, uint16_t b)
{
    return (int32_t)(((int64_t)a * b) >> 16);
}
__attribute__((always_inline)) static inline int32_t fix_dot6_ss(const int16_t k[6], const int16_t d[6])
{
    int32_t s = 0;
    for (uint8_t i = 0; i < 6; i++) s += (int32_t)k[i] * d[i];
    return s;
}
__attribute__((always_inline)) static inline int32_t fix_dot6_ks(int16_t k0, int16_t k1, int16_t k2, int16_t k3, int16_t k4,
                                                                 int16_t k5, const int16_t d[6])
{
    const int16_t k[6] = {k0, k1, k2, k3, k4, k5};
    return fix_dot6_ss(k, d);
}
__attribute__((always_inline)) static inline uint32_t fix_mul_uu(uint16_t a, uint16_t b) { return (uint32_t)a * b; }
__attribute__((always_inline)) static inline int32_t fix_mul_su(int16_t a, uint16_t b) { return (int32_t)a * b; }
__attribute__((always_inline)) static inline int32_t fix_mul_ss(int16_t a, int16_t b) { return (int32_t)a * b; }
__attribute__((always_inline)) static inline int32_t fix_mac_ss(int32_t s, int16_t a, int16_t b) { return s + (int32_t)a * b; }
#endif

/* v >> n (0..31), arithmetic (fix_asr32) or logical (fix_lsr32): exactly C's shift.
 * avr-gcc (-Os and -O2 alike) shifts an int32 by a constant other than 8, 16 or 24 in a loop,
 * one bit a step (~6 cycles a bit). Here, for a count known at compile time, whole bytes are
 * register moves and the rest is unrolled, 4 cycles a bit; for 5..7 bits, one byte further and
 * back left with the dropped byte's bits rotated in: floor(v / 2^(8b + r)) =
 * floor(v / 2^(8b + 8)) * 2^(8 - r) + (byte b of v) >> r. A count known only at run time takes
 * C's shift. Checked against C's shift for every count on the AVR (tests/firmware). */
#ifdef __AVR__
#define FIX_SHR_BITS_ASM(first) \
    ".rept %[k]\n\t" first " %D[x]\n\tror %C[x]\n\tror %B[x]\n\tror %A[x]\n\t.endr"
#define FIX_ROL_IN_ASM ".rept %[k]\n\tlsl %[l]\n\trol %A[x]\n\trol %B[x]\n\trol %C[x]\n\trol %D[x]\n\t.endr"
/* one body for both: T the type, first the top byte's shift (asr keeps the sign, lsr brings 0) */
#define FIX_SHIFT_RIGHT(name, T, first) \
    __attribute__((always_inline)) static inline T name(T v, uint8_t n) \
    { \
        if (!__builtin_constant_p(n)) return v >> n; /* a count known only at run time: C's loop */ \
        uint8_t b = (uint8_t)(n / 8U), r = (uint8_t)(n % 8U); \
        if (r >= 5 && b < 3) { \
            uint8_t lo = (uint8_t)(v >> (8U * b)); \
            v >>= 8U * (b + 1U); \
            __asm__(FIX_ROL_IN_ASM : [x] "+r"(v), [l] "+r"(lo) : [k] "n"(8 - r)); \
        } else { \
            v >>= 8U * b; \
            if (r) __asm__(FIX_SHR_BITS_ASM(first) : [x] "+r"(v) : [k] "n"(r)); \
        } \
        return v; \
    }
FIX_SHIFT_RIGHT(fix_asr32, int32_t, "asr")
FIX_SHIFT_RIGHT(fix_lsr32, uint32_t, "lsr")
#undef FIX_SHIFT_RIGHT
#else
__attribute__((always_inline)) static inline int32_t fix_asr32(int32_t v, uint8_t n) { return v >> n; }
__attribute__((always_inline)) static inline uint32_t fix_lsr32(uint32_t v, uint8_t n) { return v >> n; }
#endif

/* atan2(y, x) in Q24 radians (-pi..pi], by a 64-segment table. |error| < 4e-5 rad (checked by
 * tests/firmware/test_firmware_math.py). */
int32_t fix_atan2(int32_t y, int32_t x);
/* fix_atan2(y, x), the same result, for inputs that fit 16 bits (the accelerometer's) */
int32_t fix_atan2_s16(int16_t y, int16_t x);
/* floor(sqrt(v)) */
uint32_t fix_isqrt(uint32_t v);
#define FIX_PI_Q24 52707179L /* pi, Q24 rad */
/* an angle within (-2 pi, 2 pi) back into [-pi, pi]: the short way round */
static inline int32_t fix_wrap_pi(int32_t a)
{
    if (a > FIX_PI_Q24) return a - 2 * FIX_PI_Q24;
    if (a < -FIX_PI_Q24) return a + 2 * FIX_PI_Q24;
    return a;
}
static inline int32_t fix_clamp(int32_t v, int32_t lo, int32_t hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}
/* floor(n / d), d > 0, by shift and subtract: one step per quotient bit, so a small quotient
 * costs a fraction of avr-libc's ~650-cycle 32-bit divide */
uint32_t fix_udiv(uint32_t n, uint32_t d);
/* (a * b) >> shift for 16 <= shift <= 47: exactly what the 64-bit product gives (rounding
 * toward -infinity), from fix_mul_s32u16_hi (eight 8x8 products) instead of __muldi3 and a
 * 64-bit shift. */
__attribute__((always_inline)) static inline int32_t fix_mul_u16(int32_t a, uint16_t b, uint8_t shift)
{
    return fix_asr32(fix_mul_s32u16_hi(a, b), (uint8_t)(shift - 16));
}

#endif
