"""The command line itself: subcommands listed, --version, a misspelt option named where it was given."""

from __future__ import annotations

import pytest

from executive import cli
from executive.cli.common import add_common
from executive.defaults import REPL_TIMEOUT
from executive.repl import DEFAULT_TIMEOUT, ReplOptions


def test_help_lists_every_subcommand(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as done:
        cli.main(["--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    for command in ("parse", "demo", "repl", "run", "dump", "replay", "recover", "serve", "send", "fleet"):
        assert f"    {command} " in out or f"    {command}\n" in out, command


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as done:
        cli.main(["--version"])
    assert done.value.code == 0
    assert capsys.readouterr().out.startswith("saytree ")


def test_a_misspelt_option_gets_the_subcommands_usage_and_a_suggestion(
    capsys: pytest.CaptureFixture[str],
) -> None:
    with pytest.raises(SystemExit) as done:
        cli.main(["demo", "--scnee", "office"])
    assert done.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: saytree demo ")
    assert "unrecognized arguments: --scnee office (--scnee: did you mean --scene?)" in err


def test_no_subcommand_prints_help_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main([]) == 2
    assert "COMMAND" in capsys.readouterr().err


def test_the_help_names_the_built_in_scenes_and_robots() -> None:
    import argparse

    parser = argparse.ArgumentParser()
    add_common(parser)
    text = parser.format_help()
    for name in ("home", "office", "flat", "humanoid", "talos", "tiago"):
        assert name in text


def test_the_repl_default_shown_is_the_one_used() -> None:
    assert ReplOptions(scene="home", robot="humanoid").timeout == DEFAULT_TIMEOUT == REPL_TIMEOUT


@pytest.mark.parametrize(
    ("argv", "said"),
    [
        (["parse", "--scene", "kitchenn", "go"], "no built-in scene and no scene file 'kitchenn' (built-in: home, office, flat)"),
        (["parse", "--scene", "hom", "go"], "did you mean 'home'?"),
        (["dump", "--scene", "offic", "go"], "did you mean 'office'?"),
    ],
)  # fmt: skip
def test_an_unknown_scene_names_the_built_in_ones(
    argv: list[str], said: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert said in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_a_missions_unknown_scene_names_the_mission_file(
    tmp_path: pytest.TempPathFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    from pathlib import Path

    mission = Path(str(tmp_path)) / "m.yaml"
    mission.write_text("scene: hom\nsteps:\n  - say: go to the kitchen\n", encoding="utf-8")
    assert cli.main(["run", str(mission)]) == 2
    err = capsys.readouterr().err
    assert f"{mission}: scene: no built-in scene and no scene file 'hom'" in err
    assert "did you mean 'home'?" in err
