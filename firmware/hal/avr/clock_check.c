/* The clock self-check: is the CPU running at the F_CPU the firmware was built for?
 *
 * The AT90CAN128's watchdog has its own oscillator (1 MHz nominal: WDTO_15MS is 16K of its
 * cycles, 16.3 ms typical at 5 V, 17.1 ms at 3 V) and no interrupt mode, only a reset. So the
 * check is a calibration boot: after any reset that is not the end of a calibration, Timer0
 * counts CPU cycles (an overflow every 256) in a busy loop, the count stored in .noinit RAM,
 * until the watchdog resets the part 16K watchdog cycles later. After that reset (WDRF, and
 * the marker in .noinit) the count gives the CPU clock. It costs one 16.4 ms watchdog period
 * at each start, plus the start-up delay of the second reset (65 ms with our SUT fuses).
 *
 * Candidates: 16 MHz is the crystal (fuses set: hal/avr/fuses.c); 8 MHz the internal RC
 * (CKSEL never set), 2 MHz and 1 MHz the same with CKDIV8 (CLKPR is written to divide-by-1
 * first, so that CKDIV8 left programmed cannot slow the part; a 16 MHz crystal with CKDIV8
 * then runs at 16 MHz, as meant). The watchdog oscillator is only characterised typically
 * (5% between 5 V and 3 V), so the check accepts 16 MHz +-12.5%: it catches wrong fuses and a
 * wrong crystal (12 or 20 MHz), not a crystal's ppm.
 * On a mismatch: the UART is set up for the candidate within 12.5% (16, 8, 4, 2 or 1 MHz), or
 * else for the measured clock, so that the link still works and telemetry reports the
 * mismatch; the ESC pins are never connected (at the wrong clock every pulse would have the
 * wrong width: 940 us would be 1880 us at 8 MHz); and the firmware refuses to unlock
 * (src/arming.c). */
#include "board.h"
#include "hal/hal.h"
#include <avr/power.h>
#include <avr/interrupt.h>
#include <avr/wdt.h>

#define CAL_WDT_CYCLES 16384UL /* WDTO_15MS */
#define CAL_WDT_HZ 1000000UL   /* the watchdog oscillator, nominal */
#define CAL_MAGIC 0xC10Cu      /* "a calibration was running": in .noinit, kept across the reset */

/* CPU Hz that one Timer0 overflow (256 cycles) a watchdog period stands for */
#define CAL_HZ_PER_OVERFLOW 15625UL
_Static_assert(256UL * CAL_WDT_HZ / CAL_WDT_CYCLES == CAL_HZ_PER_OVERFLOW, "256 cycles in 16.384 ms");

static volatile uint16_t cal_magic __attribute__((section(".noinit")));
static volatile uint16_t cal_gray __attribute__((section(".noinit")));

static uint32_t measured_hz; /* rounded to 100 kHz */
static uint32_t uart_hz;     /* the clock the UART is set up for */
static uint8_t clock_ok;

static void calibrate(void) __attribute__((noreturn));
static void calibrate(void)
{
    uint16_t n = 0;
    cal_gray = 0;
    cal_magic = CAL_MAGIC;
    MCUSR = 0;
    TCCR0A = 0;
    TCNT0 = 0;
    TIFR0 = _BV(TOV0);
    wdt_enable(WDTO_15MS); /* WDR and the timed sequence: the 16K watchdog cycles start here */
    TCCR0A = _BV(CS00);    /* Timer0 at clk/1 */
    for (;;) {
        if (TIFR0 & _BV(TOV0)) {
            TIFR0 = _BV(TOV0);
            n++;
            /* Gray code: one bit changes a step, so a reset between the two byte stores
             * leaves the old count or the new one, never a mix */
            cal_gray = n ^ (n >> 1);
        }
    }
}

/* hal_reboot (board_avr.c): the calibration's wait is exactly "the watchdog at its shortest
 * period, and wait", so a reboot is one: interrupts off (no ISR clears TOV0 under the count; the
 * UART's ring stops where it is), and the next boot reads the clock from it, with no second reset */
void board_clock_reboot(void)
{
    cli();
    calibrate();
}

/* within 12.5% of c */
static uint8_t near(uint32_t hz, uint32_t c) { return hz >= c / 8UL * 7UL && hz <= c / 8UL * 9UL; }

static uint16_t gray_decode(uint16_t g)
{
    for (uint16_t s = g >> 1; s; s >>= 1) g ^= s;
    return g;
}

void board_clock_check(void)
{
    clock_prescale_set(clock_div_1);
    if (!(MCUSR & _BV(WDRF)) || cal_magic != CAL_MAGIC) calibrate(); /* does not return */
    cal_magic = 0;
    uint16_t n = gray_decode(cal_gray);
    /* n whole overflows; the reset fell in the next: its middle, (n + 1/2) x 256 cycles in
     * 16384 / 1 MHz = (2n + 1) x 7812.5 Hz */
    uint32_t hz = (uint32_t)(2U * n + 1U) * CAL_HZ_PER_OVERFLOW / 2UL;
    measured_hz = (hz + 50000UL) / 100000UL * 100000UL;
    clock_ok = near(hz, BOARD_F_CPU);
    uart_hz = hz; /* an unknown clock (another crystal): the measurement, to a few per cent */
    for (uint32_t c = 16000000UL; c >= 1000000UL; c /= 2UL)
        if (near(hz, c)) uart_hz = c; /* a likely clock: exact, whatever the watchdog's error */
    if (clock_ok) uart_hz = BOARD_F_CPU;
}

uint32_t board_clock_uart_hz(void) { return uart_hz; }
uint32_t hal_clock_hz(void) { return measured_hz; }
uint8_t hal_clock_ok(void) { return clock_ok; }
