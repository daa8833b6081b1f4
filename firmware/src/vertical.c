#include "vertical.h"

#include "fixmath.h"
#include "height.h"
#include <hexsil_keys.h>

_Static_assert((uint64_t)FW_MAX_RPM * FW_THRUST_COUNTS_X16_Q32 < (1ULL << 32), "c K fits 32 bits");
_Static_assert(FW_VZ_PER_X16_Q8 < 65536 && FW_VERT_KP_Q16 < 65536 && FW_VZ_PER_H64 < 65536 &&
                   FW_FB_V_PER_RPM_Q24 < 65536 && FW_VERT_TRIM_K_Q20 < 65536 &&
                   FW_VERT_DESCENT_KI_Q20 < 65536 && FW_FB_FLOOR_PER_DEPTH_Q24 < 65536,
               "16-bit factors: 16x16 products");
_Static_assert((uint32_t)FW_VERT_TRIM_MAX_Q20 >> 20 < 2048 && FW_VERT_P_MAX_RPM < 2048,
               "the trim and the descent's integral are within +-2048 rpm (Q20 in 32 bits)");
_Static_assert(FW_VERT_HOLD_ERR_MAX_U >> 6 < 32768, "the height error >> 6 fits 16 bits");
_Static_assert(FW_LEVEL_SAMPLES_LOG2 <= 9, "the calibration's remainder (< 2^LOG2) times FW_VZ_PER_X16_Q8 fits 32 bits");

#define TRIM_RPM(f) ((int32_t)FW_HOVER_RPM + fix_asr32((f)->trim_q20, 20))
#define VZ_MAX_Q24 (100L << 24)            /* 100 m/s: past any fall from the heights flown */
#define E_MAX_Q24 ((32767L << FW_VERT_E_SHIFT))  /* the law's error, +-2 m/s: Q14 in 16 bits */
#define H_MAX_U (1L << 30)                 /* +-655 m: the heights stay far from int32's ends */

/* |f_z| the collective c gives in the airframe's model, counts x16: (c^2 K) >> 32 as c (c K) in
 * 16x16 pieces (c K fits 32 bits), exactly the 64-bit product's result */
static int32_t thrust_x16(uint16_t c)
{
    if (c > FW_MAX_RPM) c = FW_MAX_RPM;
    uint32_t ck = ((uint32_t)(uint16_t)(c * (uint16_t)(FW_THRUST_COUNTS_X16_Q32 >> 16)) << 16) +
                  fix_mul_uu(c, (uint16_t)(FW_THRUST_COUNTS_X16_Q32 & 0xFFFFU));
    return (int32_t)((fix_mul_uu(c, (uint16_t)(ck >> 16)) + (fix_mul_uu(c, (uint16_t)ck) >> 16)) >> 16);
}

/* the tick's model value, computed (the call below's slow path: the cached answer, the other
 * calls in a tick, need not save and restore this one's registers) */
__attribute__((noinline)) static void predict(fc_t *fc)
{
    uint16_t c = (uint16_t)((fc->c_lag_q8 + 128) >> 8);
    /* the trim's thrust, kept with the whole rpm it was computed for: the trim moves a few rpm
     * a flight, so this is one compare most ticks; a pure function's value, the same result */
    static uint16_t trim_c = 0;
    static int32_t trim_thrust = 0; /* thrust_x16(0) */
    uint16_t tc = (uint16_t)TRIM_RPM(fc);
    if (tc != trim_c) {
        trim_c = tc;
        trim_thrust = thrust_x16(tc);
    }
    fc->predicted_x16 = thrust_x16(c) + FW_ACC_COUNTS_PER_G_X16 - trim_thrust;
    fc->predicted_tick = fc->ticks;
    fc->predicted_valid = 1;
}

int32_t vertical_predicted_x16(fc_t *fc)
{
    if (fc->predicted_tick != fc->ticks || !fc->predicted_valid) predict(fc); /* once a tick: touchdown.c asks too */
    return fc->predicted_x16;
}

static void zero_estimate(fc_t *fc)
{
    fc->vz_q24 = 0;
    fc->h_u = 0;
    fc->h_hold_u = 0;
    fc->drift_v_q24 = 0;
    fc->drift_h_u = 0;
}

static void enter(fc_t *fc, uint8_t state)
{
    fc->vert_state = state;
    fc->vert_since_us = fc->now_us;
}

void vertical_reset(fc_t *fc)
{
    zero_estimate(fc);
    /* the calibration's mean on z, rounded to 1/16 count (accel.c): its remainder, r / 2^LOG2 of
     * a count x16, would read as a steady acceleration of up to 1/32 count (3 mm/s^2) */
    int32_t r = fc->level_sum[2] - (int32_t)(fc->acc_offset_x16[2] - FW_ACC_COUNTS_PER_G_X16) * (1L << FW_LEVEL_SAMPLES_LOG2);
    fc->vz_fix_q24 = fc->level_ok ? (int16_t)((r * FW_VZ_PER_X16_Q8) >> (8 + FW_LEVEL_SAMPLES_LOG2)) : 0;
    fc->trim_q20 = 0;
    fc->vz_target_q24 = 0;
    enter(fc, VS_BRAKE); /* the takeoff's climb: braked, then held */
}

void vertical_follow(fc_t *fc, uint16_t flown_rpm)
{
    fc->c_lag_q8 += fix_mul_u16(((int32_t)flown_rpm << 8) - fc->c_lag_q8, FW_LAG_K_Q16, 16);
}

/* The trim learns (the thrust read against the model's) only where the two can agree: flying,
 * past the takeoff and its watch (its pulse, not the collective, drove the motors), the motors
 * near the collective (the model's lag is a model: in a fast change the two part), near the
 * hover (below), and where the ground cannot be under the craft (a descent, a touchdown suspected: there the thrust read is the
 * ground's too; the trim would learn a craft stronger than it is, and the touchdown never show). */
static uint8_t learning(const fc_t *fc)
{
    if (fc->phase != PHASE_FLYING || fc->now_us - fc->phase_since_us < FW_TAKEOFF_WATCH_MS * 1000UL) return 0;
    if (fc->vert_state == VS_DESCENT || fc->landed || fc->touchdown_ticks) return 0;
    /* near the hover: the frame's drag in a climb (0.26% of the weight at 1 m/s) would read as
     * thrust the craft needs, and leave the trim high for the descent after it */
    if (fc->vz_q24 > FW_VERT_LEARN_VZ_Q24 || fc->vz_q24 < -FW_VERT_LEARN_VZ_Q24) return 0;
    /* the law at its clamp: the reading does not follow the collective (a stuck axis): no learning */
    if (fc->vert_p_clamped) return 0;
    int32_t lag = fc->c_lag_q8 - ((int32_t)fc->collective_rpm << 8);
    return lag < FW_VERT_STEADY_RPM * 256L && lag > -FW_VERT_STEADY_RPM * 256L;
}

/* The trim learns from the ADXL335's |f_z| against the thrust model's; the |f_z| to integrate
 * (the model's where the part clips) */
__attribute__((always_inline)) static inline int32_t learn_trim(fc_t *fc, uint16_t k_q20)
{
    int32_t fz = -fc->acc_x16[2]; /* thrust up: positive */
    int32_t predicted = vertical_predicted_x16(fc);
    if (fz > FW_VERT_SAT_X16 || fz < -FW_VERT_SAT_X16) {
        fz = predicted; /* clipped: the model's (the takeoff pulse) */
    } else if (learning(fc)) {
        int16_t d = (int16_t)fix_clamp(predicted - fz, -32767, 32767);
        fc->trim_q20 = fix_clamp(fc->trim_q20 + fix_mul_su(d, k_q20), -FW_VERT_TRIM_MAX_Q20,
                                 FW_VERT_TRIM_MAX_Q20);
    }
    return fz;
}

#if FW_BOARD_HAS_MS5611
/* the gyro board's: every other tick (the even ones; the height filter has the odd), twice the gain:
 * the trim's time constant is a second */
void vertical_learn(fc_t *fc)
{
    if (!(fc->ticks & 1U)) (void)learn_trim(fc, 2 * FW_VERT_TRIM_K_Q20);
}
_Static_assert(2L * FW_VERT_TRIM_K_Q20 < 65536L, "a 16-bit gain at twice the step");
#endif

/* how far the estimate may be off by now, at the worst bias since the takeoff (where the craft
 * stood still): the fallback starts from it */
/* capped: the bound's width grows with the flight's time, and after a long one the honest
 * start alone would push the craft down faster than its drag lets the touchdown check tell
 * a descent from the ground (past ~4.7 m/s); past the caps the escalation under the ground
 * answers for what is left */
__attribute__((always_inline)) static inline void drift(fc_t *fc)
{
    fc->drift_v_q24 = fix_clamp(fc->drift_v_q24 + FW_FB_BIAS_Q24, 0, FW_FB_DRIFT_V_MAX_Q24);
    fc->drift_h_u = fix_clamp(fc->drift_h_u + fix_asr32(fc->drift_v_q24 + (1L << (FW_VERT_H_SHIFT - 1)), FW_VERT_H_SHIFT), 0,
                              FW_FB_DRIFT_H_MAX_U);
}

#if FW_BOARD_HAS_MS5611
void vertical_drift(fc_t *fc) { drift(fc); }
#endif

void vertical_estimate(fc_t *fc)
{
    int32_t fz = learn_trim(fc, FW_VERT_TRIM_K_Q20);
    /* cos(roll) cos(pitch) ~ 1 - (roll^2 + pitch^2) / 2, Q15 (within 0.3% to 30 degrees) */
    int16_t r = (int16_t)fix_asr32(fc->att[AX_ROLL].angle_q24, 12), p = (int16_t)fix_asr32(fc->att[AX_PITCH].angle_q24, 12);
    uint32_t sq = (uint32_t)fix_mul_ss(r, r) + (uint32_t)fix_mul_ss(p, p); /* Q24 */
    int32_t c15 = 32768L - (int32_t)fix_lsr32(sq, 10);
    if (c15 < 16384) c15 = 16384; /* past 60 degrees: nothing holds the height anyway */
    int32_t up = fix_asr32(fix_mul_su((int16_t)fz, (uint16_t)c15) + (1L << 14), 15) - FW_ACC_COUNTS_PER_G_X16; /* rounded */
    fc->vz_q24 = fix_clamp(fc->vz_q24 + (fix_mul_su((int16_t)up, FW_VZ_PER_X16_Q8) >> 8) + fc->vz_fix_q24, -VZ_MAX_Q24,
                           VZ_MAX_Q24);
    fc->h_u = fix_clamp(fc->h_u + fix_asr32(fc->vz_q24 + (1L << (FW_VERT_H_SHIFT - 1)), FW_VERT_H_SHIFT), -H_MAX_U, H_MAX_U);
    drift(fc);
}

static void fallback_begin(fc_t *fc)
{
    /* bounded: a trim run away (a stuck reading) must not lift the cap past the push */
    fc->fb_trim_rpm = (int16_t)fix_clamp(fix_asr32(fc->trim_q20, 20), -FW_FB_TRIM_MAX_RPM, FW_FB_TRIM_MAX_RPM);
    /* from the estimate, and as high and as fast up as its drift may leave the truth: a hold
     * that drifted climbs unseen (a bias of 0.01 m/s^2 is 0.6 m/s after a minute) */
    fc->fb_v_q24 = fix_clamp(fc->vz_q24 + fc->drift_v_q24, -VZ_MAX_Q24, VZ_MAX_Q24);
    fc->fb_h_u = fix_clamp((fc->h_u > 0 ? fc->h_u : 0) + fc->drift_h_u, 0, H_MAX_U);
    fc->descent_i_q20 = 0;
    fc->fb_probe_ticks = 0;
    enter(fc, VS_DESCENT);
}

/* The floor's growth for a depth under the ground (height units, the ground's margin off). */
static int32_t growth(int32_t depth)
{
    return depth <= 0 ? 0 : fix_mul_su((int16_t)fix_clamp(fix_asr32(depth, FW_FB_DEPTH_SHIFT), 0, 32767), FW_FB_FLOOR_PER_DEPTH_Q24);
}

/* The cap the fallback puts on a descent's collective this tick (vertical.h). */
static int32_t fallback_cap(fc_t *fc)
{
    int32_t trim = (int32_t)FW_HOVER_RPM + fc->fb_trim_rpm;
    /* a touchdown suspected (the ground, or a contact's pulse): the push until it is decided. A
     * brake here lifts a craft that has just touched down off again (on the mast from 50 m, seed 2:
     * back up to 9 m); pushed, a craft on the ground shows it, and one in the air (a gust that read
     * like the ground) is pushed a few ticks at most */
    if (fc->touchdown_ticks) return trim - FW_FB_PUSH_RPM;
    /* Under the ground by the model (a bound from above: the craft is down, or the bound broke)
     * or by the estimate (which, drifting down, hides a craft on the ground, or higher than it
     * thinks): the floor grows with the depth, the estimate's to floor_max at most (over a long
     * flight it drifts down while the craft is high), the model's without end (whatever the bound
     * missed, down the craft comes); and every probe_every_s the cap pushes, long enough for the
     * touchdown to show if the craft is down (a collective near the hover keeps it light on its
     * gear, hopping, and the touchdown never shows). */
    int32_t by_model = -fc->fb_h_u - FW_FB_BELOW_U, by_estimate = -fc->h_u - FW_FB_BELOW_U;
    /* the estimate's part only in a landing: the failsafe's, or 8 held this long (a pilot's short
     * descent in flight is not one: a drifted estimate would sink the craft) */
    if (fc->failsafe != FS_DESCENDING && fc->now_us - fc->vert_since_us < FW_FB_LANDING_AFTER_MS * 1000UL) by_estimate = 0;
    int32_t floor = FW_FB_FLOOR_Q24;
    if (by_model > 0 || by_estimate > 0) {
        /* the probe: from the moment the craft is found under the ground (fallback_begin zeroes it) */
        if (++fc->fb_probe_ticks >= FW_FB_PROBE_EVERY_TICKS) fc->fb_probe_ticks = 0;
        if (fc->fb_probe_ticks <= FW_FB_PROBE_TICKS) return trim - FW_FB_PUSH_RPM;
        int32_t e = growth(by_estimate), m = growth(by_model);
        if (e > FW_FB_FLOOR_MAX_Q24 - FW_FB_FLOOR_Q24) e = FW_FB_FLOOR_MAX_Q24 - FW_FB_FLOOR_Q24;
        if (m > FW_FB_FLOOR_TOP_Q24 - FW_FB_FLOOR_Q24) m = FW_FB_FLOOR_TOP_Q24 - FW_FB_FLOOR_Q24;
        floor += e > m ? e : m;
    }
    return fc->fb_v_q24 > -floor ? trim - FW_FB_PUSH_RPM : trim + FW_FB_BRAKE_RPM;
}

static void fallback_follow(fc_t *fc)
{
    int16_t d = (int16_t)(((fc->c_lag_q8 + 128) >> 8) - FW_HOVER_RPM - fc->fb_trim_rpm);
    fc->fb_v_q24 = fix_clamp(fc->fb_v_q24 + fix_mul_su(d, FW_FB_V_PER_RPM_Q24) + FW_FB_BIAS_Q24, /* the bias against it */
                             -VZ_MAX_Q24, VZ_MAX_Q24);
    fc->fb_h_u = fix_clamp(fc->fb_h_u + fix_asr32(fc->fb_v_q24 + (1L << (FW_VERT_H_SHIFT - 1)), FW_VERT_H_SHIFT), -H_MAX_U, H_MAX_U);
}

/* The climb rate asked for this tick (Q24), and the law's state. */
static int32_t target(fc_t *fc)
{
    int32_t z = fc->in_axis[IN_Z];
    if (fc->failsafe == FS_DESCENDING || z < 0) {
        if (fc->vert_state != VS_DESCENT) fallback_begin(fc);
        /* the rates are parameters (fc->tune: LAND_SPEED_HIGH, PILOT_SPEED_DN, LAND_SPEED; params.h) */
        int32_t vt = fc->failsafe == FS_DESCENDING ? -fc->tune.descent_q24 : fix_mul_su((int16_t)z, fc->tune.vz_dn_per_stick_q24);
        if (fc->h_u < FW_VERT_LANDING_H_U && vt < -fc->tune.landing_q24) vt = -fc->tune.landing_q24;
        return vt;
    }
    if (z > 0) {
        if (fc->vert_state != VS_CLIMB) enter(fc, VS_CLIMB);
        return fix_mul_su((int16_t)z, fc->tune.vz_up_per_stick_q24); /* PILOT_SPEED_UP */
    }
    if (fc->vert_state == VS_CLIMB || fc->vert_state == VS_DESCENT) enter(fc, VS_BRAKE);
    if (fc->vert_state == VS_BRAKE) {
        int32_t v = fc->vz_q24 < 0 ? -fc->vz_q24 : fc->vz_q24;
        if (v >= FW_VERT_SETTLE_Q24 && fc->now_us - fc->vert_since_us < FW_VERT_BRAKE_MAX_MS * 1000UL) return 0;
        fc->h_hold_u = fc->h_u;
        enter(fc, VS_HOLD);
    }
    int32_t e = fix_clamp(fc->h_hold_u - fc->h_u, -FW_VERT_HOLD_ERR_MAX_U, FW_VERT_HOLD_ERR_MAX_U);
    return fix_mul_su((int16_t)fix_asr32(e, 6), FW_VZ_PER_H64);
}

void vertical_leave(fc_t *fc)
{
    if (fc->vert_state == VS_DESCENT || fc->vert_state == VS_LANDED) enter(fc, VS_BRAKE);
}

uint16_t vertical_collective(fc_t *fc)
{
    if (fc->landed) { /* on the ground at idle until the pilot ascends (touchdown.c) */
        zero_estimate(fc);
        fc->vz_target_q24 = 0;
        if (fc->vert_state != VS_LANDED) enter(fc, VS_LANDED);
        return FW_IDLE_RPM;
    }
    if (fc->vert_state == VS_LANDED) enter(fc, VS_BRAKE);
    int32_t vt = target(fc);
    fc->vz_target_q24 = vt;
    int16_t e = (int16_t)fix_asr32(fix_clamp(vt - fc->vz_q24, -E_MAX_Q24, E_MAX_Q24), FW_VERT_E_SHIFT);
    int32_t p = fix_mul_su(e, FW_VERT_KP_Q16) >> 16;
    fc->vert_p_clamped = p >= FW_VERT_P_MAX_RPM || p <= -FW_VERT_P_MAX_RPM;
    p = fix_clamp(p, -FW_VERT_P_MAX_RPM, FW_VERT_P_MAX_RPM);
    int32_t c = TRIM_RPM(fc) + p;
    int32_t hi = FW_MAX_RPM;
    if (fc->vert_state == VS_DESCENT) {
        /* down only: on the ground the estimate stops short of the rate asked, and the collective
         * goes on down until the touchdown shows (as ArduPilot's throttle reaches its lower limit) */
        fc->descent_i_q20 = fix_clamp(fc->descent_i_q20 + fix_mul_su(e, FW_VERT_DESCENT_KI_Q20),
                                      -((int32_t)FW_VERT_P_MAX_RPM << 20), 0);
        c += fix_asr32(fc->descent_i_q20, 20);
#if FW_BOARD_HAS_MS5611
        /* the barometer's estimate needs no fallback while it answers (height.h); lost in the descent,
         * the fallback begins again from the estimate now, its drift bounds growing from the loss */
        if (fc->height.lost) fallback_begin(fc);
        if (!height_usable(fc))
#endif
            hi = fallback_cap(fc);
        fallback_follow(fc); /* every descent: a barometer lost in it finds the model's state current */
    }
    return (uint16_t)fix_clamp(c, FW_IDLE_RPM, hi);
}

/* The flying collective: the vertical law for a free craft; the paper's open loop for a held one
 * (the seat, a rig: nothing to climb), and for the pilot in vert_mode "paper". Climb rpm per
 * unit of stick, Q20, just above the true ratio: (|z| M) >> 20 is exactly |z| CLIMB / 1000
 * truncated for |z| <= 1000 (its excess, under 1000 / 2^20, never reaches the next multiple of
 * 1/1000), without an int32 divide (~650 cycles). (It was app.c's collective().) */
#define CLIMB_PER_UNIT_Q20 (((uint32_t)FW_CLIMB_DELTA_RPM << 20) / 1000UL + 1UL)
_Static_assert(KEY_AXIS_FULL_SCALE <= 1000 && FW_CLIMB_DELTA_RPM < 4096, "CLIMB_PER_UNIT_Q20 is exact");
uint16_t vertical_flying_collective(fc_t *f)
{
#if FW_BOARD_HAS_MPU6000
    uint8_t lost = f->ml_lost != 0; /* a motor lost: its descent the law's, in either mode (motor_loss.h) */
#else
    const uint8_t lost = 0;
#endif
    if (!f->held && (f->vert_mode == VERT_RATE || f->failsafe == FS_DESCENDING || lost)) return vertical_collective(f);
    vertical_leave(f);
    if (f->landed) return FW_IDLE_RPM; /* down, in every mode: nothing lifts it but the pilot's ascend */
    if (f->failsafe == FS_DESCENDING) return FW_HOVER_RPM - FW_DESCENT_DELTA_RPM;
    int32_t z = f->in_axis[IN_Z];
    uint16_t dz = (uint16_t)(((uint32_t)(z < 0 ? -z : z) * CLIMB_PER_UNIT_Q20) >> 16) >> 4; /* >> 20: bytes, then 4 */
    return (uint16_t)(z < 0 ? FW_HOVER_RPM - dz : FW_HOVER_RPM + dz);
}
