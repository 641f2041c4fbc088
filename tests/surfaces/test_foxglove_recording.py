"""Foxglove, recorded: /tf, /robot_description, /scene and /log in a real run's recording.

One run of the executive on the home scene (Alice walks across the living room while the robot
drives to the kitchen, picks up the red cup and says hello), recorded with the Foxglove channels.
Every message of those channels decodes against Foxglove's schemas (JSON Schema and foxglove-sdk's
types); the transforms compose to Pinocchio's forward kinematics; the scene shows the house,
the objects (the cup in the hand while held), the people (Alice walking) and the plan; the log
reads like the transcript; log times are the wall-clock epoch plus sim time, and replay and
recover still speak sim time.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import time
from collections import defaultdict
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import pinocchio as pin
import pytest
from mcap.reader import make_reader

from executive import Executive
from executive.cli import replay as replay_cli
from executive.foxglove_scene import SCENE_PERIOD, WORLD_FRAME, FoxgloveFeed, record_foxglove
from executive.foxglove_schemas import FOXGLOVE_TOPICS
from executive.recording import EPOCH_METADATA, read_messages, recover
from executive.speech import QuietSpeaker
from primitives.robot import SimRobot
from tests.surfaces.test_foxglove_schemas import check_message

COMMANDS = ("go to the kitchen", "pick up the red cup", "say hello")


class Run(NamedTuple):
    path: Path
    before: int  # [ns] wall clock before the run started
    after: int  # [ns] after it ended
    ex: Executive
    statuses: list[str]


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> Run:
    path = tmp_path_factory.mktemp("foxglove") / "run.mcap"
    before = time.time_ns()
    ex = Executive(scene="home", record=path, speaker=QuietSpeaker())
    record_foxglove(ex)
    alice = ex.scene.person("alice")
    alice.path = [(2.6, 3.4), (1.4, 3.0)]
    alice.speed = 0.6
    assert isinstance(ex.robot, SimRobot)
    ex.robot.walk("alice")
    statuses = []
    for text in COMMANDS:
        handle = ex.submit(text)
        assert ex.run_until(handle, timeout=120.0)
        statuses.append(handle.status)
    ex.run_for(0.5)
    ex.close()
    return Run(path, before, time.time_ns(), ex, statuses)


def stock(path: Path) -> list[tuple[str, str, int, dict[str, Any]]]:
    """(topic, schema name, raw log time [ns], message) of every message, by the stock reader."""
    with path.open("rb") as stream:
        return [
            (channel.topic, schema.name if schema else "", message.log_time, json.loads(message.data))
            for schema, channel, message in make_reader(stream).iter_messages()
        ]


def by_topic(run: Run) -> dict[str, list[tuple[float, dict[str, Any]]]]:
    topics: dict[str, list[tuple[float, dict[str, Any]]]] = defaultdict(list)
    for topic, message, log_time in read_messages(run.path):
        topics[topic].append((log_time, message))
    return topics


def test_the_run_did_what_was_asked(run: Run) -> None:
    assert run.statuses == ["succeeded", "succeeded", "succeeded"]


def test_the_foxglove_channels_are_there_with_foxgloves_schema_names(run: Run) -> None:
    with run.path.open("rb") as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None
    channels = {c.topic: c for c in summary.channels.values()}
    for topic, schema in FOXGLOVE_TOPICS.items():
        channel = channels[topic]
        assert channel.message_encoding == "json"
        recorded = summary.schemas[channel.schema_id]
        assert recorded.encoding == "jsonschema"
        assert recorded.name == schema["title"]
        assert json.loads(recorded.data) == schema
    assert {"/joint_states", "/robot/base", "/tree/snapshot", "/language/action_status"} <= set(channels)


def test_every_message_of_the_foxglove_channels_decodes_against_foxgloves_schemas(run: Run) -> None:
    counts: dict[str, int] = defaultdict(int)
    for topic, _, _, message in stock(run.path):
        if topic in FOXGLOVE_TOPICS:
            check_message(topic, message)
            counts[topic] += 1
    assert counts["/robot_description"] == 1
    assert counts["/tf"] > 1000 and counts["/scene"] >= 3 and counts["/log"] >= 10


def test_log_time_is_the_wall_clock_epoch_plus_sim_time(run: Run) -> None:
    messages = stock(run.path)
    with run.path.open("rb") as stream:
        metadata = {m.name: m.metadata for m in make_reader(stream).iter_metadata()}
    epoch = int(metadata[EPOCH_METADATA]["epoch_ns"])
    assert metadata[EPOCH_METADATA]["sim_start"] == "0.000000000"
    assert run.before - 1_000_000 <= epoch <= run.after
    assert all(run.before - 1_000_000 <= log_time <= run.after + 60 * 10**9 for _, _, log_time, _ in messages)
    # Foxglove's own timestamps inside the messages are the log time.
    for topic, _, log_time, message in messages:
        if topic == "/tf":
            for transform in message["transforms"]:
                assert transform["timestamp"]["sec"] * 10**9 + transform["timestamp"]["nsec"] == log_time
        elif topic == "/log":
            assert message["timestamp"]["sec"] * 10**9 + message["timestamp"]["nsec"] == log_time
    # Readers see sim time.
    times = [t for _, _, t in read_messages(run.path)]
    assert min(times) == 0.0
    assert max(times) == pytest.approx(run.ex.clock.now(), abs=0.02)


def test_tf_gives_every_link_every_tick_composing_to_pinocchios_forward_kinematics(run: Run) -> None:
    topics = by_topic(run)
    tf = topics["/tf"]
    assert len(tf) == run.ex.tick_count  # one message a control tick
    joints = dict(topics["/joint_states"])
    bases = dict(topics["/robot/base"])
    feed = FoxgloveFeed.attach(run.ex)
    links = set(feed.urdf.links)
    model = run.ex.model
    for log_time, message in tf[:: max(1, len(tf) // 40)]:
        parents = {}
        for t in message["transforms"]:
            translation = np.array([t["translation"][k] for k in "xyz"])
            r = t["rotation"]
            parents[t["child_frame_id"]] = (
                t["parent_frame_id"],
                pin.SE3(pin.Quaternion(r["w"], r["x"], r["y"], r["z"]).toRotationMatrix(), translation),
            )
        assert set(parents) == links  # every link has its parent transform, in every message

        def in_world(frame: str, parents: dict[str, tuple[str, pin.SE3]] = parents) -> pin.SE3:
            pose = pin.SE3.Identity()
            while frame in parents:
                frame, step = parents[frame][0], parents[frame][1]
                pose = step * pose
            assert frame == WORLD_FRAME
            return pose

        q = np.array(joints[log_time]["position"])
        base = bases[log_time]
        pin.framesForwardKinematics(model.model, model.data, q)
        world_base = pin.SE3(
            pin.utils.rpyToMatrix(0.0, 0.0, base["yaw"]), np.array([base["x"], base["y"], 0.0])
        )
        for role in ("left_tcp", "right_tcp", "head_camera"):
            expected = world_base * model.data.oMf[model.frame_id(role)]
            got = in_world(model.frames[role])
            assert np.allclose(got.homogeneous, expected.homogeneous, atol=2e-5), (role, log_time)


def test_the_robot_description_is_the_urdf_as_a_message_an_attachment_and_metadata(run: Run) -> None:
    topics = by_topic(run)
    feed = FoxgloveFeed.attach(run.ex)
    [(when, description)] = topics["/robot_description"]
    assert when == pytest.approx(0.01)
    assert description == {"data": feed.urdf.text}
    with run.path.open("rb") as stream:
        reader = make_reader(stream)
        attachments = list(reader.iter_attachments())
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    [urdf] = attachments
    assert urdf.name == feed.urdf_file.name and urdf.media_type == "application/xml"
    assert urdf.data.decode("utf-8") == feed.urdf.text
    assert metadata["saytree.robot"] == {
        "robot": "humanoid",
        "urdf": feed.urdf_file.name,
        "scene": "home",
        "world_frame": "world",
        "base_frame": feed.urdf.root,
    }


def _entities(message: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {entity["id"]: entity for entity in message["entities"]}


def test_the_scene_has_the_house_objects_people_and_plan_and_is_sent_only_on_change(run: Run) -> None:
    scenes = by_topic(run)["/scene"]
    assert len(scenes) < run.ex.tick_count / 10
    gaps = [b - a for (a, _), (b, _) in itertools.pairwise(scenes)]
    assert min(gaps) >= SCENE_PERIOD - 1e-9
    first = _entities(scenes[0][1])
    scene = run.ex.scene
    assert {f"room/{p.id}" for p in scene.places.values() if p.kind == "room"} <= set(first)
    assert {f"furniture/{p.id}" for p in scene.places.values() if p.kind == "furniture"} <= set(first)
    assert {f"object/{o}" for o in scene.objects} <= set(first)
    assert {f"person/{p.id}" for p in scene.all_people()} <= set(first)
    # Every message carries the whole scene: Foxglove shows the last one after a seek.
    for _, message in scenes:
        assert set(first) - {"plan/path", "plan/goal"} <= set(_entities(message))
    # A restricted room is tinted and says so; a room has a floor and four walls.
    server = first["room/server_room"]
    assert server["cubes"][0]["color"]["r"] > 0.9 > 0.5 > server["cubes"][0]["color"]["g"]
    assert "restricted" in server["texts"][0]["text"]
    assert len(first["room/kitchen"]["cubes"]) == 5
    # The table is a box of its footprint and height.
    table = scene.place("kitchen_table")
    cube = first["furniture/kitchen_table"]["cubes"][0]
    assert (cube["size"]["x"], cube["size"]["y"], cube["size"]["z"]) == pytest.approx(
        (*table.size, table.height)
    )
    # The red cup is a red cylinder of its size; held, it is drawn in the hand's tool frame.
    cup = first["object/red_cup"]
    assert cup["frame_id"] == WORLD_FRAME and cup["cylinders"][0]["color"]["r"] > 0.8
    held = [e for _, m in scenes if (e := _entities(m)["object/red_cup"])["frame_locked"]]
    assert held, "the cup is never drawn in the gripper"
    assert held[-1]["frame_id"] in (run.ex.model.frames["left_tcp"], run.ex.model.frames["right_tcp"])
    position = held[-1]["cylinders"][0]["pose"]["position"]
    assert math.dist((position["x"], position["y"], position["z"]), (0, 0, 0)) < 0.05  # between the fingers
    # Alice walks: her entity moves, with her name on it.
    xs = [_entities(m)["person/alice"]["cylinders"][0]["pose"]["position"]["x"] for _, m in scenes]
    assert max(xs) - min(xs) > 1.0
    assert first["person/alice"]["texts"][0]["text"].startswith("Alice")
    # The drive's plan: a line from the robot to the goal, and an arrow at the goal; gone afterwards.
    planned = [m for _, m in scenes if "plan/goal" in _entities(m)]
    assert planned
    path = _entities(planned[0])["plan/path"]["lines"][0]["points"]
    goal = _entities(planned[0])["plan/goal"]["arrows"][0]["pose"]["position"]
    assert len(path) >= 2 and (path[-1]["x"], path[-1]["y"]) == pytest.approx((goal["x"], goal["y"]))
    assert "plan/goal" not in _entities(scenes[-1][1])
    assert any(d["id"] == "plan/goal" for _, m in scenes for d in m["deletions"])


def test_the_log_reads_like_the_transcript(run: Run) -> None:
    logs = [message for _, message in by_topic(run)["/log"]]
    lines = [(log["name"], log["message"]) for log in logs]
    assert ("cmd-1", 'command "go to the kitchen"  (api)') in lines
    assert ("cmd-1", "succeeded  done") in lines
    assert any(
        name == "cmd-1" and text.startswith("executing  executing step 1/1: move") for name, text in lines
    )
    assert any(name == "speech" and "hello" in text for name, text in lines)
    levels = {log["message"].split()[0]: log["level"] for log in logs}
    assert levels["succeeded"] == 2  # INFO
    safety = [log for log in logs if log["name"] not in ("cmd-1", "cmd-2", "cmd-3", "speech")]
    assert safety and all(log["level"] in (2, 3, 4) for log in safety)


def test_replay_still_prints_sim_times(run: Run, capsys: pytest.CaptureFixture[str]) -> None:
    parser = argparse.ArgumentParser(prog="saytree")
    replay_cli.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["replay", str(run.path)])
    assert args.func(args) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(f"{run.path}: ") and " messages, 0.000–" in out[0]
    assert out[1] == '     0.000 s  command  cmd-1       "go to the kitchen"  (api)'


def test_recover_keeps_the_epoch_metadata_and_attachment(run: Run, tmp_path: Path) -> None:
    copy = tmp_path / "copy.mcap"
    recovery = recover(run.path, copy)
    assert recovery.first_time == 0.0
    assert recovery.last_time == pytest.approx(run.ex.clock.now(), abs=0.02)
    assert list(read_messages(copy)) == list(read_messages(run.path))
    with copy.open("rb") as stream:
        reader = make_reader(stream)
        assert {m.name for m in reader.iter_metadata()} == {EPOCH_METADATA, "saytree.robot"}
        assert [a.name for a in reader.iter_attachments()] == [FoxgloveFeed.attach(run.ex).urdf_file.name]
    assert [t for _, _, t, _ in stock(copy)] == [t for _, _, t, _ in stock(run.path)]


@pytest.mark.parametrize("robot", ["talos", "tiago"])
def test_declared_tool_frames_are_in_tf_where_pinocchio_has_them(robot: str) -> None:
    import robot_models

    if not robot_models.example_robots_available():
        pytest.skip('the robots extra: pip install -e ".[robots]"')
    ex = Executive(robot=robot, speaker=QuietSpeaker())
    feed = FoxgloveFeed.attach(ex)
    model = ex.model
    q = model.posture("home")
    message = json.loads(
        feed.tree.message(q, {"left": 0.05, "right": 0.05}, (1.0, 2.0, 0.5), '{"sec":0,"nsec":0}')
    )
    parents = {
        t["child_frame_id"]: (
            t["parent_frame_id"],
            pin.SE3(
                pin.Quaternion(
                    t["rotation"]["w"], t["rotation"]["x"], t["rotation"]["y"], t["rotation"]["z"]
                ).toRotationMatrix(),
                np.array([t["translation"][k] for k in "xyz"]),
            ),
        )
        for t in message["transforms"]
    }
    pin.framesForwardKinematics(model.model, model.data, q)
    world_base = pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, 0.5), np.array([1.0, 2.0, 0.0]))
    for role in ("left_tcp", "right_tcp"):
        frame = model.frames[role]
        assert frame in parents and frame not in feed.urdf.links  # a declared tool frame, drawn
        pose, name = pin.SE3.Identity(), frame
        while name in parents:
            name, step = parents[name]
            pose = step * pose
        expected = world_base * model.data.oMf[model.frame_id(role)]
        assert np.allclose(pose.homogeneous, expected.homogeneous, atol=2e-5), role
