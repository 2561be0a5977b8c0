//! The hand-written floor of `benches/circle.rs` simulates the same physics as the scenario:
//! its radial errors under the PID are the scenario's, so that the bench's ratio compares like
//! with like.

#[path = "../benches/common/circle_baseline.rs"]
mod circle_baseline;

use stiction::{CircleScenario, Method};

/// The bench's 2 s run and the paper's 3 s one (with the warm-up revolution).
#[test]
fn the_baseline_has_the_scenarios_radial_errors_under_the_pid() {
    let bench = CircleScenario { warmup_revolutions: 0.0, ..CircleScenario::paper() };
    for scenario in [bench, CircleScenario::paper()] {
        let baseline = circle_baseline::radial_pid(&scenario);
        let run = scenario.run(Method::Pid).unwrap().radial;
        // The baseline performs the scenario's floating-point operations in the same order, and
        // Rust neither reassociates nor contracts them (no FMA without asking), so the two
        // agree to the last bit (they do, in the dev and the release profile). The tolerance,
        // 1e-12 relative (about 4500 ulp), only lets either loop regroup a sum some day
        // without failing here; a difference of physics fails it by far (11 sub-steps in
        // the baseline instead of 10 move the maximum by 1.7 %).
        approx::assert_relative_eq!(baseline.max, run.max, max_relative = 1e-12);
        approx::assert_relative_eq!(baseline.rms, run.rms, max_relative = 1e-12);
        assert!(run.max > 1e-6, "a meaningful error: {run:?}");
    }
}
