#!/usr/bin/env bash
# RosNavigation.*: installs the build into a scratch prefix, starts a roscore of its own on a free port, launches
# navigation.launch (frtree_sim_node + frtree_navigation_node) from the install tree on SCENARIO at a real-time
# factor of 2, and runs tests/ros/navigation_client.py (a goal canceled stops the robot; a goal through the move_base
# action is SUCCEEDED with no collision), then checks that a bad parameter ends the node with exit code 2. Always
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
start_roslaunch navigation.launch scenario:="$scenario" real_time_factor:=2.0
if ! timeout 240 /usr/bin/python3 "$source/tests/ros/navigation_client.py" "$scenario"; then
    show_logs; exit 1
fi
# A parameter out of FRTree's range ends the node with exit code 2 and the parameter's name.
code=0
timeout 30 "$work/install/lib/ompl_frtree/frtree_navigation_node" __name:=bad_parameter _max_speed:=-1 \
    > "$work/bad_parameter.log" 2>&1 || code=$?
if [ "$code" -ne 2 ] || ! grep -q "~max_speed" "$work/bad_parameter.log"; then
    echo "FAILED: a bad ~max_speed gave exit code $code:"; cat "$work/bad_parameter.log"; exit 1
fi
echo "ok: a bad ~max_speed ends the node with exit code 2 naming it"
