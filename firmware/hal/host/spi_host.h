/* The host boards' SPI door (hal/host/spi_host.c): the board id the firmware's strap reads. */
#ifndef SPI_HOST_H
#define SPI_HOST_H

#include <stdint.h>

/* The board this process plays (0 paper, 1 gyro): hal_board_id() returns it. The lead wires it
 * from HELLO's board= key, and calls spi_parts_attach(id, prom) with the same id. */
void host_board_set_board(uint8_t id);

#endif
