# The libFuzzer harness over the firmware's whole input path (fuzz_input.c says what it
# checks). Standalone: make -C firmware/fuzz
#   make            ../build/fuzz/fuzz_input           the harness (libFuzzer + ASan + UBSan)
#   make selftest   ../build/fuzz/fuzz_input_selftest  a harness that forbids valid unlocks
#                                                      (proves the invariants can fire)
#   make corpus     regenerate corpus/ with make_corpus.py
#   make EXTRA=-DHEXSIL_FUZZ_ARMING_RULES=0            without the in-flight lock rule
# The firmware is compiled from source as the library build does (src/ but main.c, the host
# board, the library's HAL), with firmware/Makefile's include paths and warnings (-Werror).
#
# Comparison tracing (libFuzzer's value profile, part of -fsanitize=fuzzer) is kept where
# compared values steer the input path: the parser and its frames (link.c), the keypad
# (input.c), the arming and failsafe rules, the touchdown and crash detectors and the harness. It is
# off in the arithmetic and output code (attitude, fixed-point math, mixer, telemetry, the
# control tick, the host board), whose loops and CORDIC spent 3/4 of the time tracing
# compares that steer nothing (5x the executions). Edge coverage, ASan and UBSan stay on
# everywhere.

FW := ..
B  ?= $(FW)/build/fuzz
O  := $(B)/obj

CLANG  ?= clang
PYTHON ?= $(FW)/../.venv/bin/python

CMP_NAMES := link input arming failsafe touchdown crash
SRC_ALL   := $(filter-out $(FW)/src/main.c,$(wildcard $(FW)/src/*.c))
SRC_CMP   := $(filter $(addprefix $(FW)/src/,$(addsuffix .c,$(CMP_NAMES))),$(SRC_ALL))
SRC_PLAIN := $(filter-out $(SRC_CMP),$(SRC_ALL))
OBJ_CMP   := $(patsubst $(FW)/src/%.c,$(O)/src_%.o,$(SRC_CMP))
OBJ_PLAIN := $(patsubst $(FW)/src/%.c,$(O)/src_%.o,$(SRC_PLAIN)) $(O)/host_board.o $(O)/hal_lib.o $(O)/lockstep_hello.o \
             $(O)/spi_host.o $(O)/gps_host.o $(O)/spi_parts.o $(O)/mpu6000_model.o $(O)/ms5611_model.o $(O)/ublox_model.o
FW_OBJ    := $(OBJ_CMP) $(OBJ_PLAIN)

HDRS := $(wildcard $(FW)/src/*.h $(FW)/common/*.h $(FW)/common/generated/*.h $(FW)/hal/*.h $(FW)/hal/*/*.h \
          $(FW)/../protocol/generated/c/*.h $(FW)/../protocol/generated/c/hexsil/*.h)

# as firmware/Makefile, from this directory
INCLUDES := -I$(FW) -I$(FW)/src -I$(FW)/common -I$(FW)/.. -isystem $(FW)/../protocol/generated/c
WARN     := -Wall -Wextra -Werror -Wshadow -Wpointer-arith -Wstrict-prototypes -Wmissing-prototypes -Wundef
SAN      := -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
CFLAGS_FUZZ := -O1 -g -std=c11 -D_GNU_SOURCE $(SAN) $(WARN) $(INCLUDES)
NO_CMP   := -fno-sanitize-coverage=trace-cmp

.PHONY: all selftest corpus clean gps
all: $(B)/fuzz_input $(B)/fuzz_gps
selftest: $(B)/fuzz_input_selftest
gps: $(B)/fuzz_gps

# The GPS's input path (fuzz_gps.c): the gyro board's driver alone, with its HAL in the harness
$(B)/fuzz_gps: fuzz_gps.c $(FW)/src/gps.c $(HDRS) Makefile
	@mkdir -p $(B)
	$(CLANG) $(CFLAGS_FUZZ) -DFW_BOARD_HEADER='"generated/fw_board_gyro.h"' -o $@ fuzz_gps.c $(FW)/src/gps.c

$(OBJ_CMP): $(O)/src_%.o: $(FW)/src/%.c $(HDRS) Makefile
	@mkdir -p $(O)
	$(CLANG) $(CFLAGS_FUZZ) -c -o $@ $<

$(O)/src_%.o: $(FW)/src/%.c $(HDRS) Makefile
	@mkdir -p $(O)
	$(CLANG) $(CFLAGS_FUZZ) $(NO_CMP) -c -o $@ $<

$(O)/host_board.o: $(FW)/hal/host/host_board.c $(HDRS) Makefile
	@mkdir -p $(O)
	$(CLANG) $(CFLAGS_FUZZ) $(NO_CMP) -c -o $@ $<

$(O)/lockstep_hello.o $(O)/spi_parts.o $(O)/mpu6000_model.o $(O)/ms5611_model.o $(O)/ublox_model.o: $(O)/%.o: $(FW)/hal/sim/%.c $(HDRS) Makefile
	@mkdir -p $(O)
	$(CLANG) $(CFLAGS_FUZZ) $(NO_CMP) -c -o $@ $<

$(O)/spi_host.o $(O)/gps_host.o: $(O)/%.o: $(FW)/hal/host/%.c $(HDRS) Makefile
	@mkdir -p $(O)
	$(CLANG) $(CFLAGS_FUZZ) $(NO_CMP) -c -o $@ $<

$(O)/hal_lib.o: $(FW)/hal/lib/hal_lib.c $(HDRS) Makefile
	@mkdir -p $(O)
	$(CLANG) $(CFLAGS_FUZZ) $(NO_CMP) -c -o $@ $<

# the harness is rebuilt whenever EXTRA might have changed: it is one file, a second
$(B)/fuzz_input: fuzz_input.c $(FW_OBJ) $(HDRS) Makefile
	$(CLANG) $(CFLAGS_FUZZ) $(EXTRA) -o $@ fuzz_input.c $(FW_OBJ) -lm

$(B)/fuzz_input_selftest: fuzz_input.c $(FW_OBJ) $(HDRS) Makefile
	$(CLANG) $(CFLAGS_FUZZ) $(EXTRA) -DHEXSIL_FUZZ_SELFTEST -o $@ fuzz_input.c $(FW_OBJ) -lm

corpus:
	$(PYTHON) make_corpus.py

clean:
	rm -rf $(B)
