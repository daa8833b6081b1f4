/* The board this firmware is built for: the Makefile passes -DFW_BOARD_HEADER (BOARD=paper|gyro),
 * generated from sil/airframe/boards/<board>.toml by tools/generate.py. */
#ifndef FW_BOARD_H
#define FW_BOARD_H

#ifndef FW_BOARD_HEADER
#define FW_BOARD_HEADER "generated/fw_board_paper.h"
#endif
#include FW_BOARD_HEADER

#define FW_BOARD_HAS_SPI (FW_BOARD_HAS_MPU6000 || FW_BOARD_HAS_MS5611)

#endif
