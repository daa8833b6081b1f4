/* libFuzzer harness over the firmware's whole input path, through the in-process library
 * (hal/lib/hal_lib.c: fw_start, fw_step) on the host board (hal/host/host_board.c):
 *   UART bytes -> MAVLink parser / raw keypad bytes -> input, arming, failsafe
 *   -> control ticks -> PWM and telemetry,
 * with the fuzzer choosing the timing, the ADC values and the bytes.
 *
 * Input format (every field is optional at the end of the input: a short read is zero):
 *   [config]      1 byte: bits 0-3 baud index into XBee rates (mod 9), bit 4 frame mode (+),
 *                 bit 5 vert mode (paper)
 *   then records, each
 *   [hdr]         bits 0-5 n = UART bytes that follow (0..63), bit 6 ADC follows,
 *                 bit 7 long time field
 *   [time]        short (bit 7 clear): 1 byte, delta = b * 100 us (0..25.5 ms);
 *                 long (bit 7 set): 2 bytes big-endian v; v & 0x3FFF = A ms (0..16.4 s);
 *                 bit 14 clear: one fw_step A ms after the previous one;
 *                 bit 14 set: follow the firmware's own wake-up times (the lockstep cadence)
 *                 for A ms, the record's bytes delivered at the first of them
 *   [adc]         if bit 6: x, y, z as 3 x 2 bytes little-endian, masked to 10 bits
 *                 (otherwise the previous values stay; the first are level, at rest: 512 512 410)
 *   [data]        n bytes delivered to the UART at that step
 * fw_start runs once per input, fw_step once per record (or per wake-up, see bit 14).
 * Simulated time is capped at SIM_CAP_US per input, to keep executions fast.
 *
 * Invariants, checked after every fw_step; a broken one prints a line on stderr and aborts:
 *   I1 every output pulse is 0 or 940..2000 us (1880..4000 half-us);
 *   I2 locked means all six at 940 us: from the first PWM frame that begins after a control
 *      tick has run in phase LOCKED (a width goes out from the next frame); a lock between
 *      two ticks (a disarm frame, say) holds the last pulses until then, and is not flagged;
 *   I3 no unlock without an unlock request: the phase leaves LOCKED only in a step that
 *      begins before the bytes of a COMMAND_LONG MAV_CMD_COMPONENT_ARM_DISARM param1 = 1
 *      frame handed over earlier have surely been read (they cross the UART, then wait for a
 *      tick: one_step bounds it), with a good
 *      CRC, from a station that can be the bound one, or after a possible keypad unlock
 *      (below). The frame is looked for at every STX of the byte stream, whatever the
 *      firmware's parser state (its resync and inter-byte timeout are its own business), with
 *      any target. The stations that can be bound: the default SYSID_MYGCS (255) and every id
 *      any PARAM_SET of SYSID_MYGCS in the input names (any target, in range or not, before
 *      or after the frame): a superset of the frames the firmware can accept. So another
 *      station's unlock (or forced lock, I4) is a finding;
 *   I4 no lock in flight (the phase leaves TAKEOFF or FLYING for anything but FLYING)
 *      without the force code (an ARM_DISARM frame with param2 = 21196, from a station that
 *      can be the bound one as in I3, handed over recently
 *      enough: its bytes cross the UART and are read at the next tick, see one_step), a
 *      keypad '9' (the emergency-stop run, approximated as below) since the last unlock, or
 *      touchdown: landed (fc->landed, read through app_state()) at the end of the step
 *      before (a lock by command comes before the step's control ticks), or the failsafe's
 *      own lock in one of the step's ticks (failsafe -> LOCKED) on a z count that says
 *      "on the ground" (ground_adc), or a crash detected in one of the step's ticks
 *      (src/crash.h: fc->crash_count grew) on counts that show its cause (crash_adc).
 *      Build with -DHEXSIL_FUZZ_ARMING_RULES=0 for a firmware without the rule (I4 and I7 go);
 *   I5 the telemetry is clean MAVLink: the tx stream parses frame after frame with no
 *      stray byte and no bad CRC, and what it says is in range (HEARTBEAT and
 *      HEXSIL_STATE phase, failsafe and crash, SERVO_OUTPUT_RAW / HEXSIL_ROTORS pulses in
 *      940..2000 us, the heartbeat's mode one of HEXSIL_MODE's, ALT_HOLD only in vert mode
 *      rate and LAND only armed, HEXSIL_STATE's frame and vert mode the configured ones,
 *      STATUSTEXT with a severity and a text, PARAM_VALUE's index, count, type and no NaN,
 *      VFR_HUD's heading and throttle in range);
 *   I6 the state read through app_state() is in range (phase, failsafe, crash);
 *   I7 touchdown is not detected in flight on a z count that no collective in flight
 *      explains as standing on the ground (ground_adc: an independent check on the
 *      detector, necessary not sufficient: its 300 ms of persistence are its own to count).
 * Plus whatever ASan and UBSan catch on the way.
 *
 * The keypad's requests are approximated conservatively, so that the harness need not
 * follow input.c's rule as it changes (it was a lone '9', 10 ms of quiet each side; it is
 * now a run of '9' bytes at auto-repeat cadence lasting KEY_RAW_TOGGLE_RUN_MS, and
 * KEY_RAW_ESTOP_RUN_MS for the emergency stop, each alone: nothing within its quiet time but
 * good frames). A run that toggles or stops has three digits at least (the first gap is at
 * most 800 ms, the others 200), and anything between two of its digits but a good frame
 * (noise, a bad frame, another digit) ends it or breaks its gap. So every digit of it but the
 * first and the last has, next to it in its record (bytes a record's instant puts back to
 * back), nothing or a good frame: before it, nothing or a frame's last byte; after it,
 * nothing or a frame's first. Such a '9' counts as a possible keypad request: at once, or
 * with a frame after it, at the step that frame turns out good (a framer found it, one is
 * started at every STX; the firmware decides the digit no earlier; once an STX finds no framer
 * free, every '9' counts), whatever its timing, its run or the parser's state. It permits one unlock (at that step or any later one) until an
 * unlock not explained by an ARM frame consumes it, and any lock until the next unlock.
 * This admits more than the firmware's rule, never less: a '9' with garbage or a bad frame
 * next to it can never excuse an unlock or a lock, which is what the quiet rule is there to
 * prevent.
 *
 * The phase is read through the public app API (app_state() in src/app.h); the telemetry
 * is decoded with the generated C MAVLink headers (through src/mavlink_cfg.h, as the
 * firmware does) and checked against itself.
 *
 * -DHEXSIL_FUZZ_SELFTEST: the harness treats an ARM frame as no request at all, so a
 * valid unlock by frame breaks I3: the test checks the fuzzer finds that at once.
 */
#ifndef HEXSIL_FUZZ_ARMING_RULES
#define HEXSIL_FUZZ_ARMING_RULES 1
#endif
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/hal.h"
#include "hal/uart_rate.h"
#include "hal/host/host_board.h"
#include "app.h"
#include "fc.h"
#define MAVLINK_CFG_FULL_CRC_TABLE /* this file parses the telemetry: every message's CRC_EXTRA */
#include "mavlink_cfg.h"
#include "generated/fw_config.h"
#include "generated/fw_params.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#include "hal/lib/hal_lib.h"

/* fw_step with the ADC counts and the pulses as arrays (the frame's blocks around them) */
static uint64_t step_adc(uint64_t time_us, const uint16_t adc_in[HOST_ADC_CHANNELS], const uint8_t *rx, uint16_t n_rx,
                         uint16_t pwm[HAL_MOTORS], uint8_t *tx, uint16_t tx_max, uint16_t *n_tx)
{
    lockstep_sense_t s;
    lockstep_out_t o;
    uint8_t sense[LOCKSTEP_SENSE_BYTES], out[LOCKSTEP_OUT_BYTES];
    memset(&s, 0, sizeof s);
    memcpy(s.adc, adc_in, sizeof s.adc);
    lockstep_sense_pack(sense, &s);
    uint64_t wake = fw_step(time_us, sense, rx, n_rx, out, tx, tx_max, n_tx);
    lockstep_out_unpack(out, &o);
    memcpy(pwm, o.pulse, sizeof o.pulse);
    return wake;
}

/* fw_start from the settings, as a HELLO says them */
static void start(uint32_t baud, uint8_t frame_mode, uint8_t vert_mode)
{
    char hello[64];
    int n = snprintf(hello, sizeof hello, "baud=%lu frame=%s vert=%s", (unsigned long)baud, frame_mode ? "plus" : "x",
                     vert_mode ? "paper" : "rate");
    if (fw_start((const uint8_t *)hello, (uint16_t)n) != NULL) abort();
}

#define SIM_CAP_US (30ULL * 1000000ULL)  /* a flight, a link loss (5 s) and a descent, twice over */
#define STEP_CAP 20000u
#define FORCE_CODE 21196.0f
#define PULSE_LOCKED FW_PULSE_START_HALFUS
#define PULSE_MIN 1880u
#define PULSE_MAX 4000u

static const uint32_t bauds[9] = {1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400};

/* A cursor over the input: reads past its end give zeros. */
typedef struct {
    const uint8_t *p;
    size_t left;
} cursor_t;

static uint8_t take(cursor_t *c)
{
    if (!c->left) return 0;
    c->left--;
    return *c->p++;
}

/* A framer on the caller's own buffers (the firmware's channel 0 lives in its own
 * translation units). The telemetry decoder takes it as it is: any error is a finding. */
static uint8_t frame_char(mavlink_message_t *rx, mavlink_status_t *st, uint8_t c)
{
    return mavlink_frame_char_buffer(rx, st, c, NULL, NULL);
}

/* The receive side: one framer started at every STX byte, fed until it finishes or fails,
 * so a frame is found wherever it starts (frames are at most ~90 bytes: a few dozen can be
 * open at once, and MAX_SCAN bounds them). */
#define MAX_SCAN 128
typedef struct {
    mavlink_message_t msg;
    mavlink_status_t st;
    uint8_t after_nine; /* opened right after a '9' whose other neighbour is clean: a good frame
                           makes that '9' a possible keypad byte (see the keypad, above) */
} scanner_t;

static struct {
    /* framers open on the received bytes (see scanner_t) */
    scanner_t scan[MAX_SCAN];
    uint8_t n_scan;
    uint8_t scan_lost;        /* an STX found no framer free: from then on any '9' is a possible keypad byte */
    /* the decoder of the firmware's telemetry */
    mavlink_message_t tx_msg;
    mavlink_status_t tx_st;
    uint32_t tx_frames;

    uint8_t frame_mode, vert_mode;
    uint8_t prev_phase;
    uint8_t locked_settled;   /* LOCKED, and a control tick has run since the lock */
    uint64_t prev_frame;      /* the PWM frame of the previous step (sim_us / FW_CONTROL_DT_US) */
    uint32_t byte_us;         /* one UART frame at the firmware's real rate, rounded up */
    uint64_t line_free_us;    /* when the bytes handed over so far have crossed the UART */
    uint64_t arm_until_us;    /* an unlock frame handed over may act until then */
    uint64_t force_until_us;  /* and a forced lock */
    uint64_t prev_us;         /* the previous step's time: this step's ticks come after it */
    uint32_t prev_ticks;
    uint8_t nine_unlock;      /* a lone '9' not yet consumed by an unlock */
    uint8_t nine_lock;        /* a lone '9' since the last unlock */
    uint8_t prev_landed, prev_failsafe;
    uint16_t prev_crash_count;
    uint64_t step_no;
    uint8_t bindable[32];     /* bit s: system id s may be the bound station (I3, I4) */
} h;

/* per step: what the bytes of this step contained */
typedef struct {
    uint8_t arm;     /* a parsed ARM_DISARM param1 = 1 */
    uint8_t force;   /* a parsed ARM_DISARM with param2 = 21196 */
    uint8_t lone9;
} step_req_t;

static const char *const phase_name[] = {"LOCKED", "ESC_START", "STANDBY", "TAKEOFF", "FLYING"};

static uint64_t sim_us;
static uint16_t adc[HOST_ADC_CHANNELS];

/* HEXSIL_FUZZ_TRACE=1 in the environment: every phase or failsafe change on stderr (to
 * see what a seed or a crash input does; run it on one file) */
static int trace = -1;

static void broken(const char *what, const fc_t *fc)
{
    fprintf(stderr, "hexsil fuzz: invariant broken at step %llu (t=%lu us): %s\n", (unsigned long long)h.step_no,
            (unsigned long)fc->now_us, what);
    fprintf(stderr, "hexsil fuzz:   phase %s -> %s, failsafe %u -> %u, landed %u -> %u, touchdown_ticks %u, "
                    "%lu ticks this step, adc %u %u %u, collective %u rpm\n",
            h.prev_phase < 5 ? phase_name[h.prev_phase] : "?", fc->phase < 5 ? phase_name[fc->phase] : "?",
            h.prev_failsafe, fc->failsafe, h.prev_landed, fc->landed, fc->touchdown_ticks,
            (unsigned long)(fc->ticks - h.prev_ticks), adc[0], adc[1], adc[2], fc->collective_rpm);
    abort();
}

static void bindable_add(float id)
{
    if (id >= 0.0f && id <= 255.0f) { /* a whole id or not (the firmware refuses a fraction): a superset */
        uint8_t s = (uint8_t)id;
        h.bindable[s >> 3] |= (uint8_t)(1u << (s & 7));
    }
}

static uint8_t is_bindable(uint8_t s) { return (h.bindable[s >> 3] >> (s & 7)) & 1u; }

/* Every station a frame in the input could bind: looked for in all the UART bytes of the input
 * before it runs (a SYSID_MYGCS set may come after the frame it excuses: a superset, never less),
 * its records walked as LLVMFuzzerTestOneInput walks them */
static uint8_t all_rx[1u << 20];

static void prescan_bindable(const uint8_t *data, size_t size)
{
    cursor_t c = {data, size};
    size_t n = 0;
    (void)take(&c); /* [config] */
    while (c.left) {
        uint8_t hdr = take(&c);
        uint16_t len = hdr & 0x3F;
        for (uint8_t k = (hdr & 0x80) ? 2 : 1; k; k--) (void)take(&c); /* [time] */
        if (hdr & 0x40)
            for (uint8_t k = 0; k < 6; k++) (void)take(&c); /* [adc] */
        if (len > c.left) len = (uint16_t)c.left;
        if (n + len <= sizeof all_rx) {
            memcpy(all_rx + n, c.p, len);
            n += len;
        }
        c.p += len;
        c.left -= len;
    }
    const uint8_t *d = all_rx;
    mavlink_message_t msg;
    mavlink_status_t st;
    for (size_t start = 0; start < n; start++) {
        if (d[start] != MAVLINK_STX && d[start] != MAVLINK_STX_MAVLINK1) continue;
        memset(&st, 0, sizeof st);
        st.parse_state = MAVLINK_PARSE_STATE_IDLE;
        for (size_t i = start; i < n && i < start + MAVLINK_MAX_PACKET_LEN; i++) {
            uint8_t r = frame_char(&msg, &st, d[i]);
            if (r == MAVLINK_FRAMING_OK && msg.msgid == MAVLINK_MSG_ID_PARAM_SET) {
                mavlink_param_set_t ps;
                mavlink_msg_param_set_decode(&msg, &ps);
                if (strncmp(ps.param_id, "SYSID_MYGCS", sizeof ps.param_id) == 0) bindable_add(ps.param_value);
            }
            if (st.parse_state <= MAVLINK_PARSE_STATE_IDLE) break;
        }
    }
}

static void on_rx_frame(const mavlink_message_t *m, step_req_t *req)
{
    if (m->msgid != MAVLINK_MSG_ID_COMMAND_LONG) return;
    if (!is_bindable(m->sysid)) return; /* another station's: never obeyed */
    mavlink_command_long_t cmd;
    mavlink_msg_command_long_decode(m, &cmd);
    if (cmd.command != MAV_CMD_COMPONENT_ARM_DISARM) return;
#ifndef HEXSIL_FUZZ_SELFTEST
    if (cmd.param1 == 1.0f) req->arm = 1;
#endif
    if (cmd.param2 == FORCE_CODE) req->force = 1;
}

static uint8_t is_stx(uint8_t c) { return c == MAVLINK_STX || c == MAVLINK_STX_MAVLINK1; }

static void scan_rx(const uint8_t *d, uint16_t n, step_req_t *req)
{
    uint8_t prev_framed = 0; /* the byte before ended a good frame (in this record) */
    uint8_t nine_open = 0;   /* the byte before was a '9' clean before it, and this one is an STX */
    for (uint16_t i = 0; i < n; i++) {
        uint8_t c = d[i];
        uint8_t framed = 0;
        if (is_stx(c)) {
            if (h.n_scan < MAX_SCAN) {
                scanner_t *s = &h.scan[h.n_scan++];
                memset(&s->st, 0, sizeof s->st);
                s->st.parse_state = MAVLINK_PARSE_STATE_IDLE;
                s->after_nine = nine_open;
            } else {
                h.scan_lost = 1;
                if (nine_open) req->lone9 = 1;
            }
        }
        for (uint8_t k = 0; k < h.n_scan;) {
            scanner_t *s = &h.scan[k];
            uint8_t r = frame_char(&s->msg, &s->st, c);
            if (r == MAVLINK_FRAMING_OK) {
                on_rx_frame(&s->msg, req);
                framed = 1;
                if (s->after_nine) req->lone9 = 1;
            }
            if (s->st.parse_state <= MAVLINK_PARSE_STATE_IDLE) { /* done or failed: drop it */
                h.n_scan--;
                if (k != h.n_scan) memcpy(s, &h.scan[h.n_scan], sizeof *s);
            } else {
                k++;
            }
        }
        /* a '9' with, next to it in this record, nothing or a good frame's last byte before, and
         * nothing (it is the record's last) or a frame that turns out good after */
        uint8_t nine = c == '9' && (i == 0 || prev_framed || h.scan_lost);
        if (nine && (i + 1 == n || h.scan_lost)) req->lone9 = 1;
        nine_open = nine && i + 1 < n && is_stx(d[i + 1]);
        prev_framed = framed;
    }
}

#if HEXSIL_FUZZ_ARMING_RULES
/* Could a tick have seen touchdown on this z count? Touchdown (src/touchdown.c) is the
 * accelerometer reading more than the collective's thrust explains, by a margin; the
 * smallest collective in flight is hover minus the full climb delta (the failsafe's descent
 * is above it), so a z count that fails this fails it at every collective the craft flies.
 * The reading is the calibrated one: the count in body axes less the offset the level
 * calibration found at the last unlock (src/accel.c; its limits are checked there). */
static uint8_t ground_adc(uint16_t z, const fc_t *fc)
{
    int64_t c = FW_HOVER_RPM - FW_CLIMB_DELTA_RPM;
    int32_t predicted = (int32_t)((c * c * FW_THRUST_COUNTS_X16_Q32) >> 32);
    int32_t body = ((int32_t)(z > 1023 ? 1023 : z) * 16 + 8 - FW_ACC_ZERO_COUNT_X16) * FW_ACC_SIGN_Z;
    int32_t measured = -(body - fc->acc_offset_x16[2]);
    return measured > predicted + FW_TOUCHDOWN_MARGIN_X16;
}

/* Could a tick have seen this crash on these counts? The crash check (src/crash.c) judges
 * the calibrated reading (the count in body axes less the level calibration's offset) and,
 * for an impact, the reading about the part's own zero; a crash's last read is one of this
 * step's ticks, which all read this step's ADC. Impact: an axis past the impact threshold
 * either way; tipped: x/y past the tip angle, or z upside down past it. Necessary, not sufficient: the reads in a row
 * and the phases it is judged in are the detector's own to count. */
static uint8_t crash_adc(uint8_t cause, const fc_t *fc)
{
    static const int8_t sign[3] = {1, FW_ACC_SIGN_Y, FW_ACC_SIGN_Z};
    int64_t cal[3];
    uint8_t impact = 0;
    for (int a = 0; a < 3; a++) {
        int64_t body = ((int64_t)(adc[a] > 1023 ? 1023 : adc[a]) * 16 + 8 - FW_ACC_ZERO_COUNT_X16) * sign[a];
        cal[a] = body - fc->acc_offset_x16[a];
        if (body > FW_CRASH_IMPACT_X16 || body < -FW_CRASH_IMPACT_X16 || cal[a] > FW_CRASH_IMPACT_X16 ||
            cal[a] < -FW_CRASH_IMPACT_X16)
            impact = 1;
    }
    if (cause == CRASH_IMPACT) return impact;
    if (cause == CRASH_TIPPED)
        return cal[0] * cal[0] + cal[1] * cal[1] > (int64_t)FW_CRASH_TIP_SQ || cal[2] > FW_CRASH_TIP_Z_X16;
    return 0;
}
#endif

static int pulse_ok_us(uint16_t us) { return us == 0 || (us >= PULSE_MIN / 2 && us <= PULSE_MAX / 2); }

static void check_frame(const mavlink_message_t *m, const fc_t *fc)
{
    if (m->sysid != FC_SYSID || m->compid != FC_COMPID) broken("telemetry from a foreign sysid/compid", fc);
    switch (m->msgid) {
    case MAVLINK_MSG_ID_HEARTBEAT: {
        mavlink_heartbeat_t hb;
        mavlink_msg_heartbeat_decode(m, &hb);
        /* the mode (HEXSIL_MODE): ArduCopter's numbers; ALT_HOLD only with the climb-rate law; LAND,
         * the failsafe's descent, only with the motors on */
        if (hb.custom_mode != HEXSIL_MODE_STABILIZE && hb.custom_mode != HEXSIL_MODE_ALT_HOLD &&
            hb.custom_mode != HEXSIL_MODE_LAND)
            broken("HEARTBEAT mode out of range", fc);
        if (hb.custom_mode == HEXSIL_MODE_ALT_HOLD && h.vert_mode != 0) broken("HEARTBEAT ALT_HOLD in vert_mode paper", fc);
        if (hb.custom_mode == HEXSIL_MODE_LAND && !(hb.base_mode & MAV_MODE_FLAG_SAFETY_ARMED))
            broken("HEARTBEAT LAND with the motors locked", fc);
        break;
    }
    case MAVLINK_MSG_ID_STATUSTEXT: {
        mavlink_statustext_t s;
        mavlink_msg_statustext_decode(m, &s);
        if (s.severity > MAV_SEVERITY_DEBUG || s.text[0] < ' ') broken("STATUSTEXT without a severity or a text", fc);
        break;
    }
    case MAVLINK_MSG_ID_PARAM_VALUE: {
        mavlink_param_value_t p;
        mavlink_msg_param_value_decode(m, &p);
        if (p.param_count != FW_PARAM_COUNT || p.param_index >= FW_PARAM_COUNT || p.param_type != MAV_PARAM_TYPE_REAL32)
            broken("PARAM_VALUE index, count or type", fc);
        if (!(p.param_value == p.param_value)) broken("PARAM_VALUE NaN", fc); /* a refused set keeps the value */
        break;
    }
    case MAVLINK_MSG_ID_VFR_HUD: {
        mavlink_vfr_hud_t v;
        mavlink_msg_vfr_hud_decode(m, &v);
        if (v.heading < 0 || v.heading > 360 || v.throttle > 100) broken("VFR_HUD heading or throttle out of range", fc);
        break;
    }
    case MAVLINK_MSG_ID_HEXSIL_STATE: {
        mavlink_hexsil_state_t s;
        mavlink_msg_hexsil_state_decode(m, &s);
        if (s.phase > PHASE_FLYING) broken("HEXSIL_STATE phase out of range", fc);
        if (s.failsafe > FS_LOCKED) broken("HEXSIL_STATE failsafe out of range", fc);
        if (s.landed > 1) broken("HEXSIL_STATE landed is not 0 or 1", fc);
        if (s.crash > CRASH_TIPPED) broken("HEXSIL_STATE crash out of range", fc);
        if (s.frame_mode != h.frame_mode) broken("HEXSIL_STATE frame mode is not the configured one", fc);
        if (s.vert_mode != h.vert_mode) broken("HEXSIL_STATE vert mode is not the configured one", fc);
        break;
    }
    case MAVLINK_MSG_ID_SERVO_OUTPUT_RAW: {
        mavlink_servo_output_raw_t s;
        mavlink_msg_servo_output_raw_decode(m, &s);
        const uint16_t us[6] = {s.servo1_raw, s.servo2_raw, s.servo3_raw, s.servo4_raw, s.servo5_raw, s.servo6_raw};
        for (int i = 0; i < 6; i++)
            if (!pulse_ok_us(us[i])) broken("SERVO_OUTPUT_RAW pulse out of range", fc);
        break;
    }
    case MAVLINK_MSG_ID_HEXSIL_ROTORS: {
        mavlink_hexsil_rotors_t r;
        mavlink_msg_hexsil_rotors_decode(m, &r);
        for (int i = 0; i < 6; i++)
            if (!pulse_ok_us(r.pulse_us[i])) broken("HEXSIL_ROTORS pulse out of range", fc);
        break;
    }
    default:
        break;
    }
}

static void scan_tx(const uint8_t *d, uint16_t n, const fc_t *fc)
{
    for (uint16_t i = 0; i < n; i++) {
        uint8_t was_idle = h.tx_st.parse_state <= MAVLINK_PARSE_STATE_IDLE;
        if (was_idle && d[i] != MAVLINK_STX && d[i] != MAVLINK_STX_MAVLINK1)
            broken("telemetry: a stray byte between frames", fc);
        uint8_t r = frame_char(&h.tx_msg, &h.tx_st, d[i]);
        if (r == MAVLINK_FRAMING_OK) {
            h.tx_frames++;
            check_frame(&h.tx_msg, fc);
        } else if (r != MAVLINK_FRAMING_INCOMPLETE) {
            broken("telemetry: a frame with a bad CRC", fc);
        } else if (h.tx_st.parse_state <= MAVLINK_PARSE_STATE_IDLE) {
            broken("telemetry: a frame the parser rejected", fc);
        }
    }
}

static void one_step(const uint8_t *rx, uint16_t n_rx, uint64_t *wake)
{
    static uint8_t tx[4096];
    uint16_t pwm[HAL_MOTORS], n_tx = 0;
    step_req_t req = {0, 0, 0};
    const fc_t *fc = app_state();

    scan_rx(rx, n_rx, &req);
    if (req.lone9) h.nine_unlock = h.nine_lock = 1;
    /* bytes cross the UART one frame each and are read at the tick after (hal/host/
     * uart_timing.h): an unlock frame acts within that, plus a tick, plus a guard per byte */
    if (n_rx) {
        if (h.line_free_us < sim_us) h.line_free_us = sim_us;
        h.line_free_us += (uint64_t)n_rx * (h.byte_us + 125U);
    }
    if (req.arm) h.arm_until_us = h.line_free_us + 2U * FW_CONTROL_DT_US;
    if (req.force) h.force_until_us = h.line_free_us + 2U * FW_CONTROL_DT_US;
    uint8_t arm_pending = h.arm_until_us && h.prev_us <= h.arm_until_us;
    uint8_t force_pending = h.force_until_us && h.prev_us <= h.force_until_us;
    h.step_no++;
    *wake = step_adc(sim_us, adc, rx, n_rx, pwm, tx, sizeof tx, &n_tx);

    uint8_t phase = fc->phase;
    /* I6 */
    if (phase > PHASE_FLYING) broken("phase out of range", fc);
    if (fc->failsafe > FS_LOCKED) broken("failsafe state out of range", fc);
    if (fc->crash > CRASH_TIPPED) broken("crash cause out of range", fc);
    /* I1 */
    for (int i = 0; i < HAL_MOTORS; i++)
        if (pwm[i] != 0 && (pwm[i] < PULSE_MIN || pwm[i] > PULSE_MAX)) broken("output pulse out of range", fc);
    /* I2: every lock happens before a step's ticks or inside one, never after its last. Its
     * 940 us go out from the next PWM frame (the timers' double buffering: a step reports the
     * frame it is in, loaded with what earlier steps' ticks wrote) */
    uint8_t ticked = fc->ticks != h.prev_ticks;
    uint64_t frame = sim_us / FW_CONTROL_DT_US;
    if (h.locked_settled && phase == PHASE_LOCKED && frame != h.prev_frame)
        for (int i = 0; i < HAL_MOTORS; i++)
            if (pwm[i] != PULSE_LOCKED) broken("locked, but a pulse is not 940 us", fc);
    h.locked_settled = phase == PHASE_LOCKED && (ticked || h.locked_settled);
    h.prev_frame = frame;
    h.prev_us = sim_us;
    /* I3 */
    if (h.prev_phase == PHASE_LOCKED && phase != PHASE_LOCKED) {
        if (!arm_pending && !h.nine_unlock) broken("unlocked without an unlock request", fc);
        if (!arm_pending) h.nine_unlock = 0;
        h.nine_lock = 0;
    }
#if HEXSIL_FUZZ_ARMING_RULES
    /* I4 (issue "Safe commands"): nothing leaves TAKEOFF or FLYING but a lock, and TAKEOFF
     * for FLYING; so any other way out of them is a lock, and must have had a reason */
    if ((h.prev_phase == PHASE_FLYING || h.prev_phase == PHASE_TAKEOFF) && phase != PHASE_FLYING &&
        !(h.prev_phase == PHASE_TAKEOFF && phase == PHASE_TAKEOFF)) {
        /* touchdown: reported by the last tick before this step (a command's lock comes
         * before the step's ticks), or detected in one of this step's ticks, all of which
         * read this step's ADC (the failsafe's lock) */
        uint8_t touchdown = h.prev_landed ||
                            (fc->failsafe == FS_LOCKED && h.prev_failsafe != FS_LOCKED && ticked && ground_adc(adc[2], fc));
        /* a crash: detected in one of this step's ticks, on this step's counts */
        uint8_t crash = fc->crash_count != h.prev_crash_count && ticked && crash_adc(fc->crash, fc);
        if (!force_pending && !h.nine_lock && !touchdown && !crash)
            broken("locked in flight without the force code, a keypad '9', touchdown or a crash", fc);
    }
    /* I7: touchdown detected in flight on an accelerometer that says "in the air" */
    if (h.prev_phase == PHASE_FLYING && phase == PHASE_FLYING && !h.prev_landed && fc->landed && !ground_adc(adc[2], fc))
        broken("touchdown detected on a z count no collective in flight explains", fc);
#endif
    /* I5 */
    scan_tx(tx, n_tx, fc);

    if (trace && (phase != h.prev_phase || fc->failsafe != h.prev_failsafe))
        fprintf(stderr, "hexsil fuzz: step %llu t=%lu us: phase %s -> %s, failsafe %u -> %u, landed %u, crash %u%s%s%s\n",
                (unsigned long long)h.step_no, (unsigned long)fc->now_us, phase_name[h.prev_phase], phase_name[phase],
                h.prev_failsafe, fc->failsafe, fc->landed, fc->crash, req.arm ? " [arm frame]" : "",
                req.force ? " [force code]" : "", h.nine_unlock || h.nine_lock ? " [keypad 9 pending]" : "");

    h.prev_phase = phase;
    h.prev_ticks = fc->ticks;
    h.prev_landed = fc->landed;
    h.prev_failsafe = fc->failsafe;
    h.prev_crash_count = fc->crash_count;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    cursor_t c = {data, size};
    if (trace < 0) trace = getenv("HEXSIL_FUZZ_TRACE") != NULL;
    uint8_t cfg = take(&c);
    memset(&h, 0, sizeof h);
    bindable_add(255.0f); /* SYSID_MYGCS's default (fw_start gets no parameter block) */
    prescan_bindable(data, size);
    h.frame_mode = (cfg >> 4) & 1;
    h.vert_mode = (cfg >> 5) & 1;
    start(bauds[(cfg & 0x0F) % 9], h.frame_mode, h.vert_mode);
    h.byte_us = uart_frame_ns(FW_F_CPU, bauds[(cfg & 0x0F) % 9]) / 1000U + 1U;
    const fc_t *fc = app_state();
    h.prev_phase = fc->phase;
    h.prev_ticks = fc->ticks;
    h.prev_landed = fc->landed;
    h.prev_failsafe = fc->failsafe;
    h.prev_crash_count = fc->crash_count;
    h.locked_settled = fc->phase == PHASE_LOCKED;
    if (fc->phase != PHASE_LOCKED) broken("not locked after start", fc);

    sim_us = 0;
    memset(adc, 0, sizeof adc);
    adc[0] = 512;
    adc[1] = 512;
    adc[2] = 410; /* level, at rest: z reads -1 g */
    uint64_t wake = 0;
    {
        uint64_t now = host_board_time();
        uint32_t w = app_next_wake_us();
        wake = (now & ~0xFFFFFFFFULL) | w;
        if (wake < now) wake += 1ULL << 32;
    }

    unsigned steps = 0;
    while (c.left && sim_us < SIM_CAP_US && steps < STEP_CAP) {
        uint8_t hdr = take(&c);
        uint16_t n = hdr & 0x3F;
        uint8_t follow = 0;
        uint64_t span_us;
        if (hdr & 0x80) {
            uint16_t hi = take(&c); /* two statements: the order of two calls in one expression is unspecified */
            uint16_t v = (uint16_t)(hi << 8 | take(&c));
            span_us = (uint64_t)(v & 0x3FFF) * 1000ULL;
            follow = (v >> 14) & 1;
        } else {
            span_us = (uint64_t)take(&c) * 100ULL;
        }
        if (hdr & 0x40)
            for (int a = 0; a < 3; a++) {
                uint16_t lo = take(&c), hi = take(&c);
                adc[a] = (uint16_t)((hi << 8 | lo) & 0x3FF);
            }
        if (n > c.left) n = (uint16_t)c.left;
        const uint8_t *rx = c.p;
        c.p += n;
        c.left -= n;

        if (!follow) {
            sim_us += span_us;
            one_step(rx, n, &wake);
            steps++;
        } else {
            /* the lockstep cadence: step at each wake-up the firmware asks for */
            uint64_t end = sim_us + span_us;
            uint8_t first = 1;
            do {
                uint64_t t = wake > sim_us ? wake : sim_us + 1;
                if (t > end) t = end;
                sim_us = t;
                one_step(first ? rx : NULL, first ? n : 0, &wake);
                first = 0;
                steps++;
            } while (sim_us < end && steps < STEP_CAP);
        }
    }
    return 0;
}
