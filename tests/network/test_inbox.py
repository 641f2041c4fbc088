"""Admission of network commands, without a network: bounds, rate limits, stops first, fuzzing."""

from __future__ import annotations

import json
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from executive.network.inbox import Inbox, Limits, Outcome, Received, is_stop
from executive.network.protocol import MAX_ID_CHARS, Keys

KEY = Keys("r1").commands


class Clock:
    """Wall time that moves only when told."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def payload(text: str = "turn left a bit", **fields: Any) -> bytes:
    return json.dumps({"text": text, **fields}).encode()


def inbox(**limits: Any) -> tuple[Inbox, Clock]:
    clock = Clock()
    return Inbox("r1", Limits(**limits), clock=clock, tick=lambda: 42), clock


def test_a_command_is_queued_with_its_client_and_the_tick_it_arrived_in() -> None:
    box, _ = inbox()
    received = box.receive(payload(id="1", client="tablet"), KEY)
    assert received.outcome == Outcome.QUEUED
    command = box.take_command()
    assert command is not None
    assert (command.id, command.client, command.text, command.received_tick) == (
        "1",
        "tablet",
        "turn left a bit",
        42,
    )
    assert box.take_command() is None


@pytest.mark.parametrize("key", ["saytree/**", "saytree/*/language/commands", "saytree/r1/**"])
def test_a_put_on_a_wildcard_commands_no_robot(key: str) -> None:
    box, _ = inbox()
    received = box.receive(payload("go to the kitchen", id="w", client="c"), key)
    assert received.outcome == Outcome.REFUSED
    assert received.rejection is not None
    assert (received.rejection.id, received.rejection.client) == ("w", "c")
    assert f"commands are taken on {KEY} exactly, not on {key}" == received.rejection.message
    assert box.take_command() is None and box.take_stops(10) == []


def test_each_client_has_its_own_rate() -> None:
    box, clock = inbox(client_rate=2.0, client_burst=3)
    outcomes = [box.receive(payload(id=str(i), client="a"), KEY).outcome for i in range(5)]
    assert outcomes == [Outcome.QUEUED] * 3 + [Outcome.REFUSED] * 2
    refused = box.receive(payload(id="x", client="a"), KEY).rejection
    assert refused is not None and refused.message.startswith("rate limit: at most 2 commands a second")
    assert box.receive(payload(id="0", client="b"), KEY).outcome == Outcome.QUEUED  # b is not a
    clock.now += 0.5  # one more token for a
    assert box.receive(payload(id="5", client="a"), KEY).outcome == Outcome.QUEUED
    assert box.receive(payload(id="6", client="a"), KEY).outcome == Outcome.REFUSED


def test_all_clients_together_have_a_rate_too() -> None:
    box, _ = inbox(total_rate=1.0, total_burst=4)
    outcomes = [box.receive(payload(client=f"c{i}"), KEY).outcome for i in range(6)]
    assert outcomes == [Outcome.QUEUED] * 4 + [Outcome.REFUSED] * 2


def test_the_inbox_is_bounded_and_says_so() -> None:
    box, _ = inbox(inbox=3, client_burst=100, total_burst=100)
    outcomes = [box.receive(payload(id=str(i)), KEY) for i in range(5)]
    assert [r.outcome for r in outcomes] == [Outcome.QUEUED] * 3 + [Outcome.REFUSED] * 2
    rejection = outcomes[-1].rejection
    assert rejection is not None
    assert rejection.message.startswith("server busy: 3 commands are waiting to be read (limit 3)")
    assert box.take_command() is not None
    assert box.receive(payload(id="later"), KEY).outcome == Outcome.QUEUED
    assert box.stats()["peak_waiting"] == 3


def test_stops_skip_the_line_and_are_never_rate_limited() -> None:
    box, _ = inbox(client_rate=1.0, client_burst=1, inbox=1)
    assert box.receive(payload(id="1", client="a"), KEY).outcome == Outcome.QUEUED
    assert box.receive(payload(id="2", client="a"), KEY).outcome == Outcome.REFUSED
    for i, text in enumerate(["stop", "STOP!", "halt", "please stop now", "emergency stop", "e-stop"]):
        assert box.receive(payload(text, id=f"s{i}", client="a"), KEY).outcome == Outcome.STOP, text
    assert [c.id for c in box.take_stops(2)] == ["s0", "s1"]
    assert box.stops_waiting == 4


def test_the_stop_lane_is_bounded_too() -> None:
    box, _ = inbox(stops=2)
    outcomes = [box.receive(payload("stop", id=str(i)), KEY) for i in range(3)]
    assert [r.outcome for r in outcomes] == [Outcome.STOP, Outcome.STOP, Outcome.REFUSED]
    rejection = outcomes[-1].rejection
    assert rejection is not None and "the robot is stopping" in rejection.message


@pytest.mark.parametrize(
    ("text", "stop"),
    [
        ("stop", True),
        ("Stop.", True),
        ("robot, halt!", True),
        ("freeze", True),
        ("stand still", True),
        ("go to the kitchen", False),
        ("stopwatch", False),
        ("bring me the cup", False),
    ],
)
def test_which_texts_take_the_stop_lane(text: str, stop: bool) -> None:
    assert is_stop(text) is stop


def test_refusals_past_the_answer_rate_are_dropped_unanswered_and_counted() -> None:
    box, clock = inbox(client_rate=0.1, client_burst=1, answer_rate=1.0, answer_burst=2)
    outcomes = [box.receive(payload(id=str(i), client="f"), KEY).outcome for i in range(5)]
    assert outcomes == [Outcome.QUEUED, Outcome.REFUSED, Outcome.REFUSED, Outcome.DROPPED, Outcome.DROPPED]
    assert box.stats()["dropped"] == 2
    clock.now += 1.0
    assert box.receive(payload(id="5", client="f"), KEY).outcome == Outcome.REFUSED


def test_clients_are_remembered_within_a_bound() -> None:
    box, _ = inbox(clients=8)
    for i in range(1000):
        box.receive(payload(client=f"c{i}"), KEY)
    assert len(box._clients) <= 8


def test_after_close_everything_is_refused_and_what_waited_is_returned() -> None:
    box, _ = inbox()
    box.receive(payload(id="a"), KEY)
    box.receive(payload("stop", id="b"), KEY)
    assert [c.id for c in box.close()] == ["b", "a"]
    received = box.receive(payload(id="c"), KEY)
    assert received.outcome == Outcome.REFUSED
    assert received.rejection is not None and "shutting down" in received.rejection.message


# ------------------------------------------------------------------------------------- fuzzing

json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers()
    | st.floats(allow_nan=True)
    | st.text(max_size=30)
    | st.sampled_from(["stop", "go to the kitchen", "say hi"]),
    lambda children: (
        st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4)
    ),
    max_leaves=12,
)
command_like = st.fixed_dictionaries(
    {},
    optional={
        "id": st.text(max_size=MAX_ID_CHARS + 5) | json_values,
        "text": st.text(max_size=40) | st.sampled_from(["stop", "turn left a bit"]) | json_values,
        "source": st.text(max_size=70) | json_values,
        "client": st.text(max_size=70) | st.sampled_from(["a", "b"]) | json_values,
        "extra": json_values,
    },
)
huge_numbers = st.integers(min_value=101, max_value=6000).map(
    lambda digits: b'{"id": "h", "text": "stop", "n": ' + b"7" * digits + b"}"
)
payloads = (
    st.binary(max_size=200)
    | json_values.map(lambda v: json.dumps(v).encode())
    | command_like.map(lambda v: json.dumps(v).encode())
    | huge_numbers
)


def check(received: Received, data: Any) -> None:
    """One verdict, and it says what it must."""
    if received.outcome in (Outcome.QUEUED, Outcome.STOP):
        assert received.command is not None and received.rejection is None
        assert isinstance(received.command.text, str) and received.command.text.strip()
    else:
        assert received.rejection is not None and received.command is None
        assert received.rejection.message
    identified = isinstance(data, dict) and isinstance(data.get("id"), str) and data["id"]
    if identified and len(data["id"]) <= MAX_ID_CHARS and received.rejection is not None:
        client = data.get("client")
        if client is None or (isinstance(client, str) and received.rejection.client == client):
            assert received.rejection.id == data["id"]  # answered on the client's own id


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(payloads, min_size=1, max_size=20), st.sampled_from([KEY, "saytree/**"]))
def test_no_payload_makes_the_receiver_raise_and_each_gets_one_verdict(batch: list[bytes], key: str) -> None:
    box, _ = inbox()
    for raw in batch:
        received = box.receive(raw, key)
        try:
            data = json.loads(raw)
        except ValueError:
            data = None
        check(received, data)
    counts = box.stats()
    assert sum(counts[o.value] for o in Outcome) == len(batch)


def test_a_number_past_pythons_digit_limit_is_refused_on_its_id() -> None:
    box, _ = inbox()
    received = box.receive(b'{"id": "big", "text": "stop", "n": ' + b"9" * 4301 + b"}", KEY)
    assert received.outcome == Outcome.REFUSED
    assert received.rejection is not None
    assert received.rejection.id == "big"
    assert received.rejection.message == "a number in the payload has 4301 digits (limit 100)"
