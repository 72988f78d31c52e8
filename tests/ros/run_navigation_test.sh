#!/usr/bin/env bash
# RosNavigation.*: installs the build into a scratch prefix, starts a roscore of its own on a free port, launches
# navigation.launch (frtree_sim_node + frtree_navigation_node) from the install tree on SCENARIO at a real-time
# factor of 2, and runs tests/ros/navigation_client.py (a goal canceled stops the robot; a goal through the move_base
# action is SUCCEEDED with no collision); frtree_replay (where built) runs on the bag recorded meanwhile and prints a
# line per scan; then a bad parameter ends the node with exit code 2. Always
# stops what it started; every step has a time limit.
# Usage: run_navigation_test.sh BUILD_DIR SOURCE_DIR SCENARIO NAME
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
scenario=$(realpath "$3")
work=$build/ros_navigation_test_$4
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=tests/ros/common.sh
source "$source/tests/ros/common.sh"

install_and_start_roscore
# The simulator is paced by the wall clock, so on a loaded machine the robot can lag its plan: a CI run's Jackal
# touched the world's bound with the default 5 mm safety margin (1.5 cm from what the scans saw, in all). 2 cm.
start_roslaunch navigation.launch scenario:="$scenario" real_time_factor:=2.0 safety_margin:=0.02
replay=$work/install/lib/ompl_frtree/frtree_replay
if [ -x "$replay" ]; then
    # The run's scans and odometry, for frtree_replay below; stopped with SIGINT, which closes the bag.
    setsid rosbag record -O "$work/run.bag" /scan /odom /tf_static __name:=recorder > "$work/rosbag.log" 2>&1 &
    recorder=$!
    groups+=($recorder)
fi
if ! timeout 240 /usr/bin/python3 "$source/tests/ros/navigation_client.py" "$scenario"; then
    show_logs; exit 1
fi
if [ -x "$replay" ]; then
    kill -INT -- "-$recorder"
    for _ in $(seq 100); do kill -0 -- "-$recorder" 2>/dev/null || break; sleep 0.1; done
    goal=$(/usr/bin/python3 -c 'import sys, yaml; g = yaml.safe_load(open(sys.argv[1]))["goal"]; print("%r,%r" % (g[0], g[1]))' "$scenario")
    if ! timeout 120 "$replay" "$work/run.bag" --goal "$goal" --scenario "$scenario" > "$work/replay.log" 2> "$work/replay.err"; then
        echo "FAILED: frtree_replay:"; tail -20 "$work/replay.log" "$work/replay.err"; exit 1
    fi
    scans=$(grep -c '^scan ' "$work/replay.log" || true)
    planned=$(grep -c '^scan [0-9.]* navigating command .* plan [1-9]' "$work/replay.log" || true)
    if [ "$scans" -lt 100 ] || [ "$planned" -lt 10 ] || ! tail -1 "$work/replay.log" | grep -q '^end: '; then
        echo "FAILED: frtree_replay printed $scans scan lines, $planned with a plan:"; tail -20 "$work/replay.log"; exit 1
    fi
    echo "ok: frtree_replay on the recorded bag: $scans scans, $planned with a plan; $(tail -1 "$work/replay.log")"
    code=0
    "$replay" "$work/run.bag" > "$work/replay_bad.log" 2>&1 || code=$?
    if [ "$code" -ne 2 ] || ! grep -q -- "--goal: required" "$work/replay_bad.log"; then
        echo "FAILED: frtree_replay without --goal gave exit code $code:"; cat "$work/replay_bad.log"; exit 1
    fi
    echo "ok: frtree_replay without --goal ends with exit code 2 naming it"
fi
# A parameter out of FRTree's range, or a footprint that is not a polygon, ends the node with exit code 2 and the
# parameter's name.
bad_parameter() {
    local name=$1 code=0
    shift
    timeout 30 "$work/install/lib/ompl_frtree/frtree_navigation_node" __name:=bad_parameter "$@" \
        > "$work/bad_parameter.log" 2>&1 || code=$?
    if [ "$code" -ne 2 ] || ! grep -q "~$name" "$work/bad_parameter.log"; then
        echo "FAILED: a bad ~$name gave exit code $code:"; cat "$work/bad_parameter.log"; exit 1
    fi
    echo "ok: a bad ~$name ends the node with exit code 2 naming it"
}
bad_parameter max_speed _max_speed:=-1
bad_parameter footprint "_footprint:=[[0, 0], [1, 0]]"
