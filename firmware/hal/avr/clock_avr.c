/* Time on the board: Timer1 overflows every 2.5 ms (the PWM frame); micros adds TCNT1 / 2.
 * And idle sleep until a time. */
#include "board.h"
#include "hal/hal.h"
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <util/atomic.h>

static volatile uint32_t overflow_us;
static volatile uint32_t overflow_cycles; /* hal_cycles: 40,000 a frame (16 MHz) */

ISR(TIMER1_OVF_vect)
{
    overflow_us += 2500UL;
    overflow_cycles += 40000UL;
    board_adc_frame_start(); /* the accelerometer's burst is timed from each frame start */
}

void board_clock_init(void)
{
    TIMSK1 |= _BV(TOIE1);
}

uint32_t hal_micros(void)
{
    uint32_t base;
    uint16_t count;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        base = overflow_us;
        count = TCNT1;
        if ((TIFR1 & _BV(TOV1)) && count < BOARD_PWM_TOP / 2) base += 2500UL; /* overflow pending */
    }
    return base + count / 2U;
}

/* Cycles: Timer1 counts at clk/8 (BOARD_PWM_TOP + 1 counts a 2.5 ms frame), and the overflows
 * add a frame's 40,000: the same clock as hal_micros x 16, in 8-cycle steps (~30 cycles a call) */
_Static_assert(BOARD_F_CPU == 16000000UL && (BOARD_PWM_TOP + 1UL) * 8UL == 40000UL, "hal_cycles: 16 cycles a microsecond");
uint32_t hal_cycles(void)
{
    uint32_t base;
    uint16_t count;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        base = overflow_cycles;
        count = TCNT1;
        if ((TIFR1 & _BV(TOV1)) && count < BOARD_PWM_TOP / 2) base += 40000UL; /* overflow pending */
    }
    return base + (uint16_t)(count << 3);
}

void hal_cycles_model(uint16_t n) { (void)n; }

/* Idle sleep until wake_us. Every interrupt wakes the CPU (the Timer1 overflow every 2.5 ms,
 * the ADC burst, Timer0, each UART byte: ~2,000 a second at 57600 baud); it checks and sleeps
 * again here, not by a return through the main loop. The firmware's wake-ups are its ticks, on
 * the frame grid, so the check is the last frame start against wake_us (a 32-bit compare with
 * interrupts off); a wake inside the current frame is timed by hal_micros. SLEEP right after
 * SEI runs before any interrupt: one that is due cannot slip in between and be slept through. */
void hal_wait(uint32_t wake_us)
{
    sleep_enable();
    for (;;) {
        cli();
        int32_t frame_left = (int32_t)(wake_us - overflow_us);
        if (frame_left <= 0 || (frame_left < 2500 && (int32_t)(wake_us - hal_micros()) <= 0)) break;
        sei();
        sleep_cpu();
    }
    sleep_disable();
    sei();
}
