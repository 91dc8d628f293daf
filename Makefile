# The two commands of the README, and the developer's others. Each installs what is missing
# (scripts/deps.sh, idempotent) and builds with the CMake presets into build/.
.PHONY: sim test bench bench-arm cross cross-deps format tidy deps host armel armhf install clean fuzz

JOBS ?= $(shell nproc)
ARMEL_SIZE = arm-linux-gnueabi-size

deps:
	@bash scripts/deps.sh

host: deps
	@cmake --preset host >/dev/null
	@cmake --build --preset host -j $(JOBS)

armel: deps
	@cmake --preset armel >/dev/null
	@cmake --build --preset armel -j $(JOBS)

armhf: deps
	@cmake --preset armhf >/dev/null
	@cmake --build --preset armhf -j $(JOBS)

# make sim builds only the simulator it runs.
sim: deps
	@cmake --preset host >/dev/null
	@cmake --build --preset host -j $(JOBS) --target stride-sim
	@bash scripts/run-sim.sh

test: host armel
	@echo "== host suite"
	@ctest --preset host
	@echo "== armel suite (qemu-arm)"
	@ctest --preset armel
	@echo "== stride_core size, armel (text data bss dec hex)"
	@$(ARMEL_SIZE) -t build/armel/src/libstride_core.a | tail -n 1

# make cross: both ARM trees with stride-robot (STRIDE_BUILD_ROBOT) against the ARM sysroot that
# deps.sh --cross-sysroot unpacks into build/sysroot; the armhf suite (qemu-arm), then the core's
# and stride-robot's sizes. docs/robot.md.
SYSROOT = $(CURDIR)/build/sysroot
CROSS_ROBOT = -DSTRIDE_BUILD_ROBOT=ON

cross-deps:
	@bash scripts/deps.sh --cross-sysroot $(SYSROOT)

cross: cross-deps
	@cmake --preset armel $(CROSS_ROBOT) -DSTRIDE_SYSROOT=$(SYSROOT)/armel >/dev/null
	@cmake --build --preset armel -j $(JOBS)
	@cmake --preset armhf $(CROSS_ROBOT) -DSTRIDE_SYSROOT=$(SYSROOT)/armhf >/dev/null
	@cmake --build --preset armhf -j $(JOBS)
	@ctest --preset armhf
	@for a in armel armhf; do echo "== $$a"; \
	  arm-linux-gnueabi-size -t build/$$a/src/libstride_core.a | tail -n 1; \
	  ls -l build/$$a/bin/stride-robot | awk '{print $$5, $$9}'; \
	  file -b build/$$a/bin/stride-robot; done

# make install [PREFIX=DIR]: the host build's libraries, headers, tools, data and the CMake and
# pkg-config packages under PREFIX (docs/install.md).
PREFIX ?= /usr/local

install: host
	@cmake --install build --prefix $(PREFIX)

bench: host
	@bash scripts/run-bench.sh

# make bench-arm: each core call of the loop counted in ARM instructions under qemu-arm, the
# table, build/armel/bench-arm.json, and a failure when a call exceeds tests/bench-arm/budgets.json
# (docs/bench-arm.md).
bench-arm: armel
	@cmake --build --preset armel --target bench-arm

# make fuzz [FUZZ_SECONDS=N]: every libFuzzer target of the fuzz preset (clang, ASan + UBSan), N
# seconds each on its seed corpus (tests/fuzz/run_fuzzers.sh); make test replays the same
# harnesses on the corpora without clang.
FUZZ_SECONDS ?= 120

fuzz: deps
	@bash tests/fuzz/run_fuzzers.sh $(FUZZ_SECONDS)

format:
	@git ls-files '*.h' '*.cpp' | xargs clang-format -i

tidy: host
	@git ls-files 'src/*.cpp' | xargs clang-tidy -p build --quiet

clean:
	@rm -rf build
