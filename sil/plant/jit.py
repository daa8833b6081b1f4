"""Two helpers of the plant's compiled code.

`kernel_jit` is numba's `njit(cache=True)`, with the on-disk cache keyed by every source file
of this package, not only the function's own.

numba checks a cached function against its own file only. `run_with` (sil/plant/kernel.py)
has the ESC, wind, rigid-body, ground and sensor sub-steps (esc.py, wind.py, ...) compiled
into it, and each sub-step has kernel.py's offsets compiled in as constants: after an edit to
one of these files a cache keyed by another would still fly the old model. So every function
decorated here is recompiled when any .py file beside this one changes (plant.py included:
a few seconds once, never a stale kernel).

If numba's cache classes ever move, this falls back to plain `njit(cache=True)`.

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
    except (ImportError, AttributeError):
        return None


_CACHE = _stamped_cache_class()


def kernel_jit(fn=None, **options):
    """`njit(cache=True, **options)`, cached against the whole package's sources (see the
    module doc). `@kernel_jit` or `@kernel_jit(inline="always")`."""
    if fn is None:
        return lambda f: kernel_jit(f, **options)
    d = njit(cache=True, **options)(fn)
    if _CACHE is not None:
        try:
            d._cache = _CACHE(d.py_func)
        except (AttributeError, RuntimeError, TypeError):
            pass                         # numba's own cache, keyed by this function's file only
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
