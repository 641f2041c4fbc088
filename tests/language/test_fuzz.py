"""Any text at all gives a valid ParseResult, and nothing raises."""

from __future__ import annotations

import json

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from executive.language import STATUSES, CommandParser, ParseResult, parse
from executive.language import lexicon as lx
from primitives.actions import ACTIONS, Step
from primitives.world import Scene
from tests.language.scenes import fresh_scene

HOME = Scene.builtin("home")
OFFICE = Scene.builtin("office")

# Words the parser knows, so that random sentences reach deep into the grammar.
_VOCABULARY = sorted(
    {
        *(w for group in (lx.VERBS, lx.FILLERS, lx.DELIMITERS, lx.PREPOSITIONS, lx.DIRECTIONS) for w in group),
        *lx.DETERMINERS, *lx.PRONOUNS, *lx.HERE, *lx.THERE, *lx.SPEEDS, *lx.MANNERS, *lx.ORDINALS,
        *lx.FORBIDDEN_VERBS, *lx.VAGUE_AMOUNTS, *lx.COLORS, "'s", "n't", "2", "1.5", "ninety", "meters",
        "degrees", "?", "!", ",", ".", '"', "'", "where", "how many", "is there", "that", "which", "one",
        *(n for p in HOME.places.values() for n in p.names), *(n for o in HOME.objects.values() for n in o.names),
        *(n for p in OFFICE.people.values() for n in p.names), "alice", "bob", "me", "it", "them",
        "red_cup", "giraffe", "blorf", "😀", "ß", "İ",
    }
)  # fmt: skip
_sentences = st.lists(st.sampled_from(_VOCABULARY), min_size=0, max_size=14).map(" ".join)
_junk = st.text(alphabet=st.characters(codec="utf-8"), max_size=200)
_fields = {f for f in Step.__dataclass_fields__}


def _check(result: ParseResult, text: str) -> None:
    assert isinstance(result, ParseResult)
    assert result.text == text
    assert result.status in STATUSES
    data = result.to_dict()
    assert set(data) - {"replace", "rule", "ignored"} == {"text", "status", "reason", "steps", "candidates"}
    json.dumps(data, allow_nan=False)
    if result.status == "ok":
        assert result.steps and result.reason is None
    else:
        assert not result.steps and isinstance(result.reason, str) and result.reason
    if result.status == "clarify":
        assert result.candidates and all(len(ids) >= 2 or ids for ids in result.candidates.values())
    for step in result.steps:
        assert step.action in ACTIONS
        assert set(step.to_dict()) <= _fields


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_junk)
def test_any_unicode_text(text: str) -> None:
    _check(parse(text, HOME), text)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_sentences, st.sampled_from(["home", "office"]))
def test_random_sentences_of_known_words(text: str, scene: str) -> None:
    _check(parse(text, HOME if scene == "home" else OFFICE), text)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.one_of(_sentences, _junk), min_size=1, max_size=6))
def test_a_conversation_of_random_commands(texts: list[str]) -> None:
    parser = CommandParser(fresh_scene("home"))
    for text in texts:
        _check(parser.parse(text), text)


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(_junk.filter(bool), _sentences.filter(bool), st.just("go to the kitchen and ")))
def test_ten_kilobyte_strings(seed: str) -> None:
    text = (seed * (10_240 // len(seed) + 1))[:10_240]
    _check(parse(text, HOME), text)


def test_the_longest_command_still_parses() -> None:
    unit = "go to the kitchen and pick up the red cup and put it on the table, "
    text = unit * (1990 // len(unit))
    result = parse(text, HOME)
    _check(result, text)
    assert result.status == "ok"
    assert len(result.steps) > 50


def test_empty_and_blank_strings() -> None:
    for text in ["", " ", "\n", "\t\r\n", "\x00", "\u200b", ".", "?!", "   ,  "]:
        _check(parse(text, HOME), text)
        assert parse(text, HOME).status == "unsupported"


def test_a_bare_ordinal_before_one_is_read_and_parsing_ends() -> None:
    """A recogniser's hypothesis once made the parser loop, appending without end: "last one" with
    no article before it started a noun phrase that took no word. Run apart, with its memory capped,
    so that a regression fails the test rather than the machine."""
    import os
    import subprocess
    import sys

    texts = ["put move last one on the coffee table gently", "pick up last one", "bring me second one"]
    script = (
        "import resource, sys\n"
        "resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))\n"
        "from executive.language import parse\n"
        "from primitives.world import Scene\n"
        f"for text in {texts!r}:\n"
        "    print(parse(text, Scene.builtin('office')).status)\n"
    )
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}  # numpy's thread pool reserves memory per core
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120, check=False, env=env
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() and all(s in STATUSES for s in done.stdout.split())
