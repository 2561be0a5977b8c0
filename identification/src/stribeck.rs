//! The Stribeck curve's nonlinear fit: with the mass, Coulomb and viscous friction of the
//! linear fit held, the excess force of every sliding sample over them,
//! `d (K_t i - m a - d F_c,d - F_v,d v) = (F_s,d - F_c,d) exp(-|v / v_s|^a)`, is fitted for
//! `v_s`, `a` and, for each direction without a measured breakaway force, `F_s,d`, by the
//! `levenberg-marquardt` crate (MINPACK's algorithm).
//!
//! A direction with a breakaway force takes it as `F_s,d`: a static map sticks until the force
//! exceeds `F_s`, so the breakaway is a direct measurement of it, where the curve's limit at
//! `v -> 0` is an extrapolation (the slowest sliding samples are at `rest_speed`). The
//! optimiser works on `ln v_s` and `ln a`, which keeps both positive and scales the problem
//! (the speeds span decades); the standard errors are mapped back, `s(v_s) = v_s s(ln v_s)`,
//! and are conditional on the held parameters.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra_lm::{DMatrix as LmMatrix, DVector as LmVector, Dyn, storage::Owned};

use super::IdentifyError;
use super::linear::{Point, rms, standard_errors};
use super::report::{Direction, Directions, Estimate, LinearFit, parameter_name};

/// The Stribeck fit's estimates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct StribeckFit {
    /// `F_s` per direction: fitted, or the breakaway force given.
    pub stiction: Directions,
    pub stribeck_velocity: Estimate,
    pub exponent: Estimate,
    /// The rms (N) of the whole map's residuals over the sliding samples.
    pub rms_residual: f64,
}

/// One sliding sample for the curve: speed, its logarithm, direction index, excess force (N).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Excess {
    speed: f64,
    /// `ln |v|`, once per sample: the optimiser evaluates every sample dozens of times.
    ln_speed: f64,
    direction: usize,
    force: f64,
}

/// The problem for the optimiser. Parameters: `F_s,d` of each direction without a breakaway
/// (in `free` order), then `ln v_s`, `ln a`.
struct Problem<'a> {
    samples: &'a [Excess],
    /// Per direction: `F_c,d`, and `Some(F_s,d)` if held, `None` if fitted.
    levels: &'a [(f64, Option<f64>)],
    theta: LmVector<f64>,
}

impl Problem<'_> {
    /// The parameter index of direction `d`'s `F_s`, if fitted.
    fn free_index(&self, d: usize) -> Option<usize> {
        self.levels[d]
            .1
            .is_none()
            .then(|| self.levels[..d].iter().filter(|l| l.1.is_none()).count())
    }

    fn stiction(&self, d: usize) -> f64 {
        self.levels[d].1.unwrap_or_else(|| self.theta[self.free_index(d).expect("fitted")])
    }

    /// The curve's shape, `(ln v_s, a)`, taken once per evaluation of all samples.
    fn shape(&self) -> (f64, f64) {
        let p = self.theta.len();
        (self.theta[p - 2], self.theta[p - 1].exp())
    }
}

/// `(ln(|v| / v_s), u = (|v| / v_s)^a, e = exp(-u))` of sample `q` under the `shape`: two
/// exponentials a sample, the logarithms being precomputed (the transcendental functions were
/// most of an identification's time).
fn decay(q: &Excess, (ln_v_s, a): (f64, f64)) -> (f64, f64, f64) {
    let log_ratio = q.ln_speed - ln_v_s;
    let u = (a * log_ratio).exp();
    (log_ratio, u, (-u).exp())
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
        let shape = self.shape();
        let r = self.samples.iter().map(|q| {
            let drop = self.stiction(q.direction) - self.levels[q.direction].0;
            drop * decay(q, shape).2 - q.force
        });
        let r = LmVector::from_iterator(self.samples.len(), r);
        r.iter().all(|x| x.is_finite()).then_some(r)
    }

    fn jacobian(&self) -> Option<LmMatrix<f64>> {
        let p = self.theta.len();
        let shape = self.shape();
        let a = shape.1;
        let mut j = LmMatrix::zeros(self.samples.len(), p);
        for (r, q) in self.samples.iter().enumerate() {
            let drop = self.stiction(q.direction) - self.levels[q.direction].0;
            let (log_ratio, u, e) = decay(q, shape);
            if let Some(c) = self.free_index(q.direction) {
                j[(r, c)] = e;
            }
            j[(r, p - 2)] = drop * e * a * u;
            j[(r, p - 1)] = -drop * e * a * log_ratio * u;
        }
        j.iter().all(|x| x.is_finite()).then_some(j)
    }
}

/// The curve's fit over all sliding `points` of the fitted `directions`, with the linear fit
/// held and the `breakaway` forces as the static levels where there are any; each Stribeck
/// velocity of `starts` starts a fit and the best objective wins (where the curve sits is what
/// the start knows least).
///
/// Returns `None` when no start converges.
pub(super) fn fit(
    points: &[Point],
    directions: &[Direction],
    linear: &LinearFit,
    breakaway: &Directions,
    starts: &[f64],
) -> Option<Result<StribeckFit, IdentifyError>> {
    let level = |d: Direction, e: &Directions| e.get(d).map_or(0.0, |e| e.value);
    let samples: Vec<Excess> = points
        .iter()
        .map(|q| {
            let i = directions.iter().position(|&d| q.moves(d)).expect("fitted directions");
            let d = directions[i];
            let held = linear.mass.value * q.acceleration
                + q.direction * level(d, &linear.coulomb)
                + level(d, &linear.viscous) * q.velocity;
            let speed = q.velocity.abs();
            Excess {
                speed,
                ln_speed: speed.ln(),
                direction: i,
                force: q.direction * (q.force - held),
            }
        })
        .collect();
    let levels: Vec<(f64, Option<f64>)> = directions
        .iter()
        .map(|&d| (level(d, &linear.coulomb), breakaway.get(d).map(|e| e.value)))
        .collect();
    let initial = |v_s: f64| {
        let mut theta: Vec<f64> = levels
            .iter()
            .enumerate()
            .filter(|(_, l)| l.1.is_none())
            .map(|(i, l)| l.0 + slowest_excess(&samples, i))
            .collect();
        theta.extend([v_s.ln(), 2f64.ln()]);
        LmVector::from_vec(theta)
    };
    let best = starts
        .iter()
        .filter_map(|&v_s| {
            let problem = Problem { samples: &samples, levels: &levels, theta: initial(v_s) };
            // At most 30 (p + 1) evaluations: a curve the data show converges in a few dozen,
            // and one they do not show (no excess force) would wander for the default 100.
            let (problem, report) = LevenbergMarquardt::new().with_patience(30).minimize(problem);
            report.termination.was_successful().then_some((report.objective_function, problem))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))?;
    Some(statistics(&best.1, directions, breakaway))
}

/// A start for a fitted `F_s - F_c`: the mean excess of the slowest tenth of the direction's
/// samples, at least zero.
fn slowest_excess(samples: &[Excess], direction: usize) -> f64 {
    let mut mine: Vec<&Excess> = samples.iter().filter(|q| q.direction == direction).collect();
    mine.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    let slowest = &mine[..mine.len().div_ceil(10)];
    (slowest.iter().map(|q| q.force).sum::<f64>() / slowest.len().max(1) as f64).max(0.0)
}

/// The estimates and their standard errors at the optimum.
fn statistics(
    problem: &Problem<'_>,
    directions: &[Direction],
    breakaway: &Directions,
) -> Result<StribeckFit, IdentifyError> {
    let residuals = problem.residuals().expect("finite at the optimum");
    let jacobian = problem.jacobian().expect("finite at the optimum");
    // From the optimiser's nalgebra to the workspace's.
    let r = nalgebra::DVector::from_column_slice(residuals.as_slice());
    let (rows, cols) = jacobian.shape();
    let j = nalgebra::DMatrix::from_column_slice(rows, cols, jacobian.as_slice());
    let free: Vec<Direction> = directions
        .iter()
        .enumerate()
        .filter(|&(i, _)| problem.free_index(i).is_some())
        .map(|(_, &d)| d)
        .collect();
    let mut names: Vec<&'static str> =
        free.iter().map(|&d| parameter_name("stiction", d)).collect();
    names.extend(["stribeck_velocity", "exponent"]);
    let errors = standard_errors(&j, &r, &names)?;
    let theta = &problem.theta;
    let p = theta.len();
    let mut stiction = Directions::default();
    for (i, &d) in directions.iter().enumerate() {
        let estimate = match problem.free_index(i) {
            Some(c) => Estimate { value: theta[c], std_error: errors[c] },
            None => breakaway.get(d).expect("held directions have a breakaway"),
        };
        stiction.set(d, estimate);
    }
    Ok(StribeckFit {
        stiction,
        stribeck_velocity: exp_estimate(theta[p - 2], errors[p - 2]),
        exponent: exp_estimate(theta[p - 1], errors[p - 1]),
        rms_residual: rms(&r),
    })
}

/// `exp(x)` with the standard error of `x` carried to first order.
fn exp_estimate(x: f64, std_error: f64) -> Estimate {
    let value = x.exp();
    Estimate { value, std_error: value * std_error }
}
