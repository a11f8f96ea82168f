# A plain-Makefile C build against an installed flatarm C library, found by pkg-config (the way a
# firmware or legacy build without CMake uses it):
#   cmake --install build/default --prefix PREFIX
#   PKG_CONFIG_PATH=PREFIX/lib/pkgconfig make -f examples/c-makefile/Makefile OUT=/tmp/move
#   /tmp/move/move
PKG_CONFIG ?= pkg-config
OUT ?= .
SRC_DIR := $(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))

FLATARM_CFLAGS := $(shell $(PKG_CONFIG) --cflags flatarm-c)
FLATARM_LIBS := $(shell $(PKG_CONFIG) --libs flatarm-c)
ifeq ($(strip $(FLATARM_LIBS)),)
$(error pkg-config does not find flatarm-c: set PKG_CONFIG_PATH=PREFIX/lib/pkgconfig)
endif

CFLAGS ?= -O2
CFLAGS += -std=c99 -Wall -Wextra -Wpedantic -Werror

$(OUT)/move: $(SRC_DIR)/move.c
	@mkdir -p $(OUT)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(FLATARM_CFLAGS) -o $@ $< $(LDFLAGS) $(FLATARM_LIBS)

clean:
	rm -f $(OUT)/move

.PHONY: clean
