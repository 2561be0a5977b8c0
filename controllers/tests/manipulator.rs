//! The manipulator form of Slotine-Li ([`MultiAxisSlotineLi`] with a coupled [`Regressor`]) on a
//! two-link planar arm in a vertical plane, written here: the regressor is linear in the
//! parameters, the Lyapunov function decreases as `V' = -sᵀ K_D s` up to the discretisation,
//! the estimates converge under a persistently exciting path, and the projection keeps them
//! within their bounds.
//!
//! # The arm
//!
//! Joints `q = (q0, q1)` (rad), the second link's angle relative to the first. With
//! `c = cos q1`, `s1 = sin q1`, nine parameters `a`:
//!
//! ```text
//! M(q)     = [[a0 + 2 a2 c, a1 + a2 c], [a1 + a2 c, a1]]
//! C(q, q') = a2 s1 [[-q1', -(q0' + q1')], [q0', 0]]          (Christoffel: M' - 2C is skew)
//! g(q)     = [a3 cos q0 + a4 cos(q0 + q1), a4 cos(q0 + q1)]
//! F(q')    = [a5 tanh(q0' / w) + a7 q0', a6 tanh(q1' / w) + a8 q1']
//! ```
//!
//! `a0..a2` are the lumped inertias (kg m²), `a3, a4` the gravity moments (N m), `a5, a6` the
//! Coulomb levels (N m) and `a7, a8` the viscous coefficients (N m s). The Coulomb friction is
//! smooth (`tanh` over `w = 0.05` rad/s, the same shape in the regressor), so it lies in the
//! model's span and the plant has no stiction: the premise of `V' = -sᵀ K_D s`.

use approx::assert_relative_eq;
use nalgebra::{Matrix2, SMatrix, SVector, Vector2};
use proptest::prelude::*;
use stiction_controllers::{
    Measurement, MultiAxisConfig, MultiAxisSlotineLi, Period, Reference, Regressor,
    RegressorSignals, SignShape,
};
use stiction_testkit::lyapunov::{Accounting, Tally};

const P: usize = 9;
type Params = SVector<f64, P>;
/// Width of the smooth Coulomb friction (rad/s).
const WIDTH: f64 = 0.05;
/// The control period (s), unless a test says otherwise, and the plant's RK4 sub-steps per
/// period.
const H: f64 = 1e-3;
const SUBSTEPS: usize = 10;

/// The true parameters (a light arm: det M >= a0 a1 - a1² - a2² = 0.015 kg² m⁴ > 0).
fn truth() -> Params {
    Params::from([0.35, 0.06, 0.05, 2.0, 0.5, 0.3, 0.2, 0.1, 0.05])
}

/// The adaptation gains the tests scale (`Γ` per parameter): larger for the parameters whose
/// regressor columns are small against their value.
const BASE_GAMMA: [f64; P] = [0.5, 0.1, 0.1, 5.0, 2.0, 1.0, 1.0, 0.5, 0.5];

fn mass(a: &Params, q: &Vector2<f64>) -> Matrix2<f64> {
    let c = q[1].cos();
    Matrix2::new(a[0] + 2.0 * a[2] * c, a[1] + a[2] * c, a[1] + a[2] * c, a[1])
}

fn coriolis(a: &Params, q: &Vector2<f64>, v: &Vector2<f64>) -> Matrix2<f64> {
    Matrix2::new(-v[1], -(v[0] + v[1]), v[0], 0.0) * (a[2] * q[1].sin())
}

fn gravity(a: &Params, q: &Vector2<f64>) -> Vector2<f64> {
    let both = a[4] * (q[0] + q[1]).cos();
    Vector2::new(a[3] * q[0].cos() + both, both)
}

fn friction(a: &Params, v: &Vector2<f64>) -> Vector2<f64> {
    let coulomb = |x: f64| (x / WIDTH).tanh();
    Vector2::new(a[5] * coulomb(v[0]) + a[7] * v[0], a[6] * coulomb(v[1]) + a[8] * v[1])
}

/// `M q_r'' + C q_r' + g + F`: what the model needs, directly from its matrices.
fn needed(
    a: &Params,
    q: &Vector2<f64>,
    v: &Vector2<f64>,
    vr: &Vector2<f64>,
    ar: &Vector2<f64>,
) -> Vector2<f64> {
    mass(a, q) * ar + coriolis(a, q, v) * vr + gravity(a, q) + friction(a, v)
}

/// The arm's regressor, written out column by column from the model above.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Arm;

impl Regressor<f64, 2, P> for Arm {
    fn regressor(&self, x: &RegressorSignals<f64, 2>) -> SMatrix<f64, 2, P> {
        let (q, v, vr, ar) =
            (x.position, x.velocity, x.reference_velocity, x.reference_acceleration);
        let (c, s1) = (q[1].cos(), q[1].sin());
        let sign = SignShape::Tanh { width: WIDTH };
        let both = (q[0] + q[1]).cos();
        let inertia0 = c * (2.0 * ar[0] + ar[1]) - s1 * (v[1] * vr[0] + (v[0] + v[1]) * vr[1]);
        let inertia1 = c * ar[0] + s1 * v[0] * vr[0];
        #[rustfmt::skip]
        let y = SMatrix::<f64, 2, P>::from_row_slice(&[
            ar[0], ar[1],         inertia0, q[0].cos(), both, sign.sign(v[0]), 0.0,             v[0], 0.0,
            0.0,   ar[0] + ar[1], inertia1, 0.0,        both, 0.0,             sign.sign(v[1]), 0.0,  v[1],
        ]);
        y
    }
}

fn signals(
    q: Vector2<f64>,
    v: Vector2<f64>,
    vr: Vector2<f64>,
    ar: Vector2<f64>,
) -> RegressorSignals<f64, 2> {
    RegressorSignals {
        position: q,
        velocity: v,
        command_velocity: vr,
        reference_velocity: vr,
        reference_acceleration: ar,
    }
}

fn vector2() -> impl Strategy<Value = Vector2<f64>> {
    (-3.0f64..3.0, -3.0f64..3.0).prop_map(|(a, b)| Vector2::new(a, b))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// `Y a` is the model's `M q_r'' + C q_r' + g + F` for random arguments and parameters
    /// (linear in `a`: the regressor does not depend on it). With parameters up to 2 and
    /// signals up to 3, each row sums about ten terms of at most `2 * 3 * 3 * 2 = 36` (the
    /// Coriolis products), `Σ|terms| <= ~200`, and each side's rounding error is at most
    /// about (the depth of its sums and products, ~5) `* eps * Σ|terms|` = 1.1e-13: 1e-13
    /// absolute (observed: at most 4.4e-15; the bound assumes every rounding at its worst).
    #[test]
    fn regressor_times_parameters_is_the_model(
        q in vector2(), v in vector2(), vr in vector2(), ar in vector2(),
        a in prop::array::uniform9(-2.0f64..2.0),
    ) {
        let a = Params::from(a);
        let y = Arm.regressor(&signals(q, v, vr, ar));
        let error = (y * a - needed(&a, &q, &v, &vr, &ar)).amax();
        prop_assert!(error <= 1e-13, "error {error:e}");
    }

    /// The test model's own premise: `M' - 2C` is skew-symmetric, with `M'` by a central
    /// difference along `q'` (h = 1e-6: truncation h² |M'''| / 6 ~ 1e-13, rounding
    /// 1e-16 / h ~ 1e-10 on entries ~0.1-1).
    #[test]
    fn arm_mass_rate_minus_twice_coriolis_is_skew(q in vector2(), v in vector2()) {
        let a = truth();
        let h = 1e-6;
        let rate = (mass(&a, &(q + v * h)) - mass(&a, &(q - v * h))) / (2.0 * h);
        let n = rate - coriolis(&a, &q, &v) * 2.0;
        prop_assert!((n + n.transpose()).amax() <= 1e-9);
    }
}

/// A path `q_d(t)`: per joint a sum of sines, with its first three derivatives.
#[derive(Clone, Copy, Debug)]
struct Path {
    /// Per joint `(amplitude, frequency, phase)` of each sine.
    waves: [[(f64, f64, f64); 3]; 2],
}

impl Path {
    /// Position, velocity, acceleration at `t`.
    fn at(&self, t: f64) -> [Vector2<f64>; 3] {
        let mut out = [Vector2::zeros(); 3];
        for (j, waves) in self.waves.iter().enumerate() {
            for &(amp, w, p) in waves {
                let (s, c) = (w * t + p).sin_cos();
                out[0][j] += amp * s;
                out[1][j] += amp * w * c;
                out[2][j] -= amp * w * w * s;
            }
        }
        out
    }
}

/// A persistently exciting path: three incommensurate frequencies per joint, about a pose
/// where gravity's two columns (cos q0, cos(q0 + q1)) differ.
fn exciting() -> Path {
    Path {
        waves: [
            [(0.5, 1.1, 0.0), (0.3, 2.7, 1.0), (0.2, 4.3, 2.0)],
            [(0.6, 1.7, 0.5), (0.3, 3.1, 1.5), (0.15, 5.3, 0.3)],
        ],
    }
}

/// The loop's gains: `K_D` per joint (N m s/rad), `Λ` (1/s), `Γ` per parameter.
fn config(gamma: Params) -> MultiAxisConfig<f64, 2, P> {
    MultiAxisConfig {
        kd: Vector2::new(2.0, 0.5),
        lambda: Vector2::repeat(10.0),
        gamma,
        ..MultiAxisConfig::uniform(0.0, 1.0, 0.0)
    }
}

/// The arm's state.
#[derive(Clone, Copy, Debug)]
struct State {
    q: Vector2<f64>,
    v: Vector2<f64>,
}

/// `q''` of the true arm under the torque `u`.
fn acceleration(x: &State, u: &Vector2<f64>) -> Vector2<f64> {
    let a = truth();
    let rhs = u - coriolis(&a, &x.q, &x.v) * x.v - gravity(&a, &x.q) - friction(&a, &x.v);
    mass(&a, &x.q).lu().solve(&rhs).expect("M is positive definite")
}

/// One RK4 step of length `dt` under the held torque `u`.
fn rk4(x: &State, u: &Vector2<f64>, dt: f64) -> State {
    let f = |s: &State| (s.v, acceleration(s, u));
    let shift = |s: &State, (dq, dv): (Vector2<f64>, Vector2<f64>), k: f64| State {
        q: s.q + dq * k,
        v: s.v + dv * k,
    };
    let k1 = f(x);
    let k2 = f(&shift(x, k1, dt / 2.0));
    let k3 = f(&shift(x, k2, dt / 2.0));
    let k4 = f(&shift(x, k3, dt));
    State {
        q: x.q + (k1.0 + (k2.0 + k3.0) * 2.0 + k4.0) * (dt / 6.0),
        v: x.v + (k1.1 + (k2.1 + k3.1) * 2.0 + k4.1) * (dt / 6.0),
    }
}

/// The sliding variable `s = q_r' - q'`, `q_r'` and `q_r''` for the arm at `x` at time `t`.
fn sliding(path: &Path, lambda: &Vector2<f64>, t: f64, x: &State) -> [Vector2<f64>; 3] {
    let [qd, vd, ad] = path.at(t);
    let vr = vd + (qd - x.q).component_mul(lambda);
    let ar = ad + (vd - x.v).component_mul(lambda);
    [vr - x.v, vr, ar]
}

/// `dS/dt` for `S = ½ sᵀ M s` under the held torque `u`: `sᵀ (M q_r'' + C q_r' + g + F - u)`
/// (the skew-symmetry of `M' - 2C` removes `½ sᵀ (M' - 2C) s`).
fn power(path: &Path, lambda: &Vector2<f64>, t: f64, x: &State, u: &Vector2<f64>) -> f64 {
    let [s, vr, ar] = sliding(path, lambda, t, x);
    s.dot(&(needed(&truth(), &x.q, &x.v, &vr, &ar) - u))
}

/// `V = ½ sᵀ M s + ½ ãᵀ Γ⁻¹ ã`.
fn lyapunov(
    path: &Path,
    lambda: &Vector2<f64>,
    t: f64,
    x: &State,
    estimate: &Params,
    gamma: &Params,
) -> f64 {
    let [s, ..] = sliding(path, lambda, t, x);
    let error = truth() - estimate;
    0.5 * (s.transpose() * mass(&truth(), &x.q) * s)[0]
        + 0.5 * error.component_div(gamma).dot(&error)
}

/// Runs the closed loop for `steps` periods of `h` (the one `law` is built for) from the path's start (offset by `offset` in
/// position), calling `each` after every period with the law and the period's accounting.
fn run(
    path: &Path,
    law: &mut MultiAxisSlotineLi<f64, Arm, 2, P>,
    offset: Vector2<f64>,
    (h, steps): (f64, usize),
    mut each: impl FnMut(&MultiAxisSlotineLi<f64, Arm, 2, P>, &Accounting),
) {
    let MultiAxisConfig { kd, lambda, gamma, .. } = *law.config();
    let lambda = &lambda;
    let [q0, v0, _] = path.at(0.0);
    let mut x = State { q: q0 + offset, v: v0 };
    let dt = h / SUBSTEPS as f64;
    for k in 0..steps {
        let t = k as f64 * h;
        let [qd, vd, ad] = path.at(t);
        let estimate_before = *law.estimate();
        let v_before = lyapunov(path, lambda, t, &x, &estimate_before, &gamma);
        let reference = Reference { position: qd, velocity: vd, acceleration: ad };
        let out = law.step(&reference, &Measurement { position: x.q, velocity: x.v });
        let u = out.command;
        let [s, ..] = sliding(path, lambda, t, &x);
        // The law's own increment `h Γ Yᵀ s`: `½ h² |Yᵀ s|²_Γ` is `½ dᵀ Γ⁻¹ d`.
        let increment = law.estimate() - estimate_before;
        // f = dS/dt at every sub-step point, the held torque throughout.
        let mut f = [0.0; SUBSTEPS + 1];
        f[0] = power(path, lambda, t, &x, &u);
        for (j, fj) in f.iter_mut().enumerate().skip(1) {
            x = rk4(&x, &u, dt);
            *fj = power(path, lambda, t + j as f64 * dt, &x, &u);
        }
        let v_after = lyapunov(path, lambda, t + h, &x, law.estimate(), &gamma);
        let dissipated = h * s.dot(&kd.component_mul(&s));
        let adaptation = 0.5 * increment.component_div(&gamma).dot(&increment);
        each(law, &Accounting::new(h, (v_before, v_after), &f, dissipated, adaptation));
    }
}

/// A random closed loop: gains, adaptation rates, initial estimates, initial error and the
/// path's phases.
#[derive(Clone, Copy, Debug)]
struct Case {
    kd: [f64; 2],
    lambda: [f64; 2],
    /// `Γ` per parameter, relative to [`BASE_GAMMA`].
    gamma: [f64; P],
    /// The initial estimates relative to the true parameters.
    initial: [f64; P],
    offset: [f64; 2],
    phases: [f64; 6],
}

fn case() -> impl Strategy<Value = Case> {
    (
        (1.0f64..4.0, 0.2f64..0.6, 5.0f64..15.0, 5.0f64..15.0),
        prop::array::uniform9(0.25f64..4.0),
        prop::array::uniform9(0.5f64..1.5),
        prop::array::uniform2(-0.1f64..0.1),
        prop::array::uniform6(0.0f64..6.3),
    )
        .prop_map(|((kd0, kd1, l0, l1), gamma, initial, offset, phases)| Case {
            kd: [kd0, kd1],
            lambda: [l0, l1],
            gamma,
            initial,
            offset,
            phases,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// The Lyapunov identity of the sampled loop (see below), checked per period over 3 s, at
    /// `h = 1 ms` and at `h / 2`.
    ///
    /// # The sampled identity
    ///
    /// Over period `k` the torque `u_k = Y_k â_(k+1) + K_D s_k` is held and `â` has taken its
    /// Euler step `â_(k+1) = â_k + h Γ Y_kᵀ s_k`. With `f(t) = dS/dt = sᵀ (N(t) - u_k)` for
    /// `S = ½ sᵀ M s` and `N = M q_r'' + C q_r' + g + F = Y a` (the skew-symmetry of `M' - 2C`
    /// gives this), `f_k = s_kᵀ (Y_k ã_(k+1) - K_D s_k)`, and the adaptation term changes by
    /// exactly `-h ã_(k+1)ᵀ Y_kᵀ s_k - h²/2 |Y_kᵀ s_k|²_Γ`. Hence, exactly,
    ///
    /// `V_(k+1) - V_k = -h s_kᵀ K_D s_k + ∫_0^h (f(t) - f_k) dt - h²/2 |Y_kᵀ s_k|²_Γ`,
    ///
    /// Eq. (6) plus two discretisation terms. The trapezoid rule gives the integral as
    /// `h/2 (f(t_(k+1)-) - f_k)` with remainder `-h³/12 f''(ξ)`. So the test asserts
    ///
    /// `|V_(k+1) - V_k + h s_kᵀ K_D s_k - [h/2 (f(t_(k+1)-) - f_k) - h²/2 |Y_kᵀ s_k|²_Γ]|
    ///   <= 2 h³/12 max|f''| + r_k`,
    ///
    /// with `max|f''|` over the period taken from the second differences of `f` at the plant's
    /// ten RK4 sub-steps (a factor 2 for the sampling of the maximum; RK4's own error,
    /// `O((h/10)^4)` per sub-step, is far below), and `r_k = 64 eps (V_k + V_(k+1) + h max|f|)`
    /// for the roundings of the test's own `V` (a few dozen operations on values up to `V`).
    /// `f` comes from the model's matrices, not from the regressor, and `h Γ Y_kᵀ s_k` is the
    /// law's own increment of `â`.
    /// A wrong sign or gain in the law, or a regressor that is not the model, would leave a
    /// first-order term `h sᵀ Y (a - a_model)` or `h sᵀ ΔK s` there, orders above the bound.
    ///
    /// Over the run, `V` falls by `D = Σ h sᵀ K_D s` (the rectangle rule for `∫ sᵀ K_D s`) up
    /// to the summed discretisation terms, `Σ (|h/2 (f(t_(k+1)-) - f_k)| + h²/2 |Y_kᵀ s_k|²_Γ)
    /// + bounds`, which bounds `|V(0) - V(T) - D|`. Their share of `D` is first order in `h`
    /// (each period's terms are `O(h²)`, against `h sᵀ K_D s`), but its size depends on how
    /// large `sᵀ Y ã` is against `sᵀ K_D s`, so instead of a fixed percentage the test runs
    /// every case again at `h / 2` and asserts the share at most 0.6 times that at `h` (0.5 to
    /// first order; the margin covers the second-order part). Observed over the cases: the
    /// worst period uses 0.49999 of its bound (the trapezoid remainder is nearly `h³/12 f''`
    /// itself; the factor 2 is the margin), the share is 1.4 % to 7.9 % of `D` at `h = 1 ms`,
    /// and halving `h` scales it by 0.497 to 0.501; `V(0) - V(T)` is within 1.9 % of `D`.
    #[test]
    fn lyapunov_function_decreases_as_eq_6_predicts(c in case()) {
        let gamma = Params::from(BASE_GAMMA).component_mul(&Params::from(c.gamma));
        let config = MultiAxisConfig {
            kd: Vector2::from(c.kd),
            lambda: Vector2::from(c.lambda),
            gamma,
            initial_estimate: truth().component_mul(&Params::from(c.initial)),
            ..MultiAxisConfig::uniform(0.0, 1.0, 0.0)
        };
        let mut path = exciting();
        for (k, wave) in path.waves.iter_mut().flatten().enumerate() {
            wave.2 = c.phases[k];
        }
        // (the worst period's share of its bound, the discretisation's share of D, and
        // sum(excess) / D, where V(T) - V(0) = sum(excess) - D)
        let measure = |h: f64| {
            let mut law = MultiAxisSlotineLi::new(config, Arm, Period::new(h).unwrap()).unwrap();
            let mut tally = Tally::default();
            let steps = (3.0 / h).round() as usize;
            run(&path, &mut law, Vector2::from(c.offset), (h, steps), |_, p| tally.add(p));
            (tally.worst, tally.share(), tally.excess_share())
        };
        let (worst, share, excess) = measure(H);
        let (worst_half, share_half, _) = measure(H / 2.0);
        prop_assert!(worst <= 1.0 && worst_half <= 1.0, "a period exceeded its bound {worst}x");
        // V(0) - V(T) = D - sum(excess), and |sum(excess)| <= explicit + bound by the
        // per-period checks: the departure from Eq. (6) is the discretisation's, first order.
        prop_assert!(share_half <= 0.6 * share, "{share} at h, {share_half} at h / 2");
        prop_assert!(excess < 1.0, "V did not fall: V(T) - V(0) = ({excess} - 1) D");
    }
}

/// Under the persistently exciting path the estimates converge to the true parameters.
///
/// From estimates 50 % off, 120 s of the exciting path bring every estimate within 3 % of its
/// true value (observed: at most 1.7 %, the viscous `a7`; the others within 0.7 %), and the largest
/// relative error still falls between 60 s and 120 s (observed: from 2.3 % to 1.7 %):
/// the estimates converge rather than settle at a bias of the sampled loop.
#[test]
fn estimates_converge_under_persistent_excitation() {
    let gamma = Params::from(BASE_GAMMA) * 4.0;
    let initial =
        truth().component_mul(&Params::from([0.5, 1.5, 0.5, 0.5, 1.5, 0.5, 1.5, 0.5, 1.5]));
    let mut law = MultiAxisSlotineLi::new(
        MultiAxisConfig { initial_estimate: initial, ..config(gamma) },
        Arm,
        Period::new(H).unwrap(),
    )
    .unwrap();
    let steps = 120_000;
    let mut k = 0;
    let relative = |e: &Params| (e - truth()).component_div(&truth()).amax();
    let mut halfway = f64::NAN;
    run(&exciting(), &mut law, Vector2::zeros(), (H, steps), |law, _| {
        k += 1;
        if k == steps / 2 {
            halfway = relative(law.estimate());
        }
    });
    let estimate = *law.estimate();
    for i in 0..P {
        assert_relative_eq!(estimate[i], truth()[i], max_relative = 0.03);
    }
    assert!(relative(&estimate) < halfway, "{} then {halfway}", relative(&estimate));
}

/// The projection keeps every estimate within its bounds, sample by sample, including bounds
/// that exclude the true value (the estimate then rests on the bound) and a high gain that
/// would overshoot them; and the bounds are active (the test would fail without projection).
#[test]
fn projection_keeps_estimates_within_bounds() {
    let gamma = Params::from(BASE_GAMMA) * 20.0;
    let a = truth();
    // Gravity moment a3 bounded below its true value; the rest in +-10 % of theirs.
    let mut lower = a * 0.9;
    let mut upper = a * 1.1;
    upper[3] = 0.8 * a[3];
    lower[3] = 0.5 * a[3];
    let initial = lower;
    let mut law = MultiAxisSlotineLi::new(
        MultiAxisConfig { initial_estimate: initial, lower, upper, ..config(gamma) },
        Arm,
        Period::new(H).unwrap(),
    )
    .unwrap();
    let mut on_bound = [false; P];
    run(&exciting(), &mut law, Vector2::new(0.1, 0.1), (H, 5000), |law, _| {
        let e = law.estimate();
        for i in 0..P {
            assert!(e[i] >= lower[i] && e[i] <= upper[i], "estimate {i} = {} out of bounds", e[i]);
            on_bound[i] |= e[i] == lower[i] || e[i] == upper[i];
        }
    });
    assert_eq!(law.estimate()[3], upper[3], "a3 must rest on its bound below the truth");
    assert!(on_bound.iter().filter(|&&b| b).count() >= 3, "{on_bound:?}");
}
