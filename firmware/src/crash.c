#include "crash.h"
#include "arming.h"
#include "statustext.h"

/* Full scale about the part's own zero, as ADC counts: a count n reads n * 16 + 8 - zero (x16,
 * accel.c; the mounting's sign flips it, the bounds are symmetric): past +T above HI, past -T
 * below LO. Two 16-bit compares on the raw count, not a conversion. */
#define IMPACT_HI_COUNT ((FW_CRASH_IMPACT_X16 + FW_ACC_ZERO_COUNT_X16 - 8) / 16)
#define IMPACT_LO_COUNT ((FW_ACC_ZERO_COUNT_X16 - 8 - FW_CRASH_IMPACT_X16 + 15) / 16)
_Static_assert(IMPACT_LO_COUNT > 0 && IMPACT_HI_COUNT < 1023, "an ADC pinned at a rail reads past full scale");
_Static_assert(FW_CRASH_IMPACT_READS >= 2 && FW_CRASH_IMPACT_READS < 255, "crash_reads counts to it; one read is a glitch");
_Static_assert(FW_CRASH_TIP_TICKS >= 1 && FW_CRASH_TIP_TICKS < 65535UL, "tip_ticks counts to it");
/* below the tip on both axes, x^2 + y^2 < 2 T^2: 16x16 squares, a 32-bit sum */
_Static_assert(FW_CRASH_TIP_X16 < 32768L && FW_CRASH_TIP_SQ == (uint32_t)FW_CRASH_TIP_X16 * FW_CRASH_TIP_X16,
               "the tip's square is the tip squared, in 16-bit factors");
_Static_assert(CRASH_NONE == 0, "fc_t starts without a crash (app_init zeroes it)");

/* |counts x16| < 2^15 about the calibrated zero: a 10-bit count about the part's own zero
 * (+-2^13), less an offset the level calibration bounds within 3 g (tools/generate.py) */
_Static_assert(FW_ACC_ZERO_COUNT_X16 + 3L * FW_ACC_COUNTS_PER_G_X16 < 32768L, "the reading fits 16 bits");

static uint8_t at_full_scale(const fc_t *fc)
{
    for (uint8_t a = 0; a < 3; a++) {
        int16_t v = (int16_t)fc->acc_x16[a];
        uint16_t n = fc->adc_raw[a];
        if (v > FW_CRASH_IMPACT_X16 || v < -FW_CRASH_IMPACT_X16 || n > IMPACT_HI_COUNT || n < IMPACT_LO_COUNT)
            return 1;
    }
    return 0;
}

static uint8_t tipped(const fc_t *fc)
{
    /* upside down, past 180 deg - the tip: only gravity reads +z (thrust pulls along -z) */
    if (fc->acc_x16[2] > FW_CRASH_TIP_Z_X16) return 1;
    int16_t x = (int16_t)fc->acc_x16[0], y = (int16_t)fc->acc_x16[1];
    uint16_t ax = (uint16_t)(x < 0 ? -x : x), ay = (uint16_t)(y < 0 ? -y : y);
    if ((uint32_t)ax + ay <= FW_CRASH_TIP_X16) return 0; /* |(x, y)| <= |x| + |y|: most ticks end here */
    if (ax > FW_CRASH_TIP_X16 || ay > FW_CRASH_TIP_X16) return 1; /* |(x, y)| >= either */
    return (uint32_t)ax * ax + (uint32_t)ay * ay > FW_CRASH_TIP_SQ;
}

void crash_step(fc_t *fc)
{
    uint8_t flying = fc->phase == PHASE_FLYING, cause = CRASH_NONE;
    /* in microseconds: the same test as whole milliseconds, without a divide */
    if (flying && fc->now_us - fc->phase_since_us >= FW_TAKEOFF_WATCH_MS * 1000UL && at_full_scale(fc)) {
        if (++fc->crash_reads >= FW_CRASH_IMPACT_READS) cause = CRASH_IMPACT;
    } else {
        fc->crash_reads = 0;
    }
    if (((flying && !fc->held) || fc->phase == PHASE_STANDBY) && tipped(fc)) {
        if (++fc->tip_ticks >= FW_CRASH_TIP_TICKS && cause == CRASH_NONE) cause = CRASH_TIPPED;
    } else {
        fc->tip_ticks = 0;
    }
    if (cause == CRASH_NONE) return;
    arming_lock(fc); /* PHASE_LOCKED: the phase switch writes the start pulse in this tick */
    fc->crash = cause;
    status_post(fc, cause == CRASH_TIPPED ? EV_CRASH_TIPPED : EV_CRASH_IMPACT, 0);
    if (fc->crash_count < UINT16_MAX) fc->crash_count++;
    fc->landed = 1; /* it is on the ground: nothing refuses, a failsafe descent ends (failsafe.h) */
    fc->crash_reads = 0;
    fc->tip_ticks = 0;
}
