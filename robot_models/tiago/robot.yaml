# saytree semantics for TIAGo++. Wheels, casters, suspension and hand fingers are locked.
# The tool frames are declared below (tool_frames), at PAL's published grasping points with
# axes that follow saytree's convention. Postures are IK starting points, not PAL's play_motion
# motions.
lock_unlisted: true
groups:
  torso: [torso_lift_joint]
  left_arm: [arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint, arm_left_5_joint, arm_left_6_joint, arm_left_7_joint]
  right_arm: [arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint, arm_right_6_joint, arm_right_7_joint]
  head: [head_1_joint, head_2_joint]
  left_arm_torso: [torso_lift_joint, arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint, arm_left_5_joint, arm_left_6_joint, arm_left_7_joint]
  right_arm_torso: [torso_lift_joint, arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint, arm_right_6_joint, arm_right_7_joint]
# saytree's tool convention: z the approach axis (out of the palm), y the closing axis, origin
# where a grasped object's centre sits. tiago_dual.urdf puts hand_*_grasping_frame at
# xyz (0.13, 0.02, 0) in hand_*_palm_link, with the palm's axes: the Hey5 fingers run along +x
# (their first joints at x = 0.1165..0.1335), they are spread along z (index at z = -0.0265 on
# the left hand, +0.0265 on the right) and the palm faces +y (thumb base at y = +0.0134, the
# finger roots at +0.0042). The tool frame keeps PAL's origin and turns the axes: z along the
# palm's +y, y along +x (the fingers curl that way), x along the palm's z; rpy (-pi/2, -pi/2, 0).
tool_frames:
  hand_left_tcp: {parent: hand_left_grasping_frame, xyz: [0.0, 0.0, 0.0], rpy: [-1.5707963267948966, -1.5707963267948966, 0.0]}
  hand_right_tcp: {parent: hand_right_grasping_frame, xyz: [0.0, 0.0, 0.0], rpy: [-1.5707963267948966, -1.5707963267948966, 0.0]}
frames:
  base: base_footprint
  left_tcp: hand_left_tcp
  right_tcp: hand_right_tcp
  head_camera: xtion_rgb_optical_frame
postures:
  home:
    torso_lift_joint: 0.15
    arm_left_4_joint: 1.5
    arm_right_4_joint: 1.5
  carry:
    extends: home
    arm_left_4_joint: 2.0
    arm_right_4_joint: 2.0
  pregrasp_left:
    extends: home
    arm_left_1_joint: 0.5
    arm_left_4_joint: 1.0
  pregrasp_right:
    extends: home
    arm_right_1_joint: 0.5
    arm_right_4_joint: 1.0
  handover_left:
    extends: home
    arm_left_1_joint: 0.8
    arm_left_4_joint: 0.4
  handover_right:
    extends: home
    arm_right_1_joint: 0.8
    arm_right_4_joint: 0.4
