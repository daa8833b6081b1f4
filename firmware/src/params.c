#include "params.h"
#include "common/crc16_ccitt.h"
#include "hal/hal.h"
#include "rom.h"
#include <stddef.h>
#include <string.h>

typedef struct {
    char name[PARAM_ID_LEN];
    float def, min, max;
    uint8_t integer;
    uint16_t values; /* bit v: v is one of its values; 0: any in range */
} param_spec_t;

static const param_spec_t spec[FW_PARAM_COUNT] ROM_TABLE = FW_PARAM_TABLE;
_Static_assert(FW_PARAM_COUNT <= 127, "params_find's int8_t");

static float val[FW_PARAM_COUNT];
static uint8_t wr_pos;    /* the block's next byte to compare and write; FW_PARAMS_BYTES: done */
static uint16_t wr_crc;   /* ...the CRC of the bytes before it */

/* its range, integer and values (not its name): what valid() reads */
static void spec_of(uint8_t i, param_spec_t *s)
{
    ROM_COPY(&s->def, &spec[i].def, sizeof *s - offsetof(param_spec_t, def));
}

static uint8_t valid(const param_spec_t *s, float v)
{
    if (!(v >= s->min && v <= s->max)) return 0;                 /* NaN: neither */
    if (s->integer && (float)(int32_t)v != v) return 0;           /* a whole number only (in range: it fits) */
    if (s->values && !((s->values >> (uint8_t)v) & 1u)) return 0; /* one of its values (0..15: generate.py) */
    return 1;
}

/* x >= 0 to the nearest whole number: one float32 add, then truncation (generate.py: _round_f32) */
static int16_t round_s16(float x) { return (int16_t)(x + 0.5f); }
static uint16_t round_u16(float x) { return (uint16_t)(x + 0.5f); }

/* rpm per rad/s^2 of each axis in this frame mode (the geometry over the inertia) */
static void axis_per_acc(uint8_t frame_mode, float per_acc[3])
{
    if (frame_mode) {
        per_acc[0] = FW_PLUS_RPM_PER_ACC_ROLL;
        per_acc[1] = FW_PLUS_RPM_PER_ACC_PITCH;
        per_acc[2] = FW_PLUS_RPM_PER_ACC_YAW;
    } else {
        per_acc[0] = FW_X_RPM_PER_ACC_ROLL;
        per_acc[1] = FW_X_RPM_PER_ACC_PITCH;
        per_acc[2] = FW_X_RPM_PER_ACC_YAW;
    }
}

void params_derive(const float *v, uint8_t frame_mode, tune_t *t)
{
    static const uint8_t bw[3] ROM_TABLE = {PARAM_HX_RAT_RLL_BW, PARAM_HX_RAT_PIT_BW, PARAM_HX_RAT_YAW_BW};
    static const uint8_t ang_p[2] ROM_TABLE = {PARAM_ATC_ANG_RLL_P, PARAM_ATC_ANG_PIT_P};
    static const uint8_t ang_i[2] ROM_TABLE = {PARAM_HX_ANG_RLL_I, PARAM_HX_ANG_PIT_I};
    static const int16_t dmax[3] ROM_TABLE = {FW_DELTA_MAX_ROLL, FW_DELTA_MAX_PITCH, FW_DELTA_MAX_YAW};
    static const int16_t imax[3] ROM_TABLE = {FW_INTEGRAL_MAX_ROLL, FW_INTEGRAL_MAX_PITCH, 0};
    float per_acc[3];
    axis_per_acc(frame_mode, per_acc);
    for (uint8_t a = 0; a < 3; a++) {
        axis_gains_t *g = &t->gains[a];
        /* kd = the rate loop's bandwidth x rpm per rad/s^2; kp = kd x the angle P; ki = kp x I x dt 2^3.
         * Yaw: a rate loop only (its law's angle error is 0): no kp, no ki */
        float kd = v[ROM_U8(&bw[a])] * per_acc[a];
        g->kd = round_s16(kd);
        if (a < 2) {
            float kp = kd * v[ROM_U8(&ang_p[a])];
            g->kp = round_s16(kp);
            g->ki = round_s16(kp * v[ROM_U8(&ang_i[a])] * FW_KI_PER_KP);
        } else {
            g->kp = 0;
            g->ki = 0;
        }
        g->delta_max = (int16_t)ROM_U16((const uint16_t *)&dmax[a]);
        g->integ_max = (int16_t)ROM_U16((const uint16_t *)&imax[a]);
    }
    /* the observer's triple pole lambda: 3 lambda dt, 3 lambda^2 dt, lambda^3 dt^2 */
    float l = v[PARAM_HX_OBS_BW], l2 = l * l;
    t->obs_l1_q16 = round_u16(l * FW_OBS_L1_PER_BW);
    t->obs_l2_q16 = round_u16(l2 * FW_OBS_L2_PER_BW2);
    t->obs_l3_q24 = round_u16(l2 * l * FW_OBS_L3_PER_BW3);
    t->acc_k_q16 = round_u16(v[PARAM_AHRS_RP_P] * FW_ACC_K_PER_P);
    /* whole cm/s, exact in 32 bits: Q24 m/s per unit of stick = round(cm 2^19 / 3125); Q24 m/s =
     * round(cm 2^22 / 25) (the remainders are never a half: 3125 and 25 are odd) */
    t->vz_up_per_stick_q24 = (uint16_t)(((uint32_t)(uint16_t)v[PARAM_PILOT_SPEED_UP] * 524288UL + 1562UL) / 3125UL);
    t->vz_dn_per_stick_q24 = (uint16_t)(((uint32_t)(uint16_t)v[PARAM_PILOT_SPEED_DN] * 524288UL + 1562UL) / 3125UL);
    t->descent_q24 = (int32_t)(((uint32_t)(uint16_t)v[PARAM_LAND_SPEED_HIGH] * 4194304UL + 12UL) / 25UL);
    t->landing_q24 = (int32_t)(((uint32_t)(uint16_t)v[PARAM_LAND_SPEED] * 4194304UL + 12UL) / 25UL);
    t->fs_action = v[PARAM_FS_GCS_ENABLE] != 0.0f; /* 1, 5: land; 0: nothing in flight */
    t->ml_hold = v[PARAM_HX_ML_ACTION] != 0.0f;
}

#if FW_BOARD_HAS_MPU6000
/* The gyro board's gains (stabilize.h, ahrs.h): physical units (angular acceleration per rad/s of
 * rate error) times the axis's rpm per rad/s^2, into the rate loop's fixed point (fw_config.h
 * FW_GF_*: generate.py checks that the largest in range fit) */
static void gyro_derive(const float *v, uint8_t frame_mode, gyro_gains_t *g)
{
    static const uint8_t rat[3][3] ROM_TABLE = {{PARAM_ATC_RAT_RLL_P, PARAM_ATC_RAT_RLL_I, PARAM_ATC_RAT_RLL_D},
                                                {PARAM_ATC_RAT_PIT_P, PARAM_ATC_RAT_PIT_I, PARAM_ATC_RAT_PIT_D},
                                                {PARAM_ATC_RAT_YAW_P, PARAM_ATC_RAT_YAW_I, PARAM_ATC_RAT_YAW_D}};
    static const uint8_t ang[3] ROM_TABLE = {PARAM_ATC_ANG_RLL_P, PARAM_ATC_ANG_PIT_P, PARAM_ATC_ANG_YAW_P};
    float per_acc[3];
    axis_per_acc(frame_mode, per_acc);
    for (uint8_t a = 0; a < 3; a++) {
        g->kp[a] = round_s16(v[ROM_U8(&rat[a][0])] * per_acc[a]);
        g->ki[a] = round_s16(v[ROM_U8(&rat[a][1])] * per_acc[a] * FW_GF_KI_PER_I);
        g->kd[a] = round_s16(v[ROM_U8(&rat[a][2])] * per_acc[a] * FW_GF_KD_PER_D);
        g->ang_q12[a] = round_u16(v[ROM_U8(&ang[a])] * 4096.0f);
    }
    g->acc_kp_q24 = round_u16(v[PARAM_HX_GYR_ACC_P] * FW_GF_ACC_KP_PER_P);
    static const uint8_t tcal[3] ROM_TABLE = {PARAM_INS_TCAL1_GYR1_X, PARAM_INS_TCAL1_GYR1_Y, PARAM_INS_TCAL1_GYR1_Z};
    for (uint8_t a = 0; a < 3; a++) { /* signed: the nearest, half away from 0 */
        float k = v[ROM_U8(&tcal[a])] * FW_GF_TCAL_PER_DPSK;
        g->tc_q20[a] = k < 0.0f ? (int16_t)-round_s16(-k) : round_s16(k);
    }
}
#endif

static void apply(fc_t *fc)
{
    fc->fs_timeout_us = (uint32_t)(val[PARAM_FS_GCS_TIMEOUT] * 1e6f);
    fc->rc_hold_us = (uint32_t)(val[PARAM_RC_OVERRIDE_TIME] * 1e6f);
    fc->tilt_per_unit = (int16_t)(val[PARAM_ANGLE_MAX] * FW_TILT_PER_UNIT_PER_CDEG);
    fc->yaw_per_unit = (int16_t)(val[PARAM_PILOT_Y_RATE] * FW_YAW_PER_UNIT_PER_DPS);
    fc->gcs_bound = (uint8_t)val[PARAM_SYSID_MYGCS]; /* 1..255, whole */
    params_derive(val, fc->frame_mode, &fc->tune);
#if FW_BOARD_HAS_MPU6000
    gyro_derive(val, fc->frame_mode, &fc->gyro_gains);
#endif
}

/* The block's byte k: magic "HP", the table id, the values (float32, little-endian on both
 * boards), then the CRC of the bytes before (crc: that CRC, for the last two). */
static uint8_t block_byte(uint8_t k, uint16_t crc)
{
    if (k == 0) return FW_PARAMS_MAGIC0;
    if (k == 1) return FW_PARAMS_MAGIC1;
    if (k == 2) return (uint8_t)FW_PARAMS_TABLE_ID;
    if (k == 3) return (uint8_t)(FW_PARAMS_TABLE_ID >> 8);
    if (k < FW_PARAMS_BYTES - 2) return ((const uint8_t *)val)[k - 4];
    return k == FW_PARAMS_BYTES - 2 ? (uint8_t)crc : (uint8_t)(crc >> 8);
}
_Static_assert(sizeof(float) == 4, "float32 values");
_Static_assert(FW_PARAMS_BYTES <= 255, "wr_pos counts the block's bytes");

static void write_back(void)
{
    wr_pos = 0;
    wr_crc = CRC16_INIT;
}

void params_init(fc_t *fc)
{
    /* the block read a piece at a time (no copy of it in RAM): the header, the values into val */
    uint8_t head[4], tail[2];
    hal_eeprom_read(FW_PARAMS_ADDR, head, sizeof head);
    hal_eeprom_read(FW_PARAMS_ADDR + 4, (uint8_t *)val, sizeof val);
    hal_eeprom_read(FW_PARAMS_ADDR + FW_PARAMS_BYTES - 2, tail, sizeof tail);
    uint16_t crc = crc16(head, sizeof head);
    for (uint8_t k = 0; k < sizeof val; k++) crc = crc16_update(crc, ((const uint8_t *)val)[k]);
    uint8_t ok = head[0] == FW_PARAMS_MAGIC0 && head[1] == FW_PARAMS_MAGIC1 &&
                 (head[2] | (uint16_t)head[3] << 8) == FW_PARAMS_TABLE_ID && (tail[0] | (uint16_t)tail[1] << 8) == crc;
    for (uint8_t i = 0; i < FW_PARAM_COUNT; i++) {
        param_spec_t s;
        if (ok) {
            spec_of(i, &s);
            if (valid(&s, val[i])) continue;
        }
        ROM_COPY(&val[i], &spec[i].def, sizeof val[i]);
    }
    wr_pos = FW_PARAMS_BYTES; /* nothing to write until a set: a blank EEPROM stays blank */
    apply(fc);
}

int8_t params_find(const char id[PARAM_ID_LEN])
{
    for (uint8_t i = 0; i < FW_PARAM_COUNT; i++) {
        char name[PARAM_ID_LEN];
        params_name(i, name);
        if (strncmp(name, id, PARAM_ID_LEN) == 0) return (int8_t)i;
    }
    return -1;
}

float params_get(uint8_t i) { return val[i]; }

void params_name(uint8_t i, char out[PARAM_ID_LEN]) { ROM_COPY(out, spec[i].name, PARAM_ID_LEN); }

uint8_t params_set(fc_t *fc, uint8_t i, float v)
{
    param_spec_t s;
    spec_of(i, &s);
    if (!valid(&s, v)) return 0;
    val[i] = v;
    apply(fc);
    write_back();
    return 1;
}

uint8_t params_set_all(fc_t *fc, const uint8_t *idx, const float *v, uint8_t n)
{
    for (uint8_t k = 0; k < n; k++) {
        param_spec_t s;
        spec_of(idx[k], &s);
        if (!valid(&s, v[k])) return 0;
    }
    for (uint8_t k = 0; k < n; k++) val[idx[k]] = v[k];
    apply(fc);
    write_back();
    return 1;
}

void params_reset(fc_t *fc)
{
    for (uint8_t i = 0; i < FW_PARAM_COUNT; i++) ROM_COPY(&val[i], &spec[i].def, sizeof val[i]);
    apply(fc);
    write_back();
    params_mark_all(fc);
}

/* the bitmap and its count of set bits kept together: a bit set or cleared once */
void params_mark(fc_t *fc, uint8_t i)
{
    uint8_t *b = &fc->param_pending[i >> 3], m = (uint8_t)(1u << (i & 7));
    if (*b & m) return;
    *b |= m;
    fc->param_pending_n++;
}

void params_mark_all(fc_t *fc)
{
    for (uint8_t i = 0; i < FW_PARAM_COUNT; i++) params_mark(fc, i);
}
_Static_assert(FW_PARAM_COUNT <= 255, "param_pending_n counts the set bits");

/* none pending (every tick but a list's): one compare. Else the first in index order: whole
 * zero bytes skipped, then the byte's lowest set bit (bits past FW_PARAM_COUNT are never set). */
uint8_t params_first_pending(const fc_t *fc)
{
    if (fc->param_pending_n == 0) return FW_PARAM_COUNT;
    uint8_t k = 0;
    while (fc->param_pending[k] == 0) k++; /* a bit is set: the count says so */
    uint8_t b = fc->param_pending[k], i = (uint8_t)(k << 3);
    while (!(b & 1u)) {
        b >>= 1;
        i++;
    }
    return i;
}

void params_sent(fc_t *fc, uint8_t i)
{
    uint8_t *b = &fc->param_pending[i >> 3], m = (uint8_t)(1u << (i & 7));
    if (!(*b & m)) return;
    *b &= (uint8_t)~m;
    fc->param_pending_n--;
}

void params_tick(void)
{
    if (wr_pos >= FW_PARAMS_BYTES || !hal_eeprom_ready()) return;
    uint8_t b, want = block_byte(wr_pos, wr_crc);
    hal_eeprom_read((uint16_t)(FW_PARAMS_ADDR + wr_pos), &b, 1);
    if (b != want) (void)hal_eeprom_write_byte((uint16_t)(FW_PARAMS_ADDR + wr_pos), want);
    if (wr_pos < FW_PARAMS_BYTES - 2) wr_crc = crc16_update(wr_crc, want);
    wr_pos++;
}

uint8_t params_writing(void) { return wr_pos < FW_PARAMS_BYTES; }
