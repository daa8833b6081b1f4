/* The gyro board's GPS: a u-blox NEO-6M on USART1 (hal.h: hal_gps_uart_*), its UBX driver (the
 * u-blox 6 protocol spec GPS.G6-SW-10018; ArduPilot's AP_GPS_UBLOX speaks the same messages).
 *
 * Bring-up, as ArduPilot's driver finds a receiver: listen at GPS_BAUD (a receiver already set,
 * after a reset of the AVR alone), then at the part's factory rate (FW_BOARD_NEO6M_FACTORY_BAUD),
 * GPS_LISTEN_S each, until a valid frame or NMEA line is heard. At the factory rate, CFG-PRT sets
 * the port to GPS_BAUD, UBX only; then at GPS_BAUD, its ACK heard, CFG-RATE (200 ms: the part's
 * top 5 Hz) and CFG-MSG turn NAV-POSLLH, NAV-SOL and NAV-VELNED on. Running, an epoch is
 * complete when all three of one iTOW have come; no NAV frame for GPS_LOST_S starts the
 * bring-up again. Every frame it sends goes out right after something was heard from the
 * receiver, in the quiet after the receiver's epoch: the receiver takes a configuration at its
 * next epoch (hal/sim/ublox_model.c), and a rate is changed only there, so nothing is on the
 * line when it changes.
 *
 * The parser: UBX frames (sync 0xB5 0x62, class, id, length, payload, Fletcher checksum), the
 * three NAV messages decoded once their checksum is right (frames of other messages, or longer
 * than the messages taken, are read through and dropped); NMEA is only noticed ("$ ... \n"), never
 * decoded. Bytes are parsed at most GPS_PARSE_MAX a call, in the sensors task (tasks.c) at 100 Hz,
 * of those there at the tick's start (gps_rx_snapshot), so the host board and the AVR parse the
 * same bytes in the same call. */
#ifndef GPS_H
#define GPS_H

#include "fc.h"

#if FW_BOARD_HAS_NEO6M
#define GPS_BAUD 38400UL
#define GPS_PARSE_MAX 40U /* a call's bytes: 4,000 B/s at 100 Hz, above 38400 baud's 3,840 */

/* the first tick: USART1 listening at GPS_BAUD */
void gps_init(fc_t *fc);
/* first thing in the tick (app.c): the bytes there now */
void gps_rx_snapshot(void);
/* the driver: parse, decode, bring the receiver up (tasks.c, 100 Hz) */
void gps_task(fc_t *fc);
/* GPS_RAW_INT's fix type (MAVLink GPS_FIX_TYPE): 0 no receiver heard, 1 no fix, 3 3D */
uint8_t gps_fix_type(const fc_t *fc);
#endif

#endif
