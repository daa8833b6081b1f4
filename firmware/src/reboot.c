#include "reboot.h"
#include "hal/hal.h"
#include "mavlink_cfg.h"
#include "params.h"
#include "statustext.h"

/* What the UART may still hold when the ACK has been handed to it: the 255-byte TX ring and the
 * byte in UDR (hal/avr/uart_avr.c; the host boards model the same ring) */
#define REBOOT_DRAIN_BYTES 256UL
#define TICKS_PER_S (1000000UL / FW_CONTROL_DT_US)

uint8_t reboot_request(fc_t *fc, float action, float conditions, uint8_t target_component)
{
    if (target_component != 0 && target_component != FC_COMPID) return MAV_RESULT_DENIED; /* not ours */
    if (fc->phase != PHASE_LOCKED && conditions != REBOOT_FORCE_CODE) {
        status_post(fc, EV_REBOOT_REFUSED, 0);
        return MAV_RESULT_DENIED; /* a lone command must not stop the motors */
    }
    if (action != 1.0f) return MAV_RESULT_UNSUPPORTED;
    if (!fc->reboot_pending) {
        /* 10 bits a byte at the UART's real rate, whole ticks, and one to spare: once, so the
         * 32-bit divide (~600 cycles on the AVR) is no tick's burden */
        uint32_t baud = hal_uart_baud();
        fc->reboot_wait = (uint16_t)((REBOOT_DRAIN_BYTES * 10UL * TICKS_PER_S + baud - 1UL) / baud + 1UL);
        fc->reboot_pending = 1;
    }
    return MAV_RESULT_ACCEPTED;
}

uint8_t reboot_due(fc_t *fc)
{
    if (!fc->reboot_pending || fc->ack_pending) return 0; /* the ACK goes out first */
    if (params_writing()) return 0; /* ...and a set's write-back ends (a torn block would lose every parameter) */
    if (fc->reboot_wait) {
        fc->reboot_wait--;
        return 0;
    }
    return 1;
}
