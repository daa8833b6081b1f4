"""Every repository path the docs and the source comments name exists.

A "repository path" is a token that starts with one of the top-level folders (`sil/`,
`firmware/`, ...) followed by path characters, wherever it stands: in the Markdown files, and
in the comments and docstrings of the sources (*.py, *.c, *.h, Makefile, *.toml, tools/*,
./dev, .ci/*). Globs (`*`) must match something. Markdown links and images `[x](target)`,
and `../` references, are resolved relative to the file that holds them and must stay inside
the repository. A failure lists every missing path as file:line.
"""
from __future__ import annotations

import glob
import io
import os
import re
import tokenize
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

TOP = ("hexsil", "sil", "groundstation", "protocol", "firmware", "tests", "bench", "docs", "tools", ".ci")

# Not part of the tree: the virtual environment, outputs, caches, build products.
SKIP_DIRS = {".git", ".venv", "out", ".pytest_cache", "__pycache__"}
SKIP_PREFIXES = ("firmware/build/",)

# Build outputs, named in the docs but made on demand and ignored by git (.gitignore), so a
# fresh clone does not have them: `make -C firmware ...` writes firmware/build/, the
# commands write out/.
ALLOWED_PREFIXES = ("firmware/build/", "out/")

PATH_RE = re.compile(
    r"(?<![\w./-])(?:%s)/[\w./*-]*" % "|".join(re.escape(t) for t in TOP))
UP_RE = re.compile(r"(?<![\w./-])(?:\.\./)+[\w./*-]*")
MD_LINK_RE = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")


def _files() -> list[Path]:
    out = []
    for dirpath, dirnames, filenames in os.walk(ROOT):
        here = Path(dirpath)
        dirnames[:] = [d for d in dirnames
                       if d not in SKIP_DIRS and not d.endswith(".egg-info")
                       and not f"{(here / d).relative_to(ROOT).as_posix()}/".startswith(SKIP_PREFIXES)]
        out += [Path(dirpath) / f for f in filenames]
    return sorted(out)


def _kind(path: Path) -> str | None:
    rel = path.relative_to(ROOT).as_posix()
    name = path.name
    if name.endswith(".md"):
        return "md"
    if name.endswith(".py"):
        return "py"
    if name.endswith((".c", ".h")):
        return "c"
    if name == "Makefile" or name.endswith(".toml") or rel.startswith(("tools/", ".ci/")) or rel == "dev":
        return "hash"
    return None


def _python_comments(text: str) -> list[tuple[int, str]]:
    """(line, text) of every comment and docstring (a string that is a statement of its own)."""
    out = []
    prev = tokenize.NEWLINE
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.COMMENT:
                out.append((tok.start[0], tok.string))
            elif tok.type == tokenize.STRING and prev in (tokenize.NEWLINE, tokenize.INDENT,
                                                          tokenize.DEDENT, tokenize.ENCODING):
                out += [(tok.start[0] + i, s) for i, s in enumerate(tok.string.split("\n"))]
            if tok.type not in (tokenize.NL, tokenize.COMMENT):
                prev = tok.type
    except (tokenize.TokenError, SyntaxError):
        return [(i + 1, s) for i, s in enumerate(text.splitlines())]
    return out


def _c_comments(text: str) -> list[tuple[int, str]]:
    """(line, text) of every /* */ and // comment, skipping string and character literals."""
    out, i, line, n = [], 0, 1, len(text)
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append((line, text[i:j]))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            for k, s in enumerate(text[i:j].split("\n")):
                out.append((line + k, s))
            line += text.count("\n", i, j)
            i = j
        else:
            i += 1
    return out


def _hash_comments(text: str) -> list[tuple[int, str]]:
    """(line, text) of every # comment (Makefile, TOML, shell): a # outside quotes that starts
    a line or follows white space."""
    out = []
    for no, s in enumerate(text.splitlines(), 1):
        quote = None
        for k, c in enumerate(s):
            if quote:
                if c == quote:
                    quote = None
            elif c in "\"'":
                quote = c
            elif c == "#" and (k == 0 or s[k - 1].isspace()):
                out.append((no, s[k:]))
                break
    return out


def _texts(path: Path) -> list[tuple[int, str]]:
    text = path.read_text(encoding="utf-8", errors="replace")
    kind = _kind(path)
    if kind == "md":
        return list(enumerate(text.splitlines(), 1))
    if kind == "py" or (kind == "hash" and text.startswith("#!") and "python" in text.split("\n", 1)[0]):
        return _python_comments(text)
    if kind == "c":
        return _c_comments(text)
    if kind == "hash":
        return _hash_comments(text)
    return []


def _exists(rel: str) -> bool:
    if rel.startswith(ALLOWED_PREFIXES):
        return True
    if "*" in rel:
        return bool(glob.glob(str(ROOT / rel)))
    return (ROOT / rel).exists()


def _inside(target: Path) -> bool:
    try:
        target.resolve().relative_to(ROOT)
        return True
    except ValueError:
        return False


def _problems() -> list[str]:
    problems = []
    for path in _files():
        if _kind(path) is None:
            continue
        rel_file = path.relative_to(ROOT).as_posix()
        for line, text in _texts(path):
            for m in PATH_RE.finditer(text):
                token = m.group(0).rstrip(".-")
                if not _exists(token):
                    problems.append(f"{rel_file}:{line}: {token}")
            relatives = [m.group(0).rstrip(".-") for m in UP_RE.finditer(text)]
            if _kind(path) == "md":
                relatives += [t for t in MD_LINK_RE.findall(text)
                              if not re.match(r"[a-z][a-z0-9+.-]*:|#", t)]
            for token in relatives:
                target = token.split("#", 1)[0]
                if not target:
                    continue
                full = path.parent / target
                rel = os.path.relpath(full, ROOT).replace(os.sep, "/")
                if not _inside(full):
                    problems.append(f"{rel_file}:{line}: {token} (outside the repository)")
                elif not _exists(rel):
                    problems.append(f"{rel_file}:{line}: {token} (-> {rel})")
    return problems


def test_every_path_named_in_docs_and_comments_exists():
    problems = _problems()
    assert not problems, (f"{len(problems)} path(s) named in docs or comments do not exist:\n"
                          + "\n".join(problems))


def test_the_scanner_sees_what_it_should():
    """The checker's own parts, so a green run means something."""
    assert [m.group(0) for m in PATH_RE.finditer("see `sil/plant/kernel.py`, /tmp/hexsil/x, hexsil.sil")] \
        == ["sil/plant/kernel.py"]
    assert _c_comments('char *s = "/* no */"; // docs/a.md\n/* x\n   tests/b */') \
        == [(1, "// docs/a.md"), (2, "/* x"), (3, "   tests/b */")]
    assert _python_comments('"""doc\nsil/x"""\nx = "not/a/comment"  # bench/y\n') \
        == [(1, '"""doc'), (2, 'sil/x"""'), (3, "# bench/y")]
    assert _hash_comments('a = "#not" # tools/z\n$# x\n') == [(1, "# tools/z")]
    assert MD_LINK_RE.findall("[a](docs/plant.md) ![b](../x.png#y)") == ["docs/plant.md", "../x.png#y"]
    assert len(_files()) > 50
