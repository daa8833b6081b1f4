#include "params.h"
#include "hal/hal.h"
#include "rom.h"
#include <string.h>

typedef struct {
    char name[PARAM_ID_LEN];
    float def, min, max;
    uint8_t integer;
} param_spec_t;

static const param_spec_t spec[FW_PARAM_COUNT] ROM_TABLE = FW_PARAM_TABLE;
_Static_assert(FW_PARAM_COUNT <= 16, "fc->param_pending is 16 bits");

static float val[FW_PARAM_COUNT];
static uint8_t image[FW_PARAMS_BYTES]; /* the block as it must stand in the EEPROM */
static uint8_t wr_pos;                 /* its next byte to compare and write; FW_PARAMS_BYTES: done */

static void spec_of(uint8_t i, param_spec_t *s) { ROM_COPY(s, &spec[i], sizeof *s); }

static uint8_t in_range(const param_spec_t *s, float v)
{
    return v >= s->min && v <= s->max; /* NaN: neither */
}

static void apply(fc_t *fc)
{
    fc->fs_timeout_us = (uint32_t)(val[PARAM_FS_GCS_TIMEOUT] * 1e6f);
    fc->rc_hold_us = (uint32_t)(val[PARAM_RC_OVERRIDE_TIME] * 1e6f);
    fc->tilt_per_unit = (int16_t)(val[PARAM_ANGLE_MAX] * FW_TILT_PER_UNIT_PER_CDEG);
    fc->yaw_per_unit = (int16_t)(val[PARAM_PILOT_Y_RATE] * FW_YAW_PER_UNIT_PER_DPS);
    fc->gcs_bound = (uint8_t)val[PARAM_SYSID_MYGCS]; /* 1..255, whole */
}

static uint16_t crc16(const uint8_t *p, uint8_t n) /* CRC-16/CCITT-FALSE, as hal/board_config.h */
{
    uint16_t crc = 0xFFFF;
    while (n--) {
        crc ^= (uint16_t)(*p++) << 8;
        for (uint8_t b = 0; b < 8; b++) crc = (uint16_t)((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
    }
    return crc;
}

static void build_image(void)
{
    image[0] = FW_PARAMS_MAGIC0;
    image[1] = FW_PARAMS_MAGIC1;
    image[2] = (uint8_t)FW_PARAMS_TABLE_ID;
    image[3] = (uint8_t)(FW_PARAMS_TABLE_ID >> 8);
    memcpy(image + 4, val, sizeof val); /* float32, little-endian on both boards */
    uint16_t crc = crc16(image, FW_PARAMS_BYTES - 2);
    image[FW_PARAMS_BYTES - 2] = (uint8_t)crc;
    image[FW_PARAMS_BYTES - 1] = (uint8_t)(crc >> 8);
}
_Static_assert(sizeof(float) == 4, "float32 values");

void params_init(fc_t *fc)
{
    hal_eeprom_read(FW_PARAMS_ADDR, image, sizeof image);
    uint16_t crc = crc16(image, FW_PARAMS_BYTES - 2);
    uint8_t ok = image[0] == FW_PARAMS_MAGIC0 && image[1] == FW_PARAMS_MAGIC1 &&
                 (image[2] | (uint16_t)image[3] << 8) == FW_PARAMS_TABLE_ID &&
                 (image[FW_PARAMS_BYTES - 2] | (uint16_t)image[FW_PARAMS_BYTES - 1] << 8) == crc;
    if (ok) memcpy(val, image + 4, sizeof val);
    for (uint8_t i = 0; i < FW_PARAM_COUNT; i++) {
        param_spec_t s;
        spec_of(i, &s);
        if (!ok || !in_range(&s, val[i])) val[i] = s.def;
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
    if (!in_range(&s, v)) return 0;
    if (s.integer && (float)(int32_t)v != v) return 0; /* a whole number only (in range: it fits) */
    val[i] = v;
    apply(fc);
    build_image();
    wr_pos = 0;
    return 1;
}

void params_tick(void)
{
    if (wr_pos >= FW_PARAMS_BYTES || !hal_eeprom_ready()) return;
    uint8_t b;
    hal_eeprom_read((uint16_t)(FW_PARAMS_ADDR + wr_pos), &b, 1);
    if (b != image[wr_pos]) (void)hal_eeprom_write_byte((uint16_t)(FW_PARAMS_ADDR + wr_pos), image[wr_pos]);
    wr_pos++;
}

uint8_t params_writing(void) { return wr_pos < FW_PARAMS_BYTES; }
