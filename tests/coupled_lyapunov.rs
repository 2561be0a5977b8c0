//! The manipulator form of Slotine-Li ([`MultiAxisSlotineLi`] with the [`PrpsRegressor`]) on
//! the coupled 3-PRPS ([`PrpsBody`] on a [`CoupledPlant`]): the Lyapunov function decreases as
//! `V' = -sᵀ K_D s` up to the discretisation, and the estimates converge under a persistently
//! exciting path.
//!
//! The plant is driven in force (`K_t = 1`, no current limit), so the law's command is the
//! joint force. Its friction is [`Coulomb`] with a viscous part, `F_c sgn(q') + F_v q'` per
//! joint, which is the regressor's friction model exactly while every joint slides; the
//! Lyapunov test keeps every joint moving in one direction (the premise, asserted), the
//! convergence test has viscous friction only (no stiction: a joint passes through rest).
//!
//! To see `V` within a control period, the plant runs at the sub-step `h / 10` with one
//! integration step per period and is stepped ten times per control period with the law's
//! command held: the same Heun steps as a plant at `h` with ten sub-steps.

use nalgebra::SVector;
use proptest::prelude::*;
use stiction::controllers::{Measurement, MultiAxisConfig, MultiAxisSlotineLi, Reference};
use stiction::dynamics::{PRPS_PARAMETERS, PrpsBody, PrpsParameters, PrpsRegressor};
use stiction::plants::{
    Coulomb, CoulombConfig, CoupledConfig, CoupledPlant, JointConfig, Period, RigidBody,
};
use stiction_testkit::lyapunov::{Accounting, Tally};

type Joints = SVector<f64, 6>;
type Law = MultiAxisSlotineLi<f64, PrpsRegressor, 6, PRPS_PARAMETERS>;
type Plant = CoupledPlant<f64, PrpsBody, Coulomb<f64>, 6>;

/// The control period (s), unless a test says otherwise.
const H: f64 = 1e-3;
/// Integration sub-steps per control period.
const SUBSTEPS: usize = 10;
/// The effective mass of every joint at home (kg), the paper's.
const MASS: f64 = 0.044;

/// A joint path from home, `q_d(t) = v t + Σ A (sin(w t + p) - sin p)` per joint.
#[derive(Clone, Copy, Debug)]
struct Path {
    /// Per joint the drift `v` (m/s).
    drift: [f64; 6],
    /// Per joint `(amplitude A (m), frequency w (rad/s), phase p)` of each sine.
    waves: [[(f64, f64, f64); 3]; 6],
}

impl Path {
    /// Position, velocity and acceleration at `t` (s).
    fn at(&self, t: f64) -> [Joints; 3] {
        let drift = Joints::from(self.drift);
        let mut out = [drift * t, drift, Joints::zeros()];
        for (j, waves) in self.waves.iter().enumerate() {
            for &(amp, w, p) in waves {
                let (s, c) = (w * t + p).sin_cos();
                out[0][j] += amp * (s - p.sin());
                out[1][j] += amp * w * c;
                out[2][j] -= amp * w * w * s;
            }
        }
        out
    }
}

/// The closed loop: the coupled plant, the law, the true parameters and what the test needs to
/// evaluate the model apart from the plant and the law.
struct Loop {
    plant: Plant,
    law: Law,
    /// The body the test evaluates `M`, `C`, `g` on (its own forward-kinematics warm start).
    model: PrpsBody,
    truth: PrpsParameters,
    coulomb: f64,
    viscous: f64,
    path: Path,
    /// The control period (s).
    h: f64,
    /// The signs of the joints' initial velocities.
    directions: Joints,
}

impl Loop {
    /// The plant at the path's start offset by `offset` (m) and `rate` (m/s), under a law of
    /// `config` with `coulomb` (N) and `viscous` (N s/m) friction on every joint.
    fn new(
        path: Path,
        h: f64,
        (coulomb, viscous): (f64, f64),
        config: MultiAxisConfig<f64, 6, PRPS_PARAMETERS>,
        (offset, rate): (Joints, Joints),
    ) -> Self {
        let body = PrpsBody::paper();
        let joint = JointConfig { force_constant: 1.0, current_limit: f64::INFINITY };
        let substep = Period::new(h / SUBSTEPS as f64).unwrap();
        let config_plant = CoupledConfig { joints: [joint; 6], period: substep, substeps: 1 };
        let friction = CoulombConfig { coulomb, viscous }.build().unwrap();
        let mut plant = CoupledPlant::new(config_plant, body.clone(), [friction; 6]).unwrap();
        let [q0, v0, _] = path.at(0.0);
        plant.reset(&(q0 + offset), &(v0 + rate));
        let truth = PrpsRegressor::parameters(&body, [coulomb; 6], [viscous; 6]);
        let law = MultiAxisSlotineLi::new(
            config,
            PrpsRegressor::new(body.clone()),
            Period::new(h).unwrap(),
        )
        .unwrap();
        let directions = plant.velocities().map(f64::signum);
        Self { plant, law, model: body, truth, coulomb, viscous, path, h, directions }
    }

    /// `s = q_r' - q'`, `q_r'` and `q_r''` at time `t` for the joints at `(q, v)`.
    fn sliding(&self, t: f64, q: &Joints, v: &Joints) -> [Joints; 3] {
        let lambda = &self.law.config().lambda;
        let [qd, vd, ad] = self.path.at(t);
        let vr = vd + (qd - q).component_mul(lambda);
        let ar = ad + (vd - v).component_mul(lambda);
        [vr - v, vr, ar]
    }

    /// What the model needs, `N = M q_r'' + C q_r' + g + F_c sgn(q') + F_v q'`, from the body's
    /// matrices (not from the regressor).
    fn needed(&self, q: &Joints, v: &Joints, vr: &Joints, ar: &Joints) -> Joints {
        // `signum` is the sign of a sliding joint's velocity, and the test keeps them sliding.
        let friction = v.map(|x| self.coulomb * x.signum() + self.viscous * x);
        let m = &self.model;
        m.mass_matrix(q) * ar + m.coriolis_matrix(q, v) * vr + m.gravity(q) + friction
    }

    /// `dS/dt` for `S = ½ sᵀ M s` at time `t` under the held force `u`: `sᵀ (N - u)` (the
    /// skew-symmetry of `M' - 2C` removes `½ sᵀ (M' - 2C) s`), and `S`.
    fn power(&self, t: f64, u: &Joints) -> (f64, f64) {
        let (q, v) = (self.plant.positions(), self.plant.velocities());
        let [s, vr, ar] = self.sliding(t, &q, &v);
        let kinetic = 0.5 * s.dot(&(self.model.mass_matrix(&q) * s));
        (s.dot(&(self.needed(&q, &v, &vr, &ar) - u)), kinetic)
    }

    /// `½ ãᵀ Γ⁻¹ ã`.
    fn adaptation(&self) -> f64 {
        let error = self.truth - self.law.estimate();
        0.5 * error.component_div(&self.law.config().gamma).dot(&error)
    }

    /// Runs control period `k`, and returns its accounting and the smallest `q'_j sgn(q'_j(0))`
    /// over the joints at the sub-step points (m/s): positive while every joint slides on in its
    /// first direction.
    fn period(&mut self, k: usize) -> (Accounting, f64) {
        let (h, dt) = (self.h, self.h / SUBSTEPS as f64);
        let t = k as f64 * h;
        let (q, v) = (self.plant.positions(), self.plant.velocities());
        let [qd, vd, ad] = self.path.at(t);
        let [s, ..] = self.sliding(t, &q, &v);
        let estimate_before = *self.law.estimate();
        let adaptation_before = self.adaptation();
        let reference = Reference { position: qd, velocity: vd, acceleration: ad };
        let u = self.law.step(&reference, &Measurement { position: q, velocity: v }).command;
        // The law's own increment `h Γ Yᵀ s`: `½ h² |Yᵀ s|²_Γ` is `½ dᵀ Γ⁻¹ d`.
        let increment = self.law.estimate() - estimate_before;
        let gamma = self.law.config().gamma;
        // f = dS/dt at every sub-step point, the held force throughout.
        let mut f = [0.0; SUBSTEPS + 1];
        let (f0, kinetic_before) = self.power(t, &u);
        f[0] = f0;
        let mut kinetic_after = kinetic_before;
        let mut slowest = f64::INFINITY;
        for (j, fj) in f.iter_mut().enumerate().skip(1) {
            self.plant.step(&u.into());
            (*fj, kinetic_after) = self.power(t + j as f64 * dt, &u);
            slowest = slowest.min(self.plant.velocities().component_mul(&self.directions).min());
        }
        let before = kinetic_before + adaptation_before;
        let after = kinetic_after + self.adaptation();
        let kd = self.law.config().kd;
        let dissipated = h * s.dot(&kd.component_mul(&s));
        let adaptation = 0.5 * increment.component_div(&gamma).dot(&increment);
        let mut accounting = Accounting::new(h, (before, after), &f, dissipated, adaptation);
        // The forward kinematics' tolerance (see the Lyapunov test).
        accounting.rounding += 1e-11 * (kinetic_before + kinetic_after + accounting.power);
        (accounting, slowest)
    }
}

/// The gains of the law and the spread of its initial estimates.
#[derive(Clone, Copy, Debug)]
struct Case {
    /// `K_D / m` per joint (1/s).
    damping_rate: [f64; 6],
    lambda: [f64; 6],
    /// `Γ` per parameter, relative to [`base_gamma`].
    gamma: [f64; PRPS_PARAMETERS],
    /// The initial estimates' errors, relative to each parameter's scale.
    initial: [f64; PRPS_PARAMETERS],
    /// The drifts' directions.
    directions: [bool; 6],
    /// The drifts' speeds (m/s).
    speeds: [f64; 6],
    phases: [f64; 6],
    /// The initial position errors relative to `speed / Λ` and velocity errors relative to the
    /// speed.
    offsets: [(f64, f64); 6],
}

/// Each parameter's scale: its value, but for the inertia products (zero for the disc) the
/// plate's inertia about a diameter, and for the Coulomb levels at least [`COULOMB`] (the
/// convergence test's are zero).
fn scales(truth: &PrpsParameters) -> PrpsParameters {
    let mut scale = *truth;
    for k in 4..7 {
        scale[k] = truth[1];
    }
    for k in 13..19 {
        scale[k] = truth[k].max(COULOMB);
    }
    scale
}

/// The Lyapunov test's adaptation gains, which each case scales: `Γ_i = 3e-4 / scale_i`, so
/// that one unit (N m/s) of `(Yᵀ s)_i` moves each estimate by the same share of its scale.
fn base_gamma(truth: &PrpsParameters) -> PrpsParameters {
    scales(truth).map(|x| 1.0 / x) * 3e-4
}

fn case() -> impl Strategy<Value = Case> {
    (
        (prop::array::uniform6(20.0f64..60.0), prop::array::uniform6(10.0f64..40.0)),
        prop::array::uniform25(0.25f64..4.0),
        prop::array::uniform25(-0.01f64..0.01),
        (prop::array::uniform6(prop::bool::ANY), prop::array::uniform6(0.008f64..0.012)),
        prop::array::uniform6(0.0f64..6.3),
        prop::array::uniform6((-0.1f64..0.1, -0.1f64..0.1)),
    )
        .prop_map(
            |((damping_rate, lambda), gamma, initial, (directions, speeds), phases, offsets)| {
                Case { damping_rate, lambda, gamma, initial, directions, speeds, phases, offsets }
            },
        )
}

/// The loop of case `c` at control period `h`.
fn closed_loop(c: &Case, h: f64) -> Loop {
    let path = Path {
        drift: core::array::from_fn(|j| if c.directions[j] { c.speeds[j] } else { -c.speeds[j] }),
        // Velocity wobble at most 0.1 + 0.05 + 0.05 of the drift: the joints keep moving.
        waves: core::array::from_fn(|j| {
            let v = c.speeds[j];
            [
                (0.1 * v / 15.0, 15.0, c.phases[j]),
                (0.05 * v / 40.0, 40.0, 2.0 * c.phases[j]),
                (0.05 * v / 7.0, 7.0, 0.5),
            ]
        }),
    };
    let truth = PrpsRegressor::parameters(&PrpsBody::paper(), [COULOMB; 6], [VISCOUS; 6]);
    let scale = scales(&truth);
    let gamma = base_gamma(&truth).component_mul(&PrpsParameters::from(c.gamma));
    let config = MultiAxisConfig {
        kd: Joints::from(c.damping_rate) * MASS,
        lambda: Joints::from(c.lambda),
        gamma,
        initial_estimate: truth + scale.component_mul(&PrpsParameters::from(c.initial)),
        ..MultiAxisConfig::uniform(0.0, 1.0, 0.0)
    };
    let offset = Joints::from_fn(|j, _| c.offsets[j].0 * c.speeds[j] / c.lambda[j]);
    let rate = Joints::from_fn(|j, _| c.offsets[j].1 * c.speeds[j]);
    Loop::new(path, h, (COULOMB, VISCOUS), config, (offset, rate))
}

/// Each joint's Coulomb level (N) and viscous coefficient (N s/m) in the Lyapunov test.
const COULOMB: f64 = 0.2;
const VISCOUS: f64 = 0.08;
/// The Lyapunov test's horizon (s).
const HORIZON: f64 = 0.1;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// The Lyapunov identity of the sampled loop, checked per period over 0.1 s at
    /// `h = 1 ms` and at `h / 2`: the approach of `controllers/tests/manipulator.rs` (the
    /// two-link arm), whose bound is derived as in `tests/lyapunov.rs` (the one-axis law):
    /// an exact identity for one period, its discretisation terms explicit, the remainder
    /// bounded.
    ///
    /// # The sampled identity
    ///
    /// Over period `k` the force `u_k = Y_k â_(k+1) + K_D s_k` is held and `â` has taken its
    /// Euler step `â_(k+1) = â_k + h Γ Y_kᵀ s_k` (no projection: the bounds are infinite, so
    /// the clamp never acts). With `f(t) = dS/dt = sᵀ (N(t) - u_k)` for `S = ½ sᵀ M s` and
    /// `N = M q_r'' + C q_r' + g + F = Y a` (the skew-symmetry of `M' - 2C`, tested in
    /// `tests/dynamics.rs`, gives this), `f_k = s_kᵀ (Y_k ã_(k+1) - K_D s_k)`, and the
    /// adaptation term changes by exactly `-h ã_(k+1)ᵀ Y_kᵀ s_k - h²/2 |Y_kᵀ s_k|²_Γ`. Hence,
    /// exactly,
    ///
    /// `V_(k+1) - V_k = -h s_kᵀ K_D s_k + ∫_0^h (f(t) - f_k) dt - h²/2 |Y_kᵀ s_k|²_Γ`:
    ///
    /// Eq. (6) plus two discretisation terms. The trapezoid rule gives the integral as
    /// `h/2 (f(t_(k+1)-) - f_k)` with remainder `-h³/12 f''(ξ)`, so the test asserts
    ///
    /// `|V_(k+1) - V_k + h s_kᵀ K_D s_k - [h/2 (f(t_(k+1)-) - f_k) - h²/2 |Y_kᵀ s_k|²_Γ]|
    ///   <= 2 h³/12 max|f''| + r_k`,
    ///
    /// with `max|f''|` over the period from the second differences of `f` at the ten
    /// sub-steps (a factor 2 for the sampling of the maximum). `r_k` allows
    /// `64 eps (V_k + V_(k+1) + h max|f|)` for the test's own roundings (as the arm's) and
    /// `1e-11 (S_k + S_(k+1) + h max|f|)` for forward kinematics: the body's `J` depends on
    /// the warm start within a relative 1e-12 (see [`PrpsBody`]), so `M` (through `J^-1` twice)
    /// within 2e-12 in the test's `S` and in the plant's forces, fivefold. `f` comes from the
    /// body's matrices, not from the regressor; the plant's Heun steps are not the exact flow,
    /// but their error (third order per sub-step) stays inside the margin: the worst period
    /// used 0.5002 of its bound (the trapezoid remainder is nearly `h³/12 f''` itself).
    /// A regressor that is not the model leaves a first-order term `h sᵀ Y (a - a_model)`:
    /// with gravity 1 % off in the law's body, periods exceed the bound a millionfold.
    ///
    /// Over the run, `V` falls by `D = Σ h sᵀ K_D s` up to the summed discretisation terms,
    /// `Σ (|h/2 (f(t_(k+1)-) - f_k)| + h²/2 |Y_kᵀ s_k|²_Γ) + bounds`, which bounds
    /// `|V(0) - V(T) - D|`. Its share of `D` is first order in `h` but depends on the gains
    /// (measured over two runs of 16 cases: 2 % to 94 % at `h = 1 ms`), so instead of a fixed
    /// percentage the test runs every case again at `h / 2` and asserts the share at most 0.6
    /// times that at `h` (0.5 to first order; measured 0.46 to 0.53); `V(0) - V(T)` was within
    /// 7.5 % of `D`.
    ///
    /// Premises (asserted): every joint slides in one direction throughout (the drift is
    /// 8 to 12 mm/s per joint, the sines' velocity at most a fifth of it, the initial errors
    /// a tenth), so the plant's Coulomb friction is the regressor's `F_c sgn(q')`; the
    /// horizon keeps the joints within 1.5 mm of home, inside the strokes.
    #[test]
    fn lyapunov_function_decreases_as_eq_6_predicts(c in case()) {
        let measure = |h: f64| {
            let mut lp = closed_loop(&c, h);
            let mut tally = Tally::default();
            let mut slowest = f64::INFINITY;
            let steps = (HORIZON / h).round() as usize;
            for k in 0..steps {
                let (p, period_slowest) = lp.period(k);
                tally.add(&p);
                slowest = slowest.min(period_slowest);
            }
            (tally.worst, tally.share(), tally.excess_share(), slowest > 0.0)
        };
        let (worst, share, excess, moving) = measure(H);
        let (worst_half, share_half, _, moving_half) = measure(H / 2.0);
        prop_assert!(moving && moving_half, "a joint stopped: V' = -sᵀ K_D s does not apply");
        prop_assert!(
            worst <= 1.0 && worst_half <= 1.0,
            "a period exceeded its bound {worst}x, {worst_half}x"
        );
        prop_assert!(share_half <= 0.6 * share, "{share} at h, {share_half} at h / 2");
        prop_assert!(excess < 1.0, "V did not fall: V(T) - V(0) = ({excess} - 1) D");
    }
}

impl Loop {
    /// Runs control period `k` without the accounting, and returns the tracking error at its
    /// start and the model error `Y ã` the law's estimates leave there.
    fn track(&mut self, k: usize) -> (Joints, Joints) {
        let t = k as f64 * self.h;
        let (q, v) = (self.plant.positions(), self.plant.velocities());
        let [qd, vd, ad] = self.path.at(t);
        let [_, vr, ar] = self.sliding(t, &q, &v);
        let reference = Reference { position: qd, velocity: vd, acceleration: ad };
        let measurement = Measurement { position: q, velocity: v };
        let u = self.law.step(&reference, &measurement).command;
        // The model with the estimates against the model itself, from the body's matrices.
        let error =
            self.needed(&q, &v, &vr, &ar) - (u - self.law.config().kd.component_mul(&(vr - v)));
        for _ in 0..SUBSTEPS {
            self.plant.step(&u.into());
        }
        (qd - q, error)
    }
}

/// The convergence test's path: three sines per joint, up to 1.2 mm, at incommensurate
/// frequencies from 5 to 48 rad/s, about home.
fn exciting() -> Path {
    let waves = core::array::from_fn(|j| {
        let j = j as f64;
        [(6e-4, 5.0 + 1.3 * j, j), (4e-4, 13.0 + 2.1 * j, 2.0 * j), (2e-4, 29.0 + 3.7 * j, 0.5 * j)]
    });
    Path { drift: [0.0; 6], waves }
}

/// The mean of each regressor column's squared norm along `path` over 1 s, where the joints
/// follow it exactly.
fn column_power(path: &Path) -> PrpsParameters {
    use stiction::controllers::{Regressor, RegressorSignals};
    let regressor = PrpsRegressor::new(PrpsBody::paper());
    let mut power = PrpsParameters::zeros();
    for k in 0..1000 {
        let [q, v, a] = path.at(k as f64 * H);
        let signals = RegressorSignals {
            position: q,
            velocity: v,
            command_velocity: v,
            reference_velocity: v,
            reference_acceleration: a,
        };
        let y = regressor.regressor(&signals);
        for i in 0..PRPS_PARAMETERS {
            power[i] += y.column(i).norm_squared() / 1000.0;
        }
    }
    power
}

/// Under a persistently exciting path the estimates converge: the excited combination of
/// them, the model error `Y ã` along the path, goes to zero, with the tracking error and the
/// parameter error `ãᵀ Γ⁻¹ ã`.
///
/// The friction is viscous only (`F_v` = 0.08 N s/m, no Coulomb level: the joints reverse,
/// and stiction would hold them off the model); the estimates start 30 % of each parameter's
/// scale off, the Coulomb levels at 0.05 N. `K_D / m = 40 /s`, `Λ = 20 /s`, and
/// `Γ_i = r K_D / <|Y_i|²>` with `r = 5 /s` and `<|Y_i|²>` the mean squared norm of column
/// `i` along the path: in the quasi-static loop `s ≈ Y ã / K_D`, so each parameter alone would
/// adapt at the rate `r`.
///
/// Measured over 10 s: `ãᵀ Γ⁻¹ ã` falls from 5.9e-3 to 1.35e-5 (a factor 436); the RMS of
/// `|Y ã|` from 73 mN in the first second to 4.5 mN in the tenth (16x), still falling by a
/// quarter per second; the RMS tracking error from 1.6 mm to 46 um (35x). The gravity-loaded
/// masses are identified (the plate's within 1.8 %, the vertical stages' within 0.8 %), the
/// carriages' within 16 %, the Coulomb levels (zero) within 4 mN; but not all 25 parameters:
/// the inertia tensor's estimates are up to 57 % of `I_xx` off (the plate turns by tens of
/// mrad only), and on sines the viscous columns `q'` are nearly collinear with the Coulomb
/// columns `sgn(q')`: after 10 s the viscous estimates are still 3 to 6 times their value off
/// (down from 40 to 56 times after the first second's transient). So the test asserts the
/// excited combination, with about a factor 3 to 4 of margin on each measured factor: `ãᵀ Γ⁻¹ ã`
/// down 100-fold, `|Y ã|` 5-fold and the tracking error 10-fold from the first second to the
/// last, both still falling over the last second, and the gravity-loaded masses within 5 %.
#[test]
fn estimates_converge_under_persistent_excitation() {
    let truth = PrpsRegressor::parameters(&PrpsBody::paper(), [0.0; 6], [VISCOUS; 6]);
    let scale = scales(&truth);
    let mut initial = truth;
    for i in 0..PRPS_PARAMETERS {
        initial[i] += 0.3 * scale[i] * if i % 2 == 0 { 1.0 } else { -1.0 };
    }
    for j in 13..19 {
        initial[j] = 0.05;
    }
    let path = exciting();
    let kd = 40.0 * MASS;
    let gamma = column_power(&path).map(|p| 5.0 * kd / p);
    let config = MultiAxisConfig {
        kd: Joints::repeat(kd),
        lambda: Joints::repeat(20.0),
        gamma,
        initial_estimate: initial,
        ..MultiAxisConfig::uniform(0.0, 1.0, 0.0)
    };
    let mut lp = Loop::new(path, H, (0.0, VISCOUS), config, (Joints::zeros(), Joints::zeros()));
    let parameter_error = |lp: &Loop| {
        let error = lp.truth - lp.law.estimate();
        error.component_div(&gamma).dot(&error)
    };
    let start = parameter_error(&lp);
    // Per second: the RMS tracking error (m) and the RMS model error (N).
    let seconds: Vec<(f64, f64)> = (0..10)
        .map(|second| {
            let (mut tracking, mut model) = (0.0, 0.0);
            for k in 0..1000 {
                let (e, y) = lp.track(second * 1000 + k);
                tracking += e.norm_squared() / 1000.0;
                model += y.norm_squared() / 1000.0;
            }
            (tracking.sqrt(), model.sqrt())
        })
        .collect();
    let end = parameter_error(&lp);
    let [first, .., before, last] = seconds[..] else { unreachable!() };
    println!("a~ G a~ {start:.3e} -> {end:.3e}; per second (tracking m, |Y a~| N) {seconds:.3?}");
    assert!(end < start / 100.0, "{start:e} -> {end:e}");
    assert!(last.1 < first.1 / 5.0 && last.1 < before.1, "|Y a~| {seconds:?}");
    assert!(last.0 < first.0 / 10.0 && last.0 < before.0, "tracking {seconds:?}");
    let estimate = lp.law.estimate();
    for i in [0, 10, 11, 12] {
        let relative = (estimate[i] - truth[i]) / truth[i];
        assert!(relative.abs() < 0.05, "parameter {i}: {relative}");
    }
}
