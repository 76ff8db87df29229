# corridor.yaml: the smallest test of arithmetic-mean centring (thesis Algorithm 1).
# One straight corridor, 12 m long and 2.0 m wide (its centre line is y = 3), and one robot at its
# west end heading along it, 0.25 m left of the centre line, so the drift back to the middle shows.
# No intruders.
name: corridor
description: One robot, one straight 2 m wide corridor, started 0.25 m off-centre.
duration_s: 60

arena:
  size: [16, 6]

obstacles:
  - {name: corridor_wall_north, shape: box, pose: {x: 8.0, y: 4.25}, size: [12.0, 0.5], height_m: 1.0, color: [190, 190, 185]}
  - {name: corridor_wall_south, shape: box, pose: {x: 8.0, y: 1.75}, size: [12.0, 0.5], height_m: 1.0, color: [190, 190, 185]}

robots:
  - {id: 1, start: {x: 2.5, y: 3.25, yaw_deg: 0}}

spawn_points:
  - {x: 1.0, y: 3.0, yaw_deg: 0}
