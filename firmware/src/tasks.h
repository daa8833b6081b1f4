/* The scheduler's task table (tasks.c) and the tasks that have no module of their own. */
#ifndef TASKS_H
#define TASKS_H

#include "scheduler.h"
#include "rom.h"

/* The most bytes the parser task takes a call (the rest waits in the UART's ring). */
#define TASK_PARSE_MAX 32

extern const sched_task_t sched_tasks[] ROM_TABLE;
extern const uint8_t sched_task_n;

/* First in the fast loop: the received bytes there at the tick's start, which the parser task
 * may read this tick (on the AVR more arrive while the tick runs: they wait for the next). */
void tasks_rx_snapshot(void);

#endif
