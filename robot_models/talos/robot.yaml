# saytree semantics for TALOS. Legs and grippers are locked, the legs in TALOS's half-sitting
# stance (locked_values: the half_sitting state of example-robot-data's talos.srdf), which
# lowers the shoulders about 6 cm. With straight legs a horizontal grasp on the 0.6 m nightstand
# is mostly out of reach (15 of the motion benchmark's 40 targets there; 33 half-sitting);
# surfaces as low as the 0.45 m sofa stay out of reach of a side grasp either way. The model's
# root is shifted so the soles stand on the floor: the base frame is the floor under the pelvis.
# The tool frames are declared below (tool_frames): TALOS's gripper base links sit at the
# wrist with their z axis pointing back up the arm, so each hand gets a frame between its
# fingertips that follows saytree's convention. Postures: TALOS's half-sitting arms; the others
# are IK starting points, not tuned motions.
lock_unlisted: true
locked_values: {leg_left_3_joint: -0.411354, leg_left_4_joint: 0.859395, leg_left_5_joint: -0.448041,
                leg_left_6_joint: -0.001708, leg_right_3_joint: -0.411354,
                leg_right_4_joint: 0.859395, leg_right_5_joint: -0.448041,
                leg_right_6_joint: -0.001708}
floor_frame: left_sole_link
groups:
  torso: [torso_1_joint, torso_2_joint]
  left_arm: [arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint, arm_left_5_joint, arm_left_6_joint, arm_left_7_joint]
  right_arm: [arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint, arm_right_6_joint, arm_right_7_joint]
  head: [head_2_joint, head_1_joint]
  # whole-body reach takes both torso joints: without the yaw (torso_1) the blue cup, 0.1 m in
  # from the counter's near edge, is too close to the chest for a horizontal approach
  left_arm_torso: [torso_1_joint, torso_2_joint, arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint, arm_left_5_joint, arm_left_6_joint, arm_left_7_joint]
  right_arm_torso: [torso_1_joint, torso_2_joint, arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint, arm_right_6_joint, arm_right_7_joint]
# saytree's tool convention: z the approach axis (out of the palm between the fingers), y the
# finger-closing axis, origin where a grasped object's centre sits. In talos_reduced.urdf the
# fingers hang along -z of gripper_*_base_link: the fingertip links' origins are 0.05598 +
# 0.06553 = 0.1215 m down (inner_*_joint + fingertip_*_joint), two at y = 0.00525 + 0.04589 and
# one at y = -0.0511, so they close along y; the pads span ±0.03 m about those origins
# (meshes/gripper/fingertip.STL). Roll pi turns z onto -z (out between the fingers) and y onto -y.
tool_frames:
  gripper_left_tcp: {parent: gripper_left_base_link, xyz: [0.0, 0.0, -0.1215], rpy: [3.141592653589793, 0.0, 0.0]}
  gripper_right_tcp: {parent: gripper_right_base_link, xyz: [0.0, 0.0, -0.1215], rpy: [3.141592653589793, 0.0, 0.0]}
frames:
  base: universe
  left_tcp: gripper_left_tcp
  right_tcp: gripper_right_tcp
  head_camera: rgbd_rgb_optical_frame
postures:
  home:
    arm_left_1_joint: 0.25847
    arm_left_2_joint: 0.173046
    arm_left_3_joint: -0.0002
    arm_left_4_joint: -0.525366
    arm_left_5_joint: 0.0
    arm_left_6_joint: 0.0
    arm_left_7_joint: 0.1
    arm_right_1_joint: -0.25847
    arm_right_2_joint: -0.173046
    arm_right_3_joint: 0.0002
    arm_right_4_joint: -0.525366
    arm_right_5_joint: 0.0
    arm_right_6_joint: 0.0
    arm_right_7_joint: 0.1
  # holding something while walking: hands in front of the chest, tool at (0.42, ±0.25, 1.00) in
  # the base frame, approach axis forward (solved by IK)
  carry:
    extends: home
    arm_left_1_joint: 0.372
    arm_left_2_joint: 0.091
    arm_left_3_joint: -0.622
    arm_left_4_joint: -1.323
    arm_left_5_joint: -0.037
    arm_left_6_joint: 0.271
    arm_left_7_joint: -0.263
    arm_right_1_joint: -0.372
    arm_right_2_joint: -0.091
    arm_right_3_joint: 0.622
    arm_right_4_joint: -1.323
    arm_right_5_joint: 0.037
    arm_right_6_joint: -0.271
    arm_right_7_joint: -0.263
  pregrasp_left:
    extends: home
    arm_left_1_joint: -0.4
    arm_left_4_joint: -1.3
  pregrasp_right:
    extends: home
    arm_right_1_joint: 0.4
    arm_right_4_joint: -1.3
  # offering what the hand holds to a person: tool at (0.62, ±0.20, 1.10), approach axis forward
  # (solved by IK)
  handover_left:
    extends: home
    arm_left_1_joint: -0.724
    arm_left_2_joint: 0.285
    arm_left_3_joint: 0.293
    arm_left_4_joint: -1.524
    arm_left_5_joint: -0.101
    arm_left_6_joint: 0.392
    arm_left_7_joint: 0.183
  handover_right:
    extends: home
    arm_right_1_joint: 0.724
    arm_right_2_joint: -0.285
    arm_right_3_joint: -0.293
    arm_right_4_joint: -1.524
    arm_right_5_joint: 0.101
    arm_right_6_joint: -0.392
    arm_right_7_joint: 0.183
