#!/usr/bin/env bash
# RosNavigation.*: installs the build into a scratch prefix, starts a roscore of its own on a free port, launches
# navigation.launch (frtree_sim_node + frtree_navigation_node) from the install tree on SCENARIO at a real-time
# factor of 2, and runs tests/ros/navigation_client.py (a goal canceled stops the robot; a goal through the move_base
# action is SUCCEEDED with no collision). Always stops what it started; every step has a time limit.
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
