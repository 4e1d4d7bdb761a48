"""The bindings give the numbers of the motid command (the same C++ code through its CLI, whose JSON
holds shortest round-trip numbers). MOTID_EXE names the command; ctest sets it when the apps are
built."""
import json
import os
import subprocess

import numpy as np
import pytest

import motid
from conftest import random_state

EXE = os.environ.get("MOTID_EXE")
pytestmark = pytest.mark.skipif(not EXE, reason="MOTID_EXE not set (built without the motid command)")


def run(*args):
    done = subprocess.run([EXE, *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def state_args(q, qd, qdd):
    return ["--q", ",".join(map(repr, q)), "--qd", ",".join(map(repr, qd)),
            "--qdd", ",".join(map(repr, qdd))]


@pytest.mark.parametrize("spec", ["humanoid", "serial25", "random:9:4"])
def test_inverse_dynamics_and_torque_jacobian_equal_the_cli(spec):
    model = motid.load(spec)
    q, qd, qdd = (np.round(x, 6) for x in random_state(model, 21))
    data = model.create_data()
    tau = motid.inverse_dynamics(model, data, q, qd, qdd)
    report = run("eval", "--model", spec, "--format", "json", *state_args(q, qd, qdd))
    np.testing.assert_allclose(tau, report["tau"], rtol=1e-14, atol=1e-13)
    motid.forward_kinematics(model, data, q)
    for link in report["links"]:
        np.testing.assert_allclose(data.pose(link["name"])[:3, 3], link["position"], atol=1e-14)
    J = motid.torque_jacobian(model, data, q, qd, qdd)
    cli = run("jacobian", "--model", spec, "--format", "json", *state_args(q, qd, qdd))
    np.testing.assert_allclose(J, np.array(cli["matrix"]), rtol=1e-14, atol=1e-12)


@pytest.mark.parametrize("of,getter", [("link-motion", motid.link_motion_jacobian),
                                       ("link-force", motid.link_force_jacobian),
                                       ("joint-force", motid.joint_force_jacobian),
                                       ("torque-row", motid.torque_jacobian_rows)])
def test_read_outs_equal_the_cli(of, getter):
    model = motid.load("humanoid")
    q, qd, qdd = (np.round(x, 6) for x in random_state(model, 22))
    link = model.link_names[7]
    data = model.create_data()
    # The command reads link motion from the terms of kinematics (true accelerations).
    motid.compute_jacobian_terms(model, data, q, qd, qdd, dynamics=of != "link-motion")
    for tangent, wrt in ((False, "coordinates"), (True, "tangent")):
        ours = getter(model, data, link, tangent=tangent)
        cli = run("jacobian", "--model", "humanoid", "--of", of, "--link", link, "--wrt", wrt,
                  "--format", "json", *state_args(q, qd, qdd))
        np.testing.assert_allclose(ours, np.array(cli["matrix"]), rtol=1e-14, atol=1e-12)


@pytest.mark.parametrize("spec", ["serialX", "serial0", "random:3", "random:3:-1", "robot7"])
def test_bad_model_names_have_the_cli_message(spec):
    done = subprocess.run([EXE, "eval", "--model", spec], capture_output=True, text=True)
    assert done.returncode == 2
    with pytest.raises(ValueError) as e:
        motid.load(spec)
    assert str(e.value).startswith("model: ")
    assert done.stderr.strip() == "motid eval: error: --model: " + str(e.value)[len("model: "):]
