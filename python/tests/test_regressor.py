"""The inertial-parameter regressor: Y phi equals inverse dynamics, joint terms add their forms."""
import numpy as np
import pytest

import motid
from conftest import random_state


def test_regressor_times_parameters_is_inverse_dynamics(model):
    reg = motid.Regressor(model)
    data = model.create_data()
    phi = reg.standard_parameters()
    assert reg.num_columns == motid.PARAMETERS_PER_LINK * model.num_links == phi.size
    assert reg.column_names[:2] == [model.link_names[0] + ".m", model.link_names[0] + ".mcx"]
    out = np.empty((model.nv, reg.num_columns), order="F")
    for seed in range(3):
        q, qd, qdd = random_state(model, 10 + seed)
        Y = motid.regressor(model, reg, q, qd, qdd, out=out)
        assert Y is out
        tau = motid.inverse_dynamics(model, data, q, qd, qdd)
        np.testing.assert_allclose(Y @ phi, tau, rtol=1e-10, atol=1e-10 * np.abs(tau).max())


def test_joint_terms_add_friction_and_rotor_inertia():
    model = motid.serial_chain(5, seed=2)
    eps = 0.05
    reg = motid.Regressor(model, viscous_friction=True, coulomb_friction=True,
                          friction_offset=True, rotor_inertia=True, coulomb_velocity=eps)
    n = model.nv
    assert reg.num_columns == 10 * model.num_links + 4 * n
    rng = np.random.default_rng(4)
    fv, fc, fo, ia = (rng.uniform(0.1, 1.0, n) for _ in range(4))
    terms = np.column_stack([fv, fc, fo, ia]).ravel()  # per joint [fv, fc, fo, Ia]
    phi = reg.standard_parameters(terms)
    q, qd, qdd = random_state(model, 12)
    Y = motid.regressor(model, reg, q, qd, qdd)
    tau = motid.inverse_dynamics(model, model.create_data(), q, qd, qdd)
    expected = tau + fv * qd + fc * np.tanh(qd / eps) + fo + ia * qdd
    np.testing.assert_allclose(Y @ phi, expected, rtol=1e-10, atol=1e-10)


def test_model_with_parameters_round_trips():
    model = motid.serial_chain(4, seed=1)
    reg = motid.Regressor(model)
    phi = reg.standard_parameters()
    heavier = motid.model_with_parameters(model, 2.0 * phi)
    q, qd, qdd = random_state(model, 13)
    tau = motid.inverse_dynamics(model, model.create_data(), q, qd, qdd)
    tau2 = motid.inverse_dynamics(heavier, heavier.create_data(), q, qd, qdd)
    np.testing.assert_allclose(tau2, 2.0 * tau, rtol=1e-10, atol=1e-12)
    with pytest.raises(ValueError, match="phi"):
        motid.model_with_parameters(model, phi[:5])


def test_regressor_errors():
    model = motid.serial_chain(3)
    with pytest.raises(ValueError, match="coulomb_velocity"):
        motid.Regressor(model, coulomb_friction=True, coulomb_velocity=0.0)
    reg = motid.Regressor(motid.serial_chain(3))
    q = np.zeros(3)
    with pytest.raises(ValueError, match="another model"):
        motid.regressor(model, reg, q, q, q)
    with pytest.raises(ValueError, match=r"out: expected shape \(3, 30\)"):
        motid.regressor(model, motid.Regressor(model), q, q, q, out=np.empty((3, 29), order="F"))
