# Fuzzing the ipe core (tests/fuzz/README).
#   make -C tests/fuzz fuzzer   libFuzzer binary build/fuzz/fuzz_core (clang, ASan + UBSan)
#   make -C tests/fuzz replay   fuzz_core.c + replay.c with cc under ASan + UBSan, run over
#                               corpus/ (seconds; part of tests/Alltest)
#   make -C tests/fuzz clean
# The long run is tests/fuzz/run.

TOP     := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
CORE    := $(TOP)/src/core
BUILD   := $(TOP)/build/fuzz
CC      ?= cc
CLANG   ?= clang
CSTD    := -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Werror
SAN     := -fsanitize=address,undefined -fno-sanitize-recover=all
CSRC    := $(sort $(wildcard $(CORE)/*.c))
HDR     := $(wildcard $(CORE)/*.h)

.PHONY: fuzzer replay clean
fuzzer: $(BUILD)/fuzz_core

$(BUILD)/fuzz_core: fuzz_core.c $(CSRC) $(HDR) | $(BUILD)
	$(CLANG) $(CSTD) -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
	    -fno-sanitize-recover=all -I$(CORE) fuzz_core.c $(CSRC) -lm -o $@

$(BUILD)/replay: fuzz_core.c replay.c $(CSRC) $(HDR) | $(BUILD)
	$(CC) $(CSTD) -O1 -g -fno-omit-frame-pointer $(SAN) -I$(CORE) fuzz_core.c replay.c \
	    $(CSRC) -lm -o $@

replay: $(BUILD)/replay
	$(BUILD)/replay corpus

$(BUILD):
	mkdir -p $@

clean:
	rm -rf $(BUILD)
