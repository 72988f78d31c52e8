# Shared by the ROS integration test scripts (sourced): a scratch install of the build, a roscore of its own on a
# free port, processes started in their own sessions, and stopping all of them on exit. Expects $build and $work.
# shellcheck shell=bash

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

# Installs the build into $work/install and starts roscore on a free port (ROS_MASTER_URI exported).
install_and_start_roscore() {
    timeout 120 cmake --install "$build" --prefix "$work/install" > "$work/install.log"
    local port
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
}

# roslaunch ompl_frtree ARGS..., in the background, logged to $work/roslaunch.log.
start_roslaunch() {
    setsid roslaunch ompl_frtree "$@" > "$work/roslaunch.log" 2>&1 &
    groups+=($!)
}
