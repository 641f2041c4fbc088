"""The one real-time loop: waits until the sim's present is due, counts late ticks, starts afresh when far behind.

The wall clock is a fake here (``time.monotonic`` patched), so nothing waits for real.
"""

from __future__ import annotations

import pytest

import executive.pacing as pacing
from executive.pacing import Pacer
from primitives.clock import SimClock


class FakeWall:
    def __init__(self) -> None:
        self.now = 100.0
        self.blocked: list[float] = []

    def monotonic(self) -> float:
        return self.now

    def block(self, seconds: float) -> None:
        self.blocked.append(seconds)
        self.now += seconds


@pytest.fixture
def wall(monkeypatch: pytest.MonkeyPatch) -> FakeWall:
    fake = FakeWall()
    monkeypatch.setattr(pacing.time, "monotonic", fake.monotonic)
    return fake


def test_an_early_tick_waits_until_its_time(wall: FakeWall) -> None:
    clock = SimClock()
    pacer = Pacer(clock)
    clock.advance(0.01)
    wall.now += 0.004  # the tick took 4 ms of a 10 ms period
    assert pacer.wait(wall.block) == 0.0
    assert wall.blocked == [pytest.approx(0.006)]
    assert pacer.overruns == 0


def test_a_late_tick_is_counted_and_not_waited_for(wall: FakeWall) -> None:
    clock = SimClock()
    pacer = Pacer(clock)
    clock.advance(0.01)
    wall.now += 0.015
    assert pacer.wait(wall.block) == pytest.approx(0.005)
    assert wall.blocked == [] and pacer.overruns == 1 and pacer.resyncs == 0
    clock.advance(0.01)  # the next tick is due 20 ms after the start: it catches up
    wall.now += 0.001
    assert pacer.wait(wall.block) == 0.0 and wall.blocked == [pytest.approx(0.004)]


def test_far_behind_it_starts_afresh_instead_of_running_flat_out(wall: FakeWall) -> None:
    clock = SimClock()
    pacer = Pacer(clock, max_lag=0.25)
    clock.advance(0.01)
    wall.now += 1.0  # a debugger, a busy machine
    assert pacer.wait(wall.block) == pytest.approx(0.99)
    assert pacer.resyncs == 1
    clock.advance(0.01)
    wall.now += 0.002
    pacer.wait(wall.block)
    assert wall.blocked == [pytest.approx(0.008)]  # paced from the restart, not from the start


def test_rate_scale_and_stop(wall: FakeWall) -> None:
    clock = SimClock()
    pacer = Pacer(clock, rate_scale=2.0)
    clock.advance(0.02)  # 20 ms of sim at twice real time: due 10 ms later
    pacer.wait(wall.block)
    assert wall.blocked == [pytest.approx(0.01)]
    clock.advance(1.0)
    assert pacer.wait(wall.block, stop=lambda: True) == 0.0  # asked to stop: no waiting
    assert len(wall.blocked) == 1
    with pytest.raises(ValueError, match="rate_scale"):
        Pacer(clock, rate_scale=0.0)
