# open_field.yaml: the smallest test of detection and pursuit (thesis Algorithms 2 and 3).
# One robot and one still blue intruder 6 m straight ahead, well inside the camera's view, in an
# arena with nothing but its boundary walls.
name: open_field
description: One robot, one still blue intruder 6 m ahead, no obstacles.
duration_s: 60

arena:
  size: [16, 12]

robots:
  - {id: 1, start: {x: 3.0, y: 6.0, yaw_deg: 0}}

spawn_points:
  - {x: 1.5, y: 4.5, yaw_deg: 0}
  - {x: 1.5, y: 7.5, yaw_deg: 0}

intruders:
  - name: blue
    color: [20, 40, 230]
    start: {x: 9.0, y: 6.0, yaw_deg: 180}
    motion: {kind: still}
