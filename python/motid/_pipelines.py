"""The pipelines of the motid command as functions: a config (a dict, or the path of a YAML file
with the command's keys) in, a Result (the summary as a dict, the arrays as NumPy arrays) out,
progress through the logger "motid"."""
import json
import logging
import os
import tempfile
from collections.abc import Mapping

from . import _motid

_log = logging.getLogger("motid")


class Result:
    """The outcome of a pipeline: `summary` (a dict of numbers, names and lists, as in the command's
    summary) and `arrays` (a dict of NumPy arrays), whose entries are also attributes."""

    def __init__(self, summary, arrays):
        self.summary = summary
        self.arrays = arrays

    def __getattr__(self, name):
        arrays = self.__dict__.get("arrays", {})
        if name in arrays:
            return arrays[name]
        raise AttributeError(f"Result has no array '{name}' (arrays: {', '.join(arrays)})")

    def __repr__(self):
        shapes = ", ".join(f"{k}{tuple(v.shape)}" for k, v in self.arrays.items())
        return f"<motid.Result summary: {len(self.summary)} entries; arrays: {shapes}>"


def _json_default(value):
    if hasattr(value, "tolist"):  # NumPy arrays and scalars
        return value.tolist()
    raise TypeError(f"config: {type(value).__name__} is not a YAML value")


def _run(pipeline, config, name):
    """Runs `pipeline(config_path, log)` on a config file or dict; a dict is written as JSON (which
    YAML reads) to a temporary file, and messages name it "<config dict>" instead."""
    log = lambda line: _log.info("%s: %s", name, line)  # noqa: E731
    if isinstance(config, (str, os.PathLike)):
        summary, arrays = pipeline(os.fspath(config), log)
        return Result(summary, arrays)
    if not isinstance(config, Mapping):
        raise TypeError(f"config: expected a dict or the path of a YAML file, got "
                        f"{type(config).__name__}")
    with tempfile.TemporaryDirectory(prefix="motid-") as folder:
        path = os.path.join(folder, "config.json")
        with open(path, "w") as f:
            json.dump(config, f, indent=1, default=_json_default)
        try:
            summary, arrays = pipeline(path, log)
        except (ValueError, RuntimeError) as e:
            raise type(e)(str(e).replace(path, "<config dict>")) from None
    summary["config"] = "<config dict>"
    return Result(summary, arrays)


def optimize(config):
    """optimize(config) -> Result

    The motion optimization of `motid optimize` (paper Sec. II; docs/apps.md): a B-spline
    trajectory minimising the config's terms on a time grid, with continuation on the bounds.
    config: a dict or the path of a YAML file with the command's keys (model, trajectory, grid,
    terms, solver, output; relative model paths are taken from the working folder). Returns the
    summary (iterations, wall_time_s, cost, penalty_weight, converged, solves, terms: name, kind,
    cost, max_violation, worst_time_s, min_value, max_value) and the arrays times (K,),
    parameters, anchors, q, qd, qdd and tau (each K x nv) [rad, rad/s, rad/s^2, N m]. Progress is
    logged at INFO to the logger "motid". ValueError for a bad config (the command's message),
    RuntimeError when the computation fails.
    """
    if not hasattr(_motid, "_optimize"):
        raise RuntimeError("motid was built without the motid command (MOTID_BUILD_APPS=OFF), "
                           "whose config layer the pipelines use")
    return _run(_motid._optimize, config, "optimize")
