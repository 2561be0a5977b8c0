//! The Stribeck curve's nonlinear fit: with the mass, Coulomb and viscous friction of the
//! linear fit held, the excess force of every sliding sample over them,
//! `d (K_t i - m a - d F_c,d - F_v,d v) = (F_s,d - F_c,d) exp(-|v / v_s|^a)`, is fitted for
//! `v_s`, `a` and, for each direction without a measured breakaway force, `F_s,d`, by the
//! `levenberg-marquardt` crate (MINPACK's algorithm); and [`joint`], all of them together.
//!
//! A direction with a breakaway force takes it as `F_s,d`: a static map sticks until the force
//! exceeds `F_s`, so the breakaway is a direct measurement of it, where the curve's limit at
//! `v -> 0` is an extrapolation (the slowest sliding samples are at `rest_speed`). The
//! optimiser works on `ln v_s` and `ln a`, which keeps both positive and scales the problem
//! (the speeds span decades); the standard errors are mapped back, `s(v_s) = v_s s(ln v_s)`,
//! and are conditional on the held parameters.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra_lm::{DMatrix as LmMatrix, DVector as LmVector, Dyn, storage::Owned};
use rayon::prelude::*;

use super::IdentifyError;
use super::linear::{Correlation, Point, rms, standard_errors, variances};
use super::report::{
    Direction, Directions, Estimate, ExponentModel, LinearFit, ModelChoice, parameter_name,
};

/// The Stribeck fit's estimates.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct StribeckFit {
    /// `F_s` per direction: fitted, or the breakaway force given.
    pub stiction: Directions,
    pub stribeck_velocity: Estimate,
    pub exponent: Estimate,
    /// The rms (N) of the whole map's residuals over the sliding samples.
    pub rms_residual: f64,
    /// The fitted parameters' correlations (for [`joint`], the linear terms' too).
    pub correlation: Correlation,
}

/// One sliding sample for the curve: speed, its logarithm, direction index, excess force (N),
/// and the first of its window's unsmoothed velocities ([`Through`]).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Excess {
    speed: f64,
    /// `ln |v|`, once per sample: the optimiser evaluates every sample dozens of times.
    ln_speed: f64,
    direction: usize,
    force: f64,
    /// The acceleration (m/s^2) and the force `K_t i` (N), both times the direction: the joint
    /// fit's ([`joint`]).
    acceleration: f64,
    total_force: f64,
    first: usize,
    /// The least `ln |v_j|` of its window's unsmoothed velocities ([`Through`]; its own
    /// `ln_speed` without).
    least_ln_speed: f64,
}

/// Beyond this `u = (|v| / v_s)^a` the curve's factor `exp(-u)` (below 4e-18) and its
/// derivatives are taken as zero: a sample whose window is all that fast adds nothing to the
/// fit through the smoothing, and skipping it keeps that fit as fast as the one at the smoothed
/// speeds (the fast samples are most of a log).
const NEGLIGIBLE_DECAY: f64 = 40.0;

/// The curve carried through the smoothing: the unsmoothed speeds' logarithms and the kernel
/// that smooths them into each sample's velocity (and the force into its force).
///
/// Why: the force a sample sees is the window's mean of `F(v(t))`, and `F(mean v)` differs
/// from it by about `F'' var(v) / 2` wherever the speed changes within the window. Through the
/// Stribeck region, where the curve bends most, a stick-slipping axis changes speed by its whole
/// range within a window: the curve fitted to `F(mean v)` came out flatter and slower (`v_s`
/// 0.6 of the truth, exponent 1.2 for 2). Smoothing the model as the data are smoothed, the
/// mean over the window of the curve at each unsmoothed velocity, removes that bias; it needs
/// unsmoothed velocities whose noise is small beside the speeds the fit uses, otherwise their
/// noise biases the curve instead (see [`fit`]'s caller).
#[derive(Clone, Copy, Debug)]
pub(super) struct Through<'a> {
    /// `ln |v_j|` of each unsmoothed velocity (`-inf` at rest).
    pub ln_speed: &'a [f64],
    /// The smoothing kernel: sample `k`'s velocity is `sum_i h_i v_(k+i)`.
    pub kernel: &'a [f64],
}

/// A sample's curve factor `g = exp(-(|v| / v_s)^a)` and its derivatives by `ln v_s` and by
/// `ln a`: `(g, a u g, -a ln(|v| / v_s) u g)` with `u = (|v| / v_s)^a`.
type Decay = (f64, f64, f64);

/// The problem for the optimiser. Parameters: `F_s,d` of each direction without a breakaway
/// (in `free` order), then `ln v_s`, `ln a`.
struct Problem<'a> {
    samples: &'a [Excess],
    /// Per direction: `F_c,d`, and `Some(F_s,d)` if held, `None` if fitted.
    levels: &'a [(f64, Option<f64>)],
    through: Option<Through<'a>>,
    /// The block length of the standard errors ([`standard_errors`]).
    block: usize,
    /// Whether the mass, Coulomb and viscous friction are fitted too ([`joint`]): then they lead
    /// the parameters, the mass, then `F_c,d` and `F_v,d` per direction.
    joint: bool,
    /// The exponent, when held ([`choose_exponent`]): then `theta` ends at `ln v_s`.
    exponent: Option<f64>,
    theta: LmVector<f64>,
    /// Each sample's [`Decay`] at `theta`, computed once when the parameters are set: the
    /// optimiser asks for the residuals and then the Jacobian at the same parameters, and the
    /// decays were most of both.
    decays: Vec<Decay>,
}

impl<'a> Problem<'a> {
    /// The problem at `theta`, its decays computed.
    fn new(
        samples: &'a [Excess],
        levels: &'a [(f64, Option<f64>)],
        through: Option<Through<'a>>,
        block: usize,
        joint: bool,
        exponent: Option<f64>,
        theta: LmVector<f64>,
    ) -> Self {
        let mut problem =
            Self { samples, levels, through, block, joint, exponent, theta, decays: Vec::new() };
        problem.decays = problem.decays();
        problem
    }
}

impl Problem<'_> {
    /// The number of linear parameters leading `theta`.
    fn linear(&self) -> usize {
        if self.joint { 1 + 2 * self.levels.len() } else { 0 }
    }

    /// The parameter index of direction `d`'s `F_s`, if fitted.
    fn free_index(&self, d: usize) -> Option<usize> {
        self.levels[d]
            .1
            .is_none()
            .then(|| self.linear() + self.levels[..d].iter().filter(|l| l.1.is_none()).count())
    }

    /// `F_c,d`: fitted jointly, or held.
    fn coulomb(&self, d: usize) -> f64 {
        if self.joint { self.theta[1 + 2 * d] } else { self.levels[d].0 }
    }

    fn stiction(&self, d: usize) -> f64 {
        self.levels[d].1.unwrap_or_else(|| self.theta[self.free_index(d).expect("fitted")])
    }

    /// The curve's shape, `(ln v_s, a)`, taken once per evaluation of all samples.
    fn shape(&self) -> (f64, f64) {
        let p = self.theta.len();
        match self.exponent {
            Some(a) => (self.theta[p - 1], a),
            None => (self.theta[p - 2], self.theta[p - 1].exp()),
        }
    }

    /// Each sample's [`Decay`] under the current parameters: at its smoothed speed, or through
    /// the smoothing (the unsmoothed speeds' decays once each, then each window's mean).
    fn decays(&self) -> Vec<Decay> {
        let shape = self.shape();
        let Some(through) = self.through else {
            return self.samples.iter().map(|q| decay(q.ln_speed, shape)).collect();
        };
        // The speed beyond which `u` exceeds NEGLIGIBLE_DECAY, as a logarithm.
        let cut = shape.0 + NEGLIGIBLE_DECAY.ln() / shape.1;
        let zero = (0.0, 0.0, 0.0);
        let raw_decay = |l: f64| if l < cut { decay(l, shape) } else { zero };
        let h = through.kernel;
        // The unsmoothed speeds' decays only over the windows of the samples that need them
        // (those slow enough somewhere in their window), a run of overlapping windows at a
        // time: `raw[i]` is unsmoothed speed `base + i`, and `run` the run's samples. Most of a
        // log is fast, at rest or reversing, and computing every speed's decay was most of the
        // fit's time.
        let (mut raw, mut base, mut run): (Vec<Decay>, usize, Vec<usize>) = (vec![], 0, vec![]);
        let mut out = vec![zero; self.samples.len()];
        for (k, q) in self.samples.iter().enumerate() {
            if q.least_ln_speed >= cut {
                continue;
            }
            if q.first < base || q.first > base + raw.len() {
                window_means(self.samples, &run, &raw, base, h, &mut out);
                (run, base) = (Vec::new(), q.first);
                raw.clear();
            }
            let end = q.first + h.len();
            let from = (base + raw.len()).min(end);
            raw.extend(through.ln_speed[from..end].iter().map(|&l| raw_decay(l)));
            run.push(k);
        }
        window_means(self.samples, &run, &raw, base, h, &mut out);
        out
    }

    /// Each direction's drop `F_s,d - F_c,d`, once per evaluation of all samples.
    fn drops(&self) -> Vec<f64> {
        (0..self.levels.len()).map(|d| self.stiction(d) - self.coulomb(d)).collect()
    }

    /// Sample `q`'s residual with its `curve`, the drop times the curve factor.
    fn residual(&self, q: &Excess, curve: f64) -> f64 {
        if self.joint {
            let d = q.direction;
            let (m, f_c, f_v) = (self.theta[0], self.theta[1 + 2 * d], self.theta[2 + 2 * d]);
            m * q.acceleration + f_c + f_v * q.speed + curve - q.total_force
        } else {
            curve - q.force
        }
    }
}

/// Into `out`, the mean over each window of the samples `run` (indices into `samples`) of the
/// decays `raw` (`raw[i]` that of unsmoothed speed `base + i`) under the kernel `h`.
///
/// Four samples at a time: one window's sums wait on each addition, and four independent ones
/// keep the adder busy (each sum still adds tap by tap, in the same order, so the rounding is
/// that of one sample at a time).
fn window_means(
    samples: &[Excess],
    run: &[usize],
    raw: &[Decay],
    base: usize,
    h: &[f64],
    out: &mut [Decay],
) {
    let window = |k: usize| &raw[samples[k].first - base..samples[k].first - base + h.len()];
    let add = |(g, gv, ga): Decay, w: f64, d: &Decay| (g + w * d.0, gv + w * d.1, ga + w * d.2);
    let mut groups = run.chunks_exact(4);
    for group in &mut groups {
        let windows = [window(group[0]), window(group[1]), window(group[2]), window(group[3])];
        let mut sums = [(0.0, 0.0, 0.0); 4];
        for (i, &w) in h.iter().enumerate() {
            for (sum, window) in sums.iter_mut().zip(&windows) {
                *sum = add(*sum, w, &window[i]);
            }
        }
        for (&k, sum) in group.iter().zip(sums) {
            out[k] = sum;
        }
    }
    for &k in groups.remainder() {
        out[k] = window(k).iter().zip(h).fold((0.0, 0.0, 0.0), |sum, (d, &w)| add(sum, w, d));
    }
}

/// The [`Decay`] at a speed of logarithm `ln_speed` under the `shape` `(ln v_s, a)`: two
/// exponentials, the logarithms being precomputed (the transcendental functions were most of an
/// identification's time). At rest (`ln_speed = -inf`) `u = 0`, and so are both derivatives.
fn decay(ln_speed: f64, (ln_v_s, a): (f64, f64)) -> Decay {
    let log_ratio = ln_speed - ln_v_s;
    let u = (a * log_ratio).exp();
    let g = (-u).exp();
    if u == 0.0 { (g, 0.0, 0.0) } else { (g, a * u * g, -a * log_ratio * u * g) }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &LmVector<f64>) {
        self.theta.copy_from(x);
        self.decays = self.decays();
    }

    fn params(&self) -> LmVector<f64> {
        self.theta.clone()
    }

    fn residuals(&self) -> Option<LmVector<f64>> {
        let drops = self.drops();
        let r = self
            .samples
            .iter()
            .zip(&self.decays)
            .map(|(q, d)| self.residual(q, drops[q.direction] * d.0));
        let r = LmVector::from_iterator(self.samples.len(), r);
        r.iter().all(|x| x.is_finite()).then_some(r)
    }

    fn jacobian(&self) -> Option<LmMatrix<f64>> {
        let p = self.theta.len();
        let mut j = LmMatrix::zeros(self.samples.len(), p);
        let drops = self.drops();
        let free: Vec<Option<usize>> = (0..self.levels.len()).map(|d| self.free_index(d)).collect();
        for (r, (q, &(g, g_v, g_a))) in self.samples.iter().zip(&self.decays).enumerate() {
            let drop = drops[q.direction];
            if self.joint {
                let d = q.direction;
                j[(r, 0)] = q.acceleration;
                j[(r, 1 + 2 * d)] = 1.0 - g;
                j[(r, 2 + 2 * d)] = q.speed;
            }
            if let Some(c) = free[q.direction] {
                j[(r, c)] = g;
            }
            if self.exponent.is_some() {
                j[(r, p - 1)] = drop * g_v;
            } else {
                j[(r, p - 2)] = drop * g_v;
                j[(r, p - 1)] = drop * g_a;
            }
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
    through: Option<Through<'_>>,
    block: usize,
) -> Option<Result<StribeckFit, IdentifyError>> {
    let (samples, levels) = excess(points, directions, linear, breakaway, through);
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
    // The starts in parallel (they are independent), collected in their order: the least
    // objective, the first of equal ones, is the one a sequential loop picks.
    let runs: Vec<Option<(f64, Problem<'_>)>> = starts
        .par_iter()
        .map(|&v_s| {
            let problem =
                Problem::new(&samples, &levels, through, block, false, None, initial(v_s));
            // At most 30 (p + 1) evaluations: a curve the data show converges in a few dozen,
            // and one they do not show (no excess force) would wander for the default 100.
            let (problem, report) = LevenbergMarquardt::new().with_patience(30).minimize(problem);
            report.termination.was_successful().then_some((report.objective_function, problem))
        })
        .collect();
    let best = runs.into_iter().flatten().min_by(|a, b| a.0.total_cmp(&b.0))?;
    let problem = best.1;
    Some(statistics(&problem, directions, breakaway))
}

/// The sliding samples of the curve's fit ([`fit`]), and per direction its held `F_c,d` and
/// `F_s,d` (`None` where fitted).
#[allow(clippy::type_complexity)]
fn excess(
    points: &[Point],
    directions: &[Direction],
    linear: &LinearFit,
    breakaway: &Directions,
    through: Option<Through<'_>>,
) -> (Vec<Excess>, Vec<(f64, Option<f64>)>) {
    let level = |d: Direction, e: &Directions| e.get(d).map_or(0.0, |e| e.value);
    // Through the smoothing each sample costs a window of taps: one sample in `stride`, about
    // 32 a window. Neighbours a small part of a window apart share nearly all their data, so
    // the thinned fit loses little (and the standard errors assume no independence of them).
    let stride = through.map_or(1, |t| (t.kernel.len() + 1).div_ceil(32));
    let samples: Vec<Excess> = points
        .iter()
        .filter(|q| q.sample % stride == 0)
        .map(|q| {
            let i = directions.iter().position(|&d| q.moves(d)).expect("fitted directions");
            let d = directions[i];
            let held = linear.mass.value * q.acceleration
                + q.direction * level(d, &linear.coulomb)
                + level(d, &linear.viscous) * q.velocity;
            let speed = q.velocity.abs();
            let least_ln_speed = through.map_or(speed.ln(), |t| {
                let window = &t.ln_speed[q.sample..q.sample + t.kernel.len()];
                window.iter().copied().fold(f64::INFINITY, f64::min)
            });
            Excess {
                speed,
                ln_speed: speed.ln(),
                direction: i,
                force: q.direction * (q.force - held),
                acceleration: q.direction * q.acceleration,
                total_force: q.direction * q.force,
                first: q.sample,
                least_ln_speed,
            }
        })
        .collect();
    let levels: Vec<(f64, Option<f64>)> = directions
        .iter()
        .map(|&d| (level(d, &linear.coulomb), breakaway.get(d).map(|e| e.value)))
        .collect();
    (samples, levels)
}

/// The joint fit: the mass, Coulomb and viscous friction of `linear` and the curve of `curve`
/// refitted together over all sliding `points` (one Levenberg-Marquardt run from them), the
/// curve `through` the smoothing (see the caller for why only then).
///
/// Why: with the linear fit held, a slowly decaying curve's tail in the fast samples (a tenth
/// of the drop at the sliding speed for exponent 1 and `v_s` 3 mm/s) went into the Coulomb and
/// viscous terms, 2 % off and a hundred of their standard errors; and the curve's standard
/// errors were conditional on the held terms. Returns the refitted linear terms (their standard
/// errors the joint ones, the mass's widened by `timing` as in [`linear::fit`]) and curve, or
/// `None` when the run does not converge.
#[allow(clippy::too_many_arguments)]
pub(super) fn joint(
    points: &[Point],
    directions: &[Direction],
    linear: &LinearFit,
    curve: &StribeckFit,
    breakaway: &Directions,
    through: Through<'_>,
    block: usize,
    timing: f64,
) -> Option<Result<(LinearFit, StribeckFit), IdentifyError>> {
    let level = |d: Direction, e: &Directions| e.get(d).map_or(0.0, |e| e.value);
    let mut samples: Vec<Excess> = Vec::new();
    let stride = (through.kernel.len() + 1).div_ceil(32);
    for q in points.iter().filter(|q| q.sample % stride == 0) {
        let i = directions.iter().position(|&d| q.moves(d)).expect("fitted directions");
        let speed = q.velocity.abs();
        let window = &through.ln_speed[q.sample..q.sample + through.kernel.len()];
        let least_ln_speed = window.iter().copied().fold(f64::INFINITY, f64::min);
        samples.push(Excess {
            speed,
            ln_speed: speed.ln(),
            direction: i,
            force: 0.0,
            acceleration: q.direction * q.acceleration,
            total_force: q.direction * q.force,
            first: q.sample,
            least_ln_speed,
        });
    }
    let levels: Vec<(f64, Option<f64>)> =
        directions.iter().map(|&d| (0.0, breakaway.get(d).map(|e| e.value))).collect();
    let mut theta = vec![linear.mass.value];
    for &d in directions {
        theta.extend([level(d, &linear.coulomb), level(d, &linear.viscous)]);
    }
    for (&d, l) in directions.iter().zip(&levels) {
        if l.1.is_none() {
            theta.push(level(d, &curve.stiction));
        }
    }
    theta.extend([curve.stribeck_velocity.value.ln(), curve.exponent.value.ln()]);
    let theta = LmVector::from_vec(theta);
    let problem = Problem::new(&samples, &levels, Some(through), block, true, None, theta);
    let (problem, report) = LevenbergMarquardt::new().with_patience(30).minimize(problem);
    if !report.termination.was_successful() {
        return None;
    }
    Some(joint_statistics(&problem, directions, breakaway, samples.len(), timing))
}

/// The joint fit's estimates and standard errors.
fn joint_statistics(
    problem: &Problem<'_>,
    directions: &[Direction],
    breakaway: &Directions,
    rows: usize,
    timing: f64,
) -> Result<(LinearFit, StribeckFit), IdentifyError> {
    let residuals = problem.residuals().ok_or(IdentifyError::NotConverged)?;
    let jacobian = problem.jacobian().ok_or(IdentifyError::NotConverged)?;
    let r = nalgebra::DVector::from_column_slice(residuals.as_slice());
    let (n, cols) = jacobian.shape();
    let j = nalgebra::DMatrix::from_column_slice(n, cols, jacobian.as_slice());
    let mut names = super::linear::linear_names(directions);
    for (i, &d) in directions.iter().enumerate() {
        if problem.free_index(i).is_some() {
            names.push(parameter_name("stiction", d));
        }
    }
    names.extend(["stribeck_velocity", "exponent"]);
    let samples: Vec<usize> = problem.samples.iter().map(|q| q.first).collect();
    let (mut errors, correlation) = standard_errors(&j, &r, &samples, problem.block, &names)?;
    let theta = &problem.theta;
    let viscous = (0..directions.len()).map(|i| theta[2 + 2 * i].abs()).fold(0.0, f64::max);
    errors[0] = errors[0].hypot(viscous * timing);
    let estimate = |k: usize| Estimate { value: theta[k], std_error: errors[k] };
    let (mut coulomb, mut viscous, mut stiction) =
        (Directions::default(), Directions::default(), Directions::default());
    for (i, &d) in directions.iter().enumerate() {
        coulomb.set(d, estimate(1 + 2 * i));
        viscous.set(d, estimate(2 + 2 * i));
        let level = match problem.free_index(i) {
            Some(c) => estimate(c),
            None => breakaway.get(d).expect("held directions have a breakaway"),
        };
        stiction.set(d, level);
    }
    let p = theta.len();
    let rms_residual = rms(&r);
    let linear = LinearFit { mass: estimate(0), coulomb, viscous, rms_residual, samples: rows };
    let curve = StribeckFit {
        stiction,
        stribeck_velocity: exp_estimate(theta[p - 2], errors[p - 2]),
        exponent: exp_estimate(theta[p - 1], errors[p - 1]),
        rms_residual,
        correlation,
    };
    Ok((linear, curve))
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
    let samples: Vec<usize> = problem.samples.iter().map(|q| q.first).collect();
    let (errors, correlation) = standard_errors(&j, &r, &samples, problem.block, &names)?;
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
        correlation,
    })
}

/// `exp(x)` with the standard error of `x` carried to first order.
fn exp_estimate(x: f64, std_error: f64) -> Estimate {
    let value = x.exp();
    Estimate { value, std_error: value * std_error }
}

/// How much lower one model's criterion must be than every other's for the data to prefer
/// it: 2, below which a difference is "not worth more than a bare mention" on Kass and
/// Raftery's scale of BIC differences (a Bayes factor under e).
pub(super) const MODEL_CHOICE_THRESHOLD: f64 = 2.0;

/// The model choice for the curve's exponent: the curve of `curve` (fitted with the exponent
/// free over `points`, with the terms of `linear` held, or fitted with it when `joint`),
/// against the same fit with the exponent held at 1 and at 2 (started from `curve`'s and
/// `linear`'s values), by a quasi-likelihood Bayesian information criterion,
/// `RSS / (c s^2) + k ln n` over the `n` fitted samples, `k` the fitted parameters, `s^2` the
/// free fit's residual variance.
///
/// Why BIC and not AIC: the question is whether the exponent *is* one of the round values a
/// model would hold it at, and BIC is consistent for that (it picks the held model when it is
/// true, as the log grows) where AIC keeps preferring the free one by chance. Why the
/// quasi-likelihood form with the overdispersion `c` (as QAIC is AIC's): the residuals are
/// neither white nor only noise (the smoothing, the loop, the method's own small biases), and
/// the plain likelihood ratio held a noise-free log of exponent 1 to 1.012 by a ratio of
/// residual sums of 13. `c` is the ratio of the variance of `ln a` the report gives,
/// `log_exponent_error^2` (block-robust, with the held breakaway's uncertainty), to its
/// white-residual variance at the free optimum (at least 1): with it the criterion's
/// difference between the free and a held model is about `z^2 - ln n`, `z` the held exponent's
/// distance from the free one in the report's standard errors.
#[allow(clippy::too_many_arguments)]
pub(super) fn choose_exponent(
    points: &[Point],
    directions: &[Direction],
    linear: &LinearFit,
    breakaway: &Directions,
    through: Option<Through<'_>>,
    block: usize,
    curve: &StribeckFit,
    joint: bool,
    log_exponent_error: f64,
) -> Option<ModelChoice> {
    let (samples, mut levels) = excess(points, directions, linear, breakaway, through);
    let rows = samples.len() as f64;
    let level = |d: Direction, e: &Directions| e.get(d).map_or(0.0, |e| e.value);
    let mut theta = Vec::new();
    if joint {
        // The linear terms lead the parameters, and no level is held but the breakaway.
        theta.push(linear.mass.value);
        for &d in directions {
            theta.extend([level(d, &linear.coulomb), level(d, &linear.viscous)]);
        }
        levels.iter_mut().for_each(|l| l.0 = 0.0);
    }
    for (&d, l) in directions.iter().zip(&levels) {
        if l.1.is_none() {
            theta.push(level(d, &curve.stiction));
        }
    }
    theta.push(curve.stribeck_velocity.value.ln());
    let problem = |exponent: Option<f64>, theta: Vec<f64>| {
        Problem::new(&samples, &levels, through, block, joint, exponent, LmVector::from_vec(theta))
    };
    let mut free = theta.clone();
    free.push(curve.exponent.value.ln());
    let free = problem(None, free);
    let overdispersion = overdispersion(&free, log_exponent_error)?;
    let variance = free.residuals()?.norm_squared() / (rows - free.theta.len() as f64).max(1.0);
    let criterion = |problem: &Problem<'_>| {
        let rss = problem.residuals()?.norm_squared();
        let k = problem.theta.len() as f64;
        Some(rss / (overdispersion * variance) + k * rows.ln())
    };
    let held = |a: f64| {
        let (problem, report) =
            LevenbergMarquardt::new().with_patience(30).minimize(problem(Some(a), theta.clone()));
        report.termination.was_successful().then(|| criterion(&problem)).flatten()
    };
    let (free, exponent_1, exponent_2) = (criterion(&free), held(1.0), held(2.0));
    let mut ranked: Vec<(ExponentModel, f64)> = [
        (ExponentModel::Free, free),
        (ExponentModel::One, exponent_1),
        (ExponentModel::Two, exponent_2),
    ]
    .into_iter()
    .filter_map(|(m, b)| b.map(|b| (m, b)))
    .collect();
    ranked.sort_by(|a, b| a.1.total_cmp(&b.1));
    let best = *ranked.first()?;
    let margin = ranked.get(1).map_or(f64::INFINITY, |second| second.1 - best.1);
    Some(ModelChoice {
        free,
        exponent_1,
        exponent_2,
        overdispersion,
        preferred: (margin >= MODEL_CHOICE_THRESHOLD).then_some(best.0),
    })
}

/// The ratio of `log_exponent_error^2` to the white-residual variance of `ln a` in `problem`
/// (the free curve at its optimum), at least 1; `None` when the fit is singular there.
fn overdispersion(problem: &Problem<'_>, log_exponent_error: f64) -> Option<f64> {
    let residuals = problem.residuals()?;
    let jacobian = problem.jacobian()?;
    let r = nalgebra::DVector::from_column_slice(residuals.as_slice());
    let (rows, cols) = jacobian.shape();
    let j = nalgebra::DMatrix::from_column_slice(rows, cols, jacobian.as_slice());
    let samples: Vec<usize> = problem.samples.iter().map(|q| q.first).collect();
    let names = vec!["exponent"; cols];
    let (white, _) = variances(&j, &r, &samples, problem.block, &names).ok()?;
    let ratio = log_exponent_error.powi(2) / white[cols - 1];
    Some(if ratio.is_finite() { ratio.max(1.0) } else { 1.0 })
}
