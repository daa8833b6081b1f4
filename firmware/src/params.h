/* The parameters: MAVLink's parameter protocol (PARAM_REQUEST_LIST, _READ, _SET, _VALUE) over
 * the table generated from firmware/config.toml [params] (common/generated/fw_params.h: names,
 * defaults, ranges; Python's twin protocol/generated/params.py).
 *  - Live values are float32 in RAM (4 B each), as MAVLink carries them; params_apply derives
 *    what they drive into fc_t (fs_timeout_us, rc_hold_us, tilt_per_unit, yaw_per_unit, gcs_bound), which
 *    failsafe.c, link.c and attitude.c read: no float in the control tick.
 *  - Stored in the EEPROM at FW_PARAMS_ADDR, after the settings block (hal/board_config.h):
 *    magic "HP", the table id (a change of names or order), the values, CRC-16. A block that
 *    fails any of these (blank, another table's, torn by a reset mid-write) gives every default;
 *    a value outside its range (a range narrowed since) gives its default.
 *  - A set outside [min, max] (or NaN, or not whole for an integer parameter) is refused: the
 *    value stays, the reply says so. An
 *    accepted set is written back in the background, one byte a tick while the EEPROM is ready
 *    (8.5 ms a byte on the part): the control loop never waits for it. */
#ifndef PARAMS_H
#define PARAMS_H

#include "fc.h"
#include "generated/fw_params.h"

#define PARAM_ID_LEN 16

void params_init(fc_t *fc);
/* The index of the parameter named id (MAVLink's param_id, NUL-padded or 16 chars), or -1. */
int8_t params_find(const char id[PARAM_ID_LEN]);
float params_get(uint8_t i);
void params_name(uint8_t i, char out[PARAM_ID_LEN]);
/* 1: set and applied; 0: refused (out of range, NaN, a fraction for an integer), unchanged. */
uint8_t params_set(fc_t *fc, uint8_t i, float v);
/* The EEPROM write-back: at most one byte a tick. */
void params_tick(void);
/* 1 while a write-back is still under way (for tests: hal_eeprom). */
uint8_t params_writing(void);

#endif
