"""REPL tab completion offers what fits the verb: places after "go to", objects after "pick up"."""

from __future__ import annotations

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document

from executive.language import lexicon
from executive.repl import ReplCompleter, fitting_kinds, scene_vocabulary
from primitives.world import Scene

KINDS = {"object", "person", "place", "room", "furniture", "area"}


def _offers(text: str, scene: str = "home") -> set[str]:
    vocabulary = scene_vocabulary(Scene.builtin(scene))
    completer = ReplCompleter(lambda: vocabulary)
    return {c.text for c in completer.get_completions(Document(text), CompleteEvent())}


def _kind_of(scene: str = "home") -> dict[str, str]:
    return dict(scene_vocabulary(Scene.builtin(scene)))


@pytest.mark.parametrize(
    ("text", "kinds"),
    [
        ("go to the ", {"room", "furniture", "area", "person"}),
        ("pick up the ", {"object"}),
        ("put the red cup on the ", {"furniture", "room"}),
        ("follow ", {"person"}),
        ("say hello to ", {"person"}),
        ("go to the kitchen and pick up the ", {"object"}),
        ("please bring the red cup to ", {"person", "room", "furniture", "area"}),
    ],
)
def test_names_offered_fit_the_verb(text: str, kinds: set[str]) -> None:
    kind_of = _kind_of()
    offered = _offers(text)
    assert offered, text
    assert {kind_of[name] for name in offered} <= kinds, text


def test_an_object_is_not_a_place_to_go_to() -> None:
    kind_of = _kind_of()
    objects = {n for n, k in kind_of.items() if k == "object"}
    assert not objects & _offers("go to the ")
    assert "red cup" in _offers("pick up the r") and "kitchen" not in _offers("pick up the k")


def test_what_is_said_is_free_text_and_an_unknown_verb_offers_every_name() -> None:
    assert _offers("say ") == set()
    assert fitting_kinds("frobnicate the ") is None
    assert len(_offers("frobnicate the ")) == len(_kind_of())


def test_every_frame_with_roles_exists_and_names_known_kinds() -> None:
    frames = {spec["frame"] for spec in lexicon.SENSES.values()}
    assert set(lexicon.ROLES) <= frames
    for roles in [*lexicon.ROLES.values(), *(s["roles"] for s in lexicon.SENSES.values() if "roles" in s)]:
        assert set(roles) <= {"theme", "goal"}
        for kinds in roles.values():
            assert set(kinds) <= KINDS
