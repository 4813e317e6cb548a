# ahcc_native — the two commands are `make demo` and `make test`; each sets up from nothing.
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
# The tests compare against OpenCV 4.x, the last series with cv2.CascadeClassifier.
CV4 ?= opencv-python-headless>=4.8,<5
APT_PACKAGES := make g++ cmake pkg-config python3 python3-venv python3-dev libopencv-dev opencv-data
# ROS 1 (Debian's ros-core, rospy and the message packages) for `ahcc ros` and tests/test_ros.py;
# roscpp and the C++ message headers for the C++ node, ahcc_ros_node (`ahcc ros --native`).
APT_PACKAGES += ros-core python3-rospy python3-sensor-msgs python3-geometry-msgs
APT_PACKAGES += libroscpp-dev libsensor-msgs-dev libgeometry-msgs-dev libstd-msgs-dev
SOURCES := pyproject.toml CMakeLists.txt $(shell find cpp python -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.py' -o -name '*.pyi' -o -name '*.xml' -o -name '*.json' \) 2>/dev/null)

.PHONY: all setup system demo test test-cv5 test-cv5-ci bench models adapt-curve typecheck clean

all: test

# System packages: installed when run as root, otherwise the exact command is printed.
system:
	@if pkg-config --exists opencv4 roscpp sensor_msgs geometry_msgs std_msgs 2>/dev/null && [ -d /usr/share/opencv4/haarcascades ] \
	  && command -v rosmaster >/dev/null \
	  && [ -d /usr/lib/python3/dist-packages/sensor_msgs ] && [ -d /usr/lib/python3/dist-packages/geometry_msgs ]; then :; \
	elif [ "$$(id -u)" = 0 ]; then \
	  echo "installing system packages: $(APT_PACKAGES)"; \
	  DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(APT_PACKAGES) >/dev/null; \
	else \
	  echo "missing system packages; run:  sudo apt-get install -y $(APT_PACKAGES)"; exit 1; \
	fi

$(VENV)/.deps: | system
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
# --no-compile: Python compiles a module when it is first imported (a fresh install byte-compiled every
# module of every package: 51 s against 21 s on 2026-12-21)
	$(PIP) install -q --no-compile "scikit-build-core>=0.10" "pybind11>=2.12" ninja numpy "$(CV4)" tqdm \
	  pytest pytest-benchmark pytest-xdist hypothesis scikit-image "mypy==2.5.0" rosbags matplotlib atheris
	touch $@

# Build the wheel once (CMake's build folder is kept under build/, so rebuilds are incremental) and install it.
$(VENV)/.installed: $(VENV)/.deps $(SOURCES)
	rm -rf build/wheels
	$(PIP) wheel -q --no-build-isolation --no-deps -w build/wheels .
	$(PIP) install -q --force-reinstall --no-deps build/wheels/*.whl
	touch $@

setup: $(VENV)/.installed

demo: setup
	$(VENV)/bin/ahcc demo --out out/demo

# The tests run in two processes (pytest-xdist, one per core; "worksteal" lets an idle process take
# queued tests from the busy one, so a run does not end on one core); the ROS tests, which start a
# node and count the frames it answers in time, run alone after them.
XDIST ?= -n 2 --dist worksteal
test: setup
	$(PY) -m mypy
	$(PY) -m pytest tests -q $(XDIST) --ignore=tests/test_ros.py
	$(PY) -m pytest tests/test_ros.py -q
	$(PY) -m pytest bench -q --benchmark-disable -m "not ratio"

# The package must also import and run beside an OpenCV 5 wheel (which has no CascadeClassifier): a
# copy of the test venv (5 s, where a fresh venv's installs took 47 s) with the 4.x wheel replaced by
# the newest 5.x. A copied venv's bin/ scripts still name the old venv's python, so everything in it
# runs as `bin/python -m ...`. The ROS tests run the Python node alone there (AHCC_ROS_NODES): the C++
# node loads no cv2 wheel, and its plan is written and checked against the Detector by test_plan.
# tests/test_fuzz_cascade.py does not run there: it imports no cv2 and feeds only the engine (the XML
# loader and the native code), which imports no cv2 either, so its results cannot change with the
# wheel; `make test` has just run it against the same build.
CV5_TESTS ?= tests --ignore=tests/test_ros.py --ignore=tests/test_fuzz_cascade.py
test-cv5: setup
	rm -rf $(VENV)-cv5 && cp -a $(VENV) $(VENV)-cv5 && rm -f $(VENV)-cv5/.deps $(VENV)-cv5/.installed
	$(VENV)-cv5/bin/python -m pip install -q --no-compile "opencv-python-headless>=5"
	$(VENV)-cv5/bin/python -m pip install -q --force-reinstall --no-deps build/wheels/*.whl
	$(VENV)-cv5/bin/python -c "import cv2, sys; sys.exit(cv2.__version__.split('.')[0] != '5')"
	$(VENV)-cv5/bin/python -m pytest $(CV5_TESTS) -q -p no:cacheprovider $(XDIST)
	AHCC_ROS_NODES=python $(VENV)-cv5/bin/python -m pytest tests/test_ros.py -q -p no:cacheprovider

# CI checks OpenCV 5 in two runs instead of a third whole one: the sanitizer subset (test-sanitize-ci)
# runs beside the 5.x wheel (SAN_OPENCV), and test-cv5-ci runs, beside it in the plain build, the
# modules that the subset leaves out and that call cv2 (ahcc fit and rendered scenes: image reading,
# warping, blurring and encoding) and the Python ROS node. The rest of what the subset leaves out
# checks the engine or the NumPy reference against OpenCV (a 4.x claim, which make test checks) or
# against each other; `make test-cv5` runs the whole suite beside 5.x.
CV5_CI_TESTS := tests/test_fit.py tests/test_synth.py
test-cv5-ci:
	$(MAKE) test-cv5 CV5_TESTS="$(CV5_CI_TESTS)"

# Remake the bundled models with `ahcc fit` (msl: robocup_msl training split; orange: orange_ball and
# robocup_msl training splits) and measure every bundled model on the held-out frames (index % 5 == 4)
# into models/models.json (scripts/make_models.py). About 75 minutes here, estimated (2026-12-21: robocup_msl's fit took 23.7).
models: setup
	$(PY) scripts/make_models.py

# What 25, 50 and 100 labelled robocup_msl frames buy when the bundled white is adapted to them
# (ahcc fit --init white; held-out figures in docs/training.md, "Adapting a model"): about 5 minutes.
adapt-curve: setup
	$(PY) scripts/adapt_curve.py

bench: setup
	$(PY) -m pytest bench -q

typecheck: setup
	$(PY) -m mypy

clean:
	rm -rf build $(VENV) $(VENV)-cv5 out .pytest_cache .benchmarks

# --- hardening (issue 7): sanitizer build, fuzzing, leak and concurrency measurements ---------------
# test-sanitize: a second venv (.venv-san, the same packages as .venv) with the wheel built with
# -DAHCC_SANITIZE=ON (-fsanitize=address,undefined) in build/san, and the test suite run with gcc's
# libasan preloaded into the (uninstrumented) Python. LeakSanitizer is off for the Python process
# (CPython and NumPy keep interned objects until exit); leaks are measured by bench/test_bench_hardening.py
# and the valgrind run of `make valgrind`. SAN_TESTS picks what runs (default: the whole suite).
SAN_VENV ?= .venv-san
SAN_TESTS ?= tests
# CI's subset: everything but the NumPy-reference sweep (test_reference), the ROS subprocess tests
# (their frame-rate assertions assume an uninstrumented node: under ASan one missed its 90 % of frames
# received when the second core was busy) and the two 22-cascade OpenCV sweeps of test_cascade (the
# same engine code runs in test_cascade's other tests on real photos), and test_fit (ahcc fit's whole
# recipe, minutes of cascade training: the trainer's native code runs under ASan in test_train) and
# test_synth (rendered scenes: NumPy and cv2 only, none of our native code), and the error tests run
# against the NumPy reference instead of the engine (ids with "ahcc_native.reference": no native code), and
# test_field_hue's comparison with the NumPy reference pipeline (36 s of NumPy under ASan for one native
# detect(), which test_plan runs on the same frame and model).
# The fuzz tests of mutated cascade files stay out too (their time is the Python XML parser's; the
# loader and the engine they feed run under the sanitizer when make fuzz replays the coverage-guided
# cascade_xml inputs, which reach further). SAN_CI_DESELECT leaves out single tests whose native code
# runs under the sanitizer in a cheaper test of the same subset, measured under ASan on 2026-12-21:
# - test_train's mining against the NumPy reader with two stages (101 s: the reference drives the
#   cascade one window per call; the native mining runs in the stage-0 variants and in every training);
# - test_train's scalar-root retraining (49 s: test_split_search_is_the_same_at_every_simd_level
#   compares the scalar and vector root searches directly);
# - seven of the nine stage subsets of the native-against-Python-orchestration comparison (73 s: every
#   subset runs natively in test_native_equals_reference_on_the_analysis_image);
# - two of the six tree sizes of test_deep_haar_trees (22 s: 7, 8, 32 and 33 nodes keep every size
#   class of the vector walk and its edges).
# The whole suite (make test-sanitize) takes about 30 minutes here, three times the subset.
SAN_CI_DESELECT := $(addprefix --deselect ,\
  tests/test_train.py::test_mining_follows_the_reference_reader[2-1] \
  tests/test_train.py::test_mining_follows_the_reference_reader[2-2] \
  tests/test_train.py::test_vector_root_search_does_not_change_the_result \
  $(foreach s,cascade cascade+hough hull+cascade hull+cascade+hough hsv+cascade hsv+cascade+hough hull+hsv+cascade,\
    tests/test_pipeline.py::test_native_pipeline_equals_python_orchestration_on_real_frames[$(s)]) \
  tests/test_cascade.py::test_deep_haar_trees[3] tests/test_cascade.py::test_deep_haar_trees[12])
SAN_CI_TESTS ?= tests --ignore=tests/test_reference.py --ignore=tests/test_ros.py --ignore=tests/test_fit.py --ignore=tests/test_synth.py \
  -k "not equals_opencv_on_real_photos and not truncated_cascades_equal_opencv and not ahcc_native.reference \
  and not native_and_reference_agree_where_the_field_moves and not test_mutated_cascade" $(SAN_CI_DESELECT)
# libstdc++ is preloaded too: Python does not link it, and ASan's __cxa_throw interceptor must find it
# at start-up (else the first C++ exception aborts with "CHECK failed: real___cxa_throw").
# Python keeps its own small-object allocator (pymalloc) by default: the native code reads NumPy buffers
# and std:: containers, which come from malloc and are checked either way, and PYTHONMALLOC=malloc slows
# the Python-bound tests under ASan (2026-12-21: a mutated-cascade fuzz test 14.9 s against 7.4 s, five
# mixed tests 175 s against 143 s). `make test-sanitize SAN_PYTHONMALLOC=malloc` checks Python's objects too.
SAN_PYTHONMALLOC ?= pymalloc
SAN_ENV = LD_PRELOAD=$$(gcc -print-file-name=libasan.so):$$(gcc -print-file-name=libstdc++.so) PYTHONMALLOC=$(SAN_PYTHONMALLOC) \
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The sanitizer build is optimised at -O1 (ASan's own advice), not the release -O3: on 2026-12-20 it
# compiled in 132 s against 305 s, and 20 native-heavy tests under ASan took 160 s against 164 s.
SAN_OPT ?= -O1 -DNDEBUG
FUZZ_SECONDS ?= 20
FUZZ_SEED ?= 1
FUZZ_LONG_RUNS ?= 1000000
FUZZ_TARGETS := cascade_xml vec datasets image_api plan

.PHONY: test-sanitize test-sanitize-ci fuzz fuzz-long valgrind

# The sanitizer venv is a copy of the test venv (the same packages; 5 s, where installing them again
# took 55 s) with SAN_OPENCV, the newest OpenCV 5 wheel by default: the sanitizer subset then checks
# the package beside 5.x too (see test-cv5-ci); its tests that compare against cv2.CascadeClassifier
# skip there, and their native code runs under the sanitizer in the engine-against-NumPy-reference
# tests on the same cascades. `make test-sanitize SAN_OPENCV="opencv-python-headless<5"` runs beside
# 4.x. Its bin/ scripts still name the old venv's python, so it is only run as `bin/python -m`.
SAN_OPENCV ?= opencv-python-headless>=5
$(SAN_VENV)/.deps: $(VENV)/.deps
	rm -rf $(SAN_VENV) && cp -a $(VENV) $(SAN_VENV) && rm -f $(SAN_VENV)/.deps $(SAN_VENV)/.installed
	$(SAN_VENV)/bin/python -m pip install -q --no-compile "$(SAN_OPENCV)"
	touch $@

$(SAN_VENV)/.installed: $(SAN_VENV)/.deps $(SOURCES)
	rm -rf build/san/wheels
	$(SAN_VENV)/bin/python -m pip wheel -q --no-build-isolation --no-deps -w build/san/wheels \
	  -Ccmake.define.AHCC_SANITIZE=ON -Ccmake.define.AHCC_ROS_NODE=OFF "-Ccmake.define.CMAKE_CXX_FLAGS_RELEASE=$(SAN_OPT)" \
	  -Cbuild-dir=build/san/{wheel_tag} .
	$(SAN_VENV)/bin/python -m pip install -q --force-reinstall --no-deps build/san/wheels/*.whl
	touch $@

test-sanitize: $(SAN_VENV)/.installed
	$(SAN_ENV) $(SAN_VENV)/bin/python -m pytest $(SAN_TESTS) -q -p no:cacheprovider

test-sanitize-ci: $(SAN_VENV)/.installed
	$(SAN_ENV) $(SAN_VENV)/bin/python -m pytest $(SAN_CI_TESTS) -q -p no:cacheprovider $(XDIST)

# Fuzzing (fuzz/README.md): every target FUZZ_SECONDS (CI: 20 s each), or FUZZ_LONG_RUNS executions
# each, coverage-guided in the plain build; then every input the fuzzer kept, the seeds and the
# regressions run again under the sanitizer build. Summaries in out/fuzz/, crashes in out/fuzz/<target>/.
fuzz: setup $(SAN_VENV)/.installed
	$(PY) fuzz/run.py --seconds $(FUZZ_SECONDS) --seed $(FUZZ_SEED) $(FUZZ_TARGETS)
	$(SAN_ENV) $(SAN_VENV)/bin/python fuzz/run.py --replay $(FUZZ_TARGETS)

fuzz-long: setup $(SAN_VENV)/.installed
	$(PY) fuzz/run.py --runs $(FUZZ_LONG_RUNS) $(FUZZ_TARGETS)
	$(SAN_ENV) $(SAN_VENV)/bin/python fuzz/run.py --replay $(FUZZ_TARGETS)

# valgrind memcheck of a short detect + train run (scripts/memcheck.py; a few minutes)
valgrind: setup
	$(PY) scripts/memcheck.py
