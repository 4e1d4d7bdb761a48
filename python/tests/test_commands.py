"""motid.calibrate, identify, excite and dynamics against the motid command on the same configs: the
same summary (both are written by the same C++ function; only wall times differ), the same error
messages, and the result arrays against the summary's numbers. Tests on the shared data sets
(subject01, the Panda run) skip when ../shared (or $MOTID_SHARED) does not have them."""
import json
import logging
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import motid

ROOT = os.environ.get("MOTID_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SHARED = os.environ.get("MOTID_SHARED") or os.path.join(ROOT, "..", "shared")
EXE = os.environ.get("MOTID_EXE")
needs_cli = pytest.mark.skipif(not EXE,
                               reason="MOTID_EXE not set (built without the motid command)")
EXAMPLES = os.path.join(ROOT, "data", "examples")

# Keys whose values are wall-clock measurements, different in every run.
TIMES = {"wall_time_s", "design_wall_time_s", "calibration_wall_time_s", "ik_wall_time_s",
         "ik_frames_per_second", "frames_per_second", "analytic_s", "finite_difference_s",
         "speedup"}


def without_times(value):
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if k not in TIMES}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def shared(relative):
    path = os.path.join(SHARED, relative)
    if not os.path.exists(path):
        pytest.skip(f"shared data not found: {path}")
    return path


def cli(*args):
    done = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done


def cli_error(*args):
    done = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 2, (done.returncode, done.stderr)
    return done.stderr


def assert_float64(result):
    for name, array in result.arrays.items():
        assert isinstance(array, np.ndarray) and array.dtype == np.float64, name
        assert np.all(np.isfinite(array[~np.isnan(array)])), name


# A small excitation design of serial3, without shared data (tests/apps/excite_test.cc's).
EXCITE_SERIAL3 = {
    "model": "serial3",
    "parameters": {"friction": ["viscous"]},
    "trajectory": {"kind": "fourier", "duration": 4, "harmonics": 3,
                   "start_position": [0.1, 0.2, 0.3]},
    "limits": {"q_lower": -1.5, "q_upper": 1.5, "qd_max": 2, "tau_max": 80},
    "criterion": {"kind": "condition_number", "rate_hz": 10},
    "solver": {"starts": 2, "max_iterations": 25, "initial_penalty": 1.0e+4},
    "output": {"rate_hz": 50, "check_rate_hz": 100},
}


@needs_cli
def test_panda_identification_gives_the_summary_of_the_command(tmp_path):
    shared("data/ident/panda_gaz2019_GPL3/exciting_traj_torques.txt")
    config = os.path.join(EXAMPLES, "identify_panda.yaml")
    cli("identify", config, "--out", tmp_path)
    with open(tmp_path / "report.json") as f:
        theirs = json.load(f)
    ours = motid.identify(config)
    assert ours.summary == theirs  # no wall times here: every number equal
    s = ours.summary
    n, nv, r = s["training_samples"], s["model"]["nv"], s["num_base_parameters"]
    assert_float64(ours)
    assert ours.time.shape == (n,) and ours.validation_time.shape == (s["validation_samples"],)
    for name in ("q", "qd", "qdd", "tau", "predicted_tau", "residuals", "consistent_predicted_tau"):
        assert ours.arrays[name].shape == (n, nv), name
    assert ours.base_parameters.shape == ours.base_std_dev.shape == (r,)
    assert ours.parameters.shape == ours.prior_parameters.shape == (s["num_standard_parameters"],)
    assert ours.labels["joints"] == s["joints"]
    # The arrays hold what the summary's numbers were computed from.
    np.testing.assert_array_equal(ours.base_parameters, [b["value"] for b in s["base_parameters"]])
    np.testing.assert_allclose(np.sqrt(np.mean(ours.residuals ** 2, axis=0)),
                               s["rms_residual_per_joint"], rtol=1e-12)
    np.testing.assert_allclose(np.sqrt(np.mean(ours.validation_residuals ** 2, axis=0)),
                               s["validation_rms_per_joint"], rtol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(ours.residuals) / np.linalg.norm(ours.tau),
                               s["relative_error"], rtol=1e-12)
    assert ours.labels["base_parameters"] == [b["expression"] for b in s["base_parameters"]]


def test_a_dict_takes_relative_paths_from_the_working_folder_or_its_project_root(monkeypatch):
    shared("data/ident/panda_gaz2019_GPL3/exciting_traj_torques.txt")
    panda = "../shared/data/ident/panda_gaz2019_GPL3/exciting_traj_"
    config = {
        "model": "data/models/panda_mdh.urdf",
        "data": {"layout": "stacked", "time": panda + "time.txt", "q": panda + "positions.txt",
                 "qd": panda + "velocity.txt", "tau": panda + "torques.txt"},
        "processing": {"resample_hz": 1000, "time_range": [0.5, 20.5], "lowpass_hz": 10,
                       "filter_order": 4, "trim": 50, "decimate": 10},
        "parameters": {"friction": ["viscous", "coulomb", "offset"], "rotor_inertia": False,
                       "coulomb_velocity": 0.01},
        "method": "ols", "validation_fraction": 0.25, "prior_weight": 1.0e-6,
    }
    from_file = motid.identify(os.path.join(EXAMPLES, "identify_panda.yaml")).summary
    monkeypatch.chdir(ROOT)
    assert motid.identify(config).summary == from_file
    monkeypatch.chdir(os.path.join(ROOT, "data"))
    assert motid.identify(dict(config, project_root="..")).summary == from_file
    with pytest.raises(ValueError, match="<config dict>:2: model: no such file .*data/data/models"):
        motid.identify(config)  # from data/, data/models/... does not exist


@needs_cli
def test_subject01_calibration_gives_the_summary_of_the_command(tmp_path):
    shared("data/mocap/opensim-gait2354-subject01/subject01_walk1.trc")
    config = os.path.join(EXAMPLES, "calibrate_subject01.yaml")
    cli("calibrate", config, "--out", tmp_path, "--frames", "12", "--no-video")
    with open(tmp_path / "summary.json") as f:
        theirs = json.load(f)
    ours = motid.calibrate(config, frames=12)
    assert set(ours.summary) == set(theirs)
    assert without_times(ours.summary) == without_times(theirs)
    s = ours.summary
    F, nv = s["frames"], ours.model.nv
    M = len(ours.labels["markers"])
    assert F == 12
    assert_float64(ours)
    assert ours.time.shape == ours.frame_rms.shape == ours.ik_cost.shape == (F,)
    assert ours.q.shape == (F, nv) and ours.marker_error.shape == (F, M)
    assert ours.parameters.shape == (s["calibration_parameters"],)
    assert len(ours.labels["coordinates"]) == nv
    # The summary's numbers from the arrays.
    e = ours.marker_error
    np.testing.assert_allclose(ours.frame_rms, np.sqrt(np.nanmean(e ** 2, axis=1)), rtol=1e-12)
    assert np.mean(ours.frame_rms) == pytest.approx(s["mean_frame_rms_m"], rel=1e-12)
    assert np.max(ours.frame_rms) == pytest.approx(s["max_frame_rms_m"], rel=1e-12)
    for m, name in enumerate(ours.labels["markers"]):
        if name in s["markers"]:
            assert np.nanmax(e[:, m]) == pytest.approx(s["markers"][name]["max_m"], rel=1e-12)
    # The calibrated model is the command's model.urdf.
    assert motid.parse_urdf(ours.model.to_urdf()).to_urdf() == \
        motid.load(tmp_path / "model.urdf").to_urdf()


@needs_cli
def test_subject01_dynamics_gives_the_summary_of_the_command(tmp_path):
    shared("data/mocap/opensim-core-id-tests/subject01.osim")
    config = os.path.join(EXAMPLES, "dynamics_subject01.yaml")
    cli("dynamics", config, "--out", tmp_path)
    with open(tmp_path / "summary.json") as f:
        theirs = json.load(f)
    ours = motid.dynamics(config)
    assert set(ours.summary) == set(theirs)
    assert without_times(ours.summary) == without_times(theirs)
    s = ours.summary
    T, nv = s["frames"], len(ours.labels["coordinates"])
    assert_float64(ours)
    assert ours.time.shape == (T,)
    for name in ("q", "qd", "qdd", "moments", "powers"):
        assert ours.arrays[name].shape == (T, nv), name
    assert ours.residual_force.shape == ours.residual_moment.shape == (T, 3)
    np.testing.assert_allclose(np.sqrt(np.mean(ours.residual_force ** 2, axis=0)),
                               s["residual_force_rms_n"], rtol=1e-12)
    np.testing.assert_allclose(ours.powers, ours.moments * ours.qd, rtol=1e-12, atol=1e-12)
    assert ours.time[0] == s["start_time_s"] and ours.time[-1] == s["end_time_s"]
    assert ours.labels["moments"][6].startswith(ours.labels["coordinates"][6])
    # The .osim the trial uses, through motid.load: OpenSim's coordinate names.
    model = motid.load(shared("data/mocap/opensim-core-id-tests/subject01.osim"))
    assert model.coordinate_names == ours.labels["coordinates"]


@needs_cli
def test_excitation_gives_the_summary_of_the_command(tmp_path):
    path = tmp_path / "excite.json"
    path.write_text(json.dumps(EXCITE_SERIAL3))
    theirs = json.loads(cli("excite", path).stdout)
    ours = motid.excite(path)
    assert set(ours.summary) == set(theirs)
    assert without_times(ours.summary) == without_times(theirs)
    s = ours.summary
    assert_float64(ours)
    K = ours.times.size
    for name in ("q", "qd", "qdd", "tau", "baseline_q", "baseline_tau"):
        assert ours.arrays[name].shape == (K, 3), name
    assert ours.parameters.shape == (s["num_trajectory_parameters"],)
    assert ours.labels["joints"] == ["joint1", "joint2", "joint3"]
    # The torques are the model's inverse dynamics along the designed motion.
    model = motid.load("serial3")
    data = model.create_data()
    for k in (0, K // 3, K - 1):
        np.testing.assert_allclose(
            motid.inverse_dynamics(model, data, ours.q[k], ours.qd[k], ours.qdd[k]), ours.tau[k],
            rtol=1e-10, atol=1e-10)
    # The designed trajectory keeps the limits it was given.
    assert np.all(np.abs(ours.q) <= 1.5 + 1e-6) and np.all(np.abs(ours.tau) <= 80 + 1e-6)
    from_dict = motid.excite(EXCITE_SERIAL3)
    assert from_dict.summary["config"] == "<config dict>"
    np.testing.assert_array_equal(from_dict.parameters, ours.parameters)


def test_progress_goes_to_the_motid_logger(caplog):
    with caplog.at_level(logging.INFO, logger="motid"):
        motid.excite(EXCITE_SERIAL3)
    lines = [r.getMessage() for r in caplog.records if r.name == "motid"]
    assert any(line.startswith("excite: start 0 stage") and "cost" in line for line in lines)


# Bad configs: per command a key it does not know, and a value out of range.
BAD = [
    ("calibrate", {"model": "data/models/gait2354.urdf", "bogus": 1}),
    ("identify", {"model": "data/models/panda_mdh.urdf", "methd": "ols"}),
    ("excite", dict(EXCITE_SERIAL3, criterion={"kind": "loudest"})),
    ("dynamics", {"model": "data/models/panda_mdh.urdf", "coordinates": "x.mot", "lowpass": 6}),
    ("identify", {"model": "data/models/absent.urdf", "data": {}}),
    ("excite", dict(EXCITE_SERIAL3, solver={"starts": -2})),
]


@needs_cli
@pytest.mark.parametrize("command,config", BAD, ids=[f"{c}{i}" for i, (c, _) in enumerate(BAD)])
def test_bad_input_raises_value_error_with_the_command_message(command, config, tmp_path,
                                                               monkeypatch):
    monkeypatch.chdir(ROOT)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(dict(config, project_root=ROOT), indent=1))
    stderr = cli_error(command, path)
    with pytest.raises(ValueError) as e:
        getattr(motid, command)(path)
    assert stderr.strip() == f"motid {command}: error: {e.value}"
    with pytest.raises(ValueError) as d:
        getattr(motid, command)(config)
    assert str(path) not in str(d.value)
    assert str(d.value) == str(e.value).replace(str(path), "<config dict>")


@pytest.mark.parametrize("command", ["calibrate", "identify", "excite", "dynamics"])
def test_missing_config_and_wrong_type(command, tmp_path):
    with pytest.raises(ValueError, match="absent.yaml"):
        getattr(motid, command)(tmp_path / "absent.yaml")
    with pytest.raises(TypeError, match="config: expected a dict or the path"):
        getattr(motid, command)(3.5)


def test_the_gil_is_released_while_the_pipeline_runs():
    shared("data/ident/panda_gaz2019_GPL3/exciting_traj_torques.txt")
    ticks, done = [0], threading.Event()

    def ticker():  # runs only while the main thread does not hold the GIL
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.0005)

    thread = threading.Thread(target=ticker)
    thread.start()
    start = time.perf_counter()
    try:
        motid.identify(os.path.join(EXAMPLES, "identify_panda.yaml"))
    finally:
        done.set()
        thread.join()
    elapsed = time.perf_counter() - start
    # Holding the GIL, the ticker would run only at the few progress lines.
    assert ticks[0] > 0.1 * elapsed / 0.0005 and ticks[0] > 50, (ticks[0], elapsed)
