# Reduced condition-1 scene for the end-to-end tests: the paper's 0.72 x 0.35 m cloth on a
# coarse 13 x 7 grid (fast), its left end slid away from the robot so that features 2 and 3
# must be brought back while features 1 and 4 stay. A denser cloth (0.6 kg) than the
# paper's slides less as a whole when one end is dragged. Units: m, s, rad.
description: test scene, 13 x 7 cloth, left end displaced
table: {size: [1.2, 0.8], height: 0.28, position: [0.0, 0.0], yaw: 0.0, friction: 1.0}
cloth:
  size: [0.72, 0.35]
  resolution: [13, 7]
  mass: 0.6                       # kg
  friction: 1.0
  pose: {position: [0.0, -0.12], yaw: 0.0}
  initial:
    - {grasp: [0.0, 0.5], radius: 0.18, move: [0.08, 0.15], lift: 0.0, duration: 1.5}
  settle_time: 1.5
features:
  - {id: 1, uv: [0.9, 0.8], marker: 1}     # markers 7 cm in from the long edges, on
  - {id: 2, uv: [0.1, 0.8], marker: 2}     # vertices of the coarse grid
  - {id: 3, uv: [0.1, 0.2], marker: 3}
  - {id: 4, uv: [0.9, 0.2], marker: 4}
targets: {}
tolerance: 0.03
camera: {position: [0.0, 0.0, 1.48], look_at: [0.0, 0.0, 0.28], fov_deg: 60, resolution: [640, 480], rate_hz: 30}
robot_start: {position: [0.0, -0.70], yaw: 1.5708}      # 0.05 m from the table, as in the conditions
robot_start_for:
  husky_xarm6: {position: [-0.25, -0.96], yaw: 1.5708}   # its arm reaches less far down
safe_distance: 0.05
max_time: 40
seed: 0
