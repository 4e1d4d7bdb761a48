"""Bad arguments raise ValueError (or TypeError for what is no array) naming the argument and the
expected shape; motid's own errors keep the library's message."""
import os

import numpy as np
import pytest

import motid

DATA_DIR = os.path.join(os.environ.get("MOTID_SOURCE_DIR", os.path.join(os.path.dirname(__file__),
                                                                        "..", "..")), "data")


@pytest.fixture
def chain():
    model = motid.serial_chain(4)
    return model, model.create_data(), np.zeros(4)


@pytest.mark.parametrize("bad", [np.zeros(3), np.zeros(5), np.zeros((4, 1)), np.zeros(0), 1.0])
@pytest.mark.parametrize("position", [2, 3, 4])
def test_state_shapes(chain, bad, position):
    model, data, z = chain
    args = [model, data, z, z, z]
    args[position] = bad
    name = ["q", "qd", "qdd"][position - 2]
    with pytest.raises(ValueError, match=rf"^{name}: expected shape \(4,\), got "):
        motid.inverse_dynamics(*args)
    with pytest.raises(ValueError, match=rf"^{name}: expected shape \(4,\)"):
        motid.torque_jacobian(*args)


def test_other_dtypes_are_converted_and_non_numbers_rejected(chain):
    model, data, z = chain
    tau = motid.inverse_dynamics(model, data, z, z, z)
    np.testing.assert_array_equal(motid.inverse_dynamics(model, data, [0, 0, 0, 0], np.zeros(4, np.int32),
                                                         np.zeros(8)[::2]), tau)
    with pytest.raises(TypeError):
        motid.inverse_dynamics(model, data, "abcd", z, z)
    with pytest.raises(TypeError):
        motid.inverse_dynamics(model, None, z, z, z)


@pytest.mark.parametrize("out,match", [
    (np.empty(3), r"out: expected shape \(4,\), got \(3,\)"),
    (np.empty(4, np.float32), r"out: expected a float64 array of shape \(4,\), got dtype float32"),
    (np.empty(8)[::2], r"out: expected a contiguous array"),
])
def test_vector_out(chain, out, match):
    model, data, z = chain
    with pytest.raises(ValueError, match=match):
        motid.inverse_dynamics(model, data, z, z, z, out=out)


def test_matrix_out(chain):
    model, data, z = chain
    with pytest.raises(ValueError, match=r"out: expected a Fortran-ordered \(order=\"F\"\) array"):
        motid.torque_jacobian(model, data, z, z, z, out=np.empty((4, 12)))
    with pytest.raises(ValueError, match=r"out: expected shape \(4, 12\), got \(12, 4\)"):
        motid.torque_jacobian(model, data, z, z, z, out=np.empty((12, 4), order="F"))
    frozen = np.empty((4, 12), order="F")
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="out: the array is read-only"):
        motid.torque_jacobian(model, data, z, z, z, out=frozen)
    out = np.empty((4, 12), order="F")
    assert motid.torque_jacobian(model, data, z, z, z, out=out) is out
    motid.compute_jacobian_terms(model, data, z, z, z)
    with pytest.raises(ValueError, match=r"out: expected shape \(18, 12\)"):
        motid.link_motion_jacobian(model, data, 0, out=out)


def test_data_of_another_model(chain):
    model, _, z = chain
    other = motid.serial_chain(4).create_data()
    with pytest.raises(ValueError, match="data: created by another model"):
        motid.inverse_dynamics(model, other, z, z, z)


def test_links(chain):
    model, data, z = chain
    motid.compute_jacobian_terms(model, data, z, z, z)
    np.testing.assert_array_equal(motid.link_force_jacobian(model, data, -1),
                                  motid.link_force_jacobian(model, data, model.link_names[-1]))
    with pytest.raises(ValueError, match="link: index 4 out of range for 4 links"):
        motid.link_force_jacobian(model, data, 4)
    with pytest.raises(ValueError, match="link: no link named 'hand'"):
        motid.link_force_jacobian(model, data, "hand")
    with pytest.raises(ValueError, match="joint: no joint named 'hand'"):
        model.joint_index("hand")
    with pytest.raises(ValueError, match="qd, qdd: give both or neither"):
        motid.forward_kinematics(model, data, z, z)


def test_bad_urdf_names_the_file_and_line(tmp_path):
    path = tmp_path / "broken.urdf"
    path.write_text('<robot name="r">\n<link name="a"/>\n<joint name="j" type="revolute">\n'
                    '<parent link="a"/><child link="missing"/></joint>\n</robot>\n')
    with pytest.raises(ValueError, match="broken.urdf"):
        motid.load(path)
    with pytest.raises(ValueError, match="cannot open"):
        motid.load(tmp_path / "absent.urdf")
    with pytest.raises(ValueError, match="model.osim: cannot open"):
        motid.load(tmp_path / "model.osim")
    broken = tmp_path / "broken.osim"
    broken.write_text('<OpenSimDocument Version="40000">\n<Model name="m">\n</OpenSimDocument>\n')
    with pytest.raises(ValueError, match="broken.osim"):
        motid.load(broken)
    with pytest.raises(ValueError, match="model.sdf"):
        motid.load(tmp_path / "model.sdf")


def test_bundled_urdf_loads():
    model = motid.load(os.path.join(DATA_DIR, "models", "panda_mdh.urdf"))
    assert model.nv == 7
    assert np.all(model.lower_limits < model.upper_limits)
    again = motid.parse_urdf(model.to_urdf())
    z = np.linspace(-0.5, 0.5, 7)
    np.testing.assert_allclose(motid.inverse_dynamics(again, again.create_data(), z, z, z),
                               motid.inverse_dynamics(model, model.create_data(), z, z, z),
                               rtol=1e-12, atol=1e-12)
