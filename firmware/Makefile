# hexsil firmware. One source, two boards:
#   make avr        build/avr/hexsil.elf .hex .map + size report; fails over budget
#   make avr BOARD=gyro   the same for another board (sil/airframe/boards/<board>.toml), into
#                   build/<board>/; BOARD defaults to paper, which builds into build/ as always
#   make host       build/host/hexsil-fw, the lockstep process the plant drives
#   make host-asan  the same with AddressSanitizer and UBSan
#   make flash PORT=/dev/ttyUSB0 PROGRAMMER=avrisp2   avrdude -p c128
#   make fuses PORT=/dev/ttyUSB0 PROGRAMMER=avrisp2   the fuses from the ELF's .fuse section
#   make fuses-show                                    the same bytes, decoded (hal/avr/fuses.c)
# Warnings are errors on both compilers. No dynamic allocation: the link fails the check.

# 48 KB: a tripwire on growth. It was 32 KB until issue 16's parameters and MAVLink services (+3.7 KB)
# met issue 15's law. The gyro board's drivers and messages have their own: 72 KB since its GPS
# (issue 32). Past 64 KB the code is fine (calls and jumps reach 128 KB; function pointers are word
# addresses) but PROGMEM data read with LPM (src/rom.h) must stay below it: the linker script puts
# every .progmem section first, after the vectors, and `size` checks where they end (__ctors_start).
BOARD        ?= paper
BOARD_HDR    := common/generated/fw_board_$(BOARD).h
$(if $(wildcard $(BOARD_HDR)),,$(error BOARD=$(BOARD): no $(BOARD_HDR); boards are sil/airframe/boards/*.toml, run ./dev generate))
FLASH_BUDGET_gyro := 73728
ifneq ($(FLASH_BUDGET_$(BOARD)),)
FLASH_BUDGET ?= $(FLASH_BUDGET_$(BOARD))
endif
FLASH_BUDGET ?= 49152
# Static RAM: half the 4 KB part, the rest the stack's. The gyro board's drivers, estimator and
# calibrations filled it (2,048 B at issue 30); 2,304 at issue 31; 2,560 since its GPS (issue 32),
# still 1,536 B for a stack whose measured peak is 378 B (bench/bench_avr.py --board gyro: 4 times over).
RAM_BUDGET_gyro := 2560
ifneq ($(RAM_BUDGET_$(BOARD)),)
RAM_BUDGET ?= $(RAM_BUDGET_$(BOARD))
endif
RAM_BUDGET   ?= 2048
PROGRAMMER   ?= avrisp2
PORT         ?= usb

# paper keeps build/ (every test and tool knows it); another board its own folder
B ?= build$(if $(filter-out paper,$(BOARD)),/$(BOARD))

# the commit built, for AUTOPILOT_VERSION (8 hex digits; "unknown" outside git); a stamp file that
# changes with it, so a new commit rebuilds what reports it
BUILD_HASH := $(shell git rev-parse --short=8 HEAD 2>/dev/null || echo unknown)
HASH_STAMP := $(B)/build_hash
$(shell mkdir -p $(B) && { [ "$$(cat $(HASH_STAMP) 2>/dev/null)" = "$(BUILD_HASH)" ] || echo "$(BUILD_HASH)" > $(HASH_STAMP); })
SRC      := $(wildcard src/*.c)
AVR_SRC  := $(SRC) $(wildcard hal/avr/*.c)
# the gyro board's SPI parts and its GPS, modelled once for the host build and the emulator
# (hal/sim/spi_parts.h, hal/sim/ublox_model.h)
PARTS_SRC := hal/sim/spi_parts.c hal/sim/mpu6000_model.c hal/sim/ms5611_model.c hal/sim/ublox_model.c
HOST_SRC := $(SRC) $(wildcard hal/host/*.c) hal/sim/lockstep_endpoint.c hal/sim/lockstep_hello.c $(PARTS_SRC)
HDRS     := $(wildcard src/*.h common/*.h common/generated/*.h hal/*.h hal/*/*.h ../protocol/*.h ../protocol/generated/c/*.h ../protocol/generated/c/hexsil/*.h) $(HASH_STAMP)

INCLUDES := -I. -Isrc -Icommon -I.. -isystem ../protocol/generated/c -DFW_BUILD_HASH='"$(BUILD_HASH)"' \
            -DFW_BOARD_HEADER='"generated/fw_board_$(BOARD).h"'
WARN     := -Wall -Wextra -Werror -Wshadow -Wpointer-arith -Wstrict-prototypes -Wmissing-prototypes -Wundef

AVR_CC    := avr-gcc
# size: the prologues' calls and the linker's short calls (-mrelax) keep the 32 KB budget
AVR_OPT   := -Os -mcall-prologues -mrelax
AVR_FLAGS := -mmcu=at90can128 -DF_CPU=16000000UL $(AVR_OPT) -gdwarf-2 -gstrict-dwarf -std=gnu11 -ffunction-sections -fdata-sections \
             $(WARN) $(INCLUDES)
# The fast loop's files (sensors, estimate, control, mixer) at -O2, without the prologues' calls:
# ~950 cycles a flying tick for ~1.8 KB of flash (README). Only the speed changes: the C is the same.
FAST_SRC  := src/motor_loss.c src/fixmath.c src/attitude.c src/mixer.c src/vertical.c src/accel.c src/crash.c src/touchdown.c \
             src/app.c src/failsafe.c src/arming.c src/input.c src/scheduler.c src/mpu6000.c \
             src/ahrs.c src/stabilize.c src/height.c src/sensors.c src/gps.c
AVR_FAST_OPT := -O2 -mrelax
AVR_FAST_OBJ := $(patsubst src/%.c,$(B)/avr/fast/%.o,$(FAST_SRC))
HOST_CC    ?= cc
HOST_FLAGS := -O2 -g -std=c11 -D_GNU_SOURCE $(WARN) $(INCLUDES)
ASAN_FLAGS := -O1 -g -std=c11 -D_GNU_SOURCE -fsanitize=address,undefined -fno-sanitize-recover=all \
              -fno-omit-frame-pointer $(WARN) $(INCLUDES)

.PHONY: all avr host host-asan flash fuses fuses-show clean size
all: avr host

avr: $(B)/avr/hexsil.hex size

$(B)/avr/fast/%.o: src/%.c $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(AVR_CC) $(filter-out $(AVR_OPT),$(AVR_FLAGS)) $(AVR_FAST_OPT) -c -o $@ $<

$(B)/avr/hexsil.elf: $(AVR_SRC) $(AVR_FAST_OBJ) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(AVR_CC) $(AVR_FLAGS) -Wl,--gc-sections -Wl,-Map,$(B)/avr/hexsil.map -o $@ $(filter-out $(FAST_SRC),$(AVR_SRC)) $(AVR_FAST_OBJ)
	@if avr-nm $@ | grep -qwE 'malloc|free|calloc|realloc'; then echo "error: dynamic allocation linked in" >&2; rm -f $@; exit 1; fi

$(B)/avr/hexsil.hex: $(B)/avr/hexsil.elf
	avr-objcopy -O ihex -R .eeprom -R .fuse -R .lock -R .signature $< $@

size: $(B)/avr/hexsil.elf
	@avr-size -A $< > $(B)/avr/size.txt
	@avr-size $< | tee $(B)/avr/size-summary.txt
	@set -e; text=$$(awk '$$1==".text"{print $$2}' $(B)/avr/size.txt); \
	 data=$$(awk '$$1==".data"{print $$2}' $(B)/avr/size.txt); \
	 bss=$$(awk '$$1==".bss"{print $$2}' $(B)/avr/size.txt); \
	 flash=$$((text + data)); ram=$$((data + bss)); \
	 echo "board $(BOARD): flash $$flash B of $(FLASH_BUDGET) budget (128 KB part); static RAM $$ram B of $(RAM_BUDGET) budget (4 KB part)"; \
	 echo "flash=$$flash ram=$$ram" > $(B)/avr/budget.txt; \
	 if [ $$flash -gt $(FLASH_BUDGET) ]; then echo "error: flash over budget" >&2; exit 1; fi; \
	 if [ $$ram -gt $(RAM_BUDGET) ]; then echo "error: static RAM over budget" >&2; exit 1; fi; \
	 low=$$(avr-nm $< | awk '$$3=="__ctors_start"{print $$1}'); \
	 if [ $$((0x$$low)) -ge 65536 ]; then echo "error: PROGMEM data past 64 KB (ends at 0x$$low): LPM cannot read it" >&2; exit 1; fi

host: $(B)/host/hexsil-fw
host-asan: $(B)/host-asan/hexsil-fw

$(B)/host/hexsil-fw: $(HOST_SRC) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_FLAGS) -o $@ $(HOST_SRC) -lm
	@if nm -u $@ | grep -qwE 'malloc|calloc|realloc'; then echo "error: dynamic allocation linked in" >&2; rm -f $@; exit 1; fi

$(B)/host-asan/hexsil-fw: $(HOST_SRC) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(ASAN_FLAGS) -o $@ $(HOST_SRC) -lm

# Test builds only: the scheduler's task OVR_TASK runs OVR_CYCLES past its budget every OVR_EVERY
# ticks (src/scheduler.c, SCHED_TEST_OVERRUN_*), to show that the overrun is counted and what it
# does to the next tick's start (tests/emulator/test_scheduler.py). Into $(B)/overrun-OVR_CYCLES/.
OVR_TASK  ?= 1
OVR_CYCLES ?= 6000
OVR_EVERY ?= 40
OVR_DIR   := $(B)/overrun-$(OVR_CYCLES)
OVR_DEFS  := -DSCHED_TEST_OVERRUN_TASK=$(OVR_TASK) -DSCHED_TEST_OVERRUN_CYCLES=$(OVR_CYCLES)U -DSCHED_TEST_OVERRUN_EVERY=$(OVR_EVERY)U
.PHONY: avr-overrun host-overrun
avr-overrun: $(OVR_DIR)/hexsil.elf
host-overrun: $(OVR_DIR)/hexsil-fw
$(OVR_DIR)/hexsil.elf: $(AVR_SRC) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(AVR_CC) $(AVR_FLAGS) $(OVR_DEFS) -Wl,--gc-sections -o $@ $(AVR_SRC)
$(OVR_DIR)/hexsil-fw: $(HOST_SRC) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_FLAGS) $(OVR_DEFS) -o $@ $(HOST_SRC) -lm

flash: $(B)/avr/hexsil.hex
	avrdude -p c128 -c $(PROGRAMMER) -P $(PORT) -U flash:w:$<:i

# The fuse bytes come from the ELF (hal/avr/fuses.c, avr-libc's FUSES in the .fuse section at
# 0x820000: low, high, extended), read when the recipe runs, so `make -n fuses` prints the
# avrdude command with the values once the ELF is built.
FUSE_ELF  := $(B)/avr/hexsil.elf
fuse_hex   = $(shell avr-objdump -s -j .fuse $(FUSE_ELF) 2>/dev/null | awk '$$1 == "820000" { print $$2 }')
fuse_byte  = $(if $(word 3,$(1)),0x$(word $(2),$(1)),$(error no .fuse section in $(FUSE_ELF): build it first, make -C firmware avr))
fuse_bytes = $(shell echo $(fuse_hex) | sed 's/../& /g')
fuses: $(FUSE_ELF)
	avrdude -p c128 -c $(PROGRAMMER) -P $(PORT) -U lfuse:w:$(call fuse_byte,$(fuse_bytes),1):m -U hfuse:w:$(call fuse_byte,$(fuse_bytes),2):m -U efuse:w:$(call fuse_byte,$(fuse_bytes),3):m
fuses-show: $(FUSE_ELF)
	python3 ../tools/fuses.py $(FUSE_ELF)

clean:
	rm -rf $(B)

# The whole firmware as a shared library: the SIL's fast in-process backend (ctypes).
INPROC_SRC := $(filter-out src/main.c,$(SRC)) hal/host/host_board.c hal/host/spi_host.c hal/host/gps_host.c hal/lib/hal_lib.c hal/sim/lockstep_hello.c \
              $(PARTS_SRC)
inproc: $(B)/lib/libhexsil_fw.so
$(B)/lib/libhexsil_fw.so: $(INPROC_SRC) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_FLAGS) -shared -fPIC -o $@ $(INPROC_SRC) -lm
.PHONY: inproc

# The plant's side of the shared-memory lockstep transport (ctypes, and the compiled loop).
plantside: $(B)/lib/libhexsil_plantside.so
$(B)/lib/libhexsil_plantside.so: hal/sim/shm_plant.c $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_FLAGS) -D_GNU_SOURCE -shared -fPIC -o $@ hal/sim/shm_plant.c
.PHONY: plantside

# The parts' register models behind the host board's SPI door, for ctypes tests
# (tests/firmware/test_parts_models.py): the models, spi_host.c and the host board's clock.
partslib: $(B)/lib/libhexsil_parts.so
$(B)/lib/libhexsil_parts.so: $(PARTS_SRC) hal/host/spi_host.c hal/host/gps_host.c hal/host/host_board.c hal/sim/lockstep_hello.c $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_FLAGS) -shared -fPIC -o $@ $(PARTS_SRC) hal/host/spi_host.c hal/host/gps_host.c hal/host/host_board.c hal/sim/lockstep_hello.c -lm
.PHONY: partslib

# The portable pieces with no HAL calls, as a shared library for ctypes tests.
LIB_SRC := src/fixmath.c src/attitude.c src/mixer.c
lib: $(B)/lib/libhexsil_core.so
$(B)/lib/libhexsil_core.so: $(LIB_SRC) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_FLAGS) -shared -fPIC -o $@ $(LIB_SRC)
.PHONY: lib

# AVR cycles of one control step, measured in simavr (ATmega1281 core: same CPU core as the
# AT90CAN128; the benchmark touches no peripheral but USART0 and Timer1).
avr-bench: $(B)/bench/avr_step.elf
	simavr -m atmega1281 -f 16000000 $< 2>&1 | grep "avr control step" | sed 's/\x1b\[[0-9;]*m//g'
BENCH_CFLAGS := -mmcu=atmega1281 -DF_CPU=16000000UL -std=gnu11 -ffunction-sections -fdata-sections $(WARN) $(INCLUDES)
BENCH_FAST_OBJ := $(patsubst src/%.c,$(B)/bench/fast/%.o,$(FAST_SRC))
$(B)/bench/fast/%.o: src/%.c $(HDRS) Makefile
	@mkdir -p $(dir $@)
	avr-gcc $(BENCH_CFLAGS) $(AVR_FAST_OPT) -c -o $@ $<
$(B)/bench/avr_step.elf: bench/avr_step.c $(filter-out src/main.c,$(SRC)) $(BENCH_FAST_OBJ) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	avr-gcc $(BENCH_CFLAGS) $(AVR_OPT) -Wl,--gc-sections -o $@ bench/avr_step.c $(filter-out src/main.c $(FAST_SRC),$(SRC)) $(BENCH_FAST_OBJ)
.PHONY: avr-bench

# The gyro board's drivers on the AVR core over a modelled bus (firmware/bench/avr_drivers.c): the cycles
# of the MPU-6000's steps and the MS5611's task calls, until the emulated parts measure the ELF.
#   make avr-bench-drivers BOARD=gyro
avr-bench-drivers: $(B)/bench/avr_drivers.elf
	simavr -m atmega1281 -f 16000000 $< 2>&1 | sed 's/\x1b\[[0-9;]*m//g' | grep -E "(mpu6000|ms5611|model bus) "
$(B)/bench/avr_drivers.elf: bench/avr_drivers.c $(filter-out src/main.c,$(SRC)) $(BENCH_FAST_OBJ) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	avr-gcc $(BENCH_CFLAGS) $(AVR_OPT) -Wl,--gc-sections -o $@ bench/avr_drivers.c $(filter-out src/main.c $(FAST_SRC),$(SRC)) $(BENCH_FAST_OBJ)
.PHONY: avr-bench-drivers

# Host cost of one control step (a benchmark; figures in the README).
bench: $(B)/bench/bench_step
	$(B)/bench/bench_step
$(B)/bench/bench_step: bench/bench_step.c $(filter-out src/main.c,$(SRC)) $(HDRS) Makefile
	@mkdir -p $(dir $@)
	$(HOST_CC) $(HOST_FLAGS) -o $@ bench/bench_step.c $(filter-out src/main.c,$(SRC))
.PHONY: bench

include emulator/emulator.mk
