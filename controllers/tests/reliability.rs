//! Regressions of the controllers' edge cases: back-calculation stable for every tracking
//! gain, recovery from overflow instead of a frozen controller, `set_gains` and `Limits` that
//! cannot store or command infinities, and derived quantities checked at construction; errors
//! that name the parameter that was set, overflowed outputs without a NaN term, and a dither that
//! keeps its phase over a period that overflows it.

use approx::assert_relative_eq;
use stiction_controllers::*;

const H: f64 = 1e-3; // s, 1 kHz

fn period() -> Period<f64> {
    Period::new(H).unwrap()
}

fn at_rest() -> Measurement<f64> {
    Measurement::new(0.0, 0.0)
}

/// The README's design for the paper's coil (a triple pole at 20 Hz): K_P 2606 A/m,
/// K_I 1.09e5 A/(m s), K_D 20.7 A s/m, ±3 A, back-calculation.
fn coil_config(tracking_gain: f64) -> PidConfig<f64> {
    PidConfig {
        output_limits: Limits::symmetric(3.0).unwrap(),
        anti_windup: AntiWindup::BackCalculation { tracking_gain },
        ..PidConfig::new(2606.0, 1.09e5, 20.7)
    }
}

#[test]
fn back_calculation_with_large_tracking_gains_stays_bounded_and_never_freezes() {
    // K_b h = 3 and 5: the explicit update diverged (factor 1 - K_b h < -1 per sample).
    for tracking_gain in [3000.0, 5000.0] {
        for step in [2e-3, 5e-3] {
            let mut pid = Pid::new(coil_config(tracking_gain), period()).unwrap();
            let reference = Reference::setpoint(step);
            let (kp, ki) = (2606.0, 1.09e5);
            let pushed = ki * step * H; // what one sample integrates, A
            let fraction = -(-tracking_gain * H).exp_m1();
            // The held axis saturates the output at +3 A; the integrator settles where the
            // tracking removes exactly one sample's integration from the excess.
            let settled = 3.0 - kp * step - pushed + pushed / fraction;
            for k in 0..2000 {
                let out = pid.step(&reference, &at_rest());
                assert_eq!(out.command, 3.0, "K_b {tracking_gain}, step {step}, sample {k}");
                assert!(!out.recovered);
                // Between zero and the settled value, never beyond (no overshoot).
                assert!(pid.integral() <= 0.0 && pid.integral() >= settled - 1e-12);
            }
            // Converged geometrically by exp(-K_b h) per sample: rounding only is left (a few
            // ulps of the terms, which are of order 10 A).
            assert_relative_eq!(pid.integral(), settled, max_relative = 1e-12);
            // Back on target the controller follows: the derivative's kick (-2 m/s, -41 A)
            // saturates it once, then the integral alone is tracked back within the limits.
            let mut out = pid.step(&Reference::setpoint(0.0), &at_rest());
            for _ in 0..20 {
                out = pid.step(&Reference::setpoint(0.0), &at_rest());
            }
            assert!(pid.integral().abs() <= 3.0 + 1e-9);
            // Twenty samples of convergence by exp(-K_b h) <= exp(-3) leave e^-60 of an excess
            // below 60 A: rounding is all that is left.
            assert_relative_eq!(out.command, pid.integral(), max_relative = 1e-12);
        }
    }
}

#[test]
fn back_calculation_is_the_exact_tracking_update() {
    // One saturated sample from rest with a small K_b: the integrator loses the fraction
    // 1 - exp(-K_b h) of the excess, which equals the old explicit K_b h to first order.
    let tracking_gain = 10.0;
    let mut pid = Pid::new(coil_config(tracking_gain), period()).unwrap();
    let step = 2e-3;
    pid.step(&Reference::setpoint(step), &at_rest());
    let candidate = 1.09e5 * step * H;
    let excess = 2606.0 * step + candidate - 3.0;
    let exact = candidate + (-tracking_gain * H).exp_m1() * excess;
    // A handful of roundings on values of order 1 A.
    assert_relative_eq!(pid.integral(), exact, max_relative = 1e-14);
    let explicit = candidate - tracking_gain * H * excess;
    // Second order: (K_b h)² / 2 of the excess, 1e-4 times it here.
    assert!((pid.integral() - explicit).abs() <= (tracking_gain * H).powi(2) / 2.0 * excess);
}

/// Steps `twin` (freshly built) and `law` (just recovered) on the same normal samples and checks
/// that their outputs agree from sample `skip` on (before it, a differenced derivative still
/// sees the jump back from the extreme sample, which is real).
fn behaves_like_fresh<C: Controller<f64>>(law: &mut C, mut twin: C, skip: usize) {
    for k in 0..50 {
        let reference = Reference::new(1e-3 * (k as f64 * 0.1).sin(), 1e-3, 0.0);
        let measurement = Measurement::new(0.5e-3, 1e-3 * (k as f64 * 0.3).cos());
        let ours = law.step(&reference, &measurement);
        let fresh = twin.step(&reference, &measurement);
        assert!(ours.command.is_finite());
        if k >= skip {
            // The same operations on the same values: equal to the last bit.
            assert_eq!(ours, fresh, "sample {k}");
        }
    }
}

/// Steps a copy of `fresh` at rest with the setpoint `extreme` until the state term that
/// overflowed has been reset (`reset` says when), asserting every command finite and the
/// recovery reported, then checks that it `behaves_like_fresh` from sample `skip` on; returns
/// how many extreme samples the recovery took.
fn recovers_from_overflow<C: Controller<f64> + Copy>(
    fresh: C,
    extreme: f64,
    reset: impl Fn(&C) -> bool,
    skip: usize,
) -> usize {
    let mut law = fresh;
    let mut reported = false;
    for k in 1..10_000 {
        let out = law.step(&Reference::setpoint(extreme), &at_rest());
        assert!(out.command.is_finite());
        reported |= out.recovered;
        if reported && reset(&law) {
            behaves_like_fresh(&mut law, fresh, skip);
            return k;
        }
    }
    panic!("no recovery reported");
}

#[test]
fn pid_driven_into_overflow_returns_to_normal_control() {
    // Unbounded output, e = 1.5e303 m: the integral grows by 1.6e305 A per sample, overflows
    // the sum with P (3.9e306 A) after about 1070 samples, then itself. Before the fix the PID
    // then kept the integral near 1.75e308 A for ever, commanding that from normal samples.
    let config = PidConfig::new(2606.0, 1.09e5, 20.7);
    let fresh = Pid::new(config, period()).unwrap();
    let samples = recovers_from_overflow(fresh, 1.5e303, |pid| pid.integral() == 0.0, 2);
    assert!(samples > 1000, "{samples}");
}

#[test]
fn reversed_pid_driven_into_overflow_returns_to_normal_control() {
    let fresh =
        ReversedPid::reversed(coil_config(3000.0), VelocitySource::Command, 0.0, period()).unwrap();
    let fresh = {
        // Without limits, as above; the reversal latch sees no motion and stays positive.
        let config = PidConfig { output_limits: Limits::unbounded(), ..*fresh.config() };
        ReversedPid::reversed(config, VelocitySource::Command, 0.0, period()).unwrap()
    };
    let samples = recovers_from_overflow(fresh, 1.5e303, |pid| pid.integral() == 0.0, 2);
    assert!(samples > 1000, "{samples}");
}

#[test]
fn pid_with_an_overflowing_derivative_filter_restarts_it() {
    // A differenced jump of 2e306 m within 1 ms: the rate overflows and the filter restarts.
    let config = PidConfig { derivative_filter: 1e-3, ..PidConfig::new(0.0, 0.0, 1.0) };
    let fresh = Pid::new(config, period()).unwrap();
    let mut pid = fresh;
    pid.step(&Reference::setpoint(-1e306), &at_rest());
    let out = pid.step(&Reference::setpoint(1e306), &at_rest());
    assert!(out.recovered && out.command.is_finite());
    // The filter and the differencing restarted as after a reset: equal from the first sample.
    behaves_like_fresh(&mut pid, fresh, 0);
}

#[test]
fn slotine_li_driven_into_overflow_returns_to_normal_control() {
    // 100 e of adaptation per sample at e = 1.5e303 m: the estimate overflows the sum with the
    // P term after about 1200 samples, then itself. Before the fix it stayed near 1.8e308 A (no
    // leakage), commanding that for ever.
    let fresh = SlotineLi::new(SlotineLiConfig::new(0.055, 20.7, 100.0, 1000.0), period()).unwrap();
    let samples = recovers_from_overflow(fresh, 1.5e303, |law| law.estimate() == 0.0, 0);
    assert!(samples > 1000, "{samples}");
}

#[test]
fn disturbance_observer_driven_into_overflow_returns_to_normal_control() {
    let observer =
        DisturbanceObserver::new(DisturbanceObserverConfig::new(0.044, 0.8, 300.0), period());
    let fresh = Compensated::alone(observer.unwrap());
    let mut dob = fresh;
    // A velocity of -1e308 m/s, then rest: M dv / h overflows. Before the fix the observer kept
    // -1e308 as its previous velocity and rejected every later sample.
    dob.step(&Reference::setpoint(0.0), &Measurement::new(0.0, -1e308));
    let out = dob.step(&Reference::setpoint(0.0), &at_rest());
    assert!(out.recovered && out.command == 0.0);
    behaves_like_fresh(&mut dob, fresh, 0);
}

#[test]
fn lugre_observer_driven_into_overflow_returns_to_normal_control() {
    // At rest the error integrates into the deflection, 1e303 m per sample; its force overflows
    // within a few samples. Before the fix the deflection stayed there and every later sample
    // overflowed again.
    let friction = FrictionMap::stribeck(0.4, 0.6, 1e-3, 0.16);
    let config = LuGreObserverConfig::new(friction, 4e4, 41.9, 1e6, 0.8);
    let fresh = Compensated::alone(LuGreObserver::new(config, period()).unwrap());
    let relaxed = |o: &Compensated<f64, _, LuGreObserver<f64>>| o.compensator().deflection() == 0.0;
    let samples = recovers_from_overflow(fresh, 1e300, relaxed, 0);
    assert!(samples > 1, "{samples}");
}

#[test]
fn dither_at_a_period_whose_phase_overflows_keeps_its_phase() {
    // 2π f h overflows for a period of 1e300 s: the exact product, a whole number of turns,
    // leaves the phase where it was. Before the fix the phase restarted from its initial value
    // (reported as a recovery), so that at periods that long the dither was frozen at it.
    let config = DitherConfig { phase: 1.0, ..DitherConfig::new(0.5, 1e10) };
    let dither = Dither::new(config, Period::new(1e300).unwrap());
    let mut dither = Compensated::alone(dither.unwrap());
    let first = dither.step(&Reference::setpoint(0.0), &at_rest());
    assert_eq!(first.command, 0.5 * 1.0_f64.sin());
    for _ in 0..3 {
        let out = dither.step(&Reference::setpoint(0.0), &at_rest());
        assert!(!out.recovered);
        assert_eq!(out, first);
    }
}

#[test]
fn an_overflow_names_the_parameter_that_was_set() {
    // Each edge value in one parameter at a time: an error names that parameter (or, for a
    // Coulomb level above the unchanged stiction, reports `stiction` below it). Before the fix
    // `lambda = MAX` was reported on `kd` (their product overflows), `coulomb = MAX` on
    // `stiction` (its command F_c / K_t overflows, and it lies above F_s) and
    // `coulomb = MIN_POSITIVE` on the LuGre observer's `stiffness` (σ₀ / F_c overflows).
    use stiction_testkit::{each_field, edges};
    let names = |result: Result<(), ConfigError>, name: &'static str| {
        if let Err(e) = result {
            let below = e.kind == ErrorKind::BelowOther { other: name };
            assert!(e.parameter == name || below, "{name}: {e}");
        }
    };
    for x in edges![f64; 1e307, 1e-307, 2.0] {
        let slotine = SlotineLiConfig::new(0.055, 20.7, 100.0, 500.0);
        for (name, config) in each_field!(slotine, x => mass, kd, lambda, gamma) {
            names(SlotineLi::new(config, period()).map(drop), name);
        }
        let map = FrictionMap::stribeck(0.4, 0.6, 1e-3, 0.16);
        let maps = each_field!(map, x => coulomb, stiction, stribeck_velocity, viscous);
        for (name, friction) in maps {
            let ff = FeedforwardConfig::new(friction, 0.8);
            names(FrictionFeedforward::new(ff).map(drop), name);
            let lugre = LuGreObserverConfig::new(friction, 4e4, 41.9, 100.0, 0.8);
            names(LuGreObserver::new(lugre, period()).map(drop), name);
        }
        let lugre = LuGreObserverConfig::new(map, 4e4, 41.9, 100.0, 0.8);
        for (name, config) in each_field!(lugre, x => stiffness, damping, gain, force_constant) {
            names(LuGreObserver::new(config, period()).map(drop), name);
        }
    }
}

#[test]
fn an_overflowed_output_holds_no_nan_term() {
    // A zero gain times a signal that overflowed: its contribution is zero. Before the fix the
    // stored output kept the NaN of `0 * inf` (the Slotine-Li law's `m̂ (x_d'' + Λ e')` with
    // m̂ = 0, its `K_D e'` with K_D = 0, the PID's `K_P e` with K_P = 0), returned again by every
    // skipped sample.
    let no_nan = |out: Output<f64>| {
        let t = out.terms;
        let terms = [t.proportional, t.integral, t.derivative, t.feedforward];
        assert!(terms.iter().all(|x| !x.is_nan()), "{out:?}");
        assert!(out.recovered && out.command.is_finite());
    };
    let (max, min) = (f64::MAX, -f64::MAX);
    let extreme = (Reference::new(max, max, 0.0), Measurement::new(min, min));
    let skipped = (Reference::setpoint(f64::NAN), at_rest());
    let mut laws: [Box<dyn Controller<f64>>; 3] = [
        Box::new(SlotineLi::new(SlotineLiConfig::new(0.0, 20.7, 100.0, 500.0), period()).unwrap()),
        Box::new(SlotineLi::new(SlotineLiConfig::new(0.055, 0.0, 100.0, 500.0), period()).unwrap()),
        Box::new(Pid::new(PidConfig::new(0.0, 1.09e5, 20.7), period()).unwrap()),
    ];
    for law in &mut laws {
        no_nan(law.step(&extreme.0, &extreme.1));
        no_nan(law.step(&skipped.0, &skipped.1));
    }
}

#[test]
fn compensated_reports_the_compensators_recovery() {
    let pid = Pid::new(PidConfig::new(1.0, 0.0, 0.0), period()).unwrap();
    let dob = DisturbanceObserver::new(DisturbanceObserverConfig::new(0.044, 0.8, 300.0), period())
        .unwrap();
    let mut law = Compensated::new(pid, dob, Limits::symmetric(3.0).unwrap());
    law.step(&Reference::setpoint(0.0), &Measurement::new(0.0, -1e308));
    assert!(law.step(&Reference::setpoint(0.0), &at_rest()).recovered);
    assert!(!law.step(&Reference::setpoint(0.0), &at_rest()).recovered);
}

#[test]
fn set_gains_rejects_a_rescale_that_overflows() {
    let mut pid = Pid::new(PidConfig::new(0.0, 0.0, 0.0), period()).unwrap();
    pid.step(&Reference::setpoint(2.0), &at_rest());
    let err = pid.set_gains(Gains { kp: f64::MAX, ki: 0.0, kd: 0.0 }).unwrap_err();
    assert_eq!((err.parameter, err.kind), ("kp", ErrorKind::Overflow));
    assert_eq!(pid.integral(), 0.0);
    assert_eq!(pid.config().gains, Gains { kp: 0.0, ki: 0.0, kd: 0.0 });
    // The derivative part is checked too: a 2e3 m/s rate times -MAX.
    let mut pid = Pid::new(PidConfig::new(0.0, 0.0, 0.0), period()).unwrap();
    pid.step(&Reference::setpoint(0.0), &at_rest());
    pid.step(&Reference::setpoint(2.0), &at_rest());
    let err = pid.set_gains(Gains { kp: 0.0, ki: 0.0, kd: f64::MAX }).unwrap_err();
    assert_eq!((err.parameter, err.kind), ("kd", ErrorKind::Overflow));
}

#[test]
fn limits_must_contain_a_finite_value() {
    let inf = f64::INFINITY;
    let err = Limits::new(inf, inf).unwrap_err();
    assert_eq!((err.parameter, err.kind), ("min", ErrorKind::NotFinite));
    let err = Limits::new(-inf, -inf).unwrap_err();
    assert_eq!((err.parameter, err.kind), ("max", ErrorKind::NotFinite));
    assert!(Limits::new(-inf, inf).is_ok() && Limits::new(3.0, inf).is_ok());
    assert!(Limits::new(-inf, -3.0).is_ok());
    let config = MultiAxisConfig::<f64, 1, 3> {
        initial_estimate: nalgebra::Vector3::repeat(inf),
        lower: nalgebra::Vector3::repeat(inf),
        ..MultiAxisConfig::uniform(1.0, 1.0, 1.0)
    };
    assert_eq!(config.validate().unwrap_err().parameter, "initial_estimate");
}

#[test]
fn reciprocals_and_products_of_parameters_must_be_finite() {
    let overflow = |result: Result<(), ConfigError>, parameter: &str| {
        let err = result.unwrap_err();
        assert_eq!((err.parameter, err.kind), (parameter, ErrorKind::Overflow));
    };
    let tiny = 5e-324;
    let map = FrictionMap::coulomb(0.4, 0.0);
    overflow(
        FrictionFeedforward::new(FeedforwardConfig::new(map, tiny)).map(drop),
        "force_constant",
    );
    let dob = DisturbanceObserverConfig::new(0.044, tiny, 300.0);
    overflow(DisturbanceObserver::new(dob, period()).map(drop), "force_constant");
    let lugre = LuGreObserverConfig::new(map, 4e4, 41.9, 2.0, tiny);
    overflow(LuGreObserver::new(lugre, period()).map(drop), "force_constant");
    let lugre = LuGreObserverConfig::new(FrictionMap::coulomb(1e-10, 0.0), 1e300, 0.0, 2.0, 0.8);
    overflow(LuGreObserver::new(lugre, period()).map(drop), "stiffness");
    // An ordinary stiffness over the smallest Coulomb level: the level is the extreme one.
    let tiny = FrictionMap::coulomb(f64::MIN_POSITIVE, 0.0);
    let lugre = LuGreObserverConfig::new(tiny, 4e4, 0.0, 2.0, 0.8);
    overflow(LuGreObserver::new(lugre, period()).map(drop), "coulomb");
    // K_D Λ = 1.8e307 * 100 overflows the proportional gain.
    let slotine = SlotineLiConfig::new(0.055, 1.8e307, 100.0, 500.0);
    overflow(SlotineLi::new(slotine, period()).map(drop), "kd");
    // An ordinary K_D times Λ = MAX: `lambda` is the one to change.
    let slotine = SlotineLiConfig::new(0.055, 20.7, f64::MAX, 500.0);
    overflow(SlotineLi::new(slotine, period()).map(drop), "lambda");
    overflow(Dither::new(DitherConfig::new(0.5, f64::MAX), period()).map(drop), "frequency");
}

#[test]
fn derivative_filter_with_huge_time_constant_and_period_keeps_its_gain() {
    // T_f = MAX and h = MAX / 2: a = 2/3, 1 - a = 1/3. `T_f + h` used to overflow and silence
    // the derivative (a = 1 - a = 0).
    let config = PidConfig {
        derivative_source: DerivativeSource::Velocities,
        derivative_filter: f64::MAX,
        ..PidConfig::new(0.0, 0.0, 1.0)
    };
    let mut pid = Pid::new(config, Period::new(f64::MAX / 2.0).unwrap()).unwrap();
    let out = pid.step(&Reference::new(0.0, 1.0, 0.0), &at_rest());
    // Two roundings (a quotient and a sum) on a value of order 1.
    assert_relative_eq!(out.terms.derivative, 1.0 / 3.0, max_relative = 1e-15);
}

#[test]
fn multi_axis_slotine_li_driven_into_overflow_returns_to_normal_control() {
    use nalgebra::{Vector1, Vector3};
    let regressor = MassCoulombViscous::new(VelocitySource::Command, SignShape::Hard).unwrap();
    let config = MultiAxisConfig::<f64, 1, 3>::uniform(20.0, 50.0, 10.0);
    let fresh = MultiAxisSlotineLi::new(config, regressor, period()).unwrap();
    let mut law = fresh;
    let sample = |position: f64, velocity: f64| {
        let reference = Reference {
            position: Vector1::new(position),
            velocity: Vector1::new(1e-3),
            acceleration: Vector1::zeros(),
        };
        (reference, Measurement { position: Vector1::zeros(), velocity: Vector1::new(velocity) })
    };
    // e = 1e305 m on target velocity: s = 5e306 m/s, the Coulomb estimate moves by 5e304 A per
    // sample; its sum with K_D s (1e308 A) overflows first, then the estimate itself. Before
    // the fix the estimate stayed near 8e307 A for ever, commanding that from normal samples.
    let (reference, measurement) = sample(1e305, 1e-3);
    let mut samples = 0;
    loop {
        samples += 1;
        assert!(samples < 10_000, "no recovery");
        let out = law.step(&reference, &measurement);
        assert!(out.command.iter().all(|x| x.is_finite()));
        if out.recovered && *law.estimate() == Vector3::zeros() {
            break;
        }
    }
    assert!(samples > 1000, "{samples}");
    let mut twin = fresh;
    for k in 0..50 {
        let (reference, measurement) = sample(1e-3 * (k as f64 * 0.1).sin(), 1e-3);
        // The same operations on the same values: equal to the last bit.
        assert_eq!(law.step(&reference, &measurement), twin.step(&reference, &measurement));
    }
}

/// A regressor with a non-finite entry at finite inputs (here `x_r'' = x_d'' + Λ e'` overflows:
/// `MAX + 50 * 1e307`) skips the sample: the last output is held, flagged as recovered, and the
/// learnt estimates are kept. Before the fix the non-finite update reset every estimate to its
/// initial value, losing what had been learnt.
#[test]
fn multi_axis_slotine_li_skips_a_non_finite_regressor_keeping_its_estimates() {
    use nalgebra::Vector1;
    let regressor = MassCoulombViscous::new(VelocitySource::Command, SignShape::Hard).unwrap();
    let config = MultiAxisConfig::<f64, 1, 3>::uniform(20.0, 50.0, 10.0);
    let mut law = MultiAxisSlotineLi::new(config, regressor, period()).unwrap();
    let reference = |acceleration: f64| Reference {
        position: Vector1::new(1e-4),
        velocity: Vector1::new(1e-3),
        acceleration: Vector1::new(acceleration),
    };
    let at = |velocity: f64| Measurement {
        position: Vector1::zeros(),
        velocity: Vector1::new(velocity),
    };
    let mut last = law.step(&reference(0.1), &at(1e-4));
    for _ in 0..10 {
        last = law.step(&reference(0.1), &at(1e-4));
    }
    let learnt = *law.estimate();
    assert!(learnt.iter().all(|&x| x != 0.0), "{learnt}");
    let twin = law;
    let out = law.step(&reference(f64::MAX), &at(-1e307));
    assert!(out.recovered);
    assert_eq!((out.command, out.model, out.feedback), (last.command, last.model, last.feedback));
    assert_eq!(law, twin);
}
