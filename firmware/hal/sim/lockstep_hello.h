/* HELLO's payload (protocol/lockstep.md): ASCII key=value pairs, parsed once for every board that
 * takes it: the lockstep endpoint (the host process, the emulated AT90CAN128) and the in-process
 * library (hal/lib/hal_lib.c), which must not exit on a bad one. */
#ifndef LOCKSTEP_HELLO_H
#define LOCKSTEP_HELLO_H

#include <stdint.h>

#define LOCKSTEP_PARAMS_MAX 256
#define LOCKSTEP_PROM_WORDS 8

typedef struct {
    uint32_t baud;                       /* baud= (default FW_DEFAULT_BAUD) */
    uint8_t frame_mode;                  /* frame=x (0) or frame=plus (1) */
    uint8_t vert_mode;                   /* vert=rate (0) or vert=paper (1) */
    uint8_t board_id;                    /* board=ID: the board's id (a board file in sil/airframe/boards; default 0, paper) */
    uint8_t params[LOCKSTEP_PARAMS_MAX]; /* params=HEX: the parameter block (src/params.h) the board */
    uint16_t params_n;                   /* writes into its EEPROM before the firmware starts */
    uint16_t prom[LOCKSTEP_PROM_WORDS];  /* prom=HEX: the MS5611's eight PROM words (4 hex digits each) */
    uint8_t prom_given;
} lockstep_hello_t;

/* Parse n bytes of HELLO payload into *h (defaults first). Returns NULL, or why it is refused
 * (a static string). Unknown keys and values are ignored: newer plants may say more. */
const char *lockstep_hello_parse(lockstep_hello_t *h, const uint8_t *p, uint16_t n);

#endif
