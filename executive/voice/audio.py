"""Audio in and out of the recogniser: WAV files, resampling, espeak-ng rendering, noise.

The recogniser takes 16 kHz mono 16-bit samples. :func:`read_wav` reads any PCM WAV file and
converts it (channels averaged, rate resampled) or raises :class:`AudioError` saying why it
cannot; :func:`to_recogniser` does the same for samples already in memory (a microphone's float
block, a caller's array). :func:`render` speaks text to samples with espeak-ng (or flite's
voices, built from recorded speech), and :func:`add_noise` mixes in white noise at a
signal-to-noise ratio, so that tests and benchmarks make their own speech.
:func:`suppress_noise` takes stationary noise out of an utterance before it is decoded, and
:func:`fundamental` estimates a speaker's pitch, by which the recogniser normalises the speaker's
vocal tract length.
"""

from __future__ import annotations

import functools
import shutil
import subprocess
import tempfile
import wave
from collections.abc import Callable
from pathlib import Path
from typing import Final

import numpy as np
import numpy.typing as npt

from executive.errors import SaytreeError

RATE: Final = 16000  # [Hz] what the acoustic model was trained on
Samples = npt.NDArray[np.int16]


class AudioError(SaytreeError):
    """Audio that cannot be read or converted for the recogniser.

    Args:
        source: The file or stream.
        problem: What is wrong, said so that a person can fix it.
    """

    def __init__(self, source: str, problem: str) -> None:
        super().__init__(f"{source}: {problem}")
        self.source = source
        self.problem = problem


def read_wav(path: str | Path) -> Samples:
    """Read a PCM WAV file as 16 kHz mono 16-bit samples, converting when needed.

    Raises:
        AudioError: The file is missing, not a PCM WAV file, empty, or of an unusable format.
    """
    source = str(path)
    try:
        with wave.open(source, "rb") as wav:
            channels, width, rate = wav.getnchannels(), wav.getsampwidth(), wav.getframerate()
            frames = wav.readframes(wav.getnframes())
    except FileNotFoundError:
        raise AudioError(source, "no such file") from None
    except OSError as exc:  # a folder, no permission
        raise AudioError(source, f"cannot be read ({exc.strerror or exc})") from None
    except (wave.Error, EOFError) as exc:
        raise AudioError(
            source, f"not a PCM WAV file ({exc}); convert it first, e.g. sox IN -r 16000 -c 1 -b 16 OUT.wav"
        ) from None
    if width not in (1, 2, 4):
        raise AudioError(source, f"{8 * width}-bit samples are not supported (use 8, 16 or 32-bit PCM)")
    if not frames:
        raise AudioError(source, "the file holds no audio")
    dtype = {1: np.uint8, 2: np.int16, 4: np.int32}[width]
    data = np.frombuffer(frames, dtype=dtype).astype(np.float64)
    full_scale = {1: 128.0, 2: 32768.0, 4: 2147483648.0}[width]
    if width == 1:
        data -= 128.0
    data = data.reshape(-1, channels).mean(axis=1) / full_scale  # floats within -1..1
    return to_recogniser(data, rate, source=source)


def to_recogniser(samples: npt.ArrayLike, rate: float, *, source: str = "<audio>") -> Samples:
    """Convert samples to what the recogniser takes: 16 kHz mono 16-bit.

    Args:
        samples: Mono samples, or frames x channels; integers are taken as 16-bit PCM, floats
            within -1..1 as full scale.
        rate: Their sample rate [Hz].
        source: Named in errors.

    Raises:
        AudioError: No samples, a rate out of 8..192 kHz, or values that are not finite.
    """
    data = np.asarray(samples)
    if data.size == 0:
        raise AudioError(source, "no audio samples")
    if not 8000 <= rate <= 192000:
        raise AudioError(source, f"a sample rate of {rate:g} Hz cannot be converted (8..192 kHz)")
    if data.ndim == 2:
        data = data.mean(axis=1) if data.shape[1] <= 8 else data.mean(axis=0)
    elif data.ndim != 1:
        raise AudioError(source, f"samples must be mono or frames x channels, got shape {data.shape}")
    floating = np.issubdtype(data.dtype, np.floating)
    data = data.astype(np.float64)
    if not np.all(np.isfinite(data)):
        raise AudioError(source, "samples that are not finite numbers")
    if floating:
        data = data * 32767.0
    if round(rate) != RATE:
        data = resample(data, float(rate), RATE)
    converted: Samples = np.clip(np.round(data), -32768, 32767).astype(np.int16)
    return converted


def resample(data: npt.NDArray[np.float64], rate: float, target: float) -> npt.NDArray[np.float64]:
    """Resample by the discrete Fourier transform (band-limited: what is above the new Nyquist goes)."""
    count = max(1, round(len(data) * target / rate))
    spectrum = np.fft.rfft(data)
    kept = np.zeros(count // 2 + 1, dtype=complex)
    n = min(len(kept), len(spectrum))
    kept[:n] = spectrum[:n]
    return np.fft.irfft(kept, count) * (count / len(data))


def write_wav(path: str | Path, samples: Samples, rate: int = RATE) -> None:
    """Write mono 16-bit samples to a WAV file."""
    with wave.open(str(path), "wb") as wav:
        wav.setnchannels(1)
        wav.setsampwidth(2)
        wav.setframerate(rate)
        wav.writeframes(np.asarray(samples, dtype=np.int16).tobytes())


def espeak_available() -> bool:
    """Whether espeak-ng is installed (tests and the spoken demo need it)."""
    return shutil.which("espeak-ng") is not None


FLITE: Final = "flite:"  # the prefix of a voice of flite rather than espeak-ng


def render(text: str, *, voice: str = "en-us", speed: int = 160, pitch: int = 50) -> Samples:
    """Speak text with espeak-ng (or flite) and return it as 16 kHz mono samples.

    Args:
        text: What to say.
        voice: An espeak-ng voice, optionally with a variant (``en-us``, ``en-gb``, ``en-us+f3``),
            or ``flite:`` and one of flite's voices (``flite:rms``, ``flite:slt``, ``flite:awb``):
            voices built from recordings of real speakers, where espeak-ng's are formant
            synthesis.
        speed: Words per minute (flite: its duration scaled from its own 160).
        pitch: 0..99 (espeak-ng only).

    Raises:
        AudioError: The synthesiser is missing or failed.
    """
    if speed <= 0:
        raise AudioError("render", f"speed must be above 0 words per minute, not {speed}")
    if voice.startswith(FLITE):
        return _render_flite(text, voice[len(FLITE) :], speed)
    binary = shutil.which("espeak-ng")
    if binary is None:
        raise AudioError("espeak-ng", "not installed (apt-get install espeak-ng)")
    return _synthesise(
        "espeak-ng",
        voice,
        lambda out: [binary, "-v", voice, "-s", str(speed), "-p", str(pitch), "-w", out, "--", text],
    )


def _render_flite(text: str, voice: str, speed: int) -> Samples:
    binary = shutil.which("flite")
    if binary is None:
        raise AudioError("flite", "not installed (apt-get install flite)")
    voices = _flite_voices(binary)
    if voice not in voices:  # flite itself would speak in its default voice instead
        raise AudioError("flite", f"no voice {voice!r}; it has {', '.join(voices) or 'none it would list'}")
    stretch = f"duration_stretch={160 / speed:.3f}"
    return _synthesise(
        "flite", voice, lambda out: [binary, "-voice", voice, "--setf", stretch, "-t", text, "-o", out]
    )


def _synthesise(name: str, voice: str, command: Callable[[str], list[str]]) -> Samples:
    """Run a synthesiser that writes a WAV file (``command(path)``) and read it back."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "say.wav"
        try:
            done = subprocess.run(command(str(out)), capture_output=True, text=True, check=False, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as error:
            raise AudioError(name, f"failed for voice {voice!r}: {error}") from None
        if done.returncode != 0 or not out.exists():
            raise AudioError(name, f"failed for voice {voice!r}: {(done.stderr or done.stdout).strip()}")
        return read_wav(out)


@functools.cache
def _flite_voices(binary: str) -> tuple[str, ...]:
    """The voices built into flite ("Voices available: kal awb rms slt")."""
    try:
        done = subprocess.run([binary, "-lv"], capture_output=True, text=True, check=False, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return ()
    return tuple(done.stdout.partition(":")[2].split())


def add_noise(samples: Samples, snr_db: float, *, seed: int = 0) -> Samples:
    """Mix white noise into speech at a signal-to-noise ratio [dB].

    The signal's power is measured over its voiced part (samples above 1 % of full scale), so
    silence around the words does not flatter the ratio.
    """
    data = samples.astype(np.float64)
    voiced = data[np.abs(data) > 327.0]
    power = float(np.mean(voiced**2)) if voiced.size else float(np.mean(data**2))
    noise = np.random.default_rng(seed).normal(0.0, np.sqrt(power / 10.0 ** (snr_db / 10.0)), data.shape)
    return np.clip(np.round(data + noise), -32768, 32767).astype(np.int16)


def silence(seconds: float) -> Samples:
    """Return silence of a length [s] at the recogniser's rate."""
    return np.zeros(round(seconds * RATE), dtype=np.int16)


def estimate_snr(samples: Samples, *, frame: int = 400) -> float:
    """Estimate an utterance's signal-to-noise ratio [dB]: loudest tenth of frames over quietest tenth."""
    data = samples.astype(np.float64)
    count = len(data) // frame
    if count < 10:
        return float("inf")
    energy = np.sort(np.mean(data[: count * frame].reshape(count, frame) ** 2, axis=1))
    tenth = max(1, count // 10)
    quiet = float(np.mean(energy[:tenth]))
    loud = float(np.mean(energy[-tenth:]))
    return float("inf") if quiet <= 1.0 else 10.0 * float(np.log10(max(loud - quiet, 1e-9) / quiet))


PRIOR_SNR_MIN: Final = 10.0 ** (-25.0 / 10.0)  # the a-priori SNR's floor, -25 dB


def suppress_noise(samples: Samples, *, smoothing: float = 0.98, floor: float = 0.05) -> Samples:
    """Take stationary noise out with the log-spectral amplitude estimator (Ephraim and Malah, 1985).

    The noise spectrum is the mean of the quietest tenth of 32 ms frames: the pauses around and
    between words, and the frames at the utterance's two ends, which reach into the silence
    padded around it and so lower the estimate (a milder suppression, which heard more at 10 dB
    than an estimate from whole frames only: 40.8 % of held-out commands against 37.5 %).
    Each frequency bin's gain is the minimum mean-square error estimate of the clean
    log-amplitude given its a-priori SNR, tracked from frame to frame by the decision-directed
    rule (``smoothing`` of the last frame's clean estimate, the rest from this frame's excess
    power), never below ``floor``; frames are overlap-added back (Hann window, 8 ms hop). Smoothing the a-priori SNR leaves far less of the warbling residual ("musical
    noise") than subtracting the noise power frame by frame: on held-out commands at 10 dB
    white noise, 41.7 % of 240 utterances were heard as typed against 36.3 % with power
    subtraction (``benchmarks/bench_voice.py --calibrate``; the README has the current figures).
    """
    size, hop = 512, 128
    window = np.hanning(size)
    data = np.concatenate([np.zeros(size), samples.astype(np.float64), np.zeros(size)])
    frames = np.lib.stride_tricks.sliding_window_view(data, size)[::hop] * window
    spectra = np.fft.rfft(frames, axis=1)
    power = np.abs(spectra) ** 2
    quiet = np.argsort(power.sum(axis=1))[: max(3, len(frames) // 10)]
    noise = np.maximum(power[quiet].mean(axis=0), 1e-9)
    posterior = np.minimum(power / noise, 1e3)  # a-posteriori SNR of every frame and bin
    gains = np.empty_like(power)
    clean = np.ones(power.shape[1])  # the last frame's clean power over the noise's
    for i, snr in enumerate(posterior):
        prior = np.maximum(smoothing * clean + (1.0 - smoothing) * np.maximum(snr - 1.0, 0.0), PRIOR_SNR_MIN)
        share = prior / (1.0 + prior)
        gain = np.maximum(share * np.exp(0.5 * exponential_integral(np.maximum(share * snr, 1e-8))), floor)
        gains[i] = gain
        clean = gain**2 * snr
    cleaned = np.fft.irfft(spectra * gains, size, axis=1) * window
    out = np.zeros(len(data))
    weight = np.zeros(len(data))
    for i, block in enumerate(cleaned):
        out[i * hop : i * hop + size] += block
        weight[i * hop : i * hop + size] += window**2
    out = out / np.maximum(weight, 1e-6)
    result: Samples = np.clip(np.round(out[size : size + len(samples)]), -32768, 32767).astype(np.int16)
    return result


def exponential_integral(x: np.ndarray) -> np.ndarray:
    """E1(x) for x > 0, to about 1e-4 relative (Abramowitz and Stegun 5.1.53 and 5.1.56)."""
    small = np.minimum(x, 1.0)
    series = -np.log(small) + np.polyval(
        [0.00107857, -0.00976004, 0.05519968, -0.24991055, 0.99999193, -0.57721566], small
    )
    large = np.maximum(x, 1.0)
    rational = (large**2 + 2.334733 * large + 0.250621) / (large**2 + 3.330657 * large + 1.681534)
    result: np.ndarray = np.where(x <= 1.0, series, rational * np.exp(-large) / large)
    return result


def fundamental(samples: Samples, *, frame: int = 640, voicing: float = 0.3) -> float | None:
    """Estimate the speaker's pitch: the median fundamental frequency of the loudest frames [Hz].

    Each of the loudest 30 % of 40 ms frames (half-overlapping) is read by autocorrelation; its
    pitch is the strongest lag between 60 and 400 Hz, kept where that peak holds at least
    ``voicing`` of the frame's energy (a voiced sound, not a hiss). None when no frame is voiced.
    """
    data = samples.astype(np.float64)
    if len(data) < frame:
        return None
    frames = np.lib.stride_tricks.sliding_window_view(data, frame)[:: frame // 2]
    energy = np.mean(frames**2, axis=1)
    loud = frames[energy >= np.quantile(energy, 0.7)]
    loud = loud - loud.mean(axis=1, keepdims=True)
    correlation = np.fft.irfft(np.abs(np.fft.rfft(loud, 2 * frame, axis=1)) ** 2, axis=1)[:, :frame]
    shortest, longest = RATE // 400, RATE // 60
    lags = shortest + np.argmax(correlation[:, shortest:longest], axis=1)
    peaks = correlation[np.arange(len(loud)), lags]
    voiced = lags[peaks > voicing * np.maximum(correlation[:, 0], 1e-9)]
    return float(np.median(RATE / voiced)) if voiced.size else None
