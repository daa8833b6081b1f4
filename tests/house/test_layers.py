"""The dependency rule, read from the code itself (docs/architecture.md draws it).

"A <- B" means B may import A:
    protocol <- airframe <- plant <- runner <- scenarios / openloop <- cli
    link and backends are used by the runner; the ground station uses only protocol and
    airframe, and only the CLI imports it. hexsil's root modules (defaults, ranges) serve all.
The firmware's C includes only protocol/ and its own tree.
"""
import ast
import re
import subprocess
import sys
from pathlib import Path

from tests.support import TOP

# where each layer's code lives (module prefix), and what it may import besides itself
LAYERS = {
    "root": "hexsil.defaults hexsil.ranges hexsil",
    "protocol": "hexsil.protocol",
    "airframe": "hexsil.sil.airframe",
    "plant": "hexsil.sil.plant",
    "link": "hexsil.sil.link",
    "backends": "hexsil.sil.backends",
    "runner": "hexsil.sil.runner",
    "scenarios": "hexsil.sil.scenarios",
    "openloop": "hexsil.sil.openloop",
    "groundstation": "hexsil.groundstation",
    "cli": "hexsil.cli hexsil.__main__",
    "sil": "hexsil.sil",
}
MAY_IMPORT = {
    "root": set(),
    "protocol": {"root"},
    "airframe": {"root", "protocol"},
    "plant": {"root", "protocol", "airframe"},
    "link": {"root", "protocol"},
    "backends": {"root", "protocol"},
    "runner": {"root", "protocol", "airframe", "plant", "link", "backends"},
    "scenarios": {"root", "protocol", "airframe", "plant", "link", "backends", "runner"},
    "openloop": {"root", "protocol", "airframe", "plant", "link", "backends", "runner"},
    "groundstation": {"root", "protocol", "airframe"},
    "cli": set(LAYERS) - {"cli"},
    "sil": {"root"},
}
SOURCE_DIRS = {"hexsil": "hexsil", "sil": "hexsil.sil", "groundstation": "hexsil.groundstation",
               "protocol": "hexsil.protocol"}


def layer_of(module: str) -> str | None:
    best = None
    for layer, prefixes in LAYERS.items():
        for p in prefixes.split():
            if (module == p or module.startswith(p + ".")) and (best is None or len(p) > len(best[1])):
                best = (layer, p)
    return best[0] if best else None


def modules():
    for folder, package in SOURCE_DIRS.items():
        for path in sorted((TOP / folder).rglob("*.py")):
            rel = path.relative_to(TOP / folder).with_suffix("").parts
            name = ".".join((package,) + rel)
            yield path, name[: -len(".__init__")] if name.endswith(".__init__") else name


def imports(path: Path, module: str):
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield node.lineno, a.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            yield node.lineno, target
            for a in node.names:                     # `from pkg import submodule`
                yield node.lineno, f"{target}.{a.name}"


def test_imports_point_one_way():
    bad = []
    for path, module in modules():
        mine = layer_of(module)
        for line, target in imports(path, module):
            top = target.split(".")[0]
            if top in ("sil", "protocol", "groundstation", "tests"):
                bad.append(f"{path.relative_to(TOP)}:{line}: imports {target} (no such top-level package)")
                continue
            theirs = layer_of(target)
            if theirs is None or theirs == mine or target == "hexsil":
                continue
            if theirs not in MAY_IMPORT[mine]:
                bad.append(f"{path.relative_to(TOP)}:{line}: {mine} imports {target} ({theirs})")
    assert not bad, "imports against the rule in docs/architecture.md:\n" + "\n".join(bad)


def test_the_rule_itself_is_one_way():
    """No two layers may import each other (the table above has no cycle)."""
    for a, allowed in MAY_IMPORT.items():
        for b in allowed:
            assert a not in MAY_IMPORT[b] or a == b, (a, b)


def test_every_module_has_a_layer():
    assert [m for _, m in modules() if layer_of(m) is None] == []


def test_the_ground_station_and_the_airframe_do_not_pull_in_the_simulator():
    code = ("import sys, hexsil.groundstation.app, hexsil.groundstation.link, hexsil.sil.airframe; "
            "heavy = sorted(m for m in sys.modules if m.split('.')[0] == 'numba' or m.startswith('hexsil.sil.') "
            "and not m.startswith('hexsil.sil.airframe')); print(heavy)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=TOP)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def test_the_firmware_includes_only_protocol_and_its_own_tree():
    fw, proto = TOP / "firmware", TOP / "protocol"
    bad = []
    for path in sorted([*fw.rglob("*.c"), *fw.rglob("*.h")]):
        if "build" in path.relative_to(fw).parts:
            continue
        for kind, name in INCLUDE.findall(path.read_text()):
            if kind == '"':
                found = [d / name for d in (path.parent, fw, fw / "src", fw / "common", TOP) if (d / name).exists()]
                if not found:
                    bad.append(f"{path.relative_to(TOP)}: \"{name}\" not found")
                    continue
                real = found[0].resolve()
                if not (real.is_relative_to(fw) or real.is_relative_to(proto)):
                    bad.append(f"{path.relative_to(TOP)}: \"{name}\" is outside firmware/ and protocol/")
            elif (proto / "generated" / "c" / name).exists():
                continue
            elif any(p.name == Path(name).name for p in TOP.glob(f"[!.]*/**/{Path(name).name}")
                     if not p.is_relative_to(fw / "build")):
                bad.append(f"{path.relative_to(TOP)}: <{name}> names a repository file outside protocol/")
    assert not bad, "\n".join(bad)
