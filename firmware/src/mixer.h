/* Collective plus roll, pitch and yaw differentials -> six rotor speeds -> six pulse widths. */
#ifndef MIXER_H
#define MIXER_H

#include <stdint.h>

/* u[3] = roll, pitch, yaw differential rpm (+ = right wing down, nose up, clockwise). */
void mixer_mix(uint8_t frame_mode, uint16_t collective, const int16_t u[3], uint16_t rpm[6]);
/* Inverse of the ESC curve: the pulse (0.5 us steps) that settles at this rpm. */
uint16_t mixer_pulse_for_rpm(uint16_t rpm);
/* mixer_pulse_for_rpm of each of the six */
void mixer_pulses(const uint16_t rpm[6], uint16_t halfus[6]);
/* The ESC curve: the rpm a pulse (0.5 us steps) settles at. */
uint16_t mixer_rpm_for_pulse(uint16_t halfus);
/* mixer_rpm_for_pulse, inlined where it runs six times a tick (the model): the same table */
#include "rom.h"
#include "generated/fw_config.h"
extern const uint16_t mixer_rpm_by_halfus[FW_RPM_BY_HALFUS_N] ROM_TABLE;
__attribute__((always_inline)) static inline uint16_t mixer_rpm_for_pulse_inline(uint16_t halfus)
{
    if (halfus <= FW_CURVE_HALFUS_FIRST) return ((const uint16_t[FW_CURVE_N])FW_CURVE_RPM)[0];
    if (halfus > FW_CURVE_HALFUS_LAST) return ((const uint16_t[FW_CURVE_N])FW_CURVE_RPM)[FW_CURVE_N - 1];
    return ROM_U16(&mixer_rpm_by_halfus[halfus - FW_CURVE_HALFUS_FIRST - 1]);
}
/* The per-motor factors (in halves) of one axis, for tests and telemetry tools. */
int8_t mixer_pattern(uint8_t frame_mode, uint8_t axis, uint8_t motor);

/* The X frame on four motors, one lost (1..6: motor_loss.h): it and its opposite stopped (0 rpm),
 * the others holding the thrust (x sqrt(6/4)) and the roll and pitch asked, over the two pairs
 * left (tools/generate.py _lost_patterns); yaw is given up: level, the pairs leave none. */
void mixer_mix_lost(uint8_t lost, uint16_t collective, const int16_t u[3], uint16_t rpm[6]);

#endif
