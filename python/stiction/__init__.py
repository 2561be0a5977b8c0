"""stiction: friction-compensating motion control from Rust.

Friction models with exact stick-slip (`Coulomb`, `Stribeck`, `Karnopp`, `LuGre`), the PID and the
reversed-integral PID (`Pid`, `ReversedPid`), a single-axis closed loop run in Rust (`simulate`),
the paper's circle (`circle`, `compare`), its Fig. 2 (`estimate`) and the 3-PRPS kinematics
(`ThreePrps`).

Configurations are dicts with the keys of the Rust crates' configuration files, every quantity in
SI units named by its unit (`coulomb_n`, `mass_kg`, `period_s`, ...). A value the Rust validation
rejects raises `ConfigError` (a `ValueError`) with Rust's message and the parameter's name in
`parameter`; a missing or unknown key or a value of the wrong type raises `TypeError`.
"""

from ._native import (
    ConfigError,
    Coulomb,
    Karnopp,
    KinematicsError,
    LuGre,
    Pid,
    ReversedPid,
    StictionError,
    Stribeck,
    ThreePrps,
    circle,
    compare,
    estimate,
    pid_config,
    simulate,
)

__all__ = [
    "ConfigError",
    "Coulomb",
    "Karnopp",
    "KinematicsError",
    "LuGre",
    "Pid",
    "ReversedPid",
    "StictionError",
    "Stribeck",
    "ThreePrps",
    "circle",
    "compare",
    "estimate",
    "pid_config",
    "simulate",
]
