# One corner folded over: its marker (feature 4) faces down on the cloth and the camera
# cannot see it. The fold runs along the diamond mesh's triangle edges (5 cells, 0.25 m,
# along both edges of the corner) and the cloth is soft (bending stiffness 0.1), so the flap
# lies flat and stays folded until the robot lays it back.
# Units: m, s, rad. World frame: z up, origin on the ground below the table centre.
description: a corner folded over, its marker face down (feature 4)
table: {size: [1.6, 0.8], height: 0.28, position: [0.0, 0.0], yaw: 0.0, friction: 1.0}
cloth:
  size: [1.2, 0.6]
  resolution: [25, 13]            # 5 cm cells
  triangulation: diamond          # corners fold along triangle edges: folds hold
  mass: 0.6
  friction: 1.0
  pose: {position: [0.0, 0.0], yaw: 0.0}
  initial:
    # the right-near corner lifted and laid over the line 0.25 m from it along both edges
    - {kind: fold, grasp: [1.0, 0.0], radius: 0.03, move: [-0.25, 0.25], lift: 0.18, duration: 2.5}
  settle_time: 3.0
  physics: {bending_stiffness: 0.1}
features:                         # 1 right-far, 2 left-far, 3 left-near, 4 right-near (folded)
  - {id: 1, uv: [0.95, 0.9], marker: 1}
  - {id: 2, uv: [0.05, 0.9], marker: 2}
  - {id: 3, uv: [0.05, 0.1], marker: 3}
  - {id: 4, uv: [0.95, 0.1], marker: 4}
targets: {}
tolerance: 0.03
camera: {position: [0.0, 0.0, 1.53], look_at: [0.0, 0.0, 0.28], fov_deg: 60, resolution: [640, 480], rate_hz: 30}
robot_start: {position: [0.3, -0.75], yaw: 1.5708}      # facing the table, 0.10 m from it, near the fold
robot_start_for:
  husky_xarm6: {position: [0.3, -1.01], yaw: 1.5708}    # longer base, same clearance
safe_distance: 0.10
max_time: 300
seed: 0
