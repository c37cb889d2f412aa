# Reduced pull-to-reach scene for the end-to-end tests: a 0.5 x 0.35 m cloth on a 1.0 m deep
# table, slid 0.25 m away from the robot's side: all four features lie beyond the A1's reach
# from every standing pose around the table (long and short sides), the cloth's near edge
# within it; the targets lie near the robot's side. Units: m, s, rad.
description: test scene, features slid beyond reach from every standing pose
table: {size: [1.2, 1.0], height: 0.28, position: [0.0, 0.0], yaw: 0.0, friction: 1.0}
cloth:
  size: [0.5, 0.35]
  resolution: [11, 8]
  mass: 0.25
  friction: 1.0
  pose: {position: [0.0, -0.3], yaw: 0.0}
  initial:
    - {grasp: [0.5, 0.5], radius: 0.4, move: [0.0, 0.25], lift: 0.0, duration: 2.5}
  settle_time: 1.0
features:
  - {id: 1, uv: [0.92, 0.75], marker: 1}
  - {id: 2, uv: [0.08, 0.75], marker: 2}
  - {id: 3, uv: [0.08, 0.25], marker: 3}
  - {id: 4, uv: [0.92, 0.25], marker: 4}
targets: {}
tolerance: 0.03
camera: {position: [0.0, 0.0, 1.6], look_at: [0.0, 0.0, 0.28], fov_deg: 60, resolution: [640, 480], rate_hz: 30}
robot_start: {position: [0.0, -0.97], yaw: 1.5708}
robot_start_for:
  husky_xarm6: {position: [0.0, -1.23], yaw: 1.5708}
safe_distance: 0.10
max_time: 120
seed: 0
