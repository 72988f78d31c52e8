bounds: {min: [0, 0], max: [8, 5]}
start: [0.5, 2.5, 0.0]
goal: [7.5, 2.5]
sensor: {beams: 99999999999999999999999, fov_deg: 360.0000001, range: 0x10}
