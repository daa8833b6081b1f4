/* The board's settings block at the start of the AT90CAN128's EEPROM: the radio's baud, the
 * frame mode and the vertical mode, so that one flashed firmware serves every set-up. The AVR
 * HAL reads it at start (hal/avr/board_avr.c) and falls back to the compiled defaults
 * (firmware/config.toml, protocol/vert_mode.py) when the magic, version or CRC is wrong, as on
 * a blank part (0xFF), or a setting is out of range. The emulator writes it from the plant's
 * HELLO (firmware/emulator/board.c); on a real board, write these 11 bytes with
 * avrdude -U eeprom:w:FILE:r. The modes are settings as ArduPilot's FRAME_TYPE is: the
 * firmware reports the ones it flies in HEXSIL_STATE.frame_mode and .vert_mode.
 * Layout, little-endian: magic "HX" (2), version (1), frame mode (1), baud (4), vert mode (1),
 * CRC-16 (2) over what comes before it.
 * Version 1, the block before the vertical mode (10 bytes: no vert mode, its CRC-16 at 8), is
 * still read: its baud and frame mode, with the default vertical mode. */
#ifndef BOARD_CONFIG_H
#define BOARD_CONFIG_H

#include <stdint.h>
#include "common/crc16_ccitt.h"

#define BOARD_CONFIG_ADDR 0
#define BOARD_CONFIG_BYTES 11
#define BOARD_CONFIG_VERSION 2
#define BOARD_CONFIG_CRC_AT 9    /* the CRC-16 covers the bytes before it */
#define BOARD_CONFIG_V1_CRC_AT 8

/* CRC-16/CCITT-FALSE over the first n bytes (common/crc16_ccitt.h: the parameters' block uses it too) */
static inline uint16_t board_config_crc(const uint8_t *p, uint8_t n) { return crc16(p, n); }

static inline void board_config_pack(uint8_t out[BOARD_CONFIG_BYTES], uint32_t baud, uint8_t frame_mode,
                                     uint8_t vert_mode)
{
    out[0] = 'H';
    out[1] = 'X';
    out[2] = BOARD_CONFIG_VERSION;
    out[3] = frame_mode;
    for (uint8_t i = 0; i < 4; i++) out[4 + i] = (uint8_t)(baud >> (8 * i));
    out[8] = vert_mode;
    uint16_t crc = board_config_crc(out, BOARD_CONFIG_CRC_AT);
    out[BOARD_CONFIG_CRC_AT] = (uint8_t)crc;
    out[BOARD_CONFIG_CRC_AT + 1] = (uint8_t)(crc >> 8);
}

/* The fastest XBee S2C rate. The firmware reads its UART once a tick, 64 bytes at most
 * (src/app.c): 230400 baud brings ~56. */
#define BOARD_CONFIG_MAX_BAUD 230400UL

/* 1 and the settings if the block is valid (version 2 or 1, baud 1200..230400, frame mode and
 * vert mode 0 or 1), else 0 and the settings untouched: one bad setting refuses the block.
 * *vert_mode comes in holding the default, which a version-1 block (it has none) keeps. */
static inline uint8_t board_config_unpack(const uint8_t in[BOARD_CONFIG_BYTES], uint32_t *baud, uint8_t *frame_mode,
                                          uint8_t *vert_mode)
{
    if (in[0] != 'H' || in[1] != 'X') return 0;
    uint8_t crc_at, vert;
    if (in[2] == BOARD_CONFIG_VERSION) {
        crc_at = BOARD_CONFIG_CRC_AT;
        vert = in[8];
    } else if (in[2] == 1) {
        crc_at = BOARD_CONFIG_V1_CRC_AT;
        vert = *vert_mode; /* the caller's default */
    } else {
        return 0;
    }
    if (board_config_crc(in, crc_at) != (uint16_t)(in[crc_at] | (uint16_t)in[crc_at + 1] << 8)) return 0;
    uint32_t b = 0;
    for (uint8_t i = 0; i < 4; i++) b |= (uint32_t)in[4 + i] << (8 * i);
    if (b < 1200UL || b > BOARD_CONFIG_MAX_BAUD || in[3] > 1 || vert > 1) return 0;
    *baud = b;
    *frame_mode = in[3];
    *vert_mode = vert;
    return 1;
}

#endif
