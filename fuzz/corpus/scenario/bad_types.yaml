bounds: [0, 0, 8, 5]
robot: [1, 2]
sensor: 5
start: {x: 1}
goal: 7
obstacles: {}
