"""stiction: friction-compensating motion control from Rust.

Friction models with exact stick-slip (`Coulomb`, `Stribeck`, `Karnopp`, `Dahl`, `LuGre`, the
generalized Maxwell-slip `Gms`, each with the crates' preset `paper(coulomb_n)`), the paper's axis
(`paper_actuator`), the PID and the reversed-integral PID (`Pid`, `ReversedPid`) and its
dwell-aware variant (`DwellReversedPid`), the Slotine-Li adaptive law (`SlotineLi`), the friction compensators (`FrictionFeedforward`, `DisturbanceObserver`,
`LuGreObserver`, `Dither`) added to a PID by `Compensated`, gain design (`design`, `method_design`),
a single-axis closed loop run in Rust (`simulate`, on the ideal drive or a real one:
`real_drive`) and its frequency response as numpy arrays (`frequency_response`), a relay
autotuner that knows friction (`autotune`), the hunting analysis of an axis holding a setpoint
(`hunting`), parameter sweeps on
any executor (`stiction.sweep`), the paper's circle (`circle`, `compare`), its Fig. 2
(`estimate`), the method comparison (`methods`, `comparison_cases`, `comparison_case`), the kinematics of
the 3-PRPS (`ThreePrps`) and of a Stewart-Gough platform (`StewartGough`), reference generators
sampled over numpy times (`Sine`, `Circle`, `Profile`, `Polynomial`, `Sequence`, `Synchronized`),
and friction identification from logged arrays (`identify`, `identification_experiment`).

Configurations are dicts with the keys of the Rust crates' configuration files, every quantity in
SI units named by its unit (`coulomb_n`, `mass_kg`, `period_s`, ...). A value the Rust validation
rejects raises `ConfigError` (a `ValueError`) with Rust's message and the parameter's name in
`parameter`; a missing or unknown key or a value of the wrong type raises `TypeError`.
"""

from collections.abc import Mapping
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from ._native import (
    Circle,
    Compensated,
    ConfigError,
    Coulomb,
    Dahl,
    DisturbanceObserver,
    Dither,
    DwellReversedPid,
    FrictionFeedforward,
    Gms,
    Karnopp,
    KinematicsError,
    LuGre,
    LuGreObserver,
    Pid,
    Polynomial,
    Profile,
    ReversedPid,
    Sequence,
    Sine,
    SlotineLi,
    StewartGough,
    StictionError,
    Stribeck,
    Synchronized,
    ThreePrps,
    autotune,
    circle,
    compare,
    comparison_case,
    comparison_cases,
    design,
    estimate,
    frequency_response,
    hunting,
    identification_experiment,
    identify,
    method_design,
    methods,
    paper_actuator,
    pid_config,
    real_drive,
    simulate,
)

# The aliases of the type stubs, defined at run time too, so that code can use them in
# annotations evaluated at run time and in `isinstance` checks (the unions).
Config = Mapping[str, Any]
"""A configuration dict: the Rust crates' file keys, SI units in the names."""

FloatArray = npt.NDArray[np.float64]
"""The numpy arrays the package returns: float64."""

Friction = Coulomb | Stribeck | Karnopp | Dahl | LuGre | Gms
"""Any of the friction models."""

Compensator = FrictionFeedforward | DisturbanceObserver | LuGreObserver | Dither
"""Any of the compensators `Compensated` adds to a PID."""

Controller = Pid | ReversedPid | DwellReversedPid | SlotineLi | Compensated
"""Any of the controllers `simulate` runs."""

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
"""The method comparison's eight single-axis methods, by name: `methods()`, Rust's keys."""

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
