"""The ground-side XBee USB dongle, as a pty with a stable symlink.

The SIL holds the master end; a ground station opens the slave (or the symlink) exactly as it
would open /dev/ttyUSB0. Reads and writes never block: with nobody reading, the pty's buffer
fills and further bytes are dropped and counted, as a dongle with no host would drop them.
"""
from __future__ import annotations

import errno
import os
import termios
import tty
from pathlib import Path


class PtyPort:
    def __init__(self, link_path: str | Path | None = None) -> None:
        self.master, slave = os.openpty()
        self.slave_name = os.ttyname(slave)
        tty.setraw(slave)
        attrs = termios.tcgetattr(slave)
        attrs[3] &= ~termios.ECHO
        termios.tcsetattr(slave, termios.TCSANOW, attrs)
        os.close(slave)          # the ground station opens its own; EIO until it does
        os.set_blocking(self.master, False)
        self.link_path = Path(link_path) if link_path else None
        if self.link_path is not None:
            self.link_path.parent.mkdir(parents=True, exist_ok=True)
            if self.link_path.is_symlink() or self.link_path.exists():
                self.link_path.unlink()
            self.link_path.symlink_to(self.slave_name)
        self.dropped = 0

    @property
    def path(self) -> str:
        return str(self.link_path) if self.link_path else self.slave_name

    def read(self) -> bytes:
        try:
            return os.read(self.master, 4096)
        except BlockingIOError:
            return b""
        except OSError as e:
            if e.errno == errno.EIO:          # no one has the slave open
                return b""
            raise

    def write(self, data: bytes) -> None:
        if not data:
            return
        try:
            n = os.write(self.master, data)
            self.dropped += len(data) - n
        except BlockingIOError:
            self.dropped += len(data)
        except OSError as e:
            if e.errno != errno.EIO:
                raise
            self.dropped += len(data)

    def close(self) -> None:
        try:
            os.close(self.master)
        except OSError:
            pass
        if self.link_path is not None and self.link_path.is_symlink():
            self.link_path.unlink()
