//! The output-error fit of a [`StepExperiment`](crate::StepExperiment)'s log: the whole
//! stick-slip transient simulated with the plants crate's own actuator and Stribeck map (the
//! same integrator as the built-in plant, deterministic) and fitted to the measured positions.
//!
//! Why simulate: through a 5 µm sensor the Stribeck region is crossed within a few samples and
//! no differentiated force shows it; what does show is its effect on the motion after it, the
//! delay with which the axis escapes from a step a few mN above breakaway (see the step
//! experiment). The positions themselves, not derivatives, are fitted, so that the sensor's
//! error enters once, undifferentiated.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra_lm::{DMatrix as LmMatrix, DVector as LmVector, Dyn, Owned};

use stiction_core::validate::{at_most, positive};
use stiction_core::{ConfigError, Period};
use stiction_plants::{
    Actuator, ActuatorConfig, FrictionModel, State, Stiction, Stribeck, StribeckConfig,
    SubstepLimit,
};

use crate::log::check_columns;
use crate::{
    Direction, Directions, EXCESS_LEVELS, Estimate, IdentifyError, Log, MeasuredLog,
    POORLY_DETERMINED, Report, Source, StepExperiment, StepExperimentConfig, Warning, WarningKind,
    linear, parameter_name,
};

/// The parameters of [`fit_steps`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepFitConfig {
    /// The actuator's force constant `K_t`, N/A (positive).
    pub force_constant: f64,
    /// The integration sub-steps per log period of the simulated transient (1 to
    /// [`ActuatorConfig::MAX_SUBSTEPS`]): those of the plant that recorded the log for a
    /// simulated one; on a real axis, enough that the transient converges (10 at 1 kHz: 0.1 ms
    /// steps against an escape of a few ms).
    pub substeps: u32,
}

impl StepFitConfig {
    /// A fit at force constant `force_constant` (N/A) with 10 sub-steps per period (the
    /// paper's actuator's).
    #[must_use]
    pub fn new(force_constant: f64) -> Self {
        Self { force_constant, substeps: 10 }
    }

    fn validated(self) -> Result<Self, ConfigError> {
        positive("force_constant", self.force_constant)?;
        if self.substeps == 0 {
            return Err(stiction_core::validate::too_small("substeps", 1.0));
        }
        let most = ActuatorConfig::<f64>::MAX_SUBSTEPS;
        at_most("substeps", f64::from(self.substeps), f64::from(most))?;
        Ok(self)
    }
}

/// What [`fit_steps`] determined: one map for both directions but Coulomb's level, which is
/// per direction.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFit {
    /// Where the axis rested at each log's start, m (the sensor's offset).
    pub offsets: Vec<Estimate>,
    /// Moving mass `m`, kg.
    pub mass: Estimate,
    /// Coulomb level `F_c`, N, per direction.
    pub coulomb: Directions,
    /// Static level `F_s`, N, both directions: the breakaway force of the map.
    pub stiction: Estimate,
    /// Stribeck velocity `v_s`, m/s.
    pub stribeck_velocity: Estimate,
    /// Stribeck exponent `a`.
    pub exponent: Estimate,
    /// Viscous coefficient `F_v`, N s/m, both directions.
    pub viscous: Estimate,
    /// The rms of the position residuals, m.
    pub rms_residual: f64,
    /// Rows fitted, of all logs.
    pub samples: usize,
}

/// The Stribeck velocities (m/s) every fit starts from: log-spaced over 0.3 to 5 mm/s.
const STRIBECK_STARTS: [f64; 3] = [4e-4, 1.2e-3, 3.6e-3];

/// The exponents every fit starts from.
const EXPONENT_STARTS: [f64; 3] = [1.0, 2.0, 3.0];

/// The range of `ln v_s` (m/s) and `ln a` the model clamps to: wider than any axis's, so that
/// a trial step of the optimiser far out still gets residuals (it refuses the step) instead of
/// ending the fit.
const LN_RANGE: [(f64, f64); 2] = [(-20.0, 2.0), (-3.0, 3.0)];

/// The parameters' names, in the order of the fit's vector.
const NAMES: [&str; PHYSICAL] = [
    "mass",
    "coulomb_positive",
    "coulomb_negative",
    "stiction",
    "stribeck_velocity",
    "exponent",
    "viscous",
];

/// The Stribeck map with Coulomb's level per direction and one breakaway: the fit's model,
/// built from the same [`Stribeck`] maps as the plant (so a symmetric one computes the plant's
/// forces bit for bit).
struct Directional {
    positive: Stribeck<f64>,
    negative: Stribeck<f64>,
    breakaway: f64,
}

impl FrictionModel<f64> for Directional {
    fn force(&self, velocity: f64, applied: f64) -> f64 {
        if velocity > 0.0 {
            self.positive.force(velocity, applied)
        } else if velocity < 0.0 {
            self.negative.force(velocity, applied)
        } else {
            applied.clamp(-self.breakaway, self.breakaway)
        }
    }

    fn stiction(&self) -> Stiction<f64> {
        Stiction::Exact { breakaway: self.breakaway }
    }

    fn max_substep(&self, mass: f64, damping: f64) -> Option<SubstepLimit<f64>> {
        self.positive.max_substep(mass, damping)
    }
}

/// The least-squares problem over one or more logs: parameters
/// `[m, F_c+, F_c-, F_s, ln v_s, ln a, F_v, x0 of each log]`.
struct Problem<'a> {
    /// Each log's positions and currents, and its actuator (mass 1: replaced by the fit's).
    logs: &'a [(&'a [f64], &'a [f64], ActuatorConfig<f64>)],
    theta: LmVector<f64>,
}

/// The physical parameters' count, before the offsets.
const PHYSICAL: usize = 7;

impl Problem<'_> {
    /// The simulated positions at the logs' rows under `theta`, one log after the other; `None`
    /// where the parameters make no model (they are clamped into range first, so only a mass or
    /// levels out of the float range do).
    fn simulate(&self, theta: &[f64]) -> Option<Vec<f64>> {
        let mass = theta[0].max(1e-9 * self.logs[0].2.force_constant);
        let coulomb = [theta[1].max(0.0), theta[2].max(0.0)];
        let breakaway = theta[3].max(coulomb[0]).max(coulomb[1]);
        let map = |coulomb: f64| {
            StribeckConfig {
                coulomb,
                stiction: breakaway,
                stribeck_velocity: theta[4].clamp(LN_RANGE[0].0, LN_RANGE[0].1).exp(),
                exponent: theta[5].clamp(LN_RANGE[1].0, LN_RANGE[1].1).exp(),
                viscous: theta[6].max(0.0),
            }
            .build()
        };
        let (positive, negative) = (map(coulomb[0]).ok()?, map(coulomb[1]).ok()?);
        let mut out = Vec::with_capacity(self.rows());
        for (l, &(_, current, actuator)) in self.logs.iter().enumerate() {
            let friction = Directional { positive, negative, breakaway };
            let mut axis = Actuator::new(ActuatorConfig { mass, ..actuator }, friction).ok()?;
            let offset = theta[PHYSICAL + l];
            axis.reset(State { position: offset, velocity: 0.0 });
            out.push(offset);
            for &i in &current[..current.len() - 1] {
                out.push(axis.step(i).position);
            }
        }
        out.iter().all(|x| x.is_finite()).then_some(out)
    }

    /// The rows of all logs.
    fn rows(&self) -> usize {
        self.logs.iter().map(|l| l.0.len()).sum()
    }

    /// The finite-difference step of parameter `c`: a millionth of its size (the simulation is
    /// smooth in every parameter: the integrator locates each stop within its sub-step).
    fn delta(&self, c: usize) -> f64 {
        let theta = &self.theta;
        let scale = match c {
            0 => theta[0].abs(),                     // the mass
            1..=3 => theta[3].abs(),                 // the force levels, on the breakaway's scale
            4 | 5 => 1.0,                            // logarithms
            6 => theta[6].abs().max(theta[3].abs()), // viscous, at least the levels' at 1 m/s
            _ => 1e-6,                               // a micrometre of offset
        };
        1e-6 * scale.max(f64::MIN_POSITIVE)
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
        let simulated = self.simulate(self.theta.as_slice())?;
        let measured = self.logs.iter().flat_map(|l| l.0);
        let r = simulated.iter().zip(measured).map(|(s, x)| s - x);
        Some(LmVector::from_iterator(self.rows(), r))
    }

    /// Central differences of the simulation.
    fn jacobian(&self) -> Option<LmMatrix<f64>> {
        let n = self.rows();
        let p = self.theta.len();
        let mut j = LmMatrix::zeros(n, p);
        for c in 0..p {
            let h = self.delta(c);
            let mut theta = self.theta.clone_owned();
            theta[c] += h;
            let up = self.simulate(theta.as_slice())?;
            theta[c] -= 2.0 * h;
            let down = self.simulate(theta.as_slice())?;
            for (k, (u, d)) in up.iter().zip(&down).enumerate() {
                j[(k, c)] = (u - d) / (2.0 * h);
            }
        }
        Some(j)
    }
}

/// Fits the logs of [`StepExperiment`](crate::StepExperiment)s (positions and currents, the
/// current of row `k` applied until row `k + 1`, the axis at rest at each log's first row) by
/// simulating them: all of the mass, Coulomb per direction, `F_s`, `v_s`, the exponent,
/// viscous friction and each log's offset together, by Levenberg-Marquardt from the estimates
/// of `start` (the [`identify`](crate::identify) report of the steady-speed
/// [`Experiment`](crate::Experiment), or of an earlier step fit,
/// [`Report::with_steps`]). The optimiser works on `ln v_s` and `ln a`; the Jacobian is the
/// simulation's central differences. Where `start` does not determine `v_s` and the exponent
/// (a warning, or a value no axis has), nine starts over 0.4 to 3.6 mm/s and exponents 1 to 3;
/// the best objective wins.
///
/// Several logs: the runs of a [`refined`](crate::StepExperimentConfig::refined) sequence,
/// fitted together, so that a later run's steps, closer to breakaway (or not breaking away
/// at all: that bounds `F_s` too), correct what the first run's left open. The first log's
/// steps must all break away: the start's static level is kept below its smallest step.
///
/// Standard errors: the larger of the white-residual `s^2 (J^T J)^-1`, `s^2` the residuals'
/// variance, and a sandwich estimate summing the scores over blocks of a twentieth of the rows
/// (as [`identify`](crate::identify)'s): a quantized sensor's error is the same count over a
/// whole rest and runs through every move, far from white.
///
/// # Errors
/// [`IdentifyError::Config`] for an invalid `config`, or no logs (naming `logs`); a log's
/// errors as [`identify`](crate::identify) gives them (too few rows: 16);
/// [`IdentifyError::NotConverged`] when no start converges; [`IdentifyError::SingularFit`]
/// naming a parameter the logs do not separate from the others (an axis that never moved).
pub fn fit_steps(
    logs: &[Log<'_>],
    config: &StepFitConfig,
    start: &Report,
) -> Result<StepFit, IdentifyError> {
    let config = config.validated()?;
    let first = logs.first().ok_or_else(|| stiction_core::validate::too_small("logs", 1.0))?;
    let mut views = Vec::with_capacity(logs.len());
    for log in logs {
        let actuator = ActuatorConfig {
            mass: 1.0,
            force_constant: config.force_constant,
            damping: 0.0,
            current_limit: f64::INFINITY,
            load: 0.0,
            period: Period::new(check_columns(log, 16)?)?,
            substeps: config.substeps,
        };
        views.push((log.position, log.current, actuator));
    }
    let mut theta = initial(first, start, config.force_constant);
    theta.extend(logs.iter().map(|l| l.position[0]));
    let determined = |name: &str, e: Option<Estimate>, range: (f64, f64)| {
        e.map(|e| e.value).filter(|&x| !start.warns(name) && x > range.0 && x < range.1)
    };
    let exponent = determined("exponent", start.exponent, (0.3, 5.0));
    let v_s = determined("stribeck_velocity", start.stribeck_velocity, (1e-5, 1e-1));
    // Where the curve sits is what the steady-speed fit knows least through a coarse sensor
    // (its v_s came out three times the truth through 5 µm, or nowhere): a grid of starts,
    // after the start's own shape where it has one (and should that end where the data do not
    // determine the parameters, such as viscous friction clamped at zero).
    let grid: Vec<(f64, f64)> = STRIBECK_STARTS
        .into_iter()
        .flat_map(|v_s| EXPONENT_STARTS.into_iter().map(move |a| (v_s, a)))
        .collect();
    let fit = |shapes: &[(f64, f64)]| best_fit(&views, &theta, shapes);
    match v_s.zip(exponent) {
        Some(shape) => fit(&[shape]).or_else(|_| fit(&grid)),
        None => fit(&grid),
    }
}

/// The fit from each `(v_s, a)` of `shapes` with the other parameters at `theta`: the
/// converged one of least objective whose standard errors exist.
fn best_fit(
    logs: &[(&[f64], &[f64], ActuatorConfig<f64>)],
    theta: &[f64],
    shapes: &[(f64, f64)],
) -> Result<StepFit, IdentifyError> {
    let mut fits: Vec<(f64, Problem<'_>)> = shapes
        .iter()
        .filter_map(|&(v_s, exponent)| {
            let mut theta = theta.to_vec();
            theta[4] = v_s.ln();
            theta[5] = exponent.ln();
            let problem = Problem { logs, theta: LmVector::from_vec(theta) };
            let (problem, report) = LevenbergMarquardt::new().with_patience(30).minimize(problem);
            report.termination.was_successful().then_some((report.objective_function, problem))
        })
        .collect();
    fits.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut outcome = Err(IdentifyError::NotConverged);
    for (_, problem) in &fits {
        outcome = statistics(problem);
        if outcome.is_ok() {
            break;
        }
    }
    outcome
}

/// The step experiment as a sequence of `runs` runs (at least one), each recorded by `record`
/// (on a real axis: played and logged; [`AxisSimulation::record_steps`](crate::AxisSimulation::record_steps)
/// on the built-in plant) and all fitted together ([`fit_steps`]) from `start`, each next
/// run's steps [`refined`](crate::StepExperimentConfig::refined) from the last fit, `first`
/// the first run's (from the ramps' breakaway: [`StepExperimentConfig::paper_axis`](crate::StepExperimentConfig::paper_axis)
/// of [`breakaway_bound`](crate::StepExperimentConfig::breakaway_bound), say). Three runs
/// bring the steps to within about a mN of `F_s` (see `refined` for why that matters).
/// A first run whose steps do not move the axis (a fit [`SingularFit`](IdentifyError::SingularFit)
/// on its own) is replaced by one starting at its strongest step, up to eight times.
/// Returns the logs fitted and the last fit.
///
/// # Errors
/// An invalid `first` (or a refined one: a fitted `F_s` that is not positive), `runs` of 0
/// (naming `runs`), `record`'s errors, and [`fit_steps`]'s.
pub fn step_runs<E: From<IdentifyError>>(
    first: StepExperimentConfig,
    runs: usize,
    start: &Report,
    config: &StepFitConfig,
    mut record: impl FnMut(&StepExperiment) -> Result<MeasuredLog, E>,
) -> Result<(Vec<MeasuredLog>, StepFit), E> {
    if runs == 0 {
        return Err(IdentifyError::from(stiction_core::validate::too_small("runs", 1.0)).into());
    }
    let mut steps = StepExperiment::new(first).map_err(IdentifyError::from)?;
    let (mut logs, mut report) = (Vec::with_capacity(runs), start.clone());
    let mut raised = 0;
    loop {
        logs.push(record(&steps)?);
        let views: Vec<Log<'_>> = logs.iter().map(|l| Log { velocity: None, ..l.view() }).collect();
        let next = match fit_steps(&views, config, &report) {
            // The first run's steps did not move the axis (the ramps' bracket read too low):
            // the next starts at its strongest step.
            Err(IdentifyError::SingularFit { .. }) if logs.len() == 1 && raised < MAX_RAISES => {
                logs.clear();
                raised += 1;
                let c = *steps.config();
                let top = c.breakaway_current + EXCESS_LEVELS[2] * c.excess_current;
                let next = StepExperimentConfig { breakaway_current: top, ..c };
                steps = StepExperiment::new(next).map_err(IdentifyError::from)?;
                continue;
            }
            fit => fit?,
        };
        if logs.len() == runs {
            return Ok((logs, next));
        }
        let refined = steps.config().refined(&next, config.force_constant);
        steps = StepExperiment::new(refined).map_err(IdentifyError::from)?;
        report = start.clone().with_steps(&next);
    }
}

/// How many times [`step_runs`] raises a first run whose steps did not move the axis.
const MAX_RAISES: usize = 8;

/// The start of the physical parameters: `start`'s estimates (the means of the directions
/// where the model has one). The static level is kept below the smallest step's force of
/// `log`, so that every step moves the model and the gradient sees the curve.
fn initial(log: &Log<'_>, start: &Report, force_constant: f64) -> Vec<f64> {
    let mean = |d: &Directions| d.mean().map_or(0.0, |e| e.value);
    let coulomb = |d: Direction| start.coulomb.get(d).map_or(mean(&start.coulomb), |e| e.value);
    let weakest =
        log.current.iter().map(|i| i.abs()).filter(|&i| i > 0.0).fold(f64::INFINITY, f64::min);
    let breakaway = [mean(&start.stiction), mean(&start.breakaway)]
        .into_iter()
        .fold(0.0, f64::max)
        .min(0.999 * force_constant * weakest);
    vec![
        start.mass.value,
        coulomb(Direction::Positive),
        coulomb(Direction::Negative),
        breakaway,
        0.0, // ln v_s and ln a: set by each start
        0.0,
        mean(&start.viscous),
    ]
}

/// The estimates and their standard errors at the optimum.
fn statistics(problem: &Problem<'_>) -> Result<StepFit, IdentifyError> {
    let residuals = problem.residuals().ok_or(IdentifyError::NotConverged)?;
    let jacobian = problem.jacobian().ok_or(IdentifyError::NotConverged)?;
    // From the optimiser's nalgebra to the workspace's.
    let r = nalgebra::DVector::from_column_slice(residuals.as_slice());
    let (n, p) = jacobian.shape();
    let j = nalgebra::DMatrix::from_column_slice(n, p, jacobian.as_slice());
    let rows: Vec<usize> = (0..n).collect();
    let names: Vec<&'static str> =
        NAMES.into_iter().chain(std::iter::repeat_n("offset", p - PHYSICAL)).collect();
    // The correlations are not kept: the step fit reports each parameter on its own.
    let (errors, _) = linear::standard_errors(&j, &r, &rows, linear::block_length(1, n), &names)?;
    let theta = &problem.theta;
    let estimate = |k: usize| Estimate { value: theta[k], std_error: errors[k] };
    let exp = |k: usize| {
        let value = theta[k].exp();
        Estimate { value, std_error: value * errors[k] }
    };
    let mut coulomb = Directions::default();
    coulomb.set(Direction::Positive, estimate(1));
    coulomb.set(Direction::Negative, estimate(2));
    Ok(StepFit {
        offsets: (PHYSICAL..p).map(estimate).collect(),
        mass: estimate(0),
        coulomb,
        stiction: estimate(3),
        stribeck_velocity: exp(4),
        exponent: exp(5),
        viscous: estimate(6),
        rms_residual: (r.norm_squared() / n as f64).sqrt(),
        samples: n,
    })
}

impl Report {
    /// This report with the step fit's parameters in place of its own: mass, Coulomb per
    /// direction, the static level, `v_s`, the exponent and viscous friction (both directions
    /// the fit's one level of each but Coulomb), each with [`Source::Steps`], and warnings for
    /// those whose relative standard error exceeds 10 % (the fit's own replace this report's
    /// on those parameters). The breakaway and presliding stay this report's.
    #[must_use]
    pub fn with_steps(mut self, fit: &StepFit) -> Self {
        let both = |e: Estimate| Directions { positive: Some(e), negative: Some(e) };
        self.mass = fit.mass;
        self.coulomb = fit.coulomb;
        self.stiction = both(fit.stiction);
        self.viscous = both(fit.viscous);
        self.stribeck_velocity = Some(fit.stribeck_velocity);
        self.exponent = Some(fit.exponent);
        let coulomb = Direction::BOTH
            .into_iter()
            .filter_map(|d| fit.coulomb.get(d).map(|e| (parameter_name("coulomb", d), e)));
        let replaced: Vec<(&'static str, Estimate)> = [("mass", fit.mass)]
            .into_iter()
            .chain(coulomb)
            .chain([
                ("stiction_positive", fit.stiction),
                ("stiction_negative", fit.stiction),
                ("stribeck_velocity", fit.stribeck_velocity),
                ("exponent", fit.exponent),
                ("viscous_positive", fit.viscous),
                ("viscous_negative", fit.viscous),
            ])
            .collect();
        // The symmetric levels' warnings (`stiction`, `viscous`: the directions differ) were
        // of the estimates replaced too.
        let symmetric = ["coulomb", "stiction", "viscous"];
        self.warnings.retain(|w| {
            !(replaced.iter().any(|(name, _)| *name == w.parameter)
                || symmetric.contains(&w.parameter))
        });
        for (parameter, estimate) in replaced {
            self.sources.push((parameter, Source::Steps));
            let relative_error = estimate.relative_error();
            // A NaN relative error (no estimate to speak of) is flagged too.
            if relative_error.is_nan() || relative_error > POORLY_DETERMINED {
                let kind = WarningKind::PoorlyDetermined { relative_error };
                self.warnings.push(Warning { parameter, kind });
            }
        }
        self
    }
}
