//! Back-calculation anti-windup on the paper's coil (a regression: the explicit tracking update
//! diverged once `K_b h > 2`, the integrator overflowed and the controller froze at -3 A while
//! the axis ran off to -46 m). With the exact tracking update the step settles for every tracking
//! gain.

use stiction::controllers::{AntiWindup, DerivativeSource, Limits, Pid, PidConfig, Reference};
use stiction::paper;
use stiction::plants::{Actuator, PositionSensorConfig, StribeckConfig};
use stiction::plants::{VelocityEstimatorConfig, VelocityFilter};
use stiction::simulation::{Drive, SensingConfig};

/// Runs a 5 mm step for 2 s under a back-calculation PID with `tracking_gain` (1/s) and returns
/// the final position (m), the largest |integral term| seen (A), and the largest
/// |proportional + derivative| (A).
fn step_response(tracking_gain: f64) -> (f64, f64, f64) {
    let config = PidConfig {
        derivative_source: DerivativeSource::Velocities,
        output_limits: Limits::symmetric(3.0).unwrap(),
        anti_windup: AntiWindup::BackCalculation { tracking_gain },
        ..PidConfig::new(2606.0, 1.09e5, 20.7)
    };
    let friction = StribeckConfig::paper(0.4).build().unwrap();
    let actuator = Actuator::new(paper::actuator(), friction).unwrap();
    let sensing = SensingConfig {
        position: PositionSensorConfig::ideal(),
        velocity: VelocityEstimatorConfig {
            filter: VelocityFilter::FirstOrder { time_constant: 1e-3 },
        },
    };
    let mut drive =
        Drive::new(Pid::new(config, paper::actuator().period).unwrap(), actuator, &sensing, 0.0)
            .unwrap();
    let target = Reference::setpoint(5e-3);
    let mut largest_integral: f64 = 0.0;
    let mut largest_feedback: f64 = 0.0;
    let mut position = 0.0;
    for _ in 0..2000 {
        let tick = drive.tick(&target);
        assert!(!tick.output.recovered, "K_b = {tracking_gain}: the integrator had to be reset");
        let terms = tick.output.terms;
        largest_integral = largest_integral.max(terms.integral.abs());
        largest_feedback = largest_feedback.max((terms.proportional + terms.derivative).abs());
        position = tick.state.position;
    }
    (position, largest_integral, largest_feedback)
}

#[test]
fn back_calculation_settles_the_step_for_every_tracking_gain() {
    // 3000 and 5000 /s are the gains that froze the controller (K_b h = 3 and 5 at 1 kHz).
    for tracking_gain in [100.0, 1000.0, 3000.0, 5000.0, 1e6] {
        let (position, largest_integral, largest_feedback) = step_response(tracking_gain);
        // The axis ends at the target within the band where stiction can hold it against the
        // proportional term alone: F_s / (K_t K_P) = 0.6 N / (0.8 N/A * 2606 A/m) = 0.29 mm
        // (stick-slip near the target is the friction's, not the anti-windup's). Before the fix
        // it ran off by metres.
        let band = 0.6 / (0.8 * 2606.0);
        assert!((position - 5e-3).abs() < band, "K_b = {tracking_gain}: ended at {position} m");
        // While saturated the tracking drives the integral towards `u_max - (P + D)`, and it moves
        // by at most `K_I e h` otherwise: it stays within the limit plus the largest P + D plus
        // one sample's integration at the largest error (5 mm). The diverging update exceeded
        // this without bound (to 6e307).
        let bound = 3.0 + largest_feedback + 1.09e5 * 5e-3 * 1e-3;
        assert!(largest_integral <= bound, "K_b = {tracking_gain}: {largest_integral} A");
    }
}
