/* The gyro board's SPI parts as register models, written once (plain C11, no simavr): the host
 * build (hal/host/spi_host.c) and the emulator (emulator/spi_bus.c) both put the firmware's SPI
 * bytes through these, so the two builds see the same bytes (protocol/lockstep.md: the frame
 * carries the plant's values for them and their configuration back).
 *
 *   mpu6000_model.c  the MPU-6000's register subset a driver uses (InvenSense RM-MPU-6000A-00
 *                    rev 4.2, PS-MPU-6000A-00 rev 3.4)
 *   ms5611_model.c   the MS5611-01BA's SPI command set (MEAS MS5611-01BA03 datasheet)
 *
 * Time is the board's, in ns (the host's tick time; the emulator's cycle-derived time). The parts
 * power on at t = 0 in spi_parts_attach and keep their state across an AVR reset. A part that is
 * not on the board, not alive (spi_parts_sense) or not answering (starting up) leaves MISO
 * undriven: the byte reads 0xFF.
 *
 * Where the boards call them:
 *  - host (hal/host): at HELLO, host_board_set_board(id) (hal/host/spi_host.h) and
 *    spi_parts_attach(id, prom) once (not again on REBOOT: the parts keep their state); in
 *    host_board_input (or beside it) spi_parts_sense(time_us * 1000, imu, baro, parts) before the
 *    firmware's tick; the reply's part_cfg from spi_parts_config() after it.
 *  - emulator (emulator/board.c): after emu_open, spi_bus_attach(emu, cs, strap, id) with the
 *    board's CS pins (gyro: MPU-6000 PB0, MS5611 PG1; strap PA0, PA1) and spi_parts_attach(id,
 *    prom) once; spi_bus_set_clock() with the board's cycle -> ns (c0, cyc_per_us), monotonic;
 *    at each request spi_parts_sense(t_ns of the request, on that clock, ...) before running the
 *    frame; part_cfg from spi_parts_config() when the reply is built. */
#ifndef SPI_PARTS_H
#define SPI_PARTS_H

#include <stdint.h>
#include "generated/fw_boards.h"

#define SPI_PART_MPU6000 0
#define SPI_PART_MS5611 1
#define SPI_PARTS_COUNT 2

void spi_parts_attach(uint8_t board_id, const uint16_t prom[8]);  /* which parts the board has; power-on state */
void spi_parts_sense(uint64_t t_ns, const uint16_t imu[7], const uint32_t baro[2], uint8_t alive); /* a request's values, from t_ns on */
void spi_parts_select(int part, uint64_t t_ns);                   /* chip select low for part (-1: none selected) */
uint8_t spi_parts_exchange(uint8_t mosi, uint64_t t_ns, uint32_t sck_hz); /* one byte on the bus: what MISO carried */
void spi_parts_config(uint8_t part_cfg[8]);                       /* the reply's part_cfg */

/* ---- for tests and the models (not part of the spec's interface) ---- */
/* A board by id (the generated table of sil/airframe/boards: its parts, chip selects and strap),
 * NULL for an id this build does not know; which parts it carries (bit SPI_PART_*). */
const fw_board_entry_t *spi_parts_board(uint8_t board_id);
uint8_t spi_parts_board_mask(uint8_t board_id);
/* MPU-6000 register writes not taken because a byte of the write was clocked above 1 MHz
 * (PS-MPU-6000A-00 §6.4: all registers read/write at up to 1 MHz), and reads of registers other
 * than the sensor and interrupt ones above 1 MHz (answered, but out of the datasheet). */
uint32_t spi_parts_mpu6000_rejected_writes(void);
uint32_t spi_parts_mpu6000_fast_reads(void);
/* Commands the MS5611 got while converting (the datasheet: the result is then wrong; the model
 * gives 0 for it), and ADC reads that returned 0 (early, repeated, or of a spoiled conversion). */
uint32_t spi_parts_ms5611_spoiled(void);
uint32_t spi_parts_ms5611_zero_reads(void);

/* Internal: the sense values valid at t_ns (the latest spi_parts_sense at or before t_ns). */
typedef struct {
    uint64_t t_ns;
    uint16_t imu[7];
    uint32_t baro[2];
    uint8_t alive;
} spi_parts_sense_t;
const spi_parts_sense_t *spi_parts_sense_at(uint64_t t_ns);

/* Internal: each model's bus side (spi_parts.c calls them). */
void mpu6000_power_on(uint64_t t_ns);
void mpu6000_select(uint64_t t_ns);
void mpu6000_deselect(uint64_t t_ns);
uint8_t mpu6000_exchange(uint8_t mosi, uint64_t t_ns, uint32_t sck_hz);
void mpu6000_new_sample(void);
uint8_t mpu6000_reg(uint8_t addr);
uint32_t mpu6000_rejected_writes(void);
uint32_t mpu6000_fast_reads(void);

void ms5611_power_on(uint64_t t_ns, const uint16_t prom[8]);
void ms5611_select(uint64_t t_ns);
void ms5611_deselect(uint64_t t_ns);
uint8_t ms5611_exchange(uint8_t mosi, uint64_t t_ns, uint32_t sck_hz);
uint8_t ms5611_last_osr(int d2); /* 0-4 of the last D1 (d2 = 0) / D2 command, 0xFF: none */
uint32_t ms5611_spoiled(void);
uint32_t ms5611_zero_reads(void);

#endif
