/* The in-process library's exports (hal_lib.c), for the C programs that link it (the fuzzer);
 * the SIL reaches them through ctypes (sil/backends/bindings.py). */
#ifndef HAL_LIB_H
#define HAL_LIB_H

#include <stdint.h>
#include "protocol/lockstep.h"

/* Start (or restart) the firmware on a new board, from the HELLO's key=value pairs
 * (protocol/lockstep.md: baud, frame, vert, board, params, prom), as the lockstep process takes
 * them; its EEPROM erased but for the parameter block given. Returns NULL, or why the HELLO is
 * refused (then nothing started). */
const char *fw_start(const uint8_t *hello, uint16_t n);
/* One lockstep STEP. sense: the request's sense block, out: the reply's out block
 * (LOCKSTEP_SENSE_BYTES, LOCKSTEP_OUT_BYTES, in the frame's layout). Returns the wake-up time;
 * fills out and tx (n_tx). */
uint64_t fw_step(uint64_t time_us, const uint8_t sense[LOCKSTEP_SENSE_BYTES], const uint8_t *rx, uint16_t n_rx,
                 uint8_t out[LOCKSTEP_OUT_BYTES], uint8_t *tx, uint16_t tx_max, uint16_t *n_tx);
/* The SIL's reset (the lockstep REBOOT): the board reset at time_us, its EEPROM kept, and the
 * firmware started again from app_init, its clock 0 there. Returns the wake-up time. */
uint64_t fw_reboot(uint64_t time_us);

#endif
