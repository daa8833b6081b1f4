/* The MS5611-01BA's SPI command model.
 *
 * Source: MEAS (TE) "MS5611-01BA03 Barometric Pressure Sensor" datasheet (DA5611-01BA03),
 * sections "Electrical characteristics", "Commands", "Reset sequence", "Conversion sequence",
 * "PROM read sequence" (the MS5607-02BA03 datasheet words them the same).
 *  - Commands, one byte each (Figure "Command structure"): RESET 0x1E; CONVERT D1 0x40/42/44/46/48
 *    and D2 0x50/52/54/56/58 for OSR 256/512/1024/2048/4096; ADC READ 0x00 (24 bits, MSB first);
 *    PROM READ 0xA0-0xAE (address in bits 3:1; 16 bits, MSB first). One command per chip-select
 *    frame here, as in the datasheet's sequences (CSB low, command, data, CSB high).
 *  - RESET (Figure "Reset command sequence"): the PROM is reloaded, 2.8 ms, during which the part
 *    does not answer (modelled: bytes ignored, SDO undriven, 0xFF). Power-on is modelled as a
 *    reset too (the datasheet asks for a RESET after power-on to be sure the PROM is loaded; the
 *    driver does it). A reset abandons a conversion in progress.
 *  - Conversion time (Electrical characteristics, "ADC conversion time", max): 0.60 / 1.17 /
 *    2.28 / 4.54 / 9.04 ms for OSR 256 / 512 / 1024 / 2048 / 4096 (FW_MS5611_CONV_MAX_NS, from
 *    sil/airframe/board_parts.toml). The model ends a conversion
 *    at the maximum. Its value is latched at the start (the command byte's last clock) from the
 *    request current then (the spec's TIMING RULES); the 24-bit D1 / D2 come from the plant.
 *  - "If the conversion is not executed before the ADC read command, or the ADC read command is
 *    repeated, it will give 0 as the output result. If the ADC read command is sent during
 *    conversion the result will be 0, the conversion will not stop and the final result will be
 *    wrong. Conversion sequence sent during the already started conversion process will yield
 *    incorrect result as well." (Conversion sequence). Modelled: an ADC read before the end, a
 *    second read, or a read with no conversion gives 0; a command (ADC read or a CONVERT) during
 *    a conversion spoils it: the conversion runs on to its end and its result reads 0 (the
 *    datasheet says "wrong" without a value: 0 is what a driver can see, and counts). A CONVERT
 *    during a conversion does not start another one.
 *  - SDO is shown driven only in the ADC read's and PROM read's data bits: elsewhere (the command
 *    byte, bytes past the data) the model leaves it undriven, 0xFF. */
#include "hal/sim/spi_parts.h"

#include <string.h>

#define RESET_NS FW_MS5611_RESET_NS /* 2.8 ms PROM reload (fw_boards.h, from board_parts.toml) */

static const uint64_t conv_ns[5] = FW_MS5611_CONV_MAX_NS;

static uint16_t prom[8];
static uint64_t ready_ns;        /* answers from this time on (reset reload) */
static uint8_t converting, spoiled_conv;
static uint64_t conv_end_ns;
static uint32_t conv_value;      /* latched at the conversion's start */
static uint8_t result_valid;     /* a finished, unspoiled conversion not yet read */
static uint32_t result;
static uint8_t last_osr[2];      /* 0-4, 0xFF none */
static uint8_t cmd_done;         /* this chip-select frame has had its command */
static uint8_t out[3], out_n, out_pos;
static uint32_t spoiled, zero_reads;

static void reset_part(uint64_t t_ns)
{
    ready_ns = t_ns + RESET_NS;
    converting = spoiled_conv = 0;
    result_valid = 0;
    result = 0;
    out_n = out_pos = 0;
}

void ms5611_power_on(uint64_t t_ns, const uint16_t p[8])
{
    memcpy(prom, p, sizeof prom);
    reset_part(t_ns);
    last_osr[0] = last_osr[1] = 0xFF;
    cmd_done = 0;
    spoiled = zero_reads = 0;
}

void ms5611_select(uint64_t t_ns)
{
    (void)t_ns;
    cmd_done = 0;
    out_n = out_pos = 0;
}

void ms5611_deselect(uint64_t t_ns)
{
    (void)t_ns;
    cmd_done = 0;
    out_n = out_pos = 0;
}

uint8_t ms5611_last_osr(int d2) { return last_osr[d2 ? 1 : 0]; }
uint32_t ms5611_spoiled(void) { return spoiled; }
uint32_t ms5611_zero_reads(void) { return zero_reads; }

static void advance(uint64_t t_ns)
{
    if (converting && t_ns >= conv_end_ns) {
        converting = 0;
        result_valid = 1;
        result = spoiled_conv ? 0 : conv_value;
        spoiled_conv = 0;
    }
}

static void command(uint8_t c, uint64_t t_ns)
{
    if (c == 0x1E) {
        reset_part(t_ns);
        return;
    }
    if ((c & 0xE0) == 0x40 && (c & 0x0F) <= 8 && !(c & 1)) { /* CONVERT D1 0x40-0x48, D2 0x50-0x58 */
        uint8_t d2 = (c >> 4) & 1, osr = (c & 0x0F) >> 1;
        last_osr[d2] = osr;
        if (converting) {
            spoiled_conv = 1;
            spoiled++;
            return;
        }
        converting = 1;
        conv_end_ns = t_ns + conv_ns[osr];
        conv_value = spi_parts_sense_at(t_ns)->baro[d2] & 0xFFFFFFu;
        result_valid = 0; /* a new conversion: the old result is gone */
        return;
    }
    if (c == 0x00) { /* ADC READ */
        uint32_t v = 0;
        if (converting) {
            spoiled_conv = 1;
            spoiled++;
        } else if (result_valid) {
            v = result;
            result_valid = 0; /* a repeated read gives 0 */
        }
        if (!v)
            zero_reads++;
        out[0] = (uint8_t)(v >> 16);
        out[1] = (uint8_t)(v >> 8);
        out[2] = (uint8_t)v;
        out_n = 3;
        out_pos = 0;
        return;
    }
    if ((c & 0xF0) == 0xA0 && !(c & 1)) { /* PROM READ 0xA0-0xAE */
        uint16_t w = prom[(c >> 1) & 7];
        out[0] = (uint8_t)(w >> 8);
        out[1] = (uint8_t)w;
        out_n = 2;
        out_pos = 0;
        return;
    }
    /* not a command: ignored */
}

uint8_t ms5611_exchange(uint8_t mosi, uint64_t t_ns, uint32_t sck_hz)
{
    (void)sck_hz; /* up to 20 MHz (Features): the AVR's SPI tops out at 8 MHz */
    if (t_ns < ready_ns)
        return 0xFF; /* reloading the PROM: not answering */
    advance(t_ns);
    if (out_pos < out_n)
        return out[out_pos++];
    if (cmd_done)
        return 0xFF; /* past the command's data */
    cmd_done = 1;
    command(mosi, t_ns);
    return 0xFF;
}
