# The world of the ROS simulator's integration test (tests/ros/run_sim_test.sh): a wall 3.5 m ahead of the start, a
# 270 degree lidar mounted ahead of the robot's centre and turned a little, so that base_link -> base_scan is not
# the identity.
name: sim_test
bounds: {min: [0, 0], max: [8, 4]}
robot:
  box: {length: 0.6, width: 0.4}
  model: omnidirectional
  max_speed: 1.0
  max_yaw_rate: 1.5
sensor: {range: 5.0, fov_deg: 270, beams: 541, offset: [0.2, 0.05, 0.1]}
start: [1.0, 2.0, 0.0]
goal: [7.0, 2.0]
obstacles:
  - {box: {center: [5.0, 2.0], size: [0.4, 2.0]}}
