# saytree semantics for TIAGo++. Wheels, casters, suspension and hand fingers are locked.
# The tool frames are declared below (tool_frames), at PAL's published grasping points with
# axes that follow saytree's convention. Postures are saytree's, not PAL's play_motion motions:
# home keeps the hands in front of the base rather than out to the sides (where they would
# come near people first), carry and handover hold the hand forward like the humanoid's.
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
# Tool positions below are in the base frame at torso_lift_joint 0.15, for the left hand (the
# right one mirrors it: TIAGo++'s arms are mirror images, equal joint values, mirrored poses).
# Every posture but home was solved by IK for its tool position and a forward approach axis.
postures:
  # upper arms hanging, forearms forward and up, hands in front of the base: (0.33, 0.17, 0.75)
  home:
    torso_lift_joint: 0.15
    arm_left_1_joint: 0.0
    arm_left_2_joint: 1.5
    arm_left_3_joint: 1.57
    arm_left_4_joint: 2.2
    arm_left_5_joint: 0.0
    arm_left_6_joint: -1.0
    arm_left_7_joint: 0.0
    arm_right_1_joint: 0.0
    arm_right_2_joint: 1.5
    arm_right_3_joint: 1.57
    arm_right_4_joint: 2.2
    arm_right_5_joint: 0.0
    arm_right_6_joint: -1.0
    arm_right_7_joint: 0.0
  # holding something while driving: hands in front, (0.42, 0.22, 0.90)
  carry:
    extends: home
    arm_left_1_joint: 0.697
    arm_left_2_joint: 0.879
    arm_left_3_joint: 0.759
    arm_left_4_joint: 1.947
    arm_left_5_joint: 0.809
    arm_left_6_joint: -1.077
    arm_left_7_joint: 0.699
    arm_right_1_joint: 0.697
    arm_right_2_joint: 0.879
    arm_right_3_joint: 0.759
    arm_right_4_joint: 1.947
    arm_right_5_joint: 0.809
    arm_right_6_joint: -1.077
    arm_right_7_joint: 0.699
  # IK starting points for a grasp on a table: hand at (0.55, 0.25, 0.85)
  pregrasp_left:
    extends: home
    arm_left_1_joint: 0.901
    arm_left_2_joint: 0.75
    arm_left_3_joint: 0.608
    arm_left_4_joint: 1.38
    arm_left_5_joint: 0.893
    arm_left_6_joint: -1.357
    arm_left_7_joint: 0.431
  pregrasp_right:
    extends: home
    arm_right_1_joint: 0.901
    arm_right_2_joint: 0.75
    arm_right_3_joint: 0.608
    arm_right_4_joint: 1.38
    arm_right_5_joint: 0.893
    arm_right_6_joint: -1.357
    arm_right_7_joint: 0.431
  # offering what the hand holds to a person: hand at (0.65, 0.22, 1.00)
  handover_left:
    extends: home
    arm_left_1_joint: 1.067
    arm_left_2_joint: 0.185
    arm_left_3_joint: 0.728
    arm_left_4_joint: 0.84
    arm_left_5_joint: 1.199
    arm_left_6_joint: -1.321
    arm_left_7_joint: 0.37
  handover_right:
    extends: home
    arm_right_1_joint: 1.067
    arm_right_2_joint: 0.185
    arm_right_3_joint: 0.728
    arm_right_4_joint: 0.84
    arm_right_5_joint: 1.199
    arm_right_6_joint: -1.321
    arm_right_7_joint: 0.37
