"""Make the hexsil dialect one of pymavlink's own, so that its tools decode the project's
messages: `mavlogdump.py --dialect hexsil out/gs/*.tlog`, `mavproxy.py --dialect hexsil`.

Writes a three-line module, pymavlink/dialects/v20/hexsil.py, in the environment that runs
this script. It stands for the generated module (protocol/generated/hexsil_mavlink.py, made
by tools/generate.py): it copies nothing, so it never goes stale when the dialect is
regenerated. tools/bootstrap runs it; for another environment with hexsil installed (a wheel,
say), run it with that environment's python: `python tools/install_dialect.py`.

Idempotent; `--check` only says whether it is in place (exit 1 if not).
"""
from __future__ import annotations

import sys
from pathlib import Path

SHIM = '''"""The hexsil MAVLink dialect, for pymavlink's tools (written by hexsil's tools/install_dialect.py)."""
import sys
from hexsil.protocol.generated import hexsil_mavlink as _dialect
sys.modules[__name__] = _dialect
'''


def shim_path() -> Path:
    import pymavlink.dialects.v20 as v20
    return Path(v20.__file__).resolve().parent / "hexsil.py"


def installed() -> bool:
    p = shim_path()
    return p.is_file() and p.read_text() == SHIM


def install() -> Path:
    p = shim_path()
    if not installed():
        tmp = p.with_name(".hexsil.py.tmp")
        tmp.write_text(SHIM)
        tmp.replace(p)
    return p


def main(argv: list[str]) -> int:
    if "--check" in argv:
        ok = installed()
        print(f"{shim_path()}: {'in place' if ok else 'missing'}")
        return 0 if ok else 1
    print(f"hexsil dialect for pymavlink's tools: {install()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
