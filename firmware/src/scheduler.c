/* The scheduler (scheduler.h says the rules; the table is tasks.c). */
#include "scheduler.h"
#include "tasks.h"
#include "hal/hal.h"
#include "rom.h"
#include <string.h>

#define ROWS (SCHED_MAX_TASKS + 2)
#define LATE_CYCLES ((uint32_t)SCHED_LATE_US * SCHED_CYCLES_PER_US)
_Static_assert(SCHED_FAST_BUDGET < SCHED_TICK_BUDGET && SCHED_TICK_BUDGET <= SCHED_TICK_CYCLES, "the budgets fit the tick");
_Static_assert(SCHED_TICK_CYCLES < 65536UL, "a tick's cycles fit the rows' 16 bits");
_Static_assert(SCHED_TICKS_PER_S <= 255 * 50UL && SCHED_TICKS_PER_S % 50 == 0, "the statistics task runs at 50 Hz");

typedef struct {
    uint32_t sum;
    uint16_t runs, max;
} acc_t;

static acc_t acc[ROWS];               /* the window being measured */
static sched_row_t rep[ROWS];         /* ...and the last one closed */
static uint16_t last_run[SCHED_MAX_TASKS];
static uint16_t overruns[SCHED_MAX_TASKS];
static uint16_t tick_n;               /* ticks since start (wraps) */
static uint16_t late_ticks;
static uint16_t late_max, late_max_acc; /* the window's latest start (cycles), and the one closed */
static uint8_t stats_run;             /* the statistics task's runs in its window: 0..49 */

__attribute__((noinline)) static void row_add(uint8_t r, uint32_t cycles)
{
    acc_t *a = &acc[r];
    uint16_t c = cycles > 0xFFFFUL ? 0xFFFFu : (uint16_t)cycles;
    a->sum += c;
    if (a->runs < 0xFFFFu) a->runs++;
    if (c > a->max) a->max = c;
}

void sched_init(void)
{
    memset(acc, 0, sizeof acc);
    memset(rep, 0, sizeof rep);
    memset(overruns, 0, sizeof overruns);
    tick_n = 0;
    late_ticks = late_max = late_max_acc = 0;
    stats_run = 0;
    for (uint8_t i = 0; i < sched_task_n; i++) /* every task is due at the first tick */
        last_run[i] = (uint16_t)(0u - ROM_U8(&sched_tasks[i].every));
}

#ifdef SCHED_TEST_OVERRUN_TASK
/* Test builds only (make avr-overrun, host-overrun): task SCHED_TEST_OVERRUN_TASK runs
 * SCHED_TEST_OVERRUN_CYCLES past its budget every SCHED_TEST_OVERRUN_EVERY ticks
 * (tests/emulator/test_scheduler.py): on the AVR it spins on the cycle counter, on the host the
 * model spends them */
static void test_overrun(uint8_t i, uint32_t since)
{
    if (i != SCHED_TEST_OVERRUN_TASK || tick_n % SCHED_TEST_OVERRUN_EVERY != 0) return;
    hal_cycles_model(SCHED_TEST_OVERRUN_CYCLES);
    while (hal_cycles() - since < (uint32_t)ROM_U16(&sched_tasks[i].budget) + SCHED_TEST_OVERRUN_CYCLES) { /* spin */
    }
}
#endif

/* One cycle count a boundary: a task's figure runs from the end of the one before it (or of the
 * fast loop) to its own end, so it holds the scheduler's checks of the tasks before it that did
 * not run; what follows the last task is the tick's only cycles in no other figure. */
void sched_tick(fc_t *fc, void (*fast_loop)(fc_t *fc))
{
    hal_debug_mark(HAL_MARK_TICK);
    uint32_t start = hal_cycles();
    uint32_t late = start - fc->now_us * SCHED_CYCLES_PER_US; /* the same clock: hal.h */
    if ((int32_t)late > 0) {
        uint16_t c = late > 0xFFFFUL ? 0xFFFFu : (uint16_t)late;
        if (c > late_max_acc) late_max_acc = c;
        if (late > LATE_CYCLES && late_ticks < 0xFFFFu) late_ticks++;
    }
    fast_loop(fc);
    hal_cycles_model(SCHED_FAST_BUDGET);
    uint32_t t = hal_cycles();
    hal_debug_mark(HAL_MARK_FAST_DONE);
    row_add(SCHED_ROW_FAST, t - start);
    uint16_t left = SCHED_TICK_BUDGET - SCHED_FAST_BUDGET;
    for (uint8_t i = 0; i < sched_task_n; i++) {
        const sched_task_t *task = &sched_tasks[i];
        if ((uint16_t)(tick_n - last_run[i]) < ROM_U8(&task->every)) continue; /* not due */
        uint16_t budget = ROM_U16(&task->budget);
        if (budget > left) continue;                                        /* does not fit: the next tick */
        left = (uint16_t)(left - budget);
        last_run[i] = tick_n;
        hal_debug_mark((uint8_t)(HAL_MARK_TASK0 + i));
        ((void (*)(fc_t *))ROM_U16(&task->run))(fc);
        hal_cycles_model(budget);
#ifdef SCHED_TEST_OVERRUN_TASK
        test_overrun(i, t);
#endif
        uint32_t end = hal_cycles();
        hal_debug_mark(HAL_MARK_FAST_DONE);
        uint32_t d = end - t;
        t = end;
        row_add((uint8_t)(SCHED_ROW_TASK0 + i), d);
        if (d > budget && overruns[i] < 0xFFFFu) overruns[i]++;
    }
    tick_n++;
    row_add(SCHED_ROW_TICK(sched_task_n), hal_cycles() - start);
}

void sched_stats_task(fc_t *fc)
{
    (void)fc;
    uint8_t r = stats_run;
    if (++stats_run >= 50) stats_run = 0; /* 50 runs at 50 Hz: a window of a second a row */
    if (r > SCHED_ROW_TICK(sched_task_n)) return;
    acc_t *a = &acc[r];
    rep[r].mean = a->runs ? (uint16_t)(a->sum / a->runs) : 0;
    rep[r].max = a->max;
    rep[r].runs = a->runs;
    memset(a, 0, sizeof *a);
    if (r == 0) {
        late_max = late_max_acc;
        late_max_acc = 0;
    }
}

uint8_t sched_task_count(void) { return sched_task_n; }
const sched_row_t *sched_row(uint8_t row) { return &rep[row < ROWS ? row : ROWS - 1]; }
uint16_t sched_task_budget(uint8_t task) { return task < sched_task_n ? ROM_U16(&sched_tasks[task].budget) : 0; }
uint16_t sched_task_rate_hz(uint8_t task)
{
    return task < sched_task_n ? (uint16_t)(SCHED_TICKS_PER_S / ROM_U8(&sched_tasks[task].every)) : 0;
}
uint16_t sched_overruns(uint8_t task) { return task < sched_task_n ? overruns[task] : 0; }
uint16_t sched_late_ticks(void) { return late_ticks; }
uint16_t sched_late_max_us(void) { return (uint16_t)(late_max / SCHED_CYCLES_PER_US); }
uint16_t sched_load_permille(void)
{
    /* mean cycles x 1000 / 40,000 */
    return (uint16_t)(rep[SCHED_ROW_TICK(sched_task_n)].mean / (uint16_t)(SCHED_TICK_CYCLES / 1000UL));
}
