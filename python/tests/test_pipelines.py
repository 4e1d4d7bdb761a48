"""motid.optimize against the motid command on the same config: the same numbers, the same
messages; a dict config as a YAML file; the result arrays against the library's own quantities."""
import json
import logging
import os
import subprocess

import numpy as np
import pytest

import motid

EXE = os.environ.get("MOTID_EXE")


def link3_position(q):
    model = motid.load("serial3")
    data = model.create_data()
    motid.forward_kinematics(model, data, q)
    return data.pose("link3")[:3, 3]


# The origin of serial3's last link from rest at q = 0 to where q = GOAL puts it, at 1 s, with a
# torque limit and a small effort cost.
GOAL = [0.5, 0.6, 0.0]
TARGET = link3_position(GOAL).tolist()
CONFIG = {
    "model": "serial3",
    "trajectory": {"degree": 4, "num_bases": 14, "spacing": 0.1, "start": "clamped",
                   "end": "clamped", "free_end_position": True},
    "grid": {"step": 0.01},
    "terms": [
        {"name": "reach", "quantity": "point_position", "link": "link3",
         "target": TARGET, "time": 1.0, "weight": 1000},
        {"name": "tau", "quantity": "joint_torque", "joints": ["joint1", "joint2", "joint3"],
         "limit": 5.0, "weight": 0.04},
        {"name": "effort", "quantity": "joint_torque", "joints": ["joint1", "joint2", "joint3"],
         "weight": 1e-3},
    ],
    "solver": {"target_tolerance": 0.001, "progress_every": 50, "final": {"max_iterations": 300}},
}


@pytest.fixture(scope="module")
def result():
    return motid.optimize(CONFIG)


def test_result_arrays(result):
    model = motid.load("serial3")
    K = result.times.size
    assert result.q.shape == result.qd.shape == result.qdd.shape == result.tau.shape == (K, 3)
    assert result.summary["config"] == "<config dict>"
    assert result.summary["model"] == "serial3" and result.summary["iterations"] > 0
    reach = next(t for t in result.summary["terms"] if t["name"] == "reach")
    assert reach["kind"] == "target" and reach["max_violation"] < 1e-3
    # The torques are the inverse dynamics of the sampled motion.
    data = model.create_data()
    for k in (0, K // 2, K - 1):
        np.testing.assert_allclose(
            motid.inverse_dynamics(model, data, result.q[k], result.qd[k], result.qdd[k]),
            result.tau[k], rtol=1e-12, atol=1e-12)
    # The tip reaches the target at t = 1 s, starting at rest.
    k1 = int(np.argmin(np.abs(result.times - 1.0)))
    np.testing.assert_allclose(link3_position(result.q[k1]), TARGET, atol=1e-3)
    np.testing.assert_allclose(result.qd[0], 0.0, atol=1e-9)


@pytest.mark.skipif(not EXE, reason="MOTID_EXE not set (built without the motid command)")
def test_same_numbers_as_the_command(result, tmp_path):
    path = tmp_path / "optimize.json"
    path.write_text(json.dumps(CONFIG))
    done = subprocess.run([EXE, "optimize", str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    cli = json.loads(done.stdout)
    assert cli["iterations"] == result.summary["iterations"]
    assert cli["cost"] == pytest.approx(result.summary["cost"], rel=1e-12)
    for ours, theirs in zip(result.summary["terms"], cli["terms"]):
        assert ours["name"] == theirs["name"]
        assert ours["max_violation"] == pytest.approx(theirs["max_violation"], rel=1e-9, abs=1e-12)
    from_file = motid.optimize(path)
    assert from_file.summary["config"] == str(path)
    np.testing.assert_array_equal(from_file.tau, result.tau)


@pytest.mark.skipif(not EXE, reason="MOTID_EXE not set (built without the motid command)")
def test_bad_config_has_the_command_message(tmp_path):
    bad = dict(CONFIG, grid={"step": -1})
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad, indent=1))
    done = subprocess.run([EXE, "optimize", str(path)], capture_output=True, text=True)
    assert done.returncode == 2
    with pytest.raises(ValueError) as e:
        motid.optimize(path)
    assert str(e.value) in done.stderr
    with pytest.raises(ValueError, match="<config dict>"):
        motid.optimize(bad)
    with pytest.raises(TypeError, match="config: expected a dict or the path"):
        motid.optimize(42)


def test_progress_is_logged(caplog):
    with caplog.at_level(logging.INFO, logger="motid"):
        motid.optimize(CONFIG)
    lines = [r.getMessage() for r in caplog.records if r.name == "motid"]
    assert any(line.startswith("optimize: solve 1/1") for line in lines)
    assert any("iteration" in line for line in lines)
