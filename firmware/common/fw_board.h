/* The board this firmware is built for: the Makefile passes -DFW_BOARD_HEADER (BOARD=paper|gyro),
 * generated from sil/airframe/boards/<board>.toml by tools/generate.py. */
#ifndef FW_BOARD_H
#define FW_BOARD_H

#ifndef FW_BOARD_HEADER
#define FW_BOARD_HEADER "generated/fw_board_paper.h"
#endif
#include FW_BOARD_HEADER

/* 1 where the board's HAL reads the board id strap (hal_board_id): the AVR always; a host board
 * once its SPI side (hal/host/spi_host.c) is built in (firmware/Makefile says so with
 * -DFW_HAL_BOARD_ID=1); a host build that does not say (the fuzz harness) reads none */
#ifndef FW_HAL_BOARD_ID
#ifdef __AVR__
#define FW_HAL_BOARD_ID 1
#else
#define FW_HAL_BOARD_ID 0
#endif
#endif

#define FW_BOARD_HAS_SPI (FW_BOARD_HAS_MPU6000 || FW_BOARD_HAS_MS5611)

#endif
