bounds: {min: [0, 0], max: [10, 5]}
start: [1, 2.5, 0]
goal: [9, 2.5]
map: maps/office.yaml
