"""Pronunciations for words the recogniser's dictionary lacks (a scene's own names).

The CMU dictionary that ships with the recogniser knows most English words, not "tiago" or
"kitchenette" spelled oddly. :func:`pronounce` first splits an unknown word into dictionary words
("bookshelf" = "book" + "shelf"), and only then spells it out with a small set of English
letter-to-sound rules of ours (ARPAbet, the dictionary's phone set). Rules are data: the longest
spelling that matches at a position wins.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from functools import lru_cache
from pathlib import Path
from typing import Final

Lookup = Callable[[str], str | None]

# Spelling -> ARPAbet phones, tried longest first at each position. Enough English to give a
# name a pronunciation the acoustic model can match; not a full letter-to-sound system.
RULES: Final[dict[str, str]] = {
    "tion": "SH AH N", "sion": "ZH AH N", "ough": "AO", "augh": "AO", "eigh": "EY", "igh": "AY",
    "tch": "CH", "sch": "S K", "chr": "K R", "ph": "F", "sh": "SH", "ch": "CH", "th": "TH",
    "wh": "W", "ck": "K", "ng": "NG", "qu": "K W", "gh": "G", "kn": "N", "wr": "R", "ee": "IY",
    "ea": "IY", "oo": "UW", "ou": "AW", "ow": "OW", "oa": "OW", "oi": "OY", "oy": "OY",
    "ai": "EY", "ay": "EY", "au": "AO", "aw": "AO", "ie": "IY", "ei": "EY", "ey": "EY",
    "ue": "UW", "ew": "UW", "ia": "IY AA", "io": "IY OW", "ar": "AA R", "er": "ER", "ir": "ER", "ur": "ER", "or": "AO R",
    "a": "AE", "b": "B", "c": "K", "d": "D", "e": "EH", "f": "F", "g": "G", "h": "HH",
    "i": "IH", "j": "JH", "k": "K", "l": "L", "m": "M", "n": "N", "o": "OW", "p": "P",
    "q": "K", "r": "R", "s": "S", "t": "T", "u": "AH", "v": "V", "w": "W", "x": "K S",
    "y": "IY", "z": "Z", "'": "",
}  # fmt: skip
_LONGEST: Final = max(len(k) for k in RULES)


def pronounce(word: str, lookup: Lookup) -> str:
    """Return ARPAbet phones for a word: the dictionary's, its parts', or spelled by rule.

    Args:
        word: Lower case, letters and apostrophes.
        lookup: The dictionary: word -> space-separated phones, ``None`` when unknown.
    """
    known = lookup(word)
    if known:
        return known
    parts = _split(word, lookup)
    if parts is not None:
        return " ".join(p for part in parts if (p := lookup(part)))
    return spell(word)


def spell(word: str) -> str:
    """Spell a word out with :data:`RULES` (a final silent "e" is dropped, doubled letters once)."""
    letters = word.lower()
    if len(letters) > 3 and letters.endswith("e") and not letters.endswith(("ee", "ie", "ye")):
        letters = letters[:-1]
    phones: list[str] = []
    i = 0
    while i < len(letters):
        if i > 0 and letters[i] == letters[i - 1] and letters[i] not in "aeiou":
            i += 1
            continue
        for size in range(min(_LONGEST, len(letters) - i), 0, -1):
            chunk = letters[i : i + size]
            if chunk in RULES:
                if RULES[chunk]:
                    phones.append(RULES[chunk])
                i += size
                break
        else:
            i += 1  # a character without a rule is not said
    return " ".join(phones) or "AH"


def _split(word: str, lookup: Lookup) -> list[str] | None:
    """Split a word into the fewest dictionary words of three letters or more, if it can be."""
    best: dict[int, list[str]] = {0: []}
    for end in range(1, len(word) + 1):
        for start in range(max(0, end - 20), end - 2):
            if start in best and lookup(word[start:end]):
                candidate = [*best[start], word[start:end]]
                if end not in best or len(candidate) < len(best[end]):
                    best[end] = candidate
    return best.get(len(word))


@lru_cache(maxsize=1)
def dictionary() -> dict[str, tuple[str, ...]]:
    """The recogniser's shipped CMU dictionary: word -> its pronunciations (read once).

    The decoders are given small dictionaries of only the words they need, made from this one:
    loading the whole file into every decoder would cost more than the decoding.
    """
    from executive.voice.recognizer import import_pocketsphinx

    path = Path(import_pocketsphinx().get_model_path()) / "en-us" / "cmudict-en-us.dict"
    out: dict[str, list[str]] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        word, _, phones = line.partition(" ")
        out.setdefault(word.split("(", 1)[0], []).append(phones.strip())
    return {word: tuple(variants) for word, variants in out.items()}


def lookup(word: str) -> str | None:
    """The dictionary's first pronunciation of a word, ``None`` when it has none."""
    variants = dictionary().get(word)
    return variants[0] if variants else None


def write_dictionary(words: Iterable[str], path: Path) -> None:
    """Write a pronunciation dictionary of ``words`` (every variant; unknown words by rule)."""
    lines = []
    for word in sorted(set(words)):
        variants = dictionary().get(word) or (pronounce(word, lookup),)
        lines += [f"{word if i == 0 else f'{word}({i + 1})'} {phones}" for i, phones in enumerate(variants)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
