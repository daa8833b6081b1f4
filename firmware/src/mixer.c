#include "mixer.h"
#include "fixmath.h"
#include "rom.h"
#include "generated/fw_config.h"

static const int8_t patterns[2][3][6] = {FW_X_PATTERN, FW_PLUS_PATTERN};
static const uint16_t curve_rpm[FW_CURVE_N] = FW_CURVE_RPM;
static const uint16_t curve_halfus[FW_CURVE_N] = FW_CURVE_HALFUS;
/* uint16: a slope of 2^16 or more fails the build (-Woverflow), so one 16x16 product is exact */
static const uint16_t halfus_per_rpm_q16[FW_CURVE_N - 1] = FW_CURVE_HALFUS_PER_RPM_Q16;
/* the ESC curve at every pulse in (first, last], from the generator's interpolation */
const uint16_t mixer_rpm_by_halfus[FW_RPM_BY_HALFUS_N] ROM_TABLE = FW_RPM_BY_HALFUS; /* and this */
_Static_assert(FW_RPM_BY_HALFUS_N == FW_CURVE_HALFUS_LAST - FW_CURVE_HALFUS_FIRST, "one entry a pulse step");

int8_t mixer_pattern(uint8_t frame_mode, uint8_t axis, uint8_t motor)
{
    return patterns[frame_mode ? 1 : 0][axis][motor];
}

/* One motor's differential, the pattern's factors constants (the frame's branch below inlines
 * this for each frame and motor: products by 0, +-1, +-2 fold to nothing, a move, an add), and
 * its square into the sum: the same integers as the loop over the table gave. */
#define MIX_MOTOR(P, i) \
    do { \
        /* |p| <= 2, |u| < 1000: within 16 bits */ \
        int16_t d2 = (int16_t)((P)[0][i] * u0 + (P)[1][i] * u1 + (P)[2][i] * u2); \
        d[i] = (int16_t)(d2 >> 1); /* the patterns are in halves; a shift, not a ~650-cycle divide */ \
        sum_d2 += fix_mul_ss(d[i], d[i]); /* 16x16 -> 32 */ \
    } while (0)
#define MIX_FRAME(P) \
    do { \
        MIX_MOTOR(P, 0); \
        MIX_MOTOR(P, 1); \
        MIX_MOTOR(P, 2); \
        MIX_MOTOR(P, 3); \
        MIX_MOTOR(P, 4); \
        MIX_MOTOR(P, 5); \
    } while (0)

void mixer_mix(uint8_t frame_mode, uint16_t collective, const int16_t u[3], uint16_t rpm[6])
{
    int16_t d[6];
    int32_t sum_d2 = 0;
    const int16_t u0 = u[0], u1 = u[1], u2 = u[2]; /* the three axes in registers, not a loop */
    if (frame_mode) MIX_FRAME(patterns[1]);
    else MIX_FRAME(patterns[0]);
    /* Thrust goes with the sum of squares: sum (c' + d_i)^2 = 6 c^2 needs c' = c - sum d_i^2 / 12c
     * (the differentials cancel to first order). Without this, yaw at +-735 rpm would climb. */
    int32_t c = collective;
    if (c > 0) c -= (int32_t)fix_udiv((uint32_t)(sum_d2 + 6 * c), (uint32_t)(12 * c)); /* quotient ~0..150 */
    for (uint8_t i = 0; i < 6; i++) {
        int32_t w = c + d[i];
        if (w < FW_IDLE_RPM) w = FW_IDLE_RPM;
        if (w > FW_MAX_RPM) w = FW_MAX_RPM;
        rpm[i] = (uint16_t)w;
    }
}

/* On four motors (mixer.h): the lost one and its opposite stopped, the others at the collective
 * that gives the same thrust (x sqrt(6/4)) plus the four-motor patterns' roll and pitch; no yaw. */
static const int8_t lost_patterns[6][2][6] ROM_TABLE = FW_X_LOST_PATTERN;
static const uint8_t opposite[6] ROM_TABLE = FW_X_OPPOSITE;

void mixer_mix_lost(uint8_t lost, uint16_t collective, const int16_t u[3], uint16_t rpm[6])
{
    uint8_t l = (uint8_t)(lost - 1), o = ROM_U8(&opposite[l]);
    int16_t d[6];
    int32_t sum_d2 = 0;
    for (uint8_t i = 0; i < 6; i++) {
        /* |p| <= 4 halves, |u| <= 1200: within 16 bits */
        int16_t d2 = (int16_t)((int8_t)ROM_U8(&lost_patterns[l][0][i]) * u[0] + (int8_t)ROM_U8(&lost_patterns[l][1][i]) * u[1]);
        d[i] = (int16_t)(d2 >> 1);
        sum_d2 += fix_mul_ss(d[i], d[i]);
    }
    int32_t c = (int32_t)fix_mul_uu(collective, FW_LOST_RPM_K_Q14) >> 14;
    if (c > 0) c -= (int32_t)fix_udiv((uint32_t)(sum_d2 + 4 * c), (uint32_t)(8 * c)); /* four motors' squares */
    for (uint8_t i = 0; i < 6; i++) {
        int32_t w = c + d[i];
        if (w < FW_IDLE_RPM) w = FW_IDLE_RPM;
        if (w > FW_MAX_RPM) w = FW_MAX_RPM;
        rpm[i] = (i == l || i == o) ? 0 : (uint16_t)w;
    }
}
_Static_assert(FW_LOST_RPM_K_Q14 < 32768, "the collective's factor, Q14");

/* Piecewise-linear interpolation with the generator's Q16 slopes, rounded to nearest, clamped:
 * one 16x16 -> 32 product (dx and the slope both fit 16 bits; dx * slope + 2^15 < 2^32), no
 * divide. The segment is the first whose upper end is >= rpm. */
#define PULSE_SEGMENT(k) \
    if (rpm <= curve_rpm[k]) { \
        uint32_t p = fix_mul_uu((uint16_t)(rpm - curve_rpm[(k) - 1]), halfus_per_rpm_q16[(k) - 1]) + 32768U; \
        return (uint16_t)(curve_halfus[(k) - 1] + (uint16_t)(p >> 16)); \
    }
__attribute__((always_inline)) static inline uint16_t pulse_for_rpm(uint16_t rpm)
{
    if (rpm <= curve_rpm[0]) return curve_halfus[0];
    /* the loop over the segments, its first three unrolled: the tables' entries fold into constants */
    PULSE_SEGMENT(1)
#if FW_CURVE_N > 2
    PULSE_SEGMENT(2)
#endif
#if FW_CURVE_N > 3
    PULSE_SEGMENT(3)
#endif
    for (uint8_t k = 4; k < FW_CURVE_N; k++) PULSE_SEGMENT(k)
    return curve_halfus[FW_CURVE_N - 1];
}
#undef PULSE_SEGMENT

uint16_t mixer_pulse_for_rpm(uint16_t rpm) { return pulse_for_rpm(rpm); }

/* the six in one loop, the interpolation inlined: no call a motor */
void mixer_pulses(const uint16_t rpm[6], uint16_t halfus[6])
{
    for (uint8_t i = 0; i < 6; i++) halfus[i] = pulse_for_rpm(rpm[i]);
}

/* The same interpolation the other way, read from the generator's table (it runs six times a
 * flying tick, in the model; tests/firmware/test_firmware_math.py checks every input). */
uint16_t mixer_rpm_for_pulse(uint16_t halfus)
{
    return mixer_rpm_for_pulse_inline(halfus);
}
