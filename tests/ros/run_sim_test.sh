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

groups=()
stop() {
    # roscore and roslaunch shut their nodes down on SIGINT; what is left after 5 s is killed.
    local pid
    for pid in "${groups[@]}"; do kill -INT -- "-$pid" 2>/dev/null || true; done
    for _ in $(seq 50); do
        local alive=0
        for pid in "${groups[@]}"; do kill -0 -- "-$pid" 2>/dev/null && alive=1; done
        [ $alive -eq 0 ] && return
        sleep 0.1
    done
    for pid in "${groups[@]}"; do kill -KILL -- "-$pid" 2>/dev/null || true; done
}
show_logs() {
    echo "--- roscore"; cat "$work/roscore.log" || true
    echo "--- roslaunch"; cat "$work/roslaunch.log" || true
}
trap stop EXIT

timeout 120 cmake --install "$build" --prefix "$work/install" > "$work/install.log"
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$work/ros_home
unset ROS_HOSTNAME
# Each in a session of its own (setsid), so that stop() reaches its children through the process group.
setsid roscore -p "$port" > "$work/roscore.log" 2>&1 &
groups+=($!)
if ! timeout 30 /usr/bin/python3 -c '
import rosgraph, time
while not rosgraph.is_master_online():
    time.sleep(0.1)'; then
    echo "FAILED: roscore did not come up on port $port"; show_logs; exit 1
fi
# shellcheck source=/dev/null
source "$work/install/share/ompl_frtree/setup.bash"
# The acceleration limits replace the scenario robot's, if it has any: the client checks the ramp at 2 m/s^2 and
# takes the yaw rate (100 rad/s^2: within one 20 ms step) as instant.
setsid roslaunch ompl_frtree sim.launch scenario:="$source/tests/ros/sim_test.yaml" max_acceleration:=2.0 \
    max_yaw_acceleration:=100.0 > "$work/roslaunch.log" 2>&1 &
groups+=($!)
if ! timeout 120 /usr/bin/python3 "$source/tests/ros/sim_client.py" "$source/tests/ros/sim_test.yaml"; then
    show_logs; exit 1
fi
