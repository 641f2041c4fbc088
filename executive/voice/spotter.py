"""The always-on stop keyword: "stop" and "halt" heard in the audio stream as it arrives.

A keyword spotter is a second PocketSphinx decoder in keyphrase mode, fed every block of audio the
moment it arrives, whatever the command recogniser is doing: while an utterance is still being
spoken or decoded, a "stop" in it is heard within a block or two and brakes the robot in the next
tick. It does not wait for the end of the utterance, the language model or the parser.

Each stream starts from the acoustic model's cepstral mean (:meth:`StopSpotter.reset`), so what
came before it does not change what is heard in it. A keyword with the vowel of "caught" is also
listened for with the vowel of "cot" ("halt" as most Americans say it).

Detection thresholds are per keyword (PocketSphinx's ``/1e-N/``): lower accepts more, with more
false alarms. Words that sound alike ("top of the shelf") may fire it; a false stop brakes the
robot, which is the safe side.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import numpy as np

from executive.voice.audio import RATE, Samples
from executive.voice.pronounce import write_dictionary
from executive.voice.recognizer import import_pocketsphinx, plain_word

BLOCK: Final = 320  # [samples] 20 ms: how often the spotter looks for a keyword


@dataclass(frozen=True, kw_only=True)
class SpotterConfig:
    """What the spotter listens for.

    Attributes:
        keywords: Keyword -> detection threshold (PocketSphinx's keyphrase threshold).
        block: Samples fed per step [samples at 16 kHz].
        noise_floor: Level of a faint white noise added to the stream [dBFS], as the recogniser
            adds it (:class:`~executive.voice.recognizer.RecogniserConfig`): digital silence
            starves the front end's noise estimate. ``None``: none.
    """

    # Per keyword, on espeak-ng speech of held-out commands, every stream from the model's
    # cepstral prior (bench_voice.py --calibrate-spotter): "stop" at 1e-5 is heard after 97.5 % of
    # commands with 0.6 % false stops (1e-7: 100 % and 2.5 %; 1e-3: 97.5 % and 0, but a "stop" at
    # the very start of a stream is missed). "halt" is weaker at every threshold: at 1, 50 % with
    # 1.2 % false stops (1e-5: 50 % and 5.6 %). A missed keyword still brakes once the utterance
    # ends and the recogniser hears it.
    keywords: tuple[tuple[str, float], ...] = (("stop", 1e-5), ("halt", 1.0))
    block: int = BLOCK
    # Off: with -50 dBFS the earlier thresholds (1e-10, 1e-5) heard "halt" after 65 % rather than
    # 45 % of held-out commands and "stop" after 50 % rather than 58 %, with fewer false stops on
    # the benchmark, but fired later: 185 ms median and 383 ms worst from the word's end, against
    # 63 and 179 ms.
    noise_floor: float | None = None


@dataclass(frozen=True, kw_only=True)
class Spot:
    """One keyword heard.

    Attributes:
        word: The keyword.
        at: Position in the stream where it was detected [s from the stream's start].
    """

    word: str
    at: float


class StopSpotter:
    """Streams audio through a keyphrase decoder and reports each stop keyword heard.

    Args:
        config: Keywords and thresholds.

    Raises:
        RecogniserUnavailableError: The ``pocketsphinx`` package is not installed.
    """

    def __init__(self, config: SpotterConfig | None = None) -> None:
        self.config = config if config is not None else SpotterConfig()
        pocketsphinx = import_pocketsphinx()
        with tempfile.TemporaryDirectory() as tmp:
            words = Path(tmp) / "words.dict"
            write_dictionary([w for phrase, _ in self.config.keywords for w in phrase.split()], words)
            self._decoder = pocketsphinx.Decoder(lm=None, dict=str(words), loglevel="FATAL")
            phrases = []
            for phrase, threshold in self.config.keywords:
                phrases.append(f"{phrase} /{threshold:g}/")
                phones = self._decoder.lookup_word(phrase) if " " not in phrase else None
                if phones and "AO" in phones.split():  # "halt" as most Americans say it
                    self._decoder.add_word(f"{phrase}(2)", phones.replace("AO", "AA"), True)
                    phrases.append(f"{phrase}(2) /{threshold:g}/")
            keyfile = Path(tmp) / "keywords.txt"
            keyfile.write_text("".join(f"{p}\n" for p in phrases), encoding="utf-8")
            self._decoder.add_kws("stop", str(keyfile))
        self._decoder.activate_search("stop")
        self._decoder.start_utt()
        self._position = 0  # [samples] fed so far
        self._pending = np.zeros(0, dtype=np.int16)
        self._rng = np.random.default_rng(0)

    @property
    def position(self) -> float:
        """How much audio the spotter has heard [s]."""
        return self._position / RATE

    def feed(self, samples: Samples) -> list[Spot]:
        """Feed the next audio (16 kHz mono); return the keywords detected in it."""
        audio = np.asarray(samples, dtype=np.int16)
        if self.config.noise_floor is not None:
            level = 32768.0 * 10.0 ** (self.config.noise_floor / 20.0)
            noisy = audio + self._rng.normal(0.0, level, len(audio))
            audio = np.clip(np.round(noisy), -32768, 32767).astype(np.int16)
        data = np.concatenate([self._pending, audio])
        block = self.config.block
        spots: list[Spot] = []
        end = len(data) - len(data) % block
        for i in range(0, end, block):
            self._decoder.process_raw(data[i : i + block].tobytes())
            self._position += block
            hyp = self._decoder.hyp()
            if hyp is not None and hyp.hypstr.strip():
                spots.append(Spot(word=plain_word(hyp.hypstr.split()[0]), at=self._position / RATE))
                self._decoder.end_utt()  # forget it: the next "stop" is a new one
                self._decoder.start_utt()
        self._pending = data[end:]
        return spots

    def hear(self, utterance: Samples) -> list[Spot]:
        """Hear one whole utterance as a stream of its own: the keywords in it.

        Half a second of silence is fed after it, so that a keyword at its very end is heard.
        """
        self.reset()
        return self.feed(np.concatenate([utterance, np.zeros(RATE // 2, dtype=np.int16)]))

    def reset(self) -> None:
        """Forget the stream (a new one starts at position 0).

        Its cepstral mean goes back to the model's prior too. A mean carried over from earlier
        streams (the silence around them, another voice) made the same "stop" heard or missed by
        what came before it: "stop" was heard after 58 % of held-out commands, 97.5 % now.
        """
        self._decoder.end_utt()
        self._decoder.reinit_feat(self._decoder.config)
        self._decoder.start_utt()
        self._position = 0
        self._pending = np.zeros(0, dtype=np.int16)
        self._rng = np.random.default_rng(0)
