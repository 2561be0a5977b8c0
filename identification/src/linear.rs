//! The linear fit of `K_t i = m a + F_c,d d + F_v,d v` (direction `d = sign(v)`) over samples
//! sliding outside the Stribeck region, and the least-squares statistics shared with the
//! nonlinear fit.

use nalgebra::{DMatrix, DVector, Dyn, SVD};

use super::IdentifyError;
use super::report::{Direction, Directions, Estimate, LinearFit, parameter_name};

/// One sample of the dynamics: acceleration (m/s^2), velocity (m/s), direction (`+-1`) and the
/// force `K_t i` (N).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Point {
    /// Its index among the samples (the centres of full windows).
    pub sample: usize,
    pub acceleration: f64,
    pub velocity: f64,
    pub direction: f64,
    pub force: f64,
}

impl Point {
    /// Whether the point moves in `direction`.
    pub fn moves(&self, direction: Direction) -> bool {
        self.direction == direction.signum::<f64>()
    }
}

/// The fitted parameters' standard errors from the Jacobian `j` (one row per residual), the
/// residuals, and each row's sample (its index in time): the larger of the white-residual
/// error `sqrt(diag(s^2 (J^T J)^-1))`, `s^2 = RSS / (n - p)`, and a residual-correlation-robust
/// one, the sandwich `(J^T J)^-1 (sum_b g_b g_b^T) (J^T J)^-1` over blocks `b` of
/// [`block_length`] consecutive samples with `g_b = sum_(t in b) J_t r_t` (a batch-means, or
/// time-clustered, estimate of the long-run covariance of the scores).
///
/// Why robust: the residuals are not independent. The smoothing spreads each sample's noise
/// over a window, a quantized sensor under feedback gives errors that follow the loop, and a
/// model that is only nearly right leaves residuals that run in one direction for a whole
/// move; the white-residual errors were then a hundred times too small. Blocks much longer than
/// those correlations keep almost all of it inside a block. Why never below the white-residual
/// error: with few blocks the robust estimate is itself uncertain, and can come out below it
/// by chance.
///
/// # Errors
/// [`IdentifyError::SingularFit`] naming the parameter that the data do not separate from the
/// others: the largest component of the right singular vector of the smallest singular value,
/// when that value is below `1e-9` of the largest (columns scaled to unit norm first, so that
/// units do not matter).
///
/// With them, the parameters' [`Correlation`]: the sandwich's, the covariance the errors come
/// from (the white-residual one's where the sandwich has a zero variance: an exact log).
pub(super) fn standard_errors(
    j: &DMatrix<f64>,
    residuals: &DVector<f64>,
    samples: &[usize],
    block: usize,
    names: &[&'static str],
) -> Result<(Vec<f64>, Correlation), IdentifyError> {
    let (white, robust) = covariances(j, residuals, samples, block, names)?;
    let p = names.len();
    let errors = (0..p).map(|c| white[(c, c)].max(robust[(c, c)]).sqrt()).collect();
    let determined = (0..p).all(|c| robust[(c, c)] > 0.0);
    let covariance = if determined { robust } else { white };
    Ok((errors, Correlation::of(names, &covariance)))
}

/// The white-residual and the block-robust variances of [`standard_errors`], apart.
///
/// # Errors
/// As [`standard_errors`].
pub(super) fn variances(
    j: &DMatrix<f64>,
    residuals: &DVector<f64>,
    samples: &[usize],
    block: usize,
    names: &[&'static str],
) -> Result<(Vec<f64>, Vec<f64>), IdentifyError> {
    let (white, robust) = covariances(j, residuals, samples, block, names)?;
    Ok((white.diagonal().iter().copied().collect(), robust.diagonal().iter().copied().collect()))
}

/// The white-residual covariance `s^2 (J^T J)^-1` and the block-robust sandwich of
/// [`standard_errors`].
///
/// # Errors
/// As [`standard_errors`].
fn covariances(
    j: &DMatrix<f64>,
    residuals: &DVector<f64>,
    samples: &[usize],
    block: usize,
    names: &[&'static str],
) -> Result<(DMatrix<f64>, DMatrix<f64>), IdentifyError> {
    let (n, p) = j.shape();
    let norms: Vec<f64> = j.column_iter().map(|c| c.norm()).collect();
    if let Some(k) = norms.iter().position(|&x| !(x.is_finite() && x > 0.0)) {
        return Err(IdentifyError::SingularFit { parameter: names[k] });
    }
    let scaled = DMatrix::from_fn(n, p, |r, c| j[(r, c)] / norms[c]);
    let svd = svd(scaled, false)?;
    let v_t = svd.v_t.as_ref().expect("requested");
    let (largest, smallest) = (svd.singular_values.max(), svd.singular_values.min());
    if smallest.is_nan() || smallest <= 1e-9 * largest {
        let k = svd.singular_values.imin();
        let row = v_t.row(k);
        return Err(IdentifyError::SingularFit { parameter: names[row.transpose().iamax()] });
    }
    let s2 = residuals.norm_squared() / (n.saturating_sub(p).max(1)) as f64;
    // (J^T J)^-1 = D^-1 V S^-2 V^T D^-1 for J = U S V^T D.
    let inverse = DMatrix::from_fn(p, p, |a, b| {
        let sum: f64 =
            (0..p).map(|k| v_t[(k, a)] * v_t[(k, b)] / svd.singular_values[k].powi(2)).sum();
        sum / (norms[a] * norms[b])
    });
    let robust = &inverse * block_scores(j, residuals, samples, block) * &inverse;
    Ok((inverse * s2, robust))
}

/// The correlations of a fit's parameters, by name: what [`standard_errors`] leaves out and the
/// standard error of a function of several parameters needs (the fitted curve's, by the delta
/// method). A correlation is unchanged by a parameter's scaling, so those of `ln v_s` and
/// `ln a` are those of `v_s` and `a`.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Correlation {
    names: Vec<&'static str>,
    matrix: DMatrix<f64>,
}

impl Correlation {
    /// The correlation matrix of `covariance`, its rows and columns named by `names`.
    fn of(names: &[&'static str], covariance: &DMatrix<f64>) -> Self {
        let p = names.len();
        let sd: Vec<f64> = (0..p).map(|c| covariance[(c, c)].sqrt()).collect();
        let matrix =
            DMatrix::from_fn(
                p,
                p,
                |a, b| {
                    if a == b { 1.0 } else { covariance[(a, b)] / (sd[a] * sd[b]) }
                },
            );
        Self { names: names.to_vec(), matrix }
    }

    /// The correlation of parameters `a` and `b`, if this fit has both.
    pub fn get(&self, a: &str, b: &str) -> Option<f64> {
        let index = |name: &str| self.names.iter().position(|&n| n == name);
        Some(self.matrix[(index(a)?, index(b)?)])
    }
}

/// The length (samples) of the blocks of [`standard_errors`]: a twentieth of the samples'
/// `span`, and at least four smoothing windows (the smoothing alone correlates residuals over
/// one). Why so long: the errors that matter run for a whole move (a quantized sensor's error
/// under feedback at one speed, a model a little off over one range of speeds), so blocks
/// shorter than a move see them as a bias, not as variation; twenty blocks still estimate the
/// covariance (its standard error within about a sixth).
pub(super) fn block_length(window: usize, span: usize) -> usize {
    (span / 20).max(4 * window).max(1)
}

/// `sum_b g_b g_b^T` with `g_b = sum_(t in b) J_t r_t` over the blocks `sample / block` (rows
/// in time order).
fn block_scores(
    j: &DMatrix<f64>,
    residuals: &DVector<f64>,
    samples: &[usize],
    block: usize,
) -> DMatrix<f64> {
    let p = j.ncols();
    let mut sum = DMatrix::zeros(p, p);
    let mut g = DVector::zeros(p);
    let mut current = None;
    for (t, &sample) in samples.iter().enumerate() {
        let b = sample / block;
        if current != Some(b) {
            sum += &g * g.transpose();
            g.fill(0.0);
            current = Some(b);
        }
        for c in 0..p {
            g[c] += j[(t, c)] * residuals[t];
        }
    }
    sum + &g * g.transpose()
}

/// The most sweeps the SVD may take: a matrix of five columns converges in about seven (random
/// ones of 1e3 and 1e5 rows took 6 and 7); a pathological one must end in an error, not a loop.
const SVD_ITERATIONS: usize = 1000;

/// The singular value decomposition of `x` with `V^T` (and `U` if `with_u`), at nalgebra's
/// default tolerance, within [`SVD_ITERATIONS`].
///
/// # Errors
/// [`IdentifyError::NotConverged`] when it does not converge within them, or `x` has entries
/// that are not finite (on which nalgebra's decomposition loops forever, or panics sorting NaN
/// singular values).
fn svd(x: DMatrix<f64>, with_u: bool) -> Result<SVD<f64, Dyn, Dyn>, IdentifyError> {
    if !x.iter().all(|v| v.is_finite()) {
        return Err(IdentifyError::NotConverged);
    }
    x.try_svd(with_u, true, 5.0 * f64::EPSILON, SVD_ITERATIONS).ok_or(IdentifyError::NotConverged)
}

/// The root mean square of `residuals` (N).
pub(super) fn rms(residuals: &DVector<f64>) -> f64 {
    (residuals.norm_squared() / residuals.len().max(1) as f64).sqrt()
}

/// The parameter names of the dynamics fits, in the order of their columns: the mass, then per
/// present direction Coulomb and viscous.
pub(super) fn linear_names(directions: &[Direction]) -> Vec<&'static str> {
    let mut names = vec!["mass"];
    for &d in directions {
        names.extend([parameter_name("coulomb", d), parameter_name("viscous", d)]);
    }
    names
}

/// The regressors of one point for `directions`: `a`, then per direction `d` (zero for points
/// moving the other way) the Coulomb term `d` and the viscous term `v`.
pub(super) fn regressors(point: &Point, directions: &[Direction]) -> Vec<f64> {
    let mut row = vec![point.acceleration];
    for &d in directions {
        let on = if point.moves(d) { 1.0 } else { 0.0 };
        row.extend([on * point.direction, on * point.velocity]);
    }
    row
}

/// The least-squares fit over `points` (each sliding faster than the Stribeck region), with
/// the `directions` that have data, standard errors over blocks of `block` samples (see
/// [`standard_errors`]), and the mass's widened by what a timing error of `timing` (s) between
/// the positions and the currents does to it: `F_v v(t + tau) = F_v v + F_v tau a`, a mass
/// of `F_v tau` that no residual shows (it is exactly collinear with the acceleration). The
/// caller's `timing` is the spacing a log may have off its median step
/// ([`MAX_SPACING_DEVIATION`](crate::MAX_SPACING_DEVIATION) of it): a log is only known to be
/// timed that well.
///
/// Returns the fit and its parameters' [`Correlation`].
///
/// # Errors
/// [`IdentifyError::SingularFit`] when the data do not separate a parameter.
pub(super) fn fit(
    points: &[Point],
    directions: &[Direction],
    block: usize,
    timing: f64,
) -> Result<(LinearFit, Correlation), IdentifyError> {
    let names = linear_names(directions);
    let p = names.len();
    let rows = points.iter().flat_map(|q| regressors(q, directions));
    let x = DMatrix::from_row_iterator(points.len(), p, rows);
    let y = DVector::from_iterator(points.len(), points.iter().map(|q| q.force));
    // SVD: robust to the poor conditioning of a barely accelerating log, whose mass column is
    // small; `standard_errors` rejects a singular one with its name.
    let svd = svd(x.clone(), true)?;
    let theta =
        svd.solve(&y, 1e-12).map_err(|_| IdentifyError::SingularFit { parameter: "mass" })?;
    let residuals = &x * &theta - &y;
    let samples: Vec<usize> = points.iter().map(|q| q.sample).collect();
    let (mut errors, correlation) = standard_errors(&x, &residuals, &samples, block, &names)?;
    let viscous = (0..directions.len()).map(|i| theta[2 + 2 * i].abs()).fold(0.0, f64::max);
    errors[0] = errors[0].hypot(viscous * timing);
    let estimate = |k: usize| Estimate { value: theta[k], std_error: errors[k] };
    let mut coulomb = Directions::default();
    let mut viscous = Directions::default();
    for (i, &d) in directions.iter().enumerate() {
        coulomb.set(d, estimate(1 + 2 * i));
        viscous.set(d, estimate(2 + 2 * i));
    }
    let fit = LinearFit {
        mass: estimate(0),
        coulomb,
        viscous,
        rms_residual: rms(&residuals),
        samples: points.len(),
    };
    Ok((fit, correlation))
}

/// The least-squares coefficients of `values` (one per point) on the regressors of `points`
/// ([`regressors`], in [`linear_names`] order): what a term of the force the model lacks puts
/// into the fitted terms. `None` when the regressors are singular.
pub(super) fn project(
    points: &[Point],
    directions: &[Direction],
    values: &[f64],
) -> Option<Vec<f64>> {
    let p = linear_names(directions).len();
    let rows = points.iter().flat_map(|q| regressors(q, directions));
    let x = DMatrix::from_row_iterator(points.len(), p, rows);
    let y = DVector::from_column_slice(values);
    let theta = svd(x, true).ok()?.solve(&y, 1e-12).ok()?;
    Some(theta.iter().copied().collect())
}

#[cfg(test)]
mod tests {
    use super::{DMatrix, IdentifyError, svd};

    /// A matrix with entries that are not finite (what the infinite accelerations of a log with
    /// a period of 1e-200 s made) is an error: nalgebra's decomposition looped forever on them,
    /// or panicked sorting the NaN singular values of this one. A finite one decomposes.
    #[test]
    fn the_decomposition_of_a_non_finite_matrix_is_an_error() {
        for bad in [f64::INFINITY, f64::NAN] {
            let x = DMatrix::from_row_slice(3, 2, &[1.0, bad, 0.5, 2.0, -1.0, 1.0]);
            assert!(matches!(svd(x, true), Err(IdentifyError::NotConverged)), "{bad}");
        }
        let x = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.5, 2.0, -1.0, 1.0]);
        assert_eq!(svd(x, true).unwrap().rank(1e-12), 2);
    }
}
