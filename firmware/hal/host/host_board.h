/* The simulated board behind both host HALs (the lockstep process and the in-process
 * library): ADC values, UART rings and the TX shifter, all in simulated time. One
 * implementation, so both backends fly bit for bit the same. */
#ifndef HOST_BOARD_H
#define HOST_BOARD_H

#include <stdint.h>
#include "protocol/lockstep.h"
#include "hal/sim/lockstep_hello.h"

#define HOST_ADC_CHANNELS 8

/* A new board from HELLO's settings: the baud, the modes, which board it is (its parts). */
void host_board_configure(const lockstep_hello_t *hello);
/* A new simulated time with what its sensors give (NULL: all zero) and the received bytes
 * (returns bytes accepted). */
uint16_t host_board_input(uint64_t time_us, const lockstep_sense_t *sense, const uint8_t *rx, uint16_t n);
/* After the firmware ran: the bytes the UART has shifted out by now (at most max), and the
 * firmware's wake-up time widened to 64 bits. Bytes still in the shifter wait for the next
 * exchange (at most one control period): the link re-times them at the baud anyway. */
uint16_t host_board_output(uint32_t app_wake_us, uint8_t *tx, uint16_t max, uint64_t *wake_us);
/* The EEPROM (the AT90CAN128's 4 KB): erased (0xFF) by host_board_configure; then these, before
 * the firmware starts. _load writes bytes into it (the HELLO's params= block). _file loads an image
 * of exactly HOST_EEPROM_BYTES if the file exists and writes the whole image back to it after every
 * byte the firmware writes; it returns 0, or -1 with a reason in why (a file of another size, a
 * read that failed). */
#define HOST_EEPROM_BYTES 4096
void host_board_eeprom_load(uint16_t addr, const uint8_t *data, uint16_t n);
int host_board_eeprom_file(const char *path, char *why, unsigned why_len);
/* A reset of the board at time_us, the firmware's clock 0 there (the caller runs app_init next):
 * the UART's contents, what was on its lines and the PWM outputs are gone; the EEPROM, the baud
 * and the modes stay. The SIL's reset (lockstep REBOOT, fw_reboot) and the end of hal_reboot's
 * watchdog wait both come here. */
void host_board_restart(uint64_t time_us);
/* hal_reboot was called: the firmware waits for the watchdog (the board answers without it). */
uint8_t host_board_rebooting(void);
/* While rebooting: the time the firmware starts again (the first control tick at or after the
 * watchdog's reset) once time_us has reached it, else 0. */
uint64_t host_board_boot_due(uint64_t time_us);
uint64_t host_board_time(void);
/* What the board drives now: the PWM frame's pulses, the parts' configuration. */
void host_board_out(lockstep_out_t *out);

#endif
