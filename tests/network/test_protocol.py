"""The network protocol without a network: command validation, ids, key expressions, encoding."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.errors import UsageError
from executive.network import protocol
from executive.network.protocol import (
    MAX_TEXT_CHARS,
    Command,
    Keys,
    Rejection,
    check_robot_id,
    decode,
    decode_command,
    encode,
    robot_of,
)


def decoded(payload: bytes) -> Command | Rejection:
    return decode_command(payload, default_id="r1-7")


def test_a_well_formed_command_keeps_the_clients_id_and_source() -> None:
    command = decoded(b'{"id": "tab-1", "text": "go to the kitchen", "source": "tablet", "client": "a1:b2"}')
    assert command == Command(id="tab-1", text="go to the kitchen", source="tablet", client="a1:b2")


def test_id_and_source_are_optional_and_unknown_keys_ignored() -> None:
    command = decoded(b'{"text": "stop", "priority": 3}')
    assert isinstance(command, Command)
    assert (command.id, command.source, command.client) == ("r1-7", "network", None)


@pytest.mark.parametrize(
    ("payload", "rejected_id", "problem"),
    [
        (b"go to the kitchen", None, "not JSON"),
        (b"", None, "not JSON"),
        (b"\xff\xfe\x00", None, "not UTF-8"),
        (b"[1, 2]", None, "got an array"),
        (b'"stop"', None, "got a string"),
        (b"null", None, "got null"),
        (b'{"id": 5, "text": "stop"}', None, "'id' must be a string"),
        (b'{"id": "", "text": "stop"}', None, "'id' must be a string"),
        (json.dumps({"id": "x" * 200, "text": "stop"}).encode(), None, "200 characters"),
        (b'{"id": "c1"}', "c1", "missing 'text'"),
        (b'{"id": "c1", "text": 5}', "c1", "'text' must be a string, got a number"),
        (b'{"id": "c1", "text": ["stop"]}', "c1", "got an array"),
        (b'{"id": "c1", "text": null}', "c1", "got null"),
        (b'{"id": "c1", "text": "   "}', "c1", "'text' is empty"),
        (json.dumps({"id": "c1", "text": "a" * 3000}).encode(), "c1", "3000 characters (limit 2000)"),
        (b'{"id": "c1", "text": "stop", "source": 1}', "c1", "'source' must be a string"),
        (b"[" * 20_000 + b"]" * 20_000, None, "not JSON: nested too deeply"),
        (b" " * (protocol.MAX_PAYLOAD_BYTES + 1), None, "payload too large"),
        (json.dumps({"id": "c1", "text": "a" * 1_000_000}).encode(), None, "payload too large"),
        (b'{"id": "c1", "text": "stop", "n": ' + b"1" * 4301 + b"}", "c1", "4301 digits (limit 100)"),
        (b'{"id": "c1", "text": "stop", "n": [-' + b"1" * 5000 + b"]}", "c1", "5000 digits (limit 100)"),
        (b'{"id": "c1", "text": "stop", "client": "a/b"}', None, "'client' must be 1..64 letters"),
        (b'{"id": "c1", "text": "stop", "client": 7}', None, "'client' must be"),
    ],
)
def test_malformed_payloads_are_rejected_with_the_problem(
    payload: bytes, rejected_id: str | None, problem: str
) -> None:
    result = decoded(payload)
    assert isinstance(result, Rejection)
    assert result.id == rejected_id
    assert problem in result.message


def test_the_longest_accepted_text_is_the_parsers_limit() -> None:
    assert isinstance(decoded(json.dumps({"text": "a" * MAX_TEXT_CHARS}).encode()), Command)
    assert isinstance(decoded(json.dumps({"text": "a" * (MAX_TEXT_CHARS + 1)}).encode()), Rejection)


@pytest.mark.parametrize("robot_id", ["r1", "kitchen-bot", "R2_D2", "robot.7"])
def test_robot_ids_that_make_one_key_chunk(robot_id: str) -> None:
    assert check_robot_id(robot_id) == robot_id


@pytest.mark.parametrize("robot_id", ["", "a/b", "*", "r$1", "r?", "-r", ".r", "x" * 65, "r 1"])
def test_robot_ids_zenoh_reserves_or_shells_mangle_are_refused(robot_id: str) -> None:
    with pytest.raises(UsageError, match="robot id"):
        check_robot_id(robot_id)


def test_key_expressions_mirror_the_recording_topics() -> None:
    keys = Keys("r1")
    assert keys.commands == "saytree/r1/language/commands"
    assert keys.action_status == "saytree/r1/language/action_status"
    assert keys.parse == "saytree/r1/language/parse"
    assert keys.tree_snapshot == "saytree/r1/tree/snapshot"
    assert keys.joint_states == "saytree/r1/joint_states"
    assert keys.base == "saytree/r1/robot/base"
    assert keys.speech == "saytree/r1/speech"
    assert keys.safety_event == "saytree/r1/safety/event"
    assert (keys.status, keys.tree, keys.alive) == (
        "saytree/r1/status",
        "saytree/r1/tree",
        "saytree/r1/alive",
    )
    assert robot_of(keys.alive) == "r1"
    assert robot_of("other/r1/alive") == ""


def test_encoding_is_json_with_non_finite_numbers_as_null() -> None:
    import numpy as np

    message = {"position": np.array([0.5, float("nan")]), "x": float("inf")}
    assert decode(encode(message)) == {"position": [0.5, None], "x": None}
    assert decode(b"not json") is None


def test_statuses_are_defined_once_in_the_shared_vocabulary() -> None:
    from executive import missions, runtime
    from primitives import actions

    assert protocol.FINAL is actions.FINAL is runtime.FINAL is missions.FINAL
    assert {str(s) for s in actions.FINAL} <= {str(s) for s in actions.CommandStatus}


long_numbers = st.tuples(st.integers(min_value=1, max_value=6000), st.sampled_from([b"", b"-"])).map(
    lambda n: b'{"id": "c1", "text": "stop", "n": ' + n[1] + b"1" * n[0] + b"}"
)


@settings(max_examples=500, deadline=None)
@given(st.binary(max_size=300) | st.text(max_size=300).map(str.encode) | long_numbers)
def test_no_bytes_make_the_decoder_raise(payload: bytes) -> None:
    assert isinstance(decoded(payload), Command | Rejection)


@settings(max_examples=300, deadline=None)
@given(
    st.dictionaries(
        st.sampled_from(["id", "text", "source", "client", "x"]),
        st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=20),
    )
)
def test_a_readable_id_is_on_every_answer(data: dict[str, object]) -> None:
    result = decoded(json.dumps(data).encode())
    if isinstance(result, Command):
        assert result.id == (data.get("id") or "r1-7")
    elif isinstance(data.get("id"), str) and data["id"] and data.get("client") is None:
        assert result.id == data["id"]


def test_decoding_what_the_robot_sends_never_raises_either() -> None:
    assert decode(b'{"n": ' + b"1" * 5000 + b"}") is None
    assert decode(b"\xff") is None
