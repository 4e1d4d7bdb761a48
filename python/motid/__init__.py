"""motid: CMTM kinematics, dynamics and their O(N) Jacobians in Python.

Implements Ayusawa & Yoshida, "Comprehensive Theory of Differential Kinematics and Dynamics for
Motion Optimization" (RSS 2017). The API follows Pinocchio's shape: a constant Model, a reused
Data workspace, and free functions ``algorithm(model, data, q, qd, qdd)``::

    import motid
    model = motid.load("humanoid")          # or "robot.urdf", "serial7", "spherical5"
    data = model.create_data()
    tau = motid.inverse_dynamics(model, data, q, qd, qdd)
    J = motid.torque_jacobian(model, data, q, qd, qdd)   # (nv, 3 nv), columns [q | qd | qdd]

Arrays are NumPy float64; results can be written into caller-provided arrays with ``out=`` (matrices
Fortran-ordered) so that a loop over samples allocates nothing. The GIL is released while the C++
code runs. Bad input raises ValueError, a failed computation RuntimeError, with the message the
``motid`` command prints. See docs/python.md.
"""

import os as _os

from . import _motid
from ._motid import *  # noqa: F401,F403  (the bindings, documented in __init__.pyi)
from ._motid import __version__  # noqa: F401
from ._pipelines import (Result, calibrate, dynamics, excite, identify,  # noqa: F401
                         optimize)

# Built-in models by name, as the motid command accepts them in configs (--model).
_MODEL_SPEC_HELP = "spherical5, humanoid, serialN or random:N:SEED"
_MAX_BUILTIN_LINKS = 100000


def _builtin_model(spec, what="model"):
    """A built-in model by name, with the motid command's messages for bad names."""
    def bad(why):
        return ValueError(f"{what}: {why} (expected {_MODEL_SPEC_HELP})")

    def count(text):
        return int(text) if text.isdigit() and 1 <= int(text) <= _MAX_BUILTIN_LINKS else None

    if spec == "spherical5":
        return _motid.spherical5_arm()
    if spec == "humanoid":
        return _motid.humanoid()
    if spec.startswith("serial"):
        n = count(spec[len("serial"):])
        if n is None:
            raise bad(f"'{spec}': N of serialN must be an integer in [1, {_MAX_BUILTIN_LINKS}]")
        return _motid.serial_chain(n)
    if spec.startswith("random:"):
        n, _, seed = spec[len("random:"):].partition(":")
        if count(n) is None or not seed.isdigit() or int(seed) >= 2**64:
            raise bad(f"'{spec}': random:N:SEED needs an integer N in [1, {_MAX_BUILTIN_LINKS}] "
                      "and an unsigned integer SEED")
        return _motid.random_tree(count(n), int(seed))
    raise bad(f"unknown model '{spec}'")


def _read_model_file(path, floating_base=False, package_paths=()):
    """Reads a model file by its suffix (.urdf, .osim) through motid::LoadModel; the model keeps
    the file's coordinate names (model.coordinate_names)."""
    model, names, _ = _motid._load_model(path, floating_base=floating_base,
                                         package_paths=list(package_paths))
    model._coordinate_names = names
    return model


_MODEL_FILE_SUFFIXES = (".urdf", ".osim")


def load(spec, *, floating_base=False, package_paths=()):
    """load(spec, *, floating_base=False, package_paths=()) -> Model

    A model from a file ("robot.urdf" or an OpenSim "model.osim", by the suffix; a path-like
    object works too) or a built-in model by name:
    "humanoid" (nv = 36, free-floating), "spherical5" (the paper's Sec. V arm), "serialN" (N
    revolute joints, e.g. "serial25"), "random:N:SEED" (a random tree). floating_base gives a
    URDF's root link a free joint; package_paths are searched for package:// mesh URIs. A file's
    coordinate names (OpenSim's for a .osim: pelvis_tilt, hip_flexion_r, ...) are
    model.coordinate_names, in q order. Raises ValueError naming the file, line and element on
    bad input.
    """
    spec = _os.fspath(spec)
    if spec.lower().endswith(_MODEL_FILE_SUFFIXES):
        return _read_model_file(spec, floating_base=floating_base, package_paths=package_paths)
    return _builtin_model(spec)
