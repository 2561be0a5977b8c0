//! The gain design API: the laws' gains from one axis, and the sampled-loop check against the
//! crates' own closed loop.

use approx::assert_relative_eq;
use nalgebra::Vector5;
use stiction::controllers::ErrorKind;
use stiction::controllers::{Gains, Pid, Reference, SlotineLi};
use stiction::design::{
    DesignWarning, MAX_BANDWIDTH_PER_SAMPLE, MAX_EIGEN_ITERATIONS, PolePlacement,
};
use stiction::paper::tuning::{PAPER_BANDWIDTH, least_damping_ratio, paper_design};
use stiction::plants::{
    Actuator, ActuatorConfig, CoulombConfig, Period, PositionSensorConfig, VelocityEstimatorConfig,
    VelocityFilter,
};
use stiction::simulation::{Drive, SensingConfig};
use stiction_testkit::edges;

fn axis_at(period: f64, hz: f64) -> PolePlacement {
    let period = Period::new(period).unwrap();
    PolePlacement::new(0.044, 0.8, period, 2.0 * core::f64::consts::PI * hz).unwrap()
}

#[test]
fn slotine_li_and_the_reversed_integral_share_the_pid_loop() {
    for hz in [10.0, 20.0, 40.0] {
        let pole = axis_at(1e-3, hz);
        let pid = pole.gains();
        let c = pole.slotine_li();
        // Eq. 10's mapping, and the derivative gain including m̂ Λ; rounding only.
        assert_relative_eq!(c.kd * c.lambda + c.gamma, pid.kp, max_relative = 1e-12);
        assert_relative_eq!(c.gamma * c.lambda, pid.ki, max_relative = 1e-12);
        assert_relative_eq!(c.kd + c.mass * c.lambda, pid.kd, max_relative = 1e-12);
        assert_relative_eq!(c.mass, pole.mass() / pole.force_constant(), max_relative = 1e-15);
        // Eq. 16's gains from those parameters are the PID's (rounding only).
        let reversed = pole.reversed_gains();
        assert_relative_eq!(reversed.kp, pid.kp, max_relative = 1e-12);
        assert_relative_eq!(reversed.ki, pid.ki, max_relative = 1e-12);
        assert_relative_eq!(reversed.kd, pid.kd, max_relative = 1e-12);
        // So the linear closed loop is the PID's critically damped triple pole (the eigen
        // solver splits a triple root by about eps^(1/3): damping within 1e-4 of 1).
        let zeta = least_damping_ratio(pole.mass(), pole.force_constant(), &pid);
        assert_relative_eq!(zeta, 1.0, epsilon = 1e-4);
        assert!(SlotineLi::new(c, Period::new(1e-3).unwrap()).is_ok());
    }
}

#[test]
fn the_pid_derivative_gain_alone_leaves_no_real_solution() {
    // Why K_D is not taken equal to the PID's: K_D Λ² - K_P Λ + K_I = 0 has a negative
    // discriminant for the pole-placement gains (9 - 12 in units of (m ω² / K_t)²).
    let g: Gains<f64> = paper_design().gains();
    assert!(g.kp * g.kp - 4.0 * g.kd * g.ki < 0.0);
}

#[test]
fn a_bad_axis_is_named() {
    let period = Period::new(1e-3).unwrap();
    for (mass, kt, w, parameter) in [
        (0.0, 0.8, 100.0, "mass"),
        (f64::NAN, 0.8, 100.0, "mass"),
        (0.044, -1.0, 100.0, "force_constant"),
        (0.044, 0.8, 0.0, "bandwidth"),
        (0.044, 0.8, f64::INFINITY, "bandwidth"),
    ] {
        let e = PolePlacement::new(mass, kt, period, w).unwrap_err();
        assert_eq!(e.parameter, parameter);
    }
    assert_eq!(paper_design().with_bandwidth(-1.0).unwrap_err().parameter, "bandwidth");
}

/// The sampled model is the crates' loop: a frictionless axis under the PID from an initial
/// offset, with the 1 ms velocity filter, follows `z⁺ = A z` sample for sample.
#[test]
fn the_sampled_model_is_the_simulated_loop() {
    let design = paper_design();
    let actuator = ActuatorConfig { current_limit: f64::INFINITY, ..ActuatorConfig::paper() };
    let frictionless = CoulombConfig::new(0.0).build().unwrap();
    let sensing = SensingConfig {
        position: PositionSensorConfig::ideal(),
        velocity: VelocityEstimatorConfig {
            filter: VelocityFilter::FirstOrder { time_constant: 1e-3 },
        },
    };
    let pid = Pid::new(design.pid_config(f64::INFINITY), actuator.period).unwrap();
    let start = 1e-4;
    let plant = Actuator::new(actuator, frictionless).unwrap();
    let mut drive = Drive::new(pid, plant, &sensing, start).unwrap();
    let model = design.sampled(Some(1e-3));
    // The estimator's first sample has no previous reading: as if the previous one were equal.
    let mut z = Vector5::new(start, 0.0, start, 0.0, 0.0);
    let at_rest = Reference::new(0.0, 0.0, 0.0);
    for k in 0..300 {
        let tick = drive.tick(&at_rest);
        z = model.transition() * z;
        // Heun's method is exact for the constant force of a period, so the two differ by
        // rounding only: 1e-12 of the 0.1 mm offset leaves room for 300 samples of it.
        assert!((tick.state.position - z[0]).abs() < 1e-16 + 1e-12 * start, "sample {k}");
        assert!((tick.state.velocity - z[1]).abs() < 1e-12, "sample {k}");
    }
    assert!(drive.controller().integral().is_finite());
}

#[test]
fn the_paper_design_is_stable_and_within_the_sample_rate() {
    let design = paper_design();
    assert_relative_eq!(design.bandwidth(), PAPER_BANDWIDTH);
    assert!(design.sampled(Some(1e-3)).is_stable());
    assert!(design.warnings(Some(1e-3)).is_empty());
    assert!(design.bandwidth() * 1e-3 < MAX_BANDWIDTH_PER_SAMPLE);
}

#[test]
fn too_much_bandwidth_is_warned_and_instability_found() {
    // 60 Hz on 1 kHz: beyond the 50 Hz the rule allows, still stable.
    let fast = axis_at(1e-3, 60.0);
    assert!(fast.sampled(None).is_stable());
    assert!(matches!(
        fast.warnings(None)[..],
        [DesignWarning::BandwidthBeyondSampleRate { supported, .. }]
            if (supported - 100.0 * core::f64::consts::PI).abs() < 1e-9
    ));
    // 100 Hz: the continuous design is stable, the sampled loop is not.
    let unstable = axis_at(1e-3, 100.0);
    assert!(!unstable.sampled(None).is_stable());
    assert!(matches!(unstable.warnings(None).last(), Some(DesignWarning::Unstable { .. })));
}

#[test]
fn the_sampled_poles_approach_the_design_as_the_period_shrinks() {
    // Without a velocity filter the continuous design is the limit: the sum of the three
    // dominant poles tends to -3ω, with an error of first order in h (the backward difference
    // and the hold each delay by about h/2).
    let error = |h: f64| {
        let design = axis_at(h, 20.0);
        let mut poles = design.sampled(None).continuous_poles();
        poles.sort_by(|a, b| b.re.total_cmp(&a.re));
        let sum: f64 = poles.iter().take(3).map(|p| p.re).sum();
        sum / (-3.0 * design.bandwidth()) - 1.0
    };
    let (coarse, fine) = (error(1e-4), error(5e-5));
    assert!(coarse.abs() < 0.05, "{coarse}");
    // First order: halving h halves the error, to within 10 % (the next order's share at
    // ω h = 0.0126).
    assert_relative_eq!(fine / coarse, 0.5, max_relative = 0.1);
}

/// The inputs whose gains or plant gain `K_t / m` overflow or vanish, each with the parameter
/// the error names: these were accepted, and `warnings` then never returned (the eigenvalue
/// iteration on a transition of infinities looped).
const NOT_COMPUTABLE: [(f64, f64, f64, &str); 10] = [
    (f64::MAX, 0.8, 125.0, "mass"),
    (5e-324, 0.8, 125.0, "mass"),
    (0.044, f64::MAX, 125.0, "force_constant"),
    (0.044, f64::MIN_POSITIVE, 125.0, "force_constant"),
    (0.044, 5e-324, 125.0, "force_constant"),
    (0.044, 0.8, 1e150, "bandwidth"),
    (0.044, 0.8, 1e300, "bandwidth"),
    (0.044, 0.8, f64::MAX, "bandwidth"),
    // The gains vanish: a design of no feedback at all.
    (0.044, 0.8, 5e-324, "bandwidth"),
    (0.044, 0.8, 1e-300, "bandwidth"),
];

/// Runs `f` on a thread and returns its result, failing if it has not finished after 3000
/// polls 10 ms apart (no clock is read: the polls only turn a hang into a failure).
fn finishes<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let worker = std::thread::spawn(f);
    for _ in 0..3000 {
        if worker.is_finished() {
            return worker.join().expect("no panic");
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!("{what} did not return");
}

#[test]
fn a_design_whose_gains_are_not_finite_is_refused_naming_its_cause() {
    let period = Period::new(1e-3).unwrap();
    for (mass, kt, w, parameter) in NOT_COMPUTABLE {
        let case = format!("m {mass:e}, K_t {kt:e}, ω {w:e}");
        let e = PolePlacement::new(mass, kt, period, w).unwrap_err();
        assert_eq!((e.parameter, e.kind), (parameter, ErrorKind::Overflow), "{case}");
        let paper = PolePlacement::new(0.044, 0.8, period, 125.0).unwrap();
        if parameter == "bandwidth" {
            let e = paper.with_bandwidth(w).unwrap_err();
            assert_eq!(e.parameter, "bandwidth", "{case}");
        }
    }
    // The issue's own case: 1e300 rad/s on the paper's axis.
    let e = PolePlacement::new(0.044, 0.8, period, 1e300).unwrap_err();
    assert_eq!(e.parameter, "bandwidth");
}

#[test]
fn every_accepted_design_has_finite_gains_and_its_warnings_return() {
    // Every edge value in each input with the others the paper's: accepted or not, nothing
    // hangs (the eigenvalue iteration is bounded) and an accepted design's gains are finite.
    const EDGES: [f64; 17] = edges![f64; 5e-324, 1e-300, 1e150, 1e300, 125.0];
    for &period in &[1e-3, 5e-324, 1e-300, 1e300] {
        let Ok(period) = Period::new(period) else { continue };
        for (mass, kt, w) in
            EDGES.iter().flat_map(|&x| [(x, 0.8, 125.0), (0.044, x, 125.0), (0.044, 0.8, x)])
        {
            let Ok(design) = PolePlacement::new(mass, kt, period, w) else { continue };
            let case = format!("m {mass:e}, K_t {kt:e}, ω {w:e}, h {:e}", period.seconds());
            let g = design.gains();
            for gain in [g.kp, g.ki, g.kd] {
                assert!(gain.is_finite() && gain > 0.0, "{case}: {g:?}");
            }
            let law = design.slotine_li();
            for p in [law.mass, law.kd, law.lambda, law.gamma] {
                assert!(p.is_finite() && p > 0.0, "{case}: {law:?}");
            }
            for filter in [None, Some(1e-3), Some(-1.0), Some(f64::NAN)] {
                finishes(&case, move || design.warnings(filter));
            }
        }
    }
}

#[test]
fn a_transition_the_iteration_cannot_solve_counts_as_unstable() {
    // A period of 1e300 s squares to infinity in the transition: no poles, an unstable loop.
    let huge = PolePlacement::new(0.044, 0.8, Period::new(1e300).unwrap(), 125.0).unwrap();
    let sampled = huge.sampled(None);
    let poles = finishes("the poles", move || sampled.poles());
    assert!(poles.iter().all(|z| z.re.is_nan()));
    assert!(sampled.spectral_radius().is_nan() && !sampled.is_stable());
    let warning = huge.warnings(None).pop().unwrap();
    assert!(matches!(warning, DesignWarning::Unstable { .. }), "{warning:?}");
    assert!(warning.to_string().contains("not finite"), "{warning}");
    // A velocity filter that is no time constant (a negative one) does the same.
    assert!(!paper_design().sampled(Some(-1e-9)).is_stable());
    // An ordinary design's poles need a dozen sweeps: the bound leaves them as they were (the
    // iteration below it gives the same Schur form, so the same poles bit for bit).
    let paper = paper_design().sampled(Some(1e-3));
    let unbounded = paper.transition().complex_eigenvalues();
    assert_eq!(paper.poles(), unbounded.iter().copied().collect::<Vec<_>>());
    assert!(paper.poles().len() == 5 && MAX_EIGEN_ITERATIONS > 12);
}
