/* Per-function cycle profile of the emulated firmware (profile.h). */
#include "profile.h"

#include <stdlib.h>
#include <string.h>

enum {
    FLASH_WORDS = 65536, /* 128 KB: 16-bit word addresses, 2-byte return addresses */
    STACK_MAX = 64,
    OP_RET = 0x9508,
    OP_RETI = 0x9518,
};

typedef struct {
    char *name;
    uint32_t start, end; /* byte addresses */
    uint64_t calls, self, incl;
    uint64_t mark; /* the instruction count it was last charged at (recursion counts once) */
    uint8_t shared; /* avr-libgcc's -mcall-prologues helpers: jumped into and out of, inside the caller */
} func_t;

struct profile {
    func_t *f;
    int n, cap;
    int16_t *owner;     /* per flash word: index into f, -1: none */
    uint8_t *entry;     /* per flash word: 1 at a function's first instruction */
    const uint8_t *flash; /* the core's program memory (not copied), to see the opcodes */
    uint32_t flash_bytes;
    uint32_t vectors_end;
    int open;
    int stack[STACK_MAX];
    uint16_t stack_sp[STACK_MAX];
    int depth;
    uint64_t steps;
    uint64_t total;     /* cycles seen with the gate open */
    uint64_t unowned;   /* ...at addresses no function symbol covers */
};

static void add_function(void *ctx, const char *name, uint32_t addr, uint32_t size)
{
    profile_t *p = ctx;
    if (addr / 2 >= FLASH_WORDS)
        return;
    for (int i = 0; i < p->n; i++) /* aliases (weak and strong names): keep the first */
        if (p->f[i].start == addr)
            return;
    if (p->n == p->cap) {
        int cap = p->cap ? p->cap * 2 : 256;
        func_t *g = realloc(p->f, (size_t)cap * sizeof *g);
        if (!g)
            return;
        p->f = g;
        p->cap = cap;
    }
    func_t *f = &p->f[p->n++];
    memset(f, 0, sizeof *f);
    f->name = strdup(name);
    f->start = addr;
    f->end = addr + size;
    /* a function built with -mcall-prologues JMPs to these and they jump back (IJMP) or return
     * for it: the frame stays the function's, as if their instructions were its own */
    f->shared = strcmp(name, "__prologue_saves__") == 0 || strcmp(name, "__epilogue_restores__") == 0;
}

static int by_start(const void *a, const void *b)
{
    const func_t *x = a, *y = b;
    return x->start < y->start ? -1 : x->start > y->start;
}

profile_t *profile_open(const char *elf_path, uint32_t vectors_end, char *err, size_t errlen)
{
    profile_t *p = calloc(1, sizeof *p);
    if (!p) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    p->vectors_end = vectors_end;
    p->owner = malloc(FLASH_WORDS * sizeof *p->owner);
    p->entry = calloc(FLASH_WORDS, 1);
    if (!p->owner || !p->entry) {
        snprintf(err, errlen, "out of memory");
        profile_free(p);
        return NULL;
    }
    if (emu_elf_functions(elf_path, add_function, p, err, errlen) != 0) {
        profile_free(p);
        return NULL;
    }
    qsort(p->f, (size_t)p->n, sizeof *p->f, by_start);
    for (uint32_t w = 0; w < FLASH_WORDS; w++)
        p->owner[w] = -1;
    for (int i = 0; i < p->n; i++) {
        func_t *f = &p->f[i];
        /* no size (hand-written libgcc code): it runs to the next function */
        uint32_t end = f->end > f->start ? f->end : (i + 1 < p->n ? p->f[i + 1].start : f->start + 2);
        p->entry[f->start / 2] = 1;
        for (uint32_t w = f->start / 2; w < end / 2 && w < FLASH_WORDS; w++)
            p->owner[w] = (int16_t)i;
    }
    return p;
}

void profile_free(profile_t *p)
{
    if (!p)
        return;
    for (int i = 0; i < p->n; i++)
        free(p->f[i].name);
    free(p->f);
    free(p->owner);
    free(p->entry);
    free(p);
}

/* The flash image, for the opcodes (the board hands it over once the core has loaded it). */
void profile_set_flash(profile_t *p, const uint8_t *flash, uint32_t bytes)
{
    p->flash = flash;
    p->flash_bytes = bytes;
}

static uint16_t opcode(const profile_t *p, uint32_t w)
{
    return 2 * w + 1 < p->flash_bytes ? (uint16_t)(p->flash[2 * w] | p->flash[2 * w + 1] << 8) : 0;
}

void profile_gate(profile_t *p, int open)
{
    p->open = open;
    p->depth = 0;
}

/* The byte address a call instruction at word w goes to; 1 for ICALL/EICALL (a call, target
 * in Z); 0 if it is no call. RCALL .+0 (avr-gcc's way to reserve two stack bytes) is no call. */
static uint32_t call_target(const profile_t *p, uint32_t w, uint32_t pc)
{
    uint16_t op = opcode(p, w);
    if ((op & 0xF000) == 0xD000) { /* RCALL k: 12-bit signed words */
        int32_t k = op & 0x0FFF;
        if (k & 0x0800)
            k -= 0x1000;
        return k ? (uint32_t)((int32_t)pc + 2 + 2 * k) & (2 * FLASH_WORDS - 1) : 0;
    }
    if ((op & 0xFE0E) == 0x940E) /* CALL k: 22 bits, the low 16 in the next word */
        return ((((uint32_t)(op & 0x01F0) >> 3) | (op & 1)) << 16 | opcode(p, (w + 1) & (FLASH_WORDS - 1))) * 2u;
    if (op == 0x9509 || op == 0x9519) /* ICALL, EICALL */
        return 1;
    return 0;
}

/* The function whose first instruction is at a byte address, or -1. */
static int owner_entry(const profile_t *p, uint32_t addr)
{
    uint32_t nw = (addr / 2) & (FLASH_WORDS - 1);
    return p->entry[nw] ? p->owner[nw] : -1;
}

static void push(profile_t *p, int fn, uint16_t sp)
{
    if (p->depth < STACK_MAX) {
        p->stack[p->depth] = fn;
        p->stack_sp[p->depth] = sp;
        p->depth++;
    }
}

/* Frames live while SP is at or below the SP they were entered with (after the return address
 * was pushed): a RET or RETI lifts SP above it, and so does anything that unwinds. */
void profile_step(void *ctx, uint32_t pc, uint32_t next_pc, uint16_t sp, uint32_t cycles)
{
    profile_t *p = ctx;
    if (!p->open)
        return;
    p->steps++;
    p->total += cycles;
    uint32_t w = (pc / 2) & (FLASH_WORDS - 1);
    if (p->owner[w] >= 0)
        p->f[p->owner[w]].self += cycles;
    else
        p->unowned += cycles;
    for (int d = 0; d < p->depth; d++) {
        if (p->stack[d] < 0)
            continue; /* an interrupt's frame before its vector's JMP */
        func_t *f = &p->f[p->stack[d]];
        if (f->mark != p->steps) { /* a recursive function counts once */
            f->mark = p->steps;
            f->incl += cycles;
        }
    }
    uint16_t op = opcode(p, w);
    int interrupt = next_pc < p->vectors_end && pc >= p->vectors_end;
    if ((op == OP_RET || op == OP_RETI) && p->depth > 0)
        p->depth--; /* (an interrupt may push again in the same step, below) */
    /* frames SP has left behind (a longjmp, a missed RET); not while SP is half written:
       "out SPH; out SREG; out SPL" has the new high byte and the old low one in between */
    if (!emu_op_out_to(op, 0x3E) && !emu_op_out_to(op, 0x3F))
        while (p->depth > 0 && p->stack_sp[p->depth - 1] < sp)
            p->depth--;
    uint32_t nw = (next_pc / 2) & (FLASH_WORDS - 1);
    int entry = p->entry[nw] && p->owner[nw] >= 0 && nw != w;
    int fn = entry ? p->owner[nw] : -1;
    uint32_t callee = call_target(p, w, pc);
    if (interrupt) {
        if (callee) { /* the call ran, then the interrupt came in before the callee's first instruction */
            int c = callee > 1 ? owner_entry(p, callee) : -1;
            push(p, c, (uint16_t)(sp + 2));
            if (c >= 0)
                p->f[c].calls++;
        }
        push(p, -1, sp); /* its vector's JMP names the ISR */
    } else if (callee || (entry && p->depth == 0)) {
        push(p, fn, sp); /* (-1: code without a symbol; it still gets a frame for its RET) */
        if (fn >= 0)
            p->f[fn].calls++;
    } else if (entry && !p->f[fn].shared && op != OP_RET && op != OP_RETI) {
        /* a tail call, or the vector's JMP to its ISR; never a return: a RETI comes back to the
         * callee's first instruction when the interrupt came between a CALL and it (counted
         * above), and a RET after a call that ended a function lands on the next one's first */
        p->stack[p->depth - 1] = fn;
        p->f[fn].calls++;
    }
}

static int by_incl(const void *a, const void *b)
{
    const func_t *x = *(func_t *const *)a, *y = *(func_t *const *)b;
    uint64_t ix = x->incl > x->self ? x->incl : x->self, iy = y->incl > y->self ? y->incl : y->self;
    if (ix != iy)
        return ix > iy ? -1 : 1;
    return strcmp(x->name, y->name);
}

void profile_write(const profile_t *p, FILE *out, uint64_t windows, uint64_t budget)
{
    double w = windows ? (double)windows : 1.0;
    func_t **order = malloc((size_t)(p->n ? p->n : 1) * sizeof *order);
    if (!order)
        return;
    int m = 0;
    for (int i = 0; i < p->n; i++)
        if (p->f[i].self || p->f[i].incl)
            order[m++] = &p->f[i];
    qsort(order, (size_t)m, sizeof *order, by_incl);
    fprintf(out, "# hexsil-avr-board profile: %llu control steps, mean %.0f cycles (%.1f%% of the %llu-cycle tick)\n",
            (unsigned long long)windows, (double)p->total / w, 100.0 * (double)p->total / w / (double)budget,
            (unsigned long long)budget);
    fprintf(out, "# per step: inclusive = the function and all it called; self = its own instructions\n");
    fprintf(out, "%-36s %10s %12s %12s %7s\n", "function", "calls", "inclusive", "self", "incl%");
    for (int i = 0; i < m; i++) {
        const func_t *f = order[i];
        uint64_t incl = f->incl > f->self ? f->incl : f->self;
        fprintf(out, "%-36s %10.2f %12.1f %12.1f %6.1f%%\n", f->name, (double)f->calls / w, (double)incl / w,
                (double)f->self / w, 100.0 * (double)incl / w / (double)budget);
    }
    if (p->unowned)
        fprintf(out, "%-36s %10s %12s %12.1f %6.1f%%\n", "(no function symbol)", "", "", (double)p->unowned / w,
                100.0 * (double)p->unowned / w / (double)budget);
    free(order);
}
