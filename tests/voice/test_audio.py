"""WAV reading and conversion, noise at an SNR, spoken numbers as digits, pronunciations."""

from __future__ import annotations

import wave
from pathlib import Path

import numpy as np
import pytest

from executive.voice.audio import (
    RATE,
    AudioError,
    add_noise,
    estimate_snr,
    fundamental,
    read_wav,
    silence,
    suppress_noise,
    to_recogniser,
    write_wav,
)
from executive.voice.pronounce import pronounce, spell
from executive.voice.recognizer import digits


def _tone(rate: int, seconds: float = 1.0, freq: float = 440.0) -> np.ndarray:
    t = np.arange(round(rate * seconds)) / rate
    return 0.5 * np.sin(2 * np.pi * freq * t)


def _write(path: Path, data: np.ndarray, rate: int, width: int = 2, channels: int = 1) -> Path:
    frames = np.repeat(data[:, None], channels, axis=1).reshape(-1)
    if width == 2:
        raw = np.round(frames * 32767).astype("<i2").tobytes()
    elif width == 1:
        raw = np.round(frames * 127 + 128).astype(np.uint8).tobytes()
    else:  # 24-bit
        ints = np.round(frames * 8_000_000).astype("<i4")
        raw = b"".join(int(v).to_bytes(4, "little", signed=True)[:3] for v in ints)
    with wave.open(str(path), "wb") as wav:
        wav.setnchannels(channels)
        wav.setsampwidth(width)
        wav.setframerate(rate)
        wav.writeframes(raw)
    return path


@pytest.mark.parametrize(
    ("rate", "channels", "width"), [(16000, 1, 2), (44100, 2, 2), (22050, 1, 2), (8000, 1, 1)]
)
def test_wav_files_become_16k_mono(tmp_path: Path, rate: int, channels: int, width: int) -> None:
    path = _write(tmp_path / "in.wav", _tone(rate), rate, width, channels)
    samples = read_wav(path)
    assert samples.dtype == np.int16
    assert len(samples) == pytest.approx(RATE, abs=2)  # one second
    assert np.max(np.abs(samples)) == pytest.approx(0.5 * 32767, rel=0.03)  # level kept


@pytest.mark.parametrize(
    ("content", "problem"),
    [(None, "no such file"), (b"not audio at all", "not a PCM WAV file"), ("24bit", "24-bit")],
)
def test_unreadable_audio_says_why(tmp_path: Path, content: object, problem: str) -> None:
    path = tmp_path / "in.wav"
    if content == "24bit":
        _write(path, _tone(16000), 16000, width=3)
    elif isinstance(content, bytes):
        path.write_bytes(content)
    with pytest.raises(AudioError, match=problem) as caught:
        read_wav(path)
    assert str(path) in str(caught.value)


def test_arrays_convert_and_bad_ones_are_refused() -> None:
    floats = _tone(48000)
    assert len(to_recogniser(floats, 48000)) == pytest.approx(RATE, abs=2)
    stereo = np.stack([floats, floats], axis=1)
    assert len(to_recogniser(stereo, 48000)) == pytest.approx(RATE, abs=2)
    with pytest.raises(AudioError, match="sample rate"):
        to_recogniser(floats, 1000)
    with pytest.raises(AudioError, match="no audio"):
        to_recogniser(np.zeros(0), 16000)
    with pytest.raises(AudioError, match="not finite"):
        to_recogniser(np.array([0.0, np.nan]), 16000)


def test_written_wav_reads_back(tmp_path: Path) -> None:
    samples = to_recogniser(_tone(16000), 16000)
    write_wav(tmp_path / "out.wav", samples)
    assert np.array_equal(read_wav(tmp_path / "out.wav"), samples)


@pytest.mark.parametrize("snr", [0.0, 10.0, 20.0])
def test_noise_is_mixed_at_the_asked_ratio(snr: float) -> None:
    clean = to_recogniser(_tone(16000, 2.0), 16000)
    noisy = add_noise(clean, snr, seed=3)
    noise = noisy.astype(float) - clean
    measured = 10 * np.log10(np.mean(clean.astype(float) ** 2) / np.mean(noise**2))
    assert measured == pytest.approx(snr, abs=0.3)


def test_noise_suppression_takes_noise_out_and_keeps_the_signal() -> None:
    speechlike = to_recogniser(np.concatenate([np.zeros(8000), _tone(16000, 1.0), np.zeros(8000)]), 16000)
    noisy = add_noise(speechlike, 10.0, seed=1)
    cleaned = suppress_noise(noisy)
    assert estimate_snr(cleaned) > estimate_snr(noisy) + 15
    noise = (noisy.astype(float) - speechlike)[:6000]
    pause, tone = cleaned[:6000].astype(float), cleaned[9000:15000].astype(float)
    assert np.mean(pause**2) < 10**-1.5 * np.mean(noise**2)  # 15 dB of the noise gone in the pause
    kept = np.mean(tone**2) / np.mean(speechlike[9000:15000].astype(float) ** 2)
    assert 10 * np.log10(kept) == pytest.approx(0.0, abs=1.0)  # the tone's power within 1 dB


def test_exponential_integral_matches_its_series() -> None:
    from executive.voice.audio import exponential_integral

    x = np.array([1e-6, 0.01, 0.5, 1.0, 2.0, 10.0, 50.0])
    # E1 by its convergent series, summed in full: -gamma - ln x - sum((-x)^k / (k k!))
    series = []
    for v in x:
        if v > 20:
            series.append(np.exp(-v) / v * (1 - 1 / v + 2 / v**2 - 6 / v**3 + 24 / v**4))  # asymptotic
            continue
        term, total = 1.0, 0.0
        for k in range(1, 200):
            term *= -v / k
            total += term / k
        series.append(-0.5772156649 - np.log(v) - total)
    assert exponential_integral(x) == pytest.approx(np.array(series), rel=2e-4)


@pytest.mark.parametrize(
    ("heard", "typed"),
    [
        ("turn left forty five degrees", "turn left 45 degrees"),
        ("turn around one hundred and eighty degrees", "turn around 180 degrees"),
        ("move forward one point five meters", "move forward 1.5 meters"),
        ("take two steps forward", "take 2 steps forward"),
        ("the second one", "the second one"),
        ("bring me one cup", "bring me one cup"),
        ("wait twenty seconds", "wait 20 seconds"),
        ("rotate right one hundred twenty degrees", "rotate right 120 degrees"),
        ("go forward one and a half meters", "go forward one and a half meters"),  # the parser reads 1.5
    ],
)
def test_spoken_numbers_before_a_unit_become_digits(heard: str, typed: str) -> None:
    assert digits(heard) == typed


def test_unknown_words_get_pronunciations() -> None:
    known = {"book": "B UH K", "shelf": "SH EH L F", "kitchen": "K IH CH AH N"}
    assert pronounce("kitchen", known.get) == "K IH CH AH N"
    assert pronounce("bookshelf", known.get) == "B UH K SH EH L F"  # split into words it knows
    assert spell("tiago") == "T IY AA G OW"  # spelled by rule, "ia" said as two vowels (tee-AH-go)
    assert pronounce("zork", known.get) == spell("zork")


def test_pitch_is_read_from_voiced_frames() -> None:
    t = np.arange(RATE) / RATE
    for pitch in (100.0, 140.0, 220.0, 300.0):
        vowel = sum(np.sin(2 * np.pi * k * pitch * t) / k for k in range(1, 8))  # a buzz with harmonics
        samples = (8000 * vowel / np.max(np.abs(vowel))).astype(np.int16)
        assert fundamental(samples) == pytest.approx(pitch, rel=0.03)
        assert fundamental(add_noise(samples, 10.0, seed=1)) == pytest.approx(pitch, rel=0.03)
    assert fundamental(silence(1.0)) is None  # nothing voiced
    assert fundamental(silence(0.01)) is None  # shorter than a frame
    hiss = np.random.default_rng(0).normal(0.0, 3000.0, RATE).astype(np.int16)
    assert fundamental(hiss) is None


def test_higher_voices_are_scaled_down_to_the_reference() -> None:
    from executive.voice.recognizer import WARP_LIMIT, vocal_tract_warp

    assert vocal_tract_warp(None, 120.0) == 1.0
    assert vocal_tract_warp(220.0, None) == 1.0
    assert vocal_tract_warp(100.0, 120.0) == 1.0  # a deep voice is taken as it is
    assert vocal_tract_warp(223.0, 132.0) == pytest.approx(1.17, abs=0.01)  # Peterson and Barney's averages
    assert vocal_tract_warp(200.0, 120.0) < vocal_tract_warp(260.0, 120.0)
    assert vocal_tract_warp(600.0, 120.0) == WARP_LIMIT
