# Seed: both landmark motions, flow and block style, an anchor and an alias.
name: seed_motion
boundary: &room [[0, 0], [20, 0], [20, 12], [0, 12]]
obstacles:
  - {id: box, polygon: [[8, 4], [10, 4], [10, 6], [8, 6]], occludes: false}
landmarks:
  - id: walker
    at: [10, 7]
    motion: {type: polyline, path: [[10, 7], [12, 7]], speed: 0.5}
  - id: circler
    label: "A \"quoted\" label"
    at: [14, 3]
    facing: 90
    motion: {type: spiral, center: [12, 3], end: [13, 4], duration_s: 20, direction: cw}
starts:
  - {id: s, at: [1, 1], heading: 45}
goals:
  - {id: g, at: [18, 10], radius: 0.5}
