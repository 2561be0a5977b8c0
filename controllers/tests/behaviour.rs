//! Behaviour users rely on: the sign rule at zeros, dwells and chatter; typed configuration errors;
//! non-finite samples; manual mode; and a differential test against the `pid` crate.

use approx::assert_relative_eq;
use proptest::prelude::*;
use stiction_controllers::*;

/// The period the laws of these tests are built for: 1 ms.
fn period() -> Period<f64> {
    Period::new(1e-3).unwrap()
}

fn command_velocity_flips(velocities: &[f64]) -> usize {
    let mut latch = DirectionLatch::new(VelocitySource::Command, 0.0).unwrap();
    let at_rest = Measurement::new(0.0, 0.0);
    velocities.iter().filter(|&&v| latch.update(&Reference::new(0.0, v, 0.0), &at_rest)).count()
}

#[test]
fn exact_zero_and_dwell_give_one_flip_per_reversal() {
    // Through an exact zero: Eq. 13's product test would miss this reversal.
    assert_eq!(command_velocity_flips(&[1.0, 0.0, -1.0]), 1);
    // A dwell at zero and a return in the same direction: no reversal.
    assert_eq!(command_velocity_flips(&[1.0, 0.0, 0.0, 0.0, 2.0]), 0);
    // A dwell between two directions: one reversal, when the new direction appears.
    assert_eq!(command_velocity_flips(&[1.0, 0.0, 0.0, 0.0, -0.5, -1.0]), 1);
    // The first motion in the negative direction reverses the initial positive direction.
    assert_eq!(command_velocity_flips(&[0.0, -1.0, -1.0]), 1);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// A measured velocity `cos(ωt)` plus noise smaller than the band: exactly one flip per
    /// physical reversal, however the noise chatters around zero.
    #[test]
    fn hysteresis_gives_one_flip_per_reversal(
        noise in prop::collection::vec(-1.0..1.0f64, 4000),
        band in 0.05..0.3f64,
        periods in 1usize..4,
    ) {
        let mut latch = DirectionLatch::new(VelocitySource::Measured, band).unwrap();
        let reference = Reference::setpoint(0.0);
        let n = noise.len();
        let mut flips = 0;
        for (k, w) in noise.iter().enumerate() {
            let phase = 2.0 * core::f64::consts::PI * periods as f64 * k as f64 / n as f64;
            // Start just after a crest so the initial positive direction is the physical one.
            let v = (phase + 0.1).cos() + 0.99 * band * w;
            flips += usize::from(latch.update(&reference, &Measurement::new(0.0, v)));
        }
        // cos(phase + 0.1) over `periods` full turns crosses zero 2 * periods times.
        prop_assert_eq!(flips, 2 * periods);
    }
}

#[test]
fn constructors_name_the_bad_parameter() {
    let bad = |config: PidConfig<f64>| Pid::new(config, period()).unwrap_err();
    let base = PidConfig::new(1.0, 1.0, 1.0);
    let gains = |kp, ki, kd| PidConfig { gains: Gains { kp, ki, kd }, ..base };
    assert_eq!(bad(gains(-1.0, 1.0, 1.0)), ConfigError::new("kp", ErrorKind::Negative));
    assert_eq!(bad(gains(1.0, f64::NAN, 1.0)), ConfigError::new("ki", ErrorKind::NotFinite));
    assert_eq!(bad(gains(1.0, 1.0, f64::INFINITY)), ConfigError::new("kd", ErrorKind::NotFinite));
    assert_eq!(
        bad(PidConfig { derivative_filter: -1e-3, ..base }),
        ConfigError::new("derivative_filter", ErrorKind::Negative)
    );
    assert_eq!(
        bad(PidConfig { proportional_weight: 1.5, ..base }),
        ConfigError::new("proportional_weight", ErrorKind::OutOfRange)
    );
    assert_eq!(
        bad(PidConfig { anti_windup: AntiWindup::BackCalculation { tracking_gain: -2.0 }, ..base }),
        ConfigError::new("tracking_gain", ErrorKind::Negative)
    );
    assert_eq!(
        Limits::new(1.0, -1.0).unwrap_err(),
        ConfigError::new("min", ErrorKind::MinAboveMax)
    );
    assert_eq!(Limits::new(f64::NAN, 1.0).unwrap_err().kind, ErrorKind::NotFinite);
    assert_eq!(Limits::symmetric(-1.0).unwrap_err().kind, ErrorKind::Negative);
    for period in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(Period::new(period).unwrap_err().parameter, "period");
    }
    assert_eq!(Period::new(0.0f32).unwrap_err().kind, ErrorKind::NotPositive);
    assert_eq!(
        ReversedPid::reversed(base, VelocitySource::Measured, -0.1, period()).unwrap_err(),
        ConfigError::new("hysteresis", ErrorKind::Negative)
    );
    let adaptive = SlotineLiConfig::new(0.05, 10.0, 100.0, 100.0);
    let bad_adaptive = |c: SlotineLiConfig<f64>| SlotineLi::new(c, period()).unwrap_err();
    assert_eq!(bad_adaptive(SlotineLiConfig { lambda: 0.0, ..adaptive }).parameter, "lambda");
    assert_eq!(bad_adaptive(SlotineLiConfig { gamma: -1.0, ..adaptive }).parameter, "gamma");
    assert_eq!(bad_adaptive(SlotineLiConfig { mass: f64::NAN, ..adaptive }).parameter, "mass");
    assert_eq!(
        bad_adaptive(SlotineLiConfig {
            initial_estimate: 3.0,
            projection: Limits::new(0.0, 1.0).unwrap(),
            ..adaptive
        }),
        ConfigError::new("initial_estimate", ErrorKind::OutOfRange)
    );
    assert_eq!(
        bad_adaptive(SlotineLiConfig {
            sign: Some(SignShape::BoundaryLayer { width: 0.0 }),
            ..adaptive
        })
        .parameter,
        "width"
    );
    let multi = MultiAxisConfig::<f64, 2, 6>::uniform(1.0, 1.0, 1.0);
    let regressor = MassCoulombViscous::new(VelocitySource::Measured, SignShape::Hard).unwrap();
    let err =
        MultiAxisSlotineLi::new(MultiAxisConfig { leakage: -1.0, ..multi }, regressor, period());
    assert_eq!(err.unwrap_err().parameter, "leakage");
    assert_eq!(
        MassCoulombViscous::new(VelocitySource::Measured, SignShape::BoundaryLayer { width: 0.0 })
            .unwrap_err(),
        ConfigError::new("width", ErrorKind::NotPositive)
    );
    let text = ConfigError::new("kp", ErrorKind::Negative).to_string();
    assert_eq!(text, "invalid `kp`: must not be negative");
}

/// Samples with a NaN or infinite field somewhere.
fn poisoned(
    sample: (f64, f64, f64, f64, f64),
    which: usize,
    bad: f64,
) -> (Reference<f64>, Measurement<f64>) {
    let mut v = [sample.0, sample.1, sample.2, sample.3, sample.4];
    v[which] = bad;
    (Reference::new(v[0], v[1], v[2]), Measurement::new(v[3], v[4]))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// A controller fed non-finite samples behaves exactly like a twin that never saw them: no
    /// panic, no NaN in its state, and normal output on the next finite sample.
    #[test]
    fn non_finite_samples_are_ignored(
        samples in prop::collection::vec(
            ((-1e-3..1e-3f64, -1e-2..1e-2f64, -1.0..1.0f64, -1e-3..1e-3f64, -1e-2..1e-2f64),
             prop::option::weighted(0.2, (0usize..5, prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)]))),
            1..150),
        law in 0usize..3,
    ) {
        let make = || -> Box<dyn Controller<f64>> {
            let pid = PidConfig {
                derivative_filter: 1e-3,
                output_limits: Limits::symmetric(2.0).unwrap(),
                anti_windup: AntiWindup::BackCalculation { tracking_gain: 100.0 },
                ..PidConfig::new(2e3, 1e5, 10.0)
            };
            match law {
                0 => Box::new(Pid::new(pid, period()).unwrap()),
                1 => Box::new(ReversedPid::reversed(pid, VelocitySource::Measured, 1e-3, period()).unwrap()),
                _ => Box::new(SlotineLi::new(SlotineLiConfig::new(0.05, 20.0, 100.0, 1e3), period()).unwrap()),
            }
        };
        let (mut exposed, mut twin) = (make(), make());
        let mut last = Output::default();
        for (sample, poison) in &samples {
            match poison {
                Some((which, bad)) => {
                    let (r, m) = poisoned(*sample, *which, *bad);
                    let held = exposed.step(&r, &m);
                    prop_assert_eq!(held, last, "a non-finite sample holds the last output");
                }
                None => {
                    let (r, m) = poisoned(*sample, 0, sample.0);
                    last = exposed.step(&r, &m);
                    prop_assert_eq!(last, twin.step(&r, &m));
                    prop_assert!(last.command.is_finite());
                }
            }
        }
    }
}

#[test]
fn huge_finite_inputs_never_produce_nan() {
    let config = PidConfig {
        output_limits: Limits::symmetric(1.0).unwrap(),
        ..PidConfig::new(1e300, 1e300, 1e300)
    };
    let h = Period::new(1e-3).unwrap();
    let mut pid = ReversedPid::reversed(config, VelocitySource::Measured, 0.0, h).unwrap();
    for k in 0..50 {
        let x = if k % 2 == 0 { f64::MAX } else { -f64::MAX };
        let out = pid.step(&Reference::new(x, x, x), &Measurement::new(-x, -x));
        assert!(!out.command.is_nan() && !pid.integral().is_nan());
    }
    let out = pid.step(&Reference::setpoint(0.0), &Measurement::new(0.0, 0.0));
    assert!(out.command.is_finite());
}

#[test]
fn manual_mode_is_bumpless_both_ways() {
    let config = PidConfig {
        output_limits: Limits::symmetric(5.0).unwrap(),
        ..PidConfig::new(100.0, 1000.0, 0.0)
    };
    let h = Period::new(1e-3).unwrap();
    let mut pid = Pid::new(config, h).unwrap();
    let at = |x| Measurement::new(x, 0.0);
    let reference = Reference::setpoint(0.01);
    for _ in 0..10 {
        pid.step(&reference, &at(0.0));
    }
    pid.set_mode(Mode::Manual(0.7));
    let manual = pid.step(&reference, &at(0.005));
    assert_eq!(manual.command, 0.7);
    // The integrator tracked the manual output, so the law's own terms explain it.
    assert_relative_eq!(manual.terms.sum(), 0.7, max_relative = 1e-12);
    pid.set_mode(Mode::Automatic);
    let back = pid.step(&reference, &at(0.005));
    // Same error as the manual sample: only the new integral increment K_I e h differs.
    assert_relative_eq!(back.command, 0.7 + 1000.0 * 0.005 * 1e-3, max_relative = 1e-12);
    // A NaN manual value is refused.
    pid.set_mode(Mode::Manual(f64::NAN));
    assert_eq!(pid.mode(), Mode::Automatic);
}

#[test]
fn practical_gains_follow_eq16() {
    let g = Gains::from_adaptive(4.0, 25.0, 10.0);
    assert_eq!((g.kp, g.ki, g.kd), (4.0 * 25.0 + 10.0, 10.0 * 25.0, 4.0));
}

#[test]
fn derivative_filter_is_first_order() {
    // A unit ramp of the measurement makes the raw rate -1 from the second sample on; the filter
    // approaches it as 1 - a^n with a = T_f / (T_f + h).
    let (tf, h) = (4e-3, 1e-3);
    let config = PidConfig { derivative_filter: tf, ..PidConfig::new(0.0, 0.0, 1.0) };
    let mut pid = Pid::new(config, Period::new(h).unwrap()).unwrap();
    let a: f64 = tf / (tf + h);
    pid.step(&Reference::setpoint(0.0), &Measurement::new(0.0, 0.0));
    for n in 1..20 {
        let out = pid.step(&Reference::setpoint(0.0), &Measurement::new(n as f64 * h, 0.0));
        // Within a few roundings of the closed form.
        assert_relative_eq!(out.terms.derivative, -(1.0 - a.powi(n)), max_relative = 1e-12);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The `pid` crate and our PID configured alike give the same output sequence. With a 1 s
    /// period the per-sample gains of the `pid` crate are our SI gains and every operation
    /// happens in the same order, so the outputs are bit-identical.
    #[test]
    fn matches_the_pid_crate(
        kp in 0.0..10.0f64, ki in 0.0..5.0f64, kd in 0.0..5.0f64,
        i_limit in 0.1..10.0f64, out_limit in 0.1..20.0f64,
        setpoints in prop::collection::vec(-5.0..5.0f64, 1..8),
        measurements in prop::collection::vec(-5.0..5.0f64, 1..200),
    ) {
        let mut theirs = pid::Pid::new(setpoints[0], out_limit);
        theirs.p(kp, f64::INFINITY).i(ki, i_limit).d(kd, f64::INFINITY);
        let config = PidConfig {
            derivative_weight: 0.0,
            output_limits: Limits::symmetric(out_limit).unwrap(),
            integrator_limits: Limits::symmetric(i_limit).unwrap(),
            anti_windup: AntiWindup::None,
            ..PidConfig::new(kp, ki, kd)
        };
        let h = Period::new(1.0).unwrap();
        let mut ours = Pid::new(config, h).unwrap();
        for (k, &y) in measurements.iter().enumerate() {
            let r = setpoints[k * setpoints.len() / measurements.len()];
            theirs.setpoint(r);
            let expected = theirs.next_control_output(y);
            let out = ours.step(&Reference::setpoint(r), &Measurement::new(y, 0.0));
            prop_assert_eq!(out.command, expected.output);
            prop_assert_eq!(out.terms.integral, expected.i);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// A move, a dwell whose command velocity keeps rounding-size residues of either sign, and
    /// a move back: the exact command sign may flip on the residues, the banded one flips once.
    #[test]
    fn command_band_ignores_residues_in_a_dwell(
        residues in prop::collection::vec(-1e-9..1e-9f64, 1..200),
        back in any::<bool>(),
    ) {
        let mut banded =
            DirectionLatch::new(VelocitySource::Command, 1e-6).unwrap();
        let at_rest = Measurement::new(0.0, 0.0);
        let last = if back { -1e-3 } else { 1e-3 };
        let velocities = std::iter::once(1e-3).chain(residues.iter().copied()).chain([last]);
        let flips = velocities
            .filter(|&v| banded.update(&Reference::new(0.0, v, 0.0), &at_rest))
            .count();
        prop_assert_eq!(flips, usize::from(back));
    }
}
