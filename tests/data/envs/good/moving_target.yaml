name: moving_target
boundary: [[-5, -10], [20, -10], [20, 15], [-5, 15]]
landmarks:
  - id: walker
    at: [10, 7]
    motion: {type: polyline, path: [[12, 7], [12, 2]], speed: 0.5}
  - id: circler
    at: [10, 7]
    motion: {type: spiral, center: [0, 0], end: [10.4, -4.75], duration_s: 30, direction: cw}
starts:
  - id: origin
    at: [0, 0]
goals:
  - id: far
    at: [15, 10]
    radius: 1
