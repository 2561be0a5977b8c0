"""Type stubs of the stiction package (the native module re-exported)."""

from collections.abc import Mapping
from typing import Any, Literal, final

from typing_extensions import Self, disjoint_base

import numpy as np
import numpy.typing as npt

__all__ = [
    "Circle",
    "Compensated",
    "ConfigError",
    "Coulomb",
    "Dahl",
    "DisturbanceObserver",
    "Dither",
    "DwellReversedPid",
    "FrictionFeedforward",
    "Gms",
    "Karnopp",
    "KinematicsError",
    "LuGre",
    "LuGreObserver",
    "Pid",
    "Polynomial",
    "Profile",
    "ReversedPid",
    "Sequence",
    "Sine",
    "SlotineLi",
    "StewartGough",
    "StictionError",
    "Stribeck",
    "Synchronized",
    "ThreePrps",
    "autotune",
    "circle",
    "compare",
    "comparison_case",
    "comparison_cases",
    "design",
    "estimate",
    "frequency_response",
    "hunting",
    "identification_experiment",
    "identify",
    "method_design",
    "methods",
    "paper_actuator",
    "pid_config",
    "real_drive",
    "simulate",
]

Config = Mapping[str, Any]
"""A configuration dict: the Rust crates' file keys, SI units in the names."""

FloatArray = npt.NDArray[np.float64]
"""The numpy arrays the package returns: float64."""

class StictionError(ValueError):
    """Anything the stiction crates reject."""

class ConfigError(StictionError):
    """An invalid configuration parameter, with Rust's message."""

    parameter: str | None
    """The parameter's name as in Rust (`coulomb`, `period`, ...)."""

class KinematicsError(StictionError):
    """A pose out of reach, or forward kinematics that did not converge."""

class _Friction:
    def __new__(cls, config: Config | None = None, **kwargs: Any) -> Self: ...
    def to_dict(self) -> dict[str, Any]:
        """The configuration as in a file."""
    def static_map(self, velocity: npt.ArrayLike) -> FloatArray:
        """Friction force (N) at each velocity (m/s), same shape, nothing else applied."""
    def __eq__(self, other: object, /) -> bool: ...
    def __reduce__(self) -> tuple[type[Self], tuple[dict[str, Any]]]: ...

@final
class Coulomb(_Friction):
    """Coulomb plus viscous: `coulomb_n` (N), `viscous_n_s_per_m` (N s/m)."""

    @staticmethod
    def paper(coulomb_n: float) -> Coulomb:
        """The plants crate's preset at `coulomb_n` (N): viscous `0.4 s/m * coulomb_n`."""

@final
class Stribeck(_Friction):
    """`coulomb_n`, `stiction_n` (N), `stribeck_velocity_m_s` (m/s), `exponent`,
    `viscous_n_s_per_m` (N s/m)."""

    @staticmethod
    def paper(coulomb_n: float) -> Stribeck:
        """The plants crate's preset at `coulomb_n` (N): stiction `1.5 coulomb_n`, Stribeck
        velocity 1 mm/s, exponent 2, viscous `0.4 s/m * coulomb_n`."""

@final
class Karnopp(_Friction):
    """`map` (a Stribeck configuration), `band_m_s` (m/s)."""

    @staticmethod
    def paper(coulomb_n: float) -> Karnopp:
        """The plants crate's preset at `coulomb_n` (N): `Stribeck.paper(coulomb_n)` in a band
        of 2 mm/s."""

@final
class Dahl(_Friction):
    """Dahl's bristle model: `coulomb_n` (N), `stiffness_n_per_m` (N/m). Its static map is the
    steady-state force, `coulomb_n` against the motion (zero at rest)."""

    @staticmethod
    def paper(coulomb_n: float) -> Dahl:
        """The plants crate's preset at `coulomb_n` (N): stiffness `coulomb_n / 10 um`, the
        presliding length of `LuGre.paper`."""

@final
class LuGre(_Friction):
    """`coulomb_n`, `stiction_n` (N), `stribeck_velocity_m_s` (m/s), `stiffness_n_per_m` (N/m),
    `damping_n_s_per_m`, `viscous_n_s_per_m` (N s/m), optional `damping_cutoff_m_s` (m/s).
    Its static map is the steady-state force."""

    @staticmethod
    def paper(coulomb_n: float) -> LuGre:
        """The plants crate's preset at `coulomb_n` (N) for the paper's 0.044 kg coil: the
        steady state of `Stribeck.paper(coulomb_n)`, stiffness `coulomb_n / 10 um`, damping
        ratio 0.5 with the coil."""

@final
class Gms(_Friction):
    """The generalized Maxwell-slip model: `coulomb_n`, `stiction_n` (N),
    `stribeck_velocity_m_s` (m/s), `exponent`, `attraction_n_per_s` (N/s), `viscous_n_s_per_m`
    (N s/m), and `elements`, a list of 1 to 8 dicts with `stiffness_n_per_m` (N/m),
    `damping_n_s_per_m` (N s/m) and `weight` (the weights sum to one). Its static map is the
    steady-state force."""

    @staticmethod
    def paper(coulomb_n: float) -> Gms:
        """The plants crate's preset at `coulomb_n` (N) for the paper's 0.044 kg coil: the
        steady state of `Stribeck.paper(coulomb_n)`, four elements whose stiffnesses sum to
        `LuGre.paper`'s (shares 0.4, 0.3, 0.2, 0.1, weights 0.1, 0.2, 0.3, 0.4), its damping
        shared alike, attraction `coulomb_n / 10 ms`."""

Friction = Coulomb | Stribeck | Karnopp | Dahl | LuGre | Gms

def pid_config(kp: float, ki: float, kd: float) -> dict[str, Any]:
    """`PidConfig::new(kp, ki, kd)` as a dict: gains in A/m, A/(m s), A s/m."""

@disjoint_base
class Pid:
    """The conventional PID, from a PID configuration (see `pid_config`), built for the period
    `period_s` (s) it is stepped at; the base of `ReversedPid`."""

    def __new__(
        cls, config: Config | None = None, *, period_s: float, **kwargs: Any
    ) -> Self: ...
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def period_s(self) -> float:
        """The period it is built for (s)."""
    def step(
        self,
        reference_position: float,
        reference_velocity: float,
        position: float,
        velocity: float,
        reference_acceleration: float = 0.0,
    ) -> dict[str, float]:
        """One period: references (m, m/s, m/s²), measurement (m, m/s); the command and its
        terms (A)."""
    @property
    def integral(self) -> float:
        """The integrator's state (A)."""
    def reset(self) -> None: ...

@final
class ReversedPid(Pid):
    """The reversed-integral PID: the integrator's output changes sign at each reversal. A
    `Pid`: `step`, `integral` and `reset` are the PID's."""

    def __new__(
        cls,
        config: Config,
        velocity: Literal["command", "measured"] = "command",
        hysteresis_m_s: float = 0.0,
        *,
        period_s: float,
    ) -> Self: ...
    def to_dict(self) -> dict[str, Any]:
        """`config`, `velocity`, `hysteresis_m_s`: `ReversedPid(**d)` rebuilds it."""

@final
class DwellReversedPid:
    """The dwell-aware reversed integral: the paper's reversed integral while the reference
    moves; while it stands still (its velocity within `standstill_band_m_s`) the integral bleeds
    with `bleed_time_constant_s` and integrates only the error beyond `in_position_band_m`, and
    the next move restarts it from the learnt friction in its direction. From its configuration
    (`pid`, `standstill_band_m_s`, optional `bleed_time_constant_s`, `in_position_band_m`,
    `initial_friction_a`; see `method_design(...)["dwell"]`), built for the period `period_s`
    (s)."""

    def __new__(
        cls, config: Config | None = None, *, period_s: float, **kwargs: Any
    ) -> Self: ...
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def period_s(self) -> float:
        """The period it is built for (s)."""
    def step(
        self,
        reference_position: float,
        reference_velocity: float,
        position: float,
        velocity: float,
        reference_acceleration: float = 0.0,
    ) -> dict[str, float]:
        """As `Pid.step`; the reference velocity tells it whether the axis stands still."""
    @property
    def integral(self) -> float:
        """The integral term (A)."""
    @property
    def learnt_a(self) -> float:
        """The friction the last move learnt, signed by its direction (A)."""
    @property
    def moving(self) -> bool:
        """Whether the reference moved at the last sample."""
    def reset(self) -> None: ...

@final
class SlotineLi:
    """The Slotine-Li adaptive friction compensation (Eqs. 2 and 8), from its configuration
    (`mass_a_s2_per_m`, `kd_a_s_per_m`, `lambda_per_s`, `gamma_a_per_m`, `initial_estimate_a`,
    `velocity`, `hysteresis_m_s`, optional `sign`, `projection_a`, `leakage_per_s`,
    `dead_zone_m_s`, `output_limits_a`; see `design(...)["slotine_li"]`), built for the period
    `period_s` (s)."""

    def __new__(
        cls, config: Config | None = None, *, period_s: float, **kwargs: Any
    ) -> Self: ...
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def period_s(self) -> float:
        """The period it is built for (s)."""
    def step(
        self,
        reference_position: float,
        reference_velocity: float,
        position: float,
        velocity: float,
        reference_acceleration: float = 0.0,
    ) -> dict[str, float]:
        """As `Pid.step`; the friction estimate times the sign is `integral`, the inertia
        feed-forward `feedforward` (A)."""
    @property
    def estimate(self) -> float:
        """The friction estimate (A)."""
    def reset(self) -> None: ...

class _Compensator:
    def __new__(cls, config: Config | None = None, **kwargs: Any) -> Self: ...
    def to_dict(self) -> dict[str, Any]:
        """The configuration as in a file."""
    def __eq__(self, other: object, /) -> bool: ...

@final
class FrictionFeedforward(_Compensator):
    """`(m x_d'' + F(v)) / K_t` (A): `friction` (`coulomb_n`, `stiction_n` in N,
    `stribeck_velocity_m_s` in m/s, `viscous_n_s_per_m` in N s/m), `mass_kg`,
    `force_constant_n_per_a`, `velocity`, `sign`."""

@final
class DisturbanceObserver(_Compensator):
    """`d / K_t` (A), `d = Q(s)(K_t u - M x'')`, `Q = g / (s + g)`: `mass_kg`,
    `force_constant_n_per_a`, `bandwidth_rad_s`, `estimate_limits_n`."""

@final
class LuGreObserver(_Compensator):
    """`F / K_t` (A) from an observed LuGre bristle state: `friction` (a map), `stiffness_n_per_m`,
    `damping_n_s_per_m`, `gain_per_s`, `velocity`, `force_constant_n_per_a`."""

@final
class Dither(_Compensator):
    """`A sin(2 pi f t + phase)` (A): `amplitude_a`, `frequency_hz`, `phase_rad`."""

Compensator = FrictionFeedforward | DisturbanceObserver | LuGreObserver | Dither

@final
class Compensated:
    """A `Pid` or `ReversedPid` plus a compensator, their sum clamped to `output_limits_a`
    (`{"min": A, "max": A}`, by default the controller's output limits), the compensator built
    for the controller's period; the compensation is reported in the `feedforward` term."""

    def __new__(
        cls,
        controller: Pid | ReversedPid,
        compensator: Compensator,
        output_limits_a: Config | None = None,
    ) -> Self: ...
    def to_dict(self) -> dict[str, Any]:
        """`controller`, `compensator` (their dicts) and `output_limits_a`."""
    @property
    def period_s(self) -> float:
        """The period it is built for, its controller's (s)."""
    def step(
        self,
        reference_position: float,
        reference_velocity: float,
        position: float,
        velocity: float,
        reference_acceleration: float = 0.0,
    ) -> dict[str, float]:
        """As `Pid.step`."""
    @property
    def compensation(self) -> float:
        """The compensator's last compensation (A)."""
    def reset(self) -> None: ...

Controller = Pid | ReversedPid | DwellReversedPid | SlotineLi | Compensated

def design(
    actuator: Config, bandwidth_rad_s: float, current_limit_a: float = ...
) -> dict[str, Any]:
    """Pole placement at `-bandwidth_rad_s` (rad/s) for the axis: `pid` (a PID configuration
    within `current_limit_a`, A), `slotine_li` (its parameters) and `warnings` (messages about the
    sampled loop; empty for a sound design)."""

def method_design(
    actuator: Config, bandwidth_rad_s: float, current_limit_a: float, friction: Friction
) -> dict[str, Any]:
    """The method comparison's configurations for the axis, nominally with `friction`: `pid`,
    `reversal_hysteresis_m_s` (m/s), `dwell`, `slotine_li`, `feedforward`, `observer`, `lugre`, `dither`."""

def simulate(
    controller: Controller,
    friction: Friction,
    actuator: Config,
    reference_position: npt.ArrayLike,
    reference_velocity: npt.ArrayLike | None = None,
    reference_acceleration: npt.ArrayLike | None = None,
    sensing: Config | None = None,
    drive: Config | None = None,
) -> dict[str, FloatArray]:
    """One axis in closed loop, run in Rust, `controller` built afresh from its configuration for
    the actuator's period (the loop's); the references one sample per control period (m,
    m/s, m/s²). Returns the record's columns: `time_s`, `reference_m`,
    `reference_velocity_m_s`, `measured_position_m`, `velocity_estimate_m_s`, `true_position_m`,
    `true_velocity_m_s`, `command_a`, `current_a`, `proportional_a`, `integral_a`, `derivative_a`,
    `feedforward_a`, `friction_n`. `drive` is the drive train (a dict as `real_drive` returns;
    by default the ideal drive)."""

def frequency_response(
    controller: Controller,
    friction: Friction,
    actuator: Config,
    frequencies_hz: npt.ArrayLike,
    amplitudes: npt.ArrayLike,
    measure: Literal["open-loop", "plant"] = "open-loop",
    sensing: Config | None = None,
    drive: Config | None = None,
) -> list[dict[str, Any]]:
    """The axis's frequency response under `controller` by a sinestream at the plant's input,
    one dict per amplitude (A): `amplitude_a`, numpy arrays `frequency_hz`, `response`
    (complex: `control.frd(r["response"], 2 * np.pi * r["frequency_hz"])`), `magnitude_db`,
    `phase_deg`, `coherence`, `distortion`, and `crossover_hz`, `phase_margin_deg` for the open
    loop (`None` without a crossing)."""

def hunting(
    controller: Controller,
    friction: Friction,
    actuator: Config,
    starts_m: list[float] | None = None,
    continuous: bool = False,
    sensing: Config | None = None,
) -> dict[str, Any]:
    """Whether the axis hunts holding a setpoint (the stick-slip limit cycle of integral action
    and stiction; `friction` a `Coulomb` or `Stribeck` map) under `controller`, from rest at each
    of `starts_m` (m off the setpoint; by default 1, 3, 10 and -2 proportional bands, which needs
    a PID), sampled at the actuator's period through `sensing`, or with `continuous=True` in
    continuous time (a `Pid`'s gains, ideal derivative). The `hunting` example's JSON: `hunts`,
    `amplitude_m`, `period_s`, `stick_fraction` (`None` where it does not hunt), `orbits` (each:
    `amplitude_m`, `center_m`, `period_s`, `stick_fraction`, `sticks_per_period`, `periodic`,
    `stable`), `undecided_runs`."""

def autotune(
    friction: Friction,
    actuator: Config,
    relay_amplitude_a: float,
    crossover_hz: float,
    phase_margin_deg: float = 45.0,
    hysteresis_m: float = 0.0,
    bias_a: float = 0.0,
    derivative_filter_s: float | None = None,
    timeout_s: float = 30.0,
    sensing: Config | None = None,
    drive: Config | None = None,
) -> dict[str, Any]:
    """A relay experiment on the simulated axis: the Coulomb friction identified from its
    oscillation, the ultimate gain and period corrected for it (`ultimate_gain_a_per_m`,
    `ultimate_period_s`; the exact frictionless loop's `..._linear`, `..._uncorrected`,
    `ultimate_gain_a_per_m_describing_function`), `coulomb_friction_a`, `plant_gain_m_per_a_s2`,
    `delay_s`, and `pid`, a PID configuration for the crossover and phase margin. A failed
    experiment raises `StictionError`."""

Method = Literal[
    "pid",
    "reversed-integral",
    "reversed-dwell",
    "slotine-li",
    "friction-feedforward",
    "disturbance-observer",
    "lugre-observer",
    "dither",
]

def real_drive() -> dict[str, Any]:
    """The comparison's `real drive` as the `drive` dict of `simulate`, `frequency_response` and
    `autotune`: `coil` (a 1.5 kHz current loop at 24 V), `transmission` (a 400 Hz resonance with
    2 % damping, the load on the sensor's side) and `cogging` (0.12 N at a 2 mm pitch); leave a
    table out for none of that element."""

def circle(method: Method = "reversed-integral") -> dict[str, Any]:
    """The paper's circle under one method: radial and tracking errors (m), peak angles (deg),
    forward-kinematics failures and travel (m)."""

def paper_actuator() -> dict[str, Any]:
    """The paper's voice-coil axis (the plants crate's `ActuatorConfig::paper`) as an actuator
    dict: 0.044 kg, 0.8 N/A, no damping, 3 A, no load, 1 ms, 10 sub-steps."""

def compare() -> dict[str, Any]:
    """PID against reversed integral on the paper's circle: both runs, `ratio` and
    `paper_ratio` (`max`, `rms`)."""

def estimate(coulomb_n: float = 0.4) -> dict[str, Any]:
    """The paper's Fig. 2: `K_t u_I` of the PID's integrator under a 1 Hz sine, at Coulomb level
    `coulomb_n` (N): `time_s`, `command_m`, `estimate_n` (arrays), `before_reversals` (list of
    (s, N)), `worst_relative_error` after the 1 s ramp-in."""

def methods() -> list[Method]:
    """The keys of the method comparison's eight single-axis methods (Rust's `Method::ALL`), in
    the order of its tables."""

def comparison_cases() -> list[dict[str, str]]:
    """The method comparison's 256 cases: dicts of `path`, `friction`, `condition`, `method`."""

def comparison_case(path: str, friction: str, condition: str, method: str) -> dict[str, Any]:
    """One comparison case on the 3-PRPS: `case`, `error` (`max`, `rms`, m: radial on the
    circle, tracking on the point-to-point path) and `forward_failures`."""

class _Mechanism:
    def __new__(cls, config: Config | None = None, **kwargs: Any) -> Self: ...
    def to_dict(self) -> dict[str, Any]: ...
    def inverse(self, poses: npt.ArrayLike) -> FloatArray:
        """Joints (m, shape (n, 6)) of poses (shape (n, 6): x, y, z in m, roll, pitch, yaw in
        rad); `KinematicsError` names a row out of reach, beyond a stroke or not finite."""
    def jacobian(self, poses: npt.ArrayLike) -> FloatArray:
        """Jacobians (shape (n, 6, 6)) at the poses: `q' = J [v; omega]`, joint rates (m/s) from
        the plate's velocity (m/s) and angular velocity (rad/s), base frame."""
    def forward(
        self,
        joints: npt.ArrayLike,
        guess: tuple[float, float, float, float, float, float] | None = None,
        config: Config | None = None,
    ) -> FloatArray:
        """Poses (shape (n, 6)) at the joints (m, shape (n, 6)), each row warm-started from the
        previous solution (row 0 from `guess`, home by default); `config`: `tolerance_m`,
        `max_iterations`, `singularity_threshold`."""
    def home(self) -> tuple[float, float, float, float, float, float]:
        """The home pose: x, y, z (m), roll, pitch, yaw (rad)."""

@final
class ThreePrps(_Mechanism):
    """The paper's 3-PRPS manipulator (the paper's geometry by default). Joints: the three
    horizontal carriages, then the three vertical strokes (m)."""

@final
class StewartGough(_Mechanism):
    """A 6-6 Stewart-Gough platform (the crate's default geometry by default). Joints: the six
    leg extensions from their home lengths (m)."""

class _Generator:
    def __new__(cls, config: Config | None = None, **kwargs: Any) -> Self: ...
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def duration(self) -> float | None:
        """How long it lasts (s), `None` if it never ends."""
    def sample(self, t: npt.ArrayLike) -> dict[str, FloatArray]:
        """`position` (m), `velocity` (m/s), `acceleration` (m/s²) at the times `t` (s, any
        shape, finite)."""

@final
class Sine(_Generator):
    """`offset + A sin(2 pi t / T + phase)` with a ramp-in: `amplitude_m`, `period_s`,
    `offset_m`, `phase_rad`, `ramp_time_s`, `accept_velocity_step`. Samples of `t`'s shape."""

@final
class Circle(_Generator):
    """A circle in space with a ramp-in: `centre_m` (3 values), `radius_m`, `period_s`,
    `start_angle_rad`, `ramp_time_s`, `plane_u`, `plane_v`, `clockwise`,
    `accept_velocity_step`. Samples of `t`'s shape plus a last axis of 3 (x, y, z)."""

@final
class Profile(_Generator):
    """The fastest rest-to-rest move from `start_m` to `end_m` (m) within `limits`
    (`velocity_m_s`, `acceleration_m_s2`, optional `jerk_m_s3`), or stretched to `duration_s`
    (s). Samples of `t`'s shape."""

@final
class Polynomial(_Generator):
    """A polynomial move of prescribed duration, from `cubic`, `quintic` or `minimum_jerk`.
    Outside `[0, duration]` it continues with its end velocity and no acceleration. Its dict
    names the constructor in `kind`: `{"kind": "cubic", "x0_m", "v0_m_s", "x1_m", "v1_m_s",
    "duration_s"}`, `{"kind": "quintic", "start", "end", "duration_s"}` (states: `position_m`,
    optional `velocity_m_s`, `acceleration_m_s2`) or `{"kind": "minimum_jerk", "x0_m", "x1_m",
    "duration_s"}`. Samples of `t`'s shape."""

    @staticmethod
    def cubic(
        x0_m: float, v0_m_s: float, x1_m: float, v1_m_s: float, duration_s: float
    ) -> Polynomial:
        """From `x0_m` (m) at `v0_m_s` (m/s) to `x1_m` at `v1_m_s` in `duration_s` (s, > 0)."""
    @staticmethod
    def quintic(start: Config, end: Config, duration_s: float) -> Polynomial:
        """Between two states (`position_m`, `velocity_m_s`, `acceleration_m_s2`; the rates 0
        when left out) in `duration_s` (s, > 0)."""
    @staticmethod
    def minimum_jerk(x0_m: float, x1_m: float, duration_s: float) -> Polynomial:
        """From rest at `x0_m` (m) to rest at `x1_m`, `x0 + (x1 - x0)(10 s^3 - 15 s^4 + 6 s^5)`,
        `s = t / duration_s` (s, > 0)."""
    @property
    def duration(self) -> float: ...

@final
class Sequence(_Generator):
    """Moves and dwells one after another from `start_m` (a number, m, or x, y, z in m), at most
    64 `segments`: `{"move_to_m": target, "shape": shape}` with `shape` one of
    `{"cubic_s": T}`, `{"minimum_jerk_s": T}` or `{"limits": {"velocity_m_s", "acceleration_m_s2",
    optional "jerk_m_s3"}}` (along the line), or `{"dwell_s": T}` (s). A `ConfigError` names the
    segment (`segments[2].duration`), or `segments` beyond 64. Samples of `t`'s shape, plus a last
    axis of 3 for points in space."""

    @property
    def duration(self) -> float: ...

@final
class Synchronized(_Generator):
    """One to six axes from rest at `start_m` to rest at `end_m` (lists of N positions, m) within
    `limits` (one dict of `velocity_m_s`, `acceleration_m_s2`, optional `jerk_m_s3` for all axes,
    or a list of N, one per axis), arriving together with the slowest, or stretched to the
    optional `duration_s` (s). Samples of `t`'s shape plus a last axis of N."""

    @property
    def duration(self) -> float: ...
    @property
    def axes(self) -> int:
        """The number of axes N."""

def identify(
    time_s: npt.ArrayLike,
    position_m: npt.ArrayLike,
    current_a: npt.ArrayLike,
    force_constant_n_per_a: float,
) -> dict[str, Any]:
    """Identifies mass and friction from a log (evenly spaced times in s, positions in m, held
    currents in A; K_t in N/A), as the `identify` example: its JSON fields (`mass_kg`,
    `coulomb_n`, ..., `std_errors`, `warnings`), `None` for what the data do not determine."""

def identification_experiment(
    friction: Friction | None = None, sensor: Config | None = None
) -> dict[str, FloatArray]:
    """The identification experiment on the built-in plant (20 kHz, 21 s), as `identify
    --simulate` records it: `time_s`, `position_m`, `current_a`, and the truth `velocity_m_s`,
    `force_n`."""
