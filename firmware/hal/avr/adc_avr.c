/* The ADXL335 on ADC0-2, referenced to AREF (tied to the sensor's 3.3 V supply, so the
 * reading is ratiometric), prescaler 128 (125 kHz at 16 MHz). Polled: ~1,700 cycles a read. */
#include "board.h"
#include "hal/hal.h"

void board_adc_init(void)
{
    ADMUX = 0; /* REFS = 00: external AREF */
    ADCSRA = _BV(ADEN) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0);
}

uint16_t hal_adc_read(uint8_t channel)
{
    ADMUX = (uint8_t)(channel & 0x07);
    ADCSRA |= _BV(ADSC);
    while (ADCSRA & _BV(ADSC)) {
    }
    return ADC;
}
