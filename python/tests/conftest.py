"""Shared fixtures: models with every joint type and random states from fixed seeds."""
import numpy as np
import pytest

import motid


def random_state(model, seed):
    rng = np.random.default_rng(seed)
    return tuple(rng.uniform(-1.0, 1.0, model.nv) for _ in range(3))


MODELS = {
    "humanoid": motid.humanoid,
    "serial7": lambda: motid.serial_chain(7, seed=3),
    "tree_free": lambda: motid.random_tree(9, 11, free_base=True),
    "tree_spherical": lambda: motid.random_tree(8, 5, allow_spherical=True, allow_prismatic=True),
}


@pytest.fixture(params=sorted(MODELS))
def model(request):
    return MODELS[request.param]()


def central_difference(f, x, h=1e-6):
    """Columns d f / d x_c by central differences of f: (n,) -> array."""
    x = np.array(x, dtype=float)
    columns = []
    for c in range(x.size):
        xp, xm = x.copy(), x.copy()
        xp[c] += h
        xm[c] -= h
        columns.append((np.asarray(f(xp)) - np.asarray(f(xm))) / (2 * h))
    return np.stack(columns, axis=-1)
