//! The regions: where an axis hunts over its gains (the pole placement's bandwidth, and a scale
//! of its integral gain) and the ratio `F_s / F_c` of its Stribeck map, with the orbit's size.

use std::fmt::Write;

use rayon::prelude::*;
use stiction_controllers::{Gains, Pid};
use stiction_plants::{Friction, StribeckConfig};

use super::orbit::Outcome;
use super::plant::{HuntingError, StandstillPlant};
use super::{RUN_TICKS, analyse_sampled, default_offsets, verdict};
use crate::design::PolePlacement;
use crate::{Axis, SensingConfig};

/// One point of a [`Grid`].
#[derive(Debug, Clone, PartialEq)]
pub struct GridPoint {
    /// The pole placement's bandwidth, rad/s.
    pub bandwidth: f64,
    /// The factor on the pole placement's `K_I`.
    pub integral_scale: f64,
    /// `F_s / F_c`.
    pub ratio: f64,
    /// The PID's gains there.
    pub gains: Gains<f64>,
    /// The axis there.
    pub axis: Axis,
    /// The offsets from the setpoint (m) the runs started at rest from ([`default_offsets`]).
    pub starts: [f64; 4],
    /// What the sampled loop does from them ([`verdict`]).
    pub outcome: Outcome,
}

/// The outcome over a grid of gains and stiction ratios.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Grid {
    /// The points, ratio by ratio, each over the bandwidths and then the integral scales.
    pub points: Vec<GridPoint>,
}

impl Grid {
    /// The axis `axis` at every `F_s / F_c` of `ratios` (its Stribeck map's `F_s`; a Coulomb
    /// map becomes the Stribeck preset's shape at its level), under the pole placement's PID
    /// ([`PolePlacement::pid_config`] within the current limit) at each of `bandwidths`
    /// (rad/s) with its `K_I` times each of `integral_scales`, sensed by `sensing`; at each
    /// point the [`verdict`] of the runs from rest at the [`default_offsets`] off the setpoint 0
    /// (an axis may hunt from one start and settle from another).
    ///
    /// # Errors
    /// An invalid axis, ratio, bandwidth or sensing; a friction model that is not a static map.
    pub fn run(
        axis: &Axis,
        sensing: &SensingConfig,
        bandwidths: &[f64],
        integral_scales: &[f64],
        ratios: &[f64],
    ) -> Result<Self, HuntingError> {
        // The axes and designs first (cheap, and where a bad input is found), then the points'
        // runs in parallel, each independent of the others and collected in order.
        let mut jobs = Vec::with_capacity(bandwidths.len() * integral_scales.len() * ratios.len());
        for &ratio in ratios {
            let axis = with_ratio(axis, ratio)?;
            let plant = StandstillPlant::new(&axis)?;
            for &bandwidth in bandwidths {
                let design = PolePlacement::of(&axis.actuator, bandwidth)?;
                for &integral_scale in integral_scales {
                    let mut config = design.pid_config(axis.actuator.current_limit);
                    config.gains.ki *= integral_scale;
                    // Built once here so that a refused configuration is an error, not a panic.
                    Pid::new(config, axis.actuator.period)?;
                    jobs.push((ratio, bandwidth, integral_scale, axis, plant, config));
                }
            }
        }
        let points = jobs
            .into_par_iter()
            .map(|(ratio, bandwidth, integral_scale, axis, plant, config)| {
                let starts = default_offsets(&plant, config.gains.kp);
                let period = axis.actuator.period;
                let outcomes = starts
                    .iter()
                    .map(|&start| {
                        let pid = Pid::new(config, period)?;
                        analyse_sampled(&plant, pid, sensing, period, 0.0, start, RUN_TICKS)
                    })
                    .collect::<Result<Vec<_>, HuntingError>>()?;
                let outcome = verdict(&outcomes);
                Ok(GridPoint {
                    bandwidth,
                    integral_scale,
                    ratio,
                    gains: config.gains,
                    axis,
                    starts,
                    outcome,
                })
            })
            .collect::<Result<Vec<_>, HuntingError>>()?;
        Ok(Self { points })
    }

    /// The fraction of the points that hunt.
    #[must_use]
    pub fn hunting_fraction(&self) -> f64 {
        let hunts = self.points.iter().filter(|p| p.outcome.orbit().is_some()).count();
        hunts as f64 / self.points.len().max(1) as f64
    }

    /// A table of the orbits' amplitude (um) and period (ms), one row per ratio and one column
    /// per bandwidth (Hz) and integral scale; `-` where the axis settles, `?` where the run
    /// decided nothing.
    #[must_use]
    pub fn table(&self) -> String {
        let mut columns: Vec<(f64, f64)> = Vec::new();
        for p in &self.points {
            if !columns.contains(&(p.bandwidth, p.integral_scale)) {
                columns.push((p.bandwidth, p.integral_scale));
            }
        }
        let mut out = format!("{:>8}", "Fs/Fc");
        for (bandwidth, scale) in &columns {
            let hz = bandwidth / (2.0 * core::f64::consts::PI);
            let _ = write!(out, " {:>16}", format!("{hz:.0} Hz x{scale}"));
        }
        out.push('\n');
        let mut row = f64::NAN;
        for p in &self.points {
            if p.ratio != row {
                if !row.is_nan() {
                    out.push('\n');
                }
                row = p.ratio;
                let _ = write!(out, "{:>8.3}", p.ratio);
            }
            let cell = match &p.outcome {
                Outcome::Hunts(o) => format!("{:.1}um/{:.0}ms", o.amplitude * 1e6, o.period * 1e3),
                Outcome::Settles => "-".into(),
                Outcome::Undecided => "?".into(),
            };
            let _ = write!(out, " {cell:>16}");
        }
        out.push('\n');
        out
    }
}

/// `axis` with its Stribeck map's `F_s` at `ratio` times its `F_c`.
///
/// # Errors
/// A ratio below one or not finite (named `stiction`), or a model other than Coulomb or
/// Stribeck.
pub fn with_ratio(axis: &Axis, ratio: f64) -> Result<Axis, HuntingError> {
    let config = match axis.friction {
        Friction::Stribeck(s) => s.config(),
        Friction::Coulomb(c) => {
            let c = c.config();
            StribeckConfig { viscous: c.viscous, ..StribeckConfig::paper(c.coulomb) }
        }
        other => return Err(HuntingError::Friction(other.name())),
    };
    let friction = StribeckConfig { stiction: ratio * config.coulomb, ..config }.build()?;
    Ok(Axis { friction: friction.into(), ..*axis })
}
