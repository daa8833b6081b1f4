/* The AT90CAN128 core for simavr 1.6: see at90can128.h for what it models and how it departs
 * from simavr's generic modules. Written against simavr's public headers only. */
#include <inttypes.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sim_avr.h>
#include <sim_io.h>
#include <sim_time.h>
#include <avr_acomp.h>
#include <avr_adc.h>
#include <avr_eeprom.h>
#include <avr_extint.h>
#include <avr_flash.h>
#include <avr_ioport.h>
#include <avr_spi.h>
#include <avr_timer.h>
#include <avr_twi.h>
#include <avr_uart.h>
#include <avr_watchdog.h> /* AVR_IOCTL_WATCHDOG_RESET only: the watchdog itself is ours */

#include "at90can128.h"

/* The FIFO accessors for avr_uart_t.input (declared in avr_uart.h, defined static per file). */
DEFINE_FIFO(uint16_t, uart_fifo);

/* ---- the register map, from avr-libc ------------------------------------------------------ *
 * iocan128.h is included the way simavr's own cores include theirs: as an "assembler" view in
 * which every register name expands to its data-space address, every bit name to its bit
 * number and every vector name to its vector number. It comes last: its names are macros. */
#ifndef AT90_IOCAN128_H
#define AT90_IOCAN128_H "/usr/lib/avr/include/avr/iocan128.h"
#endif
#define _AVR_IO_H_ 1
#define __ASSEMBLER__ 1
#define _SFR_IO8(v) ((v) + 0x20)
#define _SFR_IO16(v) ((v) + 0x20)
#define _SFR_MEM8(v) (v)
#define _SFR_MEM16(v) (v)
#define _SFR_MEM32(v) (v)
#define _BV(v) (1u << (v)) /* used by the header only for the fuse defaults */
#define _VECTOR(v) (v)
#include AT90_IOCAN128_H

#define BIT(b) (1u << (b))

const at90can128_regs_t at90can128_regs = {
    .gpior0 = GPIOR0, .mcusr = MCUSR, .wdtcr = WDTCR, .smcr = SMCR, .eecr = EECR,
    .tccr1b = TCCR1B, .tccr3b = TCCR3B, .icr1l = ICR1L, .ocr1al = OCR1AL,
    .ucsr0a = UCSR0A, .ucsr0b = UCSR0B, .ucsr0c = UCSR0C, .ubrr0l = UBRR0L, .udr0 = UDR0,
    .cangcon = CANGCON, .cangsta = CANGSTA,
    .ramstart = RAMSTART, .ramend = RAMEND, .e2end = E2END, .flashend = FLASHEND,
    .mcusr_wdrf = WDRF, .mcusr_porf = PORF, .smcr_se = SE,
    .vector_count = _VECTORS_SIZE / 4,
};

static const char at90_mmcu[] = "at90can128";

/* ---- the part ----------------------------------------------------------------------------- */
enum { N_UART = 2, N_TIMER = 4, N_OC = 8, N_MOB = 15, RXQ_MIN = 64 };

struct at90;

struct at90_uart {
    struct at90 *m;
    avr_uart_t *u;
    int n;
    uint16_t r_udr, r_ucsra, r_ucsrb, r_ucsrc, r_ubrrl, r_ubrrh;
    /* transmitter: UDRn buffer + shift register */
    int tx_shift_busy, tx_buf_full;
    uint8_t tx_buf;
    uint64_t tx_shift_done, tx_buf_done;
    uint32_t tx_ignored;
    /* receiver: the line (one byte in flight), the shift register holding a third byte */
    uint8_t *rxq_byte;
    uint64_t *rxq_start;
    size_t rxq_cap, rxq_head, rxq_count;
    int rx_flying;
    uint8_t rx_fly_byte;
    uint64_t rx_fly_end, rx_line_free;
    int rx_shift_full;
    uint8_t rx_shift;
    uint32_t rx_dropped, rx_overruns;
};

struct at90_timer {
    struct at90 *m;
    avr_timer_t *t;
    int n, is16, ncomp;
    uint16_t r_ctrl_a, r_ctrl_b; /* TCCRnA / TCCRnB (same register for the 8-bit timers) */
    uint16_t r_icrl, r_icrh;
    uint8_t temp; /* the 16-bit access TEMP register */
    struct {
        uint16_t value;
        uint8_t pending;
    } ocr[AVR_TIMER_COMP_COUNT];
    uint64_t start_cycle;
};

struct at90_oc {
    struct at90 *m;
    uint8_t timer, comp, bit;
    uint16_t r_port, r_ddr;
    uint8_t oc;  /* the timer's OCnx level */
    uint8_t pin; /* the level on the pin */
};

struct at90_mob {
    uint8_t stmob, cdmob, idt[4], idm[4], stm[2], msg[8];
    uint8_t enabled;
};

typedef struct at90 {
    avr_t core; /* first: an avr_t * is an at90_t * */
    avr_eeprom_t eeprom;
    avr_flash_t selfprog;
    avr_extint_t extint;
    avr_ioport_t porta, portb, portc, portd, porte, portf, portg;
    avr_uart_t uart0, uart1;
    avr_acomp_t acomp;
    avr_adc_t adc;
    avr_timer_t timer0, timer1, timer2, timer3;
    avr_spi_t spi;
    avr_twi_t twi;
    avr_int_vector_t can_it, can_ovr;
    avr_io_t fixup;   /* registered first, so its reset runs after every module's */
    avr_io_t wdt_io;  /* answers the WDR instruction's ioctl */

    /* runtime */
    struct {
        avr_io_write_t c;
        void *param;
    } orig_w[MAX_IOs];
    struct {
        avr_io_read_t c;
        void *param;
    } orig_r[MAX_IOs];
    at90can128_hooks_t hooks;
    uint64_t sleep_cycles;
    struct at90_uart us[N_UART];
    struct at90_timer ts[N_TIMER];
    struct at90_oc oc[N_OC];
    struct {
        uint8_t enabled, wdp, wdce;
        uint64_t wdce_cycle, kick;
        uint32_t resets;
        avr_run_t saved_run;
    } wdt;
    struct {
        uint8_t busy;
        uint64_t mwe_cycle;
    } ee;
    struct {
        struct at90_mob mob[N_MOB + 1]; /* [15]: CANPAGE selects no MOb */
        uint64_t enable_cycle;
        uint8_t tim_h; /* CANTIMH latched when CANTIML is read */
    } can;
    avr_cycle_timer_t spi_raise; /* simavr's SPI completion timer, found by its param */
    struct {
        uint8_t busy;          /* a master transfer is shifting */
        uint8_t rx;            /* the receive buffer: the byte MISO carried in the last transfer */
        uint64_t start, end;   /* the last transfer's SPDR write and timed end (SPIF) cycles */
        uint32_t early;        /* slave answers that arrived while a transfer was still shifting */
    } spim;
    char last_error[256];
} at90_t;

#define AT90(avr) ((at90_t *)(avr))

static void at90_init(avr_t *avr);

static const at90_t at90_template = {
    .core = {
        .mmcu = at90_mmcu,
        .ioend = RAMSTART - 1,
        .ramend = RAMEND,
        .flashend = FLASHEND,
        .e2end = E2END,
        .vector_size = 4, /* JMP vectors: _VECTORS_SIZE / 37 */
        .signature = {SIGNATURE_0, SIGNATURE_1, SIGNATURE_2},
        .fuse = {LFUSE_DEFAULT, HFUSE_DEFAULT, EFUSE_DEFAULT},
        .lockbits = 0xFF,
        .rampz = RAMPZ,
        .reset_flags = {
            .porf = AVR_IO_REGBIT(MCUSR, PORF),
            .extrf = AVR_IO_REGBIT(MCUSR, EXTRF),
            .borf = AVR_IO_REGBIT(MCUSR, BORF),
            .wdrf = AVR_IO_REGBIT(MCUSR, WDRF),
        },
        .init = at90_init,
    },
    AVR_EEPROM_DECLARE_NOEEPM(EE_READY_vect),
    AVR_SELFPROG_DECLARE(SPMCSR, SPMEN, SPM_READY_vect),
    .extint = {
        AVR_EXTINT_MEGA_DECLARE(0, 'D', PD0, A),
        AVR_EXTINT_MEGA_DECLARE(1, 'D', PD1, A),
        AVR_EXTINT_MEGA_DECLARE(2, 'D', PD2, A),
        AVR_EXTINT_MEGA_DECLARE(3, 'D', PD3, A),
        AVR_EXTINT_MEGA_DECLARE(4, 'E', PE4, B),
        AVR_EXTINT_MEGA_DECLARE(5, 'E', PE5, B),
        AVR_EXTINT_MEGA_DECLARE(6, 'E', PE6, B),
        AVR_EXTINT_MEGA_DECLARE(7, 'E', PE7, B),
    },
    AVR_IOPORT_DECLARE(a, 'A', A),
    AVR_IOPORT_DECLARE(b, 'B', B),
    AVR_IOPORT_DECLARE(c, 'C', C),
    AVR_IOPORT_DECLARE(d, 'D', D),
    AVR_IOPORT_DECLARE(e, 'E', E),
    AVR_IOPORT_DECLARE(f, 'F', F),
    AVR_IOPORT_DECLARE(g, 'G', G),
    AVR_UARTX_DECLARE(0, 0, 0), /* no power reduction register on this part */
    AVR_UARTX_DECLARE(1, 0, 0),
    .acomp = {
        .mux_inputs = 8,
        .mux = {AVR_IO_REGBIT(ADMUX, MUX0), AVR_IO_REGBIT(ADMUX, MUX1), AVR_IO_REGBIT(ADMUX, MUX2)},
        .aden = AVR_IO_REGBIT(ADCSRA, ADEN),
        .acme = AVR_IO_REGBIT(ADCSRB, ACME),
        .r_acsr = ACSR,
        .acis = {AVR_IO_REGBIT(ACSR, ACIS0), AVR_IO_REGBIT(ACSR, ACIS1)},
        .acic = AVR_IO_REGBIT(ACSR, ACIC),
        .aco = AVR_IO_REGBIT(ACSR, ACO),
        .acbg = AVR_IO_REGBIT(ACSR, ACBG),
        .disabled = AVR_IO_REGBIT(ACSR, ACD),
        .timer_name = '1',
        .ac = {.enable = AVR_IO_REGBIT(ACSR, ACIE), .raised = AVR_IO_REGBIT(ACSR, ACI),
               .vector = ANALOG_COMP_vect},
    },
    .adc = {
        .r_admux = ADMUX,
        .mux = {AVR_IO_REGBIT(ADMUX, MUX0), AVR_IO_REGBIT(ADMUX, MUX1), AVR_IO_REGBIT(ADMUX, MUX2),
                AVR_IO_REGBIT(ADMUX, MUX3), AVR_IO_REGBIT(ADMUX, MUX4)},
        .ref = {AVR_IO_REGBIT(ADMUX, REFS0), AVR_IO_REGBIT(ADMUX, REFS1)},
        /* REFS = 00 AREF, 01 AVCC, 10 reserved, 11 internal 2.56 V */
        .ref_values = {[0] = ADC_VREF_AREF, [1] = ADC_VREF_AVCC, [2] = ADC_VREF_AREF, [3] = ADC_VREF_V256},
        .adlar = AVR_IO_REGBIT(ADMUX, ADLAR),
        .r_adcsra = ADCSRA,
        .aden = AVR_IO_REGBIT(ADCSRA, ADEN),
        .adsc = AVR_IO_REGBIT(ADCSRA, ADSC),
        .adate = AVR_IO_REGBIT(ADCSRA, ADATE),
        .adps = {AVR_IO_REGBIT(ADCSRA, ADPS0), AVR_IO_REGBIT(ADCSRA, ADPS1), AVR_IO_REGBIT(ADCSRA, ADPS2)},
        .r_adch = ADCH,
        .r_adcl = ADCL,
        .r_adcsrb = ADCSRB,
        .adts = {AVR_IO_REGBIT(ADCSRB, ADTS0), AVR_IO_REGBIT(ADCSRB, ADTS1), AVR_IO_REGBIT(ADCSRB, ADTS2)},
        .adts_op = {
            [0] = avr_adts_free_running,
            [1] = avr_adts_analog_comparator_0,
            [2] = avr_adts_external_interrupt_0,
            [3] = avr_adts_timer_0_compare_match_a,
            [4] = avr_adts_timer_0_overflow,
            [5] = avr_adts_timer_1_compare_match_b,
            [6] = avr_adts_timer_1_overflow,
            [7] = avr_adts_timer_1_capture_event,
        },
        .adc = {.enable = AVR_IO_REGBIT(ADCSRA, ADIE), .raised = AVR_IO_REGBIT(ADCSRA, ADIF),
                .vector = ADC_vect},
        /* .muxmode is filled in at90_init from the datasheet's MUX4:0 table */
    },
    .timer0 = {
        .name = '0',
        .wgm = {AVR_IO_REGBIT(TCCR0A, WGM00), AVR_IO_REGBIT(TCCR0A, WGM01)},
        .wgm_op = {[0] = AVR_TIMER_WGM_NORMAL8(), [2] = AVR_TIMER_WGM_CTC(), [3] = AVR_TIMER_WGM_FASTPWM8()},
        .cs = {AVR_IO_REGBIT(TCCR0A, CS00), AVR_IO_REGBIT(TCCR0A, CS01), AVR_IO_REGBIT(TCCR0A, CS02)},
        .cs_div = {0, 0, 3, 6, 8, 10, AVR_TIMER_EXTCLK_CHOOSE, AVR_TIMER_EXTCLK_CHOOSE},
        .ext_clock_pin = AVR_IO_REGBIT(PORTD, PD7), /* T0 */
        .r_tcnt = TCNT0,
        .overflow = {.enable = AVR_IO_REGBIT(TIMSK0, TOIE0), .raised = AVR_IO_REGBIT(TIFR0, TOV0),
                     .vector = TIMER0_OVF_vect},
        .comp = {
            [AVR_TIMER_COMPA] = {
                .r_ocr = OCR0A,
                .com = AVR_IO_REGBITS(TCCR0A, COM0A0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTB, PB7),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK0, OCIE0A), .raised = AVR_IO_REGBIT(TIFR0, OCF0A),
                              .vector = TIMER0_COMP_vect},
            },
        },
    },
    .timer1 = {
        .name = '1',
        .wgm = {AVR_IO_REGBIT(TCCR1A, WGM10), AVR_IO_REGBIT(TCCR1A, WGM11),
                AVR_IO_REGBIT(TCCR1B, WGM12), AVR_IO_REGBIT(TCCR1B, WGM13)},
        /* 15 (fast PWM, TOP = OCRnA) uses simavr's "pwm" kind with TOP = OCRnA, whose period
           is (OCRnA + 1) x prescaler (simavr 1.6 never doubles it): the fast-PWM period. */
        .wgm_op = {[0] = AVR_TIMER_WGM_NORMAL16(), [4] = AVR_TIMER_WGM_CTC(),
                   [5] = AVR_TIMER_WGM_FASTPWM8(), [6] = AVR_TIMER_WGM_FASTPWM9(),
                   [7] = AVR_TIMER_WGM_FASTPWM10(), [12] = AVR_TIMER_WGM_ICCTC(),
                   [14] = AVR_TIMER_WGM_ICFASTPWM(), [15] = AVR_TIMER_WGM_OCPWM()},
        .cs = {AVR_IO_REGBIT(TCCR1B, CS10), AVR_IO_REGBIT(TCCR1B, CS11), AVR_IO_REGBIT(TCCR1B, CS12)},
        .cs_div = {0, 0, 3, 6, 8, 10, AVR_TIMER_EXTCLK_CHOOSE, AVR_TIMER_EXTCLK_CHOOSE},
        .ext_clock_pin = AVR_IO_REGBIT(PORTD, PD6), /* T1 */
        .r_tcnt = TCNT1L, .r_tcnth = TCNT1H,
        .r_icr = ICR1L, .r_icrh = ICR1H,
        .ices = AVR_IO_REGBIT(TCCR1B, ICES1),
        .icp = AVR_IO_REGBIT(PORTD, PD4), /* ICP1 */
        .overflow = {.enable = AVR_IO_REGBIT(TIMSK1, TOIE1), .raised = AVR_IO_REGBIT(TIFR1, TOV1),
                     .vector = TIMER1_OVF_vect},
        .icr = {.enable = AVR_IO_REGBIT(TIMSK1, ICIE1), .raised = AVR_IO_REGBIT(TIFR1, ICF1),
                .vector = TIMER1_CAPT_vect},
        .comp = {
            [AVR_TIMER_COMPA] = {
                .r_ocr = OCR1AL, .r_ocrh = OCR1AH,
                .com = AVR_IO_REGBITS(TCCR1A, COM1A0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTB, PB5),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK1, OCIE1A), .raised = AVR_IO_REGBIT(TIFR1, OCF1A),
                              .vector = TIMER1_COMPA_vect},
            },
            [AVR_TIMER_COMPB] = {
                .r_ocr = OCR1BL, .r_ocrh = OCR1BH,
                .com = AVR_IO_REGBITS(TCCR1A, COM1B0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTB, PB6),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK1, OCIE1B), .raised = AVR_IO_REGBIT(TIFR1, OCF1B),
                              .vector = TIMER1_COMPB_vect},
            },
            [AVR_TIMER_COMPC] = {
                .r_ocr = OCR1CL, .r_ocrh = OCR1CH,
                .com = AVR_IO_REGBITS(TCCR1A, COM1C0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTB, PB7),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK1, OCIE1C), .raised = AVR_IO_REGBIT(TIFR1, OCF1C),
                              .vector = TIMER1_COMPC_vect},
            },
        },
    },
    .timer2 = {
        .name = '2',
        .wgm = {AVR_IO_REGBIT(TCCR2A, WGM20), AVR_IO_REGBIT(TCCR2A, WGM21)},
        .wgm_op = {[0] = AVR_TIMER_WGM_NORMAL8(), [2] = AVR_TIMER_WGM_CTC(), [3] = AVR_TIMER_WGM_FASTPWM8()},
        .cs = {AVR_IO_REGBIT(TCCR2A, CS20), AVR_IO_REGBIT(TCCR2A, CS21), AVR_IO_REGBIT(TCCR2A, CS22)},
        .cs_div = {0, 0, 3, 5, 6, 7, 8, 10},
        .as2 = AVR_IO_REGBIT(ASSR, AS2), /* asynchronous: the 32.768 kHz TOSC crystal */
        .r_tcnt = TCNT2,
        .overflow = {.enable = AVR_IO_REGBIT(TIMSK2, TOIE2), .raised = AVR_IO_REGBIT(TIFR2, TOV2),
                     .vector = TIMER2_OVF_vect},
        .comp = {
            [AVR_TIMER_COMPA] = {
                .r_ocr = OCR2A,
                .com = AVR_IO_REGBITS(TCCR2A, COM2A0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTB, PB4),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK2, OCIE2A), .raised = AVR_IO_REGBIT(TIFR2, OCF2A),
                              .vector = TIMER2_COMP_vect},
            },
        },
    },
    .timer3 = {
        .name = '3',
        .wgm = {AVR_IO_REGBIT(TCCR3A, WGM30), AVR_IO_REGBIT(TCCR3A, WGM31),
                AVR_IO_REGBIT(TCCR3B, WGM32), AVR_IO_REGBIT(TCCR3B, WGM33)},
        .wgm_op = {[0] = AVR_TIMER_WGM_NORMAL16(), [4] = AVR_TIMER_WGM_CTC(),
                   [5] = AVR_TIMER_WGM_FASTPWM8(), [6] = AVR_TIMER_WGM_FASTPWM9(),
                   [7] = AVR_TIMER_WGM_FASTPWM10(), [12] = AVR_TIMER_WGM_ICCTC(),
                   [14] = AVR_TIMER_WGM_ICFASTPWM(), [15] = AVR_TIMER_WGM_OCPWM()},
        .cs = {AVR_IO_REGBIT(TCCR3B, CS30), AVR_IO_REGBIT(TCCR3B, CS31), AVR_IO_REGBIT(TCCR3B, CS32)},
        .cs_div = {0, 0, 3, 6, 8, 10, AVR_TIMER_EXTCLK_CHOOSE, AVR_TIMER_EXTCLK_CHOOSE},
        .ext_clock_pin = AVR_IO_REGBIT(PORTE, PE6), /* T3 */
        .r_tcnt = TCNT3L, .r_tcnth = TCNT3H,
        .r_icr = ICR3L, .r_icrh = ICR3H,
        .ices = AVR_IO_REGBIT(TCCR3B, ICES3),
        .icp = AVR_IO_REGBIT(PORTE, PE7), /* ICP3 */
        .overflow = {.enable = AVR_IO_REGBIT(TIMSK3, TOIE3), .raised = AVR_IO_REGBIT(TIFR3, TOV3),
                     .vector = TIMER3_OVF_vect},
        .icr = {.enable = AVR_IO_REGBIT(TIMSK3, ICIE3), .raised = AVR_IO_REGBIT(TIFR3, ICF3),
                .vector = TIMER3_CAPT_vect},
        .comp = {
            [AVR_TIMER_COMPA] = {
                .r_ocr = OCR3AL, .r_ocrh = OCR3AH,
                .com = AVR_IO_REGBITS(TCCR3A, COM3A0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTE, PE3),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK3, OCIE3A), .raised = AVR_IO_REGBIT(TIFR3, OCF3A),
                              .vector = TIMER3_COMPA_vect},
            },
            [AVR_TIMER_COMPB] = {
                .r_ocr = OCR3BL, .r_ocrh = OCR3BH,
                .com = AVR_IO_REGBITS(TCCR3A, COM3B0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTE, PE4),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK3, OCIE3B), .raised = AVR_IO_REGBIT(TIFR3, OCF3B),
                              .vector = TIMER3_COMPB_vect},
            },
            [AVR_TIMER_COMPC] = {
                .r_ocr = OCR3CL, .r_ocrh = OCR3CH,
                .com = AVR_IO_REGBITS(TCCR3A, COM3C0, 0x3),
                .com_pin = AVR_IO_REGBIT(PORTE, PE5),
                .interrupt = {.enable = AVR_IO_REGBIT(TIMSK3, OCIE3C), .raised = AVR_IO_REGBIT(TIFR3, OCF3C),
                              .vector = TIMER3_COMPC_vect},
            },
        },
    },
    AVR_SPI_DECLARE(0, 0),
    .twi = {
        .r_twbr = TWBR, .r_twcr = TWCR, .r_twsr = TWSR, .r_twdr = TWDR, .r_twar = TWAR,
        .twen = AVR_IO_REGBIT(TWCR, TWEN),
        .twea = AVR_IO_REGBIT(TWCR, TWEA),
        .twsta = AVR_IO_REGBIT(TWCR, TWSTA),
        .twsto = AVR_IO_REGBIT(TWCR, TWSTO),
        .twwc = AVR_IO_REGBIT(TWCR, TWWC),
        .twsr = AVR_IO_REGBITS(TWSR, TWS3, 0x1f),
        .twps = AVR_IO_REGBITS(TWSR, TWPS0, 0x3),
        .twi = {.enable = AVR_IO_REGBIT(TWCR, TWIE), .raised = AVR_IO_REGBIT(TWCR, TWINT),
                .raise_sticky = 1, .vector = TWI_vect},
    },
    .can_it = {.enable = AVR_IO_REGBIT(CANGIE, ENIT), .raised = AVR_IO_REGBIT(CANGIT, CANIT),
               .raise_sticky = 1, .vector = CANIT_vect},
    .can_ovr = {.enable = AVR_IO_REGBIT(CANGIE, ENOVRT), .raised = AVR_IO_REGBIT(CANGIT, OVRTIM),
                .vector = OVRIT_vect},
};

/* ---- helpers ------------------------------------------------------------------------------ */
static inline uint8_t rd(avr_t *avr, uint16_t addr) { return avr->data[addr]; }
static inline void wr(avr_t *avr, uint16_t addr, uint8_t v) { avr_core_watch_write(avr, addr, v); }

/* Put our write handler in front of whatever simavr registered at addr (or of plain memory). */
static void wrap_write(at90_t *m, uint16_t addr, avr_io_write_t fn)
{
    avr_io_addr_t a = AVR_DATA_TO_IO(addr);
    m->orig_w[a].c = m->core.io[a].w.c;
    m->orig_w[a].param = m->core.io[a].w.param;
    m->core.io[a].w.c = fn;
    m->core.io[a].w.param = m;
}

static void orig_write(at90_t *m, uint16_t addr, uint8_t v)
{
    avr_io_addr_t a = AVR_DATA_TO_IO(addr);
    if (m->orig_w[a].c)
        m->orig_w[a].c(&m->core, addr, v, m->orig_w[a].param);
    else
        wr(&m->core, addr, v);
}

static void wrap_read(at90_t *m, uint16_t addr, avr_io_read_t fn)
{
    avr_io_addr_t a = AVR_DATA_TO_IO(addr);
    m->orig_r[a].c = m->core.io[a].r.c;
    m->orig_r[a].param = m->core.io[a].r.param;
    m->core.io[a].r.c = fn;
    m->core.io[a].r.param = m;
}

static uint8_t orig_read(at90_t *m, uint16_t addr)
{
    avr_io_addr_t a = AVR_DATA_TO_IO(addr);
    if (m->orig_r[a].c)
        return m->orig_r[a].c(&m->core, addr, m->orig_r[a].param);
    return avr_core_watch_read(&m->core, addr);
}

/* The callback of a simavr cycle timer registered with `param`, due more than `min_ahead`
 * cycles from now (simavr's module callbacks are static; their params are our structs). */
static avr_cycle_timer_t find_timer(avr_t *avr, void *param, uint64_t min_ahead)
{
    for (avr_cycle_timer_slot_p t = avr->cycle_timers.timer; t; t = t->next)
        if (t->param == param && t->when >= avr->cycle + min_ahead)
            return t->timer;
    return NULL;
}

/* ---- sleep and the logger ----------------------------------------------------------------- */
static void at90_sleep(avr_t *avr, avr_cycle_count_t how_long)
{
    /* simavr's raw loop adds 1 + how_long to avr->cycle after this call */
    AT90(avr)->sleep_cycles += how_long + 1;
}

static void at90_stop_crashed(at90_t *m, const char *what)
{
    avr_t *avr = &m->core;
    if (avr->state == cpu_Crashed)
        return;
    avr->state = cpu_Crashed;
    if (m->hooks.event)
        m->hooks.event(m->hooks.ctx, AT90_EVENT_CRASH, avr->pc, avr->cycle, what);
}

static void at90_logger(avr_t *avr, const int level, const char *format, va_list ap)
{
    if (level == LOG_OUTPUT || level > LOG_WARNING)
        return; /* console/stdio output, trace and debug: quiet */
    char raw[512], msg[512];
    vsnprintf(raw, sizeof raw, format, ap);
    size_t o = 0;
    for (size_t i = 0; raw[i] && o + 1 < sizeof msg; i++) { /* drop the ANSI colour codes */
        if (raw[i] == '\033') {
            while (raw[i] && raw[i] != 'm')
                i++;
            if (!raw[i])
                break;
            continue;
        }
        msg[o++] = raw[i];
    }
    while (o && (msg[o - 1] == '\n' || msg[o - 1] == ' '))
        o--;
    msg[o] = 0;
    fprintf(stderr, "simavr %s: %s\n", level == LOG_ERROR ? "error" : "warning", msg);
    if (avr && avr->mmcu == at90_mmcu && level == LOG_ERROR && !strstr(msg, "avr_sadly_crashed"))
    {
        size_t len = strlen(msg) < sizeof AT90(avr)->last_error ? strlen(msg) : sizeof AT90(avr)->last_error - 1;
        memcpy(AT90(avr)->last_error, msg, len);
        AT90(avr)->last_error[len] = 0;
    }
    if (avr && avr->mmcu == at90_mmcu && level == LOG_ERROR &&
        (strstr(msg, "Invalid Opcode") || strstr(msg, "nested stack")))
        at90_stop_crashed(AT90(avr), strstr(msg, "Invalid Opcode") ? "invalid opcode"
                                                                     : "interrupt nesting overflow");
}

/* ---- USART -------------------------------------------------------------------------------- */
static struct at90_uart *uart_at(at90_t *m, uint16_t addr)
{
    for (int n = 0; n < N_UART; n++) {
        struct at90_uart *s = &m->us[n];
        if (addr == s->r_udr || addr == s->r_ucsra || addr == s->r_ucsrb || addr == s->r_ucsrc ||
            addr == s->r_ubrrl || addr == s->r_ubrrh)
            return s;
    }
    return &m->us[0]; /* not reached: only registered on these addresses */
}

static uint32_t uart_frame(at90_t *m, int n)
{
    struct at90_uart *s = &m->us[n];
    avr_t *avr = &m->core;
    uint32_t ubrr = ((uint32_t)(rd(avr, s->r_ubrrh) & 0x0F) << 8) | rd(avr, s->r_ubrrl);
    uint32_t bit = (ubrr + 1) * ((rd(avr, s->r_ucsra) & BIT(U2X0)) ? 8u : 16u);
    uint8_t c = rd(avr, s->r_ucsrc);
    uint8_t ucsz = (uint8_t)(((c >> UCSZ00) & 3) | ((rd(avr, s->r_ucsrb) & BIT(UCSZ02)) ? 4 : 0));
    static const uint8_t data_bits[8] = {5, 6, 7, 8, 8, 8, 8, 9}; /* 4-6 reserved: as 8 */
    uint32_t bits = 1u + data_bits[ucsz] + ((c & BIT(UPM01)) ? 1u : 0u) + ((c & BIT(USBS0)) ? 2u : 1u);
    return bit * bits;
}

static void uart_refresh(at90_t *m, struct at90_uart *s)
{
    /* simavr's receive path compares read rates against cycles_per_byte */
    s->u->cycles_per_byte = uart_frame(m, s->n);
}

static void uart_emit(at90_t *m, struct at90_uart *s, uint8_t b, uint64_t done)
{
    avr_raise_irq(s->u->io.irq + UART_IRQ_OUTPUT, b);
    if (m->hooks.uart_tx)
        m->hooks.uart_tx(m->hooks.ctx, s->n, b, done);
}

static void uart_udre_set(avr_t *avr, struct at90_uart *s) { avr_raise_interrupt(avr, &s->u->udrc); }

static void uart_udre_clear(avr_t *avr, struct at90_uart *s)
{
    avr_clear_interrupt(avr, &s->u->udrc); /* sticky: the flag stays, so clear it too */
    avr_regbit_clear(avr, s->u->udrc.raised);
}

static avr_cycle_count_t uart_tx_shift_done(avr_t *avr, avr_cycle_count_t when, void *param)
{
    struct at90_uart *s = param;
    if (s->tx_buf_full) { /* UDRn moves into the shift register: UDRE again */
        s->tx_buf_full = 0;
        s->tx_shift_done = s->tx_buf_done;
        uart_udre_set(avr, s);
        return s->tx_shift_done > when ? s->tx_shift_done : when + 1;
    }
    s->tx_shift_busy = 0;
    avr_raise_interrupt(avr, &s->u->txc); /* shift register empty and nothing in UDRn */
    return 0;
}

static void uart_udr_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    struct at90_uart *s = uart_at(m, addr);
    if (!avr_regbit_get(avr, s->u->txen))
        return; /* transmitter off */
    uint64_t now = avr->cycle;
    uint32_t frame = uart_frame(m, s->n);
    if (!s->tx_shift_busy) { /* straight into the shift register; UDRn is free again */
        s->tx_shift_busy = 1;
        s->tx_shift_done = now + frame;
        avr_cycle_timer_register(avr, frame, uart_tx_shift_done, s);
        uart_emit(m, s, v, s->tx_shift_done);
        uart_udre_set(avr, s); /* UDRE is a level interrupt: request it again */
    } else if (!s->tx_buf_full) {
        s->tx_buf_full = 1;
        s->tx_buf = v;
        s->tx_buf_done = s->tx_shift_done + frame;
        uart_emit(m, s, v, s->tx_buf_done);
        uart_udre_clear(avr, s);
    } else {
        s->tx_ignored++; /* written while UDRE = 0: the datasheet says it is ignored */
    }
}

static void uart_deliver(at90_t *m, struct at90_uart *s, uint8_t b, uint64_t when)
{
    avr_t *avr = &m->core;
    avr_uart_t *u = s->u;
    if (!avr_regbit_get(avr, u->rxen)) {
        s->rx_dropped++; /* the receiver is off: the byte is not received */
        return;
    }
    if (uart_fifo_get_read_size(&u->input) < 2) { /* the two-byte receive buffer */
        if (!avr_regbit_get(avr, u->rxc.raised))
            u->rxc_raise_time = when;
        u->rx_cnt = 0;
        uart_fifo_write(&u->input, b);
        avr_raise_interrupt(avr, &u->rxc);
    } else if (!s->rx_shift_full) { /* waits in the receive shift register */
        s->rx_shift_full = 1;
        s->rx_shift = b;
    } else {
        s->rx_overruns++;
        avr_regbit_set(avr, u->dor);
    }
}

static avr_cycle_count_t uart_rx_line(avr_t *avr, avr_cycle_count_t when, void *param)
{
    struct at90_uart *s = param;
    at90_t *m = s->m;
    if (s->rx_flying && s->rx_fly_end <= when) {
        s->rx_flying = 0;
        uart_deliver(m, s, s->rx_fly_byte, when);
    }
    if (!s->rx_flying && s->rxq_count) {
        uint64_t start = s->rxq_start[s->rxq_head];
        if (start < s->rx_line_free)
            start = s->rx_line_free;
        if (start > when)
            return start;
        s->rx_fly_byte = s->rxq_byte[s->rxq_head];
        s->rxq_head = (s->rxq_head + 1) & (s->rxq_cap - 1);
        s->rxq_count--;
        s->rx_fly_end = start + uart_frame(m, s->n);
        if (s->rx_fly_end <= when)
            s->rx_fly_end = when + 1;
        s->rx_line_free = s->rx_fly_end;
        s->rx_flying = 1;
    }
    (void)avr;
    return s->rx_flying ? s->rx_fly_end : 0;
}

static void uart_rx_arm(at90_t *m, struct at90_uart *s)
{
    avr_t *avr = &m->core;
    uint64_t due;
    if (s->rx_flying)
        due = s->rx_fly_end;
    else if (s->rxq_count)
        due = s->rxq_start[s->rxq_head] > s->rx_line_free ? s->rxq_start[s->rxq_head] : s->rx_line_free;
    else
        return;
    avr_cycle_timer_register(avr, due > avr->cycle ? due - avr->cycle : 0, uart_rx_line, s);
}

static uint8_t uart_udr_read(avr_t *avr, avr_io_addr_t addr, void *param)
{
    at90_t *m = param;
    struct at90_uart *s = uart_at(m, addr);
    avr_uart_t *u = s->u;
    u->rx_cnt = 0; /* bytes arrive at their own times here: no read-rate heuristic */
    uint8_t v = orig_read(m, addr);
    if (s->rx_shift_full && uart_fifo_get_read_size(&u->input) < 2) {
        uart_fifo_write(&u->input, s->rx_shift);
        s->rx_shift_full = 0;
    }
    if (!uart_fifo_isempty(&u->input))
        avr_raise_interrupt(avr, &u->rxc); /* RXC is a level: request it again */
    return v;
}

static void uart_ctrl_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    struct at90_uart *s = uart_at(m, addr);
    if (addr == s->r_ubrrh)
        v &= 0x0F; /* UBRRnH 15:12 are reserved */
    orig_write(m, addr, v);
    uart_refresh(m, s);
    if (addr == s->r_ucsrb) {
        if (s->tx_buf_full) /* simavr raises UDRE when UDRIE is set; UDRn is full */
            uart_udre_clear(avr, s);
        if (!avr_regbit_get(avr, s->u->rxen))
            s->rx_shift_full = 0; /* receiver off: simavr flushed the FIFO */
        if (!s->tx_buf_full && avr_regbit_get(avr, s->u->txen))
            uart_udre_set(avr, s); /* UDRn empty: UDRE (simavr clears it when TXEN goes 0) */
    }
}

void at90can128_uart_inject(avr_t *avr, int n, uint8_t byte, uint64_t start_cycle)
{
    at90_t *m = AT90(avr);
    if (n < 0 || n >= N_UART)
        return;
    struct at90_uart *s = &m->us[n];
    if (start_cycle < avr->cycle)
        start_cycle = avr->cycle;
    if (s->rxq_count == s->rxq_cap) { /* grow the ring */
        size_t cap = s->rxq_cap ? s->rxq_cap * 2 : RXQ_MIN;
        uint8_t *b = malloc(cap);
        uint64_t *t = malloc(cap * sizeof *t);
        if (!b || !t) {
            free(b);
            free(t);
            s->rx_overruns++;
            return;
        }
        for (size_t i = 0; i < s->rxq_count; i++) {
            b[i] = s->rxq_byte[(s->rxq_head + i) & (s->rxq_cap - 1)];
            t[i] = s->rxq_start[(s->rxq_head + i) & (s->rxq_cap - 1)];
        }
        free(s->rxq_byte);
        free(s->rxq_start);
        s->rxq_byte = b;
        s->rxq_start = t;
        s->rxq_cap = cap;
        s->rxq_head = 0;
    }
    size_t tail = (s->rxq_head + s->rxq_count) & (s->rxq_cap - 1);
    s->rxq_byte[tail] = byte;
    s->rxq_start[tail] = start_cycle;
    s->rxq_count++;
    if (!s->rx_flying && s->rxq_count == 1)
        uart_rx_arm(m, s);
}

uint32_t at90can128_uart_frame_cycles(avr_t *avr, int n)
{
    return (n >= 0 && n < N_UART) ? uart_frame(AT90(avr), n) : 0;
}
uint32_t at90can128_uart_rx_dropped(avr_t *avr, int n)
{
    return (n >= 0 && n < N_UART) ? AT90(avr)->us[n].rx_dropped : 0;
}
uint32_t at90can128_uart_rx_overruns(avr_t *avr, int n)
{
    return (n >= 0 && n < N_UART) ? AT90(avr)->us[n].rx_overruns : 0;
}

/* ---- timers: OCR double buffering, TEMP, ICR, start cycle, output-compare pins ------------ */
static struct at90_timer *timer_at(at90_t *m, uint16_t addr, int *comp)
{
    for (int n = 0; n < N_TIMER; n++) {
        struct at90_timer *tm = &m->ts[n];
        for (int c = 0; c < tm->ncomp; c++)
            if (addr == tm->t->comp[c].r_ocr || (tm->is16 && addr == tm->t->comp[c].r_ocrh)) {
                if (comp)
                    *comp = c;
                return tm;
            }
        if (addr == tm->r_ctrl_a || addr == tm->r_ctrl_b || (tm->is16 && (addr == tm->r_icrl || addr == tm->r_icrh)))
            return tm;
    }
    return &m->ts[0];
}

static uint8_t timer_cs(struct at90_timer *tm)
{
    return avr_regbit_get_array(&tm->m->core, tm->t->cs, ARRAY_SIZE(tm->t->cs));
}

static int timer_running(struct at90_timer *tm) { return timer_cs(tm) != 0 && tm->t->tov_cycles > 1; }

static int timer_pwm(struct at90_timer *tm)
{
    int k = tm->t->wgm_op_mode_kind;
    return k == avr_timer_wgm_fast_pwm || k == avr_timer_wgm_pwm || k == avr_timer_wgm_fc_pwm;
}

/* simavr re-reads OCR/ICR and re-arms the timer keeping its phase when a timer ioctl succeeds */
static void timer_reconfigure(struct at90_timer *tm)
{
    uint32_t trace = tm->t->trace;
    avr_ioctl(&tm->m->core, AVR_IOCTL_TIMER_SET_TRACE(tm->t->name), &trace);
}

static void ocr_store(at90_t *m, struct at90_timer *tm, int c, uint16_t v)
{
    avr_t *avr = &m->core;
    if (tm->is16)
        wr(avr, tm->t->comp[c].r_ocrh, (uint8_t)(v >> 8));
    wr(avr, tm->t->comp[c].r_ocr, (uint8_t)v);
}

static avr_cycle_count_t ocr_apply(avr_t *avr, avr_cycle_count_t when, void *param)
{
    struct at90_timer *tm = param;
    int any = 0;
    for (int c = 0; c < tm->ncomp; c++)
        if (tm->ocr[c].pending) {
            ocr_store(tm->m, tm, c, tm->ocr[c].value);
            tm->ocr[c].pending = 0;
            any = 1;
        }
    if (any)
        timer_reconfigure(tm);
    (void)avr;
    (void)when;
    return 0;
}

static int ocr_flush(struct at90_timer *tm)
{
    int any = 0;
    avr_cycle_timer_cancel(&tm->m->core, ocr_apply, tm);
    for (int c = 0; c < tm->ncomp; c++)
        if (tm->ocr[c].pending) {
            ocr_store(tm->m, tm, c, tm->ocr[c].value);
            tm->ocr[c].pending = 0;
            any = 1;
        }
    return any;
}

static void ocr_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    int c = 0;
    struct at90_timer *tm = timer_at(m, addr, &c);
    if (tm->is16 && addr == tm->t->comp[c].r_ocrh) {
        tm->temp = v; /* the high byte waits in TEMP for the low-byte write */
        return;
    }
    uint16_t value = tm->is16 ? (uint16_t)((tm->temp << 8) | v) : v;
    if (timer_running(tm) && timer_pwm(tm)) {
        /* double buffered: OCRnx takes the new value at the next BOTTOM */
        tm->ocr[c].value = value;
        tm->ocr[c].pending = 1;
        uint64_t due = tm->t->tov_base + tm->t->tov_cycles;
        avr_cycle_timer_register(avr, due > avr->cycle ? due - avr->cycle : 0, ocr_apply, tm);
        return;
    }
    tm->ocr[c].pending = 0;
    ocr_store(m, tm, c, value);
    if (timer_running(tm))
        timer_reconfigure(tm); /* normal and CTC modes: the compare value applies at once */
}

static uint8_t ocr_read(avr_t *avr, avr_io_addr_t addr, void *param)
{
    at90_t *m = param;
    int c = 0;
    struct at90_timer *tm = timer_at(m, addr, &c);
    uint16_t cur = tm->ocr[c].pending ? tm->ocr[c].value
                                      : (uint16_t)(rd(avr, tm->t->comp[c].r_ocr) |
                                                   (tm->is16 ? rd(avr, tm->t->comp[c].r_ocrh) << 8 : 0));
    return (tm->is16 && addr == tm->t->comp[c].r_ocrh) ? (uint8_t)(cur >> 8) : (uint8_t)cur;
}

static void icr_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    struct at90_timer *tm = timer_at(m, addr, NULL);
    if (addr == tm->r_icrh) {
        tm->temp = v;
        return;
    }
    wr(avr, tm->r_icrh, tm->temp);
    wr(avr, tm->r_icrl, v);
    /* ICRn as TOP is not double buffered: a running timer takes the new TOP now */
    if (timer_running(tm) && tm->t->mode.top == avr_timer_wgm_reg_icr)
        timer_reconfigure(tm);
}

static uint64_t oc_exact_cycle(avr_timer_t *t, int comp, uint64_t now)
{
    /* the edge was raised from a cycle timer due at BOTTOM (tov_base) or at the compare point;
       simavr runs those after the current instruction (or one cycle into a sleep), so the due
       cycle is at most a few cycles before now */
    uint64_t cand[2] = {t->tov_base, t->tov_base + t->comp[comp].comp_cycles};
    uint64_t best = 0;
    int found = 0;
    for (int i = 0; i < 2; i++)
        if (cand[i] <= now && now - cand[i] <= 16 && (!found || cand[i] > best)) {
            best = cand[i];
            found = 1;
        }
    return found ? best : now;
}

static void oc_update(at90_t *m, struct at90_oc *o, uint8_t ddr, uint8_t port, uint64_t cycle)
{
    avr_t *avr = &m->core;
    avr_timer_t *t = m->ts[o->timer].t;
    uint8_t level = 0;
    if (ddr & BIT(o->bit))
        level = avr_regbit_get(avr, t->comp[o->comp].com) ? o->oc : (uint8_t)((port >> o->bit) & 1);
    if (level != o->pin) {
        o->pin = level;
        if (m->hooks.oc_edge)
            m->hooks.oc_edge(m->hooks.ctx, o->timer, o->comp, level, cycle);
    }
}

static void oc_notify(struct avr_irq_t *irq, uint32_t value, void *param)
{
    struct at90_oc *o = param;
    at90_t *m = o->m;
    avr_t *avr = &m->core;
    (void)irq;
    o->oc = (uint8_t)(value & 1);
    oc_update(m, o, rd(avr, o->r_ddr), rd(avr, o->r_port),
              oc_exact_cycle(m->ts[o->timer].t, o->comp, avr->cycle));
}

static void oc_port_notify(struct avr_irq_t *irq, uint32_t value, void *param, int is_ddr)
{
    at90_t *m = param;
    avr_t *avr = &m->core;
    (void)irq;
    for (int i = 0; i < N_OC; i++) {
        struct at90_oc *o = &m->oc[i];
        avr_ioport_t *p = NULL;
        if (o->r_port == m->portb.r_port)
            p = &m->portb;
        else
            p = &m->porte;
        if (irq != p->io.irq + (is_ddr ? IOPORT_IRQ_DIRECTION_ALL : IOPORT_IRQ_REG_PORT))
            continue;
        /* DDR's IRQ is raised before the register is written: use the value it carries */
        oc_update(m, o, is_ddr ? (uint8_t)value : rd(avr, o->r_ddr),
                  is_ddr ? rd(avr, o->r_port) : (uint8_t)value, avr->cycle);
    }
}

static void oc_ddr_notify(struct avr_irq_t *irq, uint32_t value, void *param) { oc_port_notify(irq, value, param, 1); }
static void oc_portreg_notify(struct avr_irq_t *irq, uint32_t value, void *param) { oc_port_notify(irq, value, param, 0); }

/* The clock select and waveform bits of timer tm if `v` were written at addr. */
static unsigned timer_mode_bits(struct at90_timer *tm, uint16_t addr, uint8_t v)
{
    avr_t *avr = &tm->m->core;
    unsigned bits = 0;
    for (int i = 0; i < 4; i++) {
        avr_regbit_t rb = tm->t->wgm[i];
        if (rb.reg)
            bits |= (unsigned)(rb.reg == addr ? avr_regbit_from_value(avr, rb, v) : avr_regbit_get(avr, rb)) << i;
    }
    for (int i = 0; i < 3; i++) {
        avr_regbit_t rb = tm->t->cs[i];
        if (rb.reg)
            bits |= (unsigned)(rb.reg == addr ? avr_regbit_from_value(avr, rb, v) : avr_regbit_get(avr, rb)) << (4 + i);
    }
    return bits;
}

static void timer_ctrl_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    struct at90_timer *tm = timer_at(m, addr, NULL);
    if (timer_mode_bits(tm, addr, v) != timer_mode_bits(tm, addr, rd(avr, addr)))
        ocr_flush(tm); /* a mode or clock change: buffered compare values take effect now */
    orig_write(m, addr, v);
    if (!tm->start_cycle && timer_cs(tm))
        tm->start_cycle = avr->cycle;
    for (int i = 0; i < N_OC; i++) /* COMnx may have connected or released a pin */
        if (m->oc[i].timer == tm->n)
            oc_update(m, &m->oc[i], rd(avr, m->oc[i].r_ddr), rd(avr, m->oc[i].r_port), avr->cycle);
}

uint64_t at90can128_timer_start_cycle(avr_t *avr, int n)
{
    return (n >= 0 && n < N_TIMER) ? AT90(avr)->ts[n].start_cycle : 0;
}

/* ---- interrupt flags: write one to clear ---------------------------------------------------- */
/* simavr 1.6: a TIFRn write clears every flag of that timer, whatever was written */
static void tifr_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    for (int n = 0; n < N_TIMER; n++) {
        avr_timer_t *t = m->ts[n].t;
        avr_int_vector_t *vec[2 + AVR_TIMER_COMP_COUNT] = {&t->overflow, &t->icr, &t->comp[0].interrupt,
                                                          &t->comp[1].interrupt, &t->comp[2].interrupt};
        for (int i = 0; i < 2 + AVR_TIMER_COMP_COUNT; i++) {
            avr_int_vector_t *iv = vec[i];
            if (iv->raised.reg == addr && (v & (iv->raised.mask << iv->raised.bit)) && avr_regbit_get(avr, iv->raised)) {
                avr_clear_interrupt(avr, iv);
                avr_regbit_clear(avr, iv->raised);
            }
        }
    }
}

/* simavr 1.6 has no handler on EIFR: a one written there set the flag */
static void eifr_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    (void)addr;
    for (int n = 0; n < EXTINT_COUNT; n++) {
        avr_int_vector_t *iv = &m->extint.eint[n].vector;
        if ((v & BIT(n)) && avr_regbit_get(avr, iv->raised)) {
            avr_clear_interrupt(avr, iv);
            avr_regbit_clear(avr, iv->raised);
        }
    }
}

/* simavr 1.6 stores ADCSRA as written: a one written to ADIF (as ADCSRA |= ADSC does on the
   part to clear it) kept it set, and a zero cleared it */
static void adcsra_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    avr_int_vector_t *iv = &m->adc.adc;
    uint8_t mask = (uint8_t)(iv->raised.mask << iv->raised.bit);
    int was = avr_regbit_get(avr, iv->raised);
    int clear = was && (v & mask);
    v = (uint8_t)((v & ~mask) | (was && !clear ? mask : 0));
    orig_write(m, addr, v);
    if (clear)
        avr_clear_interrupt(avr, iv);
}

/* ---- the watchdog ------------------------------------------------------------------------- */
/* 16K << WDP cycles of the 1 MHz watchdog oscillator (the datasheet's typical value at 5 V) */
static uint64_t wdt_period(at90_t *m)
{
    return ((16384ull << m->wdt.wdp) * m->core.frequency) / 1000000ull;
}

static void wdt_reset_run(avr_t *avr)
{
    at90_t *m = AT90(avr);
    avr->run = m->wdt.saved_run;
    avr_reset(avr); /* clears the I/O registers (MCUSR too), resets every module; not RAM */
    avr_regbit_set(avr, avr->reset_flags.wdrf);
    if (m->hooks.event)
        m->hooks.event(m->hooks.ctx, AT90_EVENT_RESET_DONE, avr->pc, avr->cycle, "reset");
}

static avr_cycle_count_t wdt_timeout(avr_t *avr, avr_cycle_count_t when, void *param)
{
    at90_t *m = param;
    if (!m->wdt.enabled)
        return 0;
    m->wdt.resets++;
    int stop = 0;
    if (m->hooks.event)
        stop = m->hooks.event(m->hooks.ctx, AT90_EVENT_WATCHDOG_RESET, avr->pc, when, "watchdog reset");
    if (stop) {
        avr->state = cpu_Stopped; /* keep the state at the timeout for the report */
        return 0;
    }
    /* reset from the run loop, not from inside the cycle-timer pass */
    m->wdt.saved_run = avr->run;
    avr->run = wdt_reset_run;
    return 0;
}

static void wdt_arm(at90_t *m)
{
    avr_t *avr = &m->core;
    if (!m->wdt.enabled) {
        avr_cycle_timer_cancel(avr, wdt_timeout, m);
        return;
    }
    uint64_t due = m->wdt.kick + wdt_period(m);
    avr_cycle_timer_register(avr, due > avr->cycle ? due - avr->cycle : 0, wdt_timeout, m);
}

static void wdt_show(at90_t *m)
{
    wr(&m->core, WDTCR, (uint8_t)((m->wdt.wdce ? BIT(WDCE) : 0) | (m->wdt.enabled ? BIT(WDE) : 0) | m->wdt.wdp));
}

static avr_cycle_count_t wdt_wdce_end(avr_t *avr, avr_cycle_count_t when, void *param)
{
    at90_t *m = param;
    m->wdt.wdce = 0;
    wdt_show(m);
    (void)avr;
    (void)when;
    return 0;
}

static void wdt_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    uint64_t now = avr->cycle;
    uint8_t was = m->wdt.enabled;
    (void)addr;
    if (m->wdt.wdce && now - m->wdt.wdce_cycle <= 4) {
        /* second write of the timed sequence: WDE and WDP as written */
        m->wdt.wdce = 0;
        m->wdt.enabled = (v & BIT(WDE)) != 0;
        m->wdt.wdp = v & 7;
    } else if ((v & BIT(WDCE)) && (v & BIT(WDE))) {
        m->wdt.wdce = 1; /* opens the four-cycle window; WDE written 1 enables */
        m->wdt.wdce_cycle = now;
        m->wdt.enabled = 1;
        avr_cycle_timer_register(avr, 4, wdt_wdce_end, m);
    } else if (v & BIT(WDE)) {
        m->wdt.enabled = 1; /* safety level 1: enabling needs no sequence; WDP does */
    }
    if (m->wdt.enabled && !was)
        m->wdt.kick = now; /* the counter starts from zero */
    wdt_show(m);
    wdt_arm(m);
}

static int wdt_ioctl(avr_io_t *io, uint32_t ctl, void *io_param)
{
    at90_t *m = (at90_t *)((char *)io - offsetof(at90_t, wdt_io));
    (void)io_param;
    if (ctl != AVR_IOCTL_WATCHDOG_RESET)
        return -1;
    if (m->wdt.enabled) { /* WDR */
        m->wdt.kick = m->core.cycle;
        wdt_arm(m);
    }
    return 0;
}

uint32_t at90can128_watchdog_resets(avr_t *avr) { return AT90(avr)->wdt.resets; }

void at90can128_reset_now(avr_t *avr)
{
    avr_reset(avr); /* what a watchdog timeout does (wdt_reset_run), at once and not counted */
    avr_regbit_set(avr, avr->reset_flags.wdrf);
    at90_t *m = AT90(avr);
    if (m->hooks.event)
        m->hooks.event(m->hooks.ctx, AT90_EVENT_RESET_DONE, avr->pc, avr->cycle, "reset");
}

void at90can128_uart_rx_flush(avr_t *avr, int n)
{
    if (n < 0 || n >= N_UART)
        return;
    struct at90_uart *s = &AT90(avr)->us[n];
    s->rxq_count = 0;
    s->rx_flying = 0;
    s->rx_line_free = avr->cycle;
}
uint64_t at90can128_watchdog_period(avr_t *avr)
{
    at90_t *m = AT90(avr);
    return m->wdt.enabled ? wdt_period(m) : 0;
}

/* ---- EEPROM: the 8.5 ms programming time -------------------------------------------------- */
static uint64_t ee_write_cycles(at90_t *m)
{
    return (67584ull * m->core.frequency) / 8000000ull; /* 67,584 cycles of the 8 MHz RC osc */
}

static avr_cycle_count_t ee_mwe_end(avr_t *avr, avr_cycle_count_t when, void *param)
{
    (void)param;
    (void)when;
    wr(avr, EECR, rd(avr, EECR) & (uint8_t)~BIT(EEMWE));
    return 0;
}

static avr_cycle_count_t ee_write_done(avr_t *avr, avr_cycle_count_t when, void *param)
{
    at90_t *m = param;
    (void)when;
    m->ee.busy = 0;
    wr(avr, EECR, rd(avr, EECR) & (uint8_t)~BIT(EEWE));
    avr_raise_interrupt(avr, &m->eeprom.ready);
    return 0;
}

static void ee_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    avr_eeprom_t *p = &m->eeprom;
    uint64_t now = avr->cycle;
    uint8_t old = rd(avr, EECR);
    int mwe_open = (old & BIT(EEMWE)) && now - m->ee.mwe_cycle <= 4;
    uint8_t nv = (uint8_t)((v & BIT(EERIE)) | (old & (BIT(EEMWE) | BIT(EEWE))));
    (void)addr;
    if ((v & BIT(EEMWE)) && !(old & BIT(EEMWE))) {
        nv |= BIT(EEMWE);
        m->ee.mwe_cycle = now;
        avr_cycle_timer_register(avr, 4, ee_mwe_end, m);
    }
    if (!m->ee.busy) { /* while a write runs, EEAR/EEDR cannot be used */
        uint16_t a = (uint16_t)(((rd(avr, EEARH) << 8) | rd(avr, EEARL)) & (p->size - 1));
        if ((v & BIT(EEWE)) && mwe_open) {
            p->eeprom[a] = rd(avr, EEDR);
            m->ee.busy = 1;
            nv |= BIT(EEWE);
            nv &= (uint8_t)~BIT(EEMWE);
            avr_cycle_timer_cancel(avr, ee_mwe_end, m);
            avr_cycle_timer_register(avr, ee_write_cycles(m), ee_write_done, m);
        } else if (v & BIT(EERE)) {
            wr(avr, EEDR, p->eeprom[a]);
        }
    }
    wr(avr, EECR, nv);
    if ((nv & BIT(EERIE)) && !(old & BIT(EERIE)) && !m->ee.busy)
        avr_raise_interrupt(avr, &p->ready); /* EE_READY is a level: ready now */
}

/* ---- SPI: the transfer time from SPR1:0 and SPI2X (simavr uses 100 us) --------------------
 * A master transfer takes 8 SCK periods (datasheet §18.5: SCK = f/4, 16, 64, 128 from SPR1:0,
 * doubled by SPI2X). At its end simavr's completion callback sets SPIF and raises
 * SPI_IRQ_OUTPUT with the byte sent; a slave (emulator/spi_bus.c) answers from that notify by
 * raising SPI_IRQ_INPUT, so the byte it shifted out arrives at the same cycle, the transfer's end.
 * simavr 1.6 sets SPIF whenever SPI_IRQ_INPUT is raised: an answer that arrived while the
 * transfer is still shifting would set SPIF early. Such answers are counted (an error in the
 * slave: at90can128_spi_early_answers) and noted as the core's last error.
 * simavr 1.6 also returns 0 for a second read of SPDR (it empties its input register); the part
 * keeps the received byte in its receive buffer until the next transfer ends (§18.5.3): SPDR reads
 * return the byte last received. */
static avr_cycle_count_t spi_done(avr_t *avr, avr_cycle_count_t when, void *param)
{
    at90_t *m = param;
    m->spim.busy = 0;
    m->spim.end = when;
    if (m->spi_raise)
        m->spi_raise(avr, when, &m->spi); /* SPIF, and SPI_IRQ_OUTPUT: the slave answers now */
    return 0;
}

static void spi_data_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    orig_write(m, addr, v);
    if (!avr_regbit_get(avr, m->spi.mstr))
        return; /* slave: clocked by the master */
    if (!m->spi_raise)
        m->spi_raise = find_timer(avr, &m->spi, 0);
    if (!m->spi_raise)
        return;
    avr_cycle_timer_cancel(avr, m->spi_raise, &m->spi); /* simavr's 100 us: replaced by ours */
    static const uint16_t div[4] = {4, 16, 64, 128};
    uint8_t spcr = rd(avr, SPCR);
    uint32_t d = div[spcr & 3];
    if (rd(avr, SPSR) & BIT(SPI2X))
        d /= 2;
    m->spim.busy = 1;
    m->spim.start = avr->cycle;
    avr_cycle_timer_register(avr, 8 * d, spi_done, m);
}

static uint8_t spi_data_read(avr_t *avr, avr_io_addr_t addr, void *param)
{
    at90_t *m = param;
    (void)orig_read(m, addr); /* simavr clears SPIF on an SPDR read */
    (void)avr;
    return m->spim.rx;
}

static void spi_input_notify(avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    at90_t *m = param;
    avr_t *avr = &m->core;
    m->spim.rx = (uint8_t)value;
    if (m->spim.busy) {
        m->spim.early++;
        snprintf(m->last_error, sizeof m->last_error,
                 "SPI: a slave answered at cycle %llu, before the transfer's end (SPIF early)",
                 (unsigned long long)avr->cycle);
    }
}

/* ---- the CAN controller stub -------------------------------------------------------------- */
static struct at90_mob *can_mob(at90_t *m) { return &m->can.mob[rd(&m->core, CANPAGE) >> 4]; }

static uint16_t can_sit(at90_t *m)
{
    avr_t *avr = &m->core;
    uint16_t ie = (uint16_t)(rd(avr, CANIE2) | (rd(avr, CANIE1) << 8));
    uint16_t sit = 0;
    for (int i = 0; i < N_MOB; i++)
        if ((m->can.mob[i].stmob & 0x7F) && (ie & (1u << i)))
            sit |= (uint16_t)(1u << i);
    return sit;
}

static void can_tx_done(at90_t *m, int i)
{
    avr_t *avr = &m->core;
    struct at90_mob *mob = &m->can.mob[i];
    mob->stmob |= BIT(TXOK);
    mob->enabled = 0;
    uint16_t tim = (uint16_t)((avr->cycle - m->can.enable_cycle) / (8u * (rd(avr, CANTCON) + 1u)));
    mob->stm[0] = (uint8_t)tim;
    mob->stm[1] = (uint8_t)(tim >> 8);
    uint8_t gie = rd(avr, CANGIE);
    if ((gie & BIT(ENIT)) && (gie & BIT(ENTX)) && (can_sit(m) & (1u << i)))
        avr_raise_interrupt(avr, &m->can_it);
}

static int can_enabled(at90_t *m) { return (rd(&m->core, CANGSTA) & BIT(ENFG)) != 0; }

static void can_start_pending(at90_t *m)
{
    for (int i = 0; i < N_MOB; i++) {
        struct at90_mob *mob = &m->can.mob[i];
        if (mob->enabled && (mob->cdmob >> 6) == 1)
            can_tx_done(m, i);
    }
}

static void can_reset_regs(at90_t *m)
{
    avr_t *avr = &m->core;
    for (uint16_t a = CANGCON; a <= CANMSG; a++)
        avr->data[a] = 0;
    avr->data[CANHPMOB] = 0xF0;
    for (int i = 0; i <= N_MOB; i++)
        m->can.mob[i].enabled = 0;
}

static void can_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    at90_t *m = param;
    struct at90_mob *mob = can_mob(m);
    switch (addr) {
    case CANGCON:
        if (v & BIT(SWRES)) { /* software reset: the general registers; SWRES clears itself */
            can_reset_regs(m);
            return;
        }
        wr(avr, CANGCON, v);
        if (v & BIT(ABRQ))
            for (int i = 0; i < N_MOB; i++)
                m->can.mob[i].enabled = 0;
        if ((v & BIT(ENASTB)) && !can_enabled(m)) { /* no bus to synchronise on: enabled now */
            wr(avr, CANGSTA, rd(avr, CANGSTA) | BIT(ENFG));
            m->can.enable_cycle = avr->cycle;
            can_start_pending(m);
        } else if (!(v & BIT(ENASTB))) {
            wr(avr, CANGSTA, rd(avr, CANGSTA) & (uint8_t)~BIT(ENFG));
        }
        return;
    case CANGIT: /* write one to clear; CANIT is read only */
        wr(avr, CANGIT, rd(avr, CANGIT) & (uint8_t)~(v & 0x7F));
        return;
    case CANGSTA: case CANEN2: case CANEN1: case CANSIT2: case CANSIT1:
    case CANTIML: case CANTIMH: case CANTTCL: case CANTTCH: case CANTEC: case CANREC:
        return; /* read only */
    case CANHPMOB: /* CGP3:0 are general purpose */
        wr(avr, CANHPMOB, (uint8_t)((rd(avr, CANHPMOB) & 0xF0) | (v & 0x0F)));
        return;
    case CANSTMOB: mob->stmob = v; return;
    case CANCDMOB: {
        int was = mob->cdmob >> 6;
        mob->cdmob = v;
        int conmob = v >> 6;
        mob->enabled = conmob != 0;
        if (conmob == 1 && was != 1 && can_enabled(m) && mob != &m->can.mob[N_MOB])
            can_tx_done(m, (int)(mob - m->can.mob));
        return;
    }
    case CANIDT4: case CANIDT3: case CANIDT2: case CANIDT1: mob->idt[addr - CANIDT4] = v; return;
    case CANIDM4: case CANIDM3: case CANIDM2: case CANIDM1: mob->idm[addr - CANIDM4] = v; return;
    case CANSTML: case CANSTMH: return; /* time stamp: read only */
    case CANMSG: {
        uint8_t page = rd(avr, CANPAGE);
        mob->msg[page & 7] = v;
        if (!(page & BIT(AINC))) /* AINC = 0: the index auto-increments */
            avr->data[CANPAGE] = (uint8_t)((page & 0xF8) | ((page + 1) & 7));
        return;
    }
    default:
        wr(avr, addr, v);
    }
}

static uint8_t can_read(avr_t *avr, avr_io_addr_t addr, void *param)
{
    at90_t *m = param;
    struct at90_mob *mob = can_mob(m);
    switch (addr) {
    case CANGIT: {
        uint8_t v = rd(avr, CANGIT) & 0x7F;
        return can_sit(m) ? (uint8_t)(v | BIT(CANIT)) : v;
    }
    case CANEN2: case CANEN1: {
        uint16_t en = 0;
        for (int i = 0; i < N_MOB; i++)
            if (m->can.mob[i].enabled)
                en |= (uint16_t)(1u << i);
        return addr == CANEN2 ? (uint8_t)en : (uint8_t)(en >> 8);
    }
    case CANSIT2: return (uint8_t)can_sit(m);
    case CANSIT1: return (uint8_t)(can_sit(m) >> 8);
    case CANHPMOB: {
        uint16_t sit = can_sit(m);
        uint8_t hp = 0xF;
        for (int i = 0; i < N_MOB; i++)
            if (sit & (1u << i)) {
                hp = (uint8_t)i;
                break;
            }
        return (uint8_t)((hp << 4) | (rd(avr, CANHPMOB) & 0x0F));
    }
    case CANTIML: case CANTIMH: {
        if (addr == CANTIMH)
            return m->can.tim_h;
        uint16_t t = 0;
        if (can_enabled(m))
            t = (uint16_t)((avr->cycle - m->can.enable_cycle) / (8u * (rd(avr, CANTCON) + 1u)));
        m->can.tim_h = (uint8_t)(t >> 8);
        return (uint8_t)t;
    }
    case CANSTMOB: return mob->stmob;
    case CANCDMOB: return mob->cdmob;
    case CANIDT4: case CANIDT3: case CANIDT2: case CANIDT1: return mob->idt[addr - CANIDT4];
    case CANIDM4: case CANIDM3: case CANIDM2: case CANIDM1: return mob->idm[addr - CANIDM4];
    case CANSTML: return mob->stm[0];
    case CANSTMH: return mob->stm[1];
    case CANMSG: {
        uint8_t page = rd(avr, CANPAGE);
        uint8_t v = mob->msg[page & 7];
        if (!(page & BIT(AINC)))
            avr->data[CANPAGE] = (uint8_t)((page & 0xF8) | ((page + 1) & 7));
        return v;
    }
    default:
        return rd(avr, addr);
    }
}

/* ---- init and reset ----------------------------------------------------------------------- */
static void at90_fixup_reset(avr_io_t *io)
{
    at90_t *m = (at90_t *)((char *)io - offsetof(at90_t, fixup));
    avr_t *avr = &m->core;
    m->spim.busy = 0; /* avr_reset dropped the transfer's timer; SPDR resets to 0 */
    m->spim.rx = 0;
    /* level-triggered INTn pins are not polled every cycle (OC3B/C share PE4/5 with INT4/5) */
    for (uint8_t n = 0; n < 8; n++)
        avr_extint_set_strict_lvl_trig(avr, n, 0);
    for (int n = 0; n < N_UART; n++) {
        struct at90_uart *s = &m->us[n];
        /* simavr sets TXEN at reset "to allow printf"; UCSRnB resets to 0 on the part */
        avr_regbit_clear(avr, s->u->txen);
        s->tx_shift_busy = s->tx_buf_full = 0;
        s->rx_flying = 0; /* a byte on the line during the reset is lost */
        s->rx_shift_full = 0;
        s->rx_line_free = avr->cycle;
        uart_refresh(m, s);
        uart_rx_arm(m, s); /* avr_reset dropped every cycle timer */
    }
    for (int n = 0; n < N_TIMER; n++) {
        struct at90_timer *tm = &m->ts[n];
        /* simavr keeps a stopped timer's last clock and mode across avr_reset */
        tm->t->cs_div_value = 0;
        tm->t->tov_cycles = 0;
        tm->t->mode = (avr_timer_wgm_t){0};
        tm->t->wgm_op_mode_kind = 0;
        for (int c = 0; c < AVR_TIMER_COMP_COUNT; c++)
            tm->t->comp[c].comp_cycles = 0;
        tm->temp = 0;
        for (int c = 0; c < AVR_TIMER_COMP_COUNT; c++)
            tm->ocr[c].pending = 0;
        tm->start_cycle = 0; /* the start of this boot's timer: a reset stopped it */
    }
    for (int i = 0; i < N_OC; i++) { /* DDR is 0 after a reset: every pin is released */
        m->oc[i].oc = 0;
        oc_update(m, &m->oc[i], 0, 0, avr->cycle);
    }
    m->wdt.enabled = m->wdt.wdce = 0; /* WDTCR resets to 0: no re-arm after a watchdog reset */
    m->wdt.wdp = 0;
    m->ee.busy = 0;
    can_reset_regs(m);
    memset(m->can.mob, 0, sizeof m->can.mob);
}

static void at90_init(avr_t *avr)
{
    at90_t *m = AT90(avr);

    m->fixup = (avr_io_t){.kind = "at90can128", .reset = at90_fixup_reset};
    avr_register_io(avr, &m->fixup);
    m->wdt_io = (avr_io_t){.kind = "watchdog", .ioctl = wdt_ioctl};
    avr_register_io(avr, &m->wdt_io);

    /* ADMUX MUX4:0 (datasheet "Input Channel and Gain Selections") */
    for (int i = 0; i < 8; i++)
        m->adc.muxmode[i] = (avr_adc_mux_t)AVR_ADC_SINGLE(i);
    static const uint8_t dpos[8] = {0, 1, 0, 1, 2, 3, 2, 3}, dneg[8] = {0, 0, 0, 0, 2, 2, 2, 2};
    static const uint8_t dgain[8] = {10, 10, 200, 200, 10, 10, 200, 200};
    for (int i = 0; i < 8; i++)
        m->adc.muxmode[8 + i] = (avr_adc_mux_t)AVR_ADC_DIFF(dpos[i], dneg[i], dgain[i]);
    for (int i = 0; i < 8; i++)
        m->adc.muxmode[16 + i] = (avr_adc_mux_t)AVR_ADC_DIFF(i, 1, 1);
    for (int i = 0; i < 6; i++)
        m->adc.muxmode[24 + i] = (avr_adc_mux_t)AVR_ADC_DIFF(i, 2, 1);
    m->adc.muxmode[30] = (avr_adc_mux_t)AVR_ADC_REF(1100); /* VBG 1.1 V */
    m->adc.muxmode[31] = (avr_adc_mux_t)AVR_ADC_REF(0);    /* GND */

    avr_eeprom_init(avr, &m->eeprom);
    avr_flash_init(avr, &m->selfprog);
    avr_extint_init(avr, &m->extint);
    avr_ioport_init(avr, &m->porta);
    avr_ioport_init(avr, &m->portb);
    avr_ioport_init(avr, &m->portc);
    avr_ioport_init(avr, &m->portd);
    avr_ioport_init(avr, &m->porte);
    avr_ioport_init(avr, &m->portf);
    avr_ioport_init(avr, &m->portg);
    avr_uart_init(avr, &m->uart0);
    avr_uart_init(avr, &m->uart1);
    avr_acomp_init(avr, &m->acomp);
    avr_adc_init(avr, &m->adc);
    avr_timer_init(avr, &m->timer0);
    avr_timer_init(avr, &m->timer1);
    avr_timer_init(avr, &m->timer2);
    avr_timer_init(avr, &m->timer3);
    avr_spi_init(avr, &m->spi);
    avr_twi_init(avr, &m->twi);
    avr_register_vector(avr, &m->can_it);
    avr_register_vector(avr, &m->can_ovr);

    /* USARTs */
    avr_uart_t *u[N_UART] = {&m->uart0, &m->uart1};
    const uint16_t regs[N_UART][6] = {{UDR0, UCSR0A, UCSR0B, UCSR0C, UBRR0L, UBRR0H},
                                      {UDR1, UCSR1A, UCSR1B, UCSR1C, UBRR1L, UBRR1H}};
    for (int n = 0; n < N_UART; n++) {
        struct at90_uart *s = &m->us[n];
        *s = (struct at90_uart){.m = m, .u = u[n], .n = n, .r_udr = regs[n][0], .r_ucsra = regs[n][1],
                                .r_ucsrb = regs[n][2], .r_ucsrc = regs[n][3], .r_ubrrl = regs[n][4],
                                .r_ubrrh = regs[n][5]};
        wrap_write(m, s->r_udr, uart_udr_write);
        wrap_read(m, s->r_udr, uart_udr_read);
        for (int k = 1; k < 6; k++)
            wrap_write(m, regs[n][k], uart_ctrl_write);
    }

    /* timers */
    avr_timer_t *t[N_TIMER] = {&m->timer0, &m->timer1, &m->timer2, &m->timer3};
    for (int n = 0; n < N_TIMER; n++) {
        struct at90_timer *tm = &m->ts[n];
        int is16 = (n == 1 || n == 3);
        *tm = (struct at90_timer){.m = m, .t = t[n], .n = n, .is16 = is16, .ncomp = is16 ? 3 : 1};
        tm->r_ctrl_a = t[n]->wgm[0].reg;
        tm->r_ctrl_b = t[n]->cs[0].reg;
        tm->r_icrl = t[n]->r_icr;
        tm->r_icrh = t[n]->r_icrh;
        for (int c = 0; c < tm->ncomp; c++) {
            wrap_write(m, t[n]->comp[c].r_ocr, ocr_write);
            avr_register_io_read(avr, t[n]->comp[c].r_ocr, ocr_read, m);
            if (is16) {
                wrap_write(m, t[n]->comp[c].r_ocrh, ocr_write);
                avr_register_io_read(avr, t[n]->comp[c].r_ocrh, ocr_read, m);
            }
        }
        if (is16) {
            wrap_write(m, tm->r_icrl, icr_write);
            wrap_write(m, tm->r_icrh, icr_write);
        }
        wrap_write(m, tm->r_ctrl_a, timer_ctrl_write);
        if (tm->r_ctrl_b != tm->r_ctrl_a)
            wrap_write(m, tm->r_ctrl_b, timer_ctrl_write);
    }
    /* output-compare pins */
    static const struct { uint8_t timer, comp; char port; uint8_t bit; } ocs[N_OC] = {
        {0, 0, 'B', PB7}, {1, 0, 'B', PB5}, {1, 1, 'B', PB6}, {1, 2, 'B', PB7},
        {2, 0, 'B', PB4}, {3, 0, 'E', PE3}, {3, 1, 'E', PE4}, {3, 2, 'E', PE5},
    };
    for (int i = 0; i < N_OC; i++) {
        struct at90_oc *o = &m->oc[i];
        avr_ioport_t *p = ocs[i].port == 'B' ? &m->portb : &m->porte;
        *o = (struct at90_oc){.m = m, .timer = ocs[i].timer, .comp = ocs[i].comp, .bit = ocs[i].bit,
                              .r_port = p->r_port, .r_ddr = p->r_ddr};
        avr_irq_register_notify(t[o->timer]->io.irq + TIMER_IRQ_OUT_COMP + o->comp, oc_notify, o);
    }
    avr_irq_register_notify(m->portb.io.irq + IOPORT_IRQ_DIRECTION_ALL, oc_ddr_notify, m);
    avr_irq_register_notify(m->porte.io.irq + IOPORT_IRQ_DIRECTION_ALL, oc_ddr_notify, m);
    avr_irq_register_notify(m->portb.io.irq + IOPORT_IRQ_REG_PORT, oc_portreg_notify, m);
    avr_irq_register_notify(m->porte.io.irq + IOPORT_IRQ_REG_PORT, oc_portreg_notify, m);

    /* interrupt flags */
    for (int n = 0; n < N_TIMER; n++) {
        uint16_t a = t[n]->overflow.raised.reg;
        m->core.io[AVR_DATA_TO_IO(a)].w.c = tifr_write; /* replaces simavr's handler */
        m->core.io[AVR_DATA_TO_IO(a)].w.param = m;
    }
    avr_register_io_write(avr, EIFR, eifr_write, m);
    wrap_write(m, ADCSRA, adcsra_write);

    /* watchdog, EEPROM, SPI, CAN */
    avr_register_io_write(avr, WDTCR, wdt_write, m);
    wrap_write(m, EECR, ee_write); /* replaces simavr's EEPROM control handler */
    m->orig_w[AVR_DATA_TO_IO(EECR)].c = NULL;
    wrap_write(m, SPDR, spi_data_write);
    wrap_read(m, SPDR, spi_data_read);
    avr_irq_register_notify(m->spi.io.irq + SPI_IRQ_INPUT, spi_input_notify, m);
    for (uint16_t a = CANGCON; a <= CANMSG; a++) {
        if (a == CANGIE || a == CANIE2 || a == CANIE1 || a == CANBT1 || a == CANBT2 || a == CANBT3 ||
            a == CANTCON || a == CANPAGE)
            continue; /* plain read/write registers */
        avr_register_io_write(avr, a, can_write, m);
        avr_register_io_read(avr, a, can_read, m);
    }
}

void at90can128_install_logger(void) { avr_global_logger_set(at90_logger); }

avr_t *at90can128_new(uint32_t f_cpu)
{
    at90can128_install_logger();
    avr_t *avr = avr_core_allocate(&at90_template.core, sizeof(at90_t));
    if (!avr)
        return NULL;
    avr_init(avr); /* init() registers the modules, then resets */
    avr->frequency = f_cpu ? f_cpu : 16000000u;
    avr->sleep = at90_sleep;
    avr->gdb_port = 0;
    avr->log = LOG_WARNING;
    for (int n = 0; n < N_UART; n++) {
        uint32_t flags = 0; /* no stdio echo, no usleep when polling UCSRnA */
        avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0' + n), &flags);
    }
    /* reset again at the real frequency (avr_init resets at its default 1 MHz) */
    avr_reset(avr);
    avr_regbit_set(avr, avr->reset_flags.porf);
    AT90(avr)->sleep_cycles = 0;
    return avr;
}

void at90can128_free(avr_t *avr)
{
    if (!avr)
        return;
    at90_t *m = AT90(avr);
    avr_terminate(avr);
    for (int n = 0; n < N_UART; n++) {
        free(m->us[n].rxq_byte);
        free(m->us[n].rxq_start);
    }
    free(m);
}

void at90can128_set_hooks(avr_t *avr, const at90can128_hooks_t *hooks)
{
    AT90(avr)->hooks = hooks ? *hooks : (at90can128_hooks_t){0};
}

avr_uart_t *at90can128_uart(avr_t *avr, int n)
{
    return n == 0 ? &AT90(avr)->uart0 : n == 1 ? &AT90(avr)->uart1 : NULL;
}

avr_timer_t *at90can128_timer(avr_t *avr, int n)
{
    return (n >= 0 && n < N_TIMER) ? AT90(avr)->ts[n].t : NULL;
}

avr_adc_t *at90can128_adc(avr_t *avr) { return &AT90(avr)->adc; }
uint64_t at90can128_sleep_cycles(avr_t *avr) { return AT90(avr)->sleep_cycles; }
const char *at90can128_last_error(avr_t *avr) { return AT90(avr)->last_error; }
uint32_t at90can128_spi_early_answers(avr_t *avr) { return AT90(avr)->spim.early; }
void at90can128_spi_last_transfer(avr_t *avr, uint64_t *start_cycle, uint64_t *end_cycle)
{
    *start_cycle = AT90(avr)->spim.start;
    *end_cycle = AT90(avr)->spim.end;
}
