/* USART0 to the XBee: interrupt-driven RX and TX rings, so telemetry never blocks control. */
#include "board.h"
#include "hal/hal.h"
#include "ring.h"
#include "hal/uart_rate.h"
#include <avr/interrupt.h>

static uint8_t rx_buf[256], tx_buf[256];
static ring_t rx = {rx_buf, 255, 0, 0}, tx = {tx_buf, 255, 0, 0};
static uint32_t current_baud;
volatile uint16_t uart_overruns;

ISR(USART0_RX_vect)
{
    uint8_t b = UDR0;
    if (!ring_put(&rx, b)) uart_overruns++;
}

ISR(USART0_UDRE_vect)
{
    uint8_t b;
    if (ring_get(&tx, &b)) UDR0 = b;
    else UCSR0B &= (uint8_t)~_BV(UDRIE0);
}

void board_uart_init(uint32_t baud)
{
    uint32_t f = board_clock_uart_hz(); /* F_CPU, or the clock the check found (clock_check.c) */
    current_baud = uart_actual_baud(f, baud); /* what UBRR really gives (hal/uart_rate.h) */
    uint16_t ubrr = uart_ubrr(f, baud);
    UBRR0H = (uint8_t)(ubrr >> 8);
    UBRR0L = (uint8_t)ubrr;
    UCSR0A = _BV(U2X0);
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); /* 8N1 */
    UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

uint16_t hal_uart_read(uint8_t *buf, uint16_t max)
{
    uint16_t n = 0;
    while (n < max && ring_get(&rx, &buf[n])) n++;
    return n;
}

uint16_t hal_uart_write(const uint8_t *buf, uint16_t len)
{
    /* the room once, the head published once: a third of ring_put's cycles a byte */
    uint16_t n = ring_free(&tx);
    if (n > len) n = len;
    uint8_t head = tx.head;
    for (uint16_t i = 0; i < n; i++) tx_buf[head++ & tx.mask] = buf[i];
    __asm__ __volatile__("" ::: "memory"); /* the bytes are in the ring before the ISR may see them */
    tx.head = head;
    if (n) UCSR0B |= _BV(UDRIE0);
    return n;
}

uint16_t hal_uart_tx_free(void) { return ring_free(&tx); }
uint16_t hal_uart_available(void) { return ring_used(&rx); }
uint32_t hal_uart_baud(void) { return current_baud; }
