# A wall across the middle of a 15 m x 5 m field. On the straight line from start to goal its opening is
# 0.36 m wide, just narrower than the robot's 0.4 m width (impassable); the other opening, near the top,
# is 0.55 m wide: wider than the robot's 0.4 m plus the 2.5 cm FRTree keeps from everything seen on each side.
name: narrow_gap
bounds: {min: [0, 0], max: [15, 5]}
robot:
  box: {length: 0.6, width: 0.4}
  model: omnidirectional
  max_speed: 1.0
  max_yaw_rate: 1.5
sensor: {range: 5.0, fov_deg: 360, beams: 720}
start: [0.5, 2.5, 0.0]
goal: [14.5, 2.5]
goal_tolerance: 0.3
obstacles:
  # wall x in [7.4, 7.6]; openings y in [2.32, 2.68] (0.36 m) and [3.95, 4.50] (0.55 m)
  - {box: {center: [7.5, 1.16], size: [0.2, 2.32]}}
  - {box: {center: [7.5, 3.315], size: [0.2, 1.27]}}
  - {box: {center: [7.5, 4.75], size: [0.2, 0.5]}}
  # a few trees on either side
  - {circle: {center: [3.0, 1.2], radius: 0.2}}
  - {circle: {center: [4.5, 3.6], radius: 0.15}}
  - {circle: {center: [10.5, 1.5], radius: 0.2}}
  - {circle: {center: [11.5, 3.8], radius: 0.15}}
