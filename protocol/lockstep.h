/* The lockstep protocol's constants: see protocol/lockstep.md (the one definition). */
#ifndef LOCKSTEP_H
#define LOCKSTEP_H

#define LOCKSTEP_MAGIC 0x534C5848UL
#define LOCKSTEP_VERSION 1
#define LOCKSTEP_HELLO 1
#define LOCKSTEP_STEP 2
#define LOCKSTEP_BYE 3
#define LOCKSTEP_HELLO_ACK 0x81
#define LOCKSTEP_STEP_ACK 0x82
#define LOCKSTEP_ERROR 0x8F
#define LOCKSTEP_ADC_CHANNELS 8
#define LOCKSTEP_MAX_BYTES 1024
#define LOCKSTEP_REQ_HEADER 38
#define LOCKSTEP_REPLY_HEADER 42
#define LOCKSTEP_EXIT_VERSION 2
#define LOCKSTEP_EXIT_SEQUENCE 3
#define LOCKSTEP_EXIT_IO 4

#endif
