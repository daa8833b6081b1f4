/* The radio link's receive side: MAVLink frames and raw keypad bytes in, commands out. */
#ifndef LINK_H
#define LINK_H

#include "fc.h"

void link_init(fc_t *fc);
/* Feed every byte the UART received, in order. Never fails: bad bytes are counted. */
void link_rx_byte(fc_t *fc, uint8_t byte);

#endif
