/* The AT90CAN128's SPI master (datasheet 7679H, sec. 17) for the gyro board's parts, and the
 * board id strap. Mode 3 (CPOL = CPHA = 1): the MPU-6000 latches on SCLK's rising edge with
 * SCLK idle high (product spec sec. 6.6), which the MS5611 also takes (datasheet: modes 0 and 3).
 * SS (PB0) is an output: as an input, a low on it would drop the SPI out of master mode
 * (sec. 17.3.2); on the gyro board it is the MPU-6000's chip select. Every chip select idles high. */
#include "board.h"
#include "hal/hal.h"
#include "fw_board.h"

#define CAT(a, b) a##b
#define PORT_OF(p) CAT(PORT, p)
#define DDR_OF(p) CAT(DDR, p)
#define PIN_OF(p) CAT(PIN, p)

static uint8_t selected = 0xFF;

static void cs_high(uint8_t device)
{
    (void)device;
#if FW_BOARD_HAS_MPU6000
    if (device == HAL_SPI_MPU6000) PORT_OF(FW_BOARD_MPU6000_CS_PORT) |= _BV(FW_BOARD_MPU6000_CS_BIT);
#endif
#if FW_BOARD_HAS_MS5611
    if (device == HAL_SPI_MS5611) PORT_OF(FW_BOARD_MS5611_CS_PORT) |= _BV(FW_BOARD_MS5611_CS_BIT);
#endif
}

/* hal_init: the strap's pull-ups, and on a board with SPI parts the master with its chip selects
 * high (the port bit first, so a select never glitches low as its pin becomes an output) */
void board_spi_init(void)
{
    DDR_OF(FW_BOARD_STRAP0_PORT) &= (uint8_t)~_BV(FW_BOARD_STRAP0_BIT);
    DDR_OF(FW_BOARD_STRAP1_PORT) &= (uint8_t)~_BV(FW_BOARD_STRAP1_BIT);
    PORT_OF(FW_BOARD_STRAP0_PORT) |= _BV(FW_BOARD_STRAP0_BIT);
    PORT_OF(FW_BOARD_STRAP1_PORT) |= _BV(FW_BOARD_STRAP1_BIT);
#if FW_BOARD_HAS_SPI
    PORTB |= _BV(PB0);
    DDRB |= _BV(PB0) | _BV(PB1) | _BV(PB2); /* SS, SCK, MOSI out; MISO (PB3) in */
#if FW_BOARD_HAS_MPU6000
    PORT_OF(FW_BOARD_MPU6000_CS_PORT) |= _BV(FW_BOARD_MPU6000_CS_BIT);
    DDR_OF(FW_BOARD_MPU6000_CS_PORT) |= _BV(FW_BOARD_MPU6000_CS_BIT);
#endif
#if FW_BOARD_HAS_MS5611
    PORT_OF(FW_BOARD_MS5611_CS_PORT) |= _BV(FW_BOARD_MS5611_CS_BIT);
    DDR_OF(FW_BOARD_MS5611_CS_PORT) |= _BV(FW_BOARD_MS5611_CS_BIT);
#endif
    SPCR = _BV(SPE) | _BV(MSTR) | _BV(CPOL) | _BV(CPHA) | _BV(SPR0);
#endif
}

void hal_spi_begin(uint8_t device, uint8_t speed)
{
    /* the clock first, while no select is low: SPR0 alone is F_CPU/16, SPI2X alone F_CPU/2 */
    if (speed == HAL_SPI_FAST) {
        SPCR = _BV(SPE) | _BV(MSTR) | _BV(CPOL) | _BV(CPHA);
        SPSR = _BV(SPI2X);
    } else {
        SPSR = 0;
        SPCR = _BV(SPE) | _BV(MSTR) | _BV(CPOL) | _BV(CPHA) | _BV(SPR0);
    }
    selected = device;
#if FW_BOARD_HAS_MPU6000
    if (device == HAL_SPI_MPU6000) PORT_OF(FW_BOARD_MPU6000_CS_PORT) &= (uint8_t)~_BV(FW_BOARD_MPU6000_CS_BIT);
#endif
#if FW_BOARD_HAS_MS5611
    if (device == HAL_SPI_MS5611) PORT_OF(FW_BOARD_MS5611_CS_PORT) &= (uint8_t)~_BV(FW_BOARD_MS5611_CS_BIT);
#endif
}

/* polled: 16 cycles a byte at 8 MHz, 128 at 1 MHz, less than an interrupt's entry and exit */
uint8_t hal_spi_transfer(uint8_t out)
{
    SPDR = out;
    while (!(SPSR & _BV(SPIF))) {
    }
    return SPDR;
}

void hal_spi_read(uint8_t *in, uint8_t n)
{
    if (!n) return;
    SPDR = 0;
    while (--n) {
        while (!(SPSR & _BV(SPIF))) {
        }
        uint8_t v = SPDR; /* SPSR then SPDR: SPIF cleared */
        SPDR = 0;         /* the next byte clocks out while this one is stored */
        *in++ = v;
    }
    while (!(SPSR & _BV(SPIF))) {
    }
    *in = SPDR;
}

void hal_spi_end(void)
{
    cs_high(selected);
    selected = 0xFF;
}

/* a pin tied to ground is a 1 bit (the pull-ups hold an open pin high) */
uint8_t hal_board_id(void)
{
    uint8_t id = 0;
    if (!(PIN_OF(FW_BOARD_STRAP0_PORT) & _BV(FW_BOARD_STRAP0_BIT))) id |= 1;
    if (!(PIN_OF(FW_BOARD_STRAP1_PORT) & _BV(FW_BOARD_STRAP1_BIT))) id |= 2;
    return id;
}
