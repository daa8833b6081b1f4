/* The MPU-6000's SPI register model: the subset a driver uses.
 *
 * Sources: InvenSense "MPU-6000 and MPU-6050 Register Map and Descriptions" RM-MPU-6000A-00
 * rev 4.2 (RM) and "Product Specification" PS-MPU-6000A-00 rev 3.4 (PS).
 *  - SPI (PS §7.5, §6.8): the first byte is the register address, bit 7 set = read; the bytes
 *    after it read or write the next registers (burst, auto-increment). SDO is driven only in a
 *    read's data phase (PS §6.8's timing diagram, t_DIS.SDO): in the address byte and during a
 *    write the line is undriven and reads 0xFF here.
 *  - SPI clock (PS §6.4 "Serial interface"): all registers read/write at up to 1 MHz; the sensor
 *    and interrupt registers read at up to 20 MHz. A write with a byte clocked above 1 MHz is not
 *    taken (counted); a read of another register above 1 MHz is answered and counted.
 *  - Reset values (RM §3): 0x00 for every register but PWR_MGMT_1 (107) = 0x40 (SLEEP) and
 *    WHO_AM_I (117) = 0x68.
 *  - PWR_MGMT_1 (RM §4.28): DEVICE_RESET (bit 7) resets all registers to their reset values and
 *    clears itself; SLEEP (bit 6); CYCLE (5); TEMP_DIS (3); CLKSEL (2:0).
 *  - Start-up: PS §6.1 gives the start-up time for register read/write as 100 ms (max), and RM
 *    §4.28 has an SPI driver wait 100 ms after DEVICE_RESET. For 100 ms after power-on or a
 *    DEVICE_RESET the model ignores every byte and leaves SDO undriven (0xFF): the part is not
 *    yet talking, and a driver that reads WHO_AM_I too early sees no part.
 *  - While asleep (SLEEP set) the data registers 0x3B-0x48 read their reset value 0: no sample is
 *    taken (RM §4.28: the device is in its low-power sleep mode).
 *  - The data registers (RM §4.17-4.19) hold the request's sample (spi_parts_sense), each 16-bit
 *    value big-endian: ACCEL_X/Y/Z, TEMP, GYRO_X/Y/Z. INT_STATUS (RM §4.21) bit 0 DATA_RDY_INT is
 *    set by a new sample and cleared by reading INT_STATUS.
 *  - SIGNAL_PATH_RESET (104) and USER_CTRL's reset bits (106, bits 2:0) clear themselves. */
#include "hal/sim/spi_parts.h"

#include <string.h>

#define REG_SMPLRT_DIV 0x19
#define REG_INT_STATUS 0x3A
#define REG_DATA_FIRST 0x3B
#define REG_DATA_LAST 0x48
#define REG_SIGNAL_PATH_RESET 0x68
#define REG_USER_CTRL 0x6A
#define REG_PWR_MGMT_1 0x6B
#define REG_WHO_AM_I 0x75
#define PWR1_DEVICE_RESET 0x80
#define PWR1_SLEEP 0x40
#define STARTUP_NS 100000000ULL /* PS §6.1: start-up time for register read/write, 100 ms */
#define SCK_ALL_REGS_HZ 1000000UL /* PS §6.4 */

static uint8_t regs[128];
static uint8_t data_rdy;
static uint64_t ready_ns;   /* answers from this time on (start-up after power-on / DEVICE_RESET) */
static uint8_t phase;       /* 0: the address byte comes next; 1: data */
static uint8_t addr, reading, addr_fast;
static uint32_t rejected, fast_reads;

static void reset_registers(uint64_t t_ns)
{
    memset(regs, 0, sizeof regs);
    regs[REG_PWR_MGMT_1] = PWR1_SLEEP;
    regs[REG_WHO_AM_I] = 0x68;
    data_rdy = 0;
    ready_ns = t_ns + STARTUP_NS;
}

void mpu6000_power_on(uint64_t t_ns)
{
    reset_registers(t_ns);
    phase = 0;
    rejected = fast_reads = 0;
}

void mpu6000_select(uint64_t t_ns)
{
    (void)t_ns;
    phase = 0;
}

void mpu6000_deselect(uint64_t t_ns)
{
    (void)t_ns;
    phase = 0;
}

void mpu6000_new_sample(void)
{
    if (!(regs[REG_PWR_MGMT_1] & PWR1_SLEEP))
        data_rdy = 1;
}

uint8_t mpu6000_reg(uint8_t a) { return regs[a & 0x7F]; }
uint32_t mpu6000_rejected_writes(void) { return rejected; }
uint32_t mpu6000_fast_reads(void) { return fast_reads; }

static int fast_readable(uint8_t a)
{
    /* "sensor and interrupt registers" (PS §6.4): INT_STATUS and the data 0x3B-0x60 */
    return a == REG_INT_STATUS || (a >= REG_DATA_FIRST && a <= 0x60);
}

static uint8_t read_reg(uint8_t a, uint64_t t_ns)
{
    if (a >= REG_DATA_FIRST && a <= REG_DATA_LAST) {
        if (regs[REG_PWR_MGMT_1] & PWR1_SLEEP)
            return 0; /* asleep: the reset value */
        uint16_t w = spi_parts_sense_at(t_ns)->imu[(a - REG_DATA_FIRST) / 2];
        return (uint8_t)(((a - REG_DATA_FIRST) & 1) ? w & 0xFF : w >> 8);
    }
    if (a == REG_INT_STATUS) {
        uint8_t v = data_rdy;
        data_rdy = 0; /* RM §4.21: cleared by reading INT_STATUS */
        return v;
    }
    return regs[a];
}

static void write_reg(uint8_t a, uint8_t v, uint64_t t_ns)
{
    switch (a) {
    case REG_PWR_MGMT_1:
        if (v & PWR1_DEVICE_RESET) {
            reset_registers(t_ns);
            return;
        }
        regs[a] = v & 0x7F;
        if (regs[a] & PWR1_SLEEP)
            data_rdy = 0;
        return;
    case REG_SIGNAL_PATH_RESET:
        regs[a] = 0; /* GYRO_RESET, ACCEL_RESET, TEMP_RESET clear themselves */
        return;
    case REG_USER_CTRL:
        regs[a] = v & (uint8_t)~0x07; /* FIFO_RESET, I2C_MST_RESET, SIG_COND_RESET clear themselves */
        return;
    case REG_INT_STATUS:
    case REG_WHO_AM_I:
        return; /* read-only */
    default:
        if (a >= REG_DATA_FIRST && a <= 0x60)
            return; /* read-only sensor data */
        regs[a] = v;
        return;
    }
}

uint8_t mpu6000_exchange(uint8_t mosi, uint64_t t_ns, uint32_t sck_hz)
{
    if (t_ns < ready_ns)
        return 0xFF; /* starting up: not answering */
    int fast = sck_hz > SCK_ALL_REGS_HZ;
    if (phase == 0) {
        addr = mosi & 0x7F;
        reading = mosi >> 7;
        addr_fast = (uint8_t)fast;
        phase = 1;
        return 0xFF;
    }
    uint8_t a = addr;
    addr = (uint8_t)((addr + 1) & 0x7F); /* burst: the next register */
    if (reading) {
        if (fast && !fast_readable(a))
            fast_reads++;
        return read_reg(a, t_ns);
    }
    if (fast || addr_fast)
        rejected++; /* PS §6.4: register writes at up to 1 MHz only */
    else
        write_reg(a, mosi, t_ns);
    return 0xFF;
}
