/* The gyro board's GPS, a u-blox NEO-6M class receiver, as a model of its UART side, written
 * once (plain C11, no simavr): the host board (hal/host/gps_host.c) and the emulator
 * (emulator/board.c) both put the firmware's USART1 bytes through it, so the two builds see the
 * same bytes at the same ticks. The plant computes the solution (sil/plant/gps.py) and the frame
 * carries it (protocol/lockstep.toml, the sense block's gps_* fields); this model speaks UBX and
 * NMEA about it (ublox_model.c: the sources and what is modelled).
 *
 * Time is the board's, in ns. The receiver powers on with the board (ublox_power_on, once: a
 * reset of the AVR leaves it as it is, at whatever rate its last CFG-PRT set).
 *
 * How a board drives it, per lockstep request at t_ns:
 *   ublox_sense(t_ns, &sense)   the request's GPS words; a new epoch's output is composed now
 *   n = ublox_tx(buf, max)      the bytes it put on its TX line since, in order, back to back
 *                               from t_ns at ublox_baud() (timed by hal/sim/uart_timing.h)
 * and for each byte the firmware's TXD1 sends: ublox_rx(byte, the firmware's USART1 baud). A byte
 * on a line whose two ends disagree on the rate (by more than UBLOX_BAUD_TOLERANCE) is garbage to
 * its receiver: the model drops what it is sent at another rate, and the boards drop what it
 * sends to a USART1 at another rate (ublox_heard_at). */
#ifndef UBLOX_MODEL_H
#define UBLOX_MODEL_H

#include <stdint.h>
#include "protocol/lockstep.h"
#include "generated/fw_boards.h"
#include "generated/fw_config.h"

#define UBLOX_FACTORY_BAUD FW_NEO6M_FACTORY_BAUD
#define UBLOX_BAUD_TOLERANCE_PCT 2U /* 8N1's sampling: ~+-4.5 % in all, split between the two ends */
/* the start of simulated GPS time: the plant's t = 0 is this week, at 0 ms into it (a fixed date:
 * nothing in the SIL reads a wall clock) */
#define UBLOX_START_WEEK 2400U

/* One 8N1 frame at the receiver's port rate, ns: the boards time its bytes with it */
#define UBLOX_FRAME_NS(baud) (10000000000ULL / (baud))
/* The firmware's bytes reach the receiver one lockstep period late on both boards: at the request
 * for t, those whose stop bit ended by t - UBLOX_RX_LAG_NS (the emulated AVR has then run them
 * all, the host board too; the receiver acts on them at its next epoch anyway) */
#define UBLOX_RX_LAG_NS ((uint64_t)FW_CONTROL_DT_US * 1000ULL)

void ublox_power_on(uint64_t t_ns);
void ublox_sense(uint64_t t_ns, const lockstep_sense_t *s);
uint16_t ublox_tx(uint8_t *buf, uint16_t max);
void ublox_rx(uint8_t byte, uint32_t sender_baud); /* its answer goes out from the next request on */
uint32_t ublox_baud(void);
/* 1: a byte the receiver sends reaches a UART set to baud (the rates agree) */
uint8_t ublox_heard_at(uint32_t baud);

/* ---- for tests ---- */
typedef struct {
    uint32_t frames_in;     /* well-formed UBX frames received (checksum right) */
    uint32_t bad_checksum;  /* UBX frames dropped for their checksum */
    uint32_t wrong_rate;    /* bytes dropped: sent at another rate than the port's */
    uint32_t acks, naks;    /* ACK-ACK, ACK-NAK sent */
    uint32_t epochs_out;    /* navigation epochs whose messages went out */
    uint32_t dropped;       /* output bytes lost to a full TX buffer (a rate too low for the messages) */
} ublox_stats_t;
const ublox_stats_t *ublox_stats(void);
/* the navigation's output period (ms), as CFG-RATE set it */
uint16_t ublox_meas_ms(void);

#endif
