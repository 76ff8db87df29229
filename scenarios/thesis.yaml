# thesis.yaml: the world of the 2020 thesis (its 3.6 and 4.1), rebuilt.
# Four Pioneers start in single file at the west end of a 10 m passage (x 5..15, centred on
# y = 8) whose obstacles leave left-to-right gaps from 1.2 m to 5.5 m, so the midpoint the robots
# steer for moves along it; no obstacle touches the centre line. Beyond the exit lies an open area
# where a blue and a green intruder stand 5..8.5 m from the exit, inside the camera's view of a robot
# leaving the passage; at 45 s both start driving straight at 0.11 m/s (thesis Table 4).
# Passage profile (x range: north face y / south face y -> gap):
#   5.0-6.2: 10.0 / 6.5 -> 3.5     6.2-7.4: 9.2..9.8 (cylinder) / 7.0 -> 2.2..2.8
#   7.4-8.6:  8.6 / 7.4 -> 1.2     8.6-9.8: 9.0 / 6.2..5.6 (cylinder) -> 2.8..3.4
#   9.8-11.0:  9.5 / 6.5 -> 3.0    11.0-12.2: 10.3 / 7.3 -> 3.0
#  12.2-13.4: 8.8..9.4 (cylinder) / 7.2 -> 1.6..2.2     13.4-15.0: 10.75 / 5.25 -> 5.5 (the exit)
name: thesis
description: >
  The thesis world: 4 robots drive a 10 m cluttered passage (gaps 1.2-5.5 m) into an open area
  where a blue and a green intruder wait 5-8.5 m from the exit, then move straight at 0.11 m/s.
duration_s: 90
seed: 2020

arena:
  size: [32, 16]
  wall_height_m: 1.0
  wall_thickness_m: 0.2

obstacles:
  # north (left-hand) side of the passage, west to east
  - {name: north_crate_a,   shape: box,      pose: {x: 5.6,  y: 10.5}, size: [1.2, 1.0], height_m: 1.0, color: [130, 130, 130]}
  - {name: north_drum_b,    shape: cylinder, pose: {x: 6.8,  y: 9.8},  radius_m: 0.6,    height_m: 0.9, color: [150, 65, 50]}
  - {name: north_cabinet_c, shape: box,      pose: {x: 8,  y: 9.1},  size: [1.2, 1.0], height_m: 1.2, color: [225, 225, 220]}
  - {name: north_crate_d,   shape: box,      pose: {x: 9.2,  y: 9.4},  size: [1.2, 0.8], height_m: 0.8, color: [120, 80, 45]}
  - {name: north_shelf_e,   shape: box,      pose: {x: 10.4,  y: 10.0}, size: [1.2, 1.0], height_m: 1.4, color: [190, 190, 185]}
  - {name: north_crate_f,   shape: box,      pose: {x: 11.6,  y: 10.7}, size: [1.2, 0.8], height_m: 0.9, color: [185, 155, 115]}
  - {name: north_pillar_g,  shape: cylinder, pose: {x: 12.8, y: 9.4},  radius_m: 0.6,    height_m: 1.5, color: [70, 70, 70]}
  - {name: north_bench_h,   shape: box,      pose: {x: 14.2, y: 11.15},  size: [1.6, 0.8], height_m: 0.7, color: [150, 150, 150]}
  # south (right-hand) side of the passage, west to east
  - {name: south_crate_a,   shape: box,      pose: {x: 5.6,  y: 6.0},  size: [1.2, 1.0], height_m: 1.0, color: [120, 80, 45]}
  - {name: south_cabinet_b, shape: box,      pose: {x: 6.8,  y: 6.6},  size: [1.2, 0.8], height_m: 1.2, color: [225, 225, 220]}
  - {name: south_crate_c,   shape: box,      pose: {x: 8,  y: 6.9},  size: [1.2, 1.0], height_m: 0.9, color: [150, 65, 50]}
  - {name: south_drum_d,    shape: cylinder, pose: {x: 9.2,  y: 5.6},  radius_m: 0.6,    height_m: 0.9, color: [190, 190, 185]}
  - {name: south_shelf_e,   shape: box,      pose: {x: 10.4,  y: 6.0},  size: [1.2, 1.0], height_m: 1.4, color: [130, 130, 130]}
  - {name: south_crate_f,   shape: box,      pose: {x: 11.6,  y: 6.9},  size: [1.2, 0.8], height_m: 0.8, color: [185, 155, 115]}
  - {name: south_cabinet_g, shape: box,      pose: {x: 12.8, y: 6.8},  size: [1.2, 0.8], height_m: 1.2, color: [235, 235, 230]}
  - {name: south_bench_h,   shape: box,      pose: {x: 14.2, y: 4.85},  size: [1.6, 0.8], height_m: 0.7, color: [70, 70, 70]}
  # the open area: a few bodies off the line of sight between the exit and the intruders
  - {name: open_cabinet_north, shape: box,      pose: {x: 18.5, y: 13.5},              size: [1.5, 0.6], height_m: 1.2, color: [120, 80, 45]}
  - {name: open_drum_south,    shape: cylinder, pose: {x: 18, y: 2.5},               radius_m: 0.35,   height_m: 0.9, color: [150, 65, 50]}
  - {name: open_crate_east,    shape: box,      pose: {x: 26, y: 13.0, yaw_deg: 20}, size: [1.2, 0.8], height_m: 0.8, color: [130, 130, 130]}
  - {name: open_pillar_east,   shape: cylinder, pose: {x: 27.5, y: 3.0},               radius_m: 0.4,    height_m: 1.5, color: [235, 235, 230]}
  - {name: open_bench_far,     shape: box,      pose: {x: 30.5, y: 8.0, yaw_deg: 90},  size: [2.0, 0.6], height_m: 0.7, color: [185, 155, 115]}

# a single file on the passage's centre line at its entrance, 1.35 m apart, all heading east into it
robots:
  - {id: 1, start: {x: 4.65, y: 8.0, yaw_deg: 0}}
  - {id: 2, start: {x: 3.3, y: 8.0, yaw_deg: 0}}
  - {id: 3, start: {x: 1.95, y: 8.0, yaw_deg: 0}}
  - {id: 4, start: {x: 0.6, y: 8.0, yaw_deg: 0}}

# free places near the entrance for robots added later
spawn_points:
  - {x: 3, y: 10.0, yaw_deg: 0}
  - {x: 4.2, y: 10.0, yaw_deg: 0}
  - {x: 3, y: 6.0, yaw_deg: 0}
  - {x: 4.2, y: 6.0, yaw_deg: 0}
  - {x: 3, y: 12.0, yaw_deg: 0}

# blue: 5.6 m from the exit at 12 deg left; green: 7.2 m at 14 deg right
intruders:
  - name: blue
    color: [20, 40, 230]
    start: {x: 20.5, y: 9.2, yaw_deg: 60}
    motion: {kind: straight, heading_deg: 60, speed_m_s: 0.11, start_time_s: 45}
  - name: green
    color: [20, 210, 40]
    start: {x: 22, y: 6.3, yaw_deg: -20}
    motion: {kind: straight, heading_deg: -20, speed_m_s: 0.11, start_time_s: 45}
