/* The host boards' side of the SPI door (hal/hal.h): the firmware's bytes go to the parts'
 * register models (hal/sim/spi_parts.h), the same code the emulator's bus runs, at the host
 * board's simulated time (the tick's time: host_board_time() us) and at the SCK the AVR's SPI
 * would clock: F_CPU/16 (SPR0) slow, F_CPU/2 (SPI2X) fast. */
#include "hal/host/spi_host.h"
#include "hal/hal.h"
#include "hal/host/host_board.h"
#include "hal/sim/spi_parts.h"
#include "generated/fw_config.h"

static uint8_t board_id;   /* 0: paper, no part behind the door */
static uint32_t sck_hz = FW_F_CPU / 16;

void host_board_set_board(uint8_t id) { board_id = id; }

uint8_t hal_board_id(void) { return board_id; }

static uint64_t now_ns(void) { return host_board_time() * 1000ULL; }

void hal_spi_begin(uint8_t device, uint8_t speed)
{
    sck_hz = speed == HAL_SPI_FAST ? FW_F_CPU / 2 : FW_F_CPU / 16;
    spi_parts_select(device, now_ns());
}

uint8_t hal_spi_transfer(uint8_t out) { return spi_parts_exchange(out, now_ns(), sck_hz); }

void hal_spi_read(uint8_t *in, uint8_t n)
{
    for (uint8_t i = 0; i < n; i++) in[i] = spi_parts_exchange(0x00, now_ns(), sck_hz);
}

void hal_spi_end(void) { spi_parts_select(-1, now_ns()); }
