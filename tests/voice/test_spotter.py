"""The stop keyword: heard within 300 ms of the word's end, also mid-stream, and braking in the next tick."""

from __future__ import annotations

import numpy as np
import pytest

from executive.testing import TreeTest
from executive.voice.audio import RATE, silence
from tests.voice.conftest import Say, needs_speech

pytestmark = needs_speech


def word_end(samples: np.ndarray) -> int:
    loud = np.nonzero(np.abs(samples.astype(np.int32)) > 327)[0]
    return int(loud[-1]) + 1


@pytest.mark.parametrize(("word", "voice"), [("stop", "en-us"), ("stop", "en-us+f2"), ("halt", "en-us+f2")])
def test_stop_is_spotted_soon_after_the_word(say: Say, word: str, voice: str) -> None:
    from executive.voice.spotter import StopSpotter

    before = say("go to the kitchen", voice)
    spoken = say(word, voice)
    stream = np.concatenate([before, silence(0.3), spoken, silence(0.5)])
    end = (len(before) + len(silence(0.3)) + word_end(spoken)) / RATE
    spots = StopSpotter().feed(stream)
    assert [s.word for s in spots] == [word]
    assert spots[0].at - end <= 0.3


def test_no_stop_in_other_commands(say: Say) -> None:
    from executive.voice.spotter import StopSpotter

    spotter = StopSpotter()
    for text in ("pick up the red cup", "put it on the table", "follow alice", "bring me the apple"):
        spotter.reset()
        assert spotter.feed(np.concatenate([say(text), silence(0.5)])) == [], text


def test_spoken_stop_brakes_in_the_next_tick(say: Say) -> None:
    from executive.voice.commands import VoiceCommands

    t = TreeTest("go to the kitchen")
    t.tick(50)
    assert t.status("Drive to kitchen") == "RUNNING"
    voice = VoiceCommands(t.ex)
    stream = np.concatenate([say("stop"), silence(0.5)])
    stop = None
    for i in range(0, len(stream), 480):  # 30 ms blocks, as a microphone delivers them
        stop = voice.hear_stop(stream[i : i + 480]) or stop
        if stop is not None:
            break
    assert stop is not None and stop.source == "voice"
    assert t.status("Drive to kitchen") == "RUNNING"  # nothing changed between ticks
    t.tick()
    assert t.status("Drive to kitchen") == "INVALID"
    assert t.status("Brake to rest") in ("RUNNING", "SUCCESS")
    t.tick()
    assert t.status("Brake to rest") in ("RUNNING", "SUCCESS")


def test_listener_spots_stop_while_the_last_utterance_is_decoded(say: Say) -> None:
    from executive.runtime import Executive
    from executive.speech import QuietSpeaker
    from executive.voice.commands import VoiceCommands
    from executive.voice.listen import Listener

    ex = Executive(scene="home", speaker=QuietSpeaker())
    voice = VoiceCommands(ex)
    listener = Listener(voice)
    stream = np.concatenate([silence(0.3), say("go to the kitchen"), silence(0.6), say("stop"), silence(0.6)])
    stops = []
    for i in range(0, len(stream), 480):
        stop = listener.feed(stream[i : i + 480])
        if stop is not None:
            stops.append(stop)
    listener.flush()
    assert len(stops) == 1 and stops[0].steps[0].action == "stop"
    assert ex.ctx.gate.stop_requested  # the next tick brakes
    spoken = [h for h in listener.heard if h is not stops[0]]
    assert spoken and spoken[0].text  # the command before it was decoded too


def test_the_noise_floor_repeats(say: Say) -> None:
    from executive.voice.spotter import SpotterConfig, StopSpotter

    config = SpotterConfig(noise_floor=-50.0)
    stream = np.concatenate([say("go to the kitchen"), silence(0.3), say("stop"), silence(0.5)])
    first, second = StopSpotter(config), StopSpotter(config)
    assert first.feed(stream) == second.feed(stream)  # the same noise for the same stream


def test_what_came_before_does_not_change_what_is_heard(say: Say) -> None:
    """A stream is heard the same by a fresh spotter and by one that heard other streams first."""
    from executive.voice.spotter import StopSpotter

    stream = np.concatenate([say("follow alice"), silence(0.3), say("stop"), silence(0.6)])
    fresh = StopSpotter().feed(stream)
    used = StopSpotter()
    for text in ("go to the kitchen", "pick up the red cup", "say hello to everyone"):
        used.feed(np.concatenate([say(text, voice="en-us+f2"), silence(0.5)]))
        used.reset()
    assert used.feed(stream) == fresh
    assert [s.word for s in fresh] == ["stop"]
