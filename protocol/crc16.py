"""CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF), the EEPROM blocks' check: the settings block
(firmware/hal/board_config.h board_config_crc) and the parameters' (firmware/src/params.c)."""


def crc16(data: bytes) -> int:
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc
