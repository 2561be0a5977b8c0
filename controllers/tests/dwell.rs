//! The dwell-aware reversed integral: its phases (moving, stopped, the dwell's end), its typed
//! configuration errors, and the step's contract (no NaN from finite inputs, a non-finite sample
//! ignored), in f32 and f64.

use stiction_controllers::*;

const H: f64 = 1e-3;

fn law(bleed: f64) -> DwellReversedPid<f64> {
    let pid = PidConfig::new(2000.0, 2.0e5, 20.0);
    DwellReversedPid::new(DwellConfig::new(pid, 1e-6, bleed), Period::new(H).unwrap()).unwrap()
}

fn step(law: &mut DwellReversedPid<f64>, velocity: f64, error: f64) -> Output<f64> {
    law.step(&Reference::new(0.0, velocity, 0.0), &Measurement::new(-error, 0.0))
}

#[test]
fn moving_it_is_the_reversed_integral() {
    let mut dwell = law(0.02);
    let h = Period::new(H).unwrap();
    let mut paper = ReversedPid::reversed(
        PidConfig::new(2000.0, 2.0e5, 20.0),
        VelocitySource::Command,
        1e-6,
        h,
    )
    .unwrap();
    // A reversal while moving, no sample inside the band: the same integral as the paper's law.
    for (velocity, error) in [(1e-3, 1e-5), (1e-3, 2e-5), (-1e-3, -1e-5), (-1e-3, 3e-6)] {
        let reference = Reference::new(0.0, velocity, 0.0);
        let measured = Measurement::new(-error, 0.0);
        let a = dwell.step(&reference, &measured);
        let b = paper.step(&reference, &measured);
        assert_eq!(a.terms.integral, b.terms.integral);
        // The same terms, summed in another order (the integral last): equal to rounding.
        approx::assert_relative_eq!(a.command, b.command, max_relative = 1e-15);
    }
}

#[test]
fn a_dwell_bleeds_the_integral_and_the_next_move_restores_what_was_learnt() {
    let mut dwell = law(0.02);
    step(&mut dwell, 1e-3, 1e-5);
    step(&mut dwell, 1e-3, 1e-5);
    let learnt = dwell.integral();
    assert!(learnt > 0.0);
    // Stopped, pushed away by 50 um: no integration (infinite in-position band), only the bleed.
    for k in 1..=100 {
        step(&mut dwell, 0.0, 5e-5);
        approx::assert_relative_eq!(
            dwell.integral(),
            learnt * (-(k as f64) * H / 0.02).exp(),
            max_relative = 1e-12
        ); // rounding of k products
    }
    assert_eq!(dwell.learnt(), learnt);
    assert!(!dwell.moving());
    // The next move, backwards: the learnt friction in the new direction, then integration.
    let out = step(&mut dwell, -1e-3, 0.0);
    assert_eq!(out.terms.integral, -learnt);
    // The same direction as before: the learnt friction as it was.
    step(&mut dwell, 0.0, 0.0);
    step(&mut dwell, 0.0, 0.0);
    assert_eq!(step(&mut dwell, -1e-3, 0.0).terms.integral, -learnt);
}

#[test]
fn the_in_position_band_integrates_only_the_error_beyond_it() {
    let pid = PidConfig::new(2000.0, 2.0e5, 20.0);
    let config =
        DwellConfig { in_position_band: 1e-5, ..DwellConfig::new(pid, 1e-6, f64::INFINITY) };
    let mut dwell = DwellReversedPid::new(config, Period::new(H).unwrap()).unwrap();
    step(&mut dwell, 0.0, 5e-6);
    assert_eq!(dwell.integral(), 0.0);
    step(&mut dwell, 0.0, 3e-5);
    approx::assert_relative_eq!(dwell.integral(), 2.0e5 * 2e-5 * H, max_relative = 1e-12); // rounding
}

#[test]
fn the_first_move_starts_from_the_initial_friction() {
    let pid = PidConfig::new(2000.0, 2.0e5, 20.0);
    let config = DwellConfig { initial_friction: 0.5, ..DwellConfig::new(pid, 1e-6, 0.02) };
    let mut dwell = DwellReversedPid::new(config, Period::new(H).unwrap()).unwrap();
    assert_eq!(step(&mut dwell, -1e-3, 0.0).terms.integral, -0.5);
    dwell.reset();
    assert_eq!(dwell.learnt(), 0.5);
    assert_eq!(step(&mut dwell, 1e-3, 0.0).terms.integral, 0.5);
}

#[test]
fn bad_configuration_names_the_parameter() {
    let pid = PidConfig::new(2000.0, 2.0e5, 20.0);
    let h = Period::new(H).unwrap();
    let base = DwellConfig::new(pid, 1e-6, 0.02);
    let cases = [
        (DwellConfig { standstill_band: -1.0, ..base }, "standstill_band", ErrorKind::Negative),
        (
            DwellConfig { bleed_time_constant: 0.0, ..base },
            "bleed_time_constant",
            ErrorKind::NotPositive,
        ),
        (
            DwellConfig { bleed_time_constant: f64::NAN, ..base },
            "bleed_time_constant",
            ErrorKind::NotFinite,
        ),
        (
            DwellConfig { in_position_band: -1e-6, ..base },
            "in_position_band",
            ErrorKind::NotPositive,
        ),
        (
            DwellConfig { initial_friction: f64::NAN, ..base },
            "initial_friction",
            ErrorKind::NotFinite,
        ),
        (DwellConfig { pid: PidConfig::new(-1.0, 0.0, 0.0), ..base }, "kp", ErrorKind::Negative),
    ];
    for (config, parameter, kind) in cases {
        let error = DwellReversedPid::new(config, h).unwrap_err();
        assert_eq!((error.parameter, error.kind), (parameter, kind), "{config:?}");
    }
}

#[test]
fn a_non_finite_sample_is_ignored_and_limits_hold() {
    let pid = PidConfig {
        output_limits: Limits::symmetric(2.0).unwrap(),
        ..PidConfig::new(2000.0, 2.0e5, 20.0)
    };
    let h = Period::new(H).unwrap();
    let mut dwell: AnyLaw<f64> =
        DwellReversedPid::new(DwellConfig::new(pid, 1e-6, 0.02), h).unwrap().into();
    assert_eq!(dwell.name(), "dwell-reversed-pid");
    let before = dwell.step(&Reference::new(0.0, 1e-3, 0.0), &Measurement::new(-1e-5, 0.0));
    for bad in [f64::NAN, f64::INFINITY] {
        let out = dwell.step(&Reference::new(bad, 1e-3, 0.0), &Measurement::new(0.0, 0.0));
        assert_eq!(out, before);
    }
    // Extreme finite inputs: a limited, finite command, no NaN anywhere.
    for (position, velocity) in [(1e300, 1e300), (-f64::MAX, 0.0), (f64::MAX, -f64::MAX)] {
        let out =
            dwell.step(&Reference::new(position, velocity, 0.0), &Measurement::new(-position, 0.0));
        assert!(out.command.is_finite() && out.command.abs() <= 2.0, "{out:?}");
        assert!(!out.terms.integral.is_nan(), "{out:?}");
    }
}

#[test]
fn runs_in_f32() {
    let pid = PidConfig::new(2000.0f32, 2.0e5, 20.0);
    let h = Period::new(1e-3f32).unwrap();
    let mut dwell = DwellReversedPid::new(DwellConfig::new(pid, 1e-6, 0.02), h).unwrap();
    let out = dwell.step(&Reference::new(0.0, 1e-3, 0.0), &Measurement::new(-1e-5, 0.0));
    assert!(out.command > 0.0 && out.command.is_finite());
    dwell.step(&Reference::setpoint(0.0), &Measurement::new(0.0, 0.0));
    assert!(dwell.integral() < out.terms.integral);
}

#[test]
fn what_a_dwell_integrates_beyond_the_band_is_a_load_kept_through_the_moves() {
    let pid = PidConfig::new(2000.0, 2.0e5, 20.0);
    let config = DwellConfig { in_position_band: 1e-5, ..DwellConfig::new(pid, 1e-6, 0.02) };
    let mut dwell = DwellReversedPid::new(config, Period::new(H).unwrap()).unwrap();
    // A standing load pushes the axis 30 um off: the integral takes it as load.
    for _ in 0..10 {
        step(&mut dwell, 0.0, 3e-5);
    }
    let load = dwell.integral();
    approx::assert_relative_eq!(load, 10.0 * 2.0e5 * 2e-5 * H, max_relative = 1e-12); // rounding
    // A move forwards learns friction on top of it; the stop bleeds only the friction.
    step(&mut dwell, 1e-3, 1e-5);
    let friction = dwell.integral() - load;
    assert!(friction > 0.0);
    step(&mut dwell, 0.0, 0.0);
    approx::assert_relative_eq!(
        dwell.integral(),
        load + friction * (-H / 0.02).exp(),
        max_relative = 1e-12
    ); // rounding
    approx::assert_relative_eq!(dwell.learnt(), friction, max_relative = 1e-12); // rounding
    // The move backwards reverses the friction, not the load.
    let out = step(&mut dwell, -1e-3, 0.0);
    approx::assert_relative_eq!(out.terms.integral, load - friction, max_relative = 1e-12); // rounding
}
