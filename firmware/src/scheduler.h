/* The firmware's time, as ArduPilot's AP_Scheduler runs it on the 8-bit APM 2.x boards: every
 * 2.5 ms tick the fast loop first (app.c: sensors, estimate, the checks, control, mixer, PWM),
 * then the tasks of one table (tasks.c), each with a rate and a nominal cycle budget, in the
 * time left in the tick.
 *  - The decisions are nominal: a task runs when it is due and its budget fits in what is left
 *    of SCHED_TICK_BUDGET after the fast loop's SCHED_FAST_BUDGET and the budgets of the tasks
 *    already run this tick; else it waits for the next tick. Nothing decides on measured time,
 *    so the host build and the AVR build make the same decisions, bit for bit.
 *  - The measurements are the board's (hal_cycles: Timer1 on the AT90CAN128, a model of the
 *    nominal budgets on the host): the fast loop's, each task's and the whole tick's mean and
 *    worst cycles over windows of a second, each task's overruns (a run past its budget:
 *    ArduPilot's long loops), the late ticks (a fast loop that starts more than SCHED_LATE_US
 *    after its tick's time) and the load. Telemetry reports them (SYS_STATUS.load, HEXSIL_PM).
 *  - On time: the scheduler is cooperative, and the fast loop of the next tick starts on time as
 *    long as the tick's real cycles stay under its 40,000. Each task is bounded (the parser
 *    takes at most TASK_PARSE_MAX bytes a call, telemetry packs at most one frame), so the
 *    budgets bound what a tick can spend, and an overrun eats the slack between
 *    SCHED_TICK_BUDGET and the period first; one that runs past the period makes the next fast
 *    loop late, and that is counted (docs/firmware.md, Scheduler). */
#ifndef SCHEDULER_H
#define SCHEDULER_H

#include "fc.h"

#define SCHED_TICKS_PER_S (1000000UL / FW_CONTROL_DT_US)
#define SCHED_CYCLES_PER_US (FW_F_CPU / 1000000UL)
#define SCHED_TICK_CYCLES (SCHED_CYCLES_PER_US * FW_CONTROL_DT_US) /* 40,000 at 16 MHz */
/* The nominal budgets: the fast loop's (its goal's worst), and the tick's for the fast loop
 * and the tasks together (80% of the period: the rest is slack for the interrupts and for an
 * overrun). The tasks' budgets are their worst cases, which seldom meet in one tick: the whole
 * tick's measured worst has its own goal, 24,000 (bench/bench_avr.py). */
#define SCHED_FAST_BUDGET 12000U
#define SCHED_TICK_BUDGET 32000U
/* A fast loop that starts later than this after its tick's time is late: past the UART's read
 * window (hal/sim/uart_timing.h), the AVR's tick would read other bytes than the host's */
#define SCHED_LATE_US 100U
#define SCHED_MAX_TASKS 5 /* HEXSIL_PM's arrays */

typedef struct {
    void (*run)(fc_t *fc);
    uint8_t every;   /* ticks from one run to the next: SCHED_TICKS_PER_S / rate */
    uint16_t budget; /* nominal cycles a run */
} sched_task_t;

/* A table row: the rate in Hz must divide the tick rate (a compile error otherwise) */
#define SCHED_TASK(fn, hz, cycles)                                                                     \
    {(fn), (uint8_t)(SCHED_TICKS_PER_S / (hz) + 0 * sizeof(struct { int rate_divides_400 : (SCHED_TICKS_PER_S % (hz)) == 0 ? 1 : -1; })), \
     (cycles)}

/* the loop statistics' rows: the fast loop, each task, the whole tick */
enum { SCHED_ROW_FAST = 0, SCHED_ROW_TASK0 = 1 };
#define SCHED_ROW_TICK(n_tasks) (SCHED_ROW_TASK0 + (n_tasks))

typedef struct {
    uint16_t mean, max, runs; /* over the last closed window (a second), cycles */
} sched_row_t;

void sched_init(void);
/* One tick at fc->now_us: the fast loop, then the tasks that are due and fit. */
void sched_tick(fc_t *fc, void (*fast_loop)(fc_t *fc));
/* The statistics task (in the table at 50 Hz): closes one row's window a run, a divide each. */
void sched_stats_task(fc_t *fc);

uint8_t sched_task_count(void);
const sched_row_t *sched_row(uint8_t row);
uint16_t sched_task_budget(uint8_t task);
uint16_t sched_task_rate_hz(uint8_t task);
uint16_t sched_overruns(uint8_t task); /* since boot, saturating */
uint16_t sched_late_ticks(void);       /* since boot, saturating */
uint16_t sched_late_max_us(void);      /* the latest fast loop's start in the last window */
/* SYS_STATUS.load: the whole tick's mean over its period, permille */
uint16_t sched_load_permille(void);

#endif
