bounds: {min: [0, 0], max: [8, 5]}
start: [0.5, 2.5, 0.0]
goal: [7.5, 2.5]
obstacles:
  - {polygon: [[3, 1], [3.5, 1], [4, 1], [4, 2], [3, 2]]}
  - {polygon: [[5, 1], [6, 1], [7, 1]]}
