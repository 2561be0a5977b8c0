//! The nonlinear slip phases (a Stribeck curve below its saturation speed), integrated to
//! rounding: an adaptive Dormand-Prince 5(4) pair with a tolerance near the machine epsilon, and
//! the phase's end located by bisection on the step (its signs known outside a bracket that
//! regula falsi narrows first).
//!
//! Hand-written: the phases are short, stop at an event inside a step, and run millions of times
//! in a grid; a general ODE crate's allocation and dense output are not needed for that.

/// The Dormand-Prince tableau (Dormand and Prince, 1980), for an autonomous system (no stage
/// times); its last row is the fifth-order weights (first same as last).
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// Fifth-order weights (the last row of `A`) minus the fourth-order ones: the error estimate.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Relative tolerance per step: a few hundred ulps, as close to rounding as the error estimate
/// of a fifth-order pair resolves without the step size collapsing.
const TOLERANCE: f64 = 1e-13;
/// Most steps of one phase: a phase that needs more is left unfinished (reported as `None`).
pub(crate) const MAX_STEPS: usize = 200_000;
/// Bisections locating an event: 60 halve any step below the rounding of its time.
const BISECTIONS: usize = 60;

/// One Dormand-Prince step of `dt` from `y`, whose slope `f(y)` is `slope`; the fifth-order
/// result, the error estimate and the slope there (the last stage: the pair is first same as
/// last, its last stage is evaluated at the result itself, bit for bit, so the next step reuses
/// it instead of evaluating `f` again).
fn step<const N: usize>(
    f: &impl Fn(&[f64; N]) -> [f64; N],
    (y, slope): (&[f64; N], &[f64; N]),
    dt: f64,
    floor: &[f64; N],
) -> ([f64; N], f64, [f64; N]) {
    let mut k = [[0.0; N]; 7];
    k[0] = *slope;
    for s in 1..7 {
        let mut stage = *y;
        for (j, kj) in k.iter().enumerate().take(s) {
            for i in 0..N {
                stage[i] += dt * A[s][j] * kj[i];
            }
        }
        k[s] = f(&stage);
    }
    let mut next = *y;
    let mut error: f64 = 0.0;
    for i in 0..N {
        let mut e = 0.0;
        for s in 0..7 {
            if s < 6 {
                next[i] += dt * A[6][s] * k[s][i];
            }
            e += dt * E[s] * k[s][i];
        }
        let scale = y[i].abs().max(next[i].abs()).max(floor[i]);
        error = error.max(e.abs() / scale);
    }
    (next, error, k[6])
}

/// How a phase ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum End<const N: usize> {
    /// The event function changed sign after `time` (s) at the state `state`.
    Event { time: f64, state: [f64; N] },
    /// The duration passed without an event; the state at its end.
    Elapsed { state: [f64; N] },
}

/// Integrates `y' = f(y)` from `y` for up to `duration` (s), stopping where `event(y)` first
/// becomes `<= 0` (it is `> 0` at the start); `None` after [`MAX_STEPS`] steps.
///
/// `scale` (s) is the time scale of the dynamics, the first step's length; `floor` the size of
/// each component below which its error is measured absolutely (the tolerance times it), so
/// that a component passing through zero (a velocity from rest) does not collapse the step.
/// `visit` sees every accepted step's end (time, state), for a caller drawing the phase.
pub(crate) fn integrate<const N: usize>(
    f: impl Fn(&[f64; N]) -> [f64; N],
    event: impl Fn(&[f64; N]) -> f64,
    y: [f64; N],
    duration: f64,
    (scale, floor): (f64, [f64; N]),
    mut visit: impl FnMut(f64, &[f64; N]),
) -> Option<End<N>> {
    let (mut t, mut y, mut dt) = (0.0, y, scale.min(duration));
    let mut slope = f(&y);
    for _ in 0..MAX_STEPS {
        let last = t + dt >= duration;
        let dt_now = if last { duration - t } else { dt };
        let (next, error, next_slope) = step(&f, (&y, &slope), dt_now, &floor);
        // The usual controller: grow or shrink by (tol / err)^(1/5) with a safety factor.
        let factor = (0.9 * (TOLERANCE / error.max(1e-300)).powf(0.2)).clamp(0.2, 5.0);
        if error > TOLERANCE && dt_now > 1e-15 * scale {
            dt = dt_now * factor;
            continue;
        }
        if event(&next) <= 0.0 {
            return Some(locate(&f, &event, (y, slope, &floor), t, dt_now));
        }
        t += dt_now;
        (y, slope) = (next, next_slope);
        visit(t, &y);
        if last {
            return Some(End::Elapsed { state: y });
        }
        dt = dt_now * factor;
    }
    None
}

/// The event inside the step of `dt` from `y` at time `t`, by bisection on the step's length:
/// the latest state before the sign change (its function still `> 0`) and its time.
///
/// The bisection's answer, found in fewer steps: regula falsi ([`bracket`]) first narrows the
/// sign change to a few hundred ulps of the step in a few steps, and the bisection then only
/// evaluates the midpoints inside that bracket widened by its width; outside it their signs are
/// known (one sign change in a step), so it takes the same halvings to the same end.
fn locate<const N: usize>(
    f: &impl Fn(&[f64; N]) -> [f64; N],
    event: &impl Fn(&[f64; N]) -> f64,
    (y, slope, floor): ([f64; N], [f64; N], &[f64; N]),
    t: f64,
    dt: f64,
) -> End<N> {
    let at = |length: f64| step(f, (&y, &slope), length, floor).0;
    let (before, after) = bracket(&at, event, (event(&y), event(&at(dt))), dt);
    // Signs are trusted only a bracket's width away from its ends: next to the sign change the
    // event's rounding can flip them, and the bisection's own evaluations decide there.
    let width = after - before;
    let (before, after) = (before - width, after + width);
    let (mut low, mut high, mut state) = (0.0, dt, Some(y));
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (low + high);
        if mid <= low || mid >= high {
            break;
        }
        if mid <= before {
            (low, state) = (mid, None);
        } else if mid >= after {
            high = mid;
        } else {
            let y_mid = at(mid);
            if event(&y_mid) > 0.0 {
                (low, state) = (mid, Some(y_mid));
            } else {
                high = mid;
            }
        }
    }
    End::Event { time: t + low, state: state.unwrap_or_else(|| at(low)) }
}

/// Step lengths `(before, after)` in `[0, dt]` around the event of the steps `at`, its function
/// `> 0` at `before` (or `before = 0`) and `<= 0` at `after`, within `2^10` ulps of `dt` of each
/// other unless the iterations run out: the Illinois variant of regula falsi, since the event of
/// a step's result is smooth in its length. `g` is the function at both ends of the step.
fn bracket<const N: usize>(
    at: &impl Fn(f64) -> [f64; N],
    event: &impl Fn(&[f64; N]) -> f64,
    (mut g_low, mut g_high): (f64, f64),
    dt: f64,
) -> (f64, f64) {
    let resolution = 1024.0 * f64::EPSILON * dt;
    let (mut low, mut high) = (0.0, dt);
    // Which end the last iteration moved (+1 the low end, -1 the high one).
    let mut side = 0;
    for _ in 0..BISECTIONS {
        if high - low <= resolution {
            break;
        }
        // Kept a quarter of the resolution inside: a point at an end steps just past it, which
        // closes the bracket on the sign change from the other side.
        let margin = 0.25 * resolution;
        let secant = low + (high - low) * g_low / (g_low - g_high);
        let mid = if secant.is_finite() {
            secant.clamp(low + margin, high - margin)
        } else {
            0.5 * (low + high)
        };
        let g = event(&at(mid));
        if g > 0.0 {
            (low, g_low) = (mid, g);
            // The other end kept twice in a row: halve its value so the secant moves it.
            if side == 1 {
                g_high *= 0.5;
            }
            side = 1;
        } else {
            (high, g_high) = (mid, g);
            if side == -1 {
                g_low *= 0.5;
            }
            side = -1;
        }
    }
    (low, high)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn an_oscillator_is_integrated_to_rounding_and_its_zero_is_found() {
        // x'' = -x from (1, 0): x reaches 0 at t = pi / 2.
        let f = |y: &[f64; 2]| [y[1], -y[0]];
        let end = integrate(f, |y| y[0], [1.0, 0.0], 10.0, (0.1, [1.0; 2]), |_, _| {}).unwrap();
        let End::Event { time, state } = end else { panic!("no event") };
        // 1e-11: the tolerance per step, accumulated over some twenty steps.
        assert_relative_eq!(time, core::f64::consts::FRAC_PI_2, max_relative = 1e-11);
        assert_relative_eq!(state[1], -1.0, max_relative = 1e-11);
        let end = integrate(f, |_| 1.0, [1.0, 0.0], 1.0, (0.1, [1.0; 2]), |_, _| {}).unwrap();
        let End::Elapsed { state } = end else { panic!("an event") };
        assert_relative_eq!(state[0], 1f64.cos(), max_relative = 1e-11);
    }

    #[test]
    fn an_event_is_located_as_bisection_alone_locates_it_in_fewer_steps() {
        // x'' = -x from (1, 0), one step of 2 s over the zero near pi / 2.
        let calls = core::cell::Cell::new(0_usize);
        let f = |y: &[f64; 2]| {
            calls.set(calls.get() + 1);
            [y[1], -y[0]]
        };
        let (y, floor, dt) = ([1.0, 0.0], [1.0; 2], 2.0);
        let slope = f(&y);
        // Bisection alone, every midpoint evaluated.
        let (mut low, mut high, mut expected) = (0.0, dt, y);
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (low + high);
            if mid <= low || mid >= high {
                break;
            }
            let (y_mid, _, _) = step(&f, (&y, &slope), mid, &floor);
            if y_mid[0] > 0.0 {
                (low, expected) = (mid, y_mid);
            } else {
                high = mid;
            }
        }
        calls.set(0);
        let end = locate(&f, &|y| y[0], (y, slope, &floor), 0.0, dt);
        assert_eq!(end, End::Event { time: low, state: expected });
        // Bisection alone takes some 50 steps of 6 evaluations here.
        assert!(calls.get() <= 6 * 25, "{} evaluations", calls.get());
    }
}
