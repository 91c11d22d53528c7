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

.PHONY: all deps build install lint test fuzz demo viz readme-figures param-docs part-models bench-sim bench-pose bench-part-pose bench-parts bench-mixed bench-perception bench-plan bench-collision bench-task bench-clutter bench-conveyor bench-soak bench-chaos bench-handeye handeye calibrate format clean

all: build

deps:
	@scripts/install-deps.sh

# catkin snapshots the environment for run_tests (build/catkin_generated/setup_cached.sh)
# when cmake first runs, before devel/lib/python3/dist-packages exists: without a second
# configure the python test nodes of a fresh clone cannot import vpp_msgs.
build: deps
	@cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS)
	@cd $(WS) && grep -q dist-packages build/catkin_generated/setup_cached.sh || \
	  catkin_make $(CATKIN_ARGS) --force-cmake -j$(JOBS) > build/reconfigure.log 2>&1

# Every gtest and rostest through catkin's run_tests, then one closing line. Test
# binaries are built first so a compile error fails loudly; run_tests' own output goes to
# catkin_ws/run_tests.log and the summary reads the result XML.
test: build
	@rm -rf $(WS)/build/test_results
	@set -o pipefail; cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS) tests 2>&1 | tail -n 40 > $(WS)/build_tests.log \
	  || { cat $(WS)/build_tests.log; echo "make test: building the tests failed"; echo "0 passed, 1 failed"; exit 1; }
	@cd $(WS) && catkin_make $(CATKIN_ARGS) -j1 run_tests > $(WS)/run_tests.log 2>&1 \
	  || echo "make test: run_tests reported failures (details in catkin_ws/run_tests.log)"
	@$(MAKE) --no-print-directory install > $(WS)/build/install.log 2>&1 || echo "make test: catkin_make install failed (catkin_ws/build/install.log)"
	@scripts/check_install.py || echo "make test: the workspace checks failed (above)"
	@scripts/run_fuzz.py --seconds $(FUZZ_SECONDS) --seed $(FUZZ_SEED) --jobs $(JOBS) || echo "make test: fuzzing failed (details above)"
	@scripts/test_summary.py $(WS)/build/test_results

# The install space (catkin_ws/install): source catkin_ws/install/setup.bash and roslaunch
# from there, or copy it to the robot's PC.
install: build
	@cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS) install

# Debian's catkin_lint on the workspace (make test runs it too).
lint: deps
	@catkin_lint -W1 $(WS)/src

# libFuzzer targets (test/fuzz, built with clang): the perception core on random images,
# the trajectory validator on random trajectories; FUZZ_SECONDS each. make test runs them.
FUZZ_SECONDS ?= 30
FUZZ_SEED ?= 1
fuzz: deps
	@scripts/run_fuzz.py --seconds $(FUZZ_SECONDS) --seed $(FUZZ_SEED) --jobs $(JOBS)

# The main job, headless: the scene rendered from the observe pose and the overview
# camera, then the simulator node with the arm driven to q_observe and its first wrist
# frame overlaid with the ground-truth cube edges; then the whole system picks the default
# scene's three cubes and places them in the bowl, on the shelf and on the table spot,
# recorded (pick_place.bag) and judged from ground truth (summary.json). Its own ROS
# master, on loopback.
DEMO_PORT ?= 11411
demo: build
	@mkdir -p $(RESULTS)/demo
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/render_scene --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/demo
	@$(DEVEL) && export ROS_MASTER_URI=http://127.0.0.1:$(DEMO_PORT) ROS_IP=127.0.0.1 && \
	  roslaunch -p $(DEMO_PORT) vision_pick_place demo.launch out_dir:=$(RESULTS)/demo
	@cat $(RESULTS)/demo/observe_summary.json
	@$(DEVEL) && export ROS_MASTER_URI=http://127.0.0.1:$(DEMO_PORT) ROS_IP=127.0.0.1 && \
	  roslaunch -p $(DEMO_PORT) vision_pick_place demo_pick_place.launch out_dir:=$(RESULTS)/demo
	@cat $(RESULTS)/demo/summary.json
	@$(MAKE) --no-print-directory viz BAG=$(RESULTS)/demo/pick_place.bag

# A recorded run rendered offscreen: rviz under Xvfb plays the bag (use_sim_time), an MP4 of
# it and PNG keyframes at each task phase, and the plots of the bag, into <bag>_viz/.
BAG ?= $(RESULTS)/demo/pick_place.bag
VIZ_RATE ?= 1.0
viz: build
	@$(DEVEL) && /usr/bin/python3 scripts/viz_bag.py --bag $(BAG) --rate $(VIZ_RATE)

# The README's pictures, from the last `make demo` (results/ is not committed; docs/ is).
readme-figures:
	@test -d $(RESULTS)/demo/pick_place_viz || { echo "readme-figures: run make demo first"; exit 1; }
	@mkdir -p docs && cp $(addprefix $(RESULTS)/demo/pick_place_viz/,key_servo.png timeline.png ibvs.png) docs/
	@echo "readme-figures: docs/key_servo.png docs/timeline.png docs/ibvs.png"

# Simulator benchmark: real-time factor with and without the camera, frame time, memory.
SIM_SECONDS ?= 20
bench-sim: build
	@mkdir -p $(RESULTS)/bench/sim
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/bench_sim --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/bench/sim --seconds $(SIM_SECONDS)

# Planning benchmark: IK, the seed's PRM table (Table 3) and every planner on seeded
# pick / place / home queries, re-checked by MuJoCo; OMPL benchmark logs under ompl/.
QUERIES ?= 100
bench-plan: build
	@mkdir -p $(RESULTS)/bench/plan
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/bench_plan --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/bench/plan --queries $(QUERIES) --seed $(SEED)
	@/usr/bin/python3 scripts/plot_plan.py $(RESULTS)/bench/plan

# The planner's collision model against FCL (libfcl 0.7) on bench-plan's queries, parts lying
# on the table and parts held: time per query and the verdict at the planning margin.
COLLISION_TRIALS ?= 500
bench-collision: build
	@mkdir -p $(RESULTS)/bench/collision
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/bench_collision --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/bench/collision --queries $(QUERIES) \
	  --trials $(COLLISION_TRIALS) --seed $(SEED)

# Pose benchmark (seed 3.2 and the tilted general case) and perception timing.
TRIALS ?= 1000
SEED ?= 1
bench-pose: build
	@mkdir -p $(RESULTS)/bench/pose
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/bench_pose --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/bench/pose --trials $(TRIALS) --seed $(SEED)
	@/usr/bin/python3 scripts/plot_pose.py $(RESULTS)/bench/pose

# Parts without markers: their pose at q_observe from the depth and ViSP's tracker, per
# part and feature set (TRIALS per part, default 20 here); VISIBILITY: the tracker's hidden-face
# test, auto, scanline or facing (PartTrackerOptions::Visibility).
VISIBILITY ?= auto
bench-part-pose: build
	@mkdir -p $(RESULTS)/bench/part_pose
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/bench_part_pose --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/bench/part_pose --trials $(TRIALS_PARTS) --seed $(SEED) \
	  --visibility $(VISIBILITY)
	@/usr/bin/python3 scripts/plot_part_pose.py $(RESULTS)/bench/part_pose

bench-perception: build
	@mkdir -p $(RESULTS)/bench/perception
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/bench_pose --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/bench/perception --trials 200 --seed $(SEED) --mode timing

# Task benchmark: randomised trials (cube pose and resting face, target region and yaw)
# on JOBS (default 2) independent cells, each its own ROS master on loopback; ground
# truth judges.
# TRIALS defaults to 50 here (bench-pose's default is 1000).
# BACKEND=slurm: the trials as a Slurm job array of SHARDS tasks (README, "On a cluster").
# MOUNT_ERROR="tx ty tz roll pitch yaw" (mm, deg) puts the simulated camera off its mount;
# CAMERA_MOUNT=file runs the cells on a hand-eye calibration (make handeye writes one).
BACKEND ?= local
MOUNT_ERROR ?=
CAMERA_MOUNT ?=
TASK_SUFFIX ?=
# TAGGED=N: each trial a marked cube and N tagged cubes (config/tags.yaml), the goal naming
# one tagged cube by a random one of its tag ids.
TAGGED ?= 0
# BOXES=N: and N tagged boxes (40 x 60 x 30 mm), the goal naming one of the tagged objects.
BOXES ?= 0
# PARTS=all (or kinds, comma separated): one part without markers a trial, named by the goal.
PARTS ?=
SHARDS ?= 4
TRIALS_PARTS = $(if $(filter command line environment,$(origin TRIALS)),$(TRIALS),20)
TRIALS_TASK = $(if $(filter command line environment,$(origin TRIALS)),$(TRIALS),50)
bench-task: build
	@mkdir -p $(RESULTS)/bench/task
	@$(DEVEL) && /usr/bin/python3 scripts/bench_task.py --trials $(TRIALS_TASK) --seed $(SEED) \
	  --jobs $(JOBS) --backend $(BACKEND) --shards $(SHARDS) --out $(RESULTS)/bench/task$(TASK_SUFFIX) \
	  --camera-mount "$(CAMERA_MOUNT)" --camera-mount-error "$(MOUNT_ERROR)" --tagged $(TAGGED) --boxes $(BOXES) \
	  --parts "$(PARTS)"

# Parts without markers: bench-task with every part kind in turn (or PARTS=kinds), one part a
# trial. Not into the bowl by default: its final look merges the part with the bowl's wall.
PART_REGIONS ?= table_spot,shelf
bench-parts: build
	@mkdir -p $(RESULTS)/bench/parts
	@$(DEVEL) && /usr/bin/python3 scripts/bench_task.py --trials $(TRIALS_TASK) --seed $(SEED) \
	  --jobs $(JOBS) --out $(RESULTS)/bench/parts --parts $(or $(PARTS),all) --regions $(PART_REGIONS)

# Mixed scenes: SCENES scenes of 3 to 6 objects (parts, marked cubes, tagged boxes and one
# unknown object, config/parts.yaml's unknown_objects), a goal per named object, to a row of
# three on the table, the shelf and a slot on the right; ground truth judges each and what else moved.
bench-mixed: build
	@mkdir -p $(RESULTS)/bench/mixed
	@$(DEVEL) && /usr/bin/python3 scripts/bench_mixed.py --scenes $(SCENES) --seed $(SEED) --jobs $(JOBS) \
	  --out $(RESULTS)/bench/mixed

# Clutter: SCENES scenes of 3 to 6 cubes (centres >= 6.5 cm apart), each cleared by one
# all_cubes goal into a row; ground truth judges placements and disturbed neighbours.
SCENES ?= 10
TOWERS ?= 0
TOUCHING ?= 0
bench-clutter: build
	@mkdir -p $(RESULTS)/bench/clutter
	@$(DEVEL) && /usr/bin/python3 scripts/bench_clutter.py --scenes $(SCENES) --seed $(SEED) \
	  --touching $(TOUCHING) --towers $(TOWERS) --out $(RESULTS)/bench/clutter

# Conveyor: per belt speed, CUBES cubes fed GAP m apart and taken off the moving belt into a row
# on the table (each speed a cell of its own, JOBS at a time); results/bench/conveyor.
SPEEDS ?= 0.05,0.1,0.2,0.3
CUBES ?= 8
GAP ?= 0.8
bench-conveyor: build
	@mkdir -p $(RESULTS)/bench/conveyor
	@$(DEVEL) && /usr/bin/python3 scripts/bench_conveyor.py --speeds $(SPEEDS) --cubes $(CUBES) --gap $(GAP) \
	  --seed $(SEED) --jobs $(JOBS) --out $(RESULTS)/bench/conveyor

# Soak: one cell places SOAK_CUBES cubes in succession (a fresh one spawned each time)
# while every node's memory is sampled; results/bench/soak/summary.json.
SOAK_CUBES ?= 100
bench-soak: build
	@mkdir -p $(RESULTS)/bench/soak
	@$(DEVEL) && /usr/bin/python3 scripts/bench_soak.py --cubes $(SOAK_CUBES) --seed $(SEED) --out $(RESULTS)/bench/soak

# Chaos: RUNS pick-and-place goals on JOBS cells, a seeded random fault injected at a
# seeded random moment of each (a node killed or stopped, the clock paused, frames dropped,
# delayed or black, the held cube knocked out); a failed goal is sent once more; ground
# truth judges. results/bench/chaos/summary.json, runs.csv, outcomes.png.
# FAULTS=kind,kind: only those kinds (bench_chaos_node.cpp lists them); REGIONS=bowl,shelf:
# goals to those places only.
RUNS ?= 20
FAULTS ?=
REGIONS ?=
bench-chaos: build
	@mkdir -p $(RESULTS)/bench/chaos$(TASK_SUFFIX)
	@$(DEVEL) && /usr/bin/python3 scripts/bench_chaos.py --runs $(RUNS) --seed $(SEED) --jobs $(JOBS) \
	  --faults "$(FAULTS)" --regions "$(REGIONS)" --out $(RESULTS)/bench/chaos$(TASK_SUFFIX)

# Eye-in-hand calibration (launch/handeye.launch): the arm visits POSES views of the tag
# board, results/handeye/camera_mount.yaml is written (launch with camera_mount:= it), and in
# simulation the result is judged against the true mount (MOUNT_ERROR, else sim.yaml's).
POSES ?= 12
HANDEYE_PORT ?= 11911
handeye: build
	@mkdir -p $(RESULTS)/handeye
	@$(DEVEL) && export ROS_MASTER_URI=http://127.0.0.1:$(HANDEYE_PORT) ROS_IP=127.0.0.1 && \
	  roslaunch -p $(HANDEYE_PORT) vision_pick_place handeye.launch poses:=$(POSES) \
	  out_file:=$(RESULTS)/handeye/camera_mount.yaml summary_file:=$(RESULTS)/handeye/summary.json \
	  camera_mount_error:="$(MOUNT_ERROR)"
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/handeye_error --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --mount $(RESULTS)/handeye/camera_mount.yaml --mount-error "$(MOUNT_ERROR)" \
	  --summary $(RESULTS)/handeye/summary.json
	@cat $(RESULTS)/handeye/summary.json

# The hand-eye study without ROS: error against the true mount by pose count and pixel noise.
bench-handeye: build
	@mkdir -p $(RESULTS)/bench/handeye
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/bench_handeye --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/bench/handeye --seed $(SEED) \
	  $(if $(MOUNT_ERROR),--mount-error "$(MOUNT_ERROR)",)
	@/usr/bin/python3 scripts/plot_handeye.py $(RESULTS)/bench/handeye

# Calibrate the wrist camera from simulated checkerboard views (replaces the seed's MATLAB step).
calibrate: build
	@mkdir -p $(RESULTS)/calibration
	@$(DEVEL) && $(WS)/devel/lib/vpp_eval/calibrate_camera --urdf $(ROOT)/urdf/iiwa14_2f85.urdf \
	  --config $(ROOT)/config --out $(RESULTS)/calibration

# The package READMEs' parameter tables, rewritten from the nodes' *_node_params.h
# (test_param_docs fails when they differ).
param-docs: build
	@cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS) test_param_docs > /dev/null
	@VPP_WRITE_PARAM_DOCS=1 $(WS)/devel/lib/vision_pick_place/test_param_docs --gtest_filter='*ReadmeTable*'

# The parts' ViSP .cao models and reference .obj meshes, rewritten from config/parts.yaml
# (test_vpp_world fails when they differ).
part-models: build
	@$(WS)/devel/lib/vpp_world/part_models $(ROOT)/config/parts.yaml $(ROOT)/config/parts

format:
	@find src test -name '*.cpp' -o -name '*.h' | xargs clang-format -i

clean:
	rm -rf $(WS)/build $(WS)/devel $(WS)/run_tests.log
