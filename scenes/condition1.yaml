# The paper's deformation-control validation, condition 1 (Chu et al., Sec. "Validation of
# Model-Free Deformation Control"): the 0.72 x 0.35 m cloth on a 0.28 m high table, four
# ArUco features near its corners, the robot standing still at one long side. The left
# end (features 2 and 3) is displaced; features 1 and 4 stay and must be kept there.
# Units: m, s, rad. World frame: z up, origin on the ground below the table centre.
description: deformation control, condition 1 (moderate displacement of features 2 and 3)
table: {size: [1.2, 0.8], height: 0.28, position: [0.0, 0.0], yaw: 0.0, friction: 1.0}
cloth:
  size: [0.72, 0.35]
  resolution: [25, 12]            # 3 cm cells
  mass: 0.6                       # kg: denser than the paper's, so it slides less as a whole
  friction: 1.0                   # high: parts far from the grasp barely move, as in the paper
  pose: {position: [0.0, -0.05], yaw: 0.0}   # spread cloth (the targets), 0.175 m from the near edge
  initial:
    # the hidden helper takes the whole left edge and moves it away from the robot (and a
    # little inwards): pulling feature 3 back drags feature 2 along the edge (no local minimum)
    - {grasp: [0.0, 0.5], radius: 0.18, move: [0.08, 0.15], lift: 0.0, duration: 2.0}   # slid, not lifted: no marker folds under
  settle_time: 3.0
features:                         # 1 right-far, 2 left-far, 3 left-near, 4 right-near
  - {id: 1, uv: [0.94, 0.9], marker: 1}
  - {id: 2, uv: [0.06, 0.9], marker: 2}
  - {id: 3, uv: [0.06, 0.1], marker: 3}
  - {id: 4, uv: [0.94, 0.1], marker: 4}
targets: {}                       # each feature's spot on the spread cloth
tolerance: 0.03
camera: {position: [0.0, 0.0, 1.48], look_at: [0.0, 0.0, 0.28], fov_deg: 60, resolution: [640, 480], rate_hz: 30}
robot_start: {position: [-0.25, -0.70], yaw: 1.5708}    # facing the table, 0.05 m from it, before the left end
robot_start_for:
  husky_xarm6: {position: [-0.25, -0.96], yaw: 1.5708}  # longer base, same clearance
safe_distance: 0.05
max_time: 120
seed: 0
