"""Speech the suite makes itself: espeak-ng renders commands (cached per session), a recogniser per scene."""

from __future__ import annotations

import importlib.util
import shutil
from collections.abc import Callable

import numpy as np
import numpy.typing as npt
import pytest

from primitives.world import Scene

HAVE_RECOGNISER = importlib.util.find_spec("pocketsphinx") is not None
HAVE_ESPEAK = shutil.which("espeak-ng") is not None
needs_speech = pytest.mark.skipif(
    not (HAVE_RECOGNISER and HAVE_ESPEAK),
    reason="spoken-command tests need pocketsphinx (pip install '.[voice]') and espeak-ng (apt-get install espeak-ng)",
)
needs_recogniser = pytest.mark.skipif(
    not HAVE_RECOGNISER, reason="needs pocketsphinx (pip install '.[voice]')"
)

Say = Callable[..., npt.NDArray[np.int16]]


@pytest.fixture(scope="session")
def say() -> Say:
    """Render text with espeak-ng at 16 kHz (each text, voice and speed once per session)."""
    if not HAVE_ESPEAK:
        pytest.skip("espeak-ng not installed (apt-get install espeak-ng)")
    from executive.voice.audio import render

    cache: dict[tuple[str, str, int], npt.NDArray[np.int16]] = {}

    def speak(text: str, voice: str = "en-us", speed: int = 160) -> npt.NDArray[np.int16]:
        key = (text, voice, speed)
        if key not in cache:
            cache[key] = render(text, voice=voice, speed=speed)
        return cache[key].copy()

    return speak


@pytest.fixture(scope="session")
def recognisers() -> Callable[[str], object]:
    """One recogniser per built-in scene, made on first use."""
    if not HAVE_RECOGNISER:
        pytest.skip("pocketsphinx not installed (pip install '.[voice]')")
    from executive.voice.recognizer import Recogniser

    made: dict[str, Recogniser] = {}

    def get(name: str) -> Recogniser:
        if name not in made:
            made[name] = Recogniser(Scene.builtin(name))
        return made[name]

    return get
