/* The gyro board's height filter (height.h). */
#include "height.h"

#if FW_BOARD_HAS_MS5611
#include "ahrs.h"
#include "fixmath.h"
#include "ms5611.h"
#include "vertical.h"

#define DP_MAX_Q8 (7000L << 8)          /* +-7000 Pa: some 600 m, past any height flown here */
#define BIAS_MAX_Q24 (1L << 24)         /* the accelerometer's vertical bias within 1 m/s^2 */
#define VZ_MAX_Q24 (100L << 24)
#define H_MAX_U (1L << 30)
_Static_assert(FW_GF_H_EVERY == 2 && FW_VERT_H_SHIFT >= 2, "the filter on odd ticks: a step of two ticks' h");

void height_init(fc_t *fc)
{
    height_t *h = &fc->height;
    h->ref_ok = 0;
    h->seq = fc->baro.seq;
    h->bias_q24 = 0;
    h->e_u = 0;
}

uint8_t height_usable(const fc_t *fc) { return fc->height.ref_ok && !ms5611_failed(fc); }

/* S (h units a Pa) and the second order's factor for this reference: two divides, at 50 Hz on the ground */
static void scale(height_t *h)
{
    uint32_t p0 = (uint32_t)(h->p0_q8 >> 8);
    if (p0 < 50000UL) p0 = 50000UL; /* 5.5 km: no craft here starts higher (and S fits) */
    uint16_t t0_q6 = (uint16_t)(FW_GF_T0_Q6_REF + fix_asr32(((int32_t)p0 - FW_GF_P_REF) * (int32_t)FW_GF_T0_Q6_PER_PA_Q16, 16));
    uint16_t a = (uint16_t)fix_udiv(FW_GF_BARO_N, p0);
    h->s_u = fix_mul_uu(a, t0_q6) >> 12;
    h->k2 = (uint16_t)fix_udiv(FW_GF_BARO_N2, p0);
}
_Static_assert(FW_GF_BARO_N / 50000UL < 65536UL && FW_GF_BARO_N2 / 50000UL < 65536UL, "16-bit factors down to 50 kPa");

static uint8_t fresh(fc_t *fc)
{
    if (fc->baro.seq == fc->height.seq || !ms5611_ready(fc)) return 0;
    fc->height.seq = fc->baro.seq;
    return 1;
}

void height_ground(fc_t *fc)
{
    height_t *h = &fc->height;
    h->e_u = 0;
    h->h_baro_u = 0;
    /* before a flight the accelerometer's 1 g is measured again (ahrs.h): its bias from zero */
    if (fc->phase != PHASE_FLYING) h->bias_q24 = 0;
    h->usable_last = height_usable(fc);
    if (!fresh(fc)) return;
    int32_t p_q8 = fc->baro.press_pa * 256L;
    if (!h->ref_ok) {
        h->p0_q8 = p_q8;
        h->ref_ok = 1;
    } else {
        h->p0_q8 += fix_mul_u16(p_q8 - h->p0_q8, FW_GF_BARO_REF_K_Q16, 16);
    }
    scale(h);
}

/* the last pressure's height over the reference, h units */
static int32_t baro_height(const fc_t *fc)
{
    const height_t *h = &fc->height;
    int32_t dp = fix_clamp(h->p0_q8 - fc->baro.press_pa * 256L, -DP_MAX_Q8, DP_MAX_Q8);
    int32_t lin = fix_mul_u16(dp, (uint16_t)(h->s_u >> 2), 16) * 1024L; /* dp S: Pa Q8 x S/4 >> 16, x 2^10 */
    return lin + fix_mul_u16(ahrs_mul_s32s16(lin, (int16_t)(dp >> 8), 16), h->k2, 16);
}

void height_step(fc_t *fc)
{
    height_t *h = &fc->height;
    uint8_t usable = height_usable(fc);
    h->lost = h->usable_last && !usable; /* this tick: the vertical law's fallback begins afresh (vertical.c) */
    h->usable_last = usable;
    if (usable && fresh(fc)) {
        h->h_baro_u = baro_height(fc);
        h->e_u = h->h_baro_u - fc->h_u;
    } else if (!usable) {
        h->e_u = 0; /* the accelerometer alone */
        vertical_drift(fc); /* ...and the fallback's bounds on its drift grow, as the paper board's */
    }
    /* the filter itself at 200 Hz, a step of two ticks (its time constant is 3 s; the vertical law
     * reads the last estimate between): on odd ticks, where the angle loop is not (stabilize.c) */
    if (!(fc->ticks & 1U)) return;
    int32_t e = fix_clamp(h->e_u, -H_MAX_U / 8, H_MAX_U / 8);
    h->bias_q24 = fix_clamp(h->bias_q24 + fix_mul_u16(e, FW_GF_H_K3_Q24, 24), -BIAS_MAX_Q24, BIAS_MAX_Q24);
    int32_t a = ahrs_accel_up_q24(fc) + h->bias_q24;
    fc->vz_q24 = fix_clamp(fc->vz_q24 + fix_mul_u16(a, FW_GF_H_DT_Q23, 23) + fix_mul_u16(e, FW_GF_H_K2_Q20, 20),
                           -VZ_MAX_Q24, VZ_MAX_Q24);
    fc->h_u = fix_clamp(fc->h_u + fix_asr32(fc->vz_q24 + (1L << (FW_VERT_H_SHIFT - 2)), FW_VERT_H_SHIFT - 1) +
                            fix_mul_u16(e, FW_GF_H_K1_Q23, 23),
                        -H_MAX_U, H_MAX_U);
}
#endif
