/* Constant tables in flash on the AVR (no RAM, read with LPM), in plain arrays on the host:
 * the same values either way. */
#ifndef ROM_H
#define ROM_H

#ifdef __AVR__
#include <avr/pgmspace.h>
#define ROM_TABLE PROGMEM
#define ROM_U16(p) pgm_read_word(p)
#define ROM_U8(p) pgm_read_byte(p)
#define ROM_COPY(dst, src, n) memcpy_P((dst), (src), (n))
#else
#include <string.h>
#define ROM_TABLE
#define ROM_U16(p) (*(p))
#define ROM_U8(p) (*(const uint8_t *)(p))
#define ROM_COPY(dst, src, n) memcpy((dst), (src), (n))
#endif

#endif
