# tentou -- build, test, bench, install.  `make V=1` shows the commands; `make SAN=1 ...`
# builds everything with AddressSanitizer + UndefinedBehaviorSanitizer into build-san/.

CC      ?= cc
CFLAGS  ?= -O3 -g
PREFIX  ?= /usr/local
LIBDIR  ?= $(PREFIX)/lib
INCDIR  ?= $(PREFIX)/include
BINDIR  ?= $(PREFIX)/bin
PKGDIR  ?= $(LIBDIR)/pkgconfig

VERSION := $(shell sed -n 's/^\#define TN_VERSION_STRING "\(.*\)"/\1/p' include/tentou.h)
SOMAJOR := $(firstword $(subst ., ,$(VERSION)))

# flags the build needs, kept apart from the user's CFLAGS
REQ_CFLAGS := -std=c99 -Wall -Wextra -pedantic -Werror -D_POSIX_C_SOURCE=200809L \
              -Iinclude -Ilib -MMD -MP
# The floating-point contract, placed after the user's CFLAGS so that no flag can undo it: a
# result is the same whatever the compiler, its flags or the processor. No contraction of
# a * b + c into a fused multiply-add, no fast-math, and for GCC no auto-vectorizer (GCC 12's
# SLP pass fuses c*a - s*b, s*a + c*b pairs into fmaddsub even under -ffp-contract=off). The
# engine's vector lanes are written as vectors and do not need the vectorizer.
CC_IS_CLANG := $(shell $(CC) --version 2>/dev/null | grep -q clang && echo 1)
FP_CFLAGS := -ffp-contract=off -fno-fast-math $(if $(CC_IS_CLANG),,-fno-tree-vectorize)
ifeq ($(SAN),1)
B := build-san
# float-cast-overflow too: GCC's "undefined" leaves it out (clang's includes it), and a double
# out of an integer's range cast to it is undefined behaviour all the same
REQ_CFLAGS += -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer \
              -fno-sanitize-recover=all
LDSAN := -fsanitize=address,undefined,float-cast-overflow
else
B := build
endif
# `make MPI=1`: the tentou program built with mpicc, its evolve and sweep sharing their work over
# MPI ranks (tools/mpi.c); the library is the same, and never sees MPI
# a clang build lives beside the GCC one (`make CC=clang test`), never mixing their objects
ifeq ($(CC_IS_CLANG),1)
B := $(B)-clang
endif
ifeq ($(MPI),1)
B := $(B)-mpi
MPICC ?= mpicc
endif
MPICC_PROBE := $(if $(MPICC),$(MPICC),mpicc)
ifneq ($(V),1)
Q := @
endif

PKGS_LIB := yaml-0.1
YAML_CFLAGS := $(shell pkg-config --cflags $(PKGS_LIB) 2>/dev/null)
YAML_LIBS := $(shell pkg-config --libs $(PKGS_LIB) 2>/dev/null || echo -lyaml)
# expat reads URDF files (lib/io/xml.c is its only user)
EXPAT_CFLAGS := $(shell pkg-config --cflags expat 2>/dev/null)
EXPAT_LIBS := $(shell pkg-config --libs expat 2>/dev/null || echo -lexpat)
LIBS := $(YAML_LIBS) $(EXPAT_LIBS) -lpthread -lm
ZIP_CFLAGS := $(shell pkg-config --cflags libzip 2>/dev/null)
ZIP_LIBS := $(shell pkg-config --libs libzip 2>/dev/null || echo -lzip)

LIB_SRC    := $(sort $(wildcard lib/*/*.c))
BRIDGE_SRC := $(sort $(wildcard bridge/*.c))
TOOL_SRC   := $(sort $(wildcard tools/*.c))
VIEW_SRC   := $(sort $(wildcard viewer/*.c))
TEST_SRC   := $(sort $(wildcard test/test_*.c))
BENCH_SRC  := $(sort $(wildcard bench/*.c))
FMU_SRC    := $(sort $(wildcard fmu/*.c))

LIB_OBJ    := $(LIB_SRC:%.c=$(B)/obj/%.o)
PIC_OBJ    := $(LIB_SRC:%.c=$(B)/pic/%.o)
BRIDGE_OBJ := $(BRIDGE_SRC:%.c=$(B)/obj/%.o)
TOOL_OBJ   := $(TOOL_SRC:%.c=$(B)/obj/%.o)
VIEW_OBJ   := $(VIEW_SRC:%.c=$(B)/obj/%.o)
TESTS      := $(TEST_SRC:test/%.c=$(B)/test/%)
BENCHES    := $(BENCH_SRC:bench/%.c=$(B)/bench/%)
FMU_OBJ    := $(FMU_SRC:%.c=$(B)/pic/%.o)

STATIC  := $(B)/lib/libtentou.a
SHARED  := $(B)/lib/libtentou.so.$(VERSION)
BRIDGE  := $(B)/lib/libtentou-bridge.a
PROGRAM := $(B)/bin/tentou
VIEWER  := $(if $(VIEW_SRC),$(B)/bin/tentou-view)
PCFILE  := $(B)/lib/pkgconfig/tentou.pc
FMU_SO  := $(B)/lib/tentou-fmu.so

.PHONY: all test test-units check check-blender bench install uninstall clean demo paper sensitivity study layering fuzz \
        fuzz-replay
all: layering $(STATIC) $(SHARED) $(BRIDGE) $(PROGRAM) $(VIEWER) $(PCFILE)

# the library's layers point down only (scripts/layering.sh says how)
layering:
	$(Q)sh scripts/layering.sh

# the lanes' files, each for its vector instructions (lib/sim/lanes.h); only x86 has them
LANES_X86 := $(filter x86_64% i386% i486% i586% i686%,$(shell $(CC) -dumpmachine 2>/dev/null))
LANES4_FLAGS := $(if $(LANES_X86),-mavx2)
LANES8_FLAGS := $(if $(LANES_X86),-mavx512f)
$(B)/obj/lib/sim/lanes4.o $(B)/pic/lib/sim/lanes4.o: CFLAGS_EXTRA = $(LANES4_FLAGS)
$(B)/obj/lib/sim/lanes8.o $(B)/pic/lib/sim/lanes8.o: CFLAGS_EXTRA = $(LANES8_FLAGS)
# the one-by-one step once more for AVX-512's 32 registers (lib/engine/step1.h), run-time
# chosen, scheduled for the first AVX-512 cores (tuning picks instructions, never results)
STEP512_FLAGS := $(if $(LANES_X86),-mavx512f -mtune=skylake-avx512)
$(B)/obj/lib/engine/step_avx512.o $(B)/pic/lib/engine/step_avx512.o: CFLAGS_EXTRA = $(STEP512_FLAGS)
$(B)/obj/lib/io/loader%.o: CFLAGS_EXTRA = $(YAML_CFLAGS)
$(B)/pic/lib/io/loader%.o: CFLAGS_EXTRA = $(YAML_CFLAGS)
$(B)/obj/lib/io/xml.o: CFLAGS_EXTRA = $(EXPAT_CFLAGS)
$(B)/pic/lib/io/xml.o: CFLAGS_EXTRA = $(EXPAT_CFLAGS)
# the libraries export their TN_API functions only (test/exports.sh checks libtentou.so)
$(B)/obj/lib/%.o $(B)/pic/lib/%.o $(B)/obj/bridge/%.o: REQ_CFLAGS += -fvisibility=hidden

$(B)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(REQ_CFLAGS) $(CFLAGS_EXTRA) $(CFLAGS) $(FP_CFLAGS) -c $< -o $@

$(B)/pic/%.o: %.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(REQ_CFLAGS) $(CFLAGS_EXTRA) $(CFLAGS) $(FP_CFLAGS) -fPIC -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	$(Q)rm -f $@ && ar rcs $@ $^

$(SHARED): $(PIC_OBJ)
	@mkdir -p $(dir $@)
	$(Q)$(CC) -shared -Wl,-soname,libtentou.so.$(SOMAJOR) $(LDSAN) $(LDFLAGS) -o $@ $^ $(LIBS)
	$(Q)ln -sf libtentou.so.$(VERSION) $(B)/lib/libtentou.so.$(SOMAJOR)
	$(Q)ln -sf libtentou.so.$(SOMAJOR) $(B)/lib/libtentou.so

$(BRIDGE): $(BRIDGE_OBJ)
	@mkdir -p $(dir $@)
	$(Q)rm -f $@ && ar rcs $@ $^ $(if $(BRIDGE_OBJ),,)

ifeq ($(MPI),1)
$(TOOL_OBJ) $(PROGRAM): override CC = $(MPICC)
$(TOOL_OBJ): CFLAGS_EXTRA += -DTN_MPI
endif

# tentou fmu packs the FMU's library of this build: fmu/*.c and the library, exporting only
# the FMI functions, carried inside the program (tools/fmu_binary.S)
$(FMU_SO): $(FMU_OBJ) $(PIC_OBJ) fmu/exports.map
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) -shared -Wl,--version-script=fmu/exports.map $(LDSAN) $(LDFLAGS) -o $@ $(FMU_OBJ) $(PIC_OBJ) $(LIBS)

$(B)/obj/tools/fmu_binary.o: tools/fmu_binary.S $(FMU_SO)
	@mkdir -p $(dir $@)
	$(Q)$(CC) -DTNT_FMU_SO='"$(FMU_SO)"' -c $< -o $@

$(B)/obj/tools/cmd_fmu.o: CFLAGS_EXTRA += $(ZIP_CFLAGS)

$(PROGRAM): $(TOOL_OBJ) $(B)/obj/tools/fmu_binary.o $(B)/obj/fmu/sim.o $(BRIDGE) $(STATIC)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(LDSAN) $(LDFLAGS) -o $@ $(TOOL_OBJ) $(B)/obj/tools/fmu_binary.o $(B)/obj/fmu/sim.o $(BRIDGE) $(STATIC) $(ZIP_LIBS) $(LIBS)

# the viewer renders offscreen through OSMesa where it is installed, and through EGL always
HAVE_OSMESA := $(shell pkg-config --exists osmesa 2>/dev/null && echo 1)
VIEW_PKGS := $(if $(HAVE_OSMESA),osmesa) egl glfw3 libpng
VIEW_OBJ := $(if $(HAVE_OSMESA),$(VIEW_OBJ),$(filter-out %/backend_osmesa.o,$(VIEW_OBJ)))
$(B)/obj/viewer/%.o: CFLAGS_EXTRA = $(shell pkg-config --cflags $(VIEW_PKGS) 2>/dev/null) \
                                    $(if $(HAVE_OSMESA),-DTNV_HAVE_OSMESA)
$(B)/bin/tentou-view: $(VIEW_OBJ) $(B)/obj/tools/opts.o $(STATIC)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(LDSAN) $(LDFLAGS) -o $@ $(VIEW_OBJ) $(B)/obj/tools/opts.o $(STATIC) $$(pkg-config --libs $(VIEW_PKGS)) -lGL $(LIBS)

# the .pc file names the prefix it is installed under, so install writes it anew
define write_pc
printf 'prefix=%s\nlibdir=%s\nincludedir=%s\n\nName: tentou\nDescription: simulates how a human body falls\nVersion: %s\nRequires.private: yaml-0.1 expat\nLibs: -L$${libdir} -ltentou\nLibs.private: -lpthread -lm\nCflags: -I$${includedir}\n' \
  '$(PREFIX)' '$(LIBDIR)' '$(INCDIR)' '$(VERSION)'
endef

$(PCFILE): include/tentou.h Makefile
	@mkdir -p $(dir $@)
	$(Q)$(write_pc) > $@

# tests: each test/test_*.c is one cmocka program; test/run.sh runs them and the script tests
$(B)/test/%: test/%.c $(STATIC) $(BRIDGE)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST-CC $<")
	$(Q)$(CC) $(REQ_CFLAGS) $(CFLAGS) $(FP_CFLAGS) $(LDSAN) -o $@ $< $(TEST_OBJ) $(BRIDGE) $(STATIC) -lcmocka $(LIBS) \
	   $(if $(findstring test_alloc,$@),-Wl$(,)--wrap=malloc$(,)--wrap=calloc$(,)--wrap=realloc$(,)--wrap=free)
, := ,
# the option parser's test links the programs' parser itself
$(B)/test/test_opts: TEST_OBJ = $(B)/obj/tools/opts.o
$(B)/test/test_opts: $(B)/obj/tools/opts.o

test: all $(TESTS)
	$(Q)B=$(B) SAN=$(SAN) sh test/run.sh $(TESTS)

# the unit tests and the byte-identical reference outputs alone: CI runs them built with clang
# (`make CC=clang test-units`), the whole suite being run with GCC
test-units: all $(TESTS)
	$(Q)B=$(B) SAN=$(SAN) TN_SCRIPTS="test/reference_outputs.sh test/regression_falls.sh" \
		sh test/run.sh $(TESTS)

# fuzzing (fuzz/README.md): `make fuzz` builds a libFuzzer target per parser into build-fuzz/
# with clang (FUZZ_CC), ASan and UBSan, from the sources directly, and lays out their seed
# corpora; `make fuzz-replay` builds the same targets with $(CC) and fuzz/driver.c into
# $(B)/fuzz/, to replay corpora (under the sanitizers with SAN=1)
FUZZ_CC    ?= clang
FUZZ_NAMES := $(patsubst fuzz/fuzz_%.c,%,$(sort $(wildcard fuzz/fuzz_*.c)))
FZ         := build-fuzz
FUZZ_FLAGS := -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow \
              -fno-sanitize-recover=all
FUZZ_VIEW  := viewer/traj_csv.c viewer/gl.c
FUZZ_OBJ   := $(patsubst %.c,$(FZ)/obj/%.o,$(LIB_SRC) $(BRIDGE_SRC) $(FUZZ_VIEW) fuzz/file.c)

$(FZ)/obj/lib/sim/lanes4.o: FUZZ_EXTRA = $(LANES4_FLAGS)
$(FZ)/obj/lib/sim/lanes8.o: FUZZ_EXTRA = $(LANES8_FLAGS)
$(FZ)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  FUZZ-CC $<")
	$(Q)$(FUZZ_CC) $(REQ_CFLAGS) $(YAML_CFLAGS) $(FUZZ_EXTRA) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FZ)/libfuzzed.a: $(FUZZ_OBJ)
	$(Q)rm -f $@ && ar rcs $@ $^

$(FZ)/fuzz_%: fuzz/fuzz_%.c fuzz/fuzz.h $(FZ)/libfuzzed.a
	@$(if $(Q),echo "  FUZZ-LD $@")
	$(Q)$(FUZZ_CC) $(REQ_CFLAGS) $(FUZZ_FLAGS) -fsanitize=fuzzer -o $@ $< $(FZ)/libfuzzed.a $(LIBS) \
	   $(if $(filter trajectory,$*),-lGL)

fuzz: $(FUZZ_NAMES:%=$(FZ)/fuzz_%)
	$(Q)sh fuzz/corpus.sh $(FZ) $(FZ)/corpus

$(B)/fuzz/fuzz_%: fuzz/fuzz_%.c fuzz/driver.c fuzz/file.c fuzz/fuzz.h $(STATIC) $(BRIDGE) \
                  $(FUZZ_VIEW:%.c=$(B)/obj/%.o)
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(REQ_CFLAGS) $(CFLAGS) $(LDSAN) -o $@ $< fuzz/driver.c fuzz/file.c \
	   $(if $(filter trajectory,$*),$(FUZZ_VIEW:%.c=$(B)/obj/%.o) -lGL) $(BRIDGE) $(STATIC) $(LIBS)

fuzz-replay: $(FUZZ_NAMES:%=$(B)/fuzz/fuzz_%)
	$(Q)sh fuzz/corpus.sh $(B)/fuzz $(B)/fuzz/corpus

# the README's test command: installs what the suite needs, then runs it
check:
	$(Q)sh scripts/setup.sh
	$(Q)$(MAKE) --no-print-directory test

# the Blender import (scripts/blender_import.py) under `blender -b`: Debian's Blender is large,
# so `make check` leaves it out and this target installs it first
check-blender:
	$(Q)TN_SETUP_CLIENTS=0 TN_SETUP_BLENDER=1 sh scripts/setup.sh
	$(Q)$(MAKE) --no-print-directory all
	$(Q)B=$(B) sh test/blender/check.sh

# one fall per age group, quick: trajectories, reports, BVH, filmstrips in out/demo
demo:
	$(Q)TN_SETUP_CLIENTS=0 sh scripts/setup.sh
	$(Q)$(MAKE) --no-print-directory all
	$(Q)sh scripts/demo.sh

$(B)/bench/%: bench/%.c $(STATIC)
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(REQ_CFLAGS) -O3 -march=native $(CFLAGS) $(FP_CFLAGS) $(LDSAN) -o $@ $< $(STATIC) $(LIBS)

bench: all $(BENCHES)
	$(Q)B=$(B) sh bench/run.sh $(BENCHES)

# the paper's experiment (scripts/paper.sh): `make paper`, or `make paper ARGS=--full`; with
# Open MPI (or MPICH) installed the MPI program too, and the runs go as one MPI job
paper:
	$(Q)TN_SETUP_CLIENTS=0 sh scripts/setup.sh
	$(Q)$(MAKE) --no-print-directory all
	$(Q)if command -v $(MPICC_PROBE) >/dev/null 2>&1 && command -v mpirun >/dev/null 2>&1; then \
		$(MAKE) --no-print-directory MPI=1 $(B)-mpi/bin/tentou; fi
	$(Q)B=$(B) sh scripts/paper.sh $(ARGS)

# the sensitivity of the paper's second conclusion (scripts/sensitivity.sh): `make sensitivity`,
# or `make sensitivity ARGS="--seeds 20 --gens 200"`
sensitivity:
	$(Q)TN_SETUP_CLIENTS=0 sh scripts/setup.sh
	$(Q)$(MAKE) --no-print-directory all
	$(Q)B=$(B) sh scripts/sensitivity.sh $(ARGS)

# the example study (scripts/study.sh): 360 labelled falls with IMU, out/study/report.md
study:
	$(Q)TN_SETUP_CLIENTS=0 sh scripts/setup.sh
	$(Q)$(MAKE) --no-print-directory all
	$(Q)B=$(B) sh scripts/study.sh $(ARGS)

install: all
	install -d $(DESTDIR)$(INCDIR)/tentou $(DESTDIR)$(LIBDIR) $(DESTDIR)$(BINDIR) $(DESTDIR)$(PKGDIR)
	install -m 644 include/tentou.h $(DESTDIR)$(INCDIR)/
	install -m 644 include/tentou/*.h $(DESTDIR)$(INCDIR)/tentou/
	install -m 644 $(STATIC) $(BRIDGE) $(DESTDIR)$(LIBDIR)/
	install -m 755 $(SHARED) $(DESTDIR)$(LIBDIR)/
	ln -sf libtentou.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libtentou.so.$(SOMAJOR)
	ln -sf libtentou.so.$(SOMAJOR) $(DESTDIR)$(LIBDIR)/libtentou.so
	install -m 755 $(PROGRAM) $(VIEWER) $(DESTDIR)$(BINDIR)/
	$(write_pc) > $(DESTDIR)$(PKGDIR)/tentou.pc

uninstall:
	rm -rf $(DESTDIR)$(INCDIR)/tentou $(DESTDIR)$(INCDIR)/tentou.h $(DESTDIR)$(PKGDIR)/tentou.pc
	rm -f $(DESTDIR)$(LIBDIR)/libtentou.* $(DESTDIR)$(LIBDIR)/libtentou-bridge.a
	rm -f $(DESTDIR)$(BINDIR)/tentou $(DESTDIR)$(BINDIR)/tentou-view

clean:
	rm -rf build build-san build-fuzz

-include $(shell find $(B) $(FZ) -name '*.d' 2>/dev/null)
