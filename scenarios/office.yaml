# An office from a ROS map_server map (maps/office.yaml + office.pgm, 0.05 m cells): from a desk in the
# lower-left room, along the corridor, to the upper-right room.
name: office
bounds: {min: [0, 0], max: [10, 5]}
robot:
  box: {length: 0.6, width: 0.4}
  model: omnidirectional
sensor: {range: 5.0, fov_deg: 360, beams: 720}
start: [1.0, 1.5, 0.0]
goal: [9.0, 3.8]
goal_tolerance: 0.3
map: maps/office.yaml
