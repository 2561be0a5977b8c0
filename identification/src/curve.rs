//! The fitted friction curve `F(v)` on a grid of speeds per direction, with its standard error:
//! what a compensator needs, where `v_s` and the exponent apart say little (their errors are
//! strongly correlated, and a curve can be well determined where they are not).

use serde::Serialize;

use super::linear::Correlation;
use super::report::{Direction, Estimate, Report, Warning, WarningKind, parameter_name};

/// The speeds of each direction's grid.
pub const CURVE_POINTS: usize = 32;

/// One direction's fitted friction curve on a grid of speeds, with its standard error.
///
/// The force is the magnitude of the friction opposing motion that way, as the report's
/// per-direction levels are (the force at a negative velocity is minus it):
/// `F_c,d + (F_s,d - F_c,d) exp(-(v / v_s)^a) + F_v,d v` with the report's estimates, or
/// `F_c,d + F_v,d v` where the data show no stiction that way
/// ([`WarningKind::NoStiction`]). The speeds are log-spaced (the curve's shape lives in decades
/// of speed) from `rest_speed` to the fastest sliding sample that way: the range the fit saw.
///
/// The standard error is the delta method's, `sqrt(g^T C g)` with `g` the curve's gradient in
/// the parameters, on the covariance `C` of the reported standard errors: its diagonal their
/// squares, its correlations those of the block-robust sandwich they come from (see
/// [`identify`](crate::identify)). Parameters of different fits are taken as uncorrelated: the
/// curve's fit with the linear terms held, and a breakaway force held as `F_s`. In the JSON of
/// the `identify` example: `curve.positive.speeds_m_s`, `force_n`, `std_error_n`.
///
/// ```
/// # use stiction_identification::{IdentifyConfig, Log, identify};
/// # use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig};
/// # let mut coil = Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build()?)?;
/// # let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
/// # for k in 0..2000 {
/// #     let t = f64::from(k) * 1e-3;
/// #     let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
/// #     time.push(t);
/// #     position.push(coil.state().position);
/// #     current.push(i);
/// #     coil.step(i);
/// # }
/// # let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// # let report = identify(&log, &IdentifyConfig::new(0.8)).unwrap();
/// // The paper's coil with 0.4 N Coulomb and 0.16 N s/m viscous friction, as in [`Report`]'s
/// // example: no stiction, so each direction's curve is Coulomb's and viscous friction's.
/// let forward = report.curve.positive.as_ref().unwrap();
/// assert_eq!(forward.speeds_m_s.len(), stiction_identification::CURVE_POINTS);
/// for ((v, f), s) in forward.speeds_m_s.iter().zip(&forward.force_n).zip(&forward.std_error_n) {
///     // 1e-3 relative: an exact log, with only the smoothing of reversals left.
///     assert!((f - (0.4 + 0.16 * v)).abs() < 1e-3 * 0.4);
///     assert!(*s > 0.0 && *s < 1e-3);
/// }
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Curve {
    /// Speeds (m/s), increasing.
    pub speeds_m_s: Vec<f64>,
    /// The fitted friction force at each speed (N).
    pub force_n: Vec<f64>,
    /// Its standard error (N).
    pub std_error_n: Vec<f64>,
}

/// The fitted curve per direction ([`Curve`]): `None` for a direction that never slid, and for
/// both when the log does not determine the map (no Stribeck curve fitted, yet stiction seen:
/// too little slow sliding, or a fit that did not converge).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Curves {
    /// Moving toward positive positions.
    pub positive: Option<Curve>,
    /// Moving toward negative positions.
    pub negative: Option<Curve>,
}

impl Curves {
    /// The curve for `direction`.
    #[must_use]
    pub fn get(&self, direction: Direction) -> Option<&Curve> {
        match direction {
            Direction::Positive => self.positive.as_ref(),
            Direction::Negative => self.negative.as_ref(),
        }
    }
}

/// The curves of `report` (its estimates final, `warnings` those it will carry), on grids from
/// `rest_speed` to each direction's `top` speed (m/s), with the `correlations` of the fits its
/// estimates come from (the first that has both parameters of a pair is taken).
pub(super) fn band(
    report: &Report,
    warnings: &[Warning],
    correlations: &[Correlation],
    rest_speed: f64,
    top: [f64; 2],
) -> Curves {
    let no_stiction = |parameter: &str| {
        warnings
            .iter()
            .any(|w| w.parameter == parameter && matches!(w.kind, WarningKind::NoStiction { .. }))
    };
    let shape = report.stribeck_velocity.zip(report.exponent);
    if shape.is_none() && !no_stiction("stribeck_velocity") {
        return Curves::default();
    }
    let mut curves = Curves::default();
    for (d, top) in Direction::BOTH.into_iter().zip(top) {
        let (Some(coulomb), Some(viscous)) = (report.coulomb.get(d), report.viscous.get(d)) else {
            continue;
        };
        let stiction = parameter_name("stiction", d);
        let drop = shape
            .zip(report.stiction.get(d))
            .filter(|_| !no_stiction(stiction))
            .map(|((v_s, a), f_s)| (f_s, v_s, a));
        let names = [parameter_name("coulomb", d), parameter_name("viscous", d), stiction];
        let names = [names[0], names[1], names[2], "stribeck_velocity", "exponent"];
        let curve = Grid { names, coulomb, viscous, drop, correlations };
        let speeds = log_spaced(rest_speed, top.max(rest_speed));
        let (force_n, std_error_n) = speeds.iter().map(|&v| curve.at(v)).unzip();
        let curve = Curve { speeds_m_s: speeds, force_n, std_error_n };
        match d {
            Direction::Positive => curves.positive = Some(curve),
            Direction::Negative => curves.negative = Some(curve),
        }
    }
    curves
}

/// One direction's curve and what its error needs.
struct Grid<'a> {
    /// The parameters' names, in the order of [`Grid::at`]'s gradient.
    names: [&'static str; 5],
    coulomb: Estimate,
    viscous: Estimate,
    /// `(F_s, v_s, a)`, or `None` for a curve without stiction.
    drop: Option<(Estimate, Estimate, Estimate)>,
    correlations: &'a [Correlation],
}

impl Grid<'_> {
    /// The force and its standard error at speed `v`.
    fn at(&self, v: f64) -> (f64, f64) {
        let (f_c, f_v) = (self.coulomb.value, self.viscous.value);
        let mut estimates = vec![self.coulomb, self.viscous];
        let (force, gradient) = match self.drop {
            None => (f_c + f_v * v, vec![1.0, v]),
            Some((f_s, v_s, a)) => {
                estimates.extend([f_s, v_s, a]);
                let log_ratio = (v / v_s.value).ln();
                let u = (a.value * log_ratio).exp();
                let g = (-u).exp();
                let drop = f_s.value - f_c;
                let force = f_c + drop * g + f_v * v;
                let d_v_s = drop * g * u * a.value / v_s.value;
                let d_a = -drop * g * u * log_ratio;
                (force, vec![1.0 - g, v, g, d_v_s, d_a])
            }
        };
        let mut variance = 0.0;
        for (i, (gi, ei)) in gradient.iter().zip(&estimates).enumerate() {
            for (j, (gj, ej)) in gradient.iter().zip(&estimates).enumerate() {
                // A parameter the curve does not depend on here adds nothing, however uncertain.
                if gi * gj == 0.0 {
                    continue;
                }
                let rho = if i == j { 1.0 } else { self.correlation(i, j) };
                variance += gi * gj * rho * ei.std_error * ej.std_error;
            }
        }
        (force, variance.max(0.0).sqrt())
    }

    /// The correlation of parameters `i` and `j` (zero when no fit has both).
    fn correlation(&self, i: usize, j: usize) -> f64 {
        let (a, b) = (self.names[i], self.names[j]);
        self.correlations.iter().find_map(|c| c.get(a, b)).unwrap_or(0.0)
    }
}

/// [`CURVE_POINTS`] speeds from `low` to `high`, log-spaced.
fn log_spaced(low: f64, high: f64) -> Vec<f64> {
    let last = (CURVE_POINTS - 1) as f64;
    let ratio = high / low;
    (0..CURVE_POINTS).map(|k| low * ratio.powf(k as f64 / last)).collect()
}
