/* Pilot input: MANUAL_CONTROL axes and the paper's raw keypad bytes, held in simulated time. */
#ifndef INPUT_H
#define INPUT_H

#include "fc.h"

void input_manual_control(fc_t *fc, int16_t x, int16_t y, int16_t z, int16_t r);
/* Every received byte passes here first; returns 1 if it may be part of a MAVLink frame. */
void input_rx_byte_seen(fc_t *fc);
/* A byte the MAVLink parser saw while idle: a keypad key if it is '1'..'9' and alone. */
void input_idle_byte(fc_t *fc, uint8_t byte);
void input_poll(fc_t *fc);
/* Apply one key (1..9) as a press of KEY_RAW_PRESS_MS. */
void input_key_press(fc_t *fc, uint8_t key);
void input_clear(fc_t *fc);

#endif
