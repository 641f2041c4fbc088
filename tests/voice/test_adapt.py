"""Speaker adaptation: the front end as the decoder computes it, the model files, enrollment, its effect."""

from __future__ import annotations

import io
import json
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from executive.cli import main
from executive.voice.adapt import (
    CLASSES,
    PHONES,
    Adaptation,
    AdaptationError,
    Enrollment,
    _solve,
    acoustic_model,
    cepstra,
    dynamic,
    prompts,
    read_gaussians,
    regression_class,
)
from executive.voice.audio import add_noise, write_wav
from primitives.world import Scene
from tests.voice.conftest import Say, needs_recogniser, needs_speech

# Commands the adaptation is measured on, never enrolled on (prompts() draws other sentences).
HELD_OUT = (
    "go to the kitchen",
    "pick up the red cup",
    "bring the book to alice",
    "put the apple in the bowl",
    "turn left ninety degrees",
    "follow bob",
)


@pytest.fixture(scope="module")
def noisy_adaptation(say: Say, recognisers: Callable[[str], object]) -> Adaptation:
    """en-us at 10 dB, enrolled from 20 prompts of the home scene."""
    from executive.voice.recognizer import Recogniser

    recogniser = recognisers("home")
    assert isinstance(recogniser, Recogniser)
    enrollment = Enrollment(recogniser)
    for k, text in enumerate(prompts(Scene.builtin("home"), 20, seed=3)):
        enrollment.add(add_noise(say(text), 10.0, seed=100 + k), text)
    return enrollment.estimate()


@needs_recogniser
def test_the_identity_writes_the_model_as_it_ships(tmp_path: Path) -> None:
    from executive.voice.recognizer import import_pocketsphinx

    shipped = Path(import_pocketsphinx().get_model_path()) / "en-us" / "en-us"
    copy = acoustic_model(shipped).write_adapted(Adaptation.identity(), tmp_path / "model")
    assert (copy / "means").read_bytes() == (shipped / "means").read_bytes()
    assert {p.name for p in copy.iterdir()} == {p.name for p in shipped.iterdir()}


@needs_speech
def test_the_front_end_computes_what_the_decoder_computes(
    say: Say, recognisers: Callable[[str], object]
) -> None:
    """The decoder fed our cepstra hears what it hears from the samples (the statistics' features are its own)."""
    from executive.voice.recognizer import Recogniser

    recogniser = recognisers("home")
    assert isinstance(recogniser, Recogniser)
    decoder = recogniser._decoder
    config = decoder.config
    config["remove_noise"] = False  # the front end's own noise subtraction, which ours leaves out
    config["warp_params"] = "1.0"
    decoder.reinit_feat(config)
    try:
        for text in ("pick up the red cup and put it on the table", "go to the kitchen"):
            audio = say(text)
            audio = (audio + np.random.default_rng(0).normal(0, 100, len(audio))).astype(np.int16)
            decoder.start_utt()
            decoder.process_raw(audio.tobytes(), full_utt=True)
            decoder.end_utt()
            from_samples = decoder.hyp().hypstr
            decoder.start_utt()
            decoder.process_cep(cepstra(audio).astype(np.float32).tobytes(), full_utt=True)
            decoder.end_utt()
            assert decoder.hyp().hypstr == from_samples == text
    finally:
        config["remove_noise"] = True
        decoder.reinit_feat(config)


@needs_speech
def test_enrollment_makes_the_voice_heard_surely(
    say: Say, recognisers: Callable[[str], object], noisy_adaptation: Adaptation
) -> None:
    """Held-out commands at 10 dB: the adapted model's posteriors for the words said are higher."""
    from executive.voice.recognizer import Recogniser

    assert noisy_adaptation.utterances >= 15 and noisy_adaptation.frames > 2000  # a few do not align at 10 dB
    recogniser = Recogniser(Scene.builtin("home"))
    try:
        audio = [add_noise(say(text), 10.0, seed=k) for k, text in enumerate(HELD_OUT)]

        def heard() -> tuple[int, float]:
            hyps = [recogniser.recognise(a) for a in audio]
            right = [h for h, text in zip(hyps, HELD_OUT, strict=True) if h.text == text]
            return len(right), float(
                np.mean([h.confidence if h.text == t else 0.0 for h, t in zip(hyps, HELD_OUT, strict=True)])
            )

        before = heard()
        recogniser.adapt(noisy_adaptation)
        after = heard()
        recogniser.adapt(None)
        assert heard() == before  # back to the model as it ships
    finally:
        recogniser.close()
    assert after[0] >= before[0]
    assert after[1] > before[1] + 0.05, (before, after)


def test_an_adaptation_file_round_trips(tmp_path: Path) -> None:
    adaptation = Adaptation.identity()
    moved = Adaptation(transforms=adaptation.transforms * 1.01, utterances=3, frames=400)
    moved.save(tmp_path / "me.json")
    loaded = Adaptation.load(tmp_path / "me.json")
    assert (loaded.utterances, loaded.frames) == (3, 400)
    assert np.allclose(loaded.transforms, moved.transforms, atol=1e-6)


@pytest.mark.parametrize(
    ("content", "problem"),
    [
        (None, "no such file"),
        ("{", "not JSON"),
        ('{"format": "other"}', "not a saytree adaptation file"),
        ('{"format": "saytree-adaptation", "version": 2}', "version 2"),
        ('{"format": "saytree-adaptation", "version": 1}', "'transforms' is missing"),
        ('{"format": "saytree-adaptation", "version": 1, "transforms": [[1, 2]]}', "must be 5 x 3 x 13 x 14"),
        (
            json.dumps({**Adaptation.identity().to_dict(), "utterances": None}),
            "'utterances' must be a whole number",
        ),
    ],
)
def test_a_bad_adaptation_file_is_named_with_its_problem(
    tmp_path: Path, content: str | None, problem: str
) -> None:
    path = tmp_path / "me.json"
    if content is not None:
        path.write_text(content)
    with pytest.raises(AdaptationError) as caught:
        Adaptation.load(path)
    assert problem in str(caught.value) and str(path) in str(caught.value)


def test_the_transform_moves_every_mean_by_its_class() -> None:
    means = np.random.default_rng(1).normal(size=(len(PHONES), 3, 4, 13)).astype(np.float32)
    transforms = Adaptation.identity().transforms.copy()
    bias = np.arange(len(CLASSES)) + 1.0
    transforms[..., 0] = bias[:, None, None]  # each class's own bias, on every stream and value
    moved = Adaptation(transforms=transforms).apply(means)
    for k, phone in enumerate(PHONES):
        assert np.allclose(moved[k], means[k] + bias[regression_class(k)], atol=1e-5), phone
    assert regression_class(PHONES.index("SIL")) != regression_class(PHONES.index("AA"))
    assert np.allclose(Adaptation.identity().apply(means), means)


def test_the_solve_recovers_a_known_transform() -> None:
    """Statistics of speech moved by A mean + b give back A and b."""
    rng = np.random.default_rng(2)
    means = rng.normal(size=(4, 50, 13)).astype(np.float32)
    variances = rng.uniform(0.5, 2.0, size=(4, 50, 13)).astype(np.float32)
    occupancy = rng.uniform(1.0, 20.0, size=(4, 50))
    a = np.eye(13) + 0.1 * rng.normal(size=(13, 13))
    b = rng.normal(size=13)
    sums = occupancy[..., None] * (means.astype(np.float64) @ a.T + b)
    rows = _solve(means, variances, occupancy, sums, 0.0)
    assert np.allclose(rows[:, 0], b, atol=1e-6) and np.allclose(rows[:, 1:], a, atol=1e-6)
    pulled = _solve(means, variances, occupancy, sums, 1e6)  # a prior of far more speech: no change
    assert np.allclose(pulled, Adaptation.identity().transforms[0, 0], atol=1e-3)


def test_deltas_are_the_decoders() -> None:
    """Deltas c[t+2] - c[t-2], double deltas d[t+1] - d[t-1], cepstra less their mean."""
    ramp = np.outer(np.arange(20.0), np.linspace(0.5, 1.5, 13))
    streams = dynamic(ramp)
    assert np.allclose(streams[:, 0].mean(axis=0), 0.0)
    assert np.allclose(streams[4:-4, 1], 4 * np.linspace(0.5, 1.5, 13))
    assert np.allclose(streams[4:-4, 2], 0.0)
    assert np.allclose(streams[0, 1], ramp[2] - ramp[0])  # the first frame copied before it


@needs_recogniser
def test_nothing_aligned_is_nothing_to_learn(recognisers: Callable[[str], object]) -> None:
    from executive.voice.recognizer import Recogniser

    recogniser = recognisers("home")
    assert isinstance(recogniser, Recogniser)
    enrollment = Enrollment(recogniser)
    assert enrollment.add(np.zeros(1600, dtype=np.int16), "go to the kitchen") == 0
    with pytest.raises(AdaptationError, match="nothing to learn from"):
        enrollment.estimate()


@needs_recogniser
def test_the_model_files_are_read_as_the_decoder_reads_them() -> None:
    from executive.voice.recognizer import import_pocketsphinx

    shipped = Path(import_pocketsphinx().get_model_path()) / "en-us" / "en-us"
    header, means = read_gaussians(shipped / "means")
    assert header.endswith(b"endhdr\n") and means.shape == (42, 3, 128, 13)
    assert np.all(np.isfinite(means))


@needs_speech
def test_saytree_enroll_then_parse_with_it(
    say: Say, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "me.json"
    assert main(["enroll", str(out), "--say", "en-us", "--count", "4"]) == 0
    printed = capsys.readouterr().out
    assert "learnt from 4 utterances" in printed and f"--adaptation {out}" in printed
    assert json.loads(out.read_text())["utterances"] == 4
    wav = tmp_path / "cmd.wav"
    write_wav(wav, say("go to the kitchen"))
    assert main(["parse", "--json", "--audio", str(wav), "--adaptation", str(out)]) in (0, 1)
    assert json.loads(capsys.readouterr().out)["heard"]["text"] == "go to the kitchen"


@needs_speech
def test_saytree_enroll_from_recordings(say: Say, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    texts = ["go to the kitchen and wait there", "pick up the red cup from the table"]
    for k, text in enumerate(texts):
        write_wav(tmp_path / f"{k}.wav", say(text, voice="en-us+f2"))
    listing = tmp_path / "takes.tsv"
    listing.write_text("# my takes\n" + "".join(f"{k}.wav\t{text}\n" for k, text in enumerate(texts)))
    assert main(["enroll", str(tmp_path / "me.json"), "--recordings", str(listing)]) == 0
    assert "learnt from 2 utterances" in capsys.readouterr().out


@needs_recogniser
@pytest.mark.parametrize(
    ("listing", "problem"),
    [
        ("0.wav go to the kitchen\n", "line 1: expected 'WAV<TAB>words said'"),
        ("\tgo to the kitchen\n", "line 1: expected 'WAV<TAB>words said'"),
        ("missing.wav\tgo\n", "no such file"),
        (".\tgo to the kitchen\n", "cannot be read"),
        (b"RIFF\xff\xfe\x00", "not a text file"),
    ],
)
def test_saytree_enroll_bad_recordings_are_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], listing: str | bytes, problem: str
) -> None:
    listing_path = tmp_path / "takes.tsv"
    if isinstance(listing, bytes):
        listing_path.write_bytes(listing)
    else:
        listing_path.write_text(listing)
    out = tmp_path / "me.json"
    assert main(["enroll", str(out), "--recordings", str(tmp_path / "takes.tsv")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and problem in err
    assert not out.exists()


def test_a_bad_adaptation_option_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "me.json"
    bad.write_text("[]")
    assert main(["repl", "--adaptation", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a saytree adaptation file" in err


@needs_speech
def test_the_executive_decodes_with_its_voice_config(say: Say, tmp_path: Path) -> None:
    from executive.runtime import Executive
    from executive.voice.audio import RATE
    from executive.voice.recognizer import RecogniserConfig

    path = tmp_path / "me.json"
    Adaptation.identity().save(path)
    ex = Executive()
    ex.voice_config = RecogniserConfig(adaptation=path)
    handle = ex.submit_audio(say("go to the kitchen"), RATE)
    assert ex.voice is not None and ex.voice.recogniser.adaptation is not None
    assert handle.text == "go to the kitchen"
    ex.close()


def test_an_adapted_model_is_acted_on_by_its_own_thresholds() -> None:
    """Its posteriors are sharper: a confidence sure of the model as it ships is not of an adapted one."""
    from executive.voice.recognizer import RecogniserConfig, acts_on

    config = RecogniserConfig()
    adapted = config.adapted()
    assert (adapted.threshold, adapted.agreement_floor) == (
        config.adapted_threshold,
        config.adapted_agreement_floor,
    )
    between = (config.threshold + config.adapted_threshold) / 2
    assert acts_on(between, 0.0, config) and not acts_on(between, 0.0, adapted)
    floor = (config.agreement_floor + config.adapted_agreement_floor) / 2
    assert acts_on(floor, 0.95, config) and not acts_on(floor, 0.95, adapted)
    assert acts_on(config.adapted_threshold, 0.0, adapted) and acts_on(
        config.adapted_agreement_floor, 0.95, adapted
    )


@needs_speech
def test_the_recogniser_decides_by_the_adapted_thresholds_once_adapted(say: Say) -> None:
    from executive.voice.recognizer import Recogniser, RecogniserConfig

    config = RecogniserConfig(adapted_threshold=1.01, agreement=None)  # nothing adapted is sure
    recogniser = Recogniser(Scene.builtin("home"), config=config)
    try:
        assert recogniser.recognise(say("turn left forty five degrees")).sure
        recogniser.adapt(Adaptation.identity())  # the same model, decided by the adapted thresholds
        assert not recogniser.recognise(say("turn left forty five degrees")).sure
        recogniser.adapt(None)
        assert recogniser.recognise(say("turn left forty five degrees")).sure
    finally:
        recogniser.close()


@needs_speech
def test_the_voice_layer_learns_its_speaker_from_what_it_acted_on(say: Say) -> None:
    """Sure utterances and confirmed ones are learnt from; every learn_every of them, the model adapts."""
    from executive.runtime import Executive
    from executive.voice.audio import RATE
    from executive.voice.recognizer import RecogniserConfig

    ex = Executive()
    ex.voice_config = RecogniserConfig(learn_every=2)
    try:
        asked = ex.submit_audio(say("pick up the red cup"), RATE)
        assert asked.status == "clarify" and ex.voice is not None and ex.voice.learner is not None
        ex.submit("yes")  # confirmed: learnt from with the next utterance
        assert ex.voice.recogniser.adaptation is None
        sure = ex.submit_audio(say("turn left forty five degrees"), RATE)
        assert sure.status != "clarify"
        assert ex.voice.learner.enrollment.utterances == 2 and ex.voice.learner.adaptations == 1
        assert ex.voice.recogniser.adaptation is not None  # decoding with the adapted model now
        asked = ex.submit_audio(say("go to the kitchen"), RATE)
        assert ex.voice.recogniser.adaptation is not None and ex.voice.learner.adaptations == 1
    finally:
        ex.close()


@needs_speech
def test_an_enrolled_speaker_is_not_relearnt(say: Say, tmp_path: Path) -> None:
    from executive.runtime import Executive
    from executive.voice.audio import RATE
    from executive.voice.recognizer import RecogniserConfig

    path = tmp_path / "me.json"
    Adaptation.identity().save(path)
    ex = Executive()
    ex.voice_config = RecogniserConfig(adaptation=path, learn_every=1)
    try:
        ex.submit_audio(say("pick up the red cup"), RATE)
        assert ex.voice is not None and ex.voice.learner is None
    finally:
        ex.close()


@needs_recogniser
def test_only_the_adapted_model_in_use_stays_on_disk() -> None:
    """A robot that adapts every ten utterances for days does not fill its disk."""
    from executive.voice.recognizer import Recogniser

    recogniser = Recogniser(Scene.builtin("home"))
    models = lambda: sorted(Path(recogniser._tmp.name).glob("model-*"))  # noqa: E731
    try:
        recogniser.adapt(Adaptation.identity())
        recogniser.adapt(Adaptation.identity())
        assert len(models()) == 1
        recogniser.adapt(None)
        assert models() == []
    finally:
        recogniser.close()
    assert not Path(recogniser._tmp.name).exists()


@needs_speech
def test_what_was_learnt_is_saved_for_next_time(say: Say, tmp_path: Path) -> None:
    """--save-adaptation: the REPL keeps what ten sure commands taught it, and says so."""
    from executive.repl import Repl, ReplOptions

    turn, back = tmp_path / "turn.wav", tmp_path / "back.wav"
    write_wav(turn, say("turn left forty five degrees"))
    write_wav(back, say("move back three meters"))
    saved = tmp_path / "learnt.json"
    out = io.StringIO()
    repl = Repl(
        ReplOptions(realtime=False, history=tmp_path / "history", save_adaptation=str(saved)), out=out
    )
    lines = "".join(f":listen {turn}\n:listen {back}\n" for _ in range(5))
    assert repl.run(io.StringIO(lines)) == 0
    text = out.getvalue()
    assert "(adapted to your voice, from the last 10 utterances acted on)" in text, text
    assert f"learnt the speaker's voice from 10 utterances: saved {saved}" in text
    assert Adaptation.load(saved).utterances == 10


@needs_recogniser
def test_nothing_learnt_is_not_saved(tmp_path: Path) -> None:
    from executive.repl import Repl, ReplOptions

    saved = tmp_path / "learnt.json"
    out = io.StringIO()
    repl = Repl(
        ReplOptions(realtime=False, history=tmp_path / "history", save_adaptation=str(saved)), out=out
    )
    assert repl.run(io.StringIO("go to the kitchen\n")) == 0
    assert f"nothing learnt of the speaker's voice yet: {saved} not written" in out.getvalue()
    assert not saved.exists()
