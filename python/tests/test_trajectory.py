"""B-spline and Fourier trajectories: closed forms, time derivatives and parameter Jacobians."""
import numpy as np
import pytest

import motid


def check_affine_and_derivatives(traj, params, times):
    dof = traj.dof
    zero = np.zeros(traj.num_parameters)
    for t in times:
        q, qd, qdd = traj.evaluate(params, t)
        x = np.concatenate([q, qd, qdd])
        x0 = np.concatenate(traj.evaluate(zero, t))
        J = traj.jacobian(t)
        assert J.shape == (3 * dof, traj.num_parameters)
        np.testing.assert_allclose(J @ params + x0, x, rtol=1e-12, atol=1e-12)
        h = 1e-5
        if traj.t_start + h <= t <= traj.t_end - h:
            qp, qdp, _ = traj.evaluate(params, t + h)
            qm, qdm, _ = traj.evaluate(params, t - h)
            np.testing.assert_allclose((qp - qm) / (2 * h), qd, rtol=1e-6, atol=1e-6)
            np.testing.assert_allclose((qdp - qdm) / (2 * h), qdd, rtol=1e-6, atol=1e-5)


def test_bspline_clamped_ends_and_derivatives():
    dof = 3
    start, end = np.array([0.1, -0.2, 0.3]), np.array([1.0, 0.5, -0.4])
    traj = motid.BSplineTrajectory(dof, start="clamped", end="clamped", start_position=start,
                                   end_position=end)
    assert (traj.degree, traj.num_bases, traj.t_start) == (4, 24, 0.0)
    assert traj.t_end == pytest.approx(2.0)
    assert traj.parameters_per_joint == 24 - 6
    params = np.random.default_rng(1).uniform(-1, 1, traj.num_parameters)
    q0, qd0, qdd0 = traj.evaluate(params, traj.t_start)
    q1, qd1, qdd1 = traj.evaluate(params, traj.t_end)
    np.testing.assert_allclose(q0, start, atol=1e-12)
    np.testing.assert_allclose(q1, end, atol=1e-12)
    np.testing.assert_allclose(np.concatenate([qd0, qdd0, qd1, qdd1]), 0.0, atol=1e-9)
    check_affine_and_derivatives(traj, params, np.linspace(0.0, 2.0, 13))
    c = traj.coefficients(params)
    assert c.shape == (dof, 24)
    np.testing.assert_allclose(traj.parameters_from_coefficients(c), params, atol=1e-12)


def test_fourier_closed_form():
    L, wf, t0 = 3, 2 * np.pi / 4.0, 0.5
    traj = motid.FourierTrajectory(2, num_harmonics=L, base_frequency=wf, t_start=t0, t_end=4.5)
    assert traj.parameters_per_joint == 2 * L + 1
    params = np.random.default_rng(2).uniform(-1, 1, traj.num_parameters)
    check_affine_and_derivatives(traj, params, np.linspace(t0, 4.5, 9))
    times = np.linspace(t0, 4.5, 7)
    q, qd, qdd = traj.sample(params, times)
    assert q.shape == (7, 2)
    for j in range(2):
        q0, a, b = params[j * 7], params[j * 7 + 1:j * 7 + 1 + L], params[j * 7 + 1 + L:(j + 1) * 7]
        tau = times - t0
        l = np.arange(1, L + 1)
        s, c = np.sin(np.outer(tau, wf * l)), np.cos(np.outer(tau, wf * l))
        np.testing.assert_allclose(q[:, j], q0 + s @ (a / (wf * l)) - c @ (b / (wf * l)), atol=1e-12)
        np.testing.assert_allclose(qd[:, j], c @ a + s @ b, atol=1e-12)
        np.testing.assert_allclose(qdd[:, j], (-s * wf * l) @ a + (c * wf * l) @ b, atol=1e-12)


def test_fourier_rest_at_ends():
    start = np.array([0.2, -0.1])
    traj = motid.FourierTrajectory(2, num_harmonics=4, t_end=10.0, rest_at_ends=True,
                                   start_position=start)
    assert traj.periodic_span and traj.null_space_basis.shape == (8, traj.parameters_per_joint)
    params = np.random.default_rng(3).uniform(-1, 1, traj.num_parameters)
    q, qd, qdd = traj.sample(params, np.array([traj.t_start, traj.t_end]))
    np.testing.assert_allclose(q[0], start, atol=1e-12)
    np.testing.assert_allclose(np.concatenate([qd.ravel(), qdd.ravel()]), 0.0, atol=1e-12)


def test_fit_positions_recovers_parameters():
    traj = motid.BSplineTrajectory(2, num_bases=10, spacing=0.2)
    params = np.random.default_rng(4).uniform(-1, 1, traj.num_parameters)
    times = np.linspace(traj.t_start, traj.t_end, 40)
    q, _, _ = traj.sample(params, times)
    np.testing.assert_allclose(traj.fit_positions(times, q), params, atol=1e-10)
    with pytest.raises(ValueError, match=r"q_samples: expected shape \(40, 2\)"):
        traj.fit_positions(times, q[:, :1])


def test_trajectory_errors():
    with pytest.raises(ValueError, match="start"):
        motid.BSplineTrajectory(2, start="fixed")
    with pytest.raises(ValueError):
        motid.BSplineTrajectory(2, start="clamped")  # no start_position
    with pytest.raises(ValueError, match=r"start_position: expected shape \(2,\)"):
        motid.BSplineTrajectory(2, start="clamped", start_position=[0.0])
    with pytest.raises(ValueError):
        motid.FourierTrajectory(1, num_harmonics=0)
    traj = motid.BSplineTrajectory(1)
    with pytest.raises(ValueError):
        traj.evaluate(np.zeros(traj.num_parameters), 5.0)
    with pytest.raises(ValueError, match=r"params: expected shape \(24,\)"):
        traj.evaluate(np.zeros(3), 0.5)
    assert motid.bspline_num_bases(4, 0.0, 2.0, 0.1) == 24
