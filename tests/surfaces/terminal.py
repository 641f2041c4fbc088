"""A program in a pseudo-terminal, read the way a terminal reads it.

prompt_toolkit redraws its prompt and toolbar with cursor movements and writes only the cells
that changed, so the raw byte stream holds fragments of the screen rather than its text. A test
that matches that stream can pass or hang depending on how two redraws happened to fall.
:class:`Screen` is the little of a VT100 that prompt_toolkit uses: it keeps the cells of the
screen (what a person sees now: the toolbar, the prompt line) and a log of every character
printed in order (the status lines, which prompt_toolkit prints whole above the prompt).
:class:`Terminal` answers the program's cursor position requests with the real position, as a
terminal does, and waits on text, never on time: its timeout is there only so a broken build
fails instead of hanging.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from pathlib import Path

import pexpect

TIMEOUT = 60.0  # [wall s] for any one wait: only a broken build waits this long
READ_SIZE = 1024  # [characters] read at a time, so a wait stops reading soon after its text shows
POLL = 0.1  # [wall s] longest wait for one read: the deadline is checked this often
_CSI = re.compile(r"\x1b\[([0-9;?]*)([ -/]*)([@-~])")
_OSC = re.compile(r"\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)")
_UNFINISHED = re.compile(r"\x1b(\[[0-9;?]*[ -/]*|\][^\x07\x1b]*)?\Z")  # cut off by the end of a chunk


class Screen:
    """The cells of a terminal screen, the cursor, and the log of what was printed.

    Args:
        rows: Screen height.
        cols: Screen width.

    Attributes:
        log: Every printable character and line feed written, in order, without the cursor
            movements: text printed whole (a status line) reads here as it was printed.
    """

    def __init__(self, rows: int, cols: int) -> None:
        self.rows = rows
        self.cols = cols
        self.log = ""
        self._cells = [[" "] * cols for _ in range(rows)]
        self._row = 0
        self._col = 0
        self._autowrap = True
        self._wrap_pending = False  # at the last column: the next character goes on the next row
        self._partial = ""  # an escape sequence cut off at the end of the last chunk
        self._printed: list[str] = []  # this chunk's part of the log

    def line(self, row: int) -> str:
        """The text of one row (negative counts from the bottom), trailing blanks removed."""
        return "".join(self._cells[row]).rstrip()

    @property
    def cursor_line(self) -> str:
        """The text of the row the cursor is on (at a prompt: the line being typed)."""
        return self.line(self._row)

    def __str__(self) -> str:
        return "\n".join(self.line(r) for r in range(self.rows)).strip("\n")

    def feed(self, data: str) -> list[str]:
        """Interpret output; return the replies a terminal sends back (cursor position reports)."""
        data = self._partial + data
        self._partial = ""
        replies: list[str] = []
        i = 0
        while i < len(data):
            char = data[i]
            if char == "\x1b":
                match = _CSI.match(data, i) or _OSC.match(data, i)
                if match is not None:
                    if match.re is _CSI:
                        replies += self._control(match.group(1), match.group(3))
                    i = match.end()
                elif _UNFINISHED.match(data, i):
                    self._partial = data[i:]  # the rest of the sequence comes with the next chunk
                    break
                else:
                    i += 2  # a two-character sequence (keypad mode and the like): no cell changes
                continue
            if char == "\r":
                self._col, self._wrap_pending = 0, False
            elif char == "\n":
                self._line_feed()
                self._printed.append("\n")
            elif char == "\b":
                self._col, self._wrap_pending = max(0, self._col - 1), False
            elif char >= " ":
                self._put(char)
            i += 1
        self.log += "".join(self._printed)
        self._printed.clear()
        return replies

    def _put(self, char: str) -> None:
        if self._wrap_pending:
            self._col = 0
            self._line_feed()
        self._cells[self._row][self._col] = char
        self._printed.append(char)
        if self._col < self.cols - 1:
            self._col += 1
        else:
            self._wrap_pending = self._autowrap

    def _line_feed(self) -> None:
        self._wrap_pending = False
        if self._row < self.rows - 1:
            self._row += 1
        else:
            del self._cells[0]
            self._cells.append([" "] * self.cols)

    def _control(self, params: str, final: str) -> list[str]:
        if params.startswith("?"):
            if params == "?7" and final in "hl":
                self._autowrap = final == "h"
            return []
        numbers = [int(p) if p else 0 for p in params.split(";")] if params else []
        n = max(1, numbers[0]) if numbers else 1
        self._wrap_pending = False
        if final == "A":
            self._row = max(0, self._row - n)
        elif final == "B":
            self._row = min(self.rows - 1, self._row + n)
        elif final == "C":
            self._col = min(self.cols - 1, self._col + n)
        elif final == "D":
            self._col = max(0, self._col - n)
        elif final in "Hf":
            row, col = [*numbers, 1, 1][:2]
            self._row = min(self.rows - 1, max(1, row) - 1)
            self._col = min(self.cols - 1, max(1, col) - 1)
        elif final == "J":
            self._erase_screen(numbers[0] if numbers else 0)
        elif final == "K":
            self._erase_line(numbers[0] if numbers else 0)
        elif final == "n" and numbers == [6]:
            return [f"\x1b[{self._row + 1};{self._col + 1}R"]
        return []  # colours and the rest change no cell

    def _erase_line(self, how: int) -> None:
        cells = self._cells[self._row]
        start, end = {0: (self._col, self.cols), 1: (0, self._col + 1)}.get(how, (0, self.cols))
        cells[start:end] = [" "] * (end - start)

    def _erase_screen(self, how: int) -> None:
        self._erase_line(how)
        below = (
            range(self._row + 1, self.rows)
            if how == 0
            else range(self._row)
            if how == 1
            else range(self.rows)
        )
        for row in below:
            self._cells[row] = [" "] * self.cols


class Terminal:
    """A program in a pseudo-terminal of ``rows`` × ``cols``, with the terminal's side of the talk.

    Args:
        argv: The program and its arguments.
        cwd: Where it runs.
        env: Its environment.
        rows: Screen height.
        cols: Screen width.
    """

    def __init__(
        self, argv: list[str], cwd: Path, env: dict[str, str], rows: int = 40, cols: int = 200
    ) -> None:
        self.child = pexpect.spawn(
            argv[0], argv[1:], cwd=str(cwd), env=env, dimensions=(rows, cols), encoding="utf-8"
        )
        self.child.delaybeforesend = None  # keys and cursor reports go out when a terminal's would
        self.screen = Screen(rows, cols)
        self._matched = 0  # how far into the screen's log the last expect matched
        self._ended = False

    # ------------------------------------------------------------------ waiting

    def expect(self, pattern: str) -> str:
        """Wait until ``pattern`` (a regular expression) is printed after the last match; return it."""
        regex = re.compile(pattern)
        found: list[str] = []

        def printed() -> bool:
            match = regex.search(self.screen.log, self._matched)
            if match is not None:
                self._matched = match.end()
                found.append(match.group(0))
            return match is not None

        self._wait(printed, f"{pattern!r} to be printed")
        return found[0]

    def expect_toolbar(self, pattern: str) -> None:
        """Wait until the bottom row, where prompt_toolkit draws the toolbar, shows ``pattern``."""
        self._wait(
            lambda: re.search(pattern, self.screen.line(-1)) is not None, f"the toolbar to show {pattern!r}"
        )

    def expect_prompt(self, pattern: str = r"(saytree|answer)>") -> None:
        """Wait until the row the cursor is on starts with ``pattern``: the prompt is up."""
        self._wait(lambda: re.match(pattern, self.screen.cursor_line) is not None, f"the prompt {pattern!r}")

    def recall(self, text: str) -> None:
        """Press Up until the line being typed ends with ``text`` (a history may load in the background).

        Up changes nothing until the history has loaded, so it is pressed again after each
        short while; once the line shows, no further press is made.
        """
        deadline = time.monotonic() + TIMEOUT
        while not self.screen.cursor_line.endswith(text):
            if time.monotonic() > deadline:
                raise AssertionError(f"Up did not bring back {text!r} in {TIMEOUT:g} s:\n{self._tail()}")
            self.keys("\x1b[A")
            self._wait(lambda: self.screen.cursor_line.endswith(text), f"{text!r} to come back", timeout=0.5)

    def wait_exit(self) -> int:
        """Wait for the program to end; return its exit status."""
        self._wait(lambda: self._ended, "the program to end")
        self.child.close()
        return int(self.child.exitstatus if self.child.exitstatus is not None else -1)

    def _wait(self, done: Callable[[], bool], what: str, timeout: float | None = None) -> None:
        """Read until ``done()``; past ``TIMEOUT`` fail, past a shorter ``timeout`` just return."""
        deadline = time.monotonic() + (timeout or TIMEOUT)
        while not done():
            if self._ended:
                raise AssertionError(f"the program ended before {what}; it printed:\n{self._tail()}")
            if time.monotonic() > deadline:
                if timeout is not None:
                    return
                raise AssertionError(
                    f"waited {TIMEOUT:g} s for {what}; printed since the last match:\n{self._tail()}"
                )
            self._read()

    def _read(self) -> None:
        """Read what the program wrote (one chunk at most) and send the replies it asks for."""
        try:
            data = self.child.read_nonblocking(READ_SIZE, timeout=POLL)
        except pexpect.TIMEOUT:
            return
        except pexpect.EOF:
            self._ended = True
            return
        for reply in self.screen.feed(data):
            self.child.send(reply)

    def _tail(self) -> str:
        return f"{self.screen.log[self._matched :][-3000:]}\n--- the screen now:\n{self.screen}"

    # ------------------------------------------------------------------ typing

    def line(self, text: str) -> None:
        """Type a line and Enter (typed ahead if the program is busy, as at any terminal)."""
        self.child.send(text + "\r")

    def keys(self, text: str) -> None:
        """Type keys without Enter."""
        self.child.send(text)

    def control(self, key: str) -> None:
        """Press Ctrl and ``key`` (``"c"``, ``"d"``)."""
        self.child.sendcontrol(key)

    def close(self) -> None:
        """End the program if it still runs."""
        if self.child.isalive():
            self.child.terminate(force=True)
