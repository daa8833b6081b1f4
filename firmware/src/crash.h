/* The crash check (ArduPilot's crash check disarms): the motors stop at once when the
 * accelerometer shows the craft has hit something, or lies tipped over. Judged every tick on
 * the reading accel_read has just made, before the phase switch, so that the crash's own tick
 * already writes the 940 us start pulse (DESIGN.md: motors stop in the air only on a forced
 * stop or a detected crash). Two detectors, their constants generated ([crash] in
 * firmware/config.toml, which refuses values without the margins below):
 *
 *  - Impact, only in PHASE_FLYING after its first FW_TAKEOFF_WATCH_MS (the takeoff pulse
 *    itself reads ~4.5 g and saturates the part, in TAKEOFF and as the motors reach speed):
 *    an axis at full scale on FW_CRASH_IMPACT_READS reads in a row (2: one read's glitch is no
 *    crash). The ADXL335 saturates at 3.6 g (typ.; +-3 g guaranteed); flight reads at most
 *    1.46 g (the top collective's thrust, a fast descent's drag, a part 10% too sensitive).
 *    Full scale: past FW_CRASH_IMPACT_X16 (3 g) calibrated (the true acceleration), or about
 *    the part's own zero, where it saturates (a part whose offset the calibration removed can
 *    saturate under 3 g calibrated; flight reads 2.34 g there at most). An ADC pinned at a rail
 *    (0 or 1023 counts, +-5 g about the zero) is past it too.
 *  - Tipped: the calibrated reading tilted past the tip angle (35 deg, the plant's) from upright for
 *    FW_CRASH_TIP_TICKS (1 s): |(x, y)| past sin(tip) g (0.57 g: tilted from 35 to 145 deg),
 *    or z past +cos(tip) g (upside down, past 135 deg: a craft that flipped in free flight
 *    lands on its back, where x/y read nothing). Judged only where nothing but the ground can
 *    hold the craft tilted: in PHASE_STANDBY (idle spin on the ground, before takeoff: it fell
 *    over before it flew), and in PHASE_FLYING free (fc->held 0, judged at takeoff:
 *    attitude.h). A free craft's accelerometer reads the thrust along body z whatever its
 *    tilt, never gravity's tilt: on x and y only the rotor and frame drag, 0.20 g at 10 m/s
 *    (a third of the threshold's 0.57 g), and on z the thrust, towards -z (at least 0.78 g).
 *    So a sustained x/y or +z reading means the ground holds it tipped over. Held craft
 *    (fc->held 1 in flight: the lab seat, a rig) are left out: the mount holds them and keeps
 *    them from hitting anything, the accelerometer sees gravity there, and a tilt is the
 *    balance law's to correct, not a fall.
 *
 * A crash: arming_lock (PHASE_LOCKED: the start pulse from this tick), fc->crash the cause
 * (CRASH_IMPACT, CRASH_TIPPED), fc->crash_count one more, and fc->landed (on the ground: no
 * lock is refused, and a failsafe descent ends FS_LOCKED in the same tick, failsafe.h). The
 * cause stays reported until the next unlock that goes through (the level calibration passed,
 * arming.c): a crash is a reason the pilot must see.
 *
 * Cost, on the 8-bit AVR: most ticks four 16-bit compares per axis (~250 cycles in all, of
 * the 40,000 a tick has), then z, and |x| + |y| against the tip (|(x, y)| <= |x| + |y|); two
 * 16x16 squares only when |x| + |y| passes it and neither axis alone does. No divide, no sqrt.
 *
 * The limit (docs/firmware.md): a flip in free flight is invisible to the paper's board. Its
 * accelerometer reads the thrust along body z, upright or upside down, and sees gravity only
 * once the ground holds the craft; the motors run on until the impact or the tipped check
 * fires. */
#ifndef CRASH_H
#define CRASH_H

#include "fc.h"

void crash_step(fc_t *fc);

#endif
