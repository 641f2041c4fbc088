"""A listener that thins the streamed topics says so, and the ticks nobody wants make nothing."""

from __future__ import annotations

from collections import Counter

from executive.recording import read_messages
from executive.runtime import STREAMED_TOPICS, Executive


def _counting(ex: Executive, **options) -> Counter:
    seen: Counter = Counter()
    ex.on_event(lambda topic, message, now: seen.update([topic]), **options)
    return seen


def test_a_listener_that_wants_every_tenth_tick_gets_every_tenth_tick() -> None:
    ex = Executive(scene="home")
    every_tenth = _counting(ex, wants=lambda topic, now: ex.tick_count % 10 == 0)
    for _ in range(100):
        ex.tick()
    assert every_tenth["/joint_states"] == 10
    assert every_tenth["/robot/base"] == 10
    assert every_tenth["/tree/snapshot"] >= 1  # not a streamed topic: made whenever it changes


def test_a_listener_without_wants_still_gets_every_tick_and_so_do_the_others() -> None:
    ex = Executive(scene="home")
    nothing = _counting(ex, wants=lambda topic, now: False)
    everything = _counting(ex)
    for _ in range(20):
        ex.tick()
    assert everything["/joint_states"] == 20
    # A message once made goes to every listener: wants only says which ticks make it.
    assert nothing["/joint_states"] == 20


def test_no_listener_wanting_a_tick_makes_no_streamed_message() -> None:
    ex = Executive(scene="home")
    nothing = _counting(ex, wants=lambda topic, now: topic not in STREAMED_TOPICS)
    for _ in range(20):
        ex.tick()
    assert nothing["/joint_states"] == 0 and nothing["/robot/base"] == 0
    assert nothing["/tree/snapshot"] >= 1


def test_a_recording_keeps_its_own_rate_beside_a_listener_that_wants_nothing(tmp_path) -> None:
    path = tmp_path / "run.mcap"
    ex = Executive(scene="home", record=path)
    _counting(ex, wants=lambda topic, now: False)
    for _ in range(30):
        ex.tick()
    ex.close()
    topics = Counter(m.topic for m in read_messages(path))
    assert topics["/joint_states"] == 30
