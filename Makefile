# What users type. The real build is CMake (CMakeLists.txt); this file only
# names the everyday commands. See README.md.
BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_ARM  ?= build-korebot
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_ARGS ?=

.PHONY: all deps build sil test test-host test-asan test-korebot korebot bench clean help

all: sil

help:
	@echo "make deps          install the Debian packages the build needs (apt-get)"
	@echo "make sil           build the simulator, leave ./sil_run, ./sil_campaign and ./sil_mapgen here"
	@echo "make test          build and run every test (host, sanitizers, robot under QEMU)"
	@echo "make korebot       cross-build the robot binary khepera_fw into $(BUILD_ARM)/"
	@echo "make test-korebot  cross-build the robot-side tests and run them under qemu-arm"
	@echo "make bench         print the simulator's real-time factor and per-robot cost"
	@echo "                   (BASELINE=other/sil_bench: beside it; BENCH_ARGS=...)"
	@echo "make clean         remove the build folders"

deps:
	@sh scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DKHEPERA_PLATFORM=sil $(CMAKE_ARGS)
	cmake --build $(BUILD) -j $(JOBS)

sil: build
	@if [ -x $(BUILD)/sil/run/sil_run ]; then ln -sf $(BUILD)/sil/run/sil_run sil_run; \
	 ln -sf tools/campaign/sil_campaign sil_campaign; \
	 echo "./sil_run and ./sil_campaign are ready"; else echo "sil_run is not built yet"; fi
	@ln -sf tools/mapgen/sil_mapgen sil_mapgen && echo "./sil_mapgen is ready"

test-host: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-asan: deps
	cmake -S . -B $(BUILD_ASAN) -DKHEPERA_PLATFORM=sil -DKHEPERA_SANITIZE=ON \
	      -DCMAKE_BUILD_TYPE=Debug $(CMAKE_ARGS)
	cmake --build $(BUILD_ASAN) -j $(JOBS)
	cd $(BUILD_ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	   ctest --output-on-failure -j $(JOBS) -LE no-sanitize

korebot: deps
	cmake -S . -B $(BUILD_ARM) -DKHEPERA_PLATFORM=korebot \
	      -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/cmake/korebot-toolchain.cmake $(CMAKE_ARGS)
	cmake --build $(BUILD_ARM) -j $(JOBS)
	@$(MAKE) --no-print-directory -s korebot-report BUILD_ARM=$(BUILD_ARM)

korebot-report:
	@sh scripts/korebot-report.sh $(BUILD_ARM)

test-korebot: korebot
	cd $(BUILD_ARM) && ctest --output-on-failure -j $(JOBS)

# The robot tests run whenever the cross compiler is there (make deps puts it).
test: test-host test-asan
	@if command -v arm-linux-gnueabi-gcc >/dev/null 2>&1 && \
	    command -v qemu-arm-static >/dev/null 2>&1 && [ -f cmake/korebot-toolchain.cmake ]; then \
	   $(MAKE) --no-print-directory test-korebot; \
	 else echo "make test: no ARM cross compiler or QEMU: robot tests skipped"; fi

# make bench BASELINE=path/to/another/sil_bench BENCH_ARGS="--threads 2":
# the baseline runs first with the same arguments, then ours beside it.
bench: build
	@if [ ! -x $(BUILD)/sil/run/sil_bench ]; then echo "sil_bench is not built yet"; \
	 elif [ -n "$(BASELINE)" ]; then \
	   echo "baseline: $(BASELINE) $(BENCH_ARGS)"; \
	   $(BASELINE) $(BENCH_ARGS) > $(BUILD)/bench-baseline.txt && \
	   $(BUILD)/sil/run/sil_bench $(BENCH_ARGS) --baseline $(BUILD)/bench-baseline.txt; \
	 else $(BUILD)/sil/run/sil_bench $(BENCH_ARGS); fi

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_ARM) sil_run sil_campaign sil_mapgen
