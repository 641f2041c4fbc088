"""The command language: built from the frames and the scene, regenerated when the scene's words change."""

from __future__ import annotations

import re

from executive.language import lexicon as lx
from executive.safety import SafetyPolicy
from executive.voice.grammar import language_for, scene_signature
from primitives.world import Scene


def test_the_language_has_the_scene_and_the_parser_words() -> None:
    language = language_for(Scene.builtin("home"))
    words = language.words
    assert {"kitchen", "nightstand", "alice", "bob", "red", "cup", "mug", "wooden", "big"} <= words  # scene
    assert {"pick", "up", "grab", "put", "bring", "follow", "find", "turn", "stop", "halt"} <= words  # frames
    assert {"please", "could", "um", "forty", "five", "degrees", "meters", "yes", "no"} <= words
    assert "server" in words and "room" in words
    assert any(s == "go to the kitchen" for s in language.sentences)
    heads = {verb.split()[0] for verb in lx.VERBS}
    assert len(heads & words) > 0.8 * len(heads)


def test_another_scene_has_its_own_names() -> None:
    office = language_for(Scene.builtin("office"))
    assert {"break", "printer", "stapler", "carol", "frank"} <= office.words
    assert "bob" not in office.words and "carol" not in language_for(Scene.builtin("home")).words


def test_a_new_name_or_vision_label_makes_a_new_language() -> None:
    scene = Scene.builtin("home")
    before = language_for(scene)
    assert language_for(scene) is before  # unchanged scene: the same model
    signature = scene_signature(scene)
    scene.set_detections([{"label": "toaster", "confidence": 0.8}])
    assert scene_signature(scene) != signature
    after = language_for(scene)
    assert after is not before and "toaster" in after.words and "toaster" not in before.words


def test_the_model_is_an_arpa_trigram() -> None:
    arpa = language_for(Scene.builtin("home")).arpa()
    assert "\\data\\" in arpa and "\\3-grams:" in arpa and arpa.rstrip().endswith("\\end\\")


def test_a_possessive_place_takes_no_article_and_no_adjective() -> None:
    sentences = language_for(Scene.builtin("office")).sentences
    before = {m.group(1) for s in sentences for m in re.finditer(r"(\w+) (?:carol|dave)'s", s)}
    assert before and before <= set(lx.PREPOSITIONS) | set(lx.VERBS)  # "to carol's desk", never "the carol's"


def test_every_stop_is_said_with_the_robot_addressed_and_with_a_closer() -> None:
    sentences = set(language_for(Scene.builtin("home")).sentences)
    assert {
        "robot stop",
        "okay robot stop",
        "hey robot halt",
        "stop please",
        "halt please",
        "freeze now",
    } <= sentences
    assert not any(
        s.startswith(("stop now now", "stop right now right now", "stop now right now")) for s in sentences
    )


def test_every_opener_is_understood_before_a_command() -> None:
    from executive.language import CommandParser
    from executive.voice.grammar import INTERJECTIONS, REQUESTS, VOCATIVES

    for opener in (*INTERJECTIONS, *VOCATIVES, *REQUESTS):
        result = CommandParser(Scene.builtin("home")).parse(f"{opener} go to the kitchen")
        assert result.status == "ok", opener


def test_openers_combine_and_furniture_is_placed_in_its_room() -> None:
    sentences = language_for(Scene.builtin("home")).sentences
    assert any(
        s.startswith(("okay robot could you ", "hey robot can you ", "um robot please ")) for s in sentences
    )
    assert any(" table in the kitchen" in s or " sink in the kitchen" in s for s in sentences)


def test_a_word_spelled_two_ways_is_heard_one_way() -> None:
    from executive.voice.grammar import SPELLINGS

    words = language_for(Scene.builtin("home")).words
    assert "meters" in words and "metres" not in words and "okay" in words and "ok" not in words
    assert not any(us in words and other in words for us, other in SPELLINGS)


def test_the_scene_own_spelling_is_kept() -> None:
    scene = Scene.builtin("home")
    scene.set_detections([{"label": "grey box", "confidence": 0.9}])
    words = language_for(scene).words
    assert "grey" in words and "gray" not in words


def test_an_comes_before_a_vowel() -> None:
    sentences = language_for(Scene.builtin("home")).sentences
    assert not any(re.search(r"\ba [aeiou]", s) for s in sentences)
    assert any(" an apple" in s for s in sentences)


def test_the_ways_people_ask_are_in_the_language() -> None:
    """Phrasings of commands people say that the parser reads, each heard somewhere in the language."""
    sentences = language_for(Scene.builtin("home")).sentences
    phrasings = [
        r"^do you know where .+ is$",  # a question asked politely
        r"^where's ",  # as it is said
        r" off the ",  # where a thing is taken from
        r" over to ",  # "bring the book over to bob"
        r"\b(?:one|two) and a half (?:meters|meter|steps|feet)\b",
        r"^how many \w+ are (?:on|in) the ",
        r"^let \w+ know ",
        r"^(?:tell|ask) \w+ to come to ",
        r"^(?:i'd like|i need|get me) ",
        r"^(?:put|place|set) .+ back on ",
        r"^wait by the ",
        r"^go and ",
        r" right by \w+",  # "turn right by forty five degrees"
        r" all the way around$",
    ]
    for pattern in phrasings:
        assert any(re.search(pattern, s) for s in sentences), pattern


def test_every_new_control_sentence_is_a_command() -> None:
    from executive.language import CommandParser

    said = ("hold on a minute", "hold it", "stay put", "pause for a moment", "go ahead", "you can resume")
    for text in said:
        assert CommandParser(Scene.builtin("home")).parse(text).status == "ok", text


def test_what_the_policy_refuses_is_heard_so_that_it_is_refused() -> None:
    """The policy's refused verbs and manners are in the language, and a policy's own are too."""
    sentences = language_for(Scene.builtin("home")).sentences
    for verb in ("smash", "kick", "run", "knock over", "throw"):
        assert any(s.startswith(f"{verb} ") for s in sentences), verb
    assert any(s.endswith((" roughly", " violently", " aggressively")) for s in sentences)
    juggling = SafetyPolicy.from_dict(
        {"version": 1, "extends": "default",
         "rules": [{"id": "no-juggling", "kind": "forbid-verbs", "verbs": ["juggle"]}]}
    )  # fmt: skip
    assert "juggle" in language_for(Scene.builtin("home"), policy=juggling).words
    assert "juggle" not in language_for(Scene.builtin("home")).words
    lenient = SafetyPolicy.from_dict({"version": 1, "extends": "default", "disable": ["forbidden-action"]})
    assert "smash" not in language_for(Scene.builtin("home"), policy=lenient).words


def test_news_is_told_as_it_is_said() -> None:
    """ "tell alice the kettle is on": news of the house, with or without "that"."""
    sentences = language_for(Scene.builtin("office")).sentences
    assert any(
        re.search(r"^(?:tell|remind) [\w ]+? (?:his|her|their|your) \w+ (?:arrived|is|has|starts|was)\b", s)
        for s in sentences
    )
    assert any(re.search(r"^tell [\w ]+? that the meeting ", s) for s in sentences)
    assert any(
        re.search(r"^(?:when|once|until) (?:he|she) ", s) or re.search(r" (?:when|once|until) (?:he|she) ", s)
        for s in sentences
    )
    assert not any(re.search(r"\b(?:until|when|once|as soon as) (?:me|him|them) ", s) for s in sentences)
    assert any(s.startswith("show ") and " the way to " in s for s in sentences)
    assert not any("show the way " in s and " the way to" not in s for s in sentences)
