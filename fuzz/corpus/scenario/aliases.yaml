bounds: &b {min: &m [0, 0], max: [8, 5]}
start: [0.5, 2.5, 0.0]
goal: [7.5, 2.5]
obstacles:
  - &o {circle: {center: [3, 2], radius: 0.2}}
  - *o
  - {polygon: [*m, [1, 0], [1, 1]]}
