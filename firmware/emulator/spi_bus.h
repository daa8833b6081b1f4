/* The gyro board's SPI parts on the emulated AT90CAN128, attached in simavr's way: a part
 * outside the core, joined by IRQs. The SPI's SPI_IRQ_OUTPUT (raised at a master transfer's
 * timed end, at90can128.c) carries the byte sent to the register models (hal/sim/spi_parts.h),
 * whose answer goes back on SPI_IRQ_INPUT at the same cycle; the chip-select pins' port IRQs
 * select the part. The board id strap pins read as the board's straps (a strapped pin low).
 *
 * Time for the models: ns from the cycle count, by default cycle * 1e9 / f_cpu (from cycle 0,
 * as during the boot); spi_bus_set_clock gives the lead's simulated time instead. */
#ifndef EMU_SPI_BUS_H
#define EMU_SPI_BUS_H

#include <stdint.h>

#include "harness.h"
#include "hal/sim/spi_parts.h"

typedef struct {
    char port;   /* 'A'..'G'; 0: none */
    uint8_t bit; /* 0-7 */
} spi_bus_pin_t;

/* cycles -> the board's time in ns for the models */
typedef uint64_t (*spi_bus_clock_fn)(void *ctx, uint64_t cycle);
/* every byte on the bus: the part selected (-1 none), MOSI, MISO, the SPDR write and the timed
 * end (SPIF) cycles, and the SCK in Hz */
typedef void (*spi_bus_monitor_fn)(void *ctx, int part, uint8_t mosi, uint8_t miso, uint64_t start_cycle,
                                   uint64_t end_cycle, uint32_t sck_hz);

/* Join the parts' models to the core of e: cs[SPI_PART_*] is each part's chip select (active
 * low; a pin that is not an output reads high: deselected), strap[0..1] the board id strap pins
 * (bit k of board_id set: strap[k] tied low; else it reads high, the pull-up). It does not call
 * spi_parts_attach (the caller does, once, with the PROM: the parts' power-on). Returns 0, or
 * -1 if the core has no such SPI or port. */
int spi_bus_attach(emu_t *e, const spi_bus_pin_t cs[SPI_PARTS_COUNT], const spi_bus_pin_t strap[2],
                   uint8_t board_id);
/* After a reset of the part: the strap pins read as the board ties them again (a reset clears PINx). */
void spi_bus_after_reset(void);
/* The models' time from now on (NULL: the default, cycles from 0). */
void spi_bus_set_clock(spi_bus_clock_fn fn, void *ctx);
void spi_bus_set_monitor(spi_bus_monitor_fn fn, void *ctx);

#endif
