# Reduced folded-corner scene for the end-to-end tests (scenes/folded_corner.yaml at about
# half the vertices): the right-near corner of a 0.8 x 0.4 m cloth folded over the line
# 0.16 m from it along both edges, feature 4's marker face down under the flap. The diamond
# mesh folds along triangle edges and the soft cloth keeps the flap down (see the README,
# "Displacements"). Units: m, s, rad.
description: test scene, one corner folded over its marker
table: {size: [1.2, 0.7], height: 0.28, position: [0.0, 0.0], yaw: 0.0, friction: 1.0}
cloth:
  size: [0.8, 0.4]
  resolution: [21, 11]            # 4 cm cells
  triangulation: diamond
  mass: 0.2
  friction: 1.0
  pose: {position: [0.0, 0.0], yaw: 0.0}
  initial:
    - {kind: fold, grasp: [1.0, 0.0], radius: 0.03, move: [-0.16, 0.16], lift: 0.14, duration: 2.0}
  settle_time: 2.0
  physics: {bending_stiffness: 0.1}
features:
  - {id: 1, uv: [0.93, 0.85], marker: 1}
  - {id: 2, uv: [0.07, 0.85], marker: 2}
  - {id: 3, uv: [0.07, 0.15], marker: 3}
  - {id: 4, uv: [0.93, 0.15], marker: 4}
targets: {}
tolerance: 0.03
camera: {position: [0.0, 0.0, 1.4], look_at: [0.0, 0.0, 0.28], fov_deg: 60, resolution: [640, 480], rate_hz: 30}
robot_start: {position: [0.2, -0.7], yaw: 1.5708}
robot_start_for:
  husky_xarm6: {position: [0.2, -0.96], yaw: 1.5708}
safe_distance: 0.10
max_time: 120
seed: 0
