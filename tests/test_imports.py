"""Importing the language front-end loads no robotics stack (issue 13's start-up budget)."""

from __future__ import annotations

import subprocess
import sys


def test_the_language_package_loads_neither_pinocchio_nor_ruckig_nor_py_trees() -> None:
    code = (
        "import sys, executive.language\n"
        "from executive.language import parse\n"
        "parse('go to the kitchen')\n"
        "print(','.join(m for m in ('pinocchio', 'ruckig', 'py_trees') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    assert out.stdout.strip() == "", out.stdout


def test_package_names_still_import_on_first_use() -> None:
    import primitives
    import robot_models
    import trees

    assert trees.Step.__name__ == "Step"
    assert primitives.Scene.__name__ == "Scene"
    assert callable(robot_models.load)


def test_building_the_command_line_imports_no_engine() -> None:
    code = (
        "import sys\n"
        "from executive.cli import build_parser\n"
        "build_parser().format_help()\n"
        "heavy = ('pinocchio', 'ruckig', 'py_trees', 'spacy', 'numpy', 'prompt_toolkit', 'zenoh')\n"
        "print(','.join(m for m in heavy if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    assert out.stdout.strip() == "", out.stdout
