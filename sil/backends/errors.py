"""What a backend raises when its firmware dies, hangs, or breaks the lockstep protocol."""
from __future__ import annotations


class FirmwareError(RuntimeError):
    """The firmware died, hung or broke the protocol: with its exit status and last output."""

    def __init__(self, what: str, status: int | None = None, stderr: str = "") -> None:
        tail = "\n".join(stderr.strip().splitlines()[-10:])
        msg = what + (f" (exit status {status})" if status is not None else "")
        if tail:
            msg += f"; its last output:\n{tail}"
        super().__init__(msg)
        self.status = status
        self.stderr = stderr
