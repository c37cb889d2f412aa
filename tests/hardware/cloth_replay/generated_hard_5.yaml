description: 'generated: seed 5, hard (2.16 x 0.70 m cloth, slide, fold)'
table:
  size: [2.6582, 1.0292]
  height: 0.25
  position: [-0.3368, 0.2856]
  yaw: -0.1999
  friction: 0.722
cloth:
  size: [2.1594, 0.7025]
  resolution: [32, 11]
  triangulation: diamond
  mass: 1.157
  friction: 0.943
  pose: {position: [-0.2194, 0.2341], yaw: -0.2213}
  initial:
  - kind: slide
    grasp: [1.0, 0.5]
    move: [-0.0115, 0.0698]
    radius: 0.3666
    duration: 2.0
  - kind: fold
    grasp: [0.0, 0.0]
    move: [0.3353, 0.2101]
    lift: 0.1979
    radius: 0.03
    duration: 2.5
  settle_time: 3.0
  physics: {bending_stiffness: 0.096}
features:
- {id: 1, uv: [0.0303, 0.1121], marker: 0}
- {id: 2, uv: [0.971, 0.0972], marker: 40}
- {id: 3, uv: [0.9662, 0.9005], marker: 46}
- {id: 4, uv: [0.027, 0.8884], marker: 41}
- {id: 5, uv: [0.2739, 0.4598], marker: 12}
- {id: 6, uv: [0.6684, 0.5374], marker: 18}
- {id: 7, uv: [0.5308, 0.0785], marker: 5}
- {id: 8, uv: [0.2363, 0.0746], marker: 26}
targets: {}
tolerance: 0.03
camera:
  position: [-0.3819, 0.2647, 2.3218]
  look_at: [-0.3368, 0.2856, 0.25]
  up: [0.1985, 0.9801, 0.0]
  fov_deg: 60.0
  resolution: [1280, 960]
  rate_hz: 30.0
robot_start: {position: [-0.0446, -0.6558], yaw: 1.3709}
robot_start_for:
  a1_gluon: {position: [-0.0446, -0.6558], yaw: 1.3709}
  husky_xarm6: {position: [-0.175, -0.8946], yaw: 1.3709}
safe_distance: 0.08
max_time: 600.0
seed: 5
