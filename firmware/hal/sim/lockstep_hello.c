#include "hal/sim/lockstep_hello.h"
#include "generated/fw_config.h"
#include "generated/fw_boards.h"
#include "protocol/lockstep.h"
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* A mode's token, key=name: the name's code (its place in names, as protocol/setting_mode.py
 * numbers them) into *mode; another key or an unknown name leaves *mode alone */
static void mode_token(const char *tok, const char *key, const char *const names[2], uint8_t *mode)
{
    size_t k = strlen(key);
    if (strncmp(tok, key, k) != 0 || tok[k] != '=') return;
    for (uint8_t code = 0; code < 2; code++)
        if (strcmp(tok + k + 1, names[code]) == 0) *mode = code;
}

/* digits hex digits from h into out (big-endian groups of `group` digits); -1 on a non-digit */
static int hex_groups(const char *h, size_t digits, unsigned group, uint32_t *out)
{
    for (size_t i = 0; i < digits / group; i++) {
        uint32_t v = 0;
        for (unsigned k = 0; k < group; k++) {
            char c = h[i * group + k];
            if (!isxdigit((unsigned char)c)) return -1;
            v = v * 16U + (uint32_t)(isdigit((unsigned char)c) ? c - '0' : tolower((unsigned char)c) - 'a' + 10);
        }
        out[i] = v;
    }
    return 0;
}

const char *lockstep_hello_parse(lockstep_hello_t *h, const uint8_t *p, uint16_t n)
{
    static const char *const frames[2] = {"x", "plus"}, *const verts[2] = {"rate", "paper"};
    static const fw_board_entry_t boards[FW_BOARD_COUNT] = FW_BOARD_TABLE; /* sil/airframe/boards */
    char text[LOCKSTEP_MAX_BYTES + 1];
    uint32_t v[LOCKSTEP_PARAMS_MAX];
    if (n >= sizeof text) return "HELLO: longer than a frame's payload";
    memcpy(text, p, n);
    text[n] = 0;
    memset(h, 0, sizeof *h);
    h->baud = FW_DEFAULT_BAUD;
    h->frame_mode = FW_DEFAULT_FRAME_MODE;
    h->vert_mode = FW_DEFAULT_VERT_MODE;
    char *save = NULL;
    for (char *tok = strtok_r(text, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
        if (strncmp(tok, "baud=", 5) == 0) {
            long b = strtol(tok + 5, NULL, 10);
            if (b < 1200 || b > 1000000) return "HELLO: baud out of range 1200..1000000";
            h->baud = (uint32_t)b;
        } else if (strncmp(tok, "board=", 6) == 0) {
            char *end;
            long id = strtol(tok + 6, &end, 10);
            if (end == tok + 6 || *end || id < 0 || id > 3) return "HELLO: board= wants a board id 0..3";
            int known = 0;
            for (int i = 0; i < FW_BOARD_COUNT; i++) known |= boards[i].id == id;
            if (!known) return "HELLO: board= names no board (sil/airframe/boards)";
            h->board_id = (uint8_t)id;
        } else if (strncmp(tok, "params=", 7) == 0) {
            size_t digits = strlen(tok + 7);
            if (digits % 2 || digits / 2 > LOCKSTEP_PARAMS_MAX) return "HELLO: params= wants up to 256 bytes in hex";
            if (hex_groups(tok + 7, digits, 2, v) != 0) return "HELLO: params= wants hex digits";
            for (size_t i = 0; i < digits / 2; i++) h->params[i] = (uint8_t)v[i];
            h->params_n = (uint16_t)(digits / 2);
        } else if (strncmp(tok, "prom=", 5) == 0) {
            if (strlen(tok + 5) != 4 * LOCKSTEP_PROM_WORDS || hex_groups(tok + 5, 4 * LOCKSTEP_PROM_WORDS, 4, v) != 0)
                return "HELLO: prom= wants the MS5611's 8 PROM words, 32 hex digits";
            for (int i = 0; i < LOCKSTEP_PROM_WORDS; i++) h->prom[i] = (uint16_t)v[i];
            h->prom_given = 1;
        } else {
            mode_token(tok, "frame", frames, &h->frame_mode);
            mode_token(tok, "vert", verts, &h->vert_mode);
        }
    }
    return NULL;
}
