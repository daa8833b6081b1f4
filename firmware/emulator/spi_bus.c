/* The SPI parts on the emulated bus (emulator/spi_bus.h). */
#include "spi_bus.h"

#include <avr_ioport.h>
#include <avr_spi.h>
#include <sim_avr.h>
#include <sim_io.h>

#include "at90can128.h"

static struct {
    avr_t *avr;
    avr_irq_t *spi_in;
    spi_bus_pin_t cs[SPI_PARTS_COUNT];
    int selected; /* the part whose chip select is low (-1 none) */
    spi_bus_pin_t strap[2];
    uint8_t strap_level[2]; /* what each strap pin reads: 0 tied to ground, 1 open (the pull-up) */
    spi_bus_clock_fn clock;
    void *clock_ctx;
    spi_bus_monitor_fn monitor;
    void *monitor_ctx;
} bus = {.selected = -1};

static uint64_t now_ns(uint64_t cycle)
{
    if (bus.clock)
        return bus.clock(bus.clock_ctx, cycle);
    uint64_t f = bus.avr->frequency ? bus.avr->frequency : 16000000u;
    return (uint64_t)((unsigned __int128)cycle * 1000000000u / f);
}

void spi_bus_set_clock(spi_bus_clock_fn fn, void *ctx)
{
    bus.clock = fn;
    bus.clock_ctx = ctx;
}

void spi_bus_set_monitor(spi_bus_monitor_fn fn, void *ctx)
{
    bus.monitor = fn;
    bus.monitor_ctx = ctx;
}

/* A chip select's level from the port's registers: driven if DDR is set, else high (the board's
 * pull-up on the line; the pin is an input or the AVR is in reset). */
static int cs_low(const spi_bus_pin_t *p)
{
    if (!p->port)
        return 0;
    avr_ioport_state_t st = {0};
    if (avr_ioctl(bus.avr, AVR_IOCTL_IOPORT_GETSTATE(p->port), &st))
        return 0;
    return ((st.ddr >> p->bit) & 1u) && !((st.port >> p->bit) & 1u);
}

/* Bring the selected part up to the pins now. Two selected at once: the board's chip selects
 * are one at a time; the first (the MPU-6000) wins, as the models have one bus. */
static void update_select(uint64_t cycle)
{
    int sel = -1;
    for (int i = 0; i < SPI_PARTS_COUNT && sel < 0; i++)
        if (cs_low(&bus.cs[i]))
            sel = i;
    if (sel != bus.selected) {
        bus.selected = sel;
        spi_parts_select(sel, now_ns(cycle));
    }
}

static void on_pins(avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)value;
    (void)param;
    update_select(bus.avr->cycle);
}

static uint32_t sck_hz(void)
{
    static const uint16_t div[4] = {4, 16, 64, 128};
    uint8_t spcr = bus.avr->data[0x4C], spsr = bus.avr->data[0x4D]; /* SPCR, SPSR (iocan128.h) */
    uint32_t d = div[spcr & 3];
    if (spsr & 1u) /* SPI2X */
        d /= 2;
    return bus.avr->frequency / d;
}

/* simavr raises SPI_IRQ_OUTPUT with the byte sent at the transfer's timed end (at90can128.c):
 * the models take it at that time and answer on SPI_IRQ_INPUT at once, the byte they shifted
 * out during the transfer; SPIF is already up (it rose at this cycle). */
static void on_mosi(avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)param;
    uint64_t start, end;
    at90can128_spi_last_transfer(bus.avr, &start, &end);
    update_select(end);
    uint32_t sck = sck_hz();
    uint8_t miso = spi_parts_exchange((uint8_t)value, now_ns(end), sck);
    if (bus.monitor)
        bus.monitor(bus.monitor_ctx, bus.selected, (uint8_t)value, miso, start, end, sck);
    avr_raise_irq(bus.spi_in, miso);
}

int spi_bus_attach(emu_t *e, const spi_bus_pin_t cs[SPI_PARTS_COUNT], const spi_bus_pin_t strap[2],
                   uint8_t board_id)
{
    avr_t *avr = emu_avr(e);
    bus.avr = avr;
    bus.selected = -1;
    /* the core declares its SPI without a name (AVR_SPI_DECLARE): ioctl name 0 */
    avr_irq_t *out = avr_io_getirq(avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_OUTPUT);
    bus.spi_in = avr_io_getirq(avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_INPUT);
    if (!out || !bus.spi_in)
        return -1;
    avr_irq_register_notify(out, on_mosi, NULL);
    for (int i = 0; i < SPI_PARTS_COUNT; i++) {
        bus.cs[i] = cs[i];
        if (!cs[i].port)
            continue;
        avr_irq_t *all = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(cs[i].port), IOPORT_IRQ_PIN_ALL);
        if (!all)
            return -1;
        avr_irq_register_notify(all, on_pins, NULL); /* after every PORT and DDR write of the port */
    }
    /* The strap: a pin tied to ground reads 0, an open one 1 (the AVR's pull-up). simavr's
       "external" state of an input pin, kept whatever PORT/DDR the firmware writes. */
    for (int k = 0; k < 2; k++) {
        if (!strap[k].port)
            continue;
        avr_ioport_external_t ext = {0};
        ext.name = (unsigned)strap[k].port;
        int same = -1;
        for (int j = 0; j < k; j++)
            if (strap[j].port == strap[k].port)
                same = j;
        uint8_t mask = (uint8_t)(1u << strap[k].bit), val = (board_id >> k & 1u) ? 0 : mask;
        if (same >= 0) {
            mask |= (uint8_t)(1u << strap[same].bit);
            val |= (board_id >> same & 1u) ? 0 : (uint8_t)(1u << strap[same].bit);
        }
        ext.mask = mask;
        ext.value = val;
        if (avr_ioctl(avr, AVR_IOCTL_IOPORT_SET_EXTERNAL(strap[k].port), &ext))
            return -1;
        bus.strap[k] = strap[k];
        bus.strap_level[k] = (board_id >> k & 1u) ? 0 : 1;
    }
    spi_bus_after_reset();
    return 0;
}

void spi_bus_after_reset(void)
{
    /* The PIN bits now, before any PORT/DDR write. A reset clears the PIN register, but a pin's IRQ
       keeps its last value and simavr does not notify a raise to the same value: so raise the
       other level first, then the strap's. */
    for (int k = 0; k < 2; k++) {
        if (!bus.strap[k].port)
            continue;
        avr_irq_t *pin = avr_io_getirq(bus.avr, AVR_IOCTL_IOPORT_GETIRQ(bus.strap[k].port), bus.strap[k].bit);
        if (pin) {
            avr_raise_irq(pin, !bus.strap_level[k]);
            avr_raise_irq(pin, bus.strap_level[k]);
        }
    }
}
