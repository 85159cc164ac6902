# C unit tests of the ipe core (cmocka). Each test_<module>.c is one runner.
#   make -C tests/core check        build the core and run every test
#   make -C tests/core check SAN=1  the same under AddressSanitizer + UBSan
#   make -C tests/core clean

TOP     := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
CC      ?= cc
CSTD    := -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Werror
ifeq ($(SAN),1)
BUILD   := $(TOP)/build/tests-san
CORE    := $(TOP)/build/core-san
COPT    := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
else
BUILD   := $(TOP)/build/tests
CORE    := $(TOP)/build/core
COPT    := -O2 -g
endif

SRC     := $(sort $(wildcard test_*.c))
BIN     := $(SRC:%.c=$(BUILD)/%)

.PHONY: all check core clean
all: $(BIN)

core:
	$(MAKE) -C $(TOP)/src/core SAN=$(SAN)


$(BUILD)/%: %.c problems.h test_helpers.h $(CORE)/libipe.a | $(BUILD)
	$(CC) $(CSTD) $(COPT) -I$(TOP)/src/core $< $(CORE)/libipe.a -lcmocka -lm -o $@

$(BUILD):
	mkdir -p $@

# Runs every runner even if one fails; fails at the end if any did.
check: core
	@$(MAKE) --no-print-directory all
	@fail=0; for t in $(BIN); do $$t || fail=1; done; exit $$fail

clean:
	rm -rf $(TOP)/build/tests $(TOP)/build/tests-san
