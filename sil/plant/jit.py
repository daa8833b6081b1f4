"""Two helpers of the plant's compiled code.

`kernel_jit` is numba's `njit(cache=True)`, with the on-disk cache keyed by every source file
of this package, not only the function's own.

numba checks a cached function against its own file only. `run_with` (sil/plant/kernel.py)
has the ESC, wind, rigid-body, ground and sensor sub-steps (esc.py, wind.py, ...) compiled
into it, and each sub-step has kernel.py's offsets compiled in as constants: after an edit to
one of these files a cache keyed by another would still fly the old model. So every function
decorated here is recompiled when any .py file beside this one changes (plant.py included:
a few seconds once, never a stale kernel).

This plugs into numba's internals (numba.core.caching, the dispatcher's `_cache`), which numba
does not promise to keep (pyproject.toml does not pin it). If they move, importing the plant
raises NumbaCacheMoved, naming the numba version and what moved: never a silent fallback to
numba's own cache, which is keyed by one file and can keep a stale kernel. Each decorated
function is checked once, at decoration, that its cache index really carries the package stamp.

`borrow(a)` is an alias of an array that compiled code passes on without reference counting.
numba increfs and decrefs (atomically) every array at every call and copy; run_with hands a
dozen arrays to five sub-steps (and they to theirs) at every physics step, which cost a third
of the step until run_with borrowed them (bench/bench_plant.py).
"""
from __future__ import annotations

import hashlib
from pathlib import Path

from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

_DIR = Path(__file__).resolve().parent


def _package_stamp() -> str:
    h = hashlib.sha256()
    for path in sorted(_DIR.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


_STAMP = _package_stamp()


class NumbaCacheMoved(RuntimeError):
    """numba's cache internals are not where kernel_jit plugs the package stamp in."""


def _moved(what: str) -> NumbaCacheMoved:
    import numba
    return NumbaCacheMoved(
        f"numba {numba.__version__}: {what}. hexsil's plant keys numba's on-disk cache by all of "
        f"sil/plant's sources through numba.core.caching's internals (sil/plant/jit.py); numba's own "
        f"cache, keyed by one file, can keep a stale kernel after an edit to a sub-step, so the plant "
        f"refuses to fall back to it. Install a numba release it works with (it was written "
        f"against 0.68), or update sil/plant/jit.py for this one.")


def _stamped_cache_class():
    try:
        from numba.core import caching as c

        def stamped(locator):
            return type(f"Plant{locator.__name__}", (locator,), {"get_source_stamp": lambda self: _STAMP})

        class Impl(c.CompileResultCacheImpl):
            _locator_classes = [stamped(cls) for cls in
                                (c.UserProvidedCacheLocator, c.InTreeCacheLocator, c.UserWideCacheLocator)]

        class PlantFunctionCache(c.FunctionCache):
            _impl_class = Impl

        return PlantFunctionCache
    except (ImportError, AttributeError) as exc:        # a class or module renamed or gone
        raise _moved(f"numba.core.caching moved ({exc})") from exc


_CACHE = _stamped_cache_class()


def kernel_jit(fn=None, **options):
    """`njit(cache=True, **options)`, cached against the whole package's sources (see the
    module doc). `@kernel_jit` or `@kernel_jit(inline="always")`. Raises NumbaCacheMoved if
    numba's internals no longer take the stamp."""
    if fn is None:
        return lambda f: kernel_jit(f, **options)
    d = njit(cache=True, **options)(fn)
    if d is fn:                                          # NUMBA_DISABLE_JIT: plain Python, no cache
        return d
    # the dispatcher must still keep its cache at _cache (else the assignment below is ignored
    # and numba's own cache is used), and the index numba checks must carry our stamp (else a
    # renamed hook, or NUMBA_CACHE_LOCATOR_CLASSES, leaves it keyed by the function's file)
    from numba.core.caching import FunctionCache      # importable: _stamped_cache_class took it
    if not isinstance(getattr(d, "_cache", None), FunctionCache):
        raise _moved(f"njit(cache=True) no longer keeps a FunctionCache at Dispatcher._cache "
                     f"(found {type(getattr(d, '_cache', None)).__name__})")
    try:
        d._cache = _CACHE(d.py_func)
        stamp = d._cache._cache_file._source_stamp
    except (AttributeError, TypeError) as exc:
        raise _moved(f"numba's Cache no longer builds as jit.py expects ({exc})") from exc
    if stamp != _STAMP:
        raise _moved(f"the cache index of {fn.__qualname__} is not keyed by the locator's get_source_stamp() "
                     f"(got {stamp!r}; NUMBA_CACHE_LOCATOR_CLASSES set?)")
    return d


@intrinsic
def borrow(typingctx, arr):
    """`arr` without its owner (null meminfo and parent), so numba's incref and decref of it do
    nothing. Only for an array that outlives every use of the alias, which is never returned
    to Python or stored: run_with borrows its handle's arrays and the workspace, both held by
    its caller, for the length of one call."""
    if not isinstance(arr, types.Array):
        return None

    def codegen(context, builder, sig, args):
        src = context.make_array(sig.args[0])(context, builder, args[0])
        out = context.make_array(sig.return_type)(context, builder)
        for name in ("nitems", "itemsize", "data", "shape", "strides"):
            setattr(out, name, getattr(src, name))
        out.meminfo = cgutils.get_null_value(out.meminfo.type)
        out.parent = cgutils.get_null_value(out.parent.type)
        return out._getvalue()

    return arr(arr), codegen
