/* hexsil-avr-board: the real AT90CAN128 firmware (the unmodified hexsil.elf) in simavr, as a
 * lockstep board. The plant cannot tell it from the host build (firmware/hal/host): the same
 * frames (lockstep_endpoint.c), the same rules for when bytes and pulses happen.
 *
 *   hexsil-avr-board [--eeprom FILE] [--stats] [--f-cpu HZ] [--vcd FILE] [--gdb PORT] [--profile FILE] ELF
 *
 * --f-cpu runs the part at another clock than the firmware's F_CPU (16 MHz), as a board whose
 * fuses were never set runs at 8 MHz: the firmware's clock check must see it (docs/bring-up.md).
 *
 * The plant owns time. Simulated time T us is CPU cycle c0 + T * f_cpu / 1e6, where c0 is the
 * cycle the firmware started Timer1 (its clock: hal_micros() is 0 there). For a request at t
 * the board runs the CPU up to LEAD_US past the start of the PWM frame (control period) that
 * holds t; the SIL asks at every wake-up, the control ticks, so that is t + LEAD_US:
 *  - ADC: the request's counts, as voltages, during the whole run. The firmware's control
 *    tick at t reads the burst of conversions sampled 0.40-0.08 ms before it (hal/avr/
 *    adc_avr.c), after the previous run ended, so it sees the request's values, as the host
 *    build does.
 *  - PWM: measured on the pins, from the edges of OC1A/B/C and OC3A/B/C. The reply carries
 *    the pulse of the frame that began at the latest frame start <= t (a frame with no edge:
 *    0, "no pulse"). The lead lets that pulse end (pulses up to LEAD_US) before replying.
 *  - UART0: received bytes cross the line at the UART's real rate, timed by
 *    hal/sim/uart_timing.h as on the host; sent bytes are in the reply once their stop bit
 *    has ended by t.
 *  - Faults (watchdog reset, crash, stack overflow, no control tick for NO_TICK_MS) end the
 *    run with an ERROR reply that says what, at which PC and cycle; exit status FAULT.
 *  - Reboots. A watchdog reset that the firmware asked for (hal_reboot writes HAL_MARK_REBOOT to
 *    GPIOR0 first) is no fault: the part boots again from its reset vector, outside simulated
 *    time as at the first boot, and c0 moves so that its clock's 0 (Timer1's start) falls on the
 *    first control tick at or after the reset, as the host boards time it (hal/host/host_board.c).
 *    The SIL's reset (a REBOOT request at t) resets the part at once, as its watchdog would
 *    (WDRF), boots it and puts its clock's 0 at t. Either way what was on the UART's lines and
 *    not yet handed to the plant is lost, and the EEPROM stays.
 *
 * --stats (or HEXSIL_AVR_STATS set in the environment) prints, at exit, the cycles run and
 * slept, the control step's cycles (from the firmware's GPIOR0 tick markers, hal_debug_mark)
 * and the stack's peak (and the reboots), on stderr.
 * The firmware bench (docs/emulator.md):
 *  --vcd FILE      the pins on a timeline (vcd.c): m1..m6 (OC1A-C, OC3A-C), USART0's TX and RX
 *                  lines with the bytes, the ADC mux at each conversion start, and `tick`, high
 *                  during each control step (the GPIOR0 markers).
 *  --gdb PORT      avr-gdb attaches with `target remote :PORT`; the core waits for it to continue,
 *                  and the plant waits in lockstep while a breakpoint holds the core.
 *  --profile FILE  where the control step's cycles go, per function (profile.c), at exit. */
#include "harness.h"
#include "profile.h"
#include "vcd.h"
#include "hal/board_config.h"
#include "hal/hal.h"
#include "hal/sim/lockstep_endpoint.h"
#include "hal/sim/spi_parts.h"
#include "hal/sim/ublox_model.h"
#include "spi_bus.h"
#include "hal/sim/uart_timing.h"
#include "hal/uart_rate.h"
#include "generated/fw_config.h"
#include "generated/fw_params.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* How far past a request's time the CPU runs: past the longest pulse the firmware sends
 * (2000 us, the ESC curve's top), so the frame's pulse is measured; and short of the next
 * tick's conversions, which sample their input at conversion start 0.40 ms before the tick
 * reads them and later (a burst of 3 x 104 us from 2096 us into the frame). */
#define LEAD_US 2040U

_Static_assert(FW_F_CPU % 2000000UL == 0, "the board counts whole cycles a half-microsecond");
#define NO_TICK_MS 100U    /* no control tick for this long: the firmware is stuck */
#define TX_QUEUE 65536     /* sent bytes the plant has not taken yet (a reply carries 1024) */
#define AREF_MV 3300U      /* the ADXL335's supply, tied to AREF (hal/avr/adc_avr.c) */
/* the VCD is written up to this far behind the CPU: a compare-output edge is reported with
   the cycle it happened at, up to a prescaler tick (8 cycles at clk/8) before it is seen */
#define VCD_MARGIN_CYCLES 64U

static emu_t *emu;
static uint64_t c0;        /* the cycle of simulated time 0 */
static int anchored;       /* c0 is known: the first boot is over */
static uint32_t cyc_per_us;
static uint64_t frame_cycles; /* one control period (a PWM frame) */
static uint32_t frame_ns;     /* one UART frame */

/* PWM: per channel, the last rising edge and the last complete pulse with its frame */
static uint64_t rise_cycle[EMU_PWM_CHANNELS];
static int rise_seen[EMU_PWM_CHANNELS];
static uint64_t pulse_frame[EMU_PWM_CHANNELS];
static uint16_t pulse_halfus[EMU_PWM_CHANNELS];
static int pulse_seen[EMU_PWM_CHANNELS];

/* UART0 out: bytes and the cycle their stop bit ends */
static uint8_t tx_byte[TX_QUEUE];
static uint64_t tx_done[TX_QUEUE];
static uint32_t tx_head, tx_tail, tx_lost;

/* control ticks, from the GPIOR0 markers */
static uint64_t tick_begin, tick_last;
static uint64_t tick_count, tick_cycles_sum, tick_cycles_max;
static int in_tick;
static int stats;
/* ...and their parts, from the scheduler's markers (hal.h): the fast loop (from HAL_MARK_TICK),
 * the scheduler's bookkeeping (HAL_MARK_FAST_DONE, several a tick, summed), task i (from
 * HAL_MARK_TASK0 + i), each until the next marker: per tick, then over the run */
#define SEG_N 32
static int seg_mark;
static uint64_t seg_begin, seg_tick[SEG_N], seg_count[SEG_N], seg_sum[SEG_N], seg_max[SEG_N];
static uint8_t seg_seen[SEG_N];
/* how late each tick's marker comes after its PWM frame's start (the firmware's tick time) */
static uint64_t tick_late_max, tick_late_over;
#define TICK_LATE_US 100U /* src/scheduler.h: SCHED_LATE_US */
/* the fast loops' cycles through the last whole second of ticks (the 400 k + 1 first), the
 * windows the firmware's HEXSIL_PM has reported by then (src/scheduler.c) */
static uint64_t sec_ticks, sec_fast_sum, sec_fast_max;

/* reboots: HAL_MARK_REBOOT seen (the next watchdog reset is asked for), and how many so far */
static int reboot_marked;
static uint32_t reboots;
static uint64_t rx_last_done_ns; /* the last received byte's stop bit (uart_timing.h) */

/* USART1 and the gyro board's u-blox (hal/sim/ublox_model.h), fed as the host board feeds it
 * (hal/host/gps_host.c): the firmware's bytes with the cycle their stop bit ends and their rate */
#define GPS_TX_QUEUE 4096
static int gps_present;
static uint8_t gps_tx_byte[GPS_TX_QUEUE];
static uint64_t gps_tx_done[GPS_TX_QUEUE];
static uint32_t gps_tx_baud[GPS_TX_QUEUE];
static uint32_t gps_tx_head, gps_tx_tail;
static uint64_t gps_rx_last_done_ns;

/* the bench: the pins as a VCD, the control step's profile */
static vcd_t *vcd;
static const char *vcd_path;
enum { V_M1, V_M6 = V_M1 + 5, V_TX, V_TX_BYTE, V_RX, V_RX_BYTE, V_ADC_MUX, V_TICK, V_COUNT };
static int vsig[V_COUNT];
static profile_t *profile;
static const char *profile_path;

static uint64_t cycle_of_us(uint64_t us) { return c0 + us * cyc_per_us; }
static uint64_t cycle_of_ns(uint64_t ns) { return c0 + ns * cyc_per_us / 1000ULL; }

static void on_pwm(void *ctx, int ch, int level, uint64_t cycle)
{
    (void)ctx;
    if (vcd)
        vcd_change(vcd, vsig[V_M1 + ch], cycle, (uint32_t)level);
    if (level) {
        rise_cycle[ch] = cycle;
        rise_seen[ch] = 1;
    } else if (rise_seen[ch] && cycle >= c0) {
        uint64_t since = rise_cycle[ch] > c0 ? rise_cycle[ch] - c0 : 0;
        uint64_t half = cyc_per_us / 2; /* cycles a half-microsecond */
        pulse_frame[ch] = (since + frame_cycles / 2) / frame_cycles;
        uint64_t w = (cycle - rise_cycle[ch] + half / 2) / half;
        pulse_halfus[ch] = (uint16_t)(w > 0xFFFF ? 0xFFFF : w);
        pulse_seen[ch] = 1;
        rise_seen[ch] = 0;
    }
}

/* USART1's rate now, from its registers (0: not set up) */
static uint32_t usart1_baud(void)
{
    uint32_t frame = emu_uart_frame_cycles(emu, 1);
    return frame ? (uint32_t)((10ULL * emu_f_cpu(emu) + frame / 2) / frame) : 0;
}

static void on_tx(void *ctx, int uart, uint8_t byte, uint64_t done_cycle)
{
    (void)ctx;
    if (uart == 1) {
        if (gps_tx_head - gps_tx_tail < GPS_TX_QUEUE) {
            gps_tx_byte[gps_tx_head % GPS_TX_QUEUE] = byte;
            gps_tx_done[gps_tx_head % GPS_TX_QUEUE] = done_cycle;
            gps_tx_baud[gps_tx_head % GPS_TX_QUEUE] = usart1_baud();
            gps_tx_head++;
        }
        return;
    }
    if (uart != 0) return;
    if (vcd) {
        uint32_t frame = emu_uart_frame_cycles(emu, 0);
        vcd_uart_frame(vcd, vsig[V_TX], vsig[V_TX_BYTE], done_cycle - frame, frame / 10, byte);
    }
    if (tx_head - tx_tail >= TX_QUEUE) { /* the plant has not asked for seconds: the line sent them anyway */
        tx_tail++;
        tx_lost++;
    }
    tx_byte[tx_head % TX_QUEUE] = byte;
    tx_done[tx_head % TX_QUEUE] = done_cycle;
    tx_head++;
}

static void on_gpior0(void *ctx, uint8_t value, uint64_t cycle)
{
    (void)ctx;
    if (vcd && (value == HAL_MARK_TICK || value == HAL_MARK_IDLE))
        vcd_change(vcd, vsig[V_TICK], cycle, value == HAL_MARK_TICK);
    if (profile && (value == HAL_MARK_TICK || value == HAL_MARK_IDLE))
        profile_gate(profile, value == HAL_MARK_TICK);
    if (value == HAL_MARK_REBOOT) { /* hal_reboot: its watchdog reset is a reboot, not a fault */
        reboot_marked = 1;
        emu_allow_resets(emu, 1);
    }
    if (in_tick && value != HAL_MARK_REBOOT) { /* a part ends */
        seg_tick[seg_mark] += cycle - seg_begin;
        seg_seen[seg_mark] = 1;
        seg_mark = value < SEG_N ? value : HAL_MARK_FAST_DONE;
        seg_begin = cycle;
    }
    if (value == HAL_MARK_TICK && !in_tick) {
        uint64_t late = cycle > c0 ? (cycle - c0) % frame_cycles : 0; /* (a tick late by a frame reads early) */
        if (late > tick_late_max) tick_late_max = late;
        if (late > (uint64_t)TICK_LATE_US * cyc_per_us) tick_late_over++;
        in_tick = 1;
        tick_begin = cycle;
        tick_last = cycle;
        seg_mark = HAL_MARK_TICK;
        seg_begin = cycle;
    } else if (value == HAL_MARK_IDLE && in_tick) {
        uint64_t d = cycle - tick_begin;
        in_tick = 0;
        for (int v = 0; v < SEG_N; v++) {
            if (!seg_seen[v]) continue;
            seg_count[v]++;
            seg_sum[v] += seg_tick[v];
            if (seg_tick[v] > seg_max[v]) seg_max[v] = seg_tick[v];
            seg_tick[v] = 0;
            seg_seen[v] = 0;
        }
        if ((tick_count + 1) % (1000000ULL / FW_CONTROL_DT_US) == 1) { /* (tick_count counts this one below) */
            sec_ticks = tick_count + 1;
            sec_fast_sum = seg_sum[HAL_MARK_TICK];
            sec_fast_max = seg_max[HAL_MARK_TICK];
        }
        tick_count++;
        tick_cycles_sum += d;
        if (d > tick_cycles_max) tick_cycles_max = d;
    }
}

static void on_adc_start(void *ctx, int channel, uint64_t cycle)
{
    (void)ctx;
    if (vcd)
        vcd_change(vcd, vsig[V_ADC_MUX], cycle, (uint32_t)channel);
}

static void open_vcd(void)
{
    static const char *const names[V_COUNT] = {"m1", "m2", "m3", "m4", "m5", "m6", "uart0_tx", "uart0_tx_byte",
                                               "uart0_rx", "uart0_rx_byte", "adc_mux", "tick"};
    static const int bits[V_COUNT] = {1, 1, 1, 1, 1, 1, 1, 8, 1, 8, 3, 1};
    static const uint32_t idle[V_COUNT] = {0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0}; /* a UART line idles high */
    vcd = vcd_open(vcd_path, emu_f_cpu(emu));
    if (vcd == NULL) {
        static char why[300];
        snprintf(why, sizeof why, "--vcd: cannot write %s", vcd_path);
        lockstep_fail(LOCKSTEP_EXIT_LOAD, why);
    }
    for (int i = 0; i < V_COUNT; i++) vsig[i] = vcd_signal(vcd, names[i], bits[i], idle[i]);
}

static void write_profile(void)
{
    FILE *f = fopen(profile_path, "w");
    if (f == NULL) {
        fprintf(stderr, "hexsil-avr-board: --profile: cannot write %s\n", profile_path);
        return;
    }
    profile_write(profile, f, tick_count, frame_cycles);
    if (fclose(f) != 0) fprintf(stderr, "hexsil-avr-board: --profile: cannot write %s\n", profile_path);
}

static void report(void)
{
    if (emu == NULL) return;
    if (vcd && vcd_close(vcd, emu_cycle(emu)) != 0)
        fprintf(stderr, "hexsil-avr-board: --vcd: writing %s failed\n", vcd_path);
    vcd = NULL;
    if (profile) {
        write_profile();
        profile_free(profile);
        profile = NULL;
    }
    if (stats) {
        uint64_t run = emu_cycle(emu);
        fprintf(stderr,
                "hexsil-avr-board stats: cycles=%llu sleep_cycles=%llu sleep_pct=%.1f ticks=%llu "
                "tick_mean_cycles=%.0f tick_max_cycles=%llu stack_peak=%u static_ram=%u tx_lost=%u reboots=%u\n",
                (unsigned long long)run, (unsigned long long)emu_sleep_cycles(emu),
                run ? 100.0 * (double)emu_sleep_cycles(emu) / (double)run : 0.0, (unsigned long long)tick_count,
                tick_count ? (double)tick_cycles_sum / (double)tick_count : 0.0,
                (unsigned long long)tick_cycles_max, emu_stack_peak(emu), emu_static_ram(emu), tx_lost, reboots);
        /* the parts, on a line of their own: fast_, sched_ (bookkeeping), task<i>_ runs, mean, max */
        fprintf(stderr, "hexsil-avr-board parts: tick_late_max_cycles=%llu tick_late_over_100us=%llu sec_ticks=%llu "
                "sec_fast_sum=%llu sec_fast_max=%llu", (unsigned long long)tick_late_max, (unsigned long long)tick_late_over,
                (unsigned long long)sec_ticks, (unsigned long long)sec_fast_sum, (unsigned long long)sec_fast_max);
        for (int v = 0; v < SEG_N; v++) {
            if (!seg_count[v]) continue;
            char name[16];
            if (v == HAL_MARK_TICK) snprintf(name, sizeof name, "fast");
            else if (v >= HAL_MARK_TASK0) snprintf(name, sizeof name, "task%d", v - HAL_MARK_TASK0);
            else snprintf(name, sizeof name, "sched");
            fprintf(stderr, " %s_runs=%llu %s_mean_cycles=%.1f %s_max_cycles=%llu", name, (unsigned long long)seg_count[v],
                    name, (double)seg_sum[v] / (double)seg_count[v], name, (unsigned long long)seg_max[v]);
        }
        fprintf(stderr, "\n");
    }
    emu_close(emu);
    emu = NULL;
}

/* Run the part from a reset until the firmware starts Timer1 (its clock), outside simulated time.
 * The firmware's clock check (hal/avr/clock_check.c) ends a boot that is not the end of a
 * calibration in a watchdog reset: one reset on the way is that calibration boot; any other is a
 * fault. Returns Timer1's start cycle. */
static uint64_t run_boot(void)
{
    uint64_t limit = emu_cycle(emu) + emu_f_cpu(emu) / 2; /* half a second of start-up is plenty */
    uint32_t resets0 = emu_watchdog_resets(emu);
    emu_allow_resets(emu, 1);
    spi_bus_after_reset(); /* every boot follows a reset (or the power-on) */
    while (emu_timer1_start_cycle(emu) == 0) {
        if (emu_cycle(emu) > limit) lockstep_fail(LOCKSTEP_EXIT_FAULT, "the firmware did not start Timer1 (its clock) in 0.5 s");
        if (emu_took_reset(emu)) spi_bus_after_reset(); /* the calibration's reset, or the one that began this boot */
        if (emu_run_until(emu, emu_cycle(emu) + 1000) != EMU_OK) lockstep_fail(LOCKSTEP_EXIT_FAULT, emu_fault_text(emu));
        if (emu_watchdog_resets(emu) - resets0 > 1)
            lockstep_fail(LOCKSTEP_EXIT_FAULT, "a second watchdog reset before Timer1 started (one is the clock check's)");
    }
    emu_allow_resets(emu, 0);
    (void)emu_took_reset(emu);
    reboot_marked = 0;
    tick_last = emu_cycle(emu);
    return emu_timer1_start_cycle(emu);
}

/* The firmware's clock starts at simulated time t_us from Timer1's start cycle. */
static void anchor(uint64_t timer1_cycle, uint64_t t_us)
{
    if (timer1_cycle < t_us * cyc_per_us) lockstep_fail(LOCKSTEP_EXIT_FAULT, "the boot's clock would start before cycle 0");
    c0 = timer1_cycle - t_us * cyc_per_us;
    anchored = 1;
}

/* What a reset takes from the UART: the bytes queued for the line and the one on it (lost), and
 * the bytes sent whose stop bit had not ended at `cycle` (cut); with the SIL's reset (all), every
 * byte not yet handed to the plant. */
static void uart_reset(uint64_t cycle, int all)
{
    emu_uart_rx_flush(emu, 0);
    rx_last_done_ns = 0;
    emu_uart_rx_flush(emu, 1); /* and USART1's: the receiver keeps its state, the lines are lost */
    gps_tx_head = gps_tx_tail = 0;
    gps_rx_last_done_ns = 0;
    while (tx_head != tx_tail && (all || tx_done[(tx_head - 1) % TX_QUEUE] > cycle)) tx_head--;
}

/* The firmware's hal_reboot ended in its watchdog's reset: boot it again, its clock's 0 at the
 * first control tick at or after the reset (the host boards' rule). */
static void watchdog_reboot(void)
{
    uint64_t rc = emu_last_reset_cycle(emu);
    uint64_t tick_ns = (uint64_t)FW_CONTROL_DT_US * 1000ULL;
    uint64_t reset_ns = rc > c0 ? (rc - c0) * 1000ULL / cyc_per_us : 0;
    uint64_t boot_us = (reset_ns + tick_ns - 1) / tick_ns * FW_CONTROL_DT_US;
    uart_reset(rc, 0);
    anchor(run_boot(), boot_us);
    reboots++;
}

/* The SIL's reset (lockstep REBOOT at t): the part reset now, as its watchdog would, booted, its
 * clock's 0 at t; no pulse in the frame at t, nothing of the UART's left. */
static void sil_reboot(const lockstep_request_in_t *in)
{
    if (in->time_us % FW_CONTROL_DT_US != 0)
        lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "REBOOT: the emulated board is reset at a control tick");
    emu_reset_now(emu);
    (void)emu_took_reset(emu);
    uart_reset(emu_cycle(emu), 1);
    for (int ch = 0; ch < EMU_PWM_CHANNELS; ch++) rise_seen[ch] = pulse_seen[ch] = 0;
    anchor(run_boot(), in->time_us);
    reboots++;
}

/* Run the CPU to simulated time t_us (the cycle is worked out again each slice: a reboot on the
 * way moves c0) */
static void run_to(uint64_t t_us)
{
    uint64_t no_tick = (uint64_t)NO_TICK_MS * 1000ULL * cyc_per_us;
    while (emu_cycle(emu) < cycle_of_us(t_us)) {
        uint64_t cycle = cycle_of_us(t_us);
        uint64_t next = emu_cycle(emu) + frame_cycles; /* slices, so that a stuck firmware is seen */
        if (next > cycle) next = cycle;
        if (emu_run_until(emu, next) != EMU_OK) lockstep_fail(LOCKSTEP_EXIT_FAULT, emu_fault_text(emu));
        if (emu_took_reset(emu)) watchdog_reboot(); /* (without HAL_MARK_REBOOT it was a fault above) */
        if (vcd && emu_cycle(emu) > VCD_MARGIN_CYCLES) vcd_flush(vcd, emu_cycle(emu) - VCD_MARGIN_CYCLES);
        if (emu_cycle(emu) > tick_last + no_tick) {
            static char why[160];
            snprintf(why, sizeof why,
                     "no control tick for %u ms: the firmware is stuck at PC 0x%04x, cycle %llu (the last tick began at cycle %llu)",
                     NO_TICK_MS, (unsigned)emu_pc(emu), (unsigned long long)emu_cycle(emu), (unsigned long long)tick_last);
            lockstep_fail(LOCKSTEP_EXIT_FAULT, why);
        }
    }
}

/* Boot: write the HELLO's settings to EEPROM, run until the firmware starts its clock, which is
 * the HELLO's time. */
static void boot(const lockstep_request_in_t *in)
{
    uint8_t block[BOARD_CONFIG_BYTES];
    board_config_pack(block, in->hello.baud, in->hello.frame_mode, in->hello.vert_mode);
    emu_eeprom_write(emu, BOARD_CONFIG_ADDR, block, sizeof block);
    if (in->hello.params_n) emu_eeprom_write(emu, FW_PARAMS_ADDR, in->hello.params, in->hello.params_n); /* a run's --params */
    emu_return_on_reset(emu, 1); /* a reset stops the run there: a reboot's boot is this board's */
    uint64_t t1 = run_boot();
    if (in->time_us % FW_CONTROL_DT_US != 0 || in->time_us > 1000000ULL)
        lockstep_fail(LOCKSTEP_EXIT_SEQUENCE, "HELLO: the emulated board starts at a control tick within the first second");
    anchor(t1, in->time_us);
    frame_ns = uart_frame_ns(emu_f_cpu(emu), in->hello.baud);
}

/* A request's sensor values, held while the CPU runs to the next request: the ADC inputs as
 * voltages, the SPI parts' words */
static void set_sense(const lockstep_sense_t *s, uint64_t t_us)
{
    for (int ch = 0; ch < LOCKSTEP_ADC_CHANNELS; ch++) {
        uint32_t c = s->adc[ch] > 1023 ? 1023 : s->adc[ch];
        emu_set_adc_mv(emu, ch, (c * AREF_MV + 1022U) / 1023U); /* ceil: the count round-trips */
    }
    spi_parts_sense(t_us * 1000ULL, s->imu, s->baro, (uint8_t)s->parts);
}

/* The parts' clock: simulated time in ns, as the host boards give theirs (host_board_time), never
 * going back (a boot runs outside simulated time, before the anchor that follows it) */
static uint64_t parts_clock(void *ctx, uint64_t cycle)
{
    static uint64_t last;
    (void)ctx;
    uint64_t ns = anchored && cycle > c0 ? (cycle - c0) * 1000ULL / cyc_per_us : 0; /* the first boot: at 0, as the host's */
    if (ns < last) ns = last;
    return last = ns;
}

/* The board's SPI parts, joined to the core, powered on (once: they keep their state across the
 * AVR's resets), with the board's chip selects and id strap (sil/airframe/boards) */
static void attach_parts(const lockstep_hello_t *h)
{
    static const uint16_t no_prom[LOCKSTEP_PROM_WORDS];
    const fw_board_entry_t *b = spi_parts_board(h->board_id);
    if (!b) lockstep_fail(LOCKSTEP_EXIT_VERSION, "HELLO: a board id this emulator does not know (sil/airframe/boards)");
    const spi_bus_pin_t cs[SPI_PARTS_COUNT] = {{b->mpu6000_cs_port, b->mpu6000_cs_bit}, {b->ms5611_cs_port, b->ms5611_cs_bit}};
    const spi_bus_pin_t strap[2] = {{b->strap_port[0], b->strap_bit[0]}, {b->strap_port[1], b->strap_bit[1]}};
    if (spi_bus_attach(emu, cs, strap, h->board_id) != 0) lockstep_fail(LOCKSTEP_EXIT_LOAD, "the core has no SPI for the board's parts");
    spi_parts_attach(h->board_id, h->prom_given ? h->prom : no_prom);
    spi_bus_set_clock(parts_clock, NULL);
    gps_present = b->has_neo6m;
    if (gps_present) ublox_power_on(0);
}

/* The u-blox at a request (t_us), as gps_host_input: the firmware's bytes done by a lockstep
 * period ago to it, its new solution, its bytes onto USART1's line (if the rates agree) */
static void gps_step(const lockstep_sense_t *s, uint64_t t_us)
{
    if (!gps_present) return;
    uint64_t t_ns = t_us * 1000ULL;
    while (gps_tx_tail != gps_tx_head) {
        uint64_t c = gps_tx_done[gps_tx_tail % GPS_TX_QUEUE];
        uint64_t done_ns = c > c0 ? (c - c0) * 1000ULL / cyc_per_us : 0;
        if (done_ns + UBLOX_RX_LAG_NS > t_ns) break;
        ublox_rx(gps_tx_byte[gps_tx_tail % GPS_TX_QUEUE], gps_tx_baud[gps_tx_tail % GPS_TX_QUEUE]);
        gps_tx_tail++;
    }
    ublox_sense(t_ns, s);
    uint8_t buf[256];
    uint16_t n;
    uint64_t frame = UBLOX_FRAME_NS(ublox_baud());
    uint32_t fw_baud = usart1_baud();
    int heard = fw_baud && ublox_heard_at(fw_baud);
    uint64_t avr_frame_ns = (uint64_t)emu_uart_frame_cycles(emu, 1) * 1000ULL / cyc_per_us;
    while ((n = ublox_tx(buf, sizeof buf)) > 0) {
        for (uint16_t i = 0; i < n; i++) {
            gps_rx_last_done_ns = uart_rx_done_ns(gps_rx_last_done_ns, t_ns, frame);
            if (heard) emu_uart_inject(emu, 1, buf[i], cycle_of_ns(gps_rx_last_done_ns - avr_frame_ns));
        }
    }
}

/* A reply: its pulses (NULL: none), the parts' configuration */
static void reply(uint16_t type, uint64_t t_us, uint64_t wake_us, const uint16_t *pulse, const uint8_t *tx, uint16_t n)
{
    lockstep_out_t o;
    memset(&o, 0, sizeof o);
    if (pulse) memcpy(o.pulse, pulse, sizeof o.pulse);
    spi_parts_config(o.part_cfg);
    lockstep_reply(type, t_us, wake_us, &o, tx, n);
}

/* The firmware's UBRR must give the rate the link times bytes at; checked once it has run. */
static void check_uart_rate(void)
{
    static int checked;
    if (checked || tx_head == 0) return; /* once the firmware has used its UART */
    uint64_t fw = emu_uart_frame_cycles(emu, 0), want = (uint64_t)frame_ns * cyc_per_us / 1000ULL;
    if (fw != want) {
        static char why[160];
        snprintf(why, sizeof why, "UART0 frame is %llu cycles, the link's %llu: the firmware runs another baud",
                 (unsigned long long)fw, (unsigned long long)want);
        lockstep_fail(LOCKSTEP_EXIT_FAULT, why);
    }
    checked = 1;
}

static void receive(const uint8_t *data, uint16_t n, uint64_t t_us)
{
    /* bytes start at t, or where the CPU already is if the plant stepped finer than the tick
     * (then they come later than on the host, and the rule still keeps them out of the window) */
    uint64_t t_ns = t_us * 1000ULL, now_ns = (emu_cycle(emu) - c0) * 1000ULL / cyc_per_us + 1ULL;
    if (emu_cycle(emu) > c0 && now_ns > t_ns) t_ns = now_ns;
    for (uint16_t i = 0; i < n; i++) {
        rx_last_done_ns = uart_rx_done_ns(rx_last_done_ns, t_ns, frame_ns);
        uint64_t start = cycle_of_ns(rx_last_done_ns - frame_ns);
        emu_uart_inject(emu, 0, data[i], start);
        if (vcd) /* at the link's rate (the firmware may not have set its UART yet) */
            vcd_uart_frame(vcd, vsig[V_RX], vsig[V_RX_BYTE], start, (uint32_t)((uint64_t)frame_ns * cyc_per_us / 10000ULL), data[i]);
    }
}

static void reply_step(uint64_t t_us)
{
    static uint8_t out[LOCKSTEP_MAX_BYTES];
    uint16_t pulse[LOCKSTEP_PWM_CHANNELS];
    uint64_t frame = t_us / FW_CONTROL_DT_US;
    for (int ch = 0; ch < LOCKSTEP_PWM_CHANNELS; ch++)
        pulse[ch] = pulse_seen[ch] && pulse_frame[ch] == frame ? pulse_halfus[ch] : 0;
    uint16_t n = 0;
    uint64_t by = cycle_of_us(t_us);
    while (tx_tail != tx_head && n < LOCKSTEP_MAX_BYTES && tx_done[tx_tail % TX_QUEUE] <= by)
        out[n++] = tx_byte[tx_tail++ % TX_QUEUE];
    reply(LOCKSTEP_STEP_ACK, t_us, (frame + 1) * FW_CONTROL_DT_US, pulse, out, n);
}

static void usage(const char *why)
{
    fprintf(stderr, "hexsil-avr-board: %s\nusage: hexsil-avr-board [--eeprom FILE] [--stats] [--f-cpu HZ] [--vcd FILE] "
                    "[--gdb PORT] [--profile FILE] ELF\n", why);
    exit(2);
}

int main(int argc, char **argv)
{
    const char *elf = NULL, *eeprom = NULL;
    int gdb_port = 0;
    uint32_t f_cpu = FW_F_CPU;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--eeprom") == 0) {
            if (++i >= argc) usage("--eeprom needs a file");
            eeprom = argv[i];
        } else if (strcmp(argv[i], "--vcd") == 0) {
            if (++i >= argc) usage("--vcd needs a file");
            vcd_path = argv[i];
        } else if (strcmp(argv[i], "--profile") == 0) {
            if (++i >= argc) usage("--profile needs a file");
            profile_path = argv[i];
        } else if (strcmp(argv[i], "--gdb") == 0) {
            char *end = NULL;
            if (++i >= argc) usage("--gdb needs a TCP port");
            long port = strtol(argv[i], &end, 10);
            if (end == argv[i] || *end || port < 1 || port > 65535) usage("--gdb: the port is a number 1..65535");
            gdb_port = (int)port;
        } else if (strcmp(argv[i], "--f-cpu") == 0) {
            char *end = NULL;
            unsigned long v = ++i < argc ? strtoul(argv[i], &end, 10) : 0;
            if (end == NULL || *end || v < 2000000UL || v > 32000000UL || v % 2000000UL)
                usage("--f-cpu needs a clock in Hz, a multiple of 2 MHz from 2 to 32 MHz");
            f_cpu = (uint32_t)v;
        } else if (strcmp(argv[i], "--stats") == 0) {
            stats = 1;
        } else if (argv[i][0] == '-') {
            usage("unknown option");
        } else if (elf == NULL) {
            elf = argv[i];
        } else {
            usage("one ELF only");
        }
    }
    if (elf == NULL) usage("no ELF given");
    if (getenv("HEXSIL_AVR_STATS") != NULL) stats = 1; /* for benchmarks that start it through the SIL */

    lockstep_open("hexsil-avr-board");
    char err[256];
    emu_config_t cfg = {.elf_path = elf, .f_cpu = f_cpu, .aref_mv = AREF_MV, .avcc_mv = 5000, .eeprom_path = eeprom};
    emu_hooks_t hooks = {.pwm_edge = on_pwm, .uart_tx = on_tx, .gpior0 = on_gpior0, .adc_start = on_adc_start};
    lockstep_request_in_t in;
    lockstep_next(&in); /* HELLO (the endpoint refuses anything else) */
    emu = emu_open(&cfg, &hooks, err, sizeof err);
    if (emu == NULL) lockstep_fail(LOCKSTEP_EXIT_LOAD, err);
    atexit(report);
    if (vcd_path) open_vcd();
    if (profile_path) {
        uint32_t flash_bytes = 0;
        const uint8_t *flash = emu_flash(emu, &flash_bytes);
        profile = profile_open(elf, emu_vectors_end(), err, sizeof err);
        if (profile == NULL) lockstep_fail(LOCKSTEP_EXIT_LOAD, err);
        profile_set_flash(profile, flash, flash_bytes);
        emu_set_step_hook(emu, profile_step, profile);
    }
    if (gdb_port) {
        if (emu_gdb_listen(emu, gdb_port, err, sizeof err) != 0) lockstep_fail(LOCKSTEP_EXIT_LOAD, err);
        fprintf(stderr, "hexsil-avr-board: waiting for gdb: avr-gdb -ex 'target remote :%d' %s\n", gdb_port, elf);
    }
    cyc_per_us = emu_f_cpu(emu) / 1000000U;
    frame_cycles = (uint64_t)FW_CONTROL_DT_US * cyc_per_us;
    attach_parts(&in.hello);
    boot(&in);
    set_sense(&in.sense, in.time_us);
    reply(LOCKSTEP_HELLO_ACK, in.time_us, in.time_us, NULL, NULL, 0);
    for (;;) {
        lockstep_next(&in);
        if (in.type == LOCKSTEP_REBOOT) {
            sil_reboot(&in);
            set_sense(&in.sense, in.time_us);
            reply(LOCKSTEP_REBOOT_ACK, in.time_us, in.time_us, NULL, NULL, 0);
            continue;
        }
        set_sense(&in.sense, in.time_us);
        gps_step(&in.sense, in.time_us);
        receive(in.data, in.n, in.time_us);
        /* to LEAD_US past the start of the frame that holds t: the next tick's conversions then
         * sample the next request's inputs, however the plant's steps fall */
        run_to(in.time_us / FW_CONTROL_DT_US * FW_CONTROL_DT_US + LEAD_US);
        check_uart_rate();
        reply_step(in.time_us);
    }
}
