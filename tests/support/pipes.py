"""A child process's output read line by line, every read with a deadline: a process that goes
silent fails the test, saying what was awaited and what it printed, instead of hanging the run."""
from __future__ import annotations

import os
import select
import time
from typing import Callable


class LineReader:
    """The lines of a pipe (a Popen's stdout, text or binary), read straight from its fd with
    select, so no read blocks past its deadline. What was read and not yet taken as a line stays
    here (rest()): Popen.communicate reads the fd itself and never sees it."""

    def __init__(self, pipe, name: str) -> None:
        self.fd = pipe.fileno()
        self.name = name
        self.seen: list[str] = []        # every line taken so far
        self.eof = False
        self._buf = b""

    def text(self) -> str:
        return "".join(self.seen) + self.rest()

    def rest(self) -> str:
        return self._buf.decode(errors="replace")

    def readline(self, timeout: float, what: str) -> str:
        """The next line, with its newline ('' at end of file, as file.readline gives)."""
        end = time.monotonic() + timeout
        while b"\n" not in self._buf and not self.eof:
            self._fill(end, timeout, what)
        if b"\n" in self._buf:
            line, self._buf = self._buf.split(b"\n", 1)
            line += b"\n"
        else:
            line, self._buf = self._buf, b""
        text = line.decode(errors="replace")
        if text:
            self.seen.append(text)
        return text

    def wait_for(self, pred: Callable[[str], bool], timeout: float, what: str,
                 on_idle: Callable[[], None] | None = None, idle_s: float = 0.2) -> str | None:
        """Read lines until one satisfies pred: that line, or None at end of file (the process
        closed its output: the caller says what that means). No such line within timeout
        seconds is an AssertionError naming `what`. on_idle, if given, is called at least every
        idle_s while waiting (a heartbeat to send, another port to pump)."""
        end = time.monotonic() + timeout
        while True:
            while b"\n" not in self._buf and not self.eof:
                if on_idle is not None:
                    on_idle()
                self._fill(min(end, time.monotonic() + idle_s) if on_idle else end, timeout, what, deadline=end)
            line = self.readline(0, what)
            if not line:
                return None
            if pred(line):
                return line

    def _fill(self, until: float, timeout: float, what: str, deadline: float | None = None) -> None:
        deadline = until if deadline is None else deadline
        now = time.monotonic()
        if now >= deadline:
            raise AssertionError(f"{self.name}: no line within {timeout:g} s while waiting for {what}; "
                                 f"it printed:\n{self.text()[-3000:]}")
        if select.select([self.fd], [], [], max(0.0, until - now))[0]:
            chunk = os.read(self.fd, 65536)
            if chunk:
                self._buf += chunk
            else:
                self.eof = True
