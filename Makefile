# vision_pick_place: the two commands are `make demo` and `make test`.
SHELL := /bin/bash
# Debian's python3 and ROS tools first: a python3 from pyenv or a venv lacks the ROS modules.
export PATH := /usr/bin:/bin:$(PATH)
export ROS_PYTHON_VERSION := 3
ROOT := $(CURDIR)
WS := $(ROOT)/catkin_ws
JOBS ?= 2
CATKIN_ARGS := -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON
DEVEL := source $(WS)/devel/setup.bash
RESULTS := $(ROOT)/results

.PHONY: all deps build test demo format clean

all: build

deps:
	@scripts/install-deps.sh

build: deps
	@cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS)

# Every gtest and rostest through catkin's run_tests, then one closing line.
test: build
	@rm -rf $(WS)/build/test_results
	@cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS) run_tests 2>&1 | tee $(WS)/run_tests.log | grep -E '^\[ *(RUN|  *OK|  FAILED) |^\[==|tests? (passed|failed)|Error|error:' || true
	@scripts/test_summary.py $(WS)/build/test_results

# The main job: the scene rendered offscreen from the observe pose and the overview camera.
demo: build
	@mkdir -p $(RESULTS)/demo
	@$(DEVEL) && $(WS)/devel/lib/vpp_sim/render_scene --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/demo

format:
	@find src test -name '*.cpp' -o -name '*.h' | xargs clang-format -i

clean:
	rm -rf $(WS)/build $(WS)/devel $(WS)/run_tests.log
