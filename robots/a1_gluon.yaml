# Unitree A1 quadruped carrying a 6-DoF Gluon-6L3-like arm with a two-finger gripper:
# the robot of Chu et al. Units: m, s, rad. Paths are relative to this file.
name: a1_gluon
description: Unitree A1 (pybullet_data) + shipped gluon_6l3 arm and parallel gripper
base:
  type: legged
  urdf: pybullet_data/a1/a1.urdf
  root_link: trunk
  standing_height: 0.31          # trunk origin above ground with the standing posture below
  max_velocity: {linear: 0.4, lateral: 0.25, angular: 0.8}
  max_acceleration: {linear: 0.8, lateral: 0.6, angular: 1.6}
  footprint: [0.50, 0.32]        # feet at x +0.17/-0.20, y +-0.13, plus toe and hip size
  standing_joints:
    FR_hip_joint: 0.0
    FR_upper_joint: 0.8
    FR_lower_joint: -1.5
    FL_hip_joint: 0.0
    FL_upper_joint: 0.8
    FL_lower_joint: -1.5
    RR_hip_joint: 0.0
    RR_upper_joint: 0.8
    RR_lower_joint: -1.5
    RL_hip_joint: 0.0
    RL_upper_joint: 0.8
    RL_lower_joint: -1.5
  lying_height: 0.11
  lying_joints:
    FR_hip_joint: 0.0
    FR_upper_joint: 1.2
    FR_lower_joint: -2.69
    FL_hip_joint: 0.0
    FL_upper_joint: 1.2
    FL_lower_joint: -2.69
    RR_hip_joint: 0.0
    RR_upper_joint: 1.2
    RR_lower_joint: -2.69
    RL_hip_joint: 0.0
    RL_upper_joint: 1.2
    RL_lower_joint: -2.69
  stand_up_duration: 1.5
arm:
  urdf: urdf/gluon_6l3.urdf
  root_link: base_link
  mount_link: trunk
  mount_pose: {xyz: [0.12, 0.0, 0.057], rpy: [0.0, 0.0, 0.0]}   # on the trunk top, forward
  joints: [joint1, joint2, joint3, joint4, joint5, joint6]
  home: [0.0, 0.5, 1.8, 0.0, 0.84, 0.0]        # tool pointing down, 0.39 m ahead of the mount
  max_joint_velocity: [1.5, 1.5, 1.5, 2.0, 2.0, 2.0]
  start: [0.0, -0.6, 2.6, 0.0, 1.2, 0.0]       # folded back over the trunk when switched on
  survey: [0.0, -0.6, 2.6, 0.0, 1.2, 0.0]      # the same: out of the overhead camera's view
  tcp_frame: tcp
gripper:
  type: two_finger
  finger_joints: [left_finger_joint, right_finger_joint]
  open_positions: [0.03, 0.03]
  closed_positions: [0.0, 0.0]
  opening: 0.06
  close_duration: 0.5
  grasp_region: {size: [0.03, 0.06, 0.03]}     # finger width x opening x finger depth
