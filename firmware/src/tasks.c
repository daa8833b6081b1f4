/* The scheduler's task table (scheduler.h): what runs after the fast loop, in this order, at
 * which rate, and its nominal budget in cycles. The budgets are the worst measured on the
 * AT90CAN128 in the bench flight (bench/bench_avr.py, HEXSIL_PM's task_max, which holds the
 * scheduler's checks before each task) with a margin of ~5%; an overrun is counted. Their sum
 * with the fast loop's (30,630) fits SCHED_TICK_BUDGET, so every task that is due runs in its
 * tick: the rule decides only when a table is over-subscribed (or a budget grows). */
#include "tasks.h"
#include "gps.h"
#include "gyro_tcal.h"
#include "hal/hal.h"
#include "link.h"
#include "ms5611.h"
#include "params.h"
#include "rom.h"
#include "telemetry.h"

/* Keeps up with a line full of bytes at up to 115200 baud (10 bits a byte: 28.8 a tick); at
 * 230400, the fastest a board accepts (hal/board_config.h), with an uplink up to 55% of the line
 * (a ground station sends a few percent). A burst waits in the ring (255 B) for the next calls. */
_Static_assert((uint32_t)TASK_PARSE_MAX * 10UL * SCHED_TICKS_PER_S >= 115200UL, "the parser keeps up with 115200 baud");

static uint16_t rx_left; /* bytes there at this tick's start, not parsed yet */

void tasks_rx_snapshot(void) { rx_left = hal_uart_available(); }

/* MAVLink frames and the keypad's bytes in (link.c), at most TASK_PARSE_MAX a call; while a
 * reboot waits they are dropped, as ArduPilot ignores MAVLink during its reboot (reboot.h) */
static void parser_task(fc_t *fc)
{
    uint8_t buf[TASK_PARSE_MAX];
    uint16_t n = hal_uart_read(buf, rx_left < TASK_PARSE_MAX ? rx_left : TASK_PARSE_MAX);
    rx_left = (uint16_t)(rx_left - n);
    if (fc->reboot_pending) return;
    for (uint16_t i = 0; i < n; i++) link_rx_byte(fc, buf[i]);
#if FW_BOARD_HAS_MPU6000
    if (!n) gyro_tcal_save(fc); /* a learnt calibration's set, in a call that parsed nothing (one set a call) */
#endif
}

#if FW_BOARD_HAS_NEO6M
/* The barometer's cycle and the GPS's driver by turns, each at 100 Hz in its own ticks: the
 * baro's in the ticks it had, 0 mod 4 (a task first after the fast loop always fits, so it runs
 * every other tick from the first). The turn is the tick's, not a flag's: a static would outlive
 * a start of the in-process library, and the next flight would take the turns the other way. */
static void slow_sensors_task(fc_t *fc)
{
    if ((fc->ticks & 2U) == 0) ms5611_task(fc);
    else gps_task(fc);
}
_Static_assert(FW_BOARD_HAS_MS5611, "the GPS takes its turns beside the barometer");
#endif

/* the parameters' EEPROM write-back, a byte a call when the part is ready */
static void params_task(fc_t *fc)
{
    (void)fc;
    params_tick();
}

#if FW_BOARD_HAS_NEO6M
#define SLOW_BUDGET 3100U
#else
#define SLOW_BUDGET 2700U
#endif

/*                                       task                rate Hz  budget cycles */
const sched_task_t sched_tasks[] ROM_TABLE = {
#if FW_BOARD_HAS_MS5611
    /* first after the fast loop, so its reads and commands fall at the same point of every 4th
     * tick. The budget is measured over a modelled bus (make avr-bench-drivers BOARD=gyro, less
     * the model's cost a byte): the CRC call ~2,120, a D2 ~1,620 (~2,510 below 20 degC, the
     * second order), a D1 ~1,320, the PROM ~750; to confirm on the emulated part (bench_avr.py
     * --board gyro). At most 3,200 keeps the parser and telemetry in its ticks; over the 1,370
     * left of the tick's budget it moves params_task, and at times the statistics, to the next tick */
#if FW_BOARD_HAS_NEO6M
    /* and the GPS's bytes in the ticks between (gps.h): the baro's every other call, as before.
     * The GPS's call is the dearer: a call's 40 bytes with two NAV frames' ends, ~2,700 measured
     * (bench_avr.py --board gyro, the emulator's markers; ~2,950 with the scheduler's checks) */
    SCHED_TASK(slow_sensors_task, 2 * SCHED_TICKS_PER_S / FW_BARO_EVERY_TICKS, SLOW_BUDGET),
#else
    SCHED_TASK(ms5611_task, SCHED_TICKS_PER_S / FW_BARO_EVERY_TICKS, SLOW_BUDGET), /* the barometer's D1/D2 cycle */
#endif
#endif
    SCHED_TASK(parser_task,          400, 8400), /* the MAVLink parser and the keypad bytes */
    SCHED_TASK(telemetry_tick,       400, 8400), /* one frame a call: an ACK, periodic, or on demand */
    SCHED_TASK(params_task,          400,  530), /* EEPROM write-back (504 measured) */
    SCHED_TASK(sched_stats_task,      50, 1300), /* the loop statistics' windows */
};
const uint8_t sched_task_n = sizeof sched_tasks / sizeof sched_tasks[0];
_Static_assert(sizeof sched_tasks / sizeof sched_tasks[0] <= SCHED_MAX_TASKS, "HEXSIL_PM reports every task");
#if FW_BOARD_HAS_MS5611
/* the parser's and telemetry's budgets still fit beside the barometer's: telemetry counts its
 * periods in calls, so it must run in every tick */
_Static_assert(SLOW_BUDGET + 8400U + 8400U <= SCHED_TICK_BUDGET - SCHED_FAST_BUDGET, "the baro leaves room for the parser and telemetry");
#endif
