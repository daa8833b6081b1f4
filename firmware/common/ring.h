/* Single-producer single-consumer byte ring, safe between one ISR and the main loop.
 * Size must be a power of two no larger than 256 (8-bit indices are atomic on the AVR). */
#ifndef RING_H
#define RING_H

#include <stdint.h>

typedef struct {
    uint8_t *buf;
    uint8_t mask;
    volatile uint8_t head; /* written by the producer */
    volatile uint8_t tail; /* written by the consumer */
} ring_t;

static inline uint16_t ring_used(const ring_t *r) { return (uint8_t)(r->head - r->tail); }
static inline uint16_t ring_free(const ring_t *r) { return (uint16_t)r->mask - ring_used(r); }
static inline int ring_put(ring_t *r, uint8_t b)
{
    if (ring_free(r) == 0) return 0;
    r->buf[r->head & r->mask] = b;
    r->head = (uint8_t)(r->head + 1);
    return 1;
}
static inline int ring_get(ring_t *r, uint8_t *b)
{
    if (r->head == r->tail) return 0;
    *b = r->buf[r->tail & r->mask];
    r->tail = (uint8_t)(r->tail + 1);
    return 1;
}

#endif
