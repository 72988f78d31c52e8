? [complex, key]
: 1
bounds: {min: [0, 0], max: [8, 5]}
start: [0.5, 2.5, 0.0]
goal: [7.5, 2.5]
