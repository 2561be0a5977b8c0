//! A mass with the Stribeck map of exponent 2, under a held force, advanced by hand: the physics
//! the hand-written loops (`circle_baseline.rs`, `axis_baseline.rs`) share, operation for
//! operation the plants crate's (`integrate::exact` and the map's own shortcuts).

use stiction::plants::{ActuatorConfig, StribeckConfig};

/// The mass's position (m) and velocity (m/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// m.
    pub position: f64,
    /// m/s.
    pub velocity: f64,
}

/// The constants of the mass and its map, and the sub-step.
pub struct StribeckMass {
    /// `1 / m`, 1/kg.
    inverse_mass: f64,
    /// The sub-step, s.
    substep: f64,
    /// The sub-steps per period.
    substeps: u32,
    coulomb: f64,
    /// The static level `F_s` (N), the breakaway force.
    stiction: f64,
    stribeck_velocity: f64,
    /// `1 / v_s`, for the variant that multiplies by it (not the same numbers).
    inverse_stribeck_velocity: f64,
    viscous: f64,
    /// The decay beyond which the Stribeck level rounds to `F_c`, and a speed beyond which the
    /// decay is past it (the map's own shortcuts).
    saturation: f64,
    saturation_speed: f64,
}

impl StribeckMass {
    /// The mass of `actuator` (no damping) with the map `map` (exponent 2).
    pub fn of(map: &StribeckConfig<f64>, actuator: &ActuatorConfig<f64>) -> Self {
        assert_eq!(map.exponent, 2.0, "the baseline squares the speed ratio");
        assert_eq!(actuator.damping, 0.0, "the baseline has no damping");
        // As the map computes them (`Stribeck::saturation` and `saturation_speed`).
        let saturation = if map.stiction == map.coulomb {
            f64::NEG_INFINITY
        } else {
            (map.stiction - map.coulomb).ln() - map.coulomb.ln() - f64::EPSILON.ln() + 4.0
        };
        let speed = map.stribeck_velocity * saturation.max(0.0).sqrt() * 1.001;
        let r = (speed / map.stribeck_velocity).abs();
        let saturation_speed = if r * r > saturation { speed } else { f64::INFINITY };
        Self {
            inverse_mass: actuator.mass.recip(),
            substep: actuator.substep(),
            substeps: actuator.substeps,
            coulomb: map.coulomb,
            stiction: map.stiction,
            stribeck_velocity: map.stribeck_velocity,
            inverse_stribeck_velocity: 1.0 / map.stribeck_velocity,
            viscous: map.viscous,
            saturation,
            saturation_speed,
        }
    }

    /// The map's force at `velocity` under `applied` (N); with `RECIPROCAL` the speed ratio is
    /// `v * (1 / v_s)` instead of `v / v_s` (not the same numbers).
    #[inline(always)]
    fn friction<const RECIPROCAL: bool>(&self, velocity: f64, applied: f64) -> f64 {
        if velocity == 0.0 {
            return applied.clamp(-self.stiction, self.stiction);
        }
        let level = if velocity.abs() > self.saturation_speed {
            self.coulomb
        } else {
            let r = if RECIPROCAL {
                (velocity * self.inverse_stribeck_velocity).abs()
            } else {
                (velocity / self.stribeck_velocity).abs()
            };
            let p = r * r;
            if p > self.saturation {
                self.coulomb
            } else {
                self.coulomb + (self.stiction - self.coulomb) * (-p).exp()
            }
        };
        level * sign(velocity) + self.viscous * velocity
    }

    #[inline(always)]
    fn acceleration<const RECIPROCAL: bool>(&self, velocity: f64, applied: f64) -> f64 {
        (applied - self.friction::<RECIPROCAL>(velocity, applied)) * self.inverse_mass
    }

    /// One period under `applied` (N): skipped when the contact holds throughout, else the
    /// sub-steps.
    #[inline(always)]
    pub fn period<const RECIPROCAL: bool>(&self, state: &mut State, applied: f64) {
        if state.velocity == 0.0 && applied.abs() <= self.stiction {
            return; // held over the whole period
        }
        for _ in 0..self.substeps {
            self.substep::<RECIPROCAL>(state, applied);
        }
    }

    /// One sub-step: Heun's method with exact stopping at zero velocity (the plants crate's
    /// scheme, at most three phases).
    #[inline(always)]
    fn substep<const RECIPROCAL: bool>(&self, state: &mut State, applied: f64) {
        let mut left = self.substep;
        for _ in 0..3 {
            let v0 = state.velocity;
            let direction = if v0 == 0.0 {
                if applied.abs() <= self.stiction {
                    return;
                }
                sign(applied)
            } else {
                sign(v0)
            };
            let k1 = self.acceleration::<RECIPROCAL>(v0, applied);
            let predicted = v0 + left * k1;
            let k2 = self.acceleration::<RECIPROCAL>(predicted, applied);
            let v1 = v0 + left * (k1 + k2) * 0.5;
            if v0 == 0.0 && direction * k1 <= 0.0 {
                return;
            }
            let to_rest = if direction * predicted <= 0.0 {
                -v0 / k1
            } else if direction * v1 <= 0.0 {
                left * v0 / (v0 - v1)
            } else {
                state.position += left * (v0 + predicted) * 0.5;
                state.velocity = v1;
                return;
            };
            state.position += to_rest * v0 * 0.5;
            state.velocity = 0.0;
            left -= to_rest;
            if left <= 0.0 {
                return;
            }
        }
    }
}

/// `+1`, `-1`, or `0` at zero.
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}
