#!/usr/bin/env bash
# Installs every build, test and tool dependency of ompl_frtree from Debian 12 packages (clang, its sanitizer and
# libFuzzer runtimes and llvm-symbolizer for scripts/run-sanitizers.sh and scripts/run-fuzz.sh).
# Idempotent; works as root or through sudo.
# "install-deps.sh slurm" also installs Slurm and munge for scripts/test-slurm.sh (not by default: on a machine with
# systemd, installing them enables their system services).
# "install-deps.sh --ros" (or "ros") also installs ROS 1 from Debian's own packages (docs/ros.md): the C++ headers
# and message packages the ROS nodes build against (their CMake configs run catkin and genmsg, hence catkin,
# python3-catkin-pkg and python3-empy), roscore and roslaunch, and the rospy side the integration test's client uses.
set -euo pipefail

packages=(
    build-essential cmake pkg-config git
    libompl-dev ompl-demos
    libeigen3-dev libfcl-dev coinor-libipopt-dev
    libboost-program-options-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev
    libyaml-cpp-dev libcairo2-dev nlohmann-json3-dev libtinyxml2-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    python3 python3-matplotlib python3-numpy sqlite3
    doxygen graphviz
    clang libclang-rt-14-dev llvm-14
)
ros_packages=(
    libroscpp-dev libactionlib-dev libmove-base-msgs-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
    libstd-msgs-dev libvisualization-msgs-dev libtf2-ros-dev librosbag-dev
    catkin python3-catkin-pkg python3-empy
    ros-core rosbash python3-rospy python3-roslaunch python3-rosbag python3-actionlib python3-move-base-msgs
    python3-std-msgs python3-sensor-msgs python3-nav-msgs python3-geometry-msgs python3-tf2-msgs rviz
)
for group in "$@"; do
    case "$group" in
        slurm) packages+=(slurm-wlm munge) ;;
        ros | --ros) packages+=("${ros_packages[@]}") ;;
        *) echo "install-deps: unknown group '$group' (known: slurm, ros)" >&2; exit 2 ;;
    esac
done

if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages already installed"
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
