/* The host board's USART1 and the u-blox behind it (hal/sim/ublox_model.h): the firmware's
 * hal_gps_uart_* on both host HALs, timed as the AT90CAN128's (hal/sim/uart_timing.h) and fed as
 * the emulated board feeds them (firmware/emulator/board.c), so both builds see the same bytes. */
#ifndef GPS_HOST_H
#define GPS_HOST_H

#include <stdint.h>
#include "protocol/lockstep.h"

/* the board's GPS powers on (once, with the board: a reset of the AVR leaves it as it is) */
void gps_host_attach(uint8_t board_id);
/* a reset of the AVR: USART1 off and empty, what was on its lines gone */
void gps_host_restart(void);
/* a request at time_us: the firmware's bytes done by then (less UBLOX_RX_LAG_NS) to the receiver,
 * its new solution, its bytes onto the line to USART1 */
void gps_host_input(uint64_t time_us, const lockstep_sense_t *sense);

#endif
