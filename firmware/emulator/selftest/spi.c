/* The SPI master and the gyro board's parts on the emulated bus (tests/emulator/test_spi_*.py,
 * run with hexsil-avr-probe --parts 1). GPIOR0 marks what the probe's spi lines cannot show:
 *   0x40 | (PINA & 3)                  the board id strap pins, pull-ups on
 *   0x10 + s / 0x20 + s                before the SPDR write / after SPIF, for setting s = 0-7
 *                                      (SPR1:0 = s & 3, SPI2X = s >> 2)
 *   0xD0 + s / 0xE0 + s                SPSR read 8 SCK periods - 2 cycles after the SPDR write:
 *                                      SPIF clear (D) or already set (E, early)
 *   0xF0 + s / 0xB0 + s                the same 2 cycles after the end: SPIF set (F) or not (B)
 *   0x01 ... 0x0F                      the steps of the parts' script below, at their start
 * The script (the probe prints every byte with its MISO):
 *   1  MPU-6000 WHO_AM_I at 1 MHz, 1 ms after power-on (starting up: 0xFF)
 *   2  MS5611 RESET at 3 ms; 3 PROM words 0-7 at 6 ms; 4 CONVERT D2 OSR 256 and an ADC read
 *      0.3 ms later (early: 0, spoils it); 5 an ADC read 1 ms later (spoiled: 0);
 *   6  CONVERT D1 OSR 4096, ADC read 9.5 ms later (D1), 7 again (repeated: 0);
 *   8  CONVERT D2 OSR 4096, ADC read 9.5 ms later (D2)
 *   9  at 110 ms: MPU-6000 WHO_AM_I at 1 MHz (0x68); the data burst at 8 MHz (asleep: zeros)
 *   10 GYRO_CONFIG = 0x18 at 8 MHz (rejected), read back at 1 MHz (0); 11 the same at 1 MHz (0x18)
 *   12 PWR_MGMT_1 = 0x01 (awake), the data burst at 8 MHz (the words), INT_STATUS twice
 *   13 PWR_MGMT_1 = 0x80 (DEVICE_RESET), WHO_AM_I at once (0xFF)
 *   14 101 ms later: GYRO_CONFIG (0), PWR_MGMT_1 (0x40), WHO_AM_I (0x68); 15 done */
#include <avr/io.h>
#include <util/delay.h>

#define MPU 0
#define BARO 1

static void speed(uint8_t fast)
{
    SPCR = _BV(SPE) | _BV(MSTR) | (fast ? 0 : _BV(SPR0)); /* f/4 x2 = 8 MHz, or f/16 = 1 MHz */
    SPSR = fast ? _BV(SPI2X) : 0;
}

static uint8_t xfer(uint8_t b)
{
    SPDR = b;
    while (!(SPSR & _BV(SPIF))) {
    }
    return SPDR;
}

static void select(uint8_t part, uint8_t fast)
{
    speed(fast);
    if (part == MPU)
        PORTB &= (uint8_t)~_BV(PB0);
    else
        PORTG &= (uint8_t)~_BV(PG1);
}

static void deselect(void)
{
    PORTB |= _BV(PB0);
    PORTG |= _BV(PG1);
}

static uint8_t mpu_read(uint8_t reg, uint8_t fast)
{
    select(MPU, fast);
    xfer(0x80 | reg);
    uint8_t v = xfer(0);
    deselect();
    return v;
}

static void mpu_write(uint8_t reg, uint8_t v, uint8_t fast)
{
    select(MPU, fast);
    xfer(reg);
    xfer(v);
    deselect();
}

static void mpu_burst(void)
{
    select(MPU, 1);
    xfer(0x80 | 0x3B);
    for (uint8_t i = 0; i < 14; i++)
        xfer(0);
    deselect();
}

static void baro_cmd(uint8_t c, uint8_t n_read)
{
    select(BARO, 1);
    xfer(c);
    for (uint8_t i = 0; i < n_read; i++)
        xfer(0);
    deselect();
}

/* SPDR written, SPSR read exactly n cycles after the OUT, then after SPIF: marks */
#define TIMING(s, spcr, spsr, before, after)                                                       \
    do {                                                                                           \
        uint8_t a_, b_;                                                                            \
        SPCR = (spcr);                                                                             \
        SPSR = (spsr);                                                                             \
        GPIOR0 = 0x10 + (s);                                                                       \
        SPDR = 0xA5;                                                                               \
        while (!(SPSR & _BV(SPIF))) {                                                              \
        }                                                                                          \
        GPIOR0 = 0x20 + (s);                                                                       \
        (void)SPDR;                                                                                \
        __asm__ __volatile__("out %1, %2\n\t" : "=r"(a_) : "I"(_SFR_IO_ADDR(SPDR)), "r"(0x5A));    \
        __builtin_avr_delay_cycles(before);                                                        \
        __asm__ __volatile__("in %0, %1\n\t" : "=r"(a_) : "I"(_SFR_IO_ADDR(SPSR)));                \
        __builtin_avr_delay_cycles(after);                                                         \
        __asm__ __volatile__("in %0, %1\n\t" : "=r"(b_) : "I"(_SFR_IO_ADDR(SPSR)));                \
        (void)SPDR;                                                                                \
        GPIOR0 = ((a_ & _BV(SPIF)) ? 0xE0 : 0xD0) + (s);                                           \
        GPIOR0 = ((b_ & _BV(SPIF)) ? 0xF0 : 0xB0) + (s);                                           \
    } while (0)

/* 8 SCK periods = 8 x d cycles; the IN 8d - 2 cycles after the OUT (the OUT takes 1 cycle, then
   the delay before - 1... counted from the OUT's cycle: 1 + before), the second 4 cycles later */
#define T(s, d) TIMING(s, _BV(SPE) | _BV(MSTR) | ((s) & 3), ((s) >> 2) ? _BV(SPI2X) : 0, 8 * (d) - 3, 3)

int main(void)
{
    DDRB = _BV(PB0) | _BV(PB1) | _BV(PB2); /* SS (the MPU-6000's CS), SCK, MOSI */
    PORTB = _BV(PB0);
    DDRG = _BV(PG1);
    PORTG = _BV(PG1);
    PORTA = _BV(PA0) | _BV(PA1); /* the strap's pull-ups */
    __asm__ __volatile__("nop\n\tnop\n\t");
    GPIOR0 = 0x40 | (PINA & 3);

    T(0, 4);
    T(1, 16);
    T(2, 64);
    T(3, 128);
    T(4, 2);
    T(5, 8);
    T(6, 32);
    T(7, 64);

    _delay_ms(1);
    GPIOR0 = 1;
    mpu_read(0x75, 0);
    _delay_ms(2);
    GPIOR0 = 2;
    baro_cmd(0x1E, 0);
    _delay_ms(3);
    GPIOR0 = 3;
    for (uint8_t w = 0; w < 8; w++)
        baro_cmd(0xA0 + 2 * w, 2);
    GPIOR0 = 4;
    baro_cmd(0x50, 0);
    _delay_us(300);
    baro_cmd(0x00, 3);
    _delay_ms(1);
    GPIOR0 = 5;
    baro_cmd(0x00, 3);
    GPIOR0 = 6;
    baro_cmd(0x48, 0);
    _delay_us(9500);
    baro_cmd(0x00, 3);
    GPIOR0 = 7;
    baro_cmd(0x00, 3);
    GPIOR0 = 8;
    baro_cmd(0x58, 0);
    _delay_us(9500);
    baro_cmd(0x00, 3);

    _delay_ms(80);
    GPIOR0 = 9;
    mpu_read(0x75, 0);
    mpu_burst();
    GPIOR0 = 10;
    mpu_write(0x1B, 0x18, 1);
    mpu_read(0x1B, 0);
    GPIOR0 = 11;
    mpu_write(0x1B, 0x18, 0);
    mpu_read(0x1B, 0);
    GPIOR0 = 12;
    mpu_write(0x6B, 0x01, 0);
    mpu_burst();
    mpu_read(0x3A, 1);
    mpu_read(0x3A, 1);
    GPIOR0 = 13;
    mpu_write(0x6B, 0x80, 0);
    mpu_read(0x75, 0);
    _delay_ms(101);
    GPIOR0 = 14;
    mpu_read(0x1B, 0);
    mpu_read(0x6B, 0);
    mpu_read(0x75, 0);
    GPIOR0 = 15;
    for (;;) {
    }
}
