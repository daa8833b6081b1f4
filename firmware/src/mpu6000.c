/* The MPU-6000 driver (mpu6000.h says what and why). */
#include "mpu6000.h"
#include <string.h>

#if FW_BOARD_HAS_MPU6000
#include "hal/hal.h"
#include "rom.h"
#include "statustext.h"

#define REG_SMPLRT_DIV 0x19
#define REG_CONFIG 0x1A
#define REG_GYRO_CONFIG 0x1B
#define REG_ACCEL_CONFIG 0x1C
#define REG_ACCEL_XOUT_H 0x3B
#define REG_SIGNAL_PATH_RESET 0x68
#define REG_USER_CTRL 0x6A
#define REG_PWR_MGMT_1 0x6B
#define REG_WHO_AM_I 0x75
#define READ 0x80                /* bit 7 of the address: a read (product spec sec. 6.6) */
#define WHO_AM_I_VALUE 0x68
#define DEVICE_RESET 0x80
#define PATHS_RESET 0x07         /* GYRO_, ACCEL_, TEMP_RESET */
#define I2C_IF_DIS 0x10
#define PROBES 3

/* Whole ticks of at least the datasheet's time plus 0.9 ms (the spec's TIMING RULES): 100 ms
 * start-up and reset (product spec table 6.2; register map 4.28's note) -> 41 ticks, 102.5 ms */
#define WAIT_US(ms) ((((ms) * 1000UL + 900UL + FW_CONTROL_DT_US - 1) / FW_CONTROL_DT_US) * FW_CONTROL_DT_US)
#define WAIT_100MS WAIT_US(100UL)

_Static_assert(EV_MPU_FROZEN - EV_MPU_WHOAMI == MPU_FAIL_FROZEN - MPU_FAIL_WHOAMI, "the events in MPU_FAIL_* order");

enum { MPU_POWER, MPU_PROBE, MPU_RESET, MPU_PATHS, MPU_CONFIGURE, MPU_SETTLE, MPU_RUN, MPU_FAILED };

/* the configuration: register, value, and whether it reads back (USER_CTRL's I2C_IF_DIS is
 * written, but the emulated parts keep only the registers of the lockstep's part_cfg) */
typedef struct {
    uint8_t reg, value, verify;
} mpu_write_t;
static const mpu_write_t config[] ROM_TABLE = {
    {REG_PWR_MGMT_1, FW_MPU_PWR_MGMT_1, 1}, {REG_USER_CTRL, I2C_IF_DIS, 0}, {REG_SMPLRT_DIV, FW_MPU_SMPLRT_DIV, 1},
    {REG_CONFIG, FW_MPU_CONFIG, 1},        {REG_GYRO_CONFIG, FW_MPU_GYRO_CONFIG, 1}, {REG_ACCEL_CONFIG, FW_MPU_ACCEL_CONFIG, 1},
};
#define CONFIG_N (sizeof config / sizeof config[0])

static uint8_t reg_read(uint8_t reg)
{
    hal_spi_begin(HAL_SPI_MPU6000, HAL_SPI_SLOW);
    hal_spi_transfer((uint8_t)(reg | READ));
    uint8_t v = hal_spi_transfer(0);
    hal_spi_end();
    return v;
}

static void reg_write(uint8_t reg, uint8_t value)
{
    hal_spi_begin(HAL_SPI_MPU6000, HAL_SPI_SLOW);
    hal_spi_transfer(reg);
    hal_spi_transfer(value);
    hal_spi_end();
}

static void enter(fc_t *fc, uint8_t state)
{
    fc->mpu.state = state;
    fc->mpu.since_us = fc->now_us;
}

static void fail(fc_t *fc, uint8_t why)
{
    fc->mpu.fail = why;
    enter(fc, MPU_FAILED);
    status_post(fc, (uint8_t)(EV_MPU_WHOAMI + why - MPU_FAIL_WHOAMI), 0);
}

void mpu6000_init(fc_t *fc)
{
    memset(&fc->mpu, 0, sizeof fc->mpu);
    enter(fc, MPU_POWER);
}

/* The burst: 0x3B..0x48 big-endian pairs. A dead part gives all 0x00 or all 0xFF; the same 14
 * bytes MPU_FROZEN_READS times in a row is a part that stopped sampling. */
static void burst(fc_t *fc)
{
    uint8_t b[14], all_or = 0, all_and = 0xFF;
    hal_spi_begin(HAL_SPI_MPU6000, HAL_SPI_FAST);
    hal_spi_transfer(REG_ACCEL_XOUT_H | READ);
    hal_spi_read(b, sizeof b);
    hal_spi_end();
    mpu_state_t *m = &fc->mpu;
    uint16_t changed = 0; /* one pass: the dead bytes' test and the frozen sample's */
    for (uint8_t k = 0; k < 7; k++) {
        uint8_t hi = b[2 * k], lo = b[2 * k + 1];
        all_or |= (uint8_t)(hi | lo);
        all_and &= (uint8_t)(hi & lo);
        changed |= (uint16_t)((((uint16_t)hi << 8) | lo) ^ (uint16_t)m->raw[k]);
    }
    if (all_or == 0 || all_and == 0xFF) {
        m->bad_reads = (uint8_t)(m->bad_reads + MPU_BAD_STEP);
        if (m->bad_reads >= MPU_BAD_STEP * MPU_DEAD_READS) fail(fc, MPU_FAIL_DEAD);
        return; /* the last good sample stays */
    }
    if (m->bad_reads) m->bad_reads--;
    if (m->samples && !changed) {
        if (++m->same_reads >= MPU_FROZEN_READS) fail(fc, MPU_FAIL_FROZEN);
        return;
    }
    m->same_reads = 0;
    for (uint8_t k = 0; k < 7; k++) m->raw[k] = (int16_t)(((uint16_t)b[2 * k] << 8) | b[2 * k + 1]);
    if (m->samples < 0xFF) m->samples++;
}

void mpu6000_step(fc_t *fc)
{
    mpu_state_t *m = &fc->mpu;
    if (m->state == MPU_RUN) { /* the common case, every tick: no dispatch */
        burst(fc);
        return;
    }
    uint32_t waited = fc->now_us - m->since_us;
    switch (m->state) {
    case MPU_POWER:                 /* the part's start-up after power-on, counted from app_init */
        if (waited >= WAIT_100MS) enter(fc, MPU_PROBE);
        break;
    case MPU_PROBE: /* one probe a tick: a part that is not there reads 0xFF (MISO undriven) */
        if (reg_read(REG_WHO_AM_I) == WHO_AM_I_VALUE) {
            reg_write(REG_PWR_MGMT_1, DEVICE_RESET);
            enter(fc, MPU_RESET);
        } else if (++m->step >= PROBES) {
            fail(fc, MPU_FAIL_WHOAMI);
        }
        break;
    case MPU_RESET: /* the register map's SPI reset: DEVICE_RESET, 100 ms, the signal paths, 100 ms */
        if (waited >= WAIT_100MS) {
            reg_write(REG_SIGNAL_PATH_RESET, PATHS_RESET);
            enter(fc, MPU_PATHS);
        }
        break;
    case MPU_PATHS:
        if (waited >= WAIT_100MS) {
            m->step = 0;
            enter(fc, MPU_CONFIGURE);
        }
        break;
    case MPU_CONFIGURE: { /* one register a tick, written and read back */
        mpu_write_t w;
        ROM_COPY(&w, &config[m->step], sizeof w);
        reg_write(w.reg, w.value);
        if (w.verify && reg_read(w.reg) != w.value) {
            fail(fc, MPU_FAIL_CONFIG);
            break;
        }
        if (++m->step >= CONFIG_N) enter(fc, MPU_SETTLE);
        break;
    }
    case MPU_SETTLE: /* the gyro's start-up from sleep (30 ms typical, product spec table 6.1) */
        if (waited >= WAIT_100MS) enter(fc, MPU_RUN);
        break;
    default: /* failed: reported once, the bus left alone */
        break;
    }
}

uint8_t mpu6000_starting(const fc_t *fc) { return fc->mpu.state < MPU_RUN; }

/* a fresh sample: configured, sampling, and no dead or frozen burst lately */
uint8_t mpu6000_ready(const fc_t *fc)
{
    const mpu_state_t *m = &fc->mpu;
    return m->state == MPU_RUN && m->samples && m->bad_reads == 0 && m->same_reads == 0;
}
uint8_t mpu6000_failed(const fc_t *fc) { return fc->mpu.state == MPU_FAILED; }
#endif
