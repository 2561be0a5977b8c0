"""Type stubs of the stiction package (the native module re-exported)."""

from typing import Any, Literal, Mapping

from typing_extensions import Self

import numpy as np
import numpy.typing as npt

Config = Mapping[str, Any]
"""A configuration dict: the Rust crates' file keys, SI units in the names."""

FloatArray = npt.NDArray[np.float64]

class StictionError(ValueError):
    """Anything the stiction crates reject."""

class ConfigError(StictionError):
    """An invalid configuration parameter, with Rust's message."""

    parameter: str | None
    """The parameter's name as in Rust (`coulomb`, `period`, ...)."""

class KinematicsError(StictionError):
    """A pose out of reach, or forward kinematics that did not converge."""

class _Friction:
    def __init__(self, config: Config | None = None, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]:
        """The configuration as in a file."""
    def static_map(self, velocity: npt.ArrayLike) -> FloatArray:
        """Friction force (N) at each velocity (m/s), same shape, nothing else applied."""
    def __eq__(self, other: object) -> bool: ...
    def __reduce__(self) -> tuple[type[Self], tuple[dict[str, Any]]]: ...

class Coulomb(_Friction):
    """Coulomb plus viscous: `coulomb_n` (N), `viscous_n_s_per_m` (N s/m)."""

class Stribeck(_Friction):
    """`coulomb_n`, `stiction_n` (N), `stribeck_velocity_m_s` (m/s), `exponent`,
    `viscous_n_s_per_m` (N s/m)."""

class Karnopp(_Friction):
    """`map` (a Stribeck configuration), `band_m_s` (m/s)."""

class LuGre(_Friction):
    """`coulomb_n`, `stiction_n` (N), `stribeck_velocity_m_s` (m/s), `stiffness_n_per_m` (N/m),
    `damping_n_s_per_m`, `viscous_n_s_per_m` (N s/m), optional `damping_cutoff_m_s` (m/s).
    Its static map is the steady-state force."""

Friction = Coulomb | Stribeck | Karnopp | LuGre

def pid_config(kp: float, ki: float, kd: float) -> dict[str, Any]:
    """`PidConfig::new(kp, ki, kd)` as a dict: gains in A/m, A/(m s), A s/m."""

class Pid:
    """The conventional PID, from a PID configuration (see `pid_config`); the base of
    `ReversedPid`."""

    def __init__(self, config: Config | None = None, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    def step(
        self,
        reference_position: float,
        reference_velocity: float,
        position: float,
        velocity: float,
        period: float,
        reference_acceleration: float = 0.0,
    ) -> dict[str, float]:
        """One period: references (m, m/s, m/s²), measurement (m, m/s), period (s); the
        command and its terms (A)."""
    @property
    def integral(self) -> float:
        """The integrator's state (A)."""
    def reset(self) -> None: ...

class ReversedPid(Pid):
    """The reversed-integral PID: the integrator's output changes sign at each reversal. A
    `Pid`: `step`, `integral` and `reset` are the PID's."""

    def __init__(
        self,
        config: Config,
        velocity: Literal["command", "measured"] = "command",
        hysteresis_m_s: float = 0.0,
    ) -> None: ...
    def to_dict(self) -> dict[str, Any]:
        """`config`, `velocity`, `hysteresis_m_s`: `ReversedPid(**d)` rebuilds it."""

def simulate(
    controller: Pid | ReversedPid,
    friction: Friction,
    actuator: Config,
    reference_position: npt.ArrayLike,
    reference_velocity: npt.ArrayLike | None = None,
    reference_acceleration: npt.ArrayLike | None = None,
    sensing: Config | None = None,
) -> dict[str, FloatArray]:
    """One axis in closed loop, run in Rust; the references one sample per control period (m,
    m/s, m/s²). Returns the record's columns: `time_s`, `reference_m`,
    `reference_velocity_m_s`, `measured_m`, `velocity_estimate_m_s`, `position_m`,
    `velocity_m_s`, `command_a`, `current_a`, `proportional_a`, `integral_a`, `derivative_a`,
    `feedforward_a`, `friction_n`."""

Method = Literal[
    "pid",
    "reversed-integral",
    "slotine-li",
    "friction-feedforward",
    "disturbance-observer",
    "lugre-observer",
    "dither",
]

def circle(method: Method = "reversed-integral") -> dict[str, Any]:
    """The paper's circle under one method: radial and tracking errors (m), peak angles (deg),
    forward-kinematics failures and travel (m)."""

def compare() -> dict[str, Any]:
    """PID against reversed integral on the paper's circle: both runs, `ratio` and
    `paper_ratio` (`max`, `rms`)."""

def estimate(coulomb_n: float = 0.4) -> dict[str, Any]:
    """The paper's Fig. 2: `K_t u_I` of the PID's integrator under a 1 Hz sine, at Coulomb level
    `coulomb_n` (N): `time_s`, `command_m`, `estimate_n` (arrays), `before_reversals` (list of
    (s, N)), `worst_relative_error` after the 1 s ramp-in."""

class ThreePrps:
    """The paper's 3-PRPS manipulator (the paper's geometry by default)."""

    def __init__(self, config: Config | None = None, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    def inverse(self, poses: npt.ArrayLike) -> FloatArray:
        """Joints (m, shape (n, 6): three carriages, three vertical strokes) of poses (shape
        (n, 6): x, y, z in m, roll, pitch, yaw in rad)."""
    def home(self) -> tuple[float, float, float, float, float, float]:
        """The home pose: x, y, z (m), roll, pitch, yaw (rad)."""
