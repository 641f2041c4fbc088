"""saytree parse --audio, saytree listen without a microphone, saytree demo --voice."""

from __future__ import annotations

import io
import json
import sys
import types
from pathlib import Path

import pytest

from executive.cli import main
from executive.voice.audio import write_wav
from tests.voice.conftest import Say, needs_speech


@needs_speech
def test_parse_audio_prints_what_was_heard_and_its_steps(
    say: Say, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    wav = tmp_path / "cmd.wav"
    write_wav(wav, say("go to the kitchen"))
    code = main(["parse", "--json", "--audio", str(wav)])
    out = json.loads(capsys.readouterr().out)
    assert out["heard"]["text"] == "go to the kitchen"
    if out["status"] == "ok":
        assert code == 0 and out["steps"] == [{"action": "move", "target": "kitchen"}]
    else:  # heard, but not sure enough to act on
        assert code == 1 and out["status"] == "clarify" and out["reason"].startswith("Did you say")


@needs_speech
def test_parse_audio_hears_stop(say: Say, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    wav = tmp_path / "stop.wav"
    write_wav(wav, say("stop"))
    assert main(["parse", "--json", "--audio", str(wav)]) == 0
    assert json.loads(capsys.readouterr().out)["steps"] == [{"action": "stop"}]


def test_parse_audio_bad_file_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.wav"
    bad.write_text("not audio")
    assert main(["parse", "--audio", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a PCM WAV file" in err and str(bad) in err


@pytest.mark.parametrize(
    ("module", "message"),
    [
        (types.SimpleNamespace(query_devices=lambda: []), "no audio input device"),
        (None, "sounddevice"),
    ],
)
def test_listen_without_a_microphone_says_so(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], module: object, message: str
) -> None:
    pytest.importorskip("pocketsphinx", reason="needs pocketsphinx (pip install '.[voice]')")
    monkeypatch.setitem(sys.modules, "sounddevice", module)
    assert main(["listen", "--seconds", "1"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("saytree listen: ") and message in err and err.count("\n") == 1


@needs_speech
def test_demo_by_voice_has_the_typed_outcomes(tmp_path: Path) -> None:
    from executive.demo import run_demo

    out = io.StringIO()
    code = run_demo(out_dir=tmp_path, record=None, realtime=False, stream=out, voice=True)
    text = out.getvalue()
    assert code == 0, text
    assert "heard 'go to the kitchen'" in text
    table = text[text.index("command  ") :]
    for outcome in ("succeeded", "stopped", "rejected"):
        assert outcome in table


@needs_speech
def test_repl_listen_hears_a_file_and_takes_yes(say: Say, tmp_path: Path) -> None:
    from executive.repl import Repl, ReplOptions

    wav = tmp_path / "cmd.wav"
    write_wav(wav, say("go to the kitchen"))
    out = io.StringIO()
    repl = Repl(ReplOptions(realtime=False, history=tmp_path / "history"), out=out)
    code = repl.run(io.StringIO(f":listen {wav}\nyes\n:status\n"))
    text = out.getvalue()
    assert code == 0, text
    assert "heard 'go to the kitchen'" in text
    if "Did you say 'go to the kitchen'?" in text:  # unsure: asked, and the yes ran it
        assert "(answer yes or no)" in text
    assert "succeeded" in text and "done" in text


def test_repl_listen_bad_file_is_an_error_line(tmp_path: Path) -> None:
    from executive.repl import Repl, ReplOptions

    out = io.StringIO()
    repl = Repl(ReplOptions(realtime=False, history=tmp_path / "history"), out=out)
    repl.run(io.StringIO(f":listen {tmp_path / 'missing.wav'}\n"))
    assert "error: " in out.getvalue() and "no such file" in out.getvalue()
