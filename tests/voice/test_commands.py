"""Executive.submit_audio: act on what was clearly heard, ask "Did you say …?" otherwise, record it all."""

from __future__ import annotations

import base64
from pathlib import Path

import numpy as np
import pytest

from executive.runtime import Executive
from executive.speech import QuietSpeaker
from executive.voice.audio import RATE
from tests.voice.conftest import Say, needs_speech

pytestmark = needs_speech


def executive(threshold: float, record: Path | None = None, agreement: float | None = None) -> Executive:
    """An executive that acts on what is heard at ``threshold`` (and, when given, N-best ``agreement``)."""
    from executive.voice.commands import VoiceCommands
    from executive.voice.recognizer import RecogniserConfig

    ex = Executive(scene="home", speaker=QuietSpeaker(), record=record)
    config = RecogniserConfig(threshold=threshold, agreement=agreement, agreement_floor=0.0)
    ex.voice = VoiceCommands(ex, recogniser=config)
    return ex


def test_a_clearly_heard_command_runs(say: Say) -> None:
    ex = executive(threshold=0.0)
    handle = ex.submit_audio(say("go to the kitchen"), RATE)
    assert handle.source == "voice" and handle.text == "go to the kitchen"
    assert handle.status == "queued"
    assert ex.run_until(handle, timeout=60.0)
    assert handle.status == "succeeded"


def test_an_unsure_command_is_asked_and_not_acted_on(say: Say) -> None:
    ex = executive(threshold=1.01)  # nothing is sure enough
    handle = ex.submit_audio(say("go to the kitchen"), RATE)
    assert handle.status == "clarify"
    assert handle.message == "Did you say 'go to the kitchen'?"
    ex.tick()
    assert ex.idle and ex.current is None and not ex.queue  # nothing moves
    answer = ex.submit("yes", source="repl")
    assert answer.text == "go to the kitchen" and answer.status == "queued"
    assert ex.run_until(answer, timeout=60.0) and answer.status == "succeeded"


def test_a_command_the_n_best_list_agrees_on_runs_below_the_threshold(say: Say) -> None:
    asks = executive(threshold=1.01)
    asked = asks.submit_audio(say("go to the kitchen"), RATE)
    assert asked.status == "clarify"  # the words alone are never sure enough here
    assert asks.voice is not None and asks.voice.last is not None
    agreed = asks.voice.last.hypothesis.agreement
    assert agreed >= 0.5  # most of the N-best list says it some way that means the same
    ex = executive(threshold=1.01, agreement=agreed)
    handle = ex.submit_audio(say("go to the kitchen"), RATE)
    assert handle.status == "queued" and handle.text == "go to the kitchen"
    assert ex.run_until(handle, timeout=60.0) and handle.status == "succeeded"
    x, y, _ = ex.scene.robot_pose
    assert ex.scene.room_at(x, y) == "kitchen"  # it drove there


def test_the_agreement_knows_what_it_refers_to(say: Say) -> None:
    """ "put it on the sofa" holding the red cup: the N-best list is read in the conversation."""
    ex = executive(threshold=1.01, agreement=0.5)
    assert ex.run_until(ex.submit("pick up the red cup"), timeout=120.0)
    ex.submit_audio(say("put it on the sofa"), RATE)
    assert ex.voice is not None and ex.voice.last is not None
    heard = ex.voice.last.hypothesis
    assert heard.text == "put it on the sofa"
    assert heard.agreement > 0.0  # to a parser that knows no "it", nothing in the list means anything


def test_no_drops_what_was_heard_and_other_words_are_a_new_command(say: Say) -> None:
    ex = executive(threshold=1.01)
    ex.submit_audio(say("go to the kitchen"), RATE)
    no = ex.submit("no", source="repl")
    assert no.status == "succeeded" and "not acted on" in no.message
    assert ex.idle and ex.voice is not None and ex.voice.pending is None
    ex.submit_audio(say("go to the kitchen"), RATE)
    other = ex.submit("go to the bedroom", source="repl")
    assert other.text == "go to the bedroom" and other.status == "queued"


def test_a_spoken_no_answers_the_question_and_nothing_moves(say: Say) -> None:
    # Without the question, the command language hears this "no" as "who" (0.07).
    ex = executive(threshold=1.01)
    ex.submit_audio(say("go to the kitchen"), RATE)
    assert ex.voice is not None and ex.voice.pending is not None
    start = ex.robot.base_state()
    no = ex.submit_audio(say("no"), RATE)
    assert no.status == "succeeded" and "not acted on" in no.message
    assert ex.voice.pending is None
    for _ in range(50):
        ex.tick()
    assert ex.idle and ex.at_rest()
    assert (ex.robot.base_state().x, ex.robot.base_state().y) == (start.x, start.y)


def test_a_spoken_yes_answers_the_question(say: Say) -> None:
    ex = executive(threshold=0.85)
    assert ex.voice is not None
    ex.voice.pending = ex.voice.recogniser.recognise(say("go to the kitchen"))  # as if heard unsure
    yes = ex.submit_audio(say("yes"), RATE)
    assert yes.text == "go to the kitchen" and yes.status == "queued"


def test_a_new_command_while_a_question_waits_is_heard_as_a_command(say: Say) -> None:
    ex = executive(threshold=1.01)
    ex.submit_audio(say("go to the kitchen"), RATE)
    other = ex.submit_audio(say("pick up the red cup"), RATE)
    assert other.status == "clarify" and other.message == "Did you say 'pick up the red cup'?"


@pytest.mark.parametrize(
    ("text", "voice"),
    [("smash the glass vase", "en-us+f2"), ("run to the kitchen", "en-us"), ("throw the red cup at bob", "en-us+f2"),
     ("jump on the sofa", "en-us")],
)  # fmt: skip
def test_a_refused_command_is_heard_as_said_and_refused(say: Say, text: str, voice: str) -> None:
    """Acting on whatever is heard, a refused verb is still refused: it is heard, not a near allowed one.

    (Without the policy's verbs in the language, "smash the glass vase" was heard as "snatch …".)
    """
    ex = executive(threshold=0.0)
    start = ex.robot.base_state()
    handle = ex.submit_audio(say(text, voice=voice), RATE)
    assert handle.text.split()[0] == text.split()[0]
    assert handle.status == "rejected" and "forbidden-action" in handle.message
    for _ in range(50):
        ex.tick()
    assert ex.idle and ex.at_rest()
    assert (ex.robot.base_state().x, ex.robot.base_state().y) == (start.x, start.y)


@pytest.mark.parametrize("word", ["stop", "halt"])
def test_a_spoken_stop_is_never_asked(say: Say, word: str) -> None:
    ex = executive(threshold=1.01)
    moving = ex.submit("go to the kitchen")
    ex.run_for(0.5)
    stop = ex.submit_audio(say(word), RATE)
    assert stop.steps and stop.steps[0].action == "stop"
    ex.tick()
    assert ex.root.stop_branch.status.name in ("RUNNING", "SUCCESS")
    assert ex.run_until(moving, timeout=10.0) and moving.status == "stopped"


def test_a_command_the_spotter_took_for_a_stop_is_asked_back(say: Say) -> None:
    """The spotter fires on a command: the robot brakes and asks, and a yes runs the command."""
    from executive.voice.commands import VoiceCommands
    from executive.voice.spotter import SpotterConfig

    ex = Executive(scene="home", speaker=QuietSpeaker())
    eager = SpotterConfig(keywords=(("stop", 1e-40),))  # hears "stop" in anything
    ex.voice = VoiceCommands(ex, spotter=eager)
    start = ex.robot.base_state()
    asked = ex.submit_audio(say("go to the kitchen"), RATE)
    assert ex.voice.last is not None and ex.voice.last.spots  # the spotter fired
    assert asked.status == "clarify" and asked.message == "I stopped. Did you say 'go to the kitchen'?"
    for _ in range(50):
        ex.tick()
    assert ex.idle and ex.at_rest()  # nothing runs without the yes
    assert (ex.robot.base_state().x, ex.robot.base_state().y) == (start.x, start.y)
    yes = ex.submit("yes")
    assert yes.text == "go to the kitchen" and yes.status in ("queued", "executing")


def test_a_live_stream_asks_too_after_its_spotter_braked(say: Say) -> None:
    """From a microphone (the spotter fed block by block), the next utterance is asked back too."""
    from executive.voice.commands import VoiceCommands
    from executive.voice.spotter import SpotterConfig

    ex = Executive(scene="home", speaker=QuietSpeaker())
    ex.voice = VoiceCommands(ex, spotter=SpotterConfig(keywords=(("stop", 1e-40),)))
    utterance = say("go to the kitchen")
    stop = None
    for i in range(0, len(utterance), 480):  # 30 ms blocks, as a microphone delivers them
        stop = ex.voice.hear_stop(utterance[i : i + 480]) or stop
    assert stop is not None and stop.text == "stop"
    asked = ex.voice.submit_audio(utterance, RATE, spot=False)  # the listener's endpointer hands it over
    assert asked.status == "clarify" and asked.message == "I stopped. Did you say 'go to the kitchen'?"
    again = ex.voice.submit_audio(utterance, RATE, spot=False)  # that stop is spent: a new command
    assert again.status in ("queued", "executing", "clarify") and not again.message.startswith("I stopped")


def test_a_stop_said_alone_is_one_stop(say: Say) -> None:
    ex = executive(threshold=0.0)  # sure of everything: nothing but the stop is submitted
    assert ex.voice is not None
    before = len(ex.handles)
    stop = ex.submit_audio(say("stop"), RATE)
    assert stop.text == "stop" and ex.voice.pending is None
    assert [h.text for h in ex.handles[before:]] == ["stop"]


def test_audio_at_another_rate_is_converted(say: Say) -> None:
    ex = executive(threshold=0.0)
    samples = say("go to the kitchen").astype(np.float64) / 32768.0
    upsampled = np.interp(np.arange(0, len(samples), 16000 / 44100), np.arange(len(samples)), samples)
    stereo = np.stack([upsampled, upsampled], axis=1)
    handle = ex.submit_audio(stereo, 44100)
    assert handle.text == "go to the kitchen"


def test_the_recording_has_the_hypothesis_and_the_audio(say: Say, tmp_path: Path) -> None:
    from executive.recording import RECORDED_TOPICS, read_messages

    path = tmp_path / "voice.mcap"
    ex = executive(threshold=0.0, record=path)
    audio = say("go to the kitchen")
    handle = ex.submit_audio(audio, RATE)
    ex.run_until(handle, timeout=60.0)
    ex.close()
    messages = list(read_messages(path))
    commands = [m.message for m in messages if m.topic == "/language/command"]
    assert commands[0]["source"] == "voice" and commands[0]["text"] == "go to the kitchen"
    assert commands[0]["hypothesis"]["text"] == "go to the kitchen"
    assert 0.0 <= commands[0]["confidence"] <= 1.0
    assert [w["word"] for w in commands[0]["hypothesis"]["words"]] == ["go", "to", "the", "kitchen"]
    sounds = [m.message for m in messages if m.topic == "/audio"]
    assert len(sounds) == 1
    assert sounds[0]["format"] == "pcm-s16" and sounds[0]["sample_rate"] == RATE
    assert sounds[0]["number_of_channels"] == 1
    assert len(base64.b64decode(sounds[0]["data"])) == 2 * len(audio)
    assert RECORDED_TOPICS["/audio"]["title"] == "foxglove.RawAudio"


def test_the_language_follows_the_scene(say: Say) -> None:
    ex = executive(threshold=0.0)
    assert ex.voice is not None
    before = ex.voice.recogniser.language
    ex.submit_audio(say("go to the kitchen"), RATE)
    assert ex.voice.recogniser.language is before  # same scene words: same model
    ex.set_vision([{"label": "toaster", "confidence": 0.9}])
    ex.submit_audio(say("find the toaster"), RATE)
    language = ex.voice.recogniser.language
    assert language is not before and language is not None and "toaster" in language.words


def test_without_the_recogniser_the_error_says_how_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    import sys

    from executive.voice.recognizer import RecogniserUnavailableError, import_pocketsphinx

    monkeypatch.setitem(sys.modules, "pocketsphinx", None)
    with pytest.raises(RecogniserUnavailableError, match=r"saytree\[voice\]"):
        import_pocketsphinx()


def test_a_probe_parser_changes_nothing_the_executive_has() -> None:
    ex = Executive(scene="home", speaker=QuietSpeaker())
    assert ex.run_until(ex.submit("pick up the red cup"), timeout=120.0)
    probe = ex.probe_parser()
    assert probe.parse("put it on the sofa").ok  # it knows the conversation: "it" is the red cup
    probe.parse("forget it")
    assert probe.scene is not ex.scene and probe.discourse is not ex.parser.discourse
    handle = ex.submit("put it on the sofa")  # the live conversation is as it was
    assert handle.status == "queued" and handle.steps[0].object == "red_cup"
