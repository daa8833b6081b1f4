/* The parameters: MAVLink's parameter protocol (PARAM_REQUEST_LIST, _READ, _SET, _VALUE) over
 * the table generated from firmware/config.toml [params] (common/generated/fw_params.h: names,
 * defaults, ranges; Python's twin protocol/generated/params.py; the metadata for MAVProxy and
 * QGroundControl protocol/generated/hexsil.pdef.xml).
 *  - Live values are float32 in RAM (4 B each), as MAVLink carries them. params_apply derives
 *    what they drive, once, when one is set (never per tick): into fc_t (fs_timeout_us, rc_hold_us,
 *    tilt_per_unit, yaw_per_unit, gcs_bound) and fc->tune (params_derive: the balance law's gains
 *    for this frame mode, the observer's, the climb and landing rates, the failsafe's action),
 *    which failsafe.c, link.c, input.c, attitude.c and vertical.c read: no float in the control
 *    tick. The conversions are float32 products rounded once, or integer arithmetic: the same
 *    integers on both boards (tools/generate.py emulates them: the defaults' give fw_config.h's
 *    FW_X_KP_ROLL ... exactly).
 *  - Stored in the EEPROM at FW_PARAMS_ADDR, after the settings block (hal/board_config.h):
 *    magic "HP", the table id (a change of names or order), the values, CRC-16 (common/crc16_ccitt.h).
 *    A block that fails any of these (blank, another table's, torn by a reset mid-write) gives
 *    every default; a value outside its range (a range narrowed since) gives its default.
 *  - A set outside [min, max] (or NaN, or not whole for an integer parameter, or not one of its
 *    values) is refused: the value stays, the reply says so. An accepted set is written back in
 *    the background, one byte a tick while the EEPROM is ready (8.5 ms a byte on the part): the
 *    control loop never waits for it. The block is made as it is written (no image in RAM).
 *  - Which PARAM_VALUEs wait to be sent: a bitmap, a bit a parameter (fc->param_pending), and
 *    how many (fc->param_pending_n: none waiting is one compare). */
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
/* n of them (indices idx) together, applied once: all set, or (any refused) none. */
uint8_t params_set_all(fc_t *fc, const uint8_t *idx, const float *v, uint8_t n);
/* Every parameter to its default, applied and written back (MAV_CMD_PREFLIGHT_STORAGE param1 2);
 * all of them then sent (PARAM_VALUE), so a ground station's copy follows. */
void params_reset(fc_t *fc);
/* What the values v (FW_PARAM_COUNT of them) drive in fc->tune, for this frame mode: pure (the
 * tests call it through the host library). */
void params_derive(const float *v, uint8_t frame_mode, tune_t *out);
/* The PARAM_VALUEs waiting: mark one (i < FW_PARAM_COUNT) or all; the first waiting
 * (FW_PARAM_COUNT: none); one sent. */
void params_mark(fc_t *fc, uint8_t i);
void params_mark_all(fc_t *fc);
uint8_t params_first_pending(const fc_t *fc);
void params_sent(fc_t *fc, uint8_t i);
/* The EEPROM write-back: at most one byte a tick. */
void params_tick(void);
/* 1 while a write-back is still under way (for tests: hal_eeprom). */
uint8_t params_writing(void);

#endif
