# saytree limits for PAL Robotics TALOS (talos_reduced.urdf from example-robot-data).
# Position, velocity and effort limits come from that URDF. Acceleration and jerk limits are ours
# (PAL does not publish them), chosen as for the saytree humanoid. TALOS walks; saytree drives it
# as if it stood on a mobile base with the humanoid's base limits.
joints:
  torso_1_joint: {max_acceleration: 2.0, max_jerk: 20.0}
  torso_2_joint: {max_acceleration: 2.0, max_jerk: 20.0}
  arm_left_1_joint: {max_acceleration: 3.0, max_jerk: 30.0}
  arm_left_2_joint: {max_acceleration: 3.0, max_jerk: 30.0}
  arm_left_3_joint: {max_acceleration: 4.0, max_jerk: 40.0}
  arm_left_4_joint: {max_acceleration: 4.0, max_jerk: 40.0}
  arm_left_5_joint: {max_acceleration: 5.0, max_jerk: 50.0}
  arm_left_6_joint: {max_acceleration: 5.0, max_jerk: 50.0}
  arm_left_7_joint: {max_acceleration: 5.0, max_jerk: 50.0}
  arm_right_1_joint: {max_acceleration: 3.0, max_jerk: 30.0}
  arm_right_2_joint: {max_acceleration: 3.0, max_jerk: 30.0}
  arm_right_3_joint: {max_acceleration: 4.0, max_jerk: 40.0}
  arm_right_4_joint: {max_acceleration: 4.0, max_jerk: 40.0}
  arm_right_5_joint: {max_acceleration: 5.0, max_jerk: 50.0}
  arm_right_6_joint: {max_acceleration: 5.0, max_jerk: 50.0}
  arm_right_7_joint: {max_acceleration: 5.0, max_jerk: 50.0}
  head_1_joint: {max_acceleration: 6.0, max_jerk: 60.0}
  head_2_joint: {max_acceleration: 6.0, max_jerk: 60.0}
base:
  max_linear_velocity: 0.8
  max_linear_acceleration: 0.6
  max_linear_jerk: 3.0
  max_angular_velocity: 1.2
  max_angular_acceleration: 1.5
  max_angular_jerk: 8.0
# Fully open (gripper_left_joint = 0, its upper limit) the fingertip pads' inner faces are
# 0.092 m apart: fingertip origins at y = ±0.0511 in the gripper base link, pads from 0.005 m
# inside them (talos_reduced.urdf, meshes/gripper/fingertip.STL).
gripper:
  max_opening: 0.09
  closing_time: 1.0
  attach_tolerance: 0.03
