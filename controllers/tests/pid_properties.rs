//! Property tests of the PID (and so of the reversed PID, which shares its code), f32 and f64:
//! linear when no limit is active, output within its limits, clamping anti-windup holding exactly
//! when the command would saturate, integrator bounded under a saturated actuator for each
//! anti-windup mode, no bump on a gain change, f32 agreeing with f64.

use proptest::prelude::*;
use stiction_controllers::*;

/// One sample of input: reference position, velocity, acceleration; measured position, velocity.
type Sample = (f64, f64, f64, f64, f64);

fn samples(len: usize) -> impl Strategy<Value = Vec<Sample>> {
    prop::collection::vec(
        (-1e-3..1e-3f64, -1e-2..1e-2f64, -1.0..1.0f64, -1e-3..1e-3f64, -1e-2..1e-2f64),
        1..len,
    )
}

/// A random configuration without limits (so the law is linear).
fn linear_config() -> impl Strategy<Value = (PidConfig<f64>, bool)> {
    (
        (0.0..5e3f64, 0.0..5e5f64, 0.0..50.0f64),
        (0.0..=1.0f64, 0.0..=1.0f64, 0.0..2e-3f64),
        (0.0..10.0f64, 0.0..0.1f64, any::<bool>(), any::<bool>()),
    )
        .prop_map(|((kp, ki, kd), (b, c, tf), (kv, ka, velocities, reversed))| {
            let config = PidConfig {
                proportional_weight: b,
                derivative_weight: c,
                derivative_filter: tf,
                derivative_source: if velocities {
                    DerivativeSource::Velocities
                } else {
                    DerivativeSource::Differenced
                },
                velocity_feedforward: kv,
                acceleration_feedforward: ka,
                ..PidConfig::new(kp, ki, kd)
            };
            (config, reversed)
        })
}

fn anti_windup() -> impl Strategy<Value = AntiWindup<f64>> {
    prop_oneof![
        Just(AntiWindup::None),
        Just(AntiWindup::Clamping),
        (1.0..1e3f64).prop_map(|tracking_gain| AntiWindup::BackCalculation { tracking_gain }),
    ]
}

macro_rules! pid_suite {
    ($name:ident, $t:ty) => {
        mod $name {
            use super::*;
            type T = $t;
            const EPS: f64 = <$t>::EPSILON as f64;

            fn t(x: f64) -> T {
                x as T
            }

            /// The period the laws are built for: 1 ms.
            fn period() -> Period<T> {
                Period::new(t(1e-3)).unwrap()
            }

            fn config(c: &PidConfig<f64>) -> PidConfig<T> {
                let limits = |l: &Limits<f64>| Limits::new(t(l.min()), t(l.max())).unwrap();
                PidConfig {
                    gains: Gains { kp: t(c.gains.kp), ki: t(c.gains.ki), kd: t(c.gains.kd) },
                    proportional_weight: t(c.proportional_weight),
                    derivative_weight: t(c.derivative_weight),
                    derivative_source: c.derivative_source,
                    derivative_filter: t(c.derivative_filter),
                    velocity_feedforward: t(c.velocity_feedforward),
                    acceleration_feedforward: t(c.acceleration_feedforward),
                    output_limits: limits(&c.output_limits),
                    integrator_limits: limits(&c.integrator_limits),
                    anti_windup: match c.anti_windup {
                        AntiWindup::BackCalculation { tracking_gain } => {
                            AntiWindup::BackCalculation { tracking_gain: t(tracking_gain) }
                        }
                        AntiWindup::None => AntiWindup::None,
                        AntiWindup::Clamping => AntiWindup::Clamping,
                    },
                }
            }

            pub(crate) fn law(c: &PidConfig<f64>, reversed: bool) -> Box<dyn Controller<T>> {
                if reversed {
                    Box::new(ReversedPid::reversed(config(c), VelocitySource::Command, 0.0, period()).unwrap())
                } else {
                    Box::new(Pid::new(config(c), period()).unwrap())
                }
            }

            fn input(s: &Sample, scale: f64) -> (Reference<T>, Measurement<T>) {
                let (r, rv, ra, y, yv) = *s;
                (
                    Reference::new(t(scale * r), t(scale * rv), t(scale * ra)),
                    Measurement::new(t(scale * y), t(scale * yv)),
                )
            }

            fn magnitude(out: &Output<T>) -> f64 {
                let m = out.terms.proportional.abs() + out.terms.integral.abs()
                    + out.terms.derivative.abs() + out.terms.feedforward.abs();
                f64::from(m)
            }

            /// Steps a clamping PID of `c` through `inputs`, checking each sample's integral
            /// against the rule read off its output: held (at its start) exactly when the command's
            /// own sum (`P + I + D + F`, in that order) with the candidate integral lies beyond
            /// the output limits and the candidate pushes further out. The anti-windup thus acts
            /// exactly when the command would saturate. Returns how many samples were held.
            fn clamping_rule(
                c: &PidConfig<T>,
                inputs: &[(Reference<T>, Measurement<T>)],
            ) -> Result<usize, TestCaseError> {
                let h = t(1e-3);
                let mut pid = Pid::new(*c, Period::new(h).unwrap()).unwrap();
                let mut held_samples = 0;
                for (r, m) in inputs {
                    let start = pid.integral();
                    let error = r.position - m.position;
                    let candidate = c.integrator_limits.clamp(start + c.gains.ki * error * h);
                    let out = pid.step(r, m);
                    let unlimited = Terms { integral: candidate, ..out.terms }.sum();
                    let excess = unlimited - c.output_limits.clamp(unlimited);
                    let held = excess * (candidate - start) > 0.0;
                    held_samples += usize::from(held);
                    // Bit for bit: the same operations on the same values.
                    prop_assert_eq!(pid.integral(), if held { start } else { candidate });
                    prop_assert_eq!(out.terms.integral, pid.integral());
                }
                Ok(held_samples)
            }

            /// The rule's check is not vacuous: a constant error that saturates the output holds
            /// the integrator on some samples and not on others (it integrates until the command
            /// saturates, then stops).
            #[test]
            fn clamping_rule_sees_both_cases() {
                let c = PidConfig {
                    output_limits: Limits::symmetric(t(0.5)).unwrap(),
                    anti_windup: AntiWindup::Clamping,
                    ..PidConfig::new(t(100.0), t(1e4), t(0.0))
                };
                let sample = (Reference::setpoint(t(1e-3)), Measurement::new(t(0.0), t(0.0)));
                let held = clamping_rule(&c, &[sample; 200]).unwrap();
                assert!(held > 0 && held < 200, "held {held} of 200");
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(128))]

                /// Superposition: the output for the sum of two input sequences is the sum of the
                /// outputs. The reversed PID is linear too while the sign sequence is shared, so the
                /// second sequence's command velocity is the first one's scaled by `beta >= 0`.
                #[test]
                fn linear_without_limits(
                    (c, reversed) in linear_config(),
                    a in samples(80),
                    b in samples(80),
                    beta in 0.0..1.0f64,
                ) {
                    let (mut la, mut lb, mut lab) = (law(&c, reversed), law(&c, reversed), law(&c, reversed));
                    for (k, (sa, sb)) in a.iter().zip(b.iter().cycle()).enumerate() {
                        let sb = (sb.0, beta * sa.1, sb.2, sb.3, sb.4);
                        let sab = (sa.0 + sb.0, sa.1 + sb.1, sa.2 + sb.2, sa.3 + sb.3, sa.4 + sb.4);
                        let (ra, ma) = input(sa, 1.0);
                        let (rb, mb) = input(&sb, 1.0);
                        let (rab, mab) = input(&sab, 1.0);
                        let (oa, ob, oab) = (la.step(&ra, &ma), lb.step(&rb, &mb), lab.step(&rab, &mab));
                        // Each sample rounds a few times on terms bounded by the magnitudes (inputs
                        // are rounded to T too); the integrator and derivative filter accumulate
                        // that over k samples, and differencing divides position rounding by h.
                        let scale = magnitude(&oa) + magnitude(&ob) + magnitude(&oab)
                            + c.gains.kd * 4e-3 / 1e-3 + c.gains.kp * 4e-3 + c.gains.ki * 4e-3 * 1e-3 * k as f64;
                        let tol = 16.0 * (k as f64 + 1.0) * EPS * scale + 1e-30;
                        let (lhs, rhs) = (oab.command, oa.command + ob.command);
                        prop_assert!(f64::from((lhs - rhs).abs()) <= tol, "k={k}: {lhs} vs {rhs}, tol {tol}");
                    }
                }

                #[test]
                fn output_stays_within_limits(
                    (c, reversed) in linear_config(),
                    lo in -3.0..0.0f64, width in 0.0..6.0f64,
                    aw in anti_windup(),
                    s in samples(120),
                ) {
                    let c = PidConfig {
                        output_limits: Limits::new(lo, lo + width).unwrap(),
                        anti_windup: aw,
                        ..c
                    };
                    let mut l = law(&c, reversed);
                    for sample in &s {
                        let (r, m) = input(sample, 10.0);
                        let out = l.step(&r, &m);
                        prop_assert!(out.command >= t(lo) && out.command <= t(lo + width));
                    }
                }

                /// Clamping anti-windup holds the integrator on exactly the samples whose command,
                /// with the integral the sample would reach, lies beyond the output limits with an
                /// increment that pushes further out (see `clamping_rule`).
                #[test]
                fn clamping_holds_exactly_when_the_command_would_saturate(
                    (c, _) in linear_config(),
                    s in samples(60),
                    umax in 0.01..1.0f64,
                    ilim in 0.5..5.0f64,
                ) {
                    let c = PidConfig {
                        output_limits: Limits::symmetric(umax).unwrap(),
                        integrator_limits: Limits::symmetric(ilim).unwrap(),
                        anti_windup: AntiWindup::Clamping,
                        ..c
                    };
                    let inputs: Vec<_> = s.iter().map(|s| input(s, 1.0)).collect();
                    clamping_rule(&config(&c), &inputs)?;
                }

                /// The actuator is saturated and the axis cannot move: a constant error for 2 s.
                #[test]
                fn integrator_bounded_when_saturated(
                    kp in 0.0..2e3f64, ki in 1.0..5e5f64,
                    error in prop_oneof![-1e-3..-1e-5f64, 1e-5..1e-3f64],
                    umax in 0.1..2.0f64,
                    ilim in 0.5..5.0f64,
                    aw in anti_windup(),
                ) {
                    let c = PidConfig {
                        output_limits: Limits::symmetric(umax).unwrap(),
                        integrator_limits: Limits::symmetric(ilim).unwrap(),
                        anti_windup: aw,
                        ..PidConfig::new(kp, ki, 0.0)
                    };
                    let mut pid = Pid::new(config(&c), period()).unwrap();
                    let h = 1e-3;
                    let p = kp * error;
                    let step = (ki * error * h).abs();
                    let bound = match aw {
                        // Only the integrator limit holds it.
                        AntiWindup::None => ilim,
                        // It stops once the output saturates: at most one step past the
                        // integral that just saturates the output.
                        AntiWindup::Clamping => (umax - p.abs()).max(0.0) + step,
                        // Its fixed point lies K_I e / K_b beyond the saturating integral.
                        // It approaches, from zero, its fixed point: the integral that just saturates
                        // the output (of either sign) plus K_I e / K_b.
                        AntiWindup::BackCalculation { tracking_gain } => {
                            (umax - p.abs()).abs() + (ki * error).abs() / tracking_gain + step
                        }
                    }.min(ilim);
                    for _ in 0..2000 {
                        pid.step(&Reference::setpoint(t(error)), &Measurement::new(0.0, 0.0));
                        let i = f64::from(pid.integral()).abs();
                        // Relative rounding of the bound's own arithmetic.
                        prop_assert!(i <= bound * (1.0 + 64.0 * EPS), "|I| = {i} > {bound}");
                    }
                }

                /// After a gain change, the same inputs as the last sample give the output the old
                /// gains would have given, except the integral increment that K_I itself changed.
                #[test]
                fn gain_change_does_not_bump(
                    (c, reversed) in linear_config(),
                    s in samples(60),
                    kp in 0.0..5e3f64, ki in 0.0..5e5f64, kd in 0.0..50.0f64,
                ) {
                    // The derivative term's state is the rate of its input, which a repeated sample
                    // changes (differencing) unless the rate is taken from velocities unfiltered.
                    let unfiltered_velocities = c.derivative_source == DerivativeSource::Velocities
                        && c.derivative_filter == 0.0;
                    let kd = if unfiltered_velocities { kd } else { c.gains.kd };
                    let gains = Gains { kp: t(kp), ki: t(ki), kd: t(kd) };
                    let bump = if reversed {
                        bump_after_gain_change(
                            ReversedPid::reversed(config(&c), VelocitySource::Command, 0.0, period()).unwrap(), gains, &s)
                    } else {
                        bump_after_gain_change(Pid::new(config(&c), period()).unwrap(), gains, &s)
                    };
                    let (r, m) = input(s.last().unwrap(), 1.0);
                    let error = f64::from(r.position - m.position);
                    let legit = (ki - c.gains.ki) * error * 1e-3;
                    let (after, reference) = bump;
                    let bump = f64::from(after.command - reference.command) - legit;
                    let scale = magnitude(&after) + magnitude(&reference) + legit.abs()
                        + (kp + c.gains.kp) * 2e-3 + (kd + c.gains.kd) * 4e-2;
                    // A few roundings on terms bounded by `scale`, plus the integrators' history.
                    let tol = 16.0 * (s.len() as f64 + 1.0) * EPS * scale + 1e-30;
                    prop_assert!(bump.abs() <= tol, "bump {bump}, tol {tol}");
                }
            }

            /// Runs `s`, changes the gains of one copy, repeats the last sample on both copies.
            fn bump_after_gain_change<R: IntegratorReversal<T>>(
                mut changed: Pid<T, R>,
                gains: Gains<T>,
                s: &[Sample],
            ) -> (Output<T>, Output<T>) {
                for sample in s {
                    let (r, m) = input(sample, 1.0);
                    changed.step(&r, &m);
                }
                let mut kept = changed;
                changed.set_gains(gains).unwrap();
                let (r, m) = input(s.last().unwrap(), 1.0);
                (changed.step(&r, &m), kept.step(&r, &m))
            }
        }
    };
}
pid_suite!(f32_suite, f32);
pid_suite!(f64_suite, f64);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// f32 and f64 runs of one configuration agree within what f32 rounding explains.
    #[test]
    fn f32_agrees_with_f64(
        (c, reversed) in linear_config(),
        s in samples(100),
    ) {
        let mut l64 = f64_suite::law(&c, reversed);
        let mut l32 = f32_suite::law(&c, reversed);
        let mut scale = 0.0f64;
        for (k, sample) in s.iter().enumerate() {
            let (r, rv, ra, y, yv) = *sample;
            // Round the inputs to f32 first so both runs see the same numbers.
            let q = |x: f64| f64::from(x as f32);
            let o64 = l64.step(&Reference::new(q(r), q(rv), q(ra)), &Measurement::new(q(y), q(yv)));
            let o32 = l32.step(
                &Reference::new(r as f32, rv as f32, ra as f32),
                &Measurement::new(y as f32, yv as f32),
            );
            // Each sample rounds a few times on terms bounded by `scale` (the differenced rate
            // divides position rounding by h); the integrator and filter accumulate it over k.
            scale = scale.max(
                o64.terms.proportional.abs() + o64.terms.integral.abs() + o64.terms.derivative.abs()
                    + o64.terms.feedforward.abs() + c.gains.kd * 4e-3 / 1e-3,
            );
            let tol = 32.0 * (k as f64 + 1.0) * f64::from(f32::EPSILON) * scale;
            prop_assert!((f64::from(o32.command) - o64.command).abs() <= tol,
                "k={k}: {} vs {}", o32.command, o64.command);
        }
    }
}
