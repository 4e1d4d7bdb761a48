"""No references or memory leak over 10,000 calls, and the out= path allocates nothing."""
import gc
import sys
import tracemalloc

import numpy as np
import pytest

import motid
from conftest import random_state

CALLS = 10_000


def net_allocation(f):
    """Bytes still held after CALLS calls of f (after a warm-up call)."""
    f()
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    for _ in range(CALLS):
        f()
    gc.collect()
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    return sum(s.size_diff for s in after.compare_to(before, "filename"))


@pytest.fixture(scope="module")
def setup():
    model = motid.humanoid()
    data = model.create_data()
    q, qd, qdd = random_state(model, 31)
    return model, data, q, qd, qdd


def test_reference_counts_are_unchanged(setup):
    model, data, q, qd, qdd = setup
    tau = np.empty(model.nv)
    J = np.empty((model.nv, 3 * model.nv), order="F")
    objects = (model, data, q, qd, qdd, tau, J)
    counts = [sys.getrefcount(o) for o in objects]
    for _ in range(CALLS):
        motid.inverse_dynamics(model, data, q, qd, qdd, out=tau)
        motid.torque_jacobian(model, data, q, qd, qdd, out=J)
        motid.inverse_dynamics(model, data, q, qd, qdd)
        try:
            motid.inverse_dynamics(model, data, q[:3], qd, qdd)
        except ValueError:
            pass
    assert [sys.getrefcount(o) for o in objects] == counts


@pytest.mark.parametrize("name", ["inverse_dynamics", "torque_jacobian", "regressor", "error"])
def test_no_memory_growth(setup, name):
    model, data, q, qd, qdd = setup
    reg = motid.Regressor(model)
    calls = {
        "inverse_dynamics": lambda: motid.inverse_dynamics(model, data, q, qd, qdd),
        "torque_jacobian": lambda: motid.torque_jacobian(model, data, q, qd, qdd),
        "regressor": lambda: motid.regressor(model, reg, q, qd, qdd),
    }

    def error():
        try:
            motid.inverse_dynamics(model, data, q, qd[:2], qdd)
        except ValueError:
            pass

    calls["error"] = error
    # A leak of one 36-vector per call would be 2.9 MB; allow a few kB of interpreter noise.
    assert net_allocation(calls[name]) < 16_384


def peak_allocation(f, calls=1000):
    f()
    tracemalloc.start()
    tracemalloc.reset_peak()
    base, _ = tracemalloc.get_traced_memory()
    for _ in range(calls):
        f()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak - base


def test_out_arguments_allocate_no_arrays(setup):
    model, data, q, qd, qdd = setup
    tau = np.empty(model.nv)
    J = np.empty((model.nv, 3 * model.nv), order="F")

    def with_out():
        motid.inverse_dynamics(model, data, q, qd, qdd, out=tau)
        motid.torque_jacobian(model, data, q, qd, qdd, out=J)

    def without_out():
        motid.inverse_dynamics(model, data, q, qd, qdd)
        motid.torque_jacobian(model, data, q, qd, qdd)

    # NumPy traces its array buffers: a new Jacobian (31 kB) would show in the peak. What remains
    # with out= are the interpreter's argument tuples of the calls.
    assert peak_allocation(without_out) >= J.nbytes
    assert peak_allocation(with_out) < J.nbytes // 2
