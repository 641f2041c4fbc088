"""Tool frames declared in robot.yaml: added as operational frames, following the tool convention."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

import robot_models
from robot_models import ModelError, UnknownNameError
from robot_models.model import RobotDescription, _builtin_description, load_description

needs_example_robots = pytest.mark.skipif(
    not robot_models.example_robots_available(),
    reason='example-robot-data is not installed (pip install -e ".[robots]")',
)


def _humanoid_copy(tmp_path: Path, tool_frames: object) -> RobotDescription:
    """The humanoid's files, with ``tool_frames`` added to a copy of its robot.yaml."""
    builtin = _builtin_description("humanoid")
    semantics = yaml.safe_load(builtin.semantics.read_text(encoding="utf-8"))
    semantics["tool_frames"] = tool_frames
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(semantics), encoding="utf-8")
    limits = tmp_path / "limits.yaml"
    shutil.copyfile(builtin.limits, limits)
    return RobotDescription(urdf=builtin.urdf, limits=limits, semantics=path)


def test_a_declared_tool_frame_sits_at_its_offset_from_the_parent(tmp_path: Path) -> None:
    offset = {"parent": "gripper_left_tcp", "xyz": [0.01, -0.02, 0.05], "rpy": [0.3, -0.2, math.pi / 2]}
    robot = load_description("humanoid", _humanoid_copy(tmp_path, {"probe_tcp": offset}))
    frame = robot.model.frames[robot.frame_id("probe_tcp")]
    assert frame.type == pin.FrameType.OP_FRAME
    assert frame.parentJoint == robot.model.frames[robot.frame_id("gripper_left_tcp")].parentJoint
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.posture("pregrasp_left"))
    expected = data.oMf[robot.frame_id("gripper_left_tcp")] * pin.SE3(
        pin.rpy.rpyToMatrix(0.3, -0.2, math.pi / 2), np.array([0.01, -0.02, 0.05])
    )
    assert data.oMf[robot.frame_id("probe_tcp")].isApprox(expected, 1e-12)


def test_ik_solves_for_a_declared_tool_frame(tmp_path: Path) -> None:
    from primitives.motion import Kinematics

    offset = {"parent": "arm_left_7_link", "xyz": [0.0, 0.0, -0.25], "rpy": [math.pi, 0.0, 0.0]}
    robot = load_description("humanoid", _humanoid_copy(tmp_path, {"probe_tcp": offset}))
    kin = Kinematics(robot)
    goal = kin.fk(robot.posture("pregrasp_left"), "probe_tcp")
    solution = kin.solve_ik("probe_tcp", goal, robot.posture("home"), group="left_arm_torso")
    assert np.linalg.norm(kin.fk(solution.q, "probe_tcp").translation - goal.translation) <= 1e-3


@pytest.mark.parametrize(
    ("tool_frames", "error", "words"),
    [
        ({"probe": {"parent": "no_such_link"}}, UnknownNameError, "no_such_link"),
        ({"gripper_left_tcp": {"parent": "arm_left_7_link"}}, ModelError, "already has a frame"),
        ({"probe": {"parent": "arm_left_7_link", "xyz": [0.0, 0.1]}}, ModelError, "3 numbers"),
        ({"probe": {"parent": "arm_left_7_link", "rpy": [0.0, "a", 0.0]}}, ModelError, "finite number"),
        ({"probe": {"parent": "arm_left_7_link", "xzy": [0.0, 0.0, 0.0]}}, ModelError, "unknown keys xzy"),
        ({"probe": {"xyz": [0.0, 0.0, 0.0]}}, ModelError, "'parent'"),
        (["probe"], ModelError, "must map frame names"),
    ],
)
def test_a_bad_tool_frame_is_refused_with_its_name(
    tmp_path: Path, tool_frames: object, error: type[Exception], words: str
) -> None:
    with pytest.raises(error, match=words):
        load_description("humanoid", _humanoid_copy(tmp_path, tool_frames))


@pytest.mark.parametrize("name", ["humanoid", pytest.param("talos", marks=needs_example_robots),
                                  pytest.param("tiago", marks=needs_example_robots)])  # fmt: skip
def test_tool_z_points_out_of_the_hand_in_every_robot(name: str) -> None:
    # The tool convention of primitives.motion.kinematics: z is the approach axis, from the wrist
    # out between the fingers; in the home posture every robot's hands hang or point the same way
    # as their arms, and the tool centre is out along z from the wrist joint.
    robot = robot_models.load(name)
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.posture("home"))
    for side in ("left", "right"):
        frame_id = robot.frame_id(f"{side}_tcp")
        tcp = data.oMf[frame_id]
        wrist = data.oMi[robot.model.frames[frame_id].parentJoint]
        assert float((tcp.translation - wrist.translation) @ tcp.rotation[:, 2]) > 0.015


@needs_example_robots
def test_talos_tool_frame_is_between_the_fingertips_with_z_out_of_the_gripper() -> None:
    robot = robot_models.load("talos")
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.posture("home"))
    for side in ("left", "right"):
        assert robot.frames[f"{side}_tcp"] == f"gripper_{side}_tcp"
        tcp = data.oMf[robot.frame_id(f"{side}_tcp")]
        base = data.oMf[robot.frame_id(f"gripper_{side}_base_link")]
        tips = [data.oMf[robot.frame_id(f"gripper_{side}_fingertip_{i}_link")].translation for i in (1, 2, 3)]
        # fingertips 1 and 2 face fingertip 3 across the closing axis
        centre = ((tips[0] + tips[1]) / 2 + tips[2]) / 2
        assert np.linalg.norm(tcp.translation - centre) < 1e-3
        assert np.allclose(tcp.rotation[:, 2], -base.rotation[:, 2], atol=1e-9)
        closing = (tips[0] + tips[1]) / 2 - tips[2]
        assert abs(float(closing @ tcp.rotation[:, 1])) == pytest.approx(np.linalg.norm(closing), abs=1e-6)


@needs_example_robots
def test_tiago_tool_frame_keeps_pal_grasping_point_with_z_out_of_the_palm() -> None:
    robot = robot_models.load("tiago")
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.posture("home"))
    for side in ("left", "right"):
        assert robot.frames[f"{side}_tcp"] == f"hand_{side}_tcp"
        tcp = data.oMf[robot.frame_id(f"{side}_tcp")]
        palm = data.oMf[robot.frame_id(f"hand_{side}_palm_link")]
        published = data.oMf[robot.frame_id(f"hand_{side}_grasping_frame")]
        assert np.allclose(tcp.translation, published.translation, atol=1e-12)
        assert np.allclose(tcp.rotation[:, 2], palm.rotation[:, 1], atol=1e-9)  # the palm faces +y
        assert np.allclose(tcp.rotation[:, 1], palm.rotation[:, 0], atol=1e-9)  # the fingers run along +x
        thumb = data.oMf[robot.frame_id(f"hand_{side}_thumb_abd_link")].translation
        assert float((thumb - palm.translation) @ tcp.rotation[:, 2]) > 0.0


@needs_example_robots
def test_talos_stands_half_sitting_with_the_soles_on_the_floor() -> None:
    from primitives.motion import Kinematics

    robot = robot_models.load("talos")
    kin = Kinematics(robot)
    home = robot.posture("home")
    for side in ("left", "right"):
        assert abs(kin.fk(home, f"{side}_sole_link").translation[2]) < 1e-9
    knee = kin.fk(home, "leg_left_4_link").translation
    hip = kin.fk(home, "leg_left_3_link").translation
    ankle = kin.fk(home, "leg_left_5_link").translation
    assert knee[0] > max(hip[0], ankle[0]) + 0.05  # knees bent forward
