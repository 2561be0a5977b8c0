//! Each friction compensator does on its home ground what its literature claims, on one axis of
//! the paper's voice coil (0.044 kg, 0.8 N/A, 1 kHz) simulated by `stiction-plants`, for f32 and
//! f64:
//!
//! - model-based feed-forward with the exact Coulomb model removes most of the PID's Coulomb
//!   tracking error;
//! - the disturbance observer's estimate follows a constant disturbance as `D (1 - e^{-g t})`
//!   (its bandwidth), and the tracking error it leaves under Coulomb friction shrinks as the
//!   bandwidth grows (the limitation the reference paper's introduction names);
//! - the LuGre observer with the exact LuGre model tracks the plant's friction force and removes
//!   most of the PID's error;
//! - dither makes a force below the breakaway level move a sticking axis, and lowers the PID's
//!   reversal errors under Stribeck friction.
//!
//! The reference is a 1 Hz sine of 1.5 mm (the circle's joint motion); errors are measured over
//! the second and third periods, after the integrators have settled.

use stiction_controllers::*;
use stiction_plants::{
    Actuator, ActuatorConfig, CoulombConfig, FrictionModel, LuGreConfig, StribeckConfig,
};

const MASS: f64 = 0.044; // kg
const FORCE_CONSTANT: f64 = 0.8; // N/A
const H: f64 = 1e-3; // s
const AMPLITUDE: f64 = 1.5e-3; // m
const COULOMB: f64 = 0.4; // N

/// A command that never changes, to drive an axis open loop through `Compensated`.
struct Constant<T>(T);

impl<T: Real> Controller<T> for Constant<T> {
    fn step(&mut self, _: &Reference<T>, _: &Measurement<T>) -> Output<T> {
        Output {
            command: self.0,
            terms: Terms { feedforward: self.0, ..Terms::default() },
            ..Output::default()
        }
    }
    fn reset(&mut self) {}
}

macro_rules! claims {
    ($name:ident, $t:ty) => {
        mod $name {
            use super::*;
            type T = $t;

            fn t(x: f64) -> T {
                x as T
            }

            /// The coil's control period, [`H`], that every law is built for.
            fn h() -> Period<T> {
                Period::new(t(H)).unwrap()
            }

            /// Pole-placement PID gains (all poles at -2π·20 Hz), derivative on the velocities,
            /// the coil's ±3 A.
            fn pid() -> Pid<T> {
                let w = 2.0 * core::f64::consts::PI * 20.0;
                let scale = MASS / FORCE_CONSTANT;
                Pid::new(PidConfig {
                    derivative_source: DerivativeSource::Velocities,
                    output_limits: Limits::symmetric(t(3.0)).unwrap(),
                    ..PidConfig::new(t(3.0 * scale * w * w), t(scale * w * w * w), t(3.0 * scale * w))
                }, h())
                .unwrap()
            }

            fn limits() -> Limits<T> {
                Limits::symmetric(t(3.0)).unwrap()
            }

            fn reference(time: f64) -> Reference<T> {
                let w = 2.0 * core::f64::consts::PI;
                Reference::new(
                    t(AMPLITUDE * (w * time).sin()),
                    t(AMPLITUDE * w * (w * time).cos()),
                    t(-AMPLITUDE * w * w * (w * time).sin()),
                )
            }

            /// Runs `law` on the coil with `friction` for 3 s, measuring the true state, and
            /// returns the largest |error| (m) after the first second. `observe` sees the
            /// controller and the actuator after each period.
            fn track<C: Controller<T>, F: FrictionModel<T>>(
                law: &mut C,
                friction: F,
                mut observe: impl FnMut(&C, &Actuator<T, F>),
            ) -> f64 {
                let mut coil = Actuator::new(ActuatorConfig::paper(), friction).unwrap();
                let mut worst = 0.0f64;
                for k in 0..3000 {
                    let time = k as f64 * H;
                    let r = reference(time);
                    let state = coil.state();
                    if time >= 1.0 {
                        worst = worst.max(f64::from(r.position - state.position).abs());
                    }
                    let out = law.step(&r, &Measurement::new(state.position, state.velocity));
                    coil.step(out.command);
                    observe(law, &coil);
                }
                worst
            }

            #[test]
            fn feedforward_with_the_exact_coulomb_model_removes_most_of_the_error() {
                let friction = || CoulombConfig::paper(t(COULOMB)).build().unwrap();
                let pid_error = track(&mut pid(), friction(), |_, _| {});
                let map = FrictionMap::coulomb(t(COULOMB), t(0.4 * COULOMB));
                let config = FeedforwardConfig {
                    mass: t(MASS),
                    ..FeedforwardConfig::new(map, t(FORCE_CONSTANT))
                };
                let mut law =
                    Compensated::new(pid(), FrictionFeedforward::new(config).unwrap(), limits());
                let compensated = track(&mut law, friction(), |_, _| {});
                println!("PID {:.2} um, PID + feed-forward {:.3} um", pid_error * 1e6, compensated * 1e6);
                // "Most": at least 90 % of the PID's error is gone. (With the true velocity the
                // model is exact except at the sampled reversal instant, and the remainder is
                // below a micrometre.)
                assert!(compensated < 0.1 * pid_error);
            }

            #[test]
            fn observer_estimate_follows_a_constant_disturbance_at_its_bandwidth() {
                // A frictionless mass pushed by a constant 0.3 N against positive motion,
                // integrated exactly for the command held over each period; the observer alone
                // closes the loop (its compensation is the command).
                let (disturbance, g) = (0.3, 2.0 * core::f64::consts::PI * 50.0);
                let config = DisturbanceObserverConfig::new(t(MASS), t(FORCE_CONSTANT), t(g));
                let mut dob = Compensated::alone(DisturbanceObserver::new(config, h()).unwrap());
                let (mut velocity, mut command) = (0.0f64, 0.0f64);
                for k in 0..200 {
                    let out = dob.step(&Reference::setpoint(t(0.0)), &Measurement::new(t(0.0), t(velocity)));
                    // The first sample only primes the velocity: k periods of data after it.
                    let expected = disturbance * (1.0 - (-g * k as f64 * H).exp());
                    // f64: rounding of the recursion, far below 1e-12 N. f32: each sample rounds
                    // the estimate and the velocity difference (relative 6e-8, amplified by the
                    // M/h = 44 N·s/m velocity-to-force factor on velocities of up to 1e-2 m/s):
                    // a few 1e-6 N.
                    let tolerance = if core::mem::size_of::<T>() == 8 { 1e-12 } else { 2e-5 };
                    let estimate = f64::from(dob.compensator().estimate());
                    assert!((estimate - expected).abs() <= tolerance, "k = {k}: {estimate} vs {expected}");
                    command = f64::from(out.command);
                    velocity += H * (FORCE_CONSTANT * command - disturbance) / MASS;
                }
                // After 200 ms (63 time constants) the observer's command cancels the disturbance:
                // the mass no longer accelerates.
                assert!((FORCE_CONSTANT * command - disturbance).abs() < 1e-4 * disturbance);
            }

            #[test]
            fn observer_error_under_coulomb_friction_shrinks_with_its_bandwidth() {
                let friction = || CoulombConfig::paper(t(COULOMB)).build().unwrap();
                let pid_error = track(&mut pid(), friction(), |_, _| {});
                let errors: Vec<f64> = [20.0, 80.0, 160.0]
                    .iter()
                    .map(|hz| {
                        let g = 2.0 * core::f64::consts::PI * hz;
                        let config = DisturbanceObserverConfig::new(t(MASS), t(FORCE_CONSTANT), t(g));
                        let mut law = Compensated::new(pid(), DisturbanceObserver::new(config, h()).unwrap(), limits());
                        track(&mut law, friction(), |_, _| {})
                    })
                    .collect();
                let um: Vec<f64> = errors.iter().map(|e| e * 1e6).collect();
                println!("PID {:.2} um, with observer at 20/80/160 Hz: {um:.2?} um", pid_error * 1e6);
                assert!(errors[0] < pid_error && errors[1] < errors[0] && errors[2] < errors[1]);
                // At four times the loop's bandwidth most of the friction error is gone.
                assert!(errors[1] < 0.5 * pid_error);
            }

            #[test]
            fn lugre_observer_with_the_exact_model_tracks_friction_and_removes_the_error() {
                let plant = LuGreConfig::paper(t(COULOMB));
                let friction = || plant.build().unwrap();
                let pid_error = track(&mut pid(), friction(), |_, _| {});
                let map = FrictionMap::stribeck(plant.coulomb, plant.stiction, plant.stribeck_velocity, plant.viscous);
                let config = LuGreObserverConfig::new(map, plant.stiffness, plant.damping, t(100.0), t(FORCE_CONSTANT));
                let mut law = Compensated::new(pid(), LuGreObserver::new(config, h()).unwrap(), limits());
                let (mut mismatch, mut squares, mut count) = (0.0f64, 0.0f64, 0.0f64);
                let compensated = track(&mut law, friction(), |law, coil| {
                    let estimated = f64::from(law.compensator().force());
                    let e = estimated - f64::from(coil.friction_force());
                    mismatch = mismatch.max(e.abs());
                    squares += e * e;
                    count += 1.0;
                });
                println!(
                    "PID {:.2} um, PID + LuGre observer {:.3} um, friction mismatch worst {:.4} N rms {:.4} N",
                    pid_error * 1e6, compensated * 1e6, mismatch, (squares / count).sqrt()
                );
                assert!(compensated < 0.1 * pid_error);
                // The estimate follows the plant's friction to within 2 % of F_c in rms (measured:
                // 0.7 %); the worst sample, at the instant a reversal starts, is a lag of one
                // period of the fast bristle transient (measured: 17 % of F_c).
                assert!((squares / count).sqrt() < 0.02 * COULOMB);
                assert!(mismatch < 0.25 * COULOMB);
            }

            #[test]
            fn dither_moves_an_axis_a_sub_breakaway_force_cannot() {
                // 0.5 N lies between the Coulomb level (0.4 N) and the breakaway force (0.6 N):
                // alone it leaves the axis stuck at rest.
                let push = t(0.5 / FORCE_CONSTANT);
                let friction = || StribeckConfig::paper(t(COULOMB)).build().unwrap();
                let travel = |law: &mut dyn Controller<T>| {
                    let mut coil = Actuator::new(ActuatorConfig::paper(), friction()).unwrap();
                    for _ in 0..500 {
                        let state = coil.state();
                        let out = law.step(&Reference::setpoint(t(0.0)), &Measurement::new(state.position, state.velocity));
                        coil.step(out.command);
                    }
                    f64::from(coil.state().position)
                };
                assert_eq!(travel(&mut Constant(push)), 0.0);
                let dither = Dither::new(DitherConfig::new(t(0.5), t(100.0)), h()).unwrap();
                let moved = travel(&mut Compensated::new(Constant(push), dither, limits()));
                println!("travel in 0.5 s with dither: {:.3} mm", moved * 1e3);
                // Sliding at the mean force surplus over F_c (0.1 N) for 0.5 s would cover
                // 0.1 / 0.044 * 0.5² / 2 = 0.28 m without viscous friction; with it (0.16 N s/m)
                // the axis soon cruises at 0.1 / 0.16 = 0.6 m/s. At least a millimetre shows it
                // broke free and kept sliding.
                assert!(moved > 1e-3);
            }

            #[test]
            fn dither_lowers_the_pid_reversal_error_under_stribeck_friction() {
                let friction = || StribeckConfig::paper(t(COULOMB)).build().unwrap();
                let pid_error = track(&mut pid(), friction(), |_, _| {});
                let dither = Dither::new(DitherConfig::new(t(0.5), t(100.0)), h()).unwrap();
                let mut law = Compensated::new(pid(), dither, limits());
                let dithered = track(&mut law, friction(), |_, _| {});
                println!("PID {:.2} um, PID + dither {:.2} um", pid_error * 1e6, dithered * 1e6);
                assert!(dithered < 0.8 * pid_error);
            }
        }
    };
}

claims!(f64_claims, f64);
claims!(f32_claims, f32);
