//! The nonlinear fit of the whole static map over every sliding sample:
//! `K_t i = m a + d (F_c,d + (F_s,d - F_c,d) exp(-|v / v_s|^a)) + F_v,d v`, by the
//! `levenberg-marquardt` crate (MINPACK's algorithm), started from the linear fit.
//!
//! The optimiser works on `ln v_s` and `ln a`, which keeps both positive and makes the problem
//! better scaled (the speeds span decades); the reported standard errors are mapped back:
//! `s(v_s) = v_s s(ln v_s)`.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra_lm::{DMatrix as LmMatrix, DVector as LmVector, Dyn, storage::Owned};

use super::IdentifyError;
use super::linear::{Point, linear_names, regressors, rms, standard_errors};
use super::report::{Direction, Directions, Estimate, LinearFit};

/// The Stribeck fit's estimates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct StribeckFit {
    pub mass: Estimate,
    pub coulomb: Directions,
    pub viscous: Directions,
    pub stiction: Directions,
    pub stribeck_velocity: Estimate,
    pub exponent: Estimate,
    pub rms_residual: f64,
}

/// The problem for the optimiser. Parameters: `m`, per direction `F_c, F_v`, then per
/// direction `F_s`, then `ln v_s`, `ln a`.
struct Problem<'a> {
    points: &'a [Point],
    directions: &'a [Direction],
    theta: LmVector<f64>,
}

impl Problem<'_> {
    fn linear_len(&self) -> usize {
        1 + 2 * self.directions.len()
    }

    /// `(F_s - F_c, v_s, a)` of the point's direction (index into `directions`).
    fn curve(&self, d: usize) -> (f64, f64, f64, f64) {
        let n = self.linear_len();
        let coulomb = self.theta[1 + 2 * d];
        let stiction = self.theta[n + d];
        let p = self.theta.len();
        (stiction, stiction - coulomb, self.theta[p - 2].exp(), self.theta[p - 1].exp())
    }

    /// The index of the point's direction among `directions`.
    fn direction(&self, point: &Point) -> usize {
        self.directions
            .iter()
            .position(|&d| point.moves(d))
            .expect("fitted points move a fitted way")
    }

    /// `(ln(|v| / v_s), u = (|v| / v_s)^a, e = exp(-u))` of a point.
    fn decay(point: &Point, stribeck_velocity: f64, exponent: f64) -> (f64, f64, f64) {
        let log_ratio = (point.velocity.abs() / stribeck_velocity).ln();
        let u = (exponent * log_ratio).exp();
        (log_ratio, u, (-u).exp())
    }

    fn prediction(&self, point: &Point) -> f64 {
        let d = self.direction(point);
        let row = regressors(point, self.directions);
        let linear: f64 = row.iter().zip(self.theta.iter()).map(|(x, t)| x * t).sum();
        let (_, excess, v_s, a) = self.curve(d);
        let (_, _, e) = Self::decay(point, v_s, a);
        linear + point.direction * excess * e
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &LmVector<f64>) {
        self.theta.copy_from(x);
    }

    fn params(&self) -> LmVector<f64> {
        self.theta.clone()
    }

    fn residuals(&self) -> Option<LmVector<f64>> {
        let r = LmVector::from_iterator(
            self.points.len(),
            self.points.iter().map(|q| self.prediction(q) - q.force),
        );
        r.iter().all(|x| x.is_finite()).then_some(r)
    }

    fn jacobian(&self) -> Option<LmMatrix<f64>> {
        let (n, p) = (self.linear_len(), self.theta.len());
        let mut j = LmMatrix::zeros(self.points.len(), p);
        for (r, q) in self.points.iter().enumerate() {
            let d = self.direction(q);
            let (_, excess, v_s, a) = self.curve(d);
            let (log_ratio, u, e) = Self::decay(q, v_s, a);
            for (c, x) in regressors(q, self.directions).into_iter().enumerate() {
                j[(r, c)] = x;
            }
            // F_c also scales the decaying part: d (F_c (1 - e) + F_s e).
            j[(r, 1 + 2 * d)] *= 1.0 - e;
            j[(r, n + d)] = q.direction * e;
            j[(r, p - 2)] = q.direction * excess * e * a * u;
            j[(r, p - 1)] = -q.direction * excess * e * a * log_ratio * u;
        }
        j.iter().all(|x| x.is_finite()).then_some(j)
    }
}

/// The fit over all sliding `points`, started from `linear` with each Stribeck velocity of
/// `starts` (the best objective wins: the curve's position is the one poorly known start).
///
/// Returns `None` when no start converges.
pub(super) fn fit(
    points: &[Point],
    directions: &[Direction],
    linear: &LinearFit,
    starts: &[f64],
) -> Option<Result<StribeckFit, IdentifyError>> {
    let initial = |v_s: f64| {
        let mut theta = vec![linear.mass.value];
        for &d in directions {
            theta.push(linear.coulomb.get(d).map_or(0.0, |e| e.value));
            theta.push(linear.viscous.get(d).map_or(0.0, |e| e.value));
        }
        for &d in directions {
            theta.push(excess_start(points, d, linear));
        }
        theta.extend([v_s.ln(), 2f64.ln()]);
        LmVector::from_vec(theta)
    };
    let best = starts
        .iter()
        .filter_map(|&v_s| {
            let problem = Problem { points, directions, theta: initial(v_s) };
            let (problem, report) = LevenbergMarquardt::new().minimize(problem);
            report.termination.was_successful().then_some((report.objective_function, problem))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))?;
    Some(statistics(&best.1))
}

/// A start for `F_s` in direction `d`: the Coulomb level plus the mean excess force of the
/// slowest tenth of the sliding points over the linear fit's prediction.
fn excess_start(points: &[Point], d: Direction, linear: &LinearFit) -> f64 {
    let coulomb = linear.coulomb.get(d).map_or(0.0, |e| e.value);
    let viscous = linear.viscous.get(d).map_or(0.0, |e| e.value);
    let mut excess: Vec<(f64, f64)> = points
        .iter()
        .filter(|q| q.moves(d))
        .map(|q| {
            let predicted =
                linear.mass.value * q.acceleration + q.direction * coulomb + viscous * q.velocity;
            (q.velocity.abs(), q.direction * (q.force - predicted))
        })
        .collect();
    excess.sort_by(|a, b| a.0.total_cmp(&b.0));
    let slowest = &excess[..excess.len().div_ceil(10)];
    let mean = slowest.iter().map(|e| e.1).sum::<f64>() / slowest.len().max(1) as f64;
    coulomb + mean.max(0.0)
}

/// The estimates and their standard errors at the optimum.
fn statistics(problem: &Problem<'_>) -> Result<StribeckFit, IdentifyError> {
    let residuals = problem.residuals().expect("finite at the optimum");
    let jacobian = problem.jacobian().expect("finite at the optimum");
    // From the optimiser's nalgebra to the workspace's.
    let r = nalgebra::DVector::from_column_slice(residuals.as_slice());
    let (rows, cols) = jacobian.shape();
    let j = nalgebra::DMatrix::from_column_slice(rows, cols, jacobian.as_slice());
    let mut names = linear_names(problem.directions);
    names.extend(problem.directions.iter().map(|d| d.name("stiction")));
    names.extend(["stribeck_velocity", "exponent"]);
    let errors = standard_errors(&j, &r, &names)?;
    let theta = &problem.theta;
    let estimate = |k: usize| Estimate { value: theta[k], std_error: errors[k] };
    let (n, p) = (problem.linear_len(), theta.len());
    let mut fit = StribeckFit {
        mass: estimate(0),
        coulomb: Directions::default(),
        viscous: Directions::default(),
        stiction: Directions::default(),
        stribeck_velocity: exp_estimate(theta[p - 2], errors[p - 2]),
        exponent: exp_estimate(theta[p - 1], errors[p - 1]),
        rms_residual: rms(&r),
    };
    for (i, &d) in problem.directions.iter().enumerate() {
        fit.coulomb.set(d, estimate(1 + 2 * i));
        fit.viscous.set(d, estimate(2 + 2 * i));
        fit.stiction.set(d, estimate(n + i));
    }
    Ok(fit)
}

/// `exp(x)` with the standard error of `x` carried to first order.
fn exp_estimate(x: f64, std_error: f64) -> Estimate {
    let value = x.exp();
    Estimate { value, std_error: value * std_error }
}
