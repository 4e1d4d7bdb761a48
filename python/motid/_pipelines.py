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
    """The outcome of a pipeline: `summary` (a dict of numbers, names and lists: the command's
    summary), `arrays` (a dict of NumPy float64 arrays) and `labels` (a dict of name lists: the
    joints or coordinates, markers, parameters that the arrays' columns stand for). The entries of
    `arrays` and `labels` are also attributes."""

    def __init__(self, summary, arrays, labels=None, model=None):
        self.summary = summary
        self.arrays = arrays
        self.labels = labels or {}
        if model is not None:
            self.model = model

    def __getattr__(self, name):
        arrays = self.__dict__.get("arrays", {})
        labels = self.__dict__.get("labels", {})
        if name in arrays:
            return arrays[name]
        if name in labels:
            return labels[name]
        raise AttributeError(f"Result has no array '{name}' (arrays: {', '.join(arrays)})")

    def __repr__(self):
        shapes = ", ".join(f"{k}{tuple(v.shape)}" for k, v in self.arrays.items())
        return f"<motid.Result summary: {len(self.summary)} entries; arrays: {shapes}>"


def _json_default(value):
    if hasattr(value, "tolist"):  # NumPy arrays and scalars
        return value.tolist()
    raise TypeError(f"config: {type(value).__name__} is not a YAML value")


def _run(pipeline, config, name, *, project_root=False):
    """Runs `pipeline(config_path, log)` on a config file or dict; a dict is written as JSON (which
    YAML reads) to a temporary file, and messages name it "<config dict>" instead. With
    project_root, a dict's relative paths are taken from its `project_root` key, itself relative
    to the working folder (default: the working folder), as the command takes a file's."""
    log = lambda line: _log.info("%s: %s", name, line)  # noqa: E731
    if isinstance(config, (str, os.PathLike)):
        return _result(pipeline(os.fspath(config), log))
    if not isinstance(config, Mapping):
        raise TypeError(f"config: expected a dict or the path of a YAML file, got "
                        f"{type(config).__name__}")
    if project_root:
        root = config.get("project_root", ".")
        if isinstance(root, (str, os.PathLike)):
            config = dict(config, project_root=os.path.abspath(os.fspath(root)))
    with tempfile.TemporaryDirectory(prefix="motid-") as folder:
        path = os.path.join(folder, "config.json")
        with open(path, "w") as f:
            json.dump(config, f, indent=1, default=_json_default)
        try:
            result = _result(pipeline(path, log))
        except (ValueError, RuntimeError) as e:
            raise type(e)(str(e).replace(path, "<config dict>")) from None
    for key in ("config", "source"):
        if result.summary.get(key) == path:
            result.summary[key] = "<config dict>"
    return result


def _result(output):
    """A Result from a binding's (summary, arrays[, labels[, model]]); a summary given as JSON
    text (the command's own writer made it) is parsed."""
    summary, arrays, *rest = output
    if isinstance(summary, str):
        summary = json.loads(summary)
    return Result(summary, arrays, *rest)


def _binding(name):
    if not hasattr(_motid, name):
        raise RuntimeError("motid was built without the motid command (MOTID_BUILD_APPS=OFF), "
                           "whose config layer the pipelines use")
    return getattr(_motid, name)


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
    return _run(_binding("_optimize"), config, "optimize")


_CONFIG_HELP = """config: a dict or the path of a YAML file with the command's keys; a dict's relative
    paths are taken from its `project_root` key (relative to the working folder) or else from the
    working folder, as the command takes a file's from its `project_root` or its folder."""


def calibrate(config, *, frames=0, threads=0):
    """calibrate(config, *, frames=0, threads=0) -> Result

    The subject calibration of `motid calibrate` (docs/calibration.md): the skeleton's geometry
    (segment scales, joint and marker offsets) fitted to frames of a static and a motion trial of
    marker data, then the inverse kinematics of every motion frame with that geometry.
    {config}
    frames: only the first N frames of the motion's time range (0: all; the command's --frames).
    threads: worker threads of the inverse kinematics (0: the config's ik.threads; --threads).

    Returns summary (the command's summary.json: frames, mean_frame_rms_m, mean_frame_max_m,
    max_frame_rms_m, mean_lower_body_rms_m, ..., calibration_iterations, ik_frames_per_second,
    scale per link, rms_m / max_m / frames per marker), the arrays time (F,) [s], q (F, nv) joint
    coordinates [rad, m], marker_error (F, M) model-to-measured marker distances [m] (NaN where
    a marker is missing), frame_rms and frame_max (F,) [m], ik_cost (F,), parameters and
    nominal_parameters (P,) (the calibrated and nominal geometry parameters [m or scale]), the
    labels coordinates (nv), markers (M), parameters (P), and model: the calibrated skeleton as a
    motid.Model (the command's model.urdf is model.to_urdf()). The command's files and video are
    not written. ValueError for a bad config or trial (the command's message), RuntimeError when the
    computation fails; progress at INFO to the logger "motid".
    """
    return _run(lambda path, log: _binding("_calibrate")(path, frames, threads, log), config,
                "calibrate", project_root=True)


def identify(config):
    """identify(config) -> Result

    The inertial-parameter identification of `motid identify` from logged joint positions,
    velocities and torques (docs/identification.md): processing (transmission, resampling,
    low-pass filter, differentiation), the regressor Y(q, qd, qdd) phi = tau stacked over the
    samples (paper Eq. 17's inverse dynamics, linear in phi), base parameters, least squares and
    the physically consistent estimate.
    {config}

    Returns summary (the command's report.json: model, joints, method, training_samples,
    condition_number, relative_error, rms_residual_per_joint, consistent, base_parameters with
    value and std_dev, warnings, ...), the arrays time (n,) [s], q, qd, qdd (n, nv) of the
    processed training data [rad, rad/s, rad/s^2], tau, predicted_tau, residuals (= tau -
    predicted_tau) and consistent_predicted_tau (n, nv) [N m] (the same with validation_ in front
    when there is validation data), base_parameters and base_std_dev (r,), parameters (p,) (the
    physically consistent standard parameters: per link m, m c, I, then friction) and
    prior_parameters (p,) (the model's), and labels joints, base_parameters (the combinations),
    parameters. ValueError for a bad config or log (the command's message), RuntimeError when the
    estimate fails; progress at INFO to the logger "motid".
    """
    return _run(_binding("_identify"), config, "identify", project_root=True)


def excite(config):
    """excite(config) -> Result

    The excitation design of `motid excite` (docs/excitation.md): a Fourier or B-spline
    trajectory that minimises a criterion of the stacked regressor (its condition number by
    default) within position, velocity, acceleration, torque, workspace and distance limits, with
    analytical gradients through the torque Jacobian (paper Sec. IV) and the trajectory's
    parameter Jacobian.
    {config}

    Returns summary (the command's report: criterion, condition_number, worst_limit_margin, the
    baseline's, starts, limits, gradient check, ...), the arrays times (K,) [s], q, qd, qdd, tau
    (K, nv) of the design at the output rate [rad, rad/s, rad/s^2, N m], the same of the random
    baseline (baseline_q, ...), parameters and baseline_parameters (the trajectories'
    parameters), and labels joints and limits. ValueError for a bad config (the command's
    message) or an infeasible start, RuntimeError when the computation fails; progress at INFO to
    the logger "motid".
    """
    return _run(_binding("_excite"), config, "excite", project_root=True)


def dynamics(config):
    """dynamics(config) -> Result

    The inverse dynamics of a measured trial, `motid dynamics` (docs/dynamics.md): a model (.osim
    or .urdf), joint coordinates over time (.mot, .sto, .csv) and external loads (an OpenSim
    ExternalLoads file or a C3D file's force plates) to the generalized forces tau = ID(q, qd,
    qdd, f_ext) per frame (paper Eqs. 13-17), joint powers and the root's residual wrench.
    {config} A path ending in .xml is read as OpenSim's *_Setup_InverseDynamics.xml.

    Returns summary (the command's summary.json: model, model_format, frames, residual force and
    moment RMS and peaks, missing_coordinates, ...), the arrays time (T,) [s], q, qd, qdd (T, nv)
    [rad, m and their rates], moments (T, nv) [N m, N for translations], powers (T, nv) [W],
    residual_force (T, 3) [N] and residual_moment (T, 3) [N m] (world axes, about the root
    link's origin), and labels coordinates and moments (OpenSim's column names). ValueError for
    bad input (the command's message), RuntimeError when the computation fails; progress at INFO
    to the logger "motid".
    """
    return _run(_binding("_dynamics"), config, "dynamics", project_root=True)


for _f in (calibrate, identify, excite, dynamics):
    _f.__doc__ = _f.__doc__.replace("{config}", _CONFIG_HELP)
