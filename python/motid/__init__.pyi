# Type stub of the motid package (the _motid bindings and the pure-Python load()). Shapes use
# nv = model.nv; matrices returned or passed as out= are Fortran-ordered float64 arrays.
from os import PathLike
from typing import Any, Iterable, Mapping, Optional, Union

import numpy as np
import numpy.typing as npt

__version__: str
PARAMETERS_PER_LINK: int

ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.float64]
LinkArg = Union[int, str]

class Model:
    """A constant kinematic tree; create its workspace with create_data()."""
    @property
    def name(self) -> str: ...
    @property
    def nv(self) -> int: ...
    @property
    def nq(self) -> int: ...
    @property
    def num_links(self) -> int: ...
    @property
    def is_chain(self) -> bool: ...
    @property
    def gravity(self) -> Array:
        """(3,) [m/s^2], world frame."""
    @property
    def coordinate_names(self) -> list[str]:
        """nv names in q order: a .osim file's coordinates, else joint (or joint[k]) names."""
    @property
    def link_names(self) -> list[str]: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[str]: ...
    @property
    def parents(self) -> list[int]: ...
    @property
    def idx_v(self) -> list[int]: ...
    @property
    def nv_per_link(self) -> list[int]: ...
    @property
    def lower_limits(self) -> Array: ...
    @property
    def upper_limits(self) -> Array: ...
    @property
    def velocity_limits(self) -> Array: ...
    @property
    def effort_limits(self) -> Array: ...
    def link_index(self, link: LinkArg) -> int: ...
    def joint_index(self, name: str) -> int: ...
    def with_gravity(self, g: ArrayLike) -> Model: ...
    def create_data(self) -> Data: ...
    def to_urdf(self) -> str: ...

class Data:
    """The workspace of one Model: quantities of the last computation, link frames."""
    @property
    def tau(self) -> Array:
        """(nv,) torques of the last inverse_dynamics (a copy)."""
    @property
    def model(self) -> Model: ...
    def pose(self, link: LinkArg) -> Array:
        """(4, 4) homogeneous transform of the link frame in the world [m]."""
    def velocity(self, link: LinkArg) -> Array:
        """(6,) body twist v_i = [v; omega] (Eq. 7) [m/s, rad/s]."""
    def acceleration(self, link: LinkArg) -> Array:
        """(6,) vdot_i [m/s^2, rad/s^2]."""
    def link_force(self, link: LinkArg) -> Array:
        """(6,) inertial force f_i (Eq. 13) [N, N m]."""
    def joint_force(self, link: LinkArg) -> Array:
        """(6,) joint constraint force f_i^{p(i)} (Eq. 38) [N, N m]."""

def load(spec: Union[str, PathLike[str]], *, floating_base: bool = False,
         package_paths: Iterable[str] = ()) -> Model:
    """A .urdf or .osim file (motid::LoadModel) or a built-in model: humanoid, spherical5,
    serialN, random:N:SEED."""
def read_urdf(path: str, floating_base: bool = False, package_paths: list[str] = ...) -> Model: ...
def parse_urdf(xml: str, display_name: str = "<string>", floating_base: bool = False) -> Model: ...
def humanoid() -> Model: ...
def serial_chain(n: int, seed: int = 0) -> Model: ...
def spherical5_arm() -> Model: ...
def random_tree(n: int, seed: int, free_base: bool = False, allow_spherical: bool = True,
                allow_prismatic: bool = True, allow_fixed: bool = False,
                branch_probability: float = 0.3) -> Model: ...
def kinetic_energy(model: Model, data: Data) -> float: ...

def forward_kinematics(model: Model, data: Data, q: ArrayLike, qd: Optional[ArrayLike] = None,
                       qdd: Optional[ArrayLike] = None) -> None:
    """Poses (and twists, accelerations: Eqs. 44, 46, 48); q, qd, qdd (nv,)."""
def inverse_dynamics(model: Model, data: Data, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                     out: Optional[Array] = None) -> Array:
    """tau (nv,) [N m or N] (Eqs. 13, 38, 39), gravity included."""
def compute_jacobian_terms(model: Model, data: Data, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                           dynamics: bool = True) -> None:
    """The O(N) pass that the Jacobian read-outs need."""
def link_motion_jacobian(model: Model, data: Data, link: LinkArg, tangent: bool = False,
                         out: Optional[Array] = None) -> Array:
    """J_j (18, 3nv) of Eq. 51, rows [dalpha; dv; dvdot]."""
def link_force_jacobian(model: Model, data: Data, link: LinkArg, tangent: bool = False,
                        out: Optional[Array] = None) -> Array:
    """L_j (6, 3nv) of Eqs. 60, 64."""
def joint_force_jacobian(model: Model, data: Data, link: LinkArg, tangent: bool = False,
                         out: Optional[Array] = None) -> Array:
    """N_j (6, 3nv) of Eqs. 66, 78."""
def torque_jacobian_rows(model: Model, data: Data, link: LinkArg, tangent: bool = False,
                         out: Optional[Array] = None) -> Array:
    """(n_j, 3nv) rows of dtau/dx of the link's joint (Eq. 78)."""
def torque_jacobian(model: Model, data: Data, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
                    tangent: bool = False, out: Optional[Array] = None) -> Array:
    """dtau/dx (nv, 3nv), columns [q | qd | qdd] or [theta | psi | psidot]."""
def torque_jacobian_transpose_product(model: Model, data: Data, g: ArrayLike,
                                      tangent: bool = False,
                                      out: Optional[Array] = None) -> Array:
    """g^T dtau/dx (3nv,) in O(N)."""

class Regressor:
    """Workspace of regressor() for one model and set of joint terms."""
    def __init__(self, model: Model, viscous_friction: bool = False,
                 coulomb_friction: bool = False, friction_offset: bool = False,
                 rotor_inertia: bool = False, coulomb_velocity: float = 0.01) -> None: ...
    @property
    def num_columns(self) -> int: ...
    @property
    def column_names(self) -> list[str]: ...
    def standard_parameters(self, joint_terms: Optional[ArrayLike] = None) -> Array: ...

def regressor(model: Model, regressor: Regressor, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike,
              out: Optional[Array] = None) -> Array:
    """Y (nv, num_columns) with tau = Y phi."""
def model_with_parameters(model: Model, phi: ArrayLike) -> Model: ...

class JointTrajectory:
    """dof coordinates on [t_start, t_end], affine in num_parameters parameters (Eq. 2)."""
    @property
    def dof(self) -> int: ...
    @property
    def num_parameters(self) -> int: ...
    @property
    def parameters_per_joint(self) -> int: ...
    @property
    def support_width(self) -> int: ...
    @property
    def t_start(self) -> float: ...
    @property
    def t_end(self) -> float: ...
    def evaluate(self, params: ArrayLike, t: float) -> tuple[Array, Array, Array]: ...
    def sample(self, params: ArrayLike, times: ArrayLike) -> tuple[Array, Array, Array]: ...
    def jacobian(self, t: float) -> Array:
        """dx/da (3 dof, num_parameters), rows [q; qd; qdd]."""
    def fit_positions(self, times: ArrayLike, q_samples: ArrayLike) -> Array: ...

class BSplineTrajectory(JointTrajectory):
    def __init__(self, dof: int, degree: int = 4, num_bases: int = 24, spacing: float = 0.1,
                 t_start: float = 0.0, start: str = "free", end: str = "free",
                 start_position: Optional[ArrayLike] = None,
                 end_position: Optional[ArrayLike] = None) -> None: ...
    @property
    def degree(self) -> int: ...
    @property
    def num_bases(self) -> int: ...
    @property
    def spacing(self) -> float: ...
    def coefficients(self, params: ArrayLike) -> Array: ...
    def parameters_from_coefficients(self, coefficients: ArrayLike) -> Array: ...

class FourierTrajectory(JointTrajectory):
    def __init__(self, dof: int, num_harmonics: int = 5, base_frequency: float = ...,
                 t_start: float = 0.0, t_end: float = 10.0, rest_at_ends: bool = False,
                 start_position: Optional[ArrayLike] = None) -> None: ...
    @property
    def num_harmonics(self) -> int: ...
    @property
    def base_frequency(self) -> float: ...
    @property
    def rest_at_ends(self) -> bool: ...
    @property
    def periodic_span(self) -> bool: ...
    @property
    def null_space_basis(self) -> Array: ...
    def coefficients(self, params: ArrayLike) -> Array: ...
    def parameters_from_coefficients(self, coefficients: ArrayLike) -> Array: ...

def bspline_num_bases(degree: int, t_start: float, t_end: float, spacing: float) -> int: ...

class Result:
    """A pipeline's outcome: summary (the command's summary as a dict), arrays (dict of NumPy
    float64 arrays) and labels (dict of name lists); entries of arrays and labels are also
    attributes."""
    summary: dict[str, Any]
    arrays: dict[str, Array]
    labels: dict[str, list[str]]
    model: Model  # calibrate: the calibrated skeleton
    def __getattr__(self, name: str) -> Any: ...

Config = Union[Mapping[str, Any], str, PathLike[str]]

def optimize(config: Config) -> Result:
    """The motion optimization of `motid optimize`, from the same config (dict or YAML path)."""
def calibrate(config: Config, *, frames: int = 0, threads: int = 0) -> Result:
    """`motid calibrate`: summary.json's numbers; arrays time (F,), q (F, nv), marker_error
    (F, M) [m], frame_rms, frame_max, ik_cost (F,), parameters, nominal_parameters (P,); labels
    coordinates, markers, parameters; model, the calibrated skeleton."""
def identify(config: Config) -> Result:
    """`motid identify`: report.json's numbers; arrays time (n,), q, qd, qdd, tau, predicted_tau,
    residuals, consistent_predicted_tau (n, nv) (and validation_*), base_parameters,
    base_std_dev (r,), parameters, prior_parameters (p,); labels joints, base_parameters,
    parameters."""
def excite(config: Config) -> Result:
    """`motid excite`: the report's numbers; arrays times (K,), q, qd, qdd, tau (K, nv) and
    baseline_*, parameters, baseline_parameters; labels joints, limits."""
def dynamics(config: Config) -> Result:
    """`motid dynamics` (a YAML config or an OpenSim setup .xml): summary.json's numbers; arrays
    time (T,), q, qd, qdd, moments, powers (T, nv), residual_force, residual_moment (T, 3);
    labels coordinates, moments."""
