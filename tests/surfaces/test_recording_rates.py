"""Recording decimation: ``joint_rate`` thins the per-tick topics and nothing else."""

from __future__ import annotations

import itertools
from collections import Counter
from pathlib import Path

import pytest

from executive.errors import UsageError
from executive.recording import JOINT_RATE_TOPICS, Recorder, read_messages
from executive.runtime import Executive
from executive.speech import QuietSpeaker

DT = 0.01


def _joint_message(t: float) -> dict[str, object]:
    return {"name": ["j"], "position": [t], "velocity": [0.0]}


def test_a_decimated_topic_keeps_one_message_a_period_from_the_first(tmp_path: Path) -> None:
    path = tmp_path / "r.mcap"
    with Recorder.decimated(path, 10.0) as recorder:
        for k in range(1, 101):  # 1 s at 100 Hz
            t = k * DT
            recorder.write("/joint_states", _joint_message(t), t)
            recorder.write("/language/command", {"id": f"c{k}", "text": "x", "source": "test"}, t)
    times = [m.log_time for m in read_messages(path) if m.topic == "/joint_states"]
    assert len(times) == 10
    assert times[0] == pytest.approx(0.01)
    assert all(b - a == pytest.approx(0.1, abs=1e-6) for a, b in itertools.pairwise(times))
    assert sum(1 for m in read_messages(path) if m.topic == "/language/command") == 100


def test_wants_says_ahead_what_write_would_drop(tmp_path: Path) -> None:
    with Recorder.decimated(tmp_path / "r.mcap", 10.0) as recorder:
        assert recorder.wants("/tf", 0.01)
        recorder.write_json("/tf", b'{"transforms":[]}', 0.01)
        assert not recorder.wants("/tf", 0.05)
        assert recorder.wants("/tf", 0.11)
        assert recorder.wants("/scene", 0.05)  # not decimated


@pytest.mark.parametrize("rate", [0.0, -1.0, float("inf"), float("nan")])
def test_a_rate_that_is_not_a_positive_number_is_a_usage_error(tmp_path: Path, rate: float) -> None:
    with pytest.raises(UsageError, match="recording rate"):
        Recorder.decimated(tmp_path / "r.mcap", rate)


def test_the_executive_records_the_per_tick_topics_at_the_joint_rate(tmp_path: Path) -> None:
    every, thinned = tmp_path / "every.mcap", tmp_path / "thinned.mcap"
    for path, rate in ((every, None), (thinned, 20.0)):
        with Executive(speaker=QuietSpeaker(), record=path, joint_rate=rate) as ex:
            ex.run_until(ex.submit("turn left a bit"), timeout=30.0)
    full = Counter(m.topic for m in read_messages(every))
    thin = Counter(m.topic for m in read_messages(thinned))
    for topic in JOINT_RATE_TOPICS:
        assert full[topic] > 0
        assert thin[topic] == pytest.approx(full[topic] / 5, abs=2), topic
    for topic in ("/language/command", "/language/action_status", "/tree/snapshot", "/world/objects"):
        assert thin[topic] == full[topic], topic
