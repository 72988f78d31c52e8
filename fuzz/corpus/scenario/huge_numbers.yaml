bounds: {min: [-1e308, -1e308], max: [1e308, 1e308]}
start: [0.5, 2.5, 1e300]
goal: [7.5, 2.5]
sensor: {range: 1e300}
