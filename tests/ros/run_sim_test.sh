#!/usr/bin/env bash
# RosSim.DrivesAndReportsCollision: installs the build into a scratch prefix, starts a roscore of its own on a free
# port, launches frtree_sim_node from the install tree with roslaunch (sim.launch) on tests/ros/sim_test.yaml, and
# runs tests/ros/sim_client.py against it (odom follows cmd_vel within the limits, tf and the scan, a stale command
# stops the robot, collision turns true in the wall). Always stops what it started; every step has a time limit.
# Usage: run_sim_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
work=$build/ros_sim_test
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=tests/ros/common.sh
source "$source/tests/ros/common.sh"

install_and_start_roscore
# The acceleration limits replace the scenario robot's, if it has any: the client checks the ramp at 2 m/s^2 and
# takes the yaw rate (100 rad/s^2: within one 20 ms step) as instant.
start_roslaunch sim.launch scenario:="$source/tests/ros/sim_test.yaml" max_acceleration:=2.0 max_yaw_acceleration:=100.0
if ! timeout 120 /usr/bin/python3 "$source/tests/ros/sim_client.py" "$source/tests/ros/sim_test.yaml"; then
    show_logs; exit 1
fi
