"""The ground-side XBee USB dongle, as a pty with a stable symlink.

The SIL holds the master end; a ground station opens the slave (or the symlink) exactly as it
would open /dev/ttyUSB0. Reads and writes never block: with nobody reading, the pty's buffer
fills and further bytes are dropped and counted, as a dongle with no host would drop them.

The symlink is guarded by a lock file beside it (`xbee0.lock`, flock): a running SIL holds it.
A second SIL refuses a live port; a symlink left by a SIL that died (its lock is free) is
replaced. Nothing that is not a symlink to a pty is ever replaced or deleted.
"""
from __future__ import annotations

import errno
import fcntl
import os
import termios
import tty
from pathlib import Path


class PortError(ValueError):
    """The pty's path cannot be used; the message names it and says why."""


def _is_pty_symlink(path: Path) -> bool:
    return path.is_symlink() and os.readlink(path).startswith("/dev/pts/")


class _PathLock:
    """flock on `<path>.lock`, held while the SIL runs."""

    def __init__(self, link: Path) -> None:
        self.path = link.with_name(link.name + ".lock")
        try:
            link.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise PortError(f"--pty {link}: cannot use its folder ({exc.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            os.close(fd)
            raise PortError(f"--pty {link}: in use by another running SIL (pid {holder}); "
                            "stop it or choose another --pty") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        self.fd = fd

    def release(self) -> None:
        if self.fd is not None:
            os.close(self.fd)          # the file stays: unlinking a lock file races its next taker
            self.fd = None


class PtyPort:
    def __init__(self, link_path: str | Path | None = None) -> None:
        self.link_path = Path(link_path) if link_path else None
        self._lock: _PathLock | None = None
        if self.link_path is not None:
            self._lock = _PathLock(self.link_path)
            p = self.link_path
            if (p.exists() or p.is_symlink()) and not _is_pty_symlink(p):
                self._lock.release()
                kind = "a folder" if p.is_dir() else "a symlink elsewhere" if p.is_symlink() else "a file"
                raise PortError(f"--pty {p}: {kind} is there, and only a symlink to a pty is ever replaced; "
                                "choose another --pty")
        self.master, slave = os.openpty()
        self.slave_name = os.ttyname(slave)
        tty.setraw(slave)
        attrs = termios.tcgetattr(slave)
        attrs[3] &= ~termios.ECHO
        termios.tcsetattr(slave, termios.TCSANOW, attrs)
        os.close(slave)          # the ground station opens its own; EIO until it does
        os.set_blocking(self.master, False)
        if self.link_path is not None:
            tmp = self.link_path.with_name(f".{self.link_path.name}.{os.getpid()}")
            tmp.unlink(missing_ok=True)
            tmp.symlink_to(self.slave_name)
            os.replace(tmp, self.link_path)   # atomic: a stale pty symlink (its SIL died) is replaced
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
        if self.link_path is not None:
            if self.link_path.is_symlink() and os.readlink(self.link_path) == self.slave_name:
                self.link_path.unlink()          # only our own symlink
            if self._lock is not None:
                self._lock.release()
                self._lock = None
