# cluttered.yaml: a random-looking but reproducible clutter field (seed 42) for navigation and
# tracking beyond the thesis's single layout. 25 boxes and cylinders are placed at load time,
# each at least 0.8 m from everything else; 4 robots start in the south-west corner, a blue
# intruder wanders and a green one stands still in the north-east.
name: cluttered
description: 25 seeded obstacles in a 20 x 20 m arena, 4 robots, a wandering blue and a still green intruder.
duration_s: 120
seed: 42

arena:
  size: [20, 20]

clutter:
  count: 25
  seed: 42
  region_min: [1.0, 1.0]
  region_max: [19.0, 19.0]
  min_size_m: 0.4
  max_size_m: 1.2
  height_m: 0.8
  clearance_m: 0.8

robots:
  - {id: 1, start: {x: 2.5, y: 2.5, yaw_deg: 45}}
  - {id: 2, start: {x: 1.5, y: 2.5, yaw_deg: 45}}
  - {id: 3, start: {x: 2.5, y: 1.5, yaw_deg: 45}}
  - {id: 4, start: {x: 1.5, y: 1.5, yaw_deg: 45}}

spawn_points:
  - {x: 3.8, y: 1.2, yaw_deg: 45}
  - {x: 1.2, y: 3.8, yaw_deg: 45}
  - {x: 3.8, y: 3.0, yaw_deg: 45}
  - {x: 3.0, y: 3.8, yaw_deg: 45}

intruders:
  - name: blue
    color: [20, 40, 230]
    start: {x: 15.0, y: 15.0, yaw_deg: -135}
    motion: {kind: wander, speed_m_s: 0.11, start_time_s: 20, seed: 5, turn_period_s: 4}
  - name: green
    color: [20, 210, 40]
    start: {x: 16.0, y: 11.0, yaw_deg: 180}
    motion: {kind: still}
