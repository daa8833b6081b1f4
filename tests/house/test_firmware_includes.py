"""The firmware's include graph points one way, as the Python imports do (test_layers.py).

- src/ (the portable code) reaches hardware through hal/hal.h alone: never a board's folder.
- hal/ (the boards) includes nothing of src/: what both use (the generated headers, ring.h) lives
  in common/. The two entries that run the application, as AP_HAL's main calls the vehicle's setup
  and loop, are the exception, and they include app.h alone: the host process (hal/host/hal_host.c,
  which boots the app again on a reboot) and the in-process library (hal/lib/hal_lib.c).
- No include climbs with "../", and every header is included by one spelling everywhere.

Each include is resolved as the compilers do (firmware/Makefile's INCLUDES): the including file's
folder, then -I firmware, firmware/src, firmware/common, the repository's top, then -isystem
protocol/generated/c.
"""
from __future__ import annotations

import re
from collections import defaultdict
from pathlib import Path

TOP = Path(__file__).resolve().parents[2]
FW = TOP / "firmware"
SEARCH = [FW, FW / "src", FW / "common", TOP, TOP / "protocol" / "generated" / "c"]
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
ENTRIES = {FW / "hal" / "host" / "hal_host.c", FW / "hal" / "lib" / "hal_lib.c"}


def _sources() -> list[Path]:
    skip = ("build", "generated")
    return sorted(p for p in FW.rglob("*.[ch]") if not any(part in skip for part in p.relative_to(FW).parts))


def _resolve(source: Path, quote: str, name: str) -> Path | None:
    dirs = ([source.parent] if quote == '"' else []) + SEARCH
    for d in dirs:
        if (d / name).is_file():
            return (d / name).resolve()
    return None  # a system header (<stdint.h>, <avr/io.h>, simavr's)


def _includes():
    for source in _sources():
        for quote, name in INCLUDE.findall(source.read_text()):
            yield source, quote, name, _resolve(source, quote, name)


def _under(path: Path, folder: Path) -> bool:
    return folder in path.parents


def test_no_include_climbs_out_of_its_folder():
    climbing = [f"{s.relative_to(FW)}: {n}" for s, _, n, _ in _includes() if n.startswith("..")]
    assert climbing == []


def test_the_portable_code_reaches_hardware_only_through_hal_h():
    wrong = [f"{s.relative_to(FW)}: {n}" for s, _, n, target in _includes()
             if _under(s, FW / "src") and target and _under(target, FW / "hal") and target != FW / "hal" / "hal.h"]
    assert wrong == []


def test_the_boards_include_nothing_of_src_but_the_entries_app_h():
    wrong = []
    for source, _, name, target in _includes():
        if not (_under(source, FW / "hal") and target and _under(target, FW / "src")):
            continue
        if source in ENTRIES and target == FW / "src" / "app.h":
            continue
        wrong.append(f"{source.relative_to(FW)}: {name}")
    assert wrong == []


def test_every_header_is_included_by_one_spelling():
    spellings: dict[Path, set[str]] = defaultdict(set)
    for _, quote, name, target in _includes():
        if target is not None:
            spellings[target].add(f"{quote}{name}")
    several = {str(t.relative_to(TOP)): sorted(s) for t, s in spellings.items() if len(s) > 1}
    assert several == {}
    # the check sees the generated headers (it would pass vacuously if resolution found nothing)
    assert FW / "common" / "generated" / "fw_config.h" in spellings
    assert TOP / "protocol" / "generated" / "c" / "hexsil_keys.h" in spellings
