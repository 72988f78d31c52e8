#!/usr/bin/env bash
# The rviz picture of docs/ros.md: installs BUILD into a scratch prefix, starts a roscore of its own, launches
# navigation.launch with rviz:=true inside a virtual X server (Xvfb, software OpenGL), sends the scenario's goal,
# and after SECONDS of wall time saves the screen as OUT (PNG). Needs xvfb and imagemagick (apt-get install xvfb
# imagemagick) besides the ROS packages of scripts/install-deps.sh --ros.
# Usage: scripts/ros-screenshot.sh BUILD_DIR SCENARIO OUT.png [SECONDS (default 25)]
set -euo pipefail
source=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath "$1")
scenario=$(realpath "$2")
out=$(realpath -m "$3")
seconds=${4:-25}
work=$build/ros_screenshot
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=tests/ros/common.sh
source "$source/tests/ros/common.sh"

display=:$((90 + RANDOM % 9))
setsid Xvfb "$display" -screen 0 1400x900x24 > "$work/xvfb.log" 2>&1 &
groups+=($!)
export DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1
install_and_start_roscore
start_roslaunch navigation.launch scenario:="$scenario" rviz:=true
sleep 8  # rviz and the nodes come up
goal=$(/usr/bin/python3 -c 'import sys, yaml; g = yaml.safe_load(open(sys.argv[1]))["goal"]; print("%r %r" % (g[0], g[1]))' "$scenario")
read -r gx gy <<< "$goal"
timeout 20 rostopic pub -1 /move_base_simple/goal geometry_msgs/PoseStamped \
    "{header: {frame_id: map}, pose: {position: {x: $gx, y: $gy}, orientation: {w: 1.0}}}" > "$work/goal.log" 2>&1
sleep "$seconds"
import -display "$display" -window root -crop 1200x700+0+0 +repage "$out"
echo "wrote $out"
