/* Collective plus roll, pitch and yaw differentials -> six rotor speeds -> six pulse widths. */
#ifndef MIXER_H
#define MIXER_H

#include <stdint.h>

/* u[3] = roll, pitch, yaw differential rpm (+ = right wing down, nose up, clockwise). */
void mixer_mix(uint8_t frame_mode, uint16_t collective, const int16_t u[3], uint16_t rpm[6]);
/* Inverse of the ESC curve: the pulse (0.5 us steps) that settles at this rpm. */
uint16_t mixer_pulse_for_rpm(uint16_t rpm);
/* The ESC curve: the rpm a pulse (0.5 us steps) settles at. */
uint16_t mixer_rpm_for_pulse(uint16_t halfus);
/* The per-motor factors (in halves) of one axis, for tests and telemetry tools. */
int8_t mixer_pattern(uint8_t frame_mode, uint8_t axis, uint8_t motor);

#endif
