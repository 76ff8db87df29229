# thesis.yaml: the world of the 2020 thesis (its 3.6 and 4.1), rebuilt.
# Four Pioneers start in single file (1.35 m apart, y = 8.2) in an entrance lane (walls x 0.2..5.0,
# faces y 9.4 / 7.0, gap 2.4 m) that keeps every one of them in sonar "obstacle" mode and lined up, at
# the west end of a 10 m passage (x 5..15) whose obstacles leave left-to-right gaps from 1.2 m to
# 5.5 m; the midpoint the robots steer for moves along it (8.45 down to 7.6); no obstacle is within
# 0.55 m of the centre line y = 8. Beyond the exit (x = 15) lies an open area where a blue and a green
# intruder stand 5..8.5 m from the exit, inside the camera's view of a robot leaving the passage; at
# 45 s both start driving straight at 0.11 m/s (thesis Table 4).
# Passage profile, all boxes (x range: north face y / south face y -> gap, midpoint):
#    5.0-6.2:  9.65 / 7.25 -> 2.4, 8.45     6.2-7.4:  9.25 / 7.25 -> 2.0, 8.25
#    7.4-8.6:  8.9  / 7.3  -> 1.6, 8.1      8.6-9.8:  8.6  / 7.4  -> 1.2, 8.0 (the narrowest)
#    9.8-11.0: 8.65 / 7.05 -> 1.6, 7.85    11.0-12.2: 8.6  / 6.6  -> 2.0, 7.6
#   12.2-13.4: 9.0  / 6.6  -> 2.4, 7.8     13.4-15.0: 10.75 / 5.25 -> 5.5, 8.0 (the exit, the widest)
# Every section but the exit is narrow enough (<= 2.4 m) that a robot in it always has a sonar echo
# within 1.58 m, so it never drops into the camera search turn inside the passage.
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

# Light: a strong ambient and a weak sun, so that every face of an intruder, lit or in shade, passes
# the thesis's RGB thresholds as it did in Webots (blue b > 130, r, g < 134; green g > 161, r, b < 116):
# a side face shows albedo * (0.85 + 0.2 * max(0, n.l)), n.l <= cos 50 deg, so blue [20,40,230]
# renders B 196..225 and green [20,210,40] G 179..205 (never under 161), and no grey or tan surface
# lands in the blue window (greys 150/160 would: they are painted 170 here).
lighting:
  ambient: 0.85
  directional_intensity: 0.2
  direction_azimuth_deg: 225
  direction_elevation_deg: 50

obstacles:
  # north (left-hand) side of the passage, west to east
  - {name: north_crate_a, shape: box, pose: {x: 5.6, y: 10.05}, size: [1.2, 0.8], height_m: 1.0, color: [130, 130, 130]}
  - {name: north_cabinet_b, shape: box, pose: {x: 6.8, y: 9.65}, size: [1.2, 0.8], height_m: 1.0, color: [120, 80, 45]}
  - {name: north_crate_c, shape: box, pose: {x: 8.0, y: 9.3}, size: [1.2, 0.8], height_m: 1.0, color: [225, 225, 220]}
  - {name: north_cabinet_d, shape: box, pose: {x: 9.2, y: 9.0}, size: [1.2, 0.8], height_m: 1.0, color: [185, 155, 115]}
  - {name: north_crate_e, shape: box, pose: {x: 10.4, y: 9.05}, size: [1.2, 0.8], height_m: 1.0, color: [190, 190, 185]}
  - {name: north_cabinet_f, shape: box, pose: {x: 11.6, y: 9.0}, size: [1.2, 0.8], height_m: 1.0, color: [70, 70, 70]}
  - {name: north_crate_g, shape: box, pose: {x: 12.8, y: 9.4}, size: [1.2, 0.8], height_m: 1.0, color: [170, 170, 170]}
  - {name: north_cabinet_h, shape: box, pose: {x: 14.2, y: 11.15}, size: [1.6, 0.8], height_m: 1.0, color: [235, 235, 230]}
  - {name: entrance_wall_north, shape: box, pose: {x: 2.6, y: 9.55}, size: [4.8, 0.3], height_m: 1.0, color: [170, 170, 170]}
  - {name: entrance_wall_south, shape: box, pose: {x: 2.6, y: 6.85}, size: [4.8, 0.3], height_m: 1.0, color: [170, 170, 170]}
  - {name: entrance_drum, shape: cylinder, pose: {x: 1.2, y: 13.0}, radius_m: 0.4, height_m: 0.9, color: [170, 170, 170]}
  # south (right-hand) side of the passage, west to east
  - {name: south_cabinet_a, shape: box, pose: {x: 5.6, y: 6.85}, size: [1.2, 0.8], height_m: 1.0, color: [185, 155, 115]}
  - {name: south_crate_b, shape: box, pose: {x: 6.8, y: 6.85}, size: [1.2, 0.8], height_m: 1.0, color: [190, 190, 185]}
  - {name: south_cabinet_c, shape: box, pose: {x: 8.0, y: 6.9}, size: [1.2, 0.8], height_m: 1.0, color: [70, 70, 70]}
  - {name: south_crate_d, shape: box, pose: {x: 9.2, y: 7.0}, size: [1.2, 0.8], height_m: 1.0, color: [170, 170, 170]}
  - {name: south_cabinet_e, shape: box, pose: {x: 10.4, y: 6.65}, size: [1.2, 0.8], height_m: 1.0, color: [235, 235, 230]}
  - {name: south_crate_f, shape: box, pose: {x: 11.6, y: 6.2}, size: [1.2, 0.8], height_m: 1.0, color: [100, 100, 100]}
  - {name: south_cabinet_g, shape: box, pose: {x: 12.8, y: 6.2}, size: [1.2, 0.8], height_m: 1.0, color: [130, 130, 130]}
  - {name: south_crate_h, shape: box, pose: {x: 14.2, y: 4.85}, size: [1.6, 0.8], height_m: 1.0, color: [120, 80, 45]}
  # the open area: a few bodies off the line of sight between the exit and the intruders
  - {name: open_cabinet_north, shape: box,      pose: {x: 18.5, y: 13.5},              size: [1.5, 0.6], height_m: 1.2, color: [120, 80, 45]}
  - {name: open_drum_south,    shape: cylinder, pose: {x: 18, y: 2.5},               radius_m: 0.35,   height_m: 0.9, color: [150, 65, 50]}
  - {name: open_crate_east,    shape: box,      pose: {x: 26, y: 13.0, yaw_deg: 20}, size: [1.2, 0.8], height_m: 0.8, color: [130, 130, 130]}
  - {name: open_pillar_east,   shape: cylinder, pose: {x: 27.5, y: 3.0},               radius_m: 0.4,    height_m: 1.5, color: [235, 235, 230]}
  - {name: open_bench_far,     shape: box,      pose: {x: 30.5, y: 8.0, yaw_deg: 90},  size: [2.0, 0.6], height_m: 0.7, color: [185, 155, 115]}

# a single file in the entrance lane, 1.35 m apart, all heading east into the passage
robots:
  - {id: 1, start: {x: 4.65, y: 8.2, yaw_deg: 0}}
  - {id: 2, start: {x: 3.3, y: 8.2, yaw_deg: 0}}
  - {id: 3, start: {x: 1.95, y: 8.2, yaw_deg: 0}}
  - {id: 4, start: {x: 0.6, y: 8.2, yaw_deg: 0}}

# free places near the entrance for robots added later
spawn_points:
  - {x: 3, y: 10.5, yaw_deg: 0}
  - {x: 4.2, y: 10.5, yaw_deg: 0}
  - {x: 3, y: 5.5, yaw_deg: 0}
  - {x: 4.2, y: 5.5, yaw_deg: 0}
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
