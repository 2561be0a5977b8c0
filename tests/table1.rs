//! The paper's Table 1 (Eqs. 17-19): a PID position loop on the paper's coil under a constant
//! disturbance force `T` ends with zero error, and its integrator settles at `T / K_t`.
//!
//! The disturbance enters Eq. (17) as a load opposing the drive, `m x'' = K_t u - T`, so the
//! plant's `load` is `-T`. Gains by pole placement of Eq. (17)'s denominator at a triple pole
//! `-p`: `m s^3 + K_t K_D s^2 + K_t K_P s + K_t K_I = m (s + p)^3`.

macro_rules! table1_tests {
    ($t:ident, $error_tol:expr, $current_tol:expr) => {
        mod $t {
            use proptest::prelude::*;
            use stiction_controllers::{
                Controller, DerivativeSource, Measurement, Period, Pid, PidConfig, Reference,
            };
            use stiction_plants::*;

            const M: $t = 0.044;
            const KT: $t = 0.8;

            /// Runs the loop for 3 s under `disturbance` (N) and reference `reference(t)`;
            /// returns the final error (m) and integrator (A) and the error history.
            fn run(
                pole: $t,
                disturbance: $t,
                reference: impl Fn($t) -> Reference<$t>,
            ) -> ($t, $t, Vec<$t>) {
                let (kd, kp, ki) =
                    (3.0 * pole * M / KT, 3.0 * pole * pole * M / KT, pole.powi(3) * M / KT);
                let config = PidConfig {
                    derivative_source: DerivativeSource::Velocities,
                    ..PidConfig::new(kp, ki, kd)
                };
                let period = Period::new(1e-3).unwrap();
                let mut pid = Pid::new(config, period).unwrap();
                let plant = ActuatorConfig {
                    current_limit: <$t>::INFINITY,
                    load: -disturbance,
                    ..ActuatorConfig::paper()
                };
                let mut coil = Actuator::new(plant, CoulombConfig::new(0.0).build().unwrap()).unwrap();
                let mut errors = Vec::with_capacity(3000);
                let mut state = coil.state();
                for k in 0..3000 {
                    let r = reference(k as $t * 1e-3);
                    errors.push(r.position - state.position);
                    let out = pid.step(&r, &Measurement::new(state.position, state.velocity));
                    state = coil.step(out.command);
                }
                (*errors.last().unwrap(), pid.integral(), errors)
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(32))]

                /// Step command: zero steady-state error and integrator `T / K_t`.
                #[test]
                fn step_command(pole in 30.0..100.0 as $t, disturbance in -1.0..1.0 as $t) {
                    let (error, integral, _) = run(pole, disturbance, |_| Reference::setpoint(1e-3));
                    // The slowest mode decays as t^2 exp(-p t): below 1e-30 after 3 s; what is
                    // left is rounding of the 1 mm position.
                    prop_assert!(error.abs() < $error_tol, "error {error}");
                    prop_assert!((integral - disturbance / KT).abs() < $current_tol, "{integral}");
                }

                /// Sinusoidal command (1.5 mm at 1 Hz): the tracking error itself is not zero, but
                /// the disturbance adds nothing to it in steady state and adds exactly `T / K_t`
                /// to the integrator, which is what Table 1 states.
                #[test]
                fn sinusoidal_command(pole in 30.0..100.0 as $t, disturbance in -1.0..1.0 as $t) {
                    let w = 2.0 * core::f64::consts::PI as $t;
                    let circle = |t: $t| {
                        Reference::new(1.5e-3 * (w * t).sin(), 1.5e-3 * w * (w * t).cos(),
                            -1.5e-3 * w * w * (w * t).sin())
                    };
                    let (_, with, errors_with) = run(pole, disturbance, circle);
                    let (_, without, errors_without) = run(pole, 0.0, circle);
                    let last = errors_with.len() - 1;
                    prop_assert!((errors_with[last] - errors_without[last]).abs() < $error_tol);
                    prop_assert!(((with - without) - disturbance / KT).abs() < $current_tol);
                }
            }
        }
    };
}

// f64: error to 1e-12 m of a 1 mm move, current to 1e-9 A.
table1_tests!(f64, 1e-12, 1e-9);
// f32 holds Table 1 to its precision: the integrator stagnates once an increment K_I e h falls
// below half an ulp of u_I (6e-8 A at 0.6 A), which leaves e near 2e-8 m at p = 30 rad/s
// (K_I = 1485 A/(m s)); hence 1e-7 m and 1e-4 A.
table1_tests!(f32, 1e-7, 1e-4);
