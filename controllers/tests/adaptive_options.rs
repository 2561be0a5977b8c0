//! The Slotine-Li robustness options do what their names promise: projection bounds the
//! estimates, σ-modification leaks them towards zero, the dead zone stops adaptation on small
//! sliding errors, and the boundary layer replaces the hard sign with a saturated ramp.

use approx::assert_relative_eq;
use nalgebra::{SVector, Vector2};
use proptest::prelude::*;
use stiction_controllers::*;

fn h() -> Period<f64> {
    Period::new(1e-3).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn projection_keeps_the_estimate_within_bounds(
        samples in prop::collection::vec((-1e-2..1e-2f64, -0.1..0.1f64, -0.1..0.1f64), 1..300),
        lo in -1.0..0.0f64, width in 0.0..2.0f64,
    ) {
        let config = SlotineLiConfig {
            projection: Limits::new(lo, lo + width).unwrap(),
            initial_estimate: lo,
            ..SlotineLiConfig::new(0.05, 20.0, 100.0, 1e4)
        };
        let mut law = SlotineLi::new(config, h()).unwrap();
        for &(e, vd, vm) in &samples {
            law.step(&Reference::new(e, vd, 0.0), &Measurement::new(0.0, vm));
            prop_assert!(law.estimate() >= lo && law.estimate() <= lo + width);
        }
    }

    #[test]
    fn multi_axis_projection_keeps_every_estimate_within_bounds(
        samples in prop::collection::vec((-1e-2..1e-2f64, -0.1..0.1f64, -0.1..0.1f64), 1..200),
        bound in 0.0..1.0f64,
    ) {
        let regressor = MassCoulombViscous::new(VelocitySource::Measured, SignShape::Hard).unwrap();
        let config = MultiAxisConfig::<f64, 2, 6> {
            lower: SVector::repeat(-bound),
            upper: SVector::repeat(bound),
            ..MultiAxisConfig::uniform(20.0, 100.0, 1e4)
        };
        let mut law = MultiAxisSlotineLi::new(config, regressor, h()).unwrap();
        for &(e, vd, vm) in &samples {
            let reference = Reference {
                position: Vector2::new(e, -e),
                velocity: Vector2::new(vd, vm),
                acceleration: Vector2::new(1.0, -1.0),
            };
            let measured = Measurement { position: Vector2::zeros(), velocity: Vector2::new(vm, vd) };
            law.step(&reference, &measured);
            prop_assert!(law.estimate().iter().all(|a| a.abs() <= bound));
        }
    }
}

#[test]
fn leakage_decays_the_estimate_at_its_rate() {
    // With φ = 0 (perfect tracking) the estimate obeys δ̂_k = (1 - σ h) δ̂_{k-1}.
    let (sigma, start) = (5.0, 0.8);
    let config = SlotineLiConfig {
        leakage: sigma,
        initial_estimate: start,
        ..SlotineLiConfig::new(0.05, 20.0, 100.0, 1e3)
    };
    let mut law = SlotineLi::new(config, h()).unwrap();
    let still = Reference::new(0.0, 1e-3, 0.0);
    for _ in 0..1000 {
        law.step(&still, &Measurement::new(0.0, 1e-3));
    }
    // 1000 exact-rounding multiplications: relative error a few hundred ulps at most.
    assert_relative_eq!(
        law.estimate(),
        start * (1.0 - sigma * 1e-3f64).powi(1000),
        max_relative = 1e-12
    );
}

#[test]
fn dead_zone_stops_adaptation_on_small_sliding_errors() {
    let config =
        SlotineLiConfig { dead_zone: 1e-3, ..SlotineLiConfig::new(0.05, 20.0, 100.0, 1e3) };
    let mut law = SlotineLi::new(config, h()).unwrap();
    // φ = e' + Λ e = 0 + 100 * 9e-6 = 0.9e-3 m/s, inside the dead zone.
    law.step(&Reference::new(9e-6, 1e-3, 0.0), &Measurement::new(0.0, 1e-3));
    assert_eq!(law.estimate(), 0.0);
    // φ = 1.1e-3 m/s, outside: δ̂ = h Γ φ.
    law.step(&Reference::new(11e-6, 1e-3, 0.0), &Measurement::new(0.0, 1e-3));
    assert_relative_eq!(law.estimate(), 1e-3 * 1e3 * 1.1e-3, max_relative = 1e-12);
}

#[test]
fn boundary_layer_scales_the_friction_term_near_zero_velocity() {
    let config = SlotineLiConfig {
        sign: Some(SignShape::BoundaryLayer { width: 2e-3 }),
        initial_estimate: 0.5,
        ..SlotineLiConfig::new(0.05, 20.0, 100.0, 0.0)
    };
    let mut law = SlotineLi::new(config, h()).unwrap();
    for (command_velocity, expected_sign) in [(1e-3, 0.5), (-1e-3, -0.5), (5e-3, 1.0), (-9.0, -1.0)]
    {
        let out = law.step(
            &Reference::new(0.0, command_velocity, 0.0),
            &Measurement::new(0.0, command_velocity),
        );
        // Γ = 0: the estimate stays 0.5 A and the term is 0.5 * clamp(v / 2 mm/s).
        assert_relative_eq!(out.terms.integral, 0.5 * expected_sign, max_relative = 1e-12);
    }
}

#[test]
fn reset_restores_the_initial_estimate() {
    let config =
        SlotineLiConfig { initial_estimate: 0.3, ..SlotineLiConfig::new(0.05, 20.0, 100.0, 1e4) };
    let mut law = SlotineLi::new(config, h()).unwrap();
    law.step(&Reference::new(1e-3, 1e-2, 0.0), &Measurement::new(0.0, 0.0));
    assert_ne!(law.estimate(), 0.3);
    law.reset();
    assert_eq!(law.estimate(), 0.3);
}
