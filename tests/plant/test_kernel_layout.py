"""The kernel's layout, handle and input mode (sil/plant/kernel.py): offsets built once from
(name, width) lists, one handle sharing the plant's arrays, the input mode an integer."""
import importlib.util
import sys
import uuid

import numba
import numpy as np
import pytest
from numba.core import caching as numba_caching, dispatcher as numba_dispatcher

from hexsil.sil.plant import Plant, PlantConfig, jit, kernel as K

TABLES = {"X_": K.X_FIELDS, "E_": K.E_FIELDS, "A_": K.A_FIELDS, "P_": K.P_FIELDS, "RNG_": K.RNG_FIELDS}


@pytest.mark.parametrize("prefix", TABLES)
def test_offsets_are_plain_ints_laid_end_to_end(prefix):
    fields = TABLES[prefix]
    offset = 0
    for name, width in fields:
        value = getattr(K, prefix + name)
        assert type(value) is int and value == offset, (prefix + name, value, offset)
        offset += width
    assert getattr(K, prefix + "LEN") == offset


def test_the_state_vector_is_where_the_plant_reads_it(airframe):
    p = Plant(airframe, PlantConfig(initial_position_ned=(1.0, 2.0, -3.0), initial_euler_deg=(0, 0, 90)))
    x = p.state_vector()
    assert K.X_LEN == 19 and x.shape == (K.X_LEN,)
    assert tuple(x[K.X_POS:K.X_POS + 3]) == (1.0, 2.0, -3.0)
    assert x[K.X_QUAT:K.X_QUAT + 4] == pytest.approx([2 ** -0.5, 0, 0, 2 ** -0.5])
    assert p.truth().quaternion == tuple(x[K.X_QUAT:K.X_QUAT + 4])


def test_a_layout_with_a_repeated_or_empty_field_is_refused():
    with pytest.raises(ValueError):
        K._layout("Q_", (("A", 1), ("A", 2)))
    with pytest.raises(ValueError):
        K._layout("Q_", (("A", 0),))


def test_the_input_mode_is_an_integer_the_setters_choose(airframe):
    p = Plant(airframe, PlantConfig())
    assert p._MODE.dtype == np.int64 and p._MODE[0] == K.INPUT_PULSES
    p.set_rpm([1000.0] * 6)
    assert p._MODE[0] == K.INPUT_RPM
    p.set_pulses([940] * 6)
    assert p._MODE[0] == K.INPUT_PULSES
    ideal = Plant(airframe, PlantConfig(ideal_motors=True))
    ideal.set_rpm([1000.0] * 6)
    assert ideal._MODE[0] == K.INPUT_RPM_IDEAL
    ideal.advance_steps(1)
    assert ideal.truth().rpm == (1000.0,) * 6                # ideal motors: no lag


def test_the_handle_shares_the_plants_arrays(airframe):
    """The kernel steps the plant's own arrays through the handle: what Python writes there it
    reads, and what it writes Python sees."""
    p = Plant(airframe, PlantConfig(mount="seat"))
    assert isinstance(p.kernel_state, K.KernelState)
    X = p._X
    p.set_rpm([3000.0] * 6)                              # writes p._MODE and p._inputs
    K.run(5, p.kernel_state)
    assert p._X is X and p.step_count == 5
    assert all(0.0 < w < 3000.0 for w in X[K.X_RPM:K.X_RPM + 6])   # spinning up, with the lag
    X[K.X_RPM:K.X_RPM + 6] = 0.0
    p.set_rpm([0.0] * 6)
    K.run(1, p.kernel_state)
    assert not X[K.X_RPM:K.X_RPM + 6].any()


def test_the_handle_takes_every_field_by_name(airframe):
    p = Plant(airframe, PlantConfig())
    arrays = {name: getattr(p, "_" + name) for name in K.STATE_FIELDS}
    K.KernelState(**arrays)
    with pytest.raises(TypeError):
        K.KernelState(**{k: v for k, v in arrays.items() if k != "MIS"})


def test_a_fault_changes_the_misalignment_in_place(airframe):
    """set_params writes into the array the handle holds, so the kernel sees the new matrix."""
    p = Plant(airframe, PlantConfig(mount="seat"))
    mis = p._MIS
    before = mis.copy()
    p.set_params(p.params.with_pairs(["SIM_ACC1_SCAL_Z=0.1"]))
    assert p._MIS is mis and mis[2, 2] == pytest.approx(1.1 * before[2, 2])


def test_the_kernels_cache_is_keyed_by_the_whole_package():
    """An edit to a sub-step (esc.py, ...) must recompile run_with, which has it compiled in.
    No skip: if numba's cache classes move, importing the plant fails (NumbaCacheMoved)."""
    for fn in (K.run, K.run_with, K.workspace):
        assert isinstance(fn._cache, jit._CACHE)
        assert fn._cache._impl.locator.get_source_stamp() == jit._package_stamp()
        assert fn._cache._cache_file._source_stamp == jit._package_stamp()      # what numba checks


def _twice(path):
    """A fresh function object from the file at path (a new dispatcher each time)."""
    name = f"twice_{uuid.uuid4().hex}"
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    # importable by name: a cache hit rebuilds the kernel's environment by importing its module
    # once the first dispatcher's is collected (else numba's '<dynamic>' import fails, as the
    # garbage collector's timing has it in a long session)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod.twice


def test_numba_loads_a_cached_kernel_only_under_the_same_package_stamp(tmp_path, monkeypatch):
    """The stamp decides, through numba's own cache loading (not only our attributes): the same
    stamp hits the cache on disk, a changed one (any sil/plant source edited) recompiles."""
    src = tmp_path / "twice.py"
    src.write_text("def twice(x):\n    return 2 * x\n")

    def call():
        d = jit.kernel_jit(_twice(src))
        assert d(21) == 42
        return sum(d.stats.cache_hits.values()), sum(d.stats.cache_misses.values())

    assert call() == (0, 1)                              # compiled, saved
    assert call() == (1, 0)                              # the same stamp: loaded
    monkeypatch.setattr(jit, "_STAMP", "another package source")
    assert call() == (0, 1)                              # an edit elsewhere in sil/plant: recompiled


def _file_keyed_cache(monkeypatch):
    """numba no longer asks the locator's get_source_stamp (renamed, say): its index is keyed
    by the function's own file again."""
    orig = numba_caching.Cache.__init__

    def init(self, py_func):
        orig(self, py_func)
        self._cache_file._source_stamp = numba_caching._SourceFileBackedLocatorMixin.get_source_stamp(
            self._impl.locator)
    monkeypatch.setattr(numba_caching.Cache, "__init__", init)


def _cache_moved_off_the_dispatcher(monkeypatch):
    """The dispatcher keeps its cache under another name: assigning _cache would do nothing."""
    def enable_caching(self):
        self._cache_v2 = numba_caching.FunctionCache(self.py_func)
    monkeypatch.setattr(numba_dispatcher.Dispatcher, "enable_caching", enable_caching)


@pytest.mark.parametrize("move, moved", [
    (lambda mp: mp.delattr(numba_caching, "CompileResultCacheImpl"), "CompileResultCacheImpl"),
    (lambda mp: mp.delattr(numba_caching, "UserWideCacheLocator"), "UserWideCacheLocator"),
], ids=["impl-gone", "locator-gone"])
def test_moved_cache_classes_fail_loudly(monkeypatch, move, moved):
    """What the plant's import runs (jit._CACHE): a clear error, never a silent fallback."""
    move(monkeypatch)
    with pytest.raises(jit.NumbaCacheMoved) as err:
        jit._stamped_cache_class()
    assert f"numba {numba.__version__}" in str(err.value) and moved in str(err.value)


@pytest.mark.parametrize("move, moved", [
    (_file_keyed_cache, "get_source_stamp"),
    (_cache_moved_off_the_dispatcher, "Dispatcher._cache"),
], ids=["stamp-hook-ignored", "cache-attribute-moved"])
def test_a_cache_that_would_ignore_the_stamp_fails_loudly(tmp_path, monkeypatch, move, moved):
    """The classes are there but numba no longer uses our stamp: kernel_jit refuses the function."""
    src = tmp_path / "twice.py"
    src.write_text("def twice(x):\n    return 2 * x\n")
    move(monkeypatch)
    with pytest.raises(jit.NumbaCacheMoved) as err:
        jit.kernel_jit(_twice(src))
    assert f"numba {numba.__version__}" in str(err.value) and moved in str(err.value)
