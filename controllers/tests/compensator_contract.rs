//! The controllers' contract, kept by every compensator alone and inside `Compensated`, for f32
//! and f64: typed configuration errors, finite outputs within their bounds for finite inputs,
//! non-finite samples ignored without a trace, reset back to the built state; plus the laws'
//! own identities (feed-forward odd in the motion, dither periodic, LuGre steady state, the
//! observer's integrating correction at rest).

#[macro_use]
mod common;

use proptest::prelude::*;
use stiction_controllers::*;

/// One sample of input: reference position, velocity, acceleration; measured position, velocity.
type Sample = (f64, f64, f64, f64, f64);

fn samples(len: usize) -> impl Strategy<Value = Vec<Sample>> {
    prop::collection::vec(
        (-3e-3..3e-3f64, -0.05..0.05f64, -2.0..2.0f64, -3e-3..3e-3f64, -0.05..0.05f64),
        2..len,
    )
}

/// Which compensator a test runs.
#[derive(Debug, Clone, Copy)]
enum Kind {
    Feedforward,
    Observer,
    LuGre,
    Dither,
}

const KINDS: [Kind; 4] = [Kind::Feedforward, Kind::Observer, Kind::LuGre, Kind::Dither];

macro_rules! contract {
    ($name:ident, $t:ty) => {
        mod $name {
            use super::*;
            type T = $t;

            coil_fixtures!();

            /// Every compensator of `kind`, alone and added to a PID, behind the common trait, built
            /// for `h`.
            fn laws(kind: Kind) -> [Box<dyn Controller<T>>; 2] {
                laws_at(kind, h())
            }

            /// [`laws`] built for `period`.
            fn laws_at(kind: Kind, period: Period<T>) -> [Box<dyn Controller<T>>; 2] {
                let pid = pid_at(period);
                match kind {
                    Kind::Feedforward => [Box::new(Compensated::alone(feedforward())), Box::new(Compensated::new(pid, feedforward(), limits()))],
                    Kind::Observer => [Box::new(Compensated::alone(observer_at(period))), Box::new(Compensated::new(pid, observer_at(period), limits()))],
                    Kind::LuGre => [Box::new(Compensated::alone(lugre_at(period))), Box::new(Compensated::new(pid, lugre_at(period), limits()))],
                    Kind::Dither => [Box::new(Compensated::alone(dither_at(period))), Box::new(Compensated::new(pid, dither_at(period), limits()))],
                }
            }

            /// The compensator of `kind` alone, called directly (inside `Compensated` the applied
            /// command is always finite).
            fn compensator(kind: Kind) -> Box<dyn Compensator<T>> {
                match kind {
                    Kind::Feedforward => Box::new(feedforward()),
                    Kind::Observer => Box::new(observer()),
                    Kind::LuGre => Box::new(lugre()),
                    Kind::Dither => Box::new(dither()),
                }
            }

            /// The compensations of `compensator` over `samples`, each applying the command
            /// `applied` gives for its index.
            fn compensations(compensator: &mut dyn Compensator<T>, samples: &[Sample], applied: impl Fn(usize) -> T) -> Vec<T> {
                samples
                    .iter()
                    .enumerate()
                    .map(|(k, s)| {
                        let (r, m) = inputs(s);
                        compensator.compensate(&r, &m, applied(k))
                    })
                    .collect()
            }

            fn inputs(s: &Sample) -> (Reference<T>, Measurement<T>) {
                (Reference::new(t(s.0), t(s.1), t(s.2)), Measurement::new(t(s.3), t(s.4)))
            }

            fn outputs(law: &mut dyn Controller<T>, samples: &[Sample]) -> Vec<Output<T>> {
                samples
                    .iter()
                    .map(|s| {
                        let (r, m) = inputs(s);
                        law.step(&r, &m)
                    })
                    .collect()
            }

            #[test]
            fn bad_parameters_are_named() {
                let error = |parameter, kind| ConfigError::new(parameter, kind);
                let ff = |config: FeedforwardConfig<T>| FrictionFeedforward::new(config).unwrap_err();
                let base = FeedforwardConfig::new(map(), t(0.8));
                assert_eq!(
                    ff(FeedforwardConfig { friction: FrictionMap { stiction: t(0.3), ..map() }, ..base }),
                    error("stiction", ErrorKind::BelowOther { other: "coulomb" })
                );
                assert_eq!(
                    ff(FeedforwardConfig { friction: FrictionMap { coulomb: t(-0.1), ..map() }, ..base }),
                    error("coulomb", ErrorKind::Negative)
                );
                assert_eq!(
                    ff(FeedforwardConfig { friction: FrictionMap { stribeck_velocity: t(0.0), ..map() }, ..base }),
                    error("stribeck_velocity", ErrorKind::NotPositive)
                );
                assert_eq!(ff(FeedforwardConfig { mass: T::NAN, ..base }), error("mass", ErrorKind::NotFinite));
                assert_eq!(ff(FeedforwardConfig { force_constant: t(0.0), ..base }), error("force_constant", ErrorKind::NotPositive));
                assert_eq!(
                    ff(FeedforwardConfig { sign: SignShape::Tanh { width: t(0.0) }, ..base }),
                    error("width", ErrorKind::NotPositive)
                );
                assert_eq!(
                    ff(FeedforwardConfig { sign: SignShape::DeadBand { width: t(-1e-3) }, ..base }),
                    error("width", ErrorKind::Negative)
                );
                assert_eq!(
                    ff(FeedforwardConfig { sign: SignShape::BoundaryLayer { width: t(0.0) }, ..base }),
                    error("width", ErrorKind::NotPositive)
                );

                let dob = |mass, force_constant, bandwidth| {
                    DisturbanceObserver::new(DisturbanceObserverConfig::new(mass, force_constant, bandwidth), h()).unwrap_err()
                };
                assert_eq!(dob(t(0.0), t(0.8), t(100.0)), error("mass", ErrorKind::NotPositive));
                assert_eq!(dob(t(0.044), T::INFINITY, t(100.0)), error("force_constant", ErrorKind::NotFinite));
                assert_eq!(dob(t(0.044), t(0.8), T::NAN), error("bandwidth", ErrorKind::NotFinite));

                let lugre = |config: LuGreObserverConfig<T>| LuGreObserver::new(config, h()).unwrap_err();
                let base = LuGreObserverConfig::new(map(), t(4e4), t(41.9), t(100.0), t(0.8));
                let zero_coulomb = FrictionMap { coulomb: t(0.0), ..map() };
                assert_eq!(lugre(LuGreObserverConfig { friction: zero_coulomb, ..base }), error("coulomb", ErrorKind::NotPositive));
                assert_eq!(lugre(LuGreObserverConfig { stiffness: t(0.0), ..base }), error("stiffness", ErrorKind::NotPositive));
                assert_eq!(lugre(LuGreObserverConfig { damping: t(-1.0), ..base }), error("damping", ErrorKind::Negative));
                assert_eq!(lugre(LuGreObserverConfig { gain: T::NAN, ..base }), error("gain", ErrorKind::NotFinite));

                // `σ₀ / F_c` overflows through the Coulomb level: before the fix it was reported
                // on `stiffness`, which the user had not changed.
                let tiny_coulomb = FrictionMap { coulomb: T::MIN_POSITIVE, ..map() };
                assert_eq!(lugre(LuGreObserverConfig { friction: tiny_coulomb, ..base }), error("coulomb", ErrorKind::Overflow));
                let stiff = LuGreObserverConfig { stiffness: T::MAX, ..base };
                assert_eq!(lugre(stiff), error("stiffness", ErrorKind::Overflow));

                // A level whose command `F / K_t` overflows names the level that was set: before
                // the fix `coulomb = MAX` was reported on `stiction` (as below it) and
                // `stiction = MAX` was accepted, its observer frozen by a relaxation rate
                // `σ₀ |v| / g(v)` of nothing at ordinary speeds.
                let huge = |coulomb: T, stiction: T| FrictionMap { coulomb, stiction, ..map() };
                let overflows = [
                    (huge(T::MAX, T::MAX), "coulomb"),
                    (huge(T::MAX, t(0.6)), "coulomb"),
                    (huge(t(0.4), T::MAX), "stiction"),
                ];
                for (friction, parameter) in overflows {
                    let expected = error(parameter, ErrorKind::Overflow);
                    assert_eq!(ff(FeedforwardConfig { friction, ..FeedforwardConfig::new(map(), t(0.8)) }), expected);
                    assert_eq!(lugre(LuGreObserverConfig { friction, ..base }), expected);
                }
                // A force constant so small that an ordinary level overflows names it.
                let weak = LuGreObserverConfig { force_constant: T::MIN_POSITIVE, friction: huge(t(0.4), t(1e3)), ..base };
                assert_eq!(lugre(weak), error("force_constant", ErrorKind::Overflow));
                // The largest levels in command units that are finite are accepted.
                let largest = huge(T::MAX / t(2.0), T::MAX / t(2.0));
                assert!(FrictionFeedforward::new(FeedforwardConfig::new(largest, t(1.0))).is_ok());
                assert!(LuGreObserver::new(LuGreObserverConfig { friction: largest, force_constant: t(1.0), ..base }, h()).is_ok());

                let dither = |config: DitherConfig<T>| Dither::new(config, h()).unwrap_err();
                let base = DitherConfig::new(t(0.5), t(100.0));
                assert_eq!(dither(DitherConfig { amplitude: t(-0.5), ..base }), error("amplitude", ErrorKind::Negative));
                assert_eq!(dither(DitherConfig { frequency: t(0.0), ..base }), error("frequency", ErrorKind::NotPositive));
                assert_eq!(dither(DitherConfig { phase: T::INFINITY, ..base }), error("phase", ErrorKind::NotFinite));
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]

                /// Finite inputs give finite commands; the compensated sum stays within its
                /// limits; each compensation stays within its law's bound; at any period the
                /// laws are built for.
                #[test]
                fn finite_inputs_give_bounded_finite_outputs(samples in samples(200), h in 1e-4..5e-3f64) {
                    let period = Period::new(t(h)).unwrap();
                    for kind in KINDS {
                        let [mut alone, mut compensated] = laws_at(kind, period);
                        for (out, s) in outputs(alone.as_mut(), &samples).iter().zip(&samples) {
                            prop_assert!(out.command.is_finite(), "{kind:?} alone");
                            prop_assert_eq!(out.command, out.terms.feedforward);
                            let bound = match kind {
                                // (F_s + F_v |v| + m |a|) / K_t
                                Kind::Feedforward => (0.6 + 0.16 * s.1.abs() + 0.044 * s.2.abs()) / 0.8,
                                Kind::Dither => 0.5,
                                _ => f64::INFINITY,
                            };
                            // One rounding of each term, relative to the bound.
                            prop_assert!(f64::from(out.command).abs() <= bound * (1.0 + 8.0 * f64::from(T::EPSILON)));
                        }
                        for out in outputs(compensated.as_mut(), &samples) {
                            prop_assert!(out.command.is_finite() && out.command.abs() <= t(3.0), "{kind:?}");
                            prop_assert!(out.saturated || out.command == out.terms.sum());
                        }
                    }
                }

                /// A sample with a NaN or infinite input returns the previous output and leaves
                /// no trace: afterwards the outputs are those of a run without that sample.
                #[test]
                fn a_non_finite_sample_leaves_no_trace(
                    samples in samples(60),
                    at in 0usize..60,
                    field in 0usize..5,
                    infinite in any::<bool>(),
                ) {
                    let at = at % samples.len();
                    let bad_value = if infinite { f64::INFINITY } else { f64::NAN };
                    let mut bad = samples[at];
                    match field {
                        0 => bad.0 = bad_value,
                        1 => bad.1 = bad_value,
                        2 => bad.2 = bad_value,
                        3 => bad.3 = bad_value,
                        _ => bad.4 = bad_value,
                    }
                    let mut with_bad = samples.clone();
                    with_bad.insert(at, bad);
                    for kind in KINDS {
                        for (mut law, mut twin) in laws(kind).into_iter().zip(laws(kind)) {
                            let disturbed = outputs(law.as_mut(), &with_bad);
                            let clean = outputs(twin.as_mut(), &samples);
                            let previous = if at == 0 { Output::default() } else { disturbed[at - 1] };
                            prop_assert_eq!(disturbed[at], previous, "{:?}", kind);
                            prop_assert_eq!(&disturbed[..at], &clean[..at]);
                            prop_assert_eq!(&disturbed[at + 1..], &clean[at..]);
                        }
                    }
                }

                /// A non-finite applied command, with a finite reference and measurement, is
                /// skipped like any non-finite input, by every compensator whether it uses the
                /// applied command or not: it returns the previous compensation and afterwards
                /// the compensations are those of a run without that sample. Before the fix only
                /// the disturbance observer skipped it; the feed-forward, the LuGre observer and
                /// the dither computed with it (the dither advanced its phase).
                #[test]
                fn a_non_finite_applied_command_leaves_no_trace(
                    samples in samples(60),
                    at in 0usize..60,
                    bad in prop::sample::select(vec![T::NAN, T::INFINITY, T::NEG_INFINITY]),
                ) {
                    let at = at % samples.len();
                    let mut with_bad = samples.clone();
                    with_bad.insert(at, samples[at]);
                    // An applied command that varies from sample to sample, as in a loop.
                    let applied = |k: usize| t(0.1 * (k as f64).sin());
                    for kind in KINDS {
                        let disturbed = compensations(compensator(kind).as_mut(), &with_bad, |k| match k.cmp(&at) {
                            core::cmp::Ordering::Less => applied(k),
                            core::cmp::Ordering::Equal => bad,
                            core::cmp::Ordering::Greater => applied(k - 1),
                        });
                        let clean = compensations(compensator(kind).as_mut(), &samples, applied);
                        let previous = if at == 0 { t(0.0) } else { disturbed[at - 1] };
                        prop_assert_eq!(disturbed[at], previous, "{:?}", kind);
                        prop_assert_eq!(&disturbed[..at], &clean[..at]);
                        prop_assert_eq!(&disturbed[at + 1..], &clean[at..], "{:?}", kind);
                    }
                }

                /// After a reset each law repeats what it did when new.
                #[test]
                fn reset_returns_to_the_built_state(samples in samples(100)) {
                    for kind in KINDS {
                        for mut law in laws(kind) {
                            let first = outputs(law.as_mut(), &samples);
                            law.reset();
                            prop_assert_eq!(outputs(law.as_mut(), &samples), first, "{:?}", kind);
                        }
                    }
                }

                /// The feed-forward is odd in the motion: reversing velocity and acceleration
                /// reverses the command exactly, for every sign shape.
                #[test]
                fn feedforward_is_odd_in_the_motion(v in -0.05..0.05f64, a in -2.0..2.0f64, width in 1e-4..5e-3f64) {
                    let shapes = [
                        SignShape::Hard,
                        SignShape::Tanh { width: t(width) },
                        SignShape::DeadBand { width: t(width) },
                        SignShape::BoundaryLayer { width: t(width) },
                    ];
                    for sign in shapes {
                        let config = FeedforwardConfig { mass: t(0.044), sign, ..FeedforwardConfig::new(map(), t(0.8)) };
                        let mut ff = FrictionFeedforward::new(config).unwrap();
                        let rest = Measurement::default();
                        let forward = ff.compensate(&Reference::new(t(0.0), t(v), t(a)), &rest, t(0.0));
                        let backward = ff.compensate(&Reference::new(t(0.0), t(-v), t(-a)), &rest, t(0.0));
                        prop_assert_eq!(forward, -backward);
                        if let SignShape::DeadBand { .. } = sign {
                            if v.abs() <= width {
                                // Inside the band only the viscous and inertia terms remain.
                                let expected = (t(0.16) * t(v) + t(0.044) * t(a)) / t(0.8);
                                prop_assert!((forward - expected).abs() <= T::EPSILON * t(4.0));
                            }
                        }
                    }
                }

                /// Sliding steadily at `v`, the LuGre observer's estimate settles on the model's
                /// steady state `g(v) sgn(v) + σ₂ v`.
                #[test]
                fn lugre_estimate_settles_on_the_steady_state(v in 1e-3..0.1f64, backward in any::<bool>()) {
                    let v = if backward { -v } else { v };
                    let mut observer = lugre();
                    // The slowest relaxation, at 1 mm/s: g / (σ₀ |v|) ≈ 12 ms; 300 ms is 25 of them.
                    let (r, m) = (Reference::new(t(0.0), t(v), t(0.0)), Measurement::new(t(0.0), t(v)));
                    for _ in 0..300 {
                        observer.compensate(&r, &m, t(0.0));
                    }
                    let expected = map().level(t(v)) * t(v.signum()) + t(0.16) * t(v);
                    // f64: the relaxed transient (e^-25) and rounding, far below 1e-6 N. f32: the
                    // force σ₀ ẑ + σ₁ ẑ' cancels to relative eps in each of σ₀ ẑ ≈ F_c and σ₁ ẑ'.
                    let tolerance = if core::mem::size_of::<T>() == 8 { 1e-6 } else { 1e-4 };
                    prop_assert!(f64::from((observer.force() - expected).abs()) < tolerance);
                    prop_assert_eq!(observer.compensation(), observer.force() / t(0.8));
                }
            }

            #[test]
            fn lugre_correction_integrates_the_error_at_rest() {
                // At rest (v = 0) the bristle estimate moves only by the correction k e: after
                // n samples ẑ = n k e h and F̂ = σ₀ n k e h + σ₁ k e.
                let mut observer = lugre();
                let (r, m) = (Reference::setpoint(t(1e-5)), Measurement::new(t(0.0), t(0.0)));
                for n in 1..=20 {
                    observer.compensate(&r, &m, t(0.0));
                    let expected = 4e4 * n as f64 * 100.0 * 1e-5 * 1e-3 + 41.9 * 100.0 * 1e-5;
                    // Rounding of n additions of k e h to ẑ, relative eps each.
                    let tolerance = expected * 4.0 * n as f64 * f64::from(T::EPSILON);
                    assert!((f64::from(observer.force()) - expected).abs() <= tolerance, "n = {n}");
                }
            }

            #[test]
            fn dither_is_a_sampled_sine_at_any_time() {
                // 100 Hz from phase 1 rad at 1 kHz for 100 s: the accumulated phase stays on
                // sin(φ₀ + 2π f k h) to within the rounding of k additions.
                let config = DitherConfig { phase: t(1.0), ..DitherConfig::new(t(0.5), t(100.0)) };
                let mut dither = Dither::new(config, h()).unwrap();
                let (r, m) = (Reference::setpoint(t(0.0)), Measurement::default());
                for k in 0..100_000u32 {
                    let u = f64::from(dither.compensate(&r, &m, t(0.0)));
                    // 100 Hz at 1 kHz repeats every 10 samples: the exact phase is φ₀ + 2π (k mod 10) / 10.
                    let exact = 0.5 * (1.0 + 2.0 * core::f64::consts::PI * f64::from(k % 10) / 10.0).sin();
                    // Each step rounds the phase (kept in [0, 2π)) by at most 4 eps·2π, and the
                    // increment itself is rounded once: k of each.
                    let drift = f64::from(k + 1) * 8.0 * core::f64::consts::PI * f64::from(T::EPSILON);
                    assert!((u - exact).abs() <= 0.5 * drift + 1e-15, "k = {k}: {u} vs {exact}");
                }
            }

            #[test]
            fn dither_above_the_sampling_rate_aliases_as_a_sampled_sine() {
                let h = h();
                let (r, m) = (Reference::setpoint(t(0.0)), Measurement::default());
                let run = |frequency: T, period: Period<T>, n: usize| {
                    let config = DitherConfig { phase: t(1.0), ..DitherConfig::new(t(0.5), frequency) };
                    let mut dither = Dither::new(config, period).unwrap();
                    (0..n).map(|_| dither.compensate(&r, &m, t(0.0))).collect::<Vec<T>>()
                };
                // 1e300 Hz (f32: 1e30 Hz) at 1 kHz is a whole number of turns per sample (the
                // exact product of the two floats is an integer): every sample is at the initial
                // phase. Before the fix the phase `2π f h` had lost its fraction and every sample
                // after the first was at a rounding artefact (0 here).
                let whole = if core::mem::size_of::<T>() == 8 { 1e300 } else { 1e30 };
                let first = t(0.5) * t(1.0).sin();
                assert_eq!(run(t(whole), h, 10), vec![first; 10]);
                // So is any frequency at a period whose `f h` overflows (and so does `2π f h`):
                // the phase repeats, with no recovery, where before the fix it overflowed and
                // restarted from its initial value.
                let longest = Period::new(T::MAX).unwrap();
                assert_eq!(run(t(250.0), longest, 10), vec![first; 10]);
                let config = DitherConfig { phase: t(1.0), ..DitherConfig::new(t(0.5), t(250.0)) };
                let mut dither = Dither::new(config, longest).unwrap();
                for _ in 0..3 {
                    assert_eq!(dither.compensate(&r, &m, t(0.0)), first);
                    assert!(!dither.recovered());
                }
                // 1250 Hz at 1 kHz aliases to 250 Hz: the samples of φ₀ + 2π k / 4.
                for (k, u) in run(t(1250.0), h, 1000).into_iter().enumerate() {
                    let exact = 0.5 * (1.0 + core::f64::consts::FRAC_PI_2 * (k % 4) as f64).sin();
                    // As for `dither_is_a_sampled_sine_at_any_time`: k + 1 steps, each rounding
                    // the phase by at most 4 eps·2π and its increment once.
                    let drift = (k + 1) as f64 * 8.0 * core::f64::consts::PI * f64::from(T::EPSILON);
                    assert!((f64::from(u) - exact).abs() <= 0.5 * drift + 1e-15, "k = {k}: {u} vs {exact}");
                }
            }

            #[test]
            fn compensated_adds_the_compensation_and_limits_the_sum() {
                // The PID asks 1 mm * 1000 A/m = 1 A; the feed-forward 0.6 N / 0.8 N/A = 0.75 A
                // (a slow forward command: the Stribeck level is F_s).
                let pid = Pid::new(PidConfig::new(t(1000.0), t(0.0), t(0.0)), h()).unwrap();
                let config = FeedforwardConfig::new(FrictionMap::stribeck(t(0.4), t(0.6), t(1.0), t(0.0)), t(0.8));
                let r = Reference::new(t(1e-3), t(1e-9), t(0.0));
                let m = Measurement::default();
                let mut wide = Compensated::new(pid, FrictionFeedforward::new(config).unwrap(), limits());
                let out = wide.step(&r, &m);
                assert_eq!(out.terms.proportional, t(1.0));
                assert!((out.terms.feedforward - t(0.75)).abs() <= t(1e-6));
                assert_eq!(out.command, out.terms.sum());
                assert!(!out.saturated);
                let mut narrow = Compensated::new(pid, FrictionFeedforward::new(config).unwrap(), Limits::symmetric(t(1.5)).unwrap());
                let out = narrow.step(&r, &m);
                assert_eq!(out.command, t(1.5));
                assert!(out.saturated);
                assert_eq!(narrow.compensator().compensation(), out.terms.feedforward);
            }

            #[test]
            fn the_observer_is_told_the_applied_command() {
                // Inside `Compensated` the observer sees the limited sum of the last sample: a
                // held axis with 2 A applied (of which the PID asked for 2.5 A, clipped) carries
                // 2 A * 0.8 N/A = 1.6 N of disturbance.
                let pid = Pid::new(PidConfig::new(t(2500.0), t(0.0), t(0.0)), h()).unwrap();
                let mut law = Compensated::new(pid, observer(), Limits::symmetric(t(2.0)).unwrap());
                let (r, m) = (Reference::setpoint(t(1e-3)), Measurement::default());
                for _ in 0..100 {
                    law.step(&r, &m);
                }
                // 100 samples at g h = 0.5: settled to e^-50 of the step.
                let estimate = law.compensator().estimate();
                assert!((estimate - t(1.6)).abs() <= t(1.6) * T::EPSILON * t(64.0), "{estimate}");
            }
        }
    };
}

contract!(f64_contract, f64);
contract!(f32_contract, f32);
