"""Kinematics, inverse dynamics and the Jacobians against independent references: closed forms,
central differences and identities between the quantities."""
import numpy as np
import pytest

import motid
from conftest import central_difference, random_state

PENDULUM_URDF = """<robot name="pendulum">
  <link name="base"/>
  <link name="bob">
    <inertial><origin xyz="{l} 0 0"/><mass value="{m}"/>
      <inertia ixx="0.01" iyy="{iyy}" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="bob"/>
    <axis xyz="0 1 0"/></joint>
</robot>"""


def test_pendulum_closed_form():
    m, l, iyy, g = 2.0, 0.7, 0.03, 9.81
    model = motid.parse_urdf(PENDULUM_URDF.format(m=m, l=l, iyy=iyy), "pendulum.urdf")
    data = model.create_data()
    assert model.nv == 1 and model.joint_types == ["fixed", "revolute"]
    for q, qd, qdd in [(0.0, 0.0, 0.0), (0.4, -1.3, 2.5), (-2.1, 0.7, -0.9)]:
        tau = motid.inverse_dynamics(model, data, [q], [qd], [qdd])
        # About +y the centre of mass is at l (cos q, 0, -sin q): potential -m g l sin q.
        expected = (iyy + m * l * l) * qdd - m * g * l * np.cos(q)
        assert tau[0] == pytest.approx(expected, rel=1e-12, abs=1e-12)
        motid.forward_kinematics(model, data, [q])
        pose = data.pose("bob")
        np.testing.assert_allclose(pose[:3, :3] @ [l, 0, 0], [l * np.cos(q), 0, -l * np.sin(q)],
                                   atol=1e-14)


def test_torque_jacobian_matches_finite_differences(model):
    data = model.create_data()
    q, qd, qdd = random_state(model, 1)
    J = motid.torque_jacobian(model, data, q, qd, qdd)
    nv = model.nv
    assert J.shape == (nv, 3 * nv) and J.dtype == np.float64
    x = np.concatenate([q, qd, qdd])
    other = model.create_data()
    fd = central_difference(
        lambda x: motid.inverse_dynamics(model, other, x[:nv], x[nv:2 * nv], x[2 * nv:]), x)
    np.testing.assert_allclose(J, fd, rtol=1e-6, atol=1e-6 * max(1.0, np.abs(fd).max()))
    # In tangent variables the psidot block is the joint-space inertia matrix: symmetric.
    M = motid.torque_jacobian(model, data, q, qd, qdd, tangent=True)[:, 2 * nv:]
    np.testing.assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())


def test_torque_rows_stack_to_the_full_jacobian(model):
    data = model.create_data()
    q, qd, qdd = random_state(model, 2)
    for tangent in (False, True):
        J = motid.torque_jacobian(model, data, q, qd, qdd, tangent=tangent)
        rows = [motid.torque_jacobian_rows(model, data, i, tangent=tangent)
                for i in range(model.num_links)]
        np.testing.assert_allclose(np.vstack(rows), J, rtol=1e-12, atol=1e-10)
        g = np.random.default_rng(3).standard_normal(model.nv)
        np.testing.assert_allclose(motid.torque_jacobian_transpose_product(model, data, g,
                                                                           tangent=tangent),
                                   g @ J, rtol=1e-10, atol=1e-9)


def test_inverse_dynamics_fills_data_and_equals_tau(model):
    data = model.create_data()
    q, qd, qdd = random_state(model, 4)
    tau = motid.inverse_dynamics(model, data, q, qd, qdd)
    np.testing.assert_array_equal(tau, data.tau)
    out = np.full(model.nv, np.nan)
    assert motid.inverse_dynamics(model, data, q, qd, qdd, out=out) is out
    np.testing.assert_array_equal(out, tau)


def test_force_jacobians_match_finite_differences(model):
    nv = model.nv
    q, qd, qdd = random_state(model, 5)
    x = np.concatenate([q, qd, qdd])
    data, other = model.create_data(), model.create_data()
    motid.compute_jacobian_terms(model, data, q, qd, qdd)
    for link in (1, model.num_links - 1):
        def force(x, getter):
            motid.inverse_dynamics(model, other, x[:nv], x[nv:2 * nv], x[2 * nv:])
            return getter(link)
        L = motid.link_force_jacobian(model, data, link)
        N = motid.joint_force_jacobian(model, data, model.link_names[link])
        assert L.shape == N.shape == (6, 3 * nv)
        fd_L = central_difference(lambda x: force(x, other.link_force), x)
        fd_N = central_difference(lambda x: force(x, other.joint_force), x)
        np.testing.assert_allclose(L, fd_L, rtol=1e-6, atol=1e-6 * max(1, np.abs(fd_L).max()))
        np.testing.assert_allclose(N, fd_N, rtol=1e-6, atol=1e-6 * max(1, np.abs(fd_N).max()))


def skew_vee(S):
    return np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]]) / 2


def test_link_motion_jacobian_matches_finite_differences(model):
    nv = model.nv
    q, qd, qdd = random_state(model, 6)
    x = np.concatenate([q, qd, qdd])
    data, other = model.create_data(), model.create_data()
    motid.compute_jacobian_terms(model, data, q, qd, qdd, dynamics=False)
    motid.forward_kinematics(model, other, q, qd, qdd)
    link = model.num_links - 1
    A0 = other.pose(link)
    J = motid.link_motion_jacobian(model, data, link)
    assert J.shape == (18, 3 * nv)

    def motion(x):
        motid.forward_kinematics(model, other, x[:nv], x[nv:2 * nv], x[2 * nv:])
        A = other.pose(link)
        # dalpha: the pose variation in the link frame, [R0^T dp; vee(R0^T dR)] (Eq. 18).
        dalpha = np.concatenate([A0[:3, :3].T @ A[:3, 3], skew_vee(A0[:3, :3].T @ A[:3, :3])])
        return np.concatenate([dalpha, other.velocity(link), other.acceleration(link)])

    fd = central_difference(motion, x)
    np.testing.assert_allclose(J, fd, rtol=1e-6, atol=1e-6 * max(1, np.abs(fd).max()))


def test_kinetic_energy_is_half_qd_mass_qd(model):
    data = model.create_data()
    q, qd, qdd = random_state(model, 7)
    if "free" in model.joint_types or "spherical" in model.joint_types:
        model = motid.serial_chain(6, seed=8)  # there qd are not the tangent velocities psi
        data = model.create_data()
        q, qd, qdd = random_state(model, 7)
    J = motid.torque_jacobian(model, data, q, qd, qdd)
    motid.forward_kinematics(model, data, q, qd, qdd)
    M = J[:, 2 * model.nv:]
    assert motid.kinetic_energy(model, data) == pytest.approx(0.5 * qd @ M @ qd, rel=1e-10)


def test_jacobian_read_outs_need_terms():
    model = motid.serial_chain(3)
    data = model.create_data()
    q = np.zeros(3)
    with pytest.raises(ValueError, match="compute_jacobian_terms"):
        motid.link_motion_jacobian(model, data, 1)
    motid.compute_jacobian_terms(model, data, q, q, q, dynamics=False)
    motid.link_motion_jacobian(model, data, 1)
    with pytest.raises(ValueError, match="dynamics=True"):
        motid.torque_jacobian_rows(model, data, 1)
    motid.inverse_dynamics(model, data, q, q, q)  # overwrites the terms
    with pytest.raises(ValueError, match="compute_jacobian_terms"):
        motid.link_motion_jacobian(model, data, 1)


def test_threads_with_their_own_data_agree():
    from concurrent.futures import ThreadPoolExecutor
    model = motid.humanoid()
    states = [random_state(model, s) for s in range(16)]
    serial = [motid.torque_jacobian(model, model.create_data(), *s) for s in states]

    def work(s):
        return motid.torque_jacobian(model, model.create_data(), *s)

    with ThreadPoolExecutor(4) as pool:
        for got, want in zip(pool.map(work, states), serial):
            np.testing.assert_array_equal(got, want)
