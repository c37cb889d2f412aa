# A tablecloth on a deep table: 2.2 x 0.75 m on a 2.6 x 1.15 m top, both ends displaced.
# From either long side the arm reaches about 0.35 m into the table (a1_gluon; husky_xarm6
# 0.29 m, as clothbt measures it: TaskContext.reach from standing_pose_for_grasp's poses),
# so the two features on the cloth's middle line, 0.55 m from both long sides, are beyond
# reach from both at the start: the robot has to grasp elsewhere and pull them in. So are
# features 1 and 3, which the displacements move 10-12 cm further in (0.38-0.40 m deep).
# Units: m, s, rad. World frame: z up, origin on the ground below the table centre.
description: tablecloth (2.2 x 0.75 m) on a 1.15 m deep table; two features beyond reach from both long sides
table: {size: [2.6, 1.15], height: 0.28, position: [0.0, 0.0], yaw: 0.0, friction: 1.0}
cloth:
  size: [2.2, 0.75]
  resolution: [31, 11]            # 7.3 x 7.5 cm cells: a step costs about large_cloth's
  triangulation: diamond
  mass: 1.2                       # kg, 0.73 kg/m^2
  friction: 1.0
  pose: {position: [0.0, 0.0], yaw: 0.0}     # spread in the middle of the table (the targets)
  initial:
    # the left end slid away from the robot and inwards, the right end swung towards it
    - {kind: slide, grasp: [0.0, 0.5], radius: 0.37, move: [0.1, 0.12], duration: 2.0}
    - {kind: swing, grasp: [1.0, 0.5], radius: 0.33, move: [-0.08, -0.06], turn: 0.35,
       pin: [[0.0, 0.5]], pin_radius: 0.37, duration: 3.0}
  settle_time: 3.0
features:                         # 1-4 near the corners, 5 and 6 on the middle line
  - {id: 1, uv: [0.97, 0.9], marker: 1}
  - {id: 2, uv: [0.03, 0.9], marker: 2}
  - {id: 3, uv: [0.03, 0.1], marker: 3}
  - {id: 4, uv: [0.97, 0.1], marker: 4}
  - {id: 5, uv: [0.3, 0.5], marker: 5}
  - {id: 6, uv: [0.7, 0.5], marker: 6}
targets: {}
tolerance: 0.03
camera: {position: [0.0, 0.0, 2.31], look_at: [0.0, 0.0, 0.28], fov_deg: 60, resolution: [1280, 960], rate_hz: 30}   # 6 cm markers 25 px wide
robot_start: {position: [0.0, -0.925], yaw: 1.5708}     # facing the table, 0.10 m from it
robot_start_for:
  husky_xarm6: {position: [0.0, -1.185], yaw: 1.5708}   # longer base, same clearance
safe_distance: 0.10
max_time: 600
seed: 0
