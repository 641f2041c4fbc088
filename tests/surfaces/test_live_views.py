"""``--groot2`` / ``--foxglove`` on the executing subcommands: one object starts and stops the views."""

from __future__ import annotations

import argparse
import io

import pytest

from executive.cli import build_parser
from executive.cli.common import FOXGLOVE_ADDRESS, GROOT2_PORT, live_views
from executive.errors import UsageError
from executive.live import LiveViews
from executive.runtime import Executive


@pytest.mark.parametrize(
    "command", [["demo"], ["repl"], ["run", "mission.yaml"], ["serve", "--robot-id", "r1"]]
)
def test_the_executing_commands_take_the_live_flags(command: list[str]) -> None:
    args = build_parser().parse_args([*command, "--groot2", "--foxglove"])
    assert (args.groot2, args.foxglove) == (GROOT2_PORT, FOXGLOVE_ADDRESS)
    assert live_views(build_parser().parse_args(command)).wanted is False


def test_groot2_starts_on_the_executive_and_closes_with_it() -> None:
    ex = Executive()
    out = io.StringIO()
    views = LiveViews(groot2=0, out=out)  # 0: any free pair of ports
    try:
        views.attach(ex)
        assert "Groot2" in out.getvalue() and len(views.servers) == 1
        server = views.servers[0]
        assert server.running
        ex.submit("go to the kitchen")
        for _ in range(50):
            ex.tick()
        views.attach(Executive())  # a new scene in the REPL: the same servers, moved
        assert views.servers == [server]
    finally:
        views.close()
        ex.close()
    assert not server.running and views.servers == []


def test_a_bad_foxglove_address_is_a_usage_error() -> None:
    ex = Executive()
    try:
        with pytest.raises(UsageError, match="--foxglove 'host:port'"):
            LiveViews(foxglove="host:port").attach(ex)  # the same reading as FoxgloveLive's
    finally:
        ex.close()


def test_views_from_args_read_only_what_is_there() -> None:
    assert live_views(argparse.Namespace()).wanted is False
