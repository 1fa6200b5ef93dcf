# frenetkit: thin wrapper over CMake. `make demo`, `make test`, `make bench`,
# `make install PREFIX=...`, `make clean`. Two cores: -j2.
BUILD      ?= build
ASAN_BUILD ?= build-asan
BUILD_TYPE ?= RelWithDebInfo
JOBS       ?= 2
PREFIX     ?= /usr/local
BENCH      ?= $(BUILD)/frenetkit_bench
ACCURACY   ?= $(BUILD)/frenetkit_accuracy
TRACK_BENCH ?= $(BUILD)/frenetkit_track_bench
PVBATCH    ?= xvfb-run -a -s '-screen 0 1024x768x24 -noreset' pvbatch
CMAKE      ?= cmake
CTEST      ?= ctest

# Sanitized test runs: any UB or ASan report aborts with a stack; leaks in our
# own code are errors; cmake/lsan.supp names the third-party ones let through.
SAN_ENV := ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1 \
           UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
           LSAN_OPTIONS=suppressions=$(CURDIR)/cmake/lsan.supp:print_suppressions=0

.PHONY: all deps configure build demo test test-plain test-asan bench pictures install clean
all: build

deps:
	bash scripts/ensure-deps.sh

configure: deps
	$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: configure
	$(CMAKE) --build $(BUILD) -j$(JOBS)

demo: build
	@mkdir -p output
	$(BUILD)/frenetkit analyze helix -o output
	$(BUILD)/frenetkit analyze twisted_cubic -o output
	$(BUILD)/frenetkit analyze viviani -o output
	$(BUILD)/frenetkit analyze coaster --speed 3 --lift -o output

test: test-plain test-asan

test-plain: deps
	$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DFK_WERROR=ON
	$(CMAKE) --build $(BUILD) -j$(JOBS)
	cd $(BUILD) && $(CTEST) --output-on-failure -j$(JOBS)

test-asan: deps
	$(CMAKE) -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DFK_SANITIZE=ON -DFK_WERROR=ON
	$(CMAKE) --build $(ASAN_BUILD) -j$(JOBS)
	cd $(ASAN_BUILD) && $(SAN_ENV) $(CTEST) --output-on-failure -j$(JOBS)

bench: build
	$(ACCURACY)
	$(BENCH) $(BUILD)/frenetkit
	$(TRACK_BENCH) $(BUILD)/frenetkit

# The README's pictures (docs/*.png) from fresh analyses: the three curves,
# Figures 23.8, 23.5, 23.6 (gamma[1 - n/17], n = 1..16), 23.1, 23.9, and the
# coaster's ride. docs/render_pictures.py says what each picture shows.
pictures: build
	@mkdir -p $(BUILD)/pictures
	$(BUILD)/frenetkit analyze helix -o $(BUILD)/pictures --tube-radius 0.05 >/dev/null
	$(BUILD)/frenetkit analyze viviani -o $(BUILD)/pictures --tube-radius 0.05 >/dev/null
	$(BUILD)/frenetkit analyze twisted_cubic -o $(BUILD)/pictures --range -1.25:1.25 --tube-radius 0.05 >/dev/null
	$(BUILD)/frenetkit rotation-curve ellipse -o $(BUILD)/pictures >/dev/null
	for n in $$(seq 1 16); do \
	  $(BUILD)/frenetkit rotation-curve homotopy -o $(BUILD)/pictures \
	    -p a=$$(awk "BEGIN { printf \"%.17g\", 1 - $$n / 17 }") \
	    --name homotopy_$$(printf %02d $$n) >/dev/null || exit 1; \
	done
	$(BUILD)/frenetkit surface figure_23_1 -o $(BUILD)/pictures >/dev/null
	$(BUILD)/frenetkit surface figure_23_9 -o $(BUILD)/pictures >/dev/null
	$(BUILD)/frenetkit analyze coaster --speed 3 --lift -o $(BUILD)/pictures >/dev/null
	/usr/bin/python3 tests/gps/gps_synth.py turns --seed 7 --rate 5 --noise 0.5 \
	  --out $(BUILD)/pictures --name drive >/dev/null
	$(BUILD)/frenetkit track $(BUILD)/pictures/drive.gpx -o $(BUILD)/pictures >/dev/null
	$(PVBATCH) docs/render_pictures.py $(BUILD)/pictures docs

install: build
	$(CMAKE) --install $(BUILD) --prefix $(PREFIX)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
	find output -mindepth 1 ! -name .gitignore -delete
