"""Speaker adaptation: the acoustic model's means moved toward one voice in one room (MLLR).

The acoustic model that ships with the recogniser is speaker-independent: it was trained on many
speakers, and fits none of them as well as a model of that one speaker would. Maximum-likelihood
linear regression (Leggetter and Woodland, 1995) moves every Gaussian mean of the model by an
affine transform, ``mean' = A mean + b``, the one that makes a few dozen utterances of the
speaker, with their words known, most likely: one 13 x 14 transform for each of five classes of
phones (:data:`CLASSES`) and each of the model's three feature streams (cepstra, their deltas
and double deltas). Its 2,730 numbers are learnt from a minute of speech and apply to all
16,128 Gaussians, so every phone of a class gets better, heard or not.
A transform learnt in the room the robot works in adapts to the room's noise as well.

How the statistics are gathered (:class:`Enrollment`):

1. The recogniser force-aligns each utterance to its text (:meth:`Recogniser.align`): which base
   phone each 10 ms frame belongs to.
2. The frame's features are computed as the decoder's front end computes them (:func:`features`:
   the same mel filters, vocal tract warp, cepstra, mean normalisation and deltas), but for its
   spectral noise subtraction (``remove_noise``), which is left out: fed these cepstra with
   that subtraction off, the decoder hears what it hears from the samples.
3. The model is phonetically tied: each base phone has one codebook of 128 Gaussians per stream,
   which its senones weight. The frame's posterior over its phone's codebook (the senones'
   weights taken as equal) shares it among the Gaussians: their occupancy and their sum of
   features are what the transform is solved from (:meth:`Enrollment.estimate`).

:class:`Adaptation` is the transform; it is saved to and read from a JSON file
(``saytree enroll``, ``--adaptation FILE``), and :meth:`Recogniser.adapt` decodes with it.
"""

from __future__ import annotations

import collections
import functools
import json
import math
import random
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import numpy as np
import numpy.typing as npt

from executive.errors import SaytreeError
from executive.voice.audio import RATE, Samples

if TYPE_CHECKING:
    from executive.voice.recognizer import Recogniser
    from primitives.world import Scene

# The acoustic model's front end (its feat.params): 25 mel filters over 130..6800 Hz, 13 cepstra
# liftered by 22, 25.6 ms Hamming windows every 10 ms, pre-emphasis 0.97, 512-point FFT.
LOWER: Final = 130.0  # [Hz]
UPPER: Final = 6800.0  # [Hz]
FILTERS: Final = 25
CEPSTRA: Final = 13
LIFTER: Final = 22
WINDOW: Final = 410  # [samples] 25.625 ms
SHIFT: Final = 160  # [samples] 10 ms
FFT: Final = 512
PRE_EMPHASIS: Final = 0.97
STREAMS: Final = 3  # cepstra, deltas, double deltas
# The base phones of the model, in its order: codebook k belongs to PHONES[k].
PHONES: Final = (
    "+NSN+", "+SPN+", "AA", "AE", "AH", "AO", "AW", "AY", "B", "CH", "D", "DH", "EH", "ER", "EY", "F",
    "G", "HH", "IH", "IY", "JH", "K", "L", "M", "N", "NG", "OW", "OY", "P", "R", "S", "SH", "SIL", "T",
    "TH", "UH", "UW", "V", "W", "Y", "Z", "ZH",
)  # fmt: skip
VARIANCE_FLOOR: Final = 1e-4  # the decoder's own floor for the model's variances
GAUSSIAN_MAGIC: Final = 0x11223344  # the byte-order mark of the model's binary files
# The prior toward no change, as frames of speech that fit the model as it is: with a few
# seconds of speech the transform stays near the identity, with a minute it is the speech's own.
PRIOR_FRAMES: Final = 300
# Each iteration shares the frames among the Gaussians as the last transform moved them: the
# second spoken set, 30 prompts a voice, at 10 dB: 62.1 % heard as typed with one, 64.7 % with two.
ITERATIONS: Final = 2
# The regression classes: the phones of each broad class share one transform, and silence and the
# noises another, learnt from the silence around the words (where the room's noise is heard
# alone). On the second spoken set, 30 prompts a voice, five classes heard 88.6 % as typed clean
# and 72.2 % at 10 dB, where one for speech and one for silence heard 86.0 % and 64.7 %.
CLASSES: Final = ("vowel", "stop", "fricative", "nasal", "silence")
_MEMBERS: Final = {
    "vowel": "AA AE AH AO AW AY EH ER EY IH IY OW OY UH UW W Y R L",  # with the glides and liquids
    "stop": "B CH D G JH K P T",  # with the affricates
    "fricative": "DH F HH S SH TH V Z ZH",
    "nasal": "M N NG",
    "silence": "SIL +NSN+ +SPN+",
}
_CLASS_OF: Final = {phone: i for i, name in enumerate(CLASSES) for phone in _MEMBERS[name].split()}


class AdaptationError(SaytreeError):
    """An adaptation file that cannot be read, or speech it cannot be learnt from.

    Args:
        source: The file, or what was being learnt.
        problem: What is wrong, said so that a person can fix it.
    """

    def __init__(self, source: str, problem: str) -> None:
        super().__init__(f"{source}: {problem}")
        self.source = source
        self.problem = problem


@dataclass(frozen=True, kw_only=True)
class Adaptation:
    """Affine transforms of the acoustic model's means: one per regression class and feature stream.

    Attributes:
        transforms: ``CLASSES x STREAMS x 13 x 14``: row ``i`` of class ``c``, stream ``s`` maps
            ``[1, mean]`` to the adapted mean's ``i``-th value, for the codebooks of class ``c``
            (:data:`CLASSES`: vowels, stops, fricatives, nasals, and silence with the noises).
        utterances: How many utterances it was learnt from.
        frames: How many 10 ms frames (of speech and of the silence around it).
    """

    transforms: npt.NDArray[np.float64]
    utterances: int = 0
    frames: int = 0

    @classmethod
    def identity(cls) -> Adaptation:
        """The transform that changes nothing."""
        eye = np.zeros((len(CLASSES), STREAMS, CEPSTRA, CEPSTRA + 1))
        eye[:, :, np.arange(CEPSTRA), np.arange(CEPSTRA) + 1] = 1.0
        return cls(transforms=eye)

    def apply(self, means: npt.NDArray[np.float32]) -> npt.NDArray[np.float32]:
        """The model's means (codebooks x streams x Gaussians x 13), transformed."""
        extended = np.concatenate([np.ones((*means.shape[:3], 1), dtype=np.float64), means], axis=3)
        classes = np.array([regression_class(k) for k in range(len(means))])
        # codebook k, stream s: extended[k, s] @ transforms[class(k), s].T
        out = np.einsum("ksgj,ksij->ksgi", extended, self.transforms[classes])
        result: npt.NDArray[np.float32] = out.astype(np.float32)
        return result

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON form."""
        return {
            "format": "saytree-adaptation",
            "version": 1,
            "method": "mllr-mean",
            "classes": list(CLASSES),
            "utterances": self.utterances,
            "frames": self.frames,
            "transforms": np.round(self.transforms, 6).tolist(),
        }

    @classmethod
    def from_dict(cls, data: Any, *, source: str = "<adaptation>") -> Adaptation:
        """Read the JSON form.

        Raises:
            AdaptationError: A field is missing or of the wrong shape.
        """
        if not isinstance(data, dict) or data.get("format") != "saytree-adaptation":
            raise AdaptationError(
                source, "not a saytree adaptation file (its 'format' is not 'saytree-adaptation')"
            )
        if data.get("version") != 1:
            raise AdaptationError(
                source, f"version {data.get('version')!r} is not supported (this saytree reads 1)"
            )
        try:
            transforms = np.asarray(data["transforms"], dtype=np.float64)
        except KeyError:
            raise AdaptationError(source, "field 'transforms' is missing") from None
        except (TypeError, ValueError):
            raise AdaptationError(source, "field 'transforms' must be numbers") from None
        shape = (len(CLASSES), STREAMS, CEPSTRA, CEPSTRA + 1)
        if transforms.shape != shape:
            wanted = " x ".join(map(str, shape))
            raise AdaptationError(
                source, f"field 'transforms' must be {wanted}, got {' x '.join(map(str, transforms.shape))}"
            )
        if not np.all(np.isfinite(transforms)):
            raise AdaptationError(source, "field 'transforms' holds numbers that are not finite")
        counts: dict[str, int] = {}
        for name in ("utterances", "frames"):
            value = data.get(name, 0)
            if not isinstance(value, int) or isinstance(value, bool) or value < 0:
                raise AdaptationError(source, f"field {name!r} must be a whole number, got {value!r}")
            counts[name] = value
        return cls(transforms=transforms, **counts)

    def save(self, path: str | Path) -> None:
        """Write the JSON form to a file."""
        Path(path).write_text(json.dumps(self.to_dict()) + "\n", encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path) -> Adaptation:
        """Read a file written by :meth:`save`.

        Raises:
            AdaptationError: The file is missing, not JSON, or not an adaptation.
        """
        source = str(path)
        try:
            text = Path(path).read_text(encoding="utf-8")
        except FileNotFoundError:
            raise AdaptationError(source, "no such file") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise AdaptationError(source, f"cannot be read ({exc})") from None
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise AdaptationError(source, f"not JSON (line {exc.lineno}: {exc.msg})") from None
        return cls.from_dict(data, source=source)


def regression_class(codebook: int) -> int:
    """The regression class of a codebook: its phone's place in :data:`CLASSES`."""
    return _CLASS_OF[PHONES[codebook]]


class Enrollment:
    """Utterances with known words, from which an :class:`Adaptation` is solved.

    Args:
        recogniser: Aligns each utterance to its text (in its current scene's words, plus any
            word of the text its dictionary lacks).
        keep: Learn from the latest this many utterances only (None: all of them).
    """

    def __init__(self, recogniser: Recogniser, *, keep: int | None = None) -> None:
        self.recogniser = recogniser
        model = acoustic_model(recogniser.model_path)
        self._means, self._variances = model.means, model.variances
        # each utterance's frames, by codebook: their features
        self._kept: collections.deque[dict[int, list[npt.NDArray[np.float64]]]] = collections.deque(
            maxlen=keep
        )

    @property
    def utterances(self) -> int:
        """How many utterances it learns from."""
        return len(self._kept)

    @property
    def frames(self) -> int:
        """How many frames it learns from."""
        return sum(len(block) for kept in self._kept for blocks in kept.values() for block in blocks)

    def add(self, samples: Samples, text: str) -> int:
        """Align one utterance to its words and keep its frames; return how many (0: none).

        An utterance that does not align to its text (it says something else, or nothing) gives
        nothing.
        """
        audio, warp, phones = self.recogniser.align(samples, text)
        if not phones:
            return 0
        feats = features(audio, warp)
        kept: dict[int, list[npt.NDArray[np.float64]]] = {}
        used = 0
        for name, start, count in phones:
            if name not in PHONES:
                continue
            frames = feats[start : min(start + count, len(feats))]
            if len(frames):
                kept.setdefault(PHONES.index(name), []).append(frames)
                used += len(frames)
        if used:
            self._kept.append(kept)
        return used

    def statistics(
        self, means: npt.NDArray[np.float32]
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """Each Gaussian's occupancy and its features' occupancy-weighted sum, under ``means``.

        A frame's occupancy is shared among its phone's codebook by their posteriors.
        """
        occupancy = np.zeros(means.shape[:3])  # codebook x stream x Gaussian
        sums = np.zeros(means.shape)
        by_codebook: dict[int, list[npt.NDArray[np.float64]]] = {}
        for kept in self._kept:
            for codebook, blocks in kept.items():
                by_codebook.setdefault(codebook, []).extend(blocks)
        for codebook, blocks in by_codebook.items():
            frames = np.concatenate(blocks)
            for s in range(STREAMS):
                x = frames[:, s]  # frames x 13
                mean, variance = means[codebook, s], self._variances[codebook, s]
                distance = (x[:, None, :] - mean[None]) ** 2 / variance[None]  # frames x Gaussians x 13
                log_like = -0.5 * (distance.sum(axis=2) + np.log(variance).sum(axis=1)[None])
                posterior = np.exp(log_like - log_like.max(axis=1, keepdims=True))
                posterior /= posterior.sum(axis=1, keepdims=True)  # frames x Gaussians
                occupancy[codebook, s] = posterior.sum(axis=0)
                sums[codebook, s] = posterior.T @ x
        return occupancy, sums

    def estimate(self, *, prior_frames: float = PRIOR_FRAMES, iterations: int = ITERATIONS) -> Adaptation:
        """Solve the transforms that make the enrolled speech most likely.

        For each class, stream and row ``i``: ``G_i w_i = k_i``, with ``G_i`` the sum over the
        class's Gaussians of occupancy / variance_i times ``[1, mean][1, mean]^T`` and ``k_i`` of
        their feature sums / variance_i times ``[1, mean]``; a prior toward the identity row,
        weighted as ``prior_frames`` frames, keeps a transform of little speech near no change.
        Each iteration shares the frames among the Gaussians as the last one moved them (the
        means in ``G`` and ``k`` stay the model's own).

        Raises:
            AdaptationError: No speech was enrolled.
        """
        if not self._kept:
            raise AdaptationError("enrollment", "no utterance aligned to its words; nothing to learn from")
        adaptation = Adaptation.identity()
        for _ in range(iterations):
            occupancy, sums = self.statistics(adaptation.apply(self._means))
            transforms = adaptation.transforms.copy()
            for c in range(len(CLASSES)):
                books = [k for k in range(len(self._means)) if regression_class(k) == c]
                frames = occupancy[books, 0].sum()
                if frames < 1.0:
                    continue  # nothing of this class was heard: it stays as it is
                for s in range(STREAMS):
                    transforms[c, s] = _solve(
                        self._means[books, s], self._variances[books, s], occupancy[books, s], sums[books, s],
                        prior_frames / max(frames, 1.0),
                    )  # fmt: skip
            adaptation = Adaptation(transforms=transforms, utterances=self.utterances, frames=self.frames)
        return adaptation


class Learner:
    """Adapts to a speaker as it goes: from each utterance acted on, with the words heard in it.

    Args:
        recogniser: Aligns the utterances (:class:`Enrollment`).
        every: A new adaptation after every this many utterances learnt from.
        keep: Learn from the latest this many.
    """

    def __init__(self, recogniser: Recogniser, *, every: int, keep: int) -> None:
        self.enrollment = Enrollment(recogniser, keep=keep)
        self.every = every
        self.adaptations = 0  # how many it has made
        self._since = 0  # utterances learnt from since the last one

    def learn(self, samples: Samples, words: str) -> Adaptation | None:
        """Learn from one utterance; return a new adaptation when one is due (None otherwise).

        An utterance that does not align to its words is not counted.
        """
        if not self.enrollment.add(samples, words):
            return None
        self._since += 1
        if self._since < self.every:
            return None
        self._since = 0
        self.adaptations += 1
        return self.enrollment.estimate()


def _solve(
    means: npt.NDArray[np.float32],
    variances: npt.NDArray[np.float32],
    occupancy: npt.NDArray[np.float64],
    sums: npt.NDArray[np.float64],
    prior: float,
) -> npt.NDArray[np.float64]:
    """One stream's 13 x 14 transform from its Gaussians' statistics (codebooks x Gaussians x ...)."""
    mu = means.reshape(-1, CEPSTRA).astype(np.float64)
    var = variances.reshape(-1, CEPSTRA).astype(np.float64)
    occ = occupancy.reshape(-1)
    total = sums.reshape(-1, CEPSTRA)
    extended = np.concatenate([np.ones((len(mu), 1)), mu], axis=1)
    rows = np.zeros((CEPSTRA, CEPSTRA + 1))
    for i in range(CEPSTRA):
        gram = (extended * (occ / var[:, i])[:, None]).T @ extended
        target = (total[:, i] / var[:, i]) @ extended
        identity = np.zeros(CEPSTRA + 1)
        identity[i + 1] = 1.0
        weight = prior * np.trace(gram) / (CEPSTRA + 1)
        rows[i] = np.linalg.solve(gram + weight * np.eye(CEPSTRA + 1), target + weight * identity)
    return rows


def prompts(scene: Scene, count: int, *, seed: int = 0) -> list[str]:
    """Sentences for a speaker to read when enrolling: commands of the scene's own language.

    Distinct sentences of 5 to 12 words (more phones each than a short command) that the parser
    reads as commands it would run, drawn in an order fixed by the seed from the sentences the
    language model is estimated on (the generator also makes sentences no one would say, "once
    me comes back", which are only there for their word sequences).
    """
    from executive.language import CommandParser
    from executive.voice.grammar import language_for

    pool = sorted({s for s in language_for(scene).sentences if 5 <= len(s.split()) <= 12})
    random.Random(seed).shuffle(pool)
    parser = CommandParser(scene.copy())
    chosen: list[str] = []
    for sentence in pool:
        if len(chosen) == count:
            break
        if parser.parse(sentence).status == "ok":
            chosen.append(sentence)
    return chosen


# -- the front end, as the decoder computes it ----------------------------------------------


def _mel(hz: float) -> float:
    return 2595.0 * math.log10(1.0 + hz / 700.0)


def _hz(mel: float) -> float:
    return 700.0 * (math.pow(10.0, mel / 2595.0) - 1.0)


@functools.lru_cache(maxsize=16)
def filterbank(warp: float = 1.0) -> npt.NDArray[np.float64]:
    """The mel filters (FILTERS x FFT bins), their edges scaled by the vocal tract warp.

    Triangles of area-normalised height on the FFT's bins, as the decoder's front end lays them
    out (its ``inverse_linear`` warp: a voice heard at ``warp`` has its filters' frequencies
    multiplied by it).
    """
    step = RATE / FFT
    low, high = _mel(LOWER / warp), _mel(UPPER / warp)
    spacing = (high - low) / (FILTERS + 1)
    bins = np.arange(FFT // 2 + 1) * step
    bank = np.zeros((FILTERS, FFT // 2 + 1))
    for i in range(FILTERS):
        left, centre, right = (round(_hz(low + (i + k) * spacing) * warp / step) * step for k in range(3))
        height = 2.0 / (right - left)
        rising = (bins > left) & (bins <= centre)
        falling = (bins > centre) & (bins < right)
        bank[i, rising] = (bins[rising] - left) / (centre - left) * height
        bank[i, falling] = (right - bins[falling]) / (right - centre) * height
    return bank


def _dct() -> npt.NDArray[np.float64]:
    j = np.arange(FILTERS)
    basis = np.cos(np.pi * np.arange(CEPSTRA)[:, None] * (j + 0.5)[None] / FILTERS) * math.sqrt(2.0 / FILTERS)
    basis[0] = math.sqrt(1.0 / FILTERS)
    return basis


_DCT: Final = _dct()
_LIFT: Final = 1.0 + LIFTER / 2.0 * np.sin(np.arange(CEPSTRA) * np.pi / LIFTER)


def cepstra(samples: Samples, warp: float = 1.0) -> npt.NDArray[np.float64]:
    """The 13 liftered mel cepstra of every 10 ms frame (frames x 13)."""
    x = samples.astype(np.float64)
    if len(x) < WINDOW:
        return np.zeros((0, CEPSTRA))
    emphasised = np.concatenate([x[:1], x[1:] - PRE_EMPHASIS * x[:-1]])
    count = 1 + (len(emphasised) - WINDOW) // SHIFT
    index = np.arange(WINDOW)[None, :] + SHIFT * np.arange(count)[:, None]
    power = np.abs(np.fft.rfft(emphasised[index] * np.hamming(WINDOW), FFT, axis=1)) ** 2
    log_mel = np.log(np.maximum(power @ filterbank(warp).T, 1e-10))
    result: npt.NDArray[np.float64] = (log_mel @ _DCT.T) * _LIFT
    return result


def features(samples: Samples, warp: float = 1.0) -> npt.NDArray[np.float64]:
    """The decoder's features of every frame (frames x 3 streams x 13).

    Cepstra less their utterance mean (batch normalisation), deltas ``c[t+2] - c[t-2]`` and
    double deltas ``d[t+1] - d[t-1]``, the ends padded with copies of the first and last frames.
    """
    return dynamic(cepstra(samples, warp))


def dynamic(c: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Cepstra (frames x 13) as the three streams of :func:`features` (frames x 3 x 13)."""
    count = len(c)
    if count == 0:
        return np.zeros((0, STREAMS, CEPSTRA))
    c = c - c.mean(axis=0)
    padded = np.concatenate([np.repeat(c[:1], 3, axis=0), c, np.repeat(c[-1:], 3, axis=0)])
    delta = padded[5 : 5 + count] - padded[1 : 1 + count]
    double = (padded[6 : 6 + count] - padded[2 : 2 + count]) - (padded[4 : 4 + count] - padded[:count])
    return np.stack([c, delta, double], axis=1)


# -- the model's files ------------------------------------------------------------------------


@dataclass(frozen=True)
class AcousticModel:
    """The means and variances of an acoustic model directory (codebooks x streams x Gaussians x 13)."""

    path: Path
    header: bytes
    means: npt.NDArray[np.float32]
    variances: npt.NDArray[np.float32]

    def write_adapted(self, adaptation: Adaptation, directory: Path) -> Path:
        """Write a copy of the model with adapted means into ``directory``; return it.

        The other files are linked (or copied where links cannot be made), not changed.
        """
        directory.mkdir(parents=True, exist_ok=True)
        for item in self.path.iterdir():
            target = directory / item.name
            if item.name == "means" or target.exists():
                continue
            try:
                target.symlink_to(item.resolve())
            except OSError:
                target.write_bytes(item.read_bytes())
        write_gaussians(directory / "means", self.header, adaptation.apply(self.means))
        return directory


@functools.lru_cache(maxsize=2)
def acoustic_model(path: Path) -> AcousticModel:
    """Read a model directory's means and variances (once)."""
    header, means = read_gaussians(path / "means")
    _, variances = read_gaussians(path / "variances")
    return AcousticModel(
        path=path, header=header, means=means, variances=np.maximum(variances, VARIANCE_FLOOR)
    )


def read_gaussians(path: Path) -> tuple[bytes, npt.NDArray[np.float32]]:
    """Read a binary Gaussian parameter file (its text header, and codebooks x streams x Gaussians x length).

    Raises:
        AdaptationError: The file is not such a file, or its streams differ in length.
    """
    raw = path.read_bytes()
    end = raw.find(b"endhdr\n")
    if end < 0:
        raise AdaptationError(str(path), "not a model parameter file (no 'endhdr')")
    end += len(b"endhdr\n")
    (magic,) = struct.unpack_from("<I", raw, end)
    if magic != GAUSSIAN_MAGIC:
        raise AdaptationError(str(path), "big-endian model files are not supported")
    offset = end + 4
    codebooks, streams, gaussians = struct.unpack_from("<3i", raw, offset)
    offset += 12
    lengths = struct.unpack_from(f"<{streams}i", raw, offset)
    offset += 4 * streams
    (total,) = struct.unpack_from("<i", raw, offset)
    offset += 4
    if len(set(lengths)) != 1 or total != codebooks * gaussians * sum(lengths):
        raise AdaptationError(
            str(path), f"streams of lengths {lengths} are not supported (all must be equal)"
        )
    data = np.frombuffer(raw, dtype="<f4", count=total, offset=offset)
    return raw[:end], data.reshape(codebooks, streams, gaussians, lengths[0]).astype(np.float32)


def write_gaussians(path: Path, header: bytes, data: npt.NDArray[np.float32]) -> None:
    """Write a binary Gaussian parameter file, with the checksum the decoder verifies."""
    codebooks, streams, gaussians, length = data.shape
    values = np.ascontiguousarray(data, dtype="<f4").ravel()
    body = struct.pack("<3i", codebooks, streams, gaussians) + struct.pack(
        f"<{streams}i", *[length] * streams
    )
    body += struct.pack("<i", values.size)
    words = np.concatenate([np.frombuffer(body, dtype="<u4"), values.view("<u4")])
    path.write_bytes(
        header
        + struct.pack("<I", GAUSSIAN_MAGIC)
        + body
        + values.tobytes()
        + struct.pack("<I", _checksum(words))
    )


def _checksum(words: npt.NDArray[np.uint32]) -> int:
    """The model files' checksum: rotate left by 20 bits and add each 32-bit word."""
    total = 0
    for word in words.tolist():
        total = (((total << 20) | (total >> 12)) + word) & 0xFFFFFFFF
    return total
