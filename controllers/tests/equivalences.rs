//! Property tests of the paper's identities, for f32 and f64:
//! - Eq. 13's recursion equals `s_k Σ_{j<=k} s_j e_j` (Eq. 11 discretised);
//! - the discrete one-axis Slotine-Li law (Eq. 9) equals PD plus the reversed integrals of `e` and
//!   `e'` with `K_P = K_D Λ` and `K_I = Γ Λ` (Eq. 10);
//! - the n-axis law with one axis and frozen mass and viscous estimates equals the one-axis law.

use nalgebra::{SVector, Vector1};
use proptest::prelude::*;
use stiction_controllers::*;

/// Velocity samples with exact zeros, dwells (repeated values) and sign changes.
fn velocities(len: usize) -> impl Strategy<Value = Vec<f64>> {
    let run = (prop_oneof![Just(-1.0), Just(0.0), Just(1.0)], 0.1..2.0f64, 1usize..6)
        .prop_map(|(sign, magnitude, repeat)| vec![sign * magnitude; repeat]);
    prop::collection::vec(run, 1..len).prop_map(|runs| runs.concat())
}

/// The latched sign sequence the docs of `stiction_controllers::sign` define: starts at +1, keeps
/// its value through zeros, follows any strictly signed velocity.
fn latched_signs(velocities: &[f64]) -> Vec<f64> {
    let mut sign = 1.0;
    velocities
        .iter()
        .map(|&v| {
            if v != 0.0 {
                sign = v.signum();
            }
            sign
        })
        .collect()
}

/// Rounding bound for two evaluation orders of a signed sum of `terms`: each of the `n` additions
/// rounds a partial sum bounded by `Σ|terms|` by at most one unit of `eps`; the factor 2 covers
/// both evaluations.
fn summation_tolerance(terms: impl Iterator<Item = f64>, eps: f64) -> f64 {
    let (count, total) = terms.fold((0.0, 0.0), |(n, s), t| (n + 1.0, s + t.abs()));
    2.0 * count * eps * total + f64::MIN_POSITIVE
}

macro_rules! equivalence_suite {
    ($name:ident, $t:ty) => {
        mod $name {
            use super::*;
            type T = $t;
            const EPS: f64 = <$t>::EPSILON as f64;

            fn t(x: f64) -> T {
                x as T
            }

            /// The period the laws are built for: 1 ms.
            fn h() -> Period<T> {
                Period::new(t(1e-3)).unwrap()
            }

            fn integrator_only(ki: f64) -> ReversedPid<T> {
                let config =
                    PidConfig { anti_windup: AntiWindup::None, ..PidConfig::new(0.0, t(ki), 0.0) };
                ReversedPid::reversed(config, VelocitySource::Command, 0.0, h()).unwrap()
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(128))]

                #[test]
                fn eq13_recursion_is_a_sign_weighted_sum(
                    v in velocities(60),
                    errors in prop::collection::vec(-1e-3..1e-3f64, 300),
                    ki in 0.0..1e4f64,
                ) {
                    let h = Period::new(t(1e-3)).unwrap();
                    let mut pid = integrator_only(ki);
                    let signs = latched_signs(&v);
                    let mut weighted_sum = 0.0f64;
                    for (k, (&vk, &sk)) in v.iter().zip(&signs).enumerate() {
                        let e = f64::from(t(errors[k % errors.len()]));
                        let reference = Reference::new(t(e), t(vk), 0.0);
                        let out = pid.step(&reference, &Measurement::new(0.0, 0.0));
                        let increment = f64::from(t(ki)) * e * f64::from(h.seconds());
                        weighted_sum += sk * increment;
                        let expected = sk * weighted_sum;
                        let tol = summation_tolerance(
                            (0..=k).map(|j| f64::from(t(ki)) * errors[j % errors.len()] * 1e-3),
                            EPS,
                        );
                        prop_assert!(
                            (f64::from(out.terms.integral) - expected).abs() <= tol,
                            "k={k}: {} vs {expected} (tol {tol})", out.terms.integral
                        );
                    }
                }

                #[test]
                fn slotine_li_equals_pd_plus_reversed_integrals(
                    v in velocities(60),
                    samples in prop::collection::vec(
                        (-1e-3..1e-3f64, -1e-2..1e-2f64, -1.0..1.0f64), 300),
                    mass in 0.0..0.1f64,
                    kd in 0.0..50.0f64,
                    lambda in 1.0..500.0f64,
                    gamma in 0.0..5e3f64,
                    measured_sign in any::<bool>(),
                ) {
                    let (mass, kd, lambda, gamma) = (t(mass), t(kd), t(lambda), t(gamma));
                    let velocity = if measured_sign {
                        VelocitySource::Measured
                    } else {
                        VelocitySource::Command
                    };
                    let h = Period::new(t(1e-3)).unwrap();
                    let mut adaptive = SlotineLi::new(SlotineLiConfig {
                        velocity,
                        ..SlotineLiConfig::new(mass, kd, lambda, gamma)
                    }, h)
                    .unwrap();
                    let pd_with_reversed_e = ReversedPid::reversed(
                        PidConfig {
                            derivative_source: DerivativeSource::Velocities,
                            anti_windup: AntiWindup::None,
                            ..PidConfig::new(kd * lambda, gamma * lambda, kd)
                        },
                        velocity,
                        t(0.0), h,
                    );
                    let mut pd_with_reversed_e = pd_with_reversed_e.unwrap();
                    let mut reversed_e_rate = integrator_only(f64::from(gamma));
                    for (k, &vk) in v.iter().enumerate() {
                        let (e, ed, acc) = samples[k % samples.len()];
                        // The sign source's velocity is `vk`; the other velocity follows from e'.
                        let (vd, vm) = if measured_sign { (t(vk + ed), t(vk)) } else { (t(vk), t(vk - ed)) };
                        let reference = Reference::new(t(e), vd, t(acc));
                        let measured = Measurement::new(0.0, vm);
                        let expected_out = adaptive.step(&reference, &measured);
                        let pd = pd_with_reversed_e.step(&reference, &measured);
                        // The reversed integral of e' is the same law fed velocities as positions.
                        let rate_ref = Reference::new(vd, vd, 0.0);
                        let rate_meas = Measurement::new(vm, vm);
                        let rate_out = if measured_sign {
                            reversed_e_rate_measured(&mut reversed_e_rate, &rate_ref, &rate_meas)
                        } else {
                            reversed_e_rate.step(&rate_ref, &rate_meas)
                        };
                        let inertia = mass * (t(acc) + lambda * (vd - vm));
                        let composed = pd.command + rate_out.command + inertia;
                        let magnitude = pd.terms.proportional.abs() + pd.terms.derivative.abs()
                            + pd.terms.integral.abs() + rate_out.command.abs() + inertia.abs();
                        // A handful of roundings per sample on terms bounded by `magnitude`, plus
                        // the two integrators' accumulated rounding over k samples.
                        let tol = 8.0 * (k as f64 + 1.0) * EPS * f64::from(magnitude) + 1e-30;
                        prop_assert!(
                            f64::from((composed - expected_out.command).abs()) <= tol,
                            "k={k}: {composed} vs {}", expected_out.command
                        );
                    }
                }
            }

            /// With the measured-velocity sign, the rate integrator must watch the measured velocity.
            fn reversed_e_rate_measured(
                law: &mut ReversedPid<T>,
                reference: &Reference<T>,
                measurement: &Measurement<T>,
            ) -> Output<T> {
                // Feeding the measured velocity as the command velocity makes the command-velocity
                // latch see the same sign sequence as a measured-velocity latch.
                let reference = Reference { velocity: measurement.velocity, ..*reference };
                law.step(&reference, measurement)
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]

                #[test]
                fn one_axis_of_the_general_law_is_the_paper_law(
                    samples in prop::collection::vec(
                        (-1e-3..1e-3f64, -1e-2..1e-2f64, 0.01..0.1f64, any::<bool>(), -1.0..1.0f64), 200),
                    mass in 0.0..0.1f64,
                    kd in 0.0..50.0f64,
                    lambda in 1.0..500.0f64,
                    gamma in 0.0..5e3f64,
                ) {
                    let (mass, kd, lambda, gamma) = (t(mass), t(kd), t(lambda), t(gamma));
                    let h = Period::new(t(1e-3)).unwrap();
                    let mut paper = SlotineLi::new(SlotineLiConfig {
                        velocity: VelocitySource::Measured,
                        ..SlotineLiConfig::new(mass, kd, lambda, gamma)
                    }, h)
                    .unwrap();
                    let config = MultiAxisConfig::<T, 1, 3> {
                        // Mass and viscous estimates frozen at (m̂, 0): only δ̂ adapts.
                        gamma: SVector::from([0.0, gamma, 0.0]),
                        initial_estimate: SVector::from([mass, 0.0, 0.0]),
                        ..MultiAxisConfig::uniform(kd, lambda, 0.0)
                    };
                    let regressor = MassCoulombViscous::new(VelocitySource::Measured, SignShape::Hard).unwrap();
                    let mut general = MultiAxisSlotineLi::new(config, regressor, h).unwrap();
                    for (k, &(e, ed, speed, forward, acc)) in samples.iter().enumerate() {
                        // Velocities are never exactly zero here, where sgn(0) = 0 in the regressor
                        // but the latch keeps its last sign.
                        let vm = if forward { t(speed) } else { -t(speed) };
                        let reference = Reference::new(t(e), vm + t(ed), t(acc));
                        let measured = Measurement::new(0.0, vm);
                        let expected = paper.step(&reference, &measured);
                        let out = general.step(
                            &Reference {
                                position: Vector1::new(reference.position),
                                velocity: Vector1::new(reference.velocity),
                                acceleration: Vector1::new(reference.acceleration),
                            },
                            &Measurement { position: Vector1::new(0.0), velocity: Vector1::new(vm) },
                        );
                        let magnitude = expected.terms.proportional.abs() + expected.terms.derivative.abs()
                            + expected.terms.integral.abs() + expected.terms.feedforward.abs();
                        let tol = 8.0 * (k as f64 + 1.0) * EPS * f64::from(magnitude) + 1e-30;
                        prop_assert!(f64::from((out.command[0] - expected.command).abs()) <= tol);
                        prop_assert!(
                            f64::from((general.estimate()[1] - paper.estimate()).abs())
                                <= tol.max(8.0 * (k as f64 + 1.0) * EPS * f64::from(paper.estimate().abs()))
                        );
                    }
                }
            }
        }
    };
}

equivalence_suite!(f32_suite, f32);
equivalence_suite!(f64_suite, f64);

proptest! {
    /// A plain configuration's own path (the textbook law, see the cost notes in `pid.rs`) gives
    /// the general law's outputs to the bit: the same gains with output limits that are never
    /// reached take the general way. Through skipped (non-finite) samples, reversals and resets,
    /// for the PID and the reversed PID, at two periods.
    #[test]
    fn the_plain_path_is_the_general_law(
        samples in prop::collection::vec(
            (-1e-3..1e-3f64, -0.1..0.1f64, -0.1..0.1f64, 0..20u8),
            1..200,
        ),
        h in prop_oneof![Just(1e-3), Just(2.5e-4)],
        (kp, ki, kd) in (0.0..3000.0f64, 0.0..3e5f64, 0.0..30.0f64),
    ) {
        let plain = PidConfig::new(kp, ki, kd);
        let general = PidConfig { output_limits: Limits::new(-f64::MAX, f64::MAX).unwrap(), ..plain };
        let h = Period::new(h).unwrap();
        let build = |config| {
            (Pid::new(config, h).unwrap(), ReversedPid::reversed(config, VelocitySource::Command, 0.0, h).unwrap())
        };
        let ((mut pid, mut reversed), (mut pid_general, mut reversed_general)) = (build(plain), build(general));
        for (k, &(x, v, measured_velocity, kind)) in samples.iter().enumerate() {
            if kind == 1 {
                pid.reset();
                reversed.reset();
                pid_general.reset();
                reversed_general.reset();
            }
            let reference = Reference::new(x, v, 0.0);
            // One sample in twenty has a NaN measurement, which both skip.
            let position = if kind == 0 { f64::NAN } else { 0.3 * x };
            let measured = Measurement::new(position, measured_velocity);
            prop_assert_eq!(pid.step(&reference, &measured), pid_general.step(&reference, &measured), "PID, sample {}", k);
            prop_assert_eq!(
                reversed.step(&reference, &measured),
                reversed_general.step(&reference, &measured),
                "reversed PID, sample {}", k
            );
        }
        prop_assert_eq!(pid.integral(), pid_general.integral());
        prop_assert_eq!(reversed.integral(), reversed_general.integral());
    }
}
