# The emulated board (included by firmware/Makefile): simavr with the AT90CAN128 core, built
# for the host against Debian's libsimavr-dev (headers in /usr/include/simavr) and libelf.
#   make emulator   $(B)/emulator/hexsil-avr-board  the lockstep board the SIL's avr backend runs
#                   $(B)/emulator/hexsil-avr-probe  runs a test ELF and prints its pin events
#   make selftest   $(B)/selftest/*.elf              one small ELF per peripheral (tests/emulator)
EMU_DIR    := emulator
EMU_CFLAGS := -O2 -g -std=gnu11 -D_GNU_SOURCE $(WARN) -Wno-missing-field-initializers -I. -Icommon -I.. -isystem /usr/include/simavr \
              -isystem ../protocol/generated/c
EMU_LIBS   := -lsimavr -lelf -lm
EMU_COMMON := $(EMU_DIR)/at90can128.c $(EMU_DIR)/harness.c $(EMU_DIR)/spi_bus.c $(PARTS_SRC)
EMU_HDRS   := $(wildcard $(EMU_DIR)/*.h) $(HDRS)

emulator: $(B)/emulator/hexsil-avr-board $(B)/emulator/hexsil-avr-probe
EMU_BENCH  := $(EMU_DIR)/vcd.c $(EMU_DIR)/profile.c
$(B)/emulator/hexsil-avr-board: $(EMU_DIR)/board.c hal/sim/lockstep_endpoint.c hal/sim/lockstep_hello.c $(EMU_COMMON) $(EMU_BENCH) $(EMU_HDRS) Makefile $(EMU_DIR)/emulator.mk
	@mkdir -p $(dir $@)
	$(HOST_CC) $(EMU_CFLAGS) -o $@ $(EMU_DIR)/board.c hal/sim/lockstep_endpoint.c hal/sim/lockstep_hello.c $(EMU_COMMON) $(EMU_BENCH) $(EMU_LIBS)
$(B)/emulator/hexsil-avr-probe: $(EMU_DIR)/probe.c $(EMU_COMMON) $(EMU_HDRS) Makefile $(EMU_DIR)/emulator.mk
	@mkdir -p $(dir $@)
	$(HOST_CC) $(EMU_CFLAGS) -o $@ $(EMU_DIR)/probe.c $(EMU_COMMON) $(EMU_LIBS)

SELFTEST_SRC := $(wildcard $(EMU_DIR)/selftest/*.c)
SELFTEST_ELF := $(patsubst $(EMU_DIR)/selftest/%.c,$(B)/selftest/%.elf,$(SELFTEST_SRC))
selftest: $(SELFTEST_ELF)
$(B)/selftest/%.elf: $(EMU_DIR)/selftest/%.c Makefile $(EMU_DIR)/emulator.mk
	@mkdir -p $(dir $@)
	$(AVR_CC) -mmcu=at90can128 -DF_CPU=16000000UL -Os -std=gnu11 $(WARN) -o $@ $<

.PHONY: emulator selftest
