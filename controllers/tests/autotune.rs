//! The relay autotuner on a mass with Coulomb friction simulated here: its phases in order, each
//! failure, its configuration errors, the skipped sample, and the friction and ultimate point it
//! identifies (in `f32` and `f64`). The accuracy on the crates' own simulated coil is the facade's
//! `tests/autotune.rs`.

use approx::relative_eq;
use proptest::prelude::*;
use stiction_controllers::autotune::{AutotuneConfig, Autotuner, Failure, Phase, Tuning, Ultimate};
use stiction_controllers::{
    ConfigError, Controller, ErrorKind, Measurement, Period, Real, Reference,
};

/// A mass of gain `G = K_t / m` (m/(U s²)) pushed by the command minus a constant load and
/// Coulomb friction (both in command units), integrated exactly for a command held over the
/// period: constant acceleration up to each reversal, where the friction changes sign; it sticks
/// while the force cannot break the friction (the sub-steps only bound how late it starts
/// again).
#[derive(Debug, Clone, Copy)]
struct Mass {
    gain: f64,
    friction: f64,
    load: f64,
    x: f64,
    v: f64,
}

impl Mass {
    fn new(gain: f64, friction: f64) -> Self {
        Self { gain, friction, load: 0.0, x: 0.0, v: 0.0 }
    }

    fn step(&mut self, u: f64, h: f64) {
        const SUBSTEPS: usize = 50;
        for _ in 0..SUBSTEPS {
            let mut left = h / SUBSTEPS as f64;
            // At most two pieces: up to a reversal within the sub-step, then on from rest.
            for _ in 0..2 {
                let push = u - self.load;
                let friction = if self.v != 0.0 {
                    self.friction * self.v.signum()
                } else if push.abs() > self.friction {
                    self.friction * push.signum()
                } else {
                    return; // stuck for this sub-step and the period's others alike
                };
                let a = self.gain * (push - friction);
                let reversal = -self.v / a;
                if reversal > 0.0 && reversal < left {
                    // Friction changes sign where the velocity reaches zero.
                    self.x += self.v * reversal / 2.0;
                    self.v = 0.0;
                    left -= reversal;
                } else {
                    self.x += self.v * left + a * left * left / 2.0;
                    self.v += a * left;
                    break;
                }
            }
        }
    }
}

const H: f64 = 1e-3;

/// The tuner of the paper's coil: 1.5 A of relay for a 20 Hz crossover (at 1 kHz, [`period`]).
fn config<T: stiction_controllers::Real>() -> AutotuneConfig<T> {
    let c = |x: f64| nalgebra::convert::<f64, T>(x);
    AutotuneConfig::new(c(1.5), c(2.0 * core::f64::consts::PI * 20.0))
}

/// The period every tuner here runs at, 1 ms.
fn period<T: stiction_controllers::Real>() -> Period<T> {
    Period::new(nalgebra::convert::<f64, T>(H)).unwrap()
}

/// Runs `tuner` on `mass` until it ends (at most `limit` periods): the phases in the order
/// they came and the periods it took.
fn run<T: stiction_controllers::Real>(
    tuner: &mut Autotuner<T>,
    mass: &mut Mass,
    limit: usize,
) -> (Vec<Phase<T>>, usize) {
    let c = |x: f64| nalgebra::convert::<f64, T>(x);
    let mut phases = vec![*tuner.phase()];
    let reference = Reference::setpoint(T::zero());
    let mut ticks = 0;
    while tuner.running() && ticks < limit {
        let measured = Measurement::new(c(mass.x), c(mass.v));
        let u = tuner.step(&reference, &measured).command;
        mass.step(u.to_f64(), H);
        ticks += 1;
        if core::mem::discriminant(tuner.phase())
            != core::mem::discriminant(&phases[phases.len() - 1])
        {
            phases.push(*tuner.phase());
        }
    }
    (phases, ticks)
}

/// The true ultimate point of the tuner's loop on a frictionless mass of gain `gain`: where
/// the probe times the exact zero-order-hold mass, `G h² (z + 1) / (2 (z - 1)²)`, crosses -180
/// degrees above the probe's centre, by bisection (written out here, apart from the tuner's
/// own model of the hold).
fn truth(tuner: &Autotuner<f64>, gain: f64) -> Ultimate<f64> {
    let open = |w: f64| {
        let (re, im) = tuner.probe_response(w);
        let z = nalgebra::Complex::from_polar(1.0, w * H);
        let one = nalgebra::Complex::new(1.0, 0.0);
        nalgebra::Complex::new(re, im) * (z + one) / ((z - one) * (z - one)) * (gain * H * H / 2.0)
    };
    let (mut low, mut high) = (tuner.config().crossover, 0.999 * core::f64::consts::PI / H);
    for _ in 0..100 {
        let middle = 0.5 * (low + high);
        if (-open(middle)).arg() > 0.0 { low = middle } else { high = middle }
    }
    Ultimate { gain: 1.0 / open(low).norm(), period: core::f64::consts::TAU / low }
}

fn done<T: Copy + core::fmt::Debug>(phase: &Phase<T>) -> Tuning<T> {
    match phase {
        Phase::Done(tuning) => *tuning,
        other => panic!("not done: {other:?}"),
    }
}

fn relative(estimate: f64, truth: f64) -> f64 {
    (estimate / truth - 1.0).abs()
}

macro_rules! scalar_suite {
    ($name:ident, $t:ty, $tolerance:expr) => {
        mod $name {
            use super::*;

            #[test]
            fn the_phases_come_in_order_and_end_done() {
                let mut tuner = Autotuner::<$t>::new(config(), period()).unwrap();
                let (phases, ticks) = run(&mut tuner, &mut Mass::new(18.18, 0.0), 100_000);
                let names: Vec<_> = phases.iter().map(|p| core::mem::discriminant(p)).collect();
                let expected = [
                    Phase::Settling,
                    Phase::Measuring,
                    Phase::Correlating,
                    Phase::Done(tuner.tuning().copied().unwrap()),
                ];
                assert_eq!(names, expected.iter().map(core::mem::discriminant).collect::<Vec<_>>());
                // 4 settling and twice 6 measured cycles of about 20 ms.
                assert!((250..400).contains(&ticks), "{ticks}");
                assert!(!tuner.running());
            }

            #[test]
            fn a_frictionless_mass_gives_its_gain_and_ultimate_point() {
                let mut tuner = Autotuner::<$t>::new(config(), period()).unwrap();
                run(&mut tuner, &mut Mass::new(18.18, 0.0), 100_000);
                let tuning = done(tuner.phase());
                let exact = truth(&Autotuner::new(config(), period()).unwrap(), 18.18);
                // The model of the hold is exact to (ωh)^4 / 12 (1e-4 at 50 Hz); the rest is
                // the scalar's rounding through some hundred sums (1e-5 relative for f32).
                let tolerance: f64 = $tolerance;
                assert!(
                    relative_eq!(tuning.plant_gain.to_f64(), 18.18, max_relative = tolerance),
                    "{tuning:?}"
                );
                assert!(relative_eq!(
                    tuning.ultimate.gain.to_f64(),
                    exact.gain,
                    max_relative = tolerance
                ));
                assert!(relative_eq!(
                    tuning.ultimate.period.to_f64(),
                    exact.period,
                    max_relative = tolerance
                ));
                assert!(tuning.friction.to_f64().abs() < 1e-4, "{tuning:?}");
                // The plain describing function ignores the relay's harmonics: 5 % low here.
                let df = relative(tuning.describing_function.gain.to_f64(), exact.gain);
                assert!(df > 0.03 && df < 0.08, "{df}");
            }

            #[test]
            fn a_skipped_sample_leaves_the_tuner_as_it_was() {
                let mut tuner = Autotuner::<$t>::new(config(), period()).unwrap();
                let mut mass = Mass::new(18.18, 0.0);
                run(&mut tuner, &mut mass, 120);
                let before = tuner;
                let reference = Reference::setpoint(0.0);
                for bad in [<$t>::NAN, <$t>::INFINITY, <$t>::NEG_INFINITY] {
                    let out = tuner.step(&reference, &Measurement::new(bad, 0.0));
                    assert_eq!(out, before.step_output());
                    assert_eq!(tuner, before);
                }
            }

            #[test]
            fn reset_restarts_the_experiment() {
                let fresh = Autotuner::<$t>::new(config(), period()).unwrap();
                let mut tuner = fresh;
                run(&mut tuner, &mut Mass::new(18.18, 0.0), 100_000);
                tuner.reset();
                assert_eq!(tuner, fresh);
            }
        }
    };
}

/// The last output of a tuner, as a skipped sample returns it.
trait LastOutput<T> {
    fn step_output(&self) -> stiction_controllers::Output<T>;
}

impl<T: stiction_controllers::Real> LastOutput<T> for Autotuner<T> {
    fn step_output(&self) -> stiction_controllers::Output<T> {
        let mut copy = *self;
        let nan = T::zero() / T::zero();
        copy.step(&Reference::setpoint(nan), &Measurement::new(T::zero(), T::zero()))
    }
}

scalar_suite!(f64_suite, f64, 2e-4);
scalar_suite!(f32_suite, f32, 2e-3);

#[test]
fn coulomb_friction_is_identified_and_corrected_for() {
    // Friction at 10, 20 and 30 % of the relay's 1.5 A: the energy balance gives it within 3 %
    // (the sub-steps' sticking rule and the sampled cycles' edges), and the corrected ultimate
    // point is within 2 % where the plain describing function is off by 45 % and more.
    let exact = truth(&Autotuner::new(config(), period()).unwrap(), 18.18);
    for share in [0.1, 0.2, 0.3] {
        let mut tuner = Autotuner::<f64>::new(config(), period()).unwrap();
        run(&mut tuner, &mut Mass::new(18.18, share * 1.5), 100_000);
        let tuning = done(tuner.phase());
        assert!(
            relative_eq!(tuning.friction, share * 1.5, max_relative = 0.03),
            "{share}: {tuning:?}"
        );
        assert!(
            relative_eq!(tuning.ultimate.gain, exact.gain, max_relative = 0.02),
            "{share}: {tuning:?}"
        );
        assert!(
            relative_eq!(tuning.ultimate.period, exact.period, max_relative = 0.02),
            "{share}: {tuning:?}"
        );
        assert!(relative(tuning.describing_function.gain, exact.gain) > 0.45, "{share}");
    }
}

#[test]
fn a_bias_cancels_a_constant_load() {
    // A load of 0.5 A pulling the axis back, and the bias that holds it: the same result as
    // without either (to the rounding of the energy sums).
    let plain = {
        let mut tuner = Autotuner::<f64>::new(config(), period()).unwrap();
        run(&mut tuner, &mut Mass::new(18.18, 0.3), 100_000);
        done(tuner.phase())
    };
    let mut tuner = Autotuner::new(AutotuneConfig { bias: 0.5, ..config() }, period()).unwrap();
    run(&mut tuner, &mut Mass { load: 0.5, ..Mass::new(18.18, 0.3) }, 100_000);
    let biased = done(tuner.phase());
    assert!(
        relative_eq!(biased.ultimate.gain, plain.ultimate.gain, max_relative = 1e-6),
        "{biased:?}"
    );
    assert!(relative_eq!(biased.friction, plain.friction, max_relative = 1e-6), "{biased:?}");
}

#[test]
fn a_stuck_axis_fails_with_no_oscillation() {
    // Friction above the relay's amplitude: the axis never moves, the relay never switches,
    // and after the longest period (200 ms) the tuner says so.
    let mut tuner =
        Autotuner::new(AutotuneConfig { max_period: 0.2, ..config::<f64>() }, period()).unwrap();
    let mut mass = Mass::new(18.18, 2.0);
    mass.x = -1e-4; // an error the relay pushes against
    let (phases, ticks) = run(&mut tuner, &mut mass, 100_000);
    assert_eq!(phases.last(), Some(&Phase::Failed(Failure::NoOscillation)));
    assert_eq!(ticks, 200);
    // Failed: the command is the bias alone from then on.
    let out = tuner.step(&Reference::setpoint(0.0), &Measurement::new(0.0, 0.0));
    assert_eq!(out.command, 0.0);
}

#[test]
fn an_oscillation_beyond_the_limit_fails_as_too_large() {
    // The 1.5 A relay swings the filtered error by about 0.9 mm; 0.2 mm is allowed.
    let limited = AutotuneConfig { max_amplitude: 2e-4, ..config::<f64>() };
    let mut tuner = Autotuner::new(limited, period()).unwrap();
    let (phases, _) = run(&mut tuner, &mut Mass::new(18.18, 0.0), 100_000);
    assert_eq!(phases.last(), Some(&Phase::Failed(Failure::TooLarge)));
    // A reversed actuator (negative gain) runs away: too large as well, not a hang.
    let mut tuner = Autotuner::new(config::<f64>(), period()).unwrap();
    let (phases, ticks) = run(&mut tuner, &mut Mass::new(-18.18, 0.0), 100_000);
    assert_eq!(phases.last(), Some(&Phase::Failed(Failure::TooLarge)), "{ticks}");
}

#[test]
fn an_experiment_longer_than_the_timeout_fails() {
    // 0.2 s is ten of the 20 ms cycles; the experiment needs sixteen.
    let mut tuner =
        Autotuner::new(AutotuneConfig { timeout: 0.2, ..config::<f64>() }, period()).unwrap();
    let (phases, ticks) = run(&mut tuner, &mut Mass::new(18.18, 0.0), 100_000);
    assert_eq!(phases.last(), Some(&Phase::Failed(Failure::Timeout)));
    assert_eq!(ticks, 200);
}

#[test]
fn a_plant_that_is_no_mass_gives_no_design() {
    // A velocity-driven axis (an integrator, -90 degrees) oscillates under the relay too, but
    // its phase is above the mass's -180 degrees: no delay fits it, and the tuner says so
    // rather than designing for a mass it does not have.
    let mut tuner = Autotuner::new(config::<f64>(), period()).unwrap();
    let reference = Reference::setpoint(0.0);
    let mut x = 0.0;
    let mut ticks = 0;
    while tuner.running() && ticks < 100_000 {
        let u = tuner.step(&reference, &Measurement::new(x, 0.0)).command;
        x += 0.05 * u * H;
        ticks += 1;
    }
    assert_eq!(tuner.phase(), &Phase::Failed(Failure::NoDesign));
}

#[test]
fn each_bad_parameter_is_named() {
    use stiction_testkit::{each_field, edges};
    let base = config::<f64>();
    for x in edges![f64; -1.0] {
        let fields = each_field!(base, x =>
            relay_amplitude, hysteresis, bias, crossover, phase_margin, derivative_filter,
            max_amplitude, max_period, timeout);
        for (name, config) in fields {
            if let Err(e) = Autotuner::new(config, period()) {
                assert_eq!(e.parameter, name, "{x}: {e}");
            } else {
                // Accepted: a value the parameter allows (a finite bias, a zero hysteresis).
                assert!(x.is_finite(), "{name} = {x} accepted");
            }
        }
    }
    let bad = |config| Autotuner::<f64>::new(config, period()).unwrap_err();
    let error = |name, kind| ConfigError::new(name, kind);
    // 0.3 / h is the most the probe's corners allow at 1 kHz.
    assert_eq!(
        bad(AutotuneConfig { crossover: 301.0, ..base }),
        error("crossover", ErrorKind::OutOfRange)
    );
    assert!(Autotuner::new(AutotuneConfig { crossover: 299.0, ..base }, period()).is_ok());
    // So low that the probe's lead is 0 / 0 (it was a NaN filter that never switched).
    for tiny in [1e-300, 5e-324] {
        let overflow = error("crossover", ErrorKind::Overflow);
        assert_eq!(bad(AutotuneConfig { crossover: tiny, ..base }), overflow);
    }
    assert_eq!(
        bad(AutotuneConfig { phase_margin: 1.4, ..base }),
        error("phase_margin", ErrorKind::OutOfRange)
    );
    assert_eq!(bad(AutotuneConfig { cycles: 0, ..base }), error("cycles", ErrorKind::NotPositive));
    assert_eq!(
        bad(AutotuneConfig { settle_cycles: 0, ..base }),
        error("settle_cycles", ErrorKind::NotPositive)
    );
    // Shorter than a period, longer than the counters hold.
    assert_eq!(
        bad(AutotuneConfig { timeout: 1e-4, ..base }),
        error("timeout", ErrorKind::OutOfRange)
    );
    assert_eq!(
        bad(AutotuneConfig { max_period: 1e7, ..base }),
        error("max_period", ErrorKind::OutOfRange)
    );
}

#[test]
fn the_designed_pid_is_the_pid_config() {
    let mut tuner = Autotuner::<f64>::new(config(), period()).unwrap();
    run(&mut tuner, &mut Mass::new(18.18, 0.0), 100_000);
    let tuning = done(tuner.phase());
    let pid = tuning.pid_config();
    assert_eq!(pid.gains, tuning.gains);
    assert_eq!(pid.derivative_filter, config::<f64>().derivative_filter);
    // T_i = 4 T_d: K_P^2 = 4 K_I K_D.
    let g = tuning.gains;
    approx::assert_relative_eq!(g.kp * g.kp, 4.0 * g.ki * g.kd, max_relative = 1e-12);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Finite measurements of any size, the edge values among them, in any order: the step
    /// never panics, its command is always the bias or the bias plus or minus the relay, and an
    /// experiment fed nonsense ends (too large, no oscillation, no design) rather than
    /// reporting a NaN.
    #[test]
    fn any_finite_measurements_give_a_finite_relay_command(
        picks in prop::collection::vec((0usize..15, -1.0..1.0f64), 1..3000),
    ) {
        const EDGES: [f64; 15] = stiction_testkit::edges![f64; 1e-3, -1e-3, 2e-4];
        let mut tuner = Autotuner::<f64>::new(config(), period()).unwrap();
        let reference = Reference::setpoint(0.0);
        for (pick, scale) in picks {
            let x = if EDGES[pick].is_finite() { EDGES[pick] * scale } else { scale * 1e-3 };
            let out = tuner.step(&reference, &Measurement::new(x, 0.0));
            prop_assert!([0.0, 1.5, -1.5].contains(&out.command), "{out:?}");
            if let Phase::Done(tuning) = tuner.phase() {
                prop_assert!(tuning.ultimate.gain.is_finite() && tuning.gains.kp.is_finite());
            }
        }
    }

    /// Any mass from a third to three times the coil's and friction up to 30 % of the relay:
    /// the tuner ends done, with the friction within 5 % of the relay's amplitude and the
    /// ultimate point within 5 % of the frictionless loop's (the accuracy the correction
    /// promises).
    #[test]
    fn any_mass_and_friction_level_is_tuned(gain in 6.0..55.0f64, share in 0.0..0.3f64) {
        let mut tuner = Autotuner::<f64>::new(config(), period()).unwrap();
        run(&mut tuner, &mut Mass::new(gain, share * 1.5), 100_000);
        let tuning = done(tuner.phase());
        let exact = truth(&tuner, gain);
        prop_assert!((tuning.friction - share * 1.5).abs() < 0.05 * 1.5, "{tuning:?}");
        prop_assert!(relative_eq!(tuning.ultimate.gain, exact.gain, max_relative = 0.05), "{tuning:?} {exact:?}");
        prop_assert!(relative_eq!(tuning.ultimate.period, exact.period, max_relative = 0.05), "{tuning:?}");
    }
}
