/* When UART bytes are on the line, in simulated nanoseconds: one rule for the host board
 * (host_board.c) and the emulated AT90CAN128 (firmware/emulator/board.c), so that both give
 * the firmware each received byte at the same control tick.
 *
 * The plant hands over, with the request for time t, the bytes that reached the board's radio
 * since the last request. On the board they then cross the UART one frame time each. The
 * firmware reads its UART at the start of a control tick (every FW_CONTROL_DT_US), but on the
 * AVR that read comes a few microseconds after the tick's nominal time (wake-up, the timer
 * ISR), and an RX interrupt needs a few more. So no byte may finish in the window
 * [tick - UART_RX_GUARD_NS, tick + UART_RX_LEAD_NS): a byte that would is held back to the
 * window's end. Then "done by the tick's nominal time" (the host's test) and "in the ring when
 * the AVR's tick reads it" are the same thing. A byte handed over at t is read at the next
 * tick after t at the earliest: one control period of latency, on both boards. */
#ifndef UART_TIMING_H
#define UART_TIMING_H

#include <stdint.h>
#include "generated/fw_config.h"

#define UART_TICK_NS ((uint64_t)FW_CONTROL_DT_US * 1000ULL)
#define UART_RX_LEAD_NS 100000ULL /* > the AVR's tick-to-UART-read time (~10 us measured) */
#define UART_RX_GUARD_NS 25000ULL /* > the RX interrupt's latency, with another ISR running */

/* The end of the stop bit of the next received byte, after one done at prev_done_ns, for bytes
 * handed over at t_ns; frame_ns is one 8N1 frame at the UART's real rate. */
static inline uint64_t uart_rx_done_ns(uint64_t prev_done_ns, uint64_t t_ns, uint64_t frame_ns)
{
    uint64_t start = prev_done_ns > t_ns ? prev_done_ns : t_ns;
    uint64_t done = start + frame_ns;
    uint64_t phase = done % UART_TICK_NS;
    if (phase < UART_RX_LEAD_NS) done += UART_RX_LEAD_NS - phase;
    else if (phase >= UART_TICK_NS - UART_RX_GUARD_NS) done += UART_TICK_NS - phase + UART_RX_LEAD_NS;
    return done;
}

/* The end of the stop bit of a transmitted byte written at write_ns, after one done at
 * prev_done_ns (the shifter sends back to back while the ring has bytes). */
static inline uint64_t uart_tx_done_ns(uint64_t prev_done_ns, uint64_t write_ns, uint64_t frame_ns)
{
    return (prev_done_ns > write_ns ? prev_done_ns : write_ns) + frame_ns;
}

#endif
