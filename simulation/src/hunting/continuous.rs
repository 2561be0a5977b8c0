//! The loop in continuous time: the PID with an ideal derivative, `u = K_P e + I - K_D x'`,
//! `I' = K_I e` (held while the command is limited and the error would push it further, the
//! clamping anti-windup), on the standstill plant.
//!
//! While stuck at `x_s`, `I` grows linearly until `K_t u + F_load` reaches `±F_s`: the
//! breakaway state depends on `x_s` only, so the motion from one stick to the next is a map of
//! the sticking position, `x_s -> P(x_s)`. A cycle that sticks once on each side is a fixed
//! point of `P∘P`, stable when `|(P∘P)'| < 1`. Where the friction level is constant (beyond
//! the Stribeck curve's saturation speed, or everywhere for Coulomb friction) and the command
//! within its limit, a slip is linear in `(x, x', I)` and solved in closed form (the matrix
//! exponential of its affine dynamics); through the Stribeck curve or at the current limit it
//! is integrated to rounding. Each phase's end is located by bisection.

use super::ode::{self, End};
use super::orbit::Orbit;
use super::plant::StandstillPlant;
use nalgebra::{Matrix4, Vector4};
use stiction_controllers::Gains;

/// The continuous-time loop holding a setpoint of zero (positions relative to it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContinuousLoop {
    /// The plant.
    pub plant: StandstillPlant,
    /// The PID's gains, A/m, A/(m s), A s/m.
    pub gains: Gains<f64>,
}

/// One slip, from a stick to the next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Return {
    /// The next sticking position, m.
    pub position: f64,
    /// The integral term when it sticks, A.
    pub integral: f64,
    /// The time from breakaway to the stick, s.
    pub slip_time: f64,
    /// The lowest and highest position of the slip, m.
    pub range: (f64, f64),
}

/// A fixed point of the two-stick return map `P∘P`: a cycle through `position`.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedPoint {
    /// The sticking position, m (positive; the cycle sticks at `P(position)` on the other side).
    pub position: f64,
    /// The map's slope there, `(P∘P)'`: stable when its magnitude is below one.
    pub slope: f64,
    /// The cycle.
    pub orbit: Orbit,
}

/// Scan points per decade of sticking position.
const SCAN_PER_DECADE: usize = 12;
/// Bisections of a fixed point's bracket.
const BISECTIONS: usize = 48;
/// The relative margin by which a slip must be inside the region of the closed form (speed
/// beyond the saturation speed, command within the limit) for it to be used: it leaves it at
/// the boundary itself, so that the two kinds of phase do not alternate without progress.
const MARGIN: f64 = 0.05;
/// The closed form's step in units of the integration's first one (a hundredth of the loop's
/// time scale `sqrt(m / (K_t K_P))`): a 36th of the loop's oscillation, far too short for the
/// velocity to cross zero twice, which would hide a stop.
const CLOSED_FORM_STEP: f64 = 10.0;
/// The most phases of one slip.
const MAX_PHASES: usize = 64;

impl ContinuousLoop {
    /// The clamped command and the integrator's rate at `(x, v, I)`.
    fn control(&self, y: &[f64; 3]) -> (f64, f64) {
        let g = &self.gains;
        let e = -y[0];
        let u = g.kp * e + y[2] - g.kd * y[1];
        let limit = self.plant.current_limit;
        let clamped = u.clamp(-limit, limit);
        // Clamping: no integration that would push a limited command further.
        let rate = if clamped != u && (g.ki * e) * u > 0.0 { 0.0 } else { g.ki * e };
        (clamped, rate)
    }

    /// The breakaway integral (A) when stuck at `x` (m): where `K_t u + F_load` reaches the
    /// breakaway force in the direction the integrator drifts; `None` if the current limit
    /// cannot reach it or there is no drift (at the setpoint, or `K_I = 0`).
    fn breakaway(&self, x: f64) -> Option<(f64, f64)> {
        let p = &self.plant;
        let drift = self.gains.ki * -x;
        if drift == 0.0 {
            return None;
        }
        let direction = drift.signum();
        let current = (direction * p.breakaway - p.load) / p.force_constant;
        (current.abs() < p.current_limit).then(|| (current - self.gains.kp * -x, direction))
    }

    /// The slip from a stick at `x` (m) to the next stick, within `horizon` (s); `None` if it
    /// does not stick again (it settles without sticking, or diverges), or cannot break away.
    #[must_use]
    pub fn slip(
        &self,
        x: f64,
        horizon: f64,
        mut visit: impl FnMut(f64, [f64; 3]),
    ) -> Option<Return> {
        let p = &self.plant;
        let (integral, mut direction) = self.breakaway(x)?;
        let mut y = [x, 0.0, integral];
        let (mut t, mut low, mut high) = (0.0, x, x);
        let scale = (p.mass / (p.force_constant * self.gains.kp.max(1e-300))).sqrt() * 0.01;
        // Errors measured against the sticking position, the speed that crosses it in the
        // loop's time scale, and the breakaway current.
        let floor = [x.abs(), x.abs() / (100.0 * scale), (p.breakaway / p.force_constant).abs()];
        let mut entered = false;
        // Phases alternate between the closed form and the integration (a switch needs the
        // margin crossed, so they cannot alternate without progress); a stop that does not
        // stick reverses the slip. A few dozen phases at most.
        for _ in 0..MAX_PHASES {
            let d = direction;
            let mut seen = |time: f64, y: &[f64; 3]| {
                low = low.min(y[0]);
                high = high.max(y[0]);
                visit(t + time, *y);
            };
            // An integrated phase that ended entering the region (its last state still a hair
            // outside the margin) hands over to the closed form.
            let closed = entered || self.linear_margin(&y, MARGIN) > 0.0;
            let (time, state, stopped) = if closed {
                self.closed_form(y, d, horizon - t, CLOSED_FORM_STEP * scale, &mut seen)?
            } else {
                self.integrated(y, d, horizon - t, (scale, floor), &mut seen)?
            };
            t += time;
            y = state;
            entered = !closed && !stopped;
            if !stopped {
                continue;
            }
            y[1] = 0.0;
            let applied = p.force_constant * self.control(&y).0 + p.load;
            if applied.abs() <= p.breakaway {
                return Some(Return {
                    position: y[0],
                    integral: y[2],
                    slip_time: t,
                    range: (low, high),
                });
            }
            direction = applied.signum();
        }
        None
    }

    /// How far inside the region of the closed form `y` is, shrunk by the relative `margin`:
    /// positive while the friction level is constant (beyond the saturation speed) and the
    /// command within its limit (the integrator then runs). Only its sign is used.
    fn linear_margin(&self, y: &[f64; 3], margin: f64) -> f64 {
        let (p, g) = (&self.plant, &self.gains);
        let u = g.kp * -y[0] + y[2] - g.kd * y[1];
        let speed = if p.breakaway == p.coulomb {
            f64::INFINITY
        } else {
            y[1].abs() - p.saturation_speed * (1.0 + margin)
        };
        speed.min(p.current_limit * (1.0 - margin) - u.abs())
    }

    /// The affine dynamics `z' = M z` of `z = (x, v, I, 1)` sliding in `direction` at the
    /// constant level: `m v' = K_t (-K_P x + I - K_D v) + F_load - d F_c - c v`, `I' = -K_I x`.
    fn affine(&self, direction: f64) -> Matrix4<f64> {
        let (p, g) = (&self.plant, &self.gains);
        let (m, kt) = (p.mass, p.force_constant);
        let force = p.load - direction * p.coulomb;
        Matrix4::new(
            0.0,
            1.0,
            0.0,
            0.0,
            -kt * g.kp / m,
            -(kt * g.kd + p.viscous) / m,
            kt / m,
            force / m,
            -g.ki,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        )
    }

    /// A phase in closed form, `z(t) = exp(M t) z_0`, stepped by `scale` (s) to find its end:
    /// a stop, or leaving the region of the closed form (located by bisection), or `left` (s).
    /// The elapsed time, the state, and whether it stopped.
    fn closed_form(
        &self,
        y: [f64; 3],
        direction: f64,
        left: f64,
        scale: f64,
        seen: &mut impl FnMut(f64, &[f64; 3]),
    ) -> Option<(f64, [f64; 3], bool)> {
        let m = self.affine(direction);
        let step = (m * scale).exp();
        let three = |z: &Vector4<f64>| [z[0], z[1], z[2]];
        let inside = |z: &Vector4<f64>| (z[1] * direction).min(self.linear_margin(&three(z), 0.0));
        let (mut t, mut z) = (0.0, Vector4::new(y[0], y[1], y[2], 1.0));
        for _ in 0..ode::MAX_STEPS {
            let dt = scale.min(left - t);
            let next = if dt == scale { step * z } else { (m * dt).exp() * z };
            if inside(&next) <= 0.0 {
                let (mut a, mut b) = (0.0, dt);
                for _ in 0..60 {
                    let mid = 0.5 * (a + b);
                    if inside(&((m * mid).exp() * z)) > 0.0 { a = mid } else { b = mid }
                }
                let (end, after) = ((m * a).exp() * z, (m * b).exp() * z);
                seen(t + a, &three(&end));
                return Some((t + a, three(&end), after[1] * direction <= 0.0));
            }
            t += dt;
            z = next;
            seen(t, &three(&z));
            if t >= left {
                return None; // No stop within the horizon.
            }
        }
        None
    }

    /// A phase integrated to rounding, until a stop or the region of the closed form (with
    /// its margin), or `left` (s). The elapsed time, the state, and whether it stopped.
    fn integrated(
        &self,
        y: [f64; 3],
        direction: f64,
        left: f64,
        steps: (f64, [f64; 3]),
        seen: &mut impl FnMut(f64, &[f64; 3]),
    ) -> Option<(f64, [f64; 3], bool)> {
        let p = &self.plant;
        let d = direction;
        let f = |y: &[f64; 3]| {
            let (u, rate) = self.control(y);
            let v = if y[1] * d < 0.0 { 0.0 } else { y[1] };
            [y[1], p.acceleration(p.force_constant * u + p.load, v, d), rate]
        };
        let event = |y: &[f64; 3]| (y[1] * d).min(-self.linear_margin(y, MARGIN));
        let end = ode::integrate(f, event, y, left, steps, |t, y| seen(t, y))?;
        let End::Event { time, state } = end else { return None };
        // Located to the rounding of its time, a stop leaves a speed far below the slip's
        // scale (`steps.1[1]`); an entry into the closed form's region happens at speed.
        Some((time, state, state[1] * d <= 1e-6 * steps.1[1]))
    }

    /// How long (s) a stick at `x` (m) with the integral `integral` (A) lasts.
    fn stick_time(&self, x: f64, integral: f64) -> Option<f64> {
        let (breakaway, _) = self.breakaway(x)?;
        Some(((breakaway - integral) / (self.gains.ki * -x)).max(0.0))
    }

    /// The horizon of a slip (s): a thousand times the loop's time scale `sqrt(m / (K_t K_P))`.
    fn horizon(&self) -> f64 {
        let p = &self.plant;
        1e3 * (p.mass / (p.force_constant * self.gains.kp.max(1e-300))).sqrt()
    }

    /// `P∘P(x) - x`, the two slips' end.
    fn twice(&self, x: f64) -> Option<(f64, Return, Return)> {
        let h = self.horizon();
        let first = self.slip(x, h, |_, _| {})?;
        // An orbit alternates sides; a second stick on the same side is creep, not a cycle.
        if first.position * x >= 0.0 {
            return None;
        }
        let second = self.slip(first.position, h, |_, _| {})?;
        Some((second.position - x, first, second))
    }

    /// The cycles that stick once on each side: the fixed points of `P∘P` for sticking
    /// positions between `from` and `to` (m, `0 < from < to`), found by a scan for sign changes
    /// of `P∘P(x) - x` and bisection; with their stability and orbits.
    #[must_use]
    pub fn fixed_points(&self, from: f64, to: f64) -> Vec<FixedPoint> {
        let decades = (to / from).log10().max(0.0);
        let n = ((decades * SCAN_PER_DECADE as f64).ceil() as usize).max(2);
        let at = |i: usize| from * (to / from).powf(i as f64 / n as f64);
        let value = |x: f64| self.twice(x).map(|r| r.0);
        let mut points = Vec::new();
        let mut previous = (at(0), value(at(0)));
        for i in 1..=n {
            let x = at(i);
            let current = (x, value(x));
            if let ((a, Some(fa)), (b, Some(fb))) = (previous, current) {
                if fa == 0.0 || fa * fb < 0.0 {
                    points.extend(self.refine(a, b, fa));
                }
            }
            previous = current;
        }
        points
    }

    /// The fixed point bracketed by `[a, b]` where `P∘P(a) - a = fa`.
    fn refine(&self, mut a: f64, mut b: f64, mut fa: f64) -> Option<FixedPoint> {
        for _ in 0..BISECTIONS {
            let m = 0.5 * (a + b);
            let fm = self.twice(m)?.0;
            if fm * fa > 0.0 {
                (a, fa) = (m, fm);
            } else {
                b = m;
            }
        }
        let x = 0.5 * (a + b);
        let dx = 1e-6 * x;
        let (plus, minus) = (self.twice(x + dx)?.0, self.twice(x - dx)?.0);
        let slope = 1.0 + (plus - minus) / (2.0 * dx);
        Some(FixedPoint { position: x, slope, orbit: self.orbit(x, slope.abs() < 1.0)? })
    }

    /// The cycle through a stick at `x` (m), drawn from the slips.
    fn orbit(&self, x: f64, stable: bool) -> Option<Orbit> {
        let h = self.horizon();
        let mut samples = Vec::new();
        let (_, first, second) = self.twice(x)?;
        let stick_first = self.stick_time(first.position, first.integral)?;
        let stick_second = self.stick_time(second.position, second.integral)?;
        self.slip(x, h, |t, y| samples.push((t, y[0], y[1])))?;
        let start = first.slip_time + stick_first;
        samples.push((start, first.position, 0.0));
        self.slip(first.position, h, |t, y| samples.push((start + t, y[0], y[1])))?;
        let period = first.slip_time + stick_first + second.slip_time + stick_second;
        samples.push((period, x, 0.0));
        let low = first.range.0.min(second.range.0);
        let high = first.range.1.max(second.range.1);
        Some(Orbit {
            amplitude: 0.5 * (high - low),
            center: 0.5 * (high + low),
            period,
            stick_fraction: (stick_first + stick_second) / period,
            returns: 2,
            periodic: true,
            stable,
            samples,
        })
    }
}
#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use stiction_plants::{ActuatorConfig, StribeckConfig};

    fn paper_loop(stribeck_velocity: f64) -> ContinuousLoop {
        let friction = StribeckConfig { stribeck_velocity, ..StribeckConfig::paper(0.4) };
        let friction = friction.build().unwrap().into();
        let drive = stiction_plants::DriveConfig::paper();
        let axis = crate::Axis { actuator: ActuatorConfig::paper(), friction, drive };
        let plant = StandstillPlant::new(&axis).unwrap();
        let design =
            crate::design::PolePlacement::of(&axis.actuator, 2.0 * core::f64::consts::PI * 20.0);
        ContinuousLoop { plant, gains: design.unwrap().gains() }
    }

    #[test]
    fn the_closed_form_phases_are_the_integrated_ones() {
        // The same slips with the closed form never used (no speed is past the saturation
        // speed): 1e-10, the integration's tolerance accumulated over a slip, far below the
        // closed form's own rounding error of a stop's position.
        for stribeck_velocity in [1e-3, 1e-5] {
            let fast = paper_loop(stribeck_velocity);
            let mut plant = fast.plant;
            plant.saturation_speed = f64::INFINITY;
            let slow = ContinuousLoop { plant, ..fast };
            for x in [1e-5, 4.4e-5, 1e-4, 3e-4] {
                let (mut closed, mut integrated) = (0, 0);
                let a = fast.slip(x, 10.0, |_, _| closed += 1).unwrap();
                let b = slow.slip(x, 10.0, |_, _| integrated += 1).unwrap();
                assert_relative_eq!(a.position, b.position, max_relative = 1e-10);
                assert_relative_eq!(a.integral, b.integral, max_relative = 1e-10);
                assert_relative_eq!(a.slip_time, b.slip_time, max_relative = 1e-10);
                // A narrow Stribeck curve leaves most of the slip to the closed form.
                if stribeck_velocity < 1e-4 {
                    assert!(closed < integrated, "{closed} steps against {integrated}");
                }
            }
        }
    }
}
