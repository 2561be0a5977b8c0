//! The Lyapunov property of the paper's adaptive law (Eqs. 1-8), checked on the simulated plant.
//!
//! The one-axis Slotine-Li law (`stiction_controllers::SlotineLi`, with `m_hat = m`, the sign
//! of the measured velocity, force command: `K_t = 1`) drives the Eq. (1) plant
//! `m x'' = u - delta sgn(x')` ([`Coulomb`] friction, exact stick/slip) at `h = 1 ms`. With
//! `V = m phi^2 / 2 + delta_tilde^2 / (2 Gamma)` (Eq. 4, `delta_tilde = delta - delta_hat`),
//! Eq. (6) says `V' = -K_D phi^2`.
//!
//! # The sampled identity
//!
//! Over a control period the command `u` is held, the estimate takes one Euler step
//! `delta_hat_(k+1) = delta_hat_k + h Gamma phi_k` (Eq. 8) and, while the mass slides,
//! `m x'' = u - delta` exactly. With `g_k = -K_D phi_k + delta_tilde_(k+1)` (`m phi'` just
//! after the sample) and `phi_(k+1) - phi_k = h g_k / m + R_k`, exactly
//!
//! `V_(k+1) - V_k = -h K_D phi_k^2 + t_k`,
//! `t_k = m phi_k R_k + m (phi_(k+1) - phi_k)^2 / 2 - h^2 Gamma phi_k^2 / 2`.
//!
//! `R_k` is the Taylor remainder of `phi` after its first derivative. Within a period
//! `x''' = 0`, so `phi'' = x_d''' + Lambda (x_d'' - x'')`, `phi''' = x_d'''' + Lambda x_d'''` and,
//! for the reference `x_d = v_r t + A sin(w t + p)`, `|phi''''| <= A w^4 (w + Lambda)`:
//!
//! `|R_k| <= R_bar = h^2 |phi''_k| / 2 + h^3 |phi'''_k| / 6 + h^4 A w^4 (w + Lambda) / 24`,
//! `-(m |phi_k| R_bar + h^2 Gamma phi_k^2 / 2) <= t_k`,
//! `t_k <= m |phi_k| R_bar + m (h |g_k| / m + R_bar)^2 / 2`.
//!
//! The `h^3` term matters where `phi''` passes through zero: there an expansion to `h^2`
//! alone, even doubled, is exceeded, in `f64` too. The test checks, for random masses, gains,
//! friction levels, initial states and smooth references:
//!
//! 1. per step, `V_(k+1) - V_k + h K_D phi_k^2 <=` the upper bound on `t_k` plus a rounding
//!    allowance `r_k`: `V` never increases by more than that, and decreases at the rate Eq. (6)
//!    predicts up to these second-order terms;
//! 2. over 1 s, `V(0) - V(T)` minus `D = sum_k h K_D phi_k^2` (the rectangle rule for the
//!    integral of `K_D phi^2`, which is what the identity sums to) lies within the summed
//!    bounds of either side plus `sum_k r_k`: `V` does not decrease faster than Eq. (6) says
//!    either. A fixed percentage would not do: the mismatch reaches 5.2 % of `D` in `f64`
//!    where the rates are highest, while its bound is a median 1.5 % of `D`.
//!
//! The departure from Eq. (6) is first order in `h` times the loop's rates, so the gains are
//! drawn with `K_D / m`, `Lambda` in 5..20 /s, `Gamma / K_D` in 1..20 /s and reference
//! frequencies up to 8 rad/s: all rates times `h` at most 0.02. The bounds are sharp. Observed
//! in `f64` over three runs of 5000 cases: in almost every case some step uses its whole bound
//! (up to rounding: a step where `phi` is near zero and `phi'' R_k > 0`); the energy balance
//! uses up to 98 % of its bound, which is a median 1.5 %, at most 6.5 %, of `D`.
//!
//! # Rounding
//!
//! `r_k` bounds how far the simulated step departs from the identity, for a scalar of machine
//! epsilon `eps` (a rounding errs by at most `eps / 2` relative to its result):
//!
//! - an error `d` of `phi_(k+1) - phi_k` moves `V` by at most
//!   `m d (|phi_k| + |phi_(k+1) - phi_k| + d / 2)`, since `V` is quadratic in `phi` (the `d^2`
//!   term matters when `phi` is itself a few ulps). `d` collects the plant's rounding of
//!   position and velocity in each of its sub-steps and of its net force, mass and friction
//!   level, and `h / m` times the command's error: the controller's `phi` (formed by about six
//!   roundings of terms up to `scale = |x_d'| + |x'| + Lambda (|x_d| + |x|)`) through `K_D`
//!   and `m Lambda`, and the rounding of the command's four terms and of the gains;
//! - an error `e` of the estimate's increment (half an ulp of `delta_hat`: in `f32` an
//!   increment `h Gamma phi` below that is lost; and the error of the controller's `phi`
//!   through `h Gamma`) adds exactly `-e (delta_tilde_k - e / 2) / Gamma`: its first-order
//!   effects through the command and through `delta_tilde^2` cancel;
//! - the test's own `f64` arithmetic (the reference, `phi` and `V`).
//!
//! Each count has a margin of about 2: in `f32`, compared with an exact (`f64`) step from the
//! same state, the actual departure stays under half of `r_k`.
//!
//! # What holds for `f32`
//!
//! Both checks hold for `f32` as stated, with `r_k` at `f32`'s epsilon, but `f32` resolves
//! less of them:
//!
//! - per step, `r_k` exceeds the predicted decrease `h K_D phi_k^2` at a third of the steps
//!   (median over cases; half at the 90th percentile; all of them in the worst cases). There,
//!   where `phi` is small, the check only bounds how much rounding can raise `V`; it does not
//!   show that `V` falls at Eq. (6)'s rate;
//! - the energy balance holds only to within `sum_k r_k`: a median 2 % of `D`, 8 % at the
//!   90th percentile, but up to 2.3 `D` when the adaptation increments `h Gamma |phi|` stay
//!   below half an ulp of `delta_hat` (small `Gamma / K_D`, high friction, slow references).
//!   The `f32` estimate then stalls, each lost increment moves `V` by `h |phi delta_tilde|`,
//!   and `V(0) - V(T)` was seen 18 % off `D`. That is the resolution of `f32`, not the law:
//!   in such cases `f32` cannot show that `V` decreases by the dissipated energy, only that
//!   any difference is within the rounding budget.
//!
//! In `f64` the same budget is below `5e-9 D`, so both claims are resolved in every case.
//!
//! Eq. (3) assumes the friction is `delta sgn(x')`, i.e. that the mass slides. While it is
//! stuck the contact force is anything in `[-delta, delta]` and `V' = -K_D phi^2` does not
//! follow, so the references move forward (`x_d' >= 0.7 v_r > 0`) and the initial errors are
//! small enough that the plant never stops; the test asserts that premise (the velocity is
//! linear within a period, so positive samples mean it slides throughout).

use proptest::prelude::*;
use stiction_controllers::{
    Controller, Measurement, Period, Reference, SlotineLi, SlotineLiConfig, VelocitySource,
};
use stiction_plants::*;

/// The control period (s).
const H: f64 = 1e-3;
/// Control periods per run (1 s).
const STEPS: usize = 1000;
/// The plant's integration sub-steps per period.
const SUBSTEPS: u32 = 10;

/// One random case, in SI units.
#[derive(Clone, Copy, Debug)]
struct Case {
    mass: f64,
    damping_rate: f64,
    lambda: f64,
    /// `Gamma / K_D` (1/s).
    adaptation_ratio: f64,
    friction: f64,
    speed: f64,
    wobble: f64,
    omega: f64,
    phase: f64,
    e0: f64,
    de0: f64,
    d0: f64,
}

impl Case {
    /// `K_D` (N s/m).
    fn damping(&self) -> f64 {
        self.damping_rate * self.mass
    }

    /// `Gamma` (N/m).
    fn gamma(&self) -> f64 {
        self.adaptation_ratio * self.damping()
    }

    /// The amplitude `A` (m) of the reference's sine, with `A w = wobble * v_r`.
    fn amplitude(&self) -> f64 {
        self.wobble * self.speed / self.omega
    }

    /// The reference `x_d = v_r t + A sin(w t + p)` at sample `k`: position and its first four
    /// derivatives.
    fn reference(&self, k: usize) -> [f64; 5] {
        let (a, t) = (self.amplitude(), k as f64 * H);
        let (s, co) = (self.omega * t + self.phase).sin_cos();
        let [w1, w2, w3, w4] = [1, 2, 3, 4].map(|n| a * self.omega.powi(n));
        [self.speed * t + a * s, self.speed + w1 * co, -w2 * s, -w3 * co, w4 * s]
    }

    /// The sliding variable `phi = e' + Lambda e` (m/s) at sample `k` for the plant at
    /// position `x` (m) and velocity `v` (m/s).
    fn phi(&self, k: usize, x: f64, v: f64) -> f64 {
        let [xd, vd, ..] = self.reference(k);
        (vd - v) + self.lambda * (xd - x)
    }

    /// `V` (J), Eq. (4), for the sliding variable `phi` and the estimate `estimate` (N).
    fn lyapunov(&self, phi: f64, estimate: f64) -> f64 {
        0.5 * self.mass * phi * phi + (self.friction - estimate).powi(2) / (2.0 * self.gamma())
    }
}

/// What the test sees of period `k`: the state at its start, the estimate before and after
/// the update, and the command held over it.
#[derive(Clone, Copy, Debug)]
struct Sample {
    k: usize,
    x: f64,
    v: f64,
    estimate_before: f64,
    estimate: f64,
    command: f64,
}

/// The bounds of one period (J).
#[derive(Clone, Copy, Debug)]
struct Bounds {
    /// `t_k <= above`.
    above: f64,
    /// `-t_k <= below`.
    below: f64,
    /// The rounding allowance `r_k`.
    rounding: f64,
}

/// The bounds on `t_k` and its rounding for period `s` of case `c`, simulated with a scalar of
/// machine epsilon `eps`; see the module docs.
fn bounds(c: &Case, eps: f64, s: &Sample) -> Bounds {
    let (m, k_d, gamma, lambda) = (c.mass, c.damping(), c.gamma(), c.lambda);
    let [xd, vd, ad, jd, sd] = c.reference(s.k);
    let (x, v, u) = (s.x, s.v, s.command);
    let phi = c.phi(s.k, x, v);
    let g = -k_d * phi + (c.friction - s.estimate);
    let net = u - c.friction;
    let phi2 = jd + lambda * (ad - net / m);
    let phi3 = sd + lambda * jd;
    let phi4_bound = c.amplitude() * c.omega.powi(4) * (c.omega + lambda);
    // R_bar, and the bound on |phi_(k+1) - phi_k| of the exact step.
    let remainder =
        phi2.abs() * H * H / 2.0 + phi3.abs() * H.powi(3) / 6.0 + phi4_bound * H.powi(4) / 24.0;
    let change = g.abs() * H / m + remainder;

    let scale = vd.abs() + v.abs() + lambda * (xd.abs() + x.abs());
    // The controller's phi: about six roundings of terms up to `scale`.
    let phi_error = 3.0 * eps * scale;
    // The estimate's increment: the sum's rounding (half an ulp of delta_hat), the controller's
    // phi through h Gamma, and the roundings of h, Gamma and their products with phi.
    let estimate_error =
        eps * s.estimate.abs() + H * gamma * phi_error + 2.0 * eps * H * gamma * phi.abs();
    // The command: the controller's phi through K_D and m Lambda, and its four terms and the
    // gains rounded.
    let terms = k_d * (lambda * (xd - x).abs() + (vd - v).abs())
        + s.estimate.abs()
        + m * (ad.abs() + lambda * (vd - v).abs());
    let command_error = (k_d + m * lambda) * phi_error + 4.0 * eps * terms;
    // The plant: position and velocity rounded in every sub-step (the position can be near
    // zero at the start and grow by h v), the friction level, the mass's reciprocal and the net
    // force rounded in the acceleration.
    let plant_error = f64::from(SUBSTEPS)
        * eps
        * (lambda * (x.abs() + H * v.abs()) + v.abs() + H * net.abs() / m)
        + H * eps * (c.friction + 2.0 * net.abs()) / m;
    // The error of phi_(k+1) - phi_k, with that of the test's own f64 phi; the test's f64 V
    // is good to a few of its ulps.
    let d = plant_error + H * command_error / m + 4.0 * f64::EPSILON * scale;
    let rounding = m * d * (phi.abs() + change + 0.5 * d)
        + estimate_error * ((c.friction - s.estimate_before).abs() + 0.5 * estimate_error) / gamma
        + 8.0 * f64::EPSILON * c.lyapunov(phi, s.estimate_before);
    Bounds {
        above: m * phi.abs() * remainder + 0.5 * m * change * change,
        below: m * phi.abs() * remainder + 0.5 * H * H * gamma * phi * phi,
        rounding,
    }
}

/// What a run measured.
#[derive(Clone, Copy, Debug)]
struct Outcome {
    /// The largest `(V_(k+1) - V_k + h K_D phi_k^2) / (above + rounding)` over the steps.
    worst_step: f64,
    /// `(V(0) - V(T) - D) / D`.
    mismatch: f64,
    /// The share of its bound that the energy balance's mismatch uses.
    balance: f64,
    /// The smallest sampled plant velocity (m/s).
    slowest: f64,
}

/// A relative initial error of magnitude 0.05 to 0.15, either sign: large enough
/// that V(0) is the initial error's, not the discretisation's.
fn initial() -> impl Strategy<Value = f64> {
    (0.05..0.15f64, prop::bool::ANY).prop_map(|(a, s)| if s { a } else { -a })
}

/// A random case: the loop's rates times `h` stay at most 0.02 (see the module docs).
fn case() -> impl Strategy<Value = Case> {
    (
        (0.02..0.5f64, 5.0..20.0f64, 5.0..20.0f64, 1.0..20.0f64, 0.0..30.0f64),
        (0.01..0.05f64, 0.0..0.3f64, 1.0..8.0f64, 0.0..6.3f64),
        (initial(), initial(), initial()),
    )
        .prop_map(
            |(
                (mass, damping_rate, lambda, adaptation_ratio, fr),
                (speed, wobble, omega, phase),
                (e, de, d),
            )| {
                let gamma = adaptation_ratio * damping_rate * mass;
                Case {
                    mass,
                    damping_rate,
                    lambda,
                    adaptation_ratio,
                    friction: fr * mass,
                    speed,
                    wobble,
                    omega,
                    phase,
                    e0: e * speed / lambda,
                    de0: de * speed,
                    d0: d * speed * (mass * gamma).sqrt(),
                }
            },
        )
}

macro_rules! lyapunov_tests {
    ($t:ident) => {
        mod $t {
            use super::*;

            /// Runs case `c` with the law and the plant in this scalar.
            fn run(c: &Case) -> Outcome {
                let config = SlotineLiConfig {
                    velocity: VelocitySource::Measured,
                    initial_estimate: (c.friction + c.d0) as $t,
                    ..SlotineLiConfig::new(
                        c.mass as $t,
                        c.damping() as $t,
                        c.lambda as $t,
                        c.gamma() as $t,
                    )
                };
                let period = Period::new(H as $t).unwrap();
                let mut law = SlotineLi::new(config, period).unwrap();
                let plant = ActuatorConfig {
                    mass: c.mass as $t,
                    force_constant: 1.0,
                    current_limit: <$t>::INFINITY,
                    period,
                    substeps: SUBSTEPS,
                    ..ActuatorConfig::paper()
                };
                let friction = CoulombConfig::new(c.friction as $t).build().unwrap();
                let mut coil = Actuator::new(plant, friction).unwrap();
                let [x0, v0, ..] = c.reference(0);
                coil.reset(State { position: (x0 - c.e0) as $t, velocity: (v0 - c.de0) as $t });

                let mut outcome = Outcome {
                    worst_step: f64::NEG_INFINITY,
                    mismatch: 0.0,
                    balance: 0.0,
                    slowest: f64::INFINITY,
                };
                let (mut above, mut below, mut dissipated) = (0.0, 0.0, 0.0);
                let start = coil.state();
                let phi_start = c.phi(0, start.position as f64, start.velocity as f64);
                let mut v_now = c.lyapunov(phi_start, law.estimate() as f64);
                let v_start = v_now;
                for k in 0..STEPS {
                    let [xd, vd, ad, ..] = c.reference(k);
                    let state = coil.state();
                    let (x, v) = (state.position as f64, state.velocity as f64);
                    let estimate_before = law.estimate() as f64;
                    let phi = c.phi(k, x, v);
                    let r = Reference::new(xd as $t, vd as $t, ad as $t);
                    let measured = Measurement::new(state.position, state.velocity);
                    let out = law.step(&r, &measured);
                    let sample = Sample {
                        k,
                        x,
                        v,
                        estimate_before,
                        estimate: law.estimate() as f64,
                        command: out.command as f64,
                    };
                    let b = bounds(c, <$t>::EPSILON as f64, &sample);
                    let next = coil.step(out.command);
                    outcome.slowest = outcome.slowest.min(v).min(next.velocity as f64);
                    let phi_next = c.phi(k + 1, next.position as f64, next.velocity as f64);
                    let v_next = c.lyapunov(phi_next, sample.estimate);
                    let decrease = H * c.damping() * phi * phi;
                    let excess = (v_next - v_now) + decrease;
                    outcome.worst_step = outcome.worst_step.max(excess / (b.above + b.rounding));
                    above += b.above + b.rounding;
                    below += b.below + b.rounding;
                    dissipated += decrease;
                    v_now = v_next;
                }
                // V(0) - V(T) - D = -(the sum of the excesses).
                let balance = (v_start - v_now) - dissipated;
                outcome.mismatch = balance / dissipated;
                outcome.balance = if balance > 0.0 { balance / below } else { -balance / above };
                outcome
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]

                #[test]
                fn lyapunov_function_decreases_as_eq_6_predicts(c in case()) {
                    let o = run(&c);
                    prop_assert!(o.slowest > 0.0, "the plant stopped: Eq. (3) does not apply");
                    let worst = o.worst_step;
                    prop_assert!(worst <= 1.0, "a step exceeded its bound {worst}x");
                    prop_assert!(
                        o.balance <= 1.0,
                        "energy balance off by {} of D, {}x its bound",
                        o.mismatch,
                        o.balance
                    );
                }
            }
        }
    };
}

lyapunov_tests!(f64);
lyapunov_tests!(f32);
