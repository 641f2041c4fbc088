"""A person's recorded voice, not a synthetic one: CMU's "go forward ten meters" is heard and driven.

The recording is PocketSphinx's own test utterance (Debian's ``pocketsphinx-testdata``, which
``.ci/run`` installs): a man saying "go forward ten meters", 16 kHz mono 16-bit raw samples.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from executive.language import CommandParser
from executive.runtime import Executive
from executive.speech import QuietSpeaker
from executive.voice.audio import RATE
from primitives.world import Scene
from tests.voice.conftest import needs_recogniser

RECORDING = Path("/usr/share/pocketsphinx/test/data/goforward.raw")

pytestmark = [
    needs_recogniser,
    pytest.mark.skipif(
        not RECORDING.exists(),
        reason="needs a recorded voice: apt-get install pocketsphinx-testdata",
    ),
]


def recorded() -> np.ndarray:
    return np.fromfile(RECORDING, dtype=np.int16)


def test_the_recognised_text_means_what_was_said() -> None:
    from executive.voice.recognizer import Recogniser, RecogniserConfig

    recogniser = Recogniser(Scene.builtin("home"))
    try:
        hypothesis = recogniser.recognise(recorded())
    finally:
        recogniser.close()
    typed = CommandParser(Scene.builtin("home")).parse("go forward ten meters")
    heard = CommandParser(Scene.builtin("home")).parse(hypothesis.text)
    assert [s.to_dict() for s in heard.steps] == [s.to_dict() for s in typed.steps], hypothesis.text
    assert hypothesis.confidence >= RecogniserConfig().threshold  # sure enough to act on
    assert hypothesis.warp == pytest.approx(1.0, abs=0.02)  # a man's voice is taken as it is


def test_the_robot_drives_forward_when_told_aloud() -> None:
    from executive.voice.commands import VoiceCommands

    ex = Executive(scene="home", speaker=QuietSpeaker())
    ex.voice = VoiceCommands(ex)
    start = ex.robot.base_state().pose
    handle = ex.submit_audio(recorded(), RATE)
    assert handle.source == "voice" and handle.status == "queued", handle.message
    assert ex.run_until(handle, timeout=120.0)
    assert handle.status == "succeeded", handle.message
    end = ex.robot.base_state().pose
    assert end[0] - start[0] > 5.0  # forward, as far as the floor plan lets it (5.25 m)
    assert end[1] == pytest.approx(start[1], abs=0.01) and end[2] == pytest.approx(start[2], abs=0.01)
