# A hopeless scene for the end-to-end tests: a small cloth in the middle of a 3 x 3 m table,
# beyond the arm's reach from every standing pose around it. Units: m, s, rad.
description: test scene, cloth far beyond any reach
table: {size: [3.0, 3.0], height: 0.28, position: [0.0, 0.0], yaw: 0.0, friction: 1.0}
cloth:
  size: [0.5, 0.3]
  resolution: [6, 4]
  mass: 0.2
  friction: 1.0
  pose: {position: [0.0, 0.0], yaw: 0.0}
  initial:
    - {grasp: [1.0, 0.5], radius: 0.1, move: [0.1, 0.1], lift: 0.0, duration: 1.0}
  settle_time: 0.5
features:
  - {id: 1, uv: [0.9, 0.8], marker: 1}
  - {id: 2, uv: [0.1, 0.8], marker: 2}
  - {id: 3, uv: [0.1, 0.2], marker: 3}
  - {id: 4, uv: [0.9, 0.2], marker: 4}
targets: {}
tolerance: 0.03
camera: {position: [0.0, 0.0, 4.0], look_at: [0.0, 0.0, 0.28], fov_deg: 60, resolution: [640, 480], rate_hz: 30}
robot_start: {position: [0.0, -1.97], yaw: 1.5708}
robot_start_for:
  husky_xarm6: {position: [0.0, -2.23], yaw: 1.5708}
safe_distance: 0.10
max_time: 60
seed: 0
