/* The MS5611 driver (ms5611.h says what and why). */
#include "ms5611.h"

#if FW_BOARD_HAS_MS5611
#include "hal/hal.h"
#include "ms5611_calc.h"
#include "statustext.h"
#include <string.h>

#define CMD_RESET 0x1E
#define CMD_ADC_READ 0x00
#define CMD_PROM 0xA0        /* + 2 x word */

/* The period between calls covers each wait with the rules' 0.9 ms margin */
_Static_assert(FW_BARO_EVERY_TICKS * FW_CONTROL_DT_US >= FW_BARO_CONV_MAX_US + 900U, "the OSR's conversion in a call period");
_Static_assert(FW_BARO_EVERY_TICKS * FW_CONTROL_DT_US >= FW_BARO_RESET_US + 900U, "the reset's PROM reload in a call period");

_Static_assert(EV_BARO_DEAD - EV_BARO_PROM == BARO_FAIL_DEAD - BARO_FAIL_PROM, "the events in BARO_FAIL_* order");
_Static_assert(EV_BARO_FROZEN - EV_BARO_PROM == BARO_FAIL_FROZEN - BARO_FAIL_PROM, "the events in BARO_FAIL_* order");

/* the PROM read and its check in two calls: the CRC-4 alone takes ~1,800 cycles on the AVR */
enum { BARO_RESET, BARO_PROM, BARO_CHECK, BARO_D2, BARO_D1, BARO_FAILED };

static void command(uint8_t cmd)
{
    hal_spi_begin(HAL_SPI_MS5611, HAL_SPI_FAST);
    hal_spi_transfer(cmd);
    hal_spi_end();
}

static uint32_t adc_read(void)
{
    hal_spi_begin(HAL_SPI_MS5611, HAL_SPI_FAST);
    hal_spi_transfer(CMD_ADC_READ);
    uint32_t v = (uint32_t)hal_spi_transfer(0) << 16;
    v |= (uint16_t)hal_spi_transfer(0) << 8;
    v |= hal_spi_transfer(0);
    hal_spi_end();
    return v;
}

static void fail(fc_t *fc, uint8_t why)
{
    fc->baro.fail = why;
    fc->baro.state = BARO_FAILED;
    status_post(fc, (uint8_t)(EV_BARO_PROM + why - BARO_FAIL_PROM), 0);
}

void ms5611_init(fc_t *fc)
{
    memset(&fc->baro, 0, sizeof fc->baro);
    fc->baro.state = BARO_RESET;
}

static void read_prom(fc_t *fc)
{
    baro_state_t *b = &fc->baro;
    for (uint8_t i = 0; i < 8; i++) {
        hal_spi_begin(HAL_SPI_MS5611, HAL_SPI_FAST);
        hal_spi_transfer((uint8_t)(CMD_PROM + 2 * i));
        uint16_t w = (uint16_t)hal_spi_transfer(0) << 8;
        w |= hal_spi_transfer(0);
        hal_spi_end();
        b->prom[i] = w;
    }
    b->state = BARO_CHECK;
}

/* the PROM's check; good, the first conversion (D2: the temperature the pressures need) */
static void check_prom(fc_t *fc)
{
    baro_state_t *b = &fc->baro;
    if (ms5611_prom_ok(b->prom)) {
        command(FW_BARO_CMD_D2);
        b->state = BARO_D2;
    } else if (++b->tries >= BARO_RESETS) {
        uint16_t all_or = 0, all_and = 0xFFFFu;
        for (uint8_t i = 0; i < 8; i++) {
            all_or |= b->prom[i];
            all_and &= b->prom[i];
        }
        fail(fc, all_or == 0 || all_and == 0xFFFFu ? BARO_FAIL_PROM : BARO_FAIL_CRC);
    } else {
        b->state = BARO_RESET; /* again, at the next call */
    }
}

/* a read of the conversion the call before started, then the next one's command */
static void cycle(fc_t *fc)
{
    baro_state_t *b = &fc->baro;
    uint8_t was_d2 = b->state == BARO_D2;
    uint32_t d = adc_read();
    command(was_d2 ? FW_BARO_CMD_D1 : FW_BARO_CMD_D2);
    b->state = was_d2 ? BARO_D1 : BARO_D2;
    if (d == 0 || d == 0xFFFFFFUL) {
        b->zero_reads = (uint8_t)(b->zero_reads + BARO_BAD_STEP);
        if (b->zero_reads >= BARO_BAD_STEP * BARO_DEAD_READS) fail(fc, BARO_FAIL_DEAD);
        return;
    }
    if (b->zero_reads) b->zero_reads--;
    if (!was_d2) { /* a part that answers with the same pressure, read after read, has stopped */
        b->same_d1 = d == b->last_d1 ? (uint8_t)(b->same_d1 + 1) : 0;
        b->last_d1 = d;
        if (b->same_d1 >= BARO_FROZEN_READS) {
            fail(fc, BARO_FAIL_FROZEN);
            return;
        }
    }
    if (was_d2) {
        b->temp_cdeg = ms5611_temperature(b->prom, d, &b->off, &b->sens);
        b->have_t = 1;
    } else if (b->have_t) {
        b->press_pa = ms5611_pressure(d, b->off, b->sens);
        if (b->samples < 0xFF) b->samples++;
        b->seq++;
    }
}

void ms5611_task(fc_t *fc)
{
    switch (fc->baro.state) {
    case BARO_RESET:
        command(CMD_RESET);
        fc->baro.state = BARO_PROM;
        break;
    case BARO_PROM: read_prom(fc); break;
    case BARO_CHECK: check_prom(fc); break;
    case BARO_D2:
    case BARO_D1: cycle(fc); break;
    default: break; /* failed: reported once, the bus left alone */
    }
}

uint8_t ms5611_starting(const fc_t *fc) { return fc->baro.samples == 0 && !ms5611_failed(fc); }

/* a fresh pressure: computed, no zero read lately, and not the same count as the read before */
uint8_t ms5611_ready(const fc_t *fc)
{
    return fc->baro.samples != 0 && fc->baro.zero_reads == 0 && fc->baro.same_d1 == 0;
}
uint8_t ms5611_failed(const fc_t *fc) { return fc->baro.state == BARO_FAILED; }
#endif
