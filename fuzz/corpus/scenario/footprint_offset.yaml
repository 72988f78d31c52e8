bounds: {min: [0, 0], max: [8, 5]}
start: [0.5, 2.5, 0.0]
goal: [7.5, 2.5]
robot:
  footprint: [[0.3, 0.2], [0.1, 0.2], [0.1, -0.2], [0.3, -0.2]]
  max_speed: 0.1
  max_yaw_rate: 1e-9
