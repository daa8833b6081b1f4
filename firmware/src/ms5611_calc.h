/* The MS5611's arithmetic, with no bus (MS5611-01BA03 datasheet, "Pressure and temperature
 * calculation" and "Second order temperature compensation"; the PROM's CRC-4 of application
 * note AN520): portable, in integers as the datasheet gives it, and tested on the host against
 * the datasheet's worked example (tests/firmware/test_ms5611_calc.py). */
#ifndef MS5611_CALC_H
#define MS5611_CALC_H

#include <stdint.h>

/* The CRC-4 of the eight PROM words (word 7's low nibble left out of its own sum): AN520's
 * polynomial x^4 + x^3 + 1 (0x3000 on the 16-bit remainder), over the 16 bytes, high first. */
uint8_t ms5611_crc4(const uint16_t prom[8]);
/* A PROM worth using: not all 0x0000 (its CRC would pass) nor all 0xFFFF (no part), and its CRC. */
uint8_t ms5611_prom_ok(const uint16_t prom[8]);

/* From D2 (the temperature's raw 24 bits): TEMP (0.01 degC) and the OFF and SENS that the next
 * pressures use, with the second order below 20 degC (and below -15 degC). */
int16_t ms5611_temperature(const uint16_t prom[8], uint32_t d2, int64_t *off, int64_t *sens);
/* From D1 (the pressure's raw 24 bits): P = (D1 x SENS / 2^21 - OFF) / 2^15, in Pa (0.01 mbar). */
int32_t ms5611_pressure(uint32_t d1, int64_t off, int64_t sens);

#endif
