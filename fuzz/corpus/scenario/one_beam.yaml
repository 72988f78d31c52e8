bounds: {min: [0, 0], max: [8, 5]}
start: [0.5, 2.5, 0.0]
goal: [7.5, 2.5]
sensor: {beams: 1, fov_deg: 1e-9, range: 0.01}
