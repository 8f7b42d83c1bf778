# Type stub of the knotspan package (the compiled knotspan._knotspan and the helpers in __init__.py).
from typing import Any, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

ArrayLike = Union[npt.NDArray[np.float64], Sequence[float]]

__version__: str  # "x.y.z", the version `knotspan --version` prints and every trajectory.json records

class InputError(ValueError):
    """Bad input; the message names the file and field, as the CLI prints it."""

class SimError(RuntimeError):
    """The simulator or renderer failed (OSMesa, ffmpeg, MuJoCo)."""

class OutputError(OSError):
    """An output file could not be written (disk full, file size limit, I/O error); nothing half-written stays."""

class Robot:
    """Picklable by content: the URDF, side file, SRDF and tool file travel in the pickle, with the payload."""
    def __init__(
        self, urdf: str, side: str = "", srdf: str = "", tool: str = "", payload: Sequence[float] = ()
    ) -> None:
        """The robot of a URDF, its side file (default <stem>.collision.yaml beside it), the SRDF the side file
        names (or this one), a tool file attached to it (its TCP, mass and shapes; empty: none) and the payload
        at its TCP: [mass] (kg), + [cx, cy, cz] (m, TCP frame), + [ixx, iyy, izz, ixy, ixz, iyz] (kg m^2)."""
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def urdf(self) -> str: ...
    @property
    def side(self) -> str: ...
    @property
    def srdf(self) -> str: ...
    @property
    def tool(self) -> str: ...
    @property
    def payload(self) -> list[float]:
        """[mass, cx, cy, cz, ixx, iyy, izz, ixy, ixz, iyz] of the payload at the TCP; empty: none declared."""
    def fk(self, q: ArrayLike, link: str = "", scene: Optional[Scene] = None) -> npt.NDArray[np.float64]:
        """4x4 pose of the TCP (or `link`) at q: base link frame, or the world with a scene."""
    def jacobian(self, q: ArrayLike, scene: Optional[Scene] = None) -> npt.NDArray[np.float64]:
        """6 x dof TCP Jacobian at q: linear rows, then angular rows, in fk()'s frame."""
    @property
    def lower(self) -> npt.NDArray[np.float64]: ...
    @property
    def upper(self) -> npt.NDArray[np.float64]: ...
    @property
    def velocity_limit(self) -> npt.NDArray[np.float64]: ...
    @property
    def acceleration_limit(self) -> npt.NDArray[np.float64]: ...
    @property
    def effort_limit(self) -> npt.NDArray[np.float64]: ...

class Scene:
    """Picklable by content: the YAML and every file it names (meshes, clouds, robot files) travel in the pickle."""
    def __init__(self, path: str) -> None: ...
    @staticmethod
    def from_yaml(text: str, base_dir: str = "") -> Scene:
        """A scene from a scene file's text; relative file names in it resolve against base_dir (default: the
        working directory)."""
    @property
    def name(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def robot_files(self) -> tuple[str, str, str]: ...
    @property
    def robot_tool(self) -> str: ...
    @property
    def robot_payload(self) -> list[float]: ...
    @property
    def obstacles(self) -> list[str]: ...
    @property
    def obstacle_shapes(self) -> list[dict[str, Any]]:
        """Each obstacle: name, kind and the kind's numbers (world frame, metres), bound_center, bound_radius."""

class ProblemOptions:
    """What is optimised and against which limits (planner/request/problem_options.hpp). Every assignment is
    checked: a bad value raises InputError naming the field (K for num_control) and leaves the options as they
    were. Bounds: degree 3..9, num_control up to 256, samples_per_span 1..100, finite margins. Picklable; ==
    compares every field."""
    def __init__(
        self,
        *,
        degree: int = 5,
        num_control: int = 16,
        samples_per_span: int = 10,
        safety_margin_m: float = 0.0,
        solver_limit_scale: float = 0.99,
        solver_clearance_margin_m: float = 0.0015,
        backend: str = "fast",
        robust: str = "",
    ) -> None: ...
    degree: int
    num_control: int
    samples_per_span: int
    safety_margin_m: float
    solver_limit_scale: float
    solver_clearance_margin_m: float
    backend: str  # "fast" or "fcl"
    robust: str  # the CLI's --robust spec, canonical ("" : the nominal plant)

class VerifyOptions:
    """The verifier's bounds (sim/verifier.hpp), C++ defaults except keep_series (False: Verdict.series is
    None)."""
    def __init__(
        self,
        *,
        limit_tolerance: float = 1e-3,
        penetration_tolerance: float = 0.0,
        max_tcp_tracking_error: float = 1e-3,
        max_joint_tracking_error: float = 2e-3,
        max_torque_model_error: float = 12.0,
        check_settle_phase: bool = True,
        keep_series: bool = False,
        csv_stride: int = 1,
    ) -> None: ...
    limit_tolerance: float
    penetration_tolerance: float
    max_tcp_tracking_error: float
    max_joint_tracking_error: float
    max_torque_model_error: float
    check_settle_phase: bool
    keep_series: bool
    csv_stride: int

class SimOptions:
    """How the MuJoCo model is built (sim/sim_options.hpp); offscreen sides up to 4096 pixels."""
    def __init__(
        self,
        *,
        timestep_s: float = 1e-3,
        contact_margin_m: float = 0.005,
        offscreen_width: int = 1280,
        offscreen_height: int = 720,
    ) -> None: ...
    timestep_s: float
    contact_margin_m: float
    offscreen_width: int
    offscreen_height: int

class ExecutionOptions:
    """How the plan is executed: settle time (at most 300 s), goal tolerances, the PD controller
    (sim/executor.hpp)."""
    def __init__(
        self,
        *,
        settle_time: float = 0.5,
        goal_position_tolerance: float = 1e-3,
        goal_velocity_tolerance: float = 1e-2,
        bandwidth: float = 62.83185307179586,
        damping_ratio: float = 1.0,
        feedback: bool = True,
    ) -> None: ...
    settle_time: float
    goal_position_tolerance: float
    goal_velocity_tolerance: float
    bandwidth: float
    damping_ratio: float
    feedback: bool

class Plan:
    """Picklable field by field (trajectory, verdict, statistics, record); the sqp warm start does not travel."""
    @property
    def success(self) -> bool: ...
    @property
    def success_loose(self) -> bool: ...
    @property
    def duration(self) -> float: ...
    @property
    def dof(self) -> int: ...
    @property
    def failure_reason(self) -> str: ...
    @property
    def notes(self) -> list[str]: ...
    @property
    def max_violation(self) -> float: ...
    @property
    def min_clearance(self) -> float: ...
    @property
    def timing_margin(self) -> float: ...
    @property
    def worst_margins(self) -> dict[str, float]: ...
    @property
    def worst_constraint(self) -> dict[str, Any]: ...
    @property
    def stats(self) -> dict[str, Any]: ...
    @property
    def method(self) -> str: ...
    @property
    def joint_names(self) -> list[str]: ...
    def sample(
        self, rate: float = 1000.0
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(t, q, qd, qdd) at `rate` Hz, at most 300,000 samples (InputError beyond)."""
    def to_json(self) -> str: ...
    def to_csv(self, rate: float = 1000.0) -> str:
        """The command stream as CSV (t,<joint>_q,_qd,_qdd), what `verify --csv` reads."""
    def to_ros2(self, rate: float = 100.0) -> str:
        """A trajectory_msgs/JointTrajectory as YAML (ros2 topic echo's form)."""
    def to_urscript(self, rate: float = 500.0, lookahead_time: float = 0.1, gain: float = 300.0) -> str:
        """A URScript program of servoj targets for a UR arm (6 joints)."""
    @staticmethod
    def from_json(text: str) -> Plan: ...

class Verdict:
    @property
    def passed(self) -> bool: ...
    @property
    def violations(self) -> list[dict[str, Any]]: ...
    @property
    def max_tcp_speed(self) -> float: ...
    @property
    def tcp_speed_limit(self) -> float: ...
    @property
    def max_tcp_tracking_error(self) -> float: ...
    @property
    def max_joint_tracking_error(self) -> float: ...
    @property
    def max_torque_model_error(self) -> float: ...
    @property
    def min_contact_distance(self) -> float: ...
    @property
    def max_penetration(self) -> float: ...
    @property
    def simulator_approximations(self) -> list[dict[str, Any]]: ...
    @property
    def limit_tolerance(self) -> float: ...
    @property
    def torque_model_error_bound(self) -> float: ...
    @property
    def goal_reached(self) -> bool: ...
    @property
    def joints(self) -> list[dict[str, Any]]: ...
    @property
    def steps(self) -> int: ...
    @property
    def physics_wall_s(self) -> float: ...
    @property
    def series(self) -> Optional[dict[str, npt.NDArray[np.float64]]]:
        """verify.csv's columns: t, tcp_speed, ... (n,); q, qd, qdd, q_des, tau_cmd, tau_applied, tau_ff
        (n, dof). None unless VerifyOptions.keep_series."""
    def __bool__(self) -> bool: ...

def data_path(relative: str = "") -> str: ...
def load_tasks(path: str, robot: Robot) -> list[dict[str, Any]]: ...
def clearance(robot: Robot, scene: Scene, q: ArrayLike) -> dict[str, Any]:
    """min_external_m, nearest_shape, nearest_obstacle, shapes {shape: (m, obstacle)}, self_m, self_pair at q."""
def resolved_solver(solver: str, guess: str) -> str:
    """'auto' is 'sqp' with guess 'default' and 'slsqp' with guess 'paper'."""
def plan(
    robot: Robot,
    scene: Scene,
    start: ArrayLike,
    goal: ArrayLike,
    *,
    start_qd: Optional[ArrayLike] = None,
    start_qdd: Optional[ArrayLike] = None,
    goal_qd: Optional[ArrayLike] = None,
    goal_qdd: Optional[ArrayLike] = None,
    method: str = "spdup3",
    solver: str = "auto",
    guess: str = "default",
    seed: int = 1,
    time_limit: float = 60.0,
    restarts: int = 8,
    attempt_threads: int = 1,
    coarse_control: int = 16,
    restoration: str = "auto",
    problem: ProblemOptions = ...,
    robust: str = "",
) -> Plan:
    """Time-optimal trajectory from start to goal. robust: the CLI's --robust spec (it replaces problem.robust
    when given; InputError naming robust for a bad one). time_limit (s, up to 86400) bounds the whole call; restarts up
    to 1000, attempt_threads up to 64, coarse_control 0 or 7..256 (InputError beyond, before any work). Ctrl-C
    stops the plan and raises KeyboardInterrupt within 0.2 s."""
def replan(
    robot: Robot,
    scene: Scene,
    previous: Plan,
    start: ArrayLike,
    goal: ArrayLike,
    *,
    start_qd: Optional[ArrayLike] = None,
    start_qdd: Optional[ArrayLike] = None,
    goal_qd: Optional[ArrayLike] = None,
    goal_qdd: Optional[ArrayLike] = None,
    method: str = "spdup3",
    solver: str = "auto",
    guess: str = "default",
    seed: int = 1,
    time_limit: float = 60.0,
    restarts: int = 8,
    attempt_threads: int = 1,
    coarse_control: int = 16,
    restoration: str = "auto",
    problem: ProblemOptions = ...,
    robust: str = "",
) -> Plan:
    """Warm start from `previous` (C++ replan()); plan() with the same options when that fails, both within the
    one time_limit. Ctrl-C stops it and raises KeyboardInterrupt within 0.2 s."""
def verify(
    robot: Robot,
    scene: Scene,
    plan: Plan,
    options: Optional[VerifyOptions] = None,
    *,
    sim: SimOptions = ...,
    execution: ExecutionOptions = ...,
    limit_tolerance: Optional[float] = None,
    force_model: bool = False,
) -> Verdict: ...
def verify_plant(
    robot: Robot,
    scene: Scene,
    plan: Plan,
    plant: str,
    *,
    controller: str = "torque",
    samples: int = 100,
    seed: int = 1,
    bandwidth_hz: float = 10.0,
    integral_hz: float = 0.0,
    margins: bool = True,
    tracking: str = "clearance",
    max_tcp_tracking_error: Optional[float] = None,
    threads: int = 0,
    force_model: bool = False,
) -> dict[str, Any]: ...
def render(
    robot: Robot, scene: Scene, plan: Plan, path: str = "video.mp4", *, width: int = 640, height: int = 480,
    fps: float = 30.0
) -> str: ...
def shipped_robot(name: str = "ur5e") -> Robot: ...
def shipped_scene(name: str = "kitchen") -> Scene: ...
def robot_for(scene: Scene) -> Robot: ...
def robot_in_scene(
    scene: Scene, urdf: str = "", side: str = "", srdf: str = "", tool: str = "", payload: Sequence[float] = ()
) -> Robot: ...
