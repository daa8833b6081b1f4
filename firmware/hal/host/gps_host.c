/* The host board's USART1 and its u-blox (gps_host.h). The receiver's bytes are on the line one
 * frame each at its port's rate, from the request that gave them out, and reach the firmware only
 * if its USART1 runs at that rate (ublox_heard_at); the firmware's bytes leave one frame each at
 * its own rate from the tick that wrote them and reach the receiver one lockstep period late
 * (UBLOX_RX_LAG_NS), as on the emulated board. */
#include "hal/host/gps_host.h"
#include "hal/hal.h"
#include "hal/uart_rate.h"
#include "hal/sim/uart_timing.h"
#include "hal/sim/ublox_model.h"
#include "hal/host/host_board.h"
#include "generated/fw_boards.h"
#include "generated/fw_config.h"
#include <string.h>

#define CAP 2048 /* bytes on their way (the lines and the rings) */

static uint8_t present;
static uint32_t fw_baud;      /* the firmware's USART1 rate (UBRR's), 0: off */
static uint64_t fw_frame_ns;
static uint8_t rx[CAP];
static uint64_t rx_done[CAP];
static uint16_t rx_len, rx_pos;
static uint64_t rx_last_done_ns;
static uint8_t tx[CAP];
static uint32_t tx_baud[CAP];
static uint64_t tx_done[CAP];
static uint16_t tx_len;
static uint64_t tx_last_done_ns;

static uint64_t tick_ns(void) { return host_board_time() / FW_CONTROL_DT_US * FW_CONTROL_DT_US * 1000ULL; }

void gps_host_restart(void)
{
    fw_baud = 0;
    rx_len = rx_pos = tx_len = 0;
    rx_last_done_ns = tx_last_done_ns = 0;
}

void gps_host_attach(uint8_t board_id)
{
    static const fw_board_entry_t table[] = FW_BOARD_TABLE;
    present = 0;
    for (unsigned i = 0; i < sizeof table / sizeof table[0]; i++)
        if (table[i].id == board_id) present = table[i].has_neo6m;
    if (present) ublox_power_on(0);
    gps_host_restart();
}

void gps_host_input(uint64_t time_us, const lockstep_sense_t *sense)
{
    if (!present) return;
    uint64_t t_ns = time_us * 1000ULL;
    uint16_t fed = 0;
    while (fed < tx_len && tx_done[fed] + UBLOX_RX_LAG_NS <= t_ns) {
        ublox_rx(tx[fed], tx_baud[fed]);
        fed++;
    }
    memmove(tx, tx + fed, (size_t)(tx_len - fed));
    memmove(tx_baud, tx_baud + fed, (size_t)(tx_len - fed) * sizeof tx_baud[0]);
    memmove(tx_done, tx_done + fed, (size_t)(tx_len - fed) * sizeof tx_done[0]);
    tx_len = (uint16_t)(tx_len - fed);
    ublox_sense(t_ns, sense);
    if (rx_pos) {
        memmove(rx, rx + rx_pos, (size_t)(rx_len - rx_pos));
        memmove(rx_done, rx_done + rx_pos, (size_t)(rx_len - rx_pos) * sizeof rx_done[0]);
        rx_len = (uint16_t)(rx_len - rx_pos);
        rx_pos = 0;
    }
    uint8_t buf[256];
    uint16_t n;
    uint64_t frame = UBLOX_FRAME_NS(ublox_baud());
    uint8_t heard = fw_baud && ublox_heard_at(fw_baud);
    while ((n = ublox_tx(buf, sizeof buf)) > 0) {
        for (uint16_t i = 0; i < n; i++) {
            rx_last_done_ns = uart_rx_done_ns(rx_last_done_ns, t_ns, frame); /* on the line whoever listens */
            if (heard && rx_len < CAP) {
                rx[rx_len] = buf[i];
                rx_done[rx_len++] = rx_last_done_ns;
            }
        }
    }
}

/* the same on every board's build: a board without the GPS never attaches it, and its firmware
 * never calls these */
void hal_gps_uart_begin(uint32_t baud)
{
    fw_baud = uart_actual_baud(FW_F_CPU, baud);
    fw_frame_ns = uart_frame_ns(FW_F_CPU, baud);
    uint64_t now = tick_ns();
    while (rx_pos < rx_len && rx_done[rx_pos] <= now) rx_pos++; /* received: the ring emptied */
    uint64_t at = host_board_time() * 1000ULL;
    while (tx_len && tx_done[tx_len - 1] > at) tx_len--; /* not yet out: lost with the ring (what has left still arrives) */
}

uint16_t hal_gps_uart_available(void)
{
    uint64_t now = tick_ns();
    uint16_t n = 0;
    while (rx_pos + n < rx_len && rx_done[rx_pos + n] <= now && n < HAL_GPS_RX_RING) n++;
    return n;
}

uint16_t hal_gps_uart_read(uint8_t *buf, uint16_t max)
{
    uint64_t now = tick_ns();
    uint16_t n = 0;
    while (n < max && rx_pos < rx_len && rx_done[rx_pos] <= now) buf[n++] = rx[rx_pos++];
    return n;
}

uint16_t hal_gps_uart_tx_free(void)
{
    uint64_t now = host_board_time() * 1000ULL;
    uint16_t waiting = 0; /* bytes not yet begun, less the one in UDR */
    for (uint16_t i = tx_len; i > 0 && tx_done[i - 1] - fw_frame_ns > now; i--) waiting++;
    if (waiting) waiting--;
    return (uint16_t)(waiting >= HAL_GPS_TX_RING ? 0 : HAL_GPS_TX_RING - waiting);
}

uint16_t hal_gps_uart_write(const uint8_t *buf, uint16_t len)
{
    if (!fw_baud) return 0;
    uint16_t room = hal_gps_uart_tx_free();
    uint16_t n = len < room ? len : room;
    if (n > CAP - tx_len) n = (uint16_t)(CAP - tx_len);
    for (uint16_t i = 0; i < n; i++) {
        tx_last_done_ns = uart_tx_done_ns(tx_last_done_ns, host_board_time() * 1000ULL, fw_frame_ns);
        tx[tx_len] = buf[i];
        tx_baud[tx_len] = fw_baud;
        tx_done[tx_len++] = tx_last_done_ns;
    }
    return n;
}
