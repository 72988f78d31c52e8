bounds: {min: [0, 0], max: [8, 5]}
start: [0.5, 2.5, 0.0]
goal: [7.5, 2.5]
robot: {box: {length: 1e-300, width: 4e-320}}
obstacles:
  - {circle: {center: [3, 2], radius: 5e-324}}
