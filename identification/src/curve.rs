//! The fitted friction curve `F(v)` on a grid of speeds per direction, with its standard error:
//! what a compensator needs, where `v_s` and the exponent apart say little (their errors are
//! strongly correlated, and a curve can be well determined where they are not).

use super::linear::Correlation;
use super::report::{
    CURVE_POINTS, Curve, Curves, Direction, Estimate, Report, Warning, WarningKind, parameter_name,
};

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
