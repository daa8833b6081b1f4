/* The SPI bus of the board's parts: which parts the board carries, the chip selects, the
 * request's sensor values, and the reply's part_cfg (spi_parts.h, protocol/lockstep.md). */
#include "hal/sim/spi_parts.h"

#include <string.h>

static uint8_t present;        /* bit SPI_PART_*: on this board */
static int selected = -1;      /* the part whose chip select is low, -1 none */
static spi_parts_sense_t cur, prev; /* the latest request's values and the one before */

const fw_board_entry_t *spi_parts_board(uint8_t board_id)
{
    static const fw_board_entry_t boards[FW_BOARD_COUNT] = FW_BOARD_TABLE; /* sil/airframe/boards */
    for (int i = 0; i < FW_BOARD_COUNT; i++)
        if (boards[i].id == board_id) return &boards[i];
    return NULL;
}

uint8_t spi_parts_board_mask(uint8_t board_id)
{
    /* a board this build does not know carries no part */
    const fw_board_entry_t *b = spi_parts_board(board_id);
    if (!b) return 0;
    return (uint8_t)((b->has_mpu6000 ? 1u << SPI_PART_MPU6000 : 0u) | (b->has_ms5611 ? 1u << SPI_PART_MS5611 : 0u));
}

void spi_parts_attach(uint8_t board_id, const uint16_t prom[8])
{
    static const uint16_t none[8];
    present = spi_parts_board_mask(board_id);
    selected = -1;
    memset(&cur, 0, sizeof cur);
    cur.alive = present; /* until a request says otherwise */
    prev = cur;
    mpu6000_power_on(0);
    ms5611_power_on(0, prom ? prom : none);
}

void spi_parts_sense(uint64_t t_ns, const uint16_t imu[7], const uint32_t baro[2], uint8_t alive)
{
    if (t_ns >= cur.t_ns)
        prev = cur;
    cur.t_ns = t_ns;
    memcpy(cur.imu, imu, sizeof cur.imu);
    memcpy(cur.baro, baro, sizeof cur.baro);
    cur.alive = alive & present;
    if (cur.alive & (1u << SPI_PART_MPU6000))
        mpu6000_new_sample();
}

const spi_parts_sense_t *spi_parts_sense_at(uint64_t t_ns) { return t_ns >= cur.t_ns ? &cur : &prev; }

static int answers(int part, uint64_t t_ns)
{
    return part >= 0 && part < SPI_PARTS_COUNT && (spi_parts_sense_at(t_ns)->alive >> part & 1u);
}

void spi_parts_select(int part, uint64_t t_ns)
{
    if (part == selected)
        return;
    /* CS high on the part selected before, then low on the new one (one chip select at a time:
       the driver's hal_spi_begin/end) */
    if (selected == SPI_PART_MPU6000)
        mpu6000_deselect(t_ns);
    else if (selected == SPI_PART_MS5611)
        ms5611_deselect(t_ns);
    selected = (part >= 0 && part < SPI_PARTS_COUNT && (present >> part & 1u)) ? part : -1;
    if (part >= 0 && selected < 0)
        selected = -2; /* a chip select with nothing behind it: nobody drives MISO */
    if (selected == SPI_PART_MPU6000)
        mpu6000_select(t_ns);
    else if (selected == SPI_PART_MS5611)
        ms5611_select(t_ns);
}

uint8_t spi_parts_exchange(uint8_t mosi, uint64_t t_ns, uint32_t sck_hz)
{
    if (selected < 0 || !answers(selected, t_ns))
        return 0xFF; /* MISO undriven: the line reads high */
    if (selected == SPI_PART_MPU6000)
        return mpu6000_exchange(mosi, t_ns, sck_hz);
    return ms5611_exchange(mosi, t_ns, sck_hz);
}

void spi_parts_config(uint8_t part_cfg[8])
{
    part_cfg[0] = mpu6000_reg(0x19); /* SMPLRT_DIV */
    part_cfg[1] = mpu6000_reg(0x1A); /* CONFIG */
    part_cfg[2] = mpu6000_reg(0x1B); /* GYRO_CONFIG */
    part_cfg[3] = mpu6000_reg(0x1C); /* ACCEL_CONFIG */
    part_cfg[4] = mpu6000_reg(0x6B); /* PWR_MGMT_1 */
    part_cfg[5] = ms5611_last_osr(0);
    part_cfg[6] = ms5611_last_osr(1);
    part_cfg[7] = 0;
}

uint32_t spi_parts_mpu6000_rejected_writes(void) { return mpu6000_rejected_writes(); }
uint32_t spi_parts_mpu6000_fast_reads(void) { return mpu6000_fast_reads(); }
uint32_t spi_parts_ms5611_spoiled(void) { return ms5611_spoiled(); }
uint32_t spi_parts_ms5611_zero_reads(void) { return ms5611_zero_reads(); }
