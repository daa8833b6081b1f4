/* CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor): the one check of the
 * EEPROM's blocks, the board's settings (hal/board_config.h) and the parameters (src/params.c);
 * its Python twin is protocol/crc16.py. common/ holds what hal/ and src/ both use, and includes
 * nothing of either. */
#ifndef COMMON_CRC16_CCITT_H
#define COMMON_CRC16_CCITT_H

#include <stdint.h>

/* One byte more into a running CRC (start from CRC16_INIT). A byte at once, not a bit: with
 * x = the CRC's high byte ^ the byte, and x ^= x >> 4, the eight steps of poly 0x1021 come to
 * (crc << 8) ^ (x << 12) ^ (x << 5) ^ x (the same CRC bit for bit: tests/firmware/test_params.py
 * checks every byte against protocol/crc16.py's bitwise loop). */
#define CRC16_INIT 0xFFFFu
static inline uint16_t crc16_update(uint16_t crc, uint8_t byte)
{
    uint8_t x = (uint8_t)((crc >> 8) ^ byte);
    x ^= (uint8_t)(x >> 4);
    return (uint16_t)((crc << 8) ^ ((uint16_t)x << 12) ^ ((uint16_t)x << 5) ^ x);
}

/* Over the first n bytes of p. */
static inline uint16_t crc16(const uint8_t *p, uint8_t n)
{
    uint16_t crc = CRC16_INIT;
    while (n--) crc = crc16_update(crc, *p++);
    return crc;
}

#endif
