/* USART1 to the gyro board's u-blox (hal.h: hal_gps_uart_*): RX and TX rings as USART0's, smaller.
 * A board without the GPS builds none of it (no rings in its RAM). */
#include "board.h"
#include "hal/hal.h"
#include "ring.h"
#include "hal/uart_rate.h"
#include "fw_board.h"

#if FW_BOARD_HAS_NEO6M
#include <avr/interrupt.h>

static uint8_t rx_buf[HAL_GPS_RX_RING + 1], tx_buf[HAL_GPS_TX_RING + 1];
static ring_t rx = {rx_buf, HAL_GPS_RX_RING, 0, 0}, tx = {tx_buf, HAL_GPS_TX_RING, 0, 0};
_Static_assert(((HAL_GPS_RX_RING + 1) & HAL_GPS_RX_RING) == 0 && ((HAL_GPS_TX_RING + 1) & HAL_GPS_TX_RING) == 0,
               "ring sizes are powers of two");

ISR(USART1_RX_vect)
{
    uint8_t b = UDR1;
    ring_put(&rx, b); /* full: the byte is lost, as the part's own FIFO would lose it (the driver counts frames) */
}

ISR(USART1_UDRE_vect)
{
    uint8_t b;
    if (ring_get(&tx, &b)) UDR1 = b;
    else UCSR1B &= (uint8_t)~_BV(UDRIE1);
}

void hal_gps_uart_begin(uint32_t baud)
{
    uint32_t f = board_clock_uart_hz();
    uint16_t ubrr = uart_ubrr(f, baud);
    UCSR1B = 0; /* off while the rate changes: what was on the line is lost, as the rings' contents */
    rx.head = rx.tail = 0;
    tx.head = tx.tail = 0;
    UBRR1H = (uint8_t)(ubrr >> 8);
    UBRR1L = (uint8_t)ubrr;
    UCSR1A = _BV(U2X1);
    UCSR1C = _BV(UCSZ11) | _BV(UCSZ10); /* 8N1 */
    UCSR1B = _BV(RXEN1) | _BV(TXEN1) | _BV(RXCIE1);
}

uint16_t hal_gps_uart_read(uint8_t *buf, uint16_t max)
{
    /* the count once, the tail published once: a third of ring_get's cycles a byte */
    uint16_t n = ring_used(&rx);
    if (n > max) n = max;
    uint8_t tail = rx.tail;
    for (uint16_t i = 0; i < n; i++) buf[i] = rx_buf[tail++ & rx.mask];
    __asm__ __volatile__("" ::: "memory"); /* the bytes are read before the ISR may reuse their slots */
    rx.tail = tail;
    return n;
}

uint16_t hal_gps_uart_write(const uint8_t *buf, uint16_t len)
{
    uint16_t n = 0;
    while (n < len && ring_put(&tx, buf[n])) n++;
    if (n) UCSR1B |= _BV(UDRIE1);
    return n;
}

uint16_t hal_gps_uart_tx_free(void) { return ring_free(&tx); }
uint16_t hal_gps_uart_available(void) { return ring_used(&rx); }
#else
void hal_gps_uart_begin(uint32_t baud) { (void)baud; }
uint16_t hal_gps_uart_read(uint8_t *buf, uint16_t max) { (void)buf; (void)max; return 0; }
uint16_t hal_gps_uart_write(const uint8_t *buf, uint16_t len) { (void)buf; (void)len; return 0; }
uint16_t hal_gps_uart_tx_free(void) { return 0; }
uint16_t hal_gps_uart_available(void) { return 0; }
#endif
