"""How fast `stiction.simulate` runs a closed loop, against plain Python and python-control.

The loop: one voice-coil axis (the paper's size) under a PID at 1 kHz, 10 integration sub-steps
per period, the paper's Stribeck friction at 0.4 N, along a 1.5 mm, 1 Hz sine. Three ways:

- `stiction.simulate`: the whole loop in Rust;
- `plain_python`: the same loop written in plain Python, operation for operation the Rust one
  (the same PID law, the same friction map, the same exact-stick-slip Heun sub-steps), so that
  its record equals `simulate`'s to rounding (`python/tests/test_benchmark_model.py` checks it);
- python-control's `forced_response` on the linear part only (the same PID and mass in closed
  loop, discretised at the control period, no friction): what a python-control user runs today,
  which cannot model stick-slip at all.

Prints the time per simulated second of each (the best of several repeats) and the ratios, with
the machine. Run it from the repository's root after `pip install ./python control`:

    python python/benchmarks/simulate_speed.py
"""

import math
import os
import platform
import sys
import time

import numpy as np

import stiction

PERIOD_S = 1e-3
SUBSTEPS = 10
ACTUATOR = {
    "mass_kg": 0.044,
    "force_constant_n_per_a": 2.0,
    "damping_n_s_per_m": 0.0,
    "load_n": 0.0,
    "period_s": PERIOD_S,
    "substeps": SUBSTEPS,
}
# The paper's Stribeck map at 0.4 N (plants' `StribeckConfig::paper(0.4)`).
FRICTION = {
    "coulomb_n": 0.4,
    "stiction_n": 0.6,
    "stribeck_velocity_m_s": 1e-3,
    "exponent": 2.0,
    "viscous_n_s_per_m": 0.16,
}
# The gains of the package README's example: kp A/m, ki A/(m s), kd A s/m.
GAINS = (3000.0, 1.5e5, 15.0)


def sine(seconds, amplitude=1.5e-3, frequency=1.0):
    """The reference, one sample per control period: position (m) and velocity (m/s)."""
    t = np.arange(round(seconds / PERIOD_S) + 1) * PERIOD_S
    w = 2.0 * math.pi * frequency
    return amplitude * np.sin(w * t), amplitude * w * np.cos(w * t)


def run_stiction(position, velocity, friction=FRICTION):
    """`stiction.simulate` of the loop: its record (a dict of arrays)."""
    pid = stiction.Pid(stiction.pid_config(*GAINS), period_s=1e-3)
    return stiction.simulate(pid, stiction.Stribeck(friction), ACTUATOR, position, velocity)


def plain_python(position, velocity, friction=FRICTION):
    """The same loop in plain Python: lists in, the record's main columns out (lists).

    Mirrors, in order, `Drive::tick` (an ideal sensor, the backward-difference velocity), the
    conventional PID with the `pid_config` defaults (differenced derivative, no filter, no
    limits), and `Actuator::step` with the Stribeck map's exact stick-slip sub-steps.
    """
    kp, ki, kd = GAINS
    mass = ACTUATOR["mass_kg"]
    inverse_mass = 1.0 / mass
    damping = ACTUATOR["damping_n_s_per_m"]
    force_constant = ACTUATOR["force_constant_n_per_a"]
    load = ACTUATOR["load_n"]
    h = PERIOD_S
    inverse_period = 1.0 / h
    sub = h / float(SUBSTEPS)
    coulomb = friction["coulomb_n"]
    static = friction["stiction_n"]
    stribeck_velocity = friction["stribeck_velocity_m_s"]
    exponent = friction["exponent"]
    viscous = friction["viscous_n_s_per_m"]

    def sign(x):
        return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)

    def friction_force(v, applied):
        if v == 0.0:
            return min(max(applied, -static), static)
        r = abs(v / stribeck_velocity)
        p = r * r if exponent == 2.0 else r**exponent
        level = coulomb + (static - coulomb) * math.exp(-p)
        return level * sign(v) + viscous * v

    def acceleration(v, applied, f):
        return (applied - f - damping * v) * inverse_mass

    def substep(x, v, applied):
        """One sub-step with exact location of velocity zero crossings (up to three phases)."""
        left = sub
        for _ in range(3):
            v0 = v
            if v0 == 0.0:
                if abs(applied) <= static:
                    return x, v  # held
                direction = sign(applied)
            else:
                direction = sign(v0)
            k1 = acceleration(v0, applied, friction_force(v0, applied))
            predicted = v0 + left * k1
            k2 = acceleration(predicted, applied, friction_force(predicted, applied))
            v1 = v0 + left * (k1 + k2) * 0.5
            if v0 == 0.0 and direction * k1 <= 0.0:
                return x, v  # no net force out of rest
            if direction * predicted <= 0.0:
                to_rest = -v0 / k1
            elif direction * v1 <= 0.0:
                to_rest = left * v0 / (v0 - v1)
            else:
                return x + left * (v + predicted) * 0.5, v1
            x += to_rest * v0 * 0.5
            v = 0.0
            left -= to_rest
            if left <= 0.0:
                return x, v
        return x, v

    x, v = position[0], 0.0
    previous_reading = x  # the velocity estimate primed at rest
    previous_signal = None
    integral = 0.0
    out = {
        "true_position_m": [],
        "true_velocity_m_s": [],
        "velocity_estimate_m_s": [],
        "command_a": [],
        "friction_n": [],
    }
    for reference, _reference_velocity in zip(position, velocity):
        out["true_position_m"].append(x)
        out["true_velocity_m_s"].append(v)
        reading = x
        # The backward difference (the estimate feeds a PID that differences positions itself).
        out["velocity_estimate_m_s"].append((reading - previous_reading) / h)
        previous_reading = reading
        error = reference - reading
        rate = 0.0 if previous_signal is None else (error - previous_signal) * inverse_period
        previous_signal = error
        proportional = kp * error
        derivative = kd * rate
        integral = integral + ki * error * h
        command = proportional + integral + derivative + 0.0
        out["command_a"].append(command)
        applied = force_constant * command + load
        start_x, start_v = x, v
        for _ in range(SUBSTEPS):
            x, v = substep(x, v, applied)
        out["friction_n"].append(applied - (mass * (v - start_v) + damping * (x - start_x)) / h)
    return out


def linear_closed_loop():
    """The loop's linear part for python-control: the PID and the mass (no friction) in closed
    loop, discretised at the control period (the command held over each period, as the Rust
    loop holds it), from the position reference to the position."""
    import control

    kp, ki, kd = GAINS
    h = PERIOD_S
    mass, damping = ACTUATOR["mass_kg"], ACTUATOR["damping_n_s_per_m"]
    plant = control.c2d(
        control.tf([ACTUATOR["force_constant_n_per_a"]], [mass, damping, 0.0]), h, "zoh"
    )
    z = control.tf([1.0, 0.0], [1.0], h)
    # The PID's discrete law: P + backward-Euler integral (I_k includes e_k) + differenced D.
    pid = kp + ki * h * z / (z - 1.0) + kd * (z - 1.0) / (h * z)
    return control.feedback(pid * plant, 1)


def run_control(system, position):
    """python-control's `forced_response` of the linear loop along the reference."""
    import control

    t = np.arange(len(position)) * PERIOD_S
    return control.forced_response(system, T=t, U=position).outputs


def best_time(function, repeats):
    """The shortest of `repeats` wall-clock times of `function()`, s."""
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def machine():
    """The machine and interpreter, for the report."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as info:
            names = [line.split(":")[1].strip() for line in info if line.startswith("model name")]
        cpu = names[0] if names else cpu
    except OSError:
        pass
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    return (
        f"{cpu}, {os.cpu_count()} logical CPUs (load average {load}), {platform.system()} "
        f"{platform.release()}, Python {platform.python_version()}, numpy {np.__version__}"
    )


def main():
    import control

    seconds = 10.0
    position, velocity = sine(seconds)
    as_lists = (position.tolist(), velocity.tolist())
    system = linear_closed_loop()

    # The three compute what they claim: the plain loop is the Rust one, and on the frictionless
    # axis the Rust loop is python-control's linear response.
    rust = run_stiction(position, velocity)
    python = plain_python(*as_lists)
    same = max(abs(a - b) for a, b in zip(rust["true_position_m"], python["true_position_m"]))
    frictionless = {**FRICTION, "coulomb_n": 0.0, "stiction_n": 0.0, "viscous_n_s_per_m": 0.0}
    linear_rust = run_stiction(position, velocity, frictionless)["true_position_m"]
    linear_gap = np.abs(linear_rust - run_control(system, position)).max()

    times = {
        "stiction.simulate (Rust)": best_time(lambda: run_stiction(position, velocity), 30),
        "plain Python, same model": best_time(lambda: plain_python(*as_lists), 5),
        "python-control forced_response, linear part": best_time(
            lambda: run_control(system, position), 10
        ),
    }
    rust_time = times["stiction.simulate (Rust)"]
    print(f"machine: {machine()}; python-control {control.__version__}")
    print(
        f"loop: 1 axis, PID at 1 kHz, {SUBSTEPS} sub-steps, Stribeck friction, "
        f"{seconds:g} s simulated, best of several runs"
    )
    print(f"{'':46} {'per simulated s':>16} {'vs stiction':>12}")
    for name, seconds_taken in times.items():
        per_second = seconds_taken / seconds
        print(f"{name:46} {per_second * 1e3:13.3f} ms {seconds_taken / rust_time:11.1f}x")
    print(f"largest position difference, plain Python vs Rust: {same:.1e} m")
    print(f"largest position difference, frictionless Rust vs python-control: {linear_gap:.1e} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
