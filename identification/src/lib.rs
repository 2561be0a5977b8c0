//! Friction identification of one servo axis, from the experiment to the configurations:
//!
//! - [`Experiment`]: what to run on a real axis (slow force ramps to breakaway, constant-speed
//!   moves both ways), exported as CSV for the drive to play; [`SumOfSines`], a second
//!   excitation; [`AxisSimulation`], both recorded on the built-in plant so that the workflow
//!   can be tried, and checked against known parameters, without hardware.
//! - [`MeasuredLog`]: a log read from and written to CSV ([`measured_log`] has the format), and
//!   [`Log`], the one borrowed view of a log's columns that [`identify`] reads, with the one
//!   spacing rule both check ([`MAX_SPACING_DEVIATION`]).
//! - [`identify`]: the fits, below.
//!
//! It sits above `stiction-simulation` (it records on the simulated axis) and below the paper:
//! nothing here knows the paper's presets, which the facade `stiction` adds.
//!
//! # The fits
//!
//! From one axis's sampled log (time, position, coil current) and
//! its force constant, the moving mass, the static friction map per direction, the breakaway
//! forces and LuGre's presliding parameters, with standard errors and warnings for what the
//! data do not excite.
//!
//! # Method
//!
//! 1. [Savitzky-Golay](SavitzkyGolay) differentiation of the positions gives velocity and
//!    acceleration at each sample with a full window (zero lag; the first and last `M`
//!    samples are dropped). The force `K_t i` is smoothed by the same window, so that both
//!    sides of the dynamics are seen through one filter.
//! 2. A sample *slides* when every speed in its window exceeds
//!    [`rest_speed`](IdentifyConfig::rest_speed) with one sign: stops and reversals, whose
//!    force jumps no smoothing can follow, are left out. The speeds are the smoothed ones, and
//!    what the unsmoothed readings allow (equal readings of a quantized sensor, each
//!    interval's displacement of a continuous one), which smoothing cannot hide.
//! 3. Linear least squares (SVD) of `K_t i = m a + d F_c,d + F_v,d v` over the samples whose
//!    whole window slides faster than [`sliding_speed`](IdentifyConfig::sliding_speed), per
//!    direction `d`: the mass, Coulomb and viscous friction.
//! 4. Breakaway: each start of motion from rest brackets the breakaway force between the
//!    largest force held at rest and the largest until the slide; presliding: the
//!    force-displacement slope at rest gives `sigma_0`, and a damping ratio `sigma_1`.
//! 5. Nonlinear least squares (Levenberg-Marquardt, the `levenberg-marquardt` crate) of the
//!    Stribeck curve: with step 3 held, the excess force of every sliding sample,
//!    `d (K_t i - m a - d F_c,d - F_v,d v) = (F_s,d - F_c,d) exp(-|v / v_s|^a)`, for `v_s`,
//!    `a`, and `F_s,d` where step 4 found no breakaway (a static map sticks until the force
//!    exceeds `F_s`, so the breakaway measures it; the curve's limit at `v -> 0` would be an
//!    extrapolation). The optimiser works on `ln v_s` and `ln a`. When the readings are fine
//!    enough (their noise on an unsmoothed velocity a tenth of `rest_speed` or less), the curve
//!    is carried through the smoothing: each sample's model is the window's mean of the curve
//!    at the unsmoothed velocities, as its force is the window's mean of the friction, so that
//!    a speed changing within the window (a stick-slip crossing of the region) does not
//!    flatten the curve; noisier readings, whose noise would bias a curve through them, keep
//!    the curve at the smoothed speed. Through the smoothing, a curve that drops is then
//!    refitted together with step 3's mass, Coulomb and viscous terms over every sliding
//!    sample (a slowly decaying curve's tail in the fast samples had gone into Coulomb and
//!    viscous friction); coarser logs keep step 3's terms, which their slow samples would
//!    bias. A static level that comes
//!    out below the Coulomb level is reported ([`WarningKind::NoStiction`]) and set to
//!    Coulomb's; when no direction has stiction, the curve is left undetermined and the map is
//!    Coulomb's ([`Report::friction`]).
//!
//! Standard errors are robust to correlated residuals: the larger of the white-residual
//! `sqrt(diag(s^2 (J^T J)^-1))` and a sandwich estimate whose middle sums the scores `J_t r_t`
//! over blocks of four windows of consecutive samples (a batch-means, time-clustered
//! covariance), since smoothing, feedback and a nearly right model all correlate residuals
//! over many samples. The mass's also carries the timing a log is checked to
//! ([`MAX_SPACING_DEVIATION`] of a period: an offset `tau` between positions and currents is a
//! mass of `F_v tau`, which no residual shows). The curve's are conditional on step 3 where it
//! is held (and carry the held breakaway's: the curve is refitted with each `F_s` one standard
//! error off).
//!
//! The residuals cannot show a bias that is the same in every block, and the coverage suite
//! (`tests/coverage_suite/mod.rs`) found such biases far above those errors: the curve's tail
//! in the fast samples, and what the smoothing window does to a quantized sensor's velocities
//! and accelerations under feedback. Two systematic errors are therefore added in quadrature:
//! where the linear terms are held under the curve, the least-squares image of the fitted
//! curve's tail in the fast samples (its bias on them, with the curve refitted under the terms
//! less it for `v_s`'s and the exponent's), and for every linear term the largest move when the
//! sliding threshold is doubled or the window made half as long again (a systematic error by
//! variation of the method's free choices).
//!
//! The curve's exponent is also fitted held at 1 and at 2, and a quasi-likelihood BIC says
//! which the data prefer, or that they cannot tell ([`ModelChoice`]).
//!
//! # What the data must contain
//!
//! Motion both ways over a range of speeds with accelerations (for the mass); speeds between
//! `rest_speed` and a few Stribeck velocities for `v_s`; rests followed by slow force ramps for
//! the breakaway; a position sensor fine enough to see micrometres of presliding for `sigma_0`.
//! What is missing is a [`Warning`] in the [`Report`], naming the parameter.
//!
//! A caution on the Stribeck region: where the map falls with speed, steady sliding is
//! unstable (the slope of -170 N s/m at 0.7 mm/s of a 0.2 N drop over `v_s = 1 mm/s` on
//! 0.044 kg grows as `exp(3900 t)`), so a sampled position loop there stick-slips and the axis
//! crosses that region within a sample or two. Through a coarse sensor the log then shows the
//! curve's tail only, and the standard errors of `F_s`, `v_s` and `a` say how little that
//! determines them; through a fine one, the crossings, fitted through the smoothing, show the
//! curve.
//!
//! # Example
//!
//! ```
//! use stiction_identification::{identify, IdentifyConfig, Log};
//!
//! // A 0.05 kg axis with 0.3 N Coulomb and 1.5 N s/m viscous friction, driven by a sine of
//! // force through a 0.8 N/A coil, logged at 1 kHz (positions in closed form).
//! let (m, fc, fv, kt) = (0.05, 0.3, 1.5, 0.8);
//! let n = 4000;
//! let time: Vec<f64> = (0..n).map(|k| k as f64 * 1e-3).collect();
//! let velocity = |t: f64| 0.02 * (2.0 * t).sin() + 0.03 * (7.0 * t).cos();
//! let acceleration = |t: f64| 0.04 * (2.0 * t).cos() - 0.21 * (7.0 * t).sin();
//! let position: Vec<f64> = time
//!     .iter()
//!     .map(|&t| -0.01 * (2.0 * t).cos() + 0.03 / 7.0 * (7.0 * t).sin())
//!     .collect();
//! let current: Vec<f64> = time
//!     .iter()
//!     .map(|&t| (m * acceleration(t) + fc * velocity(t).signum() + fv * velocity(t)) / kt)
//!     .collect();
//! let log = Log { time: &time, position: &position, current: &current, velocity: None };
//! let mut config = IdentifyConfig::new(kt);
//! config.current_timing = stiction_identification::CurrentTiming::Sampled;
//! let report = identify(&log, &config).unwrap();
//! assert!((report.mass.value - m).abs() < 1e-3 * m);
//! let coulomb = report.coulomb_config().unwrap();
//! assert!((coulomb.coulomb - fc).abs() < 1e-3 * fc);
//! // No rest periods in this log: no breakaway force, and the report says so.
//! assert!(report.warns("breakaway_positive"));
//! ```

mod breakaway;
mod config;
mod curve;
mod differentiate;
mod error;
mod experiments;
mod linear;
mod log;
pub mod measured_log;
mod output_error;
mod report;
mod stribeck;

pub use config::{CurrentTiming, IdentifyConfig, WINDOW_SPAN};
pub use differentiate::SavitzkyGolay;
pub use error::IdentifyError;
pub use experiments::{
    AxisSimulation, Experiment, ExperimentConfig, ExperimentSample, MAX_SPEEDS, RecordError,
    STIFF_BANDWIDTH, STIFF_PERIOD, STIFF_SUBSTEPS, Segment, SumOfSines, simulated_friction,
};
pub use experiments::{EXCESS_LEVELS, MAX_STEPS, StepExperiment, StepExperimentConfig};
pub use log::{Log, MAX_SPACING_DEVIATION};
pub use measured_log::{LogColumns, LogError, MeasuredLog};
pub use output_error::{StepFit, StepFitConfig, fit_steps, step_runs};
pub use report::{
    CURVE_POINTS, Curve, Curves, Direction, Directions, Estimate, ExponentModel, LinearFit,
    ModelChoice, Report, SampleCounts, Source, Warning, WarningKind, parameter_name,
};
pub use stiction_core::{ConfigError, ErrorKind, Real};

use linear::Point;
use log::Samples;
use rayon::prelude::*;

/// Relative standard error above which an estimate is [`WarningKind::PoorlyDetermined`].
const POORLY_DETERMINED: f64 = 0.1;

/// Relative difference between the directions below which no [`WarningKind::Asymmetric`] is
/// given.
const ASYMMETRY_FLOOR: f64 = 0.01;

/// One differentiated sample of a log as the fit sees it: the velocity and the friction force
/// `K_t i - m a` for a given mass, both through the fit's smoothing.
///
/// ```
/// use stiction_identification::{IdentifyConfig, Log, friction_samples};
///
/// // A 0.05 kg axis pushed at 2 m/s^2 against 0.3 N of friction, moving forward at 10 mm/s
/// // and up: every sample's friction, `K_t i - m a`, is the 0.3 N (1e-9 N: the rounding of the
/// // differentiation, amplified by 1 / T^2).
/// let (m, kt, a, v0) = (0.05, 0.8, 2.0, 0.01);
/// let time: Vec<f64> = (0..200).map(|k| f64::from(k) * 1e-3).collect();
/// let position: Vec<f64> = time.iter().map(|t| v0 * t + a * t * t / 2.0).collect();
/// let current = vec![(m * a + 0.3) / kt; 200];
/// let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// let samples = friction_samples(&log, &IdentifyConfig::new(kt), m)?;
/// assert!(samples.iter().all(|s| s.velocity > v0 && (s.force - 0.3).abs() < 1e-9));
/// # Ok::<(), stiction_identification::IdentifyError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionSample {
    /// Velocity, m/s.
    pub velocity: f64,
    /// Friction force, N (positive opposing positive motion).
    pub force: f64,
}

/// The friction force against velocity in `log` for a moving mass `mass` (kg), as
/// [`identify`] differentiates and smooths it: the points a fitted map should pass through.
///
/// # Errors
/// As [`identify`] for the configuration and the log's form.
pub fn friction_samples(
    log: &Log<'_>,
    config: &IdentifyConfig,
    mass: f64,
) -> Result<Vec<FrictionSample>, IdentifyError> {
    let filter = config.validate(log.time.len())?;
    let samples = Samples::new(log, config, &filter)?;
    Ok((0..samples.len())
        .map(|k| FrictionSample {
            velocity: samples.velocity[k],
            force: samples.smoothed_force[k] - mass * samples.acceleration[k],
        })
        .collect())
}

/// Identifies the axis logged in `log`.
///
/// # Errors
/// [`IdentifyError::Config`] for an invalid `config` (a window longer than the log, a force
/// constant whose forces overflow or vanish, included); the other variants when the log is
/// malformed, too extreme for the fit's arithmetic, or lacks the motion the linear fit needs
/// (see [`IdentifyError`]).
pub fn identify(log: &Log<'_>, config: &IdentifyConfig) -> Result<Report, IdentifyError> {
    let filter = config.validate(log.time.len())?;
    let samples = Samples::new(log, config, &filter)?;
    let speeds = samples.window_speeds(config.rest_speed);
    let point = |k: usize| Point {
        sample: k,
        acceleration: samples.acceleration[k],
        velocity: samples.velocity[k],
        direction: speeds[k].0,
        force: samples.smoothed_force[k],
    };
    let points: Vec<Point> =
        (0..samples.len()).filter(|&k| speeds[k].1 > config.rest_speed).map(point).collect();
    let fast: Vec<Point> =
        (0..samples.len()).filter(|&k| speeds[k].1 > config.sliding_speed).map(point).collect();
    // A direction needs a couple of windows of fast sliding to enter the fit.
    let needed = 2 * config.window;
    let directions: Vec<Direction> = Direction::BOTH
        .into_iter()
        .filter(|&d| fast.iter().filter(|q| q.moves(d)).count() >= needed)
        .collect();
    if directions.is_empty() {
        return Err(IdentifyError::NotEnoughMotion { got: fast.len(), needed });
    }
    let fast: Vec<Point> =
        fast.into_iter().filter(|q| directions.iter().any(|&d| q.moves(d))).collect();
    let points: Vec<Point> =
        points.into_iter().filter(|q| directions.iter().any(|&d| q.moves(d))).collect();
    let block = linear::block_length(config.window, samples.len());
    let timing = MAX_SPACING_DEVIATION * samples.period;
    let (linear, correlation) = linear::fit(&fast, &directions, block, timing)?;
    let shifts = Shifts::of(log, config, &speeds, &fast, &linear, block, timing);
    let slow = points.len() - fast.len();

    let mut warnings = Vec::new();
    let mut report = Report {
        force_constant: config.force_constant,
        period: samples.period,
        mass: linear.mass,
        coulomb: linear.coulomb,
        viscous: linear.viscous,
        stiction: Directions::default(),
        stribeck_velocity: None,
        exponent: None,
        exponent_choice: None,
        breakaway: Directions::default(),
        stiffness: None,
        damping: None,
        curve: Curves::default(),
        rms_residual: linear.rms_residual,
        linear,
        samples: SampleCounts {
            total: log.time.len(),
            differentiated: samples.len(),
            sliding: points.len(),
            fast: fast.len(),
            slow,
            ..SampleCounts::default()
        },
        warnings: Vec::new(),
        sources: Vec::new(),
    };
    let breakaway = breakaway::estimate(&samples, config.rest_speed);
    report.breakaway = breakaway.forces;
    let ln_speed = through_speeds(&samples, config);
    let through = (!ln_speed.is_empty())
        .then_some(stribeck::Through { ln_speed: &ln_speed, kernel: &samples.kernel });
    let mut correlations = vec![correlation];
    let jointly = fit_stribeck(
        &mut report,
        &points,
        &directions,
        config,
        through,
        &mut warnings,
        &mut correlations,
    );
    if !jointly {
        tail_uncertainty(&mut report, &fast, &points, &directions, config, through);
    }
    shifts.widen(&mut report);
    no_stiction(&mut report, &mut warnings);
    let top = Direction::BOTH.map(|d| {
        points.iter().filter(|q| q.moves(d)).map(|q| q.velocity.abs()).fold(0.0, f64::max)
    });
    report.curve = curve::band(&report, &warnings, &correlations, config.rest_speed, top);
    report.samples.rest = breakaway.rest;
    report.samples.breakaways = breakaway.starts;
    report.stiffness = breakaway.stiffness;
    set_damping(&mut report, config.bristle_damping_ratio, &mut warnings);
    excitation_warnings(&report, &samples, &mut warnings);
    report.warnings = warnings;
    Ok(report)
}

/// How far the linear terms move when the fit's two free choices move: the speed above which
/// a sample counts as outside the Stribeck region (doubled), and the smoothing window (half as
/// long again). Neither has a right value, and each moves a bias the residuals cannot show:
/// the threshold a slowly decaying curve's tail left in the fast samples (for `v_s` 5 mm/s and
/// exponent 0.5 a third of the drop at 5 mm/s), the window the smoothing of transients and what
/// a quantized sensor under feedback does to the smoothed velocity and acceleration (their
/// noise shrinks as the window grows, and with it the errors-in-variables bias). Measured over
/// the coverage suite (`tests/coverage_suite/mod.rs`), these biases are a few 1e-4 to 1e-2 of
/// the estimates, while the residuals' errors of a long fine log are a few 1e-5: every reported
/// linear term's standard error carries the larger of the two moves in quadrature, a
/// systematic error by variation of the method.
#[derive(Clone, Copy, Debug, Default)]
struct Shifts {
    mass: f64,
    /// Per direction, in [`Direction::BOTH`]'s order.
    coulomb: [f64; 2],
    viscous: [f64; 2],
}

impl Shifts {
    /// The moves of `linear`, fitted over `fast` of `log` (whose samples' window `speeds` they
    /// are).
    fn of(
        log: &Log<'_>,
        config: &IdentifyConfig,
        speeds: &[(f64, f64)],
        fast: &[Point],
        linear: &LinearFit,
        block: usize,
        timing: f64,
    ) -> Self {
        let mut shifts = Self::default();
        let faster: Vec<Point> = fast
            .iter()
            .filter(|q| speeds[q.sample].1 > 2.0 * config.sliding_speed)
            .copied()
            .collect();
        if let Some(fit) = refit(&faster, config.window, block, timing) {
            shifts.include(&fit, linear);
        }
        let wider = IdentifyConfig { window: (3 * config.window / 2) | 1, ..*config };
        let varied = wider.validate(log.time.len()).and_then(|f| Samples::new(log, &wider, &f));
        if let Ok(other) = varied {
            let speeds = other.window_speeds(config.rest_speed);
            let fast: Vec<Point> = (0..other.len())
                .filter(|&k| speeds[k].1 > config.sliding_speed)
                .map(|k| Point {
                    sample: k,
                    acceleration: other.acceleration[k],
                    velocity: other.velocity[k],
                    direction: speeds[k].0,
                    force: other.smoothed_force[k],
                })
                .collect();
            if let Some(fit) = refit(&fast, wider.window, block, timing) {
                shifts.include(&fit, linear);
            }
        }
        shifts
    }

    /// Takes in the moves of `fit` from `linear`.
    fn include(&mut self, fit: &LinearFit, linear: &LinearFit) {
        let moved = |a: Option<Estimate>, b: Option<Estimate>| match (a, b) {
            (Some(a), Some(b)) => (a.value - b.value).abs(),
            _ => 0.0,
        };
        self.mass = self.mass.max((fit.mass.value - linear.mass.value).abs());
        for (i, d) in Direction::BOTH.into_iter().enumerate() {
            self.coulomb[i] = self.coulomb[i].max(moved(fit.coulomb.get(d), linear.coulomb.get(d)));
            self.viscous[i] = self.viscous[i].max(moved(fit.viscous.get(d), linear.viscous.get(d)));
        }
    }

    /// Adds the moves to the reported linear terms' standard errors.
    fn widen(&self, report: &mut Report) {
        let widen = |e: &mut Estimate, shift: f64| e.std_error = e.std_error.hypot(shift);
        widen(&mut report.mass, self.mass);
        for (i, d) in Direction::BOTH.into_iter().enumerate() {
            for (values, shift) in
                [(&mut report.coulomb, self.coulomb[i]), (&mut report.viscous, self.viscous[i])]
            {
                if let Some(mut e) = values.get(d) {
                    widen(&mut e, shift);
                    values.set(d, e);
                }
            }
        }
    }
}

/// The linear fit over `points` in the directions that have a couple of windows of them, if
/// any has.
fn refit(points: &[Point], window: usize, block: usize, timing: f64) -> Option<LinearFit> {
    let directions: Vec<Direction> = Direction::BOTH
        .into_iter()
        .filter(|&d| points.iter().filter(|q| q.moves(d)).count() >= 2 * window)
        .collect();
    let points: Vec<Point> =
        points.iter().filter(|q| directions.iter().any(|&d| q.moves(d))).copied().collect();
    (!directions.is_empty())
        .then(|| linear::fit(&points, &directions, block, timing).ok().map(|(fit, _)| fit))?
}

/// Step 4: the Stribeck fit, when the Stribeck region has data; returns whether the linear
/// terms were refitted with the curve (the joint fit). `correlations` (the linear fit's) gets
/// the curve's fit's, or becomes the joint fit's alone (for the curve's band).
fn fit_stribeck(
    report: &mut Report,
    points: &[Point],
    directions: &[Direction],
    config: &IdentifyConfig,
    through: Option<stribeck::Through<'_>>,
    warnings: &mut Vec<Warning>,
    correlations: &mut Vec<linear::Correlation>,
) -> bool {
    let stribeck_names = |warnings: &mut Vec<Warning>, kind: WarningKind| {
        let names = directions.iter().map(|&d| parameter_name("stiction", d));
        for parameter in names.chain(["stribeck_velocity", "exponent"]) {
            warnings.push(Warning { parameter, kind });
        }
    };
    let slow = report.samples.slow;
    if slow < 2 * config.window {
        stribeck_names(warnings, WarningKind::NoLowSpeedData { samples: slow });
        return false;
    }
    // Starts for v_s spread over the slow speeds, log-spaced (the fit is least sure of where
    // the curve sits).
    let ratio = config.sliding_speed / config.rest_speed;
    let starts: Vec<f64> =
        (0..5).map(|k| config.rest_speed * ratio.powf(f64::from(k) / 4.0)).collect();
    let block = linear::block_length(config.window, report.samples.differentiated);
    let fit = |held: &Directions| {
        stribeck::fit(points, directions, &report.linear, held, &starts, through, block)
    };
    // The fit and its refits with the breakaway moved (see `with_held_uncertainty`) do not
    // depend on each other: run together, on a log of a million rows they were seconds apart.
    let moved = [-1.0, 1.0].map(|side| moved_breakaway(&report.breakaway, side));
    let (main, refits) = rayon::join(
        || fit(&report.breakaway),
        || moved.par_iter().map(|held| held.as_ref().map(fit)).collect::<Vec<_>>(),
    );
    match main {
        None => stribeck_names(warnings, WarningKind::NotConverged),
        Some(Err(IdentifyError::SingularFit { parameter })) => warnings.push(Warning {
            parameter,
            kind: WarningKind::PoorlyDetermined { relative_error: f64::INFINITY },
        }),
        Some(Err(_)) => stribeck_names(warnings, WarningKind::NotConverged),
        Some(Ok(curve)) => {
            let (v_s, exponent) = with_held_uncertainty(&curve, &refits);
            let timing = MAX_SPACING_DEVIATION * report.period;
            // Jointly only through the smoothing: the slow samples of coarser readings, whose
            // smoothed velocities and accelerations the quantization biases, pulled the mass of
            // a 5 um log 30 % off when they entered the linear terms' fit. And only for a curve
            // that drops: one below the Coulomb level is dropped (`no_stiction`), and fitted
            // jointly it pulled the mass of a contact without stiction 9 % off.
            let drops = directions.iter().all(|&d| {
                let level = |e: &Directions| e.get(d).map_or(0.0, |e| e.value);
                level(&curve.stiction) > level(&report.linear.coulomb)
            });
            let together = through.filter(|_| drops).and_then(|through| {
                stribeck::joint(
                    points,
                    directions,
                    &report.linear,
                    &curve,
                    &report.breakaway,
                    through,
                    block,
                    timing,
                )
            });
            // The joint errors, widened by what holding the breakaway adds to the curve's
            // (the shift of refitting with it one standard error off).
            let widen = |joint: Estimate, held: Estimate, conditional: Estimate| {
                let extra = (held.std_error.powi(2) - conditional.std_error.powi(2)).max(0.0);
                Estimate { std_error: joint.std_error.hypot(extra.sqrt()), ..joint }
            };
            // The exponent's model choice, on the curve and linear terms reported (the joint
            // ones held give the joint fit's residuals).
            let (chosen_linear, chosen_curve, jointly) = match &together {
                Some(Ok((linear, joint))) => (linear, joint, true),
                _ => (&report.linear, &curve, false),
            };
            report.exponent_choice = stribeck::choose_exponent(
                points,
                directions,
                chosen_linear,
                &report.breakaway,
                through,
                block,
                chosen_curve,
                jointly,
                exponent.relative_error(),
            );
            match together {
                Some(Ok((linear, joint))) => {
                    report.mass = linear.mass;
                    report.coulomb = linear.coulomb;
                    report.viscous = linear.viscous;
                    report.stiction = joint.stiction;
                    report.stribeck_velocity =
                        Some(widen(joint.stribeck_velocity, v_s, curve.stribeck_velocity));
                    report.exponent = Some(widen(joint.exponent, exponent, curve.exponent));
                    report.rms_residual = joint.rms_residual;
                    *correlations = vec![joint.correlation];
                    return true;
                }
                _ => {
                    report.stiction = curve.stiction;
                    report.stribeck_velocity = Some(v_s);
                    report.exponent = Some(exponent);
                    report.rms_residual = curve.rms_residual;
                    correlations.push(curve.correlation);
                }
            }
        }
    }
    false
}

/// What the curve's tail in the `fast` samples does to the linear terms held under it (when
/// they were not refitted with the curve): the least-squares fit of the tail
/// `d (F_s,d - F_c,d) exp(-|v / v_s|^a)` at those samples on the linear regressors is the bias
/// it leaves in them, and none of their residuals shows it (with two speeds per direction above
/// `sliding_speed`, as a short experiment has, the linear terms take up any tail exactly). The
/// tail is taken at the fitted curve and at its slowest decay within a standard error (`v_s`
/// up, the exponent down: the curve fitted under biased linear terms is itself too steep), the
/// larger bias of each term added in quadrature to its standard error. The curve is then
/// refitted under the linear terms less that bias, and its move added to `v_s`'s and the
/// exponent's errors.
fn tail_uncertainty(
    report: &mut Report,
    fast: &[Point],
    points: &[Point],
    directions: &[Direction],
    config: &IdentifyConfig,
    through: Option<stribeck::Through<'_>>,
) {
    let (Some(v_s), Some(exponent)) = (report.stribeck_velocity, report.exponent) else { return };
    let drop = |d: Direction| {
        let level = |e: &Directions| e.get(d).map_or(0.0, |e| e.value);
        (level(&report.stiction) - level(&report.linear.coulomb)).max(0.0)
    };
    let tail = |v_s: f64, a: f64| -> Option<Vec<f64>> {
        let values: Vec<f64> = fast
            .iter()
            .map(|q| {
                let d = if q.direction > 0.0 { Direction::Positive } else { Direction::Negative };
                q.direction * drop(d) * (-(q.velocity.abs() / v_s).powf(a)).exp()
            })
            .collect();
        linear::project(fast, directions, &values)
    };
    let slowest = (v_s.value + v_s.std_error, (exponent.value - exponent.std_error).max(0.1));
    let (Some(at_fit), Some(at_slowest)) =
        (tail(v_s.value, exponent.value), tail(slowest.0, slowest.1))
    else {
        return;
    };
    let bias: Vec<f64> =
        at_fit.iter().zip(&at_slowest).map(|(a, b)| a.abs().max(b.abs())).collect();
    let widen = |e: Estimate, b: f64| Estimate { std_error: e.std_error.hypot(b), ..e };
    let mut corrected = report.linear;
    report.mass = widen(report.mass, bias[0]);
    corrected.mass.value -= at_fit[0];
    for (i, &d) in directions.iter().enumerate() {
        for (reported, held, k) in [
            (&mut report.coulomb, &mut corrected.coulomb, 1 + 2 * i),
            (&mut report.viscous, &mut corrected.viscous, 2 + 2 * i),
        ] {
            if let (Some(e), Some(h)) = (reported.get(d), held.get(d)) {
                reported.set(d, widen(e, bias[k]));
                held.set(d, Estimate { value: h.value - at_fit[k], ..h });
            }
        }
    }
    let block = linear::block_length(config.window, report.samples.differentiated);
    let refit = stribeck::fit(
        points,
        directions,
        &corrected,
        &report.breakaway,
        &[v_s.value],
        through,
        block,
    );
    if let Some(Ok(moved)) = refit {
        let shift = |e: Estimate, m: Estimate| Estimate {
            std_error: e.std_error.hypot(m.value - e.value),
            ..e
        };
        report.stribeck_velocity = Some(shift(v_s, moved.stribeck_velocity));
        report.exponent = Some(shift(exponent, moved.exponent));
    }
}

/// The logarithms of the unsmoothed speeds for the curve's fit through the smoothing
/// ([`stribeck::Through`]), when the readings are fine enough ([`Samples::fine`]); empty when
/// not: noisier logs keep the curve at the smoothed speed.
fn through_speeds(samples: &Samples, config: &IdentifyConfig) -> Vec<f64> {
    if samples.fine(config.rest_speed) {
        samples.raw_velocity.iter().map(|v| v.abs().ln()).collect()
    } else {
        Vec::new()
    }
}

/// Sets each direction's static level (the curve's `F_s`, or else the breakaway force) that
/// came out below its Coulomb level to Coulomb's, with a [`WarningKind::NoStiction`]: the data
/// show no stiction that way, and a static map cannot hold less than it slides at. When no
/// direction is left above Coulomb friction, the curve's `v_s` and exponent describe no drop and
/// are dropped (the residual is then the linear fit's). Why report rather than fail: the mass,
/// Coulomb and viscous friction of such a log are as good as any (a Coulomb-only axis, or a
/// breakaway measured a hair below the Coulomb level).
fn no_stiction(report: &mut Report, warnings: &mut Vec<Warning>) {
    let (mut levels, mut below, mut above) = (Directions::default(), Directions::default(), false);
    for d in Direction::BOTH {
        let Some(level) = report.stiction.get(d).or(report.breakaway.get(d)) else { continue };
        match report.coulomb.get(d) {
            Some(coulomb) if level.value < coulomb.value => {
                let std_error = level.std_error.hypot(coulomb.std_error);
                let difference = level.value - coulomb.value;
                below.set(d, Estimate { value: difference, std_error });
                levels.set(d, Estimate { value: coulomb.value, std_error });
                let kind = WarningKind::NoStiction { difference, std_error };
                warnings.push(Warning { parameter: parameter_name("stiction", d), kind });
            }
            coulomb => {
                above |= coulomb.is_some();
                levels.set(d, level);
            }
        }
    }
    let Some(mean) = below.mean() else { return };
    report.stiction = levels;
    if above {
        return;
    }
    if report.stribeck_velocity.take().is_some() {
        report.rms_residual = report.linear.rms_residual;
    }
    report.exponent = None;
    report.exponent_choice = None;
    let kind = WarningKind::NoStiction { difference: mean.value, std_error: mean.std_error };
    for parameter in ["stribeck_velocity", "exponent"] {
        warnings.push(Warning { parameter, kind });
    }
}

/// The curve's `v_s` and exponent with the uncertainty of the breakaway forces they were fitted
/// under added: the fit's own standard errors are conditional on the held `F_s`, which moves
/// them far more than the sliding samples' scatter when those are clean. Each direction's
/// breakaway is moved by its standard error both ways (all together, the worst case for a
/// shared curve, [`moved_breakaway`]), the curve refitted (`refits`, `None` without a
/// breakaway), and the larger change of each parameter added in quadrature; a refit that fails
/// leaves the conditional error.
fn with_held_uncertainty(
    curve: &stribeck::StribeckFit,
    refits: &[Option<Option<Result<stribeck::StribeckFit, IdentifyError>>>],
) -> (Estimate, Estimate) {
    let (mut v_s, mut exponent) = (curve.stribeck_velocity, curve.exponent);
    for refit in refits {
        let Some(refit) = refit else {
            return (v_s, exponent);
        };
        let Some(Ok(moved)) = refit else { continue };
        let widen = |e: &mut Estimate, conditional: Estimate, moved: Estimate| {
            let shift = moved.value - e.value;
            e.std_error = e.std_error.max(conditional.std_error.hypot(shift));
        };
        widen(&mut v_s, curve.stribeck_velocity, moved.stribeck_velocity);
        widen(&mut exponent, curve.exponent, moved.exponent);
    }
    (v_s, exponent)
}

/// Every direction's breakaway force moved by `side` (-1 or 1) standard errors, or `None`
/// without a breakaway force (nothing held to move).
fn moved_breakaway(breakaway: &Directions, side: f64) -> Option<Directions> {
    let mut held = Directions::default();
    for d in Direction::BOTH {
        if let Some(e) = breakaway.get(d) {
            held.set(d, Estimate { value: e.value + side * e.std_error, ..e });
        }
    }
    (held != *breakaway).then_some(held)
}

/// LuGre's `sigma_1 = 2 zeta sqrt(sigma_0 m) - F_v` (see [`Report::damping`]).
fn set_damping(report: &mut Report, zeta: f64, warnings: &mut Vec<Warning>) {
    let Some(stiffness) = report.stiffness else { return };
    let viscous = report.viscous.mean().map_or(0.0, |e| e.value);
    let value = 2.0 * zeta * (stiffness.value * report.mass.value).sqrt() - viscous;
    if value < 0.0 {
        warnings.push(Warning { parameter: "damping", kind: WarningKind::Clamped { value } });
    }
    report.damping = Some(value.max(0.0));
}

/// The warnings for missing directions, rests and presliding, poorly determined estimates
/// and asymmetry.
fn excitation_warnings(report: &Report, samples: &Samples, warnings: &mut Vec<Warning>) {
    let mut push = |parameter, kind| warnings.push(Warning { parameter, kind });
    let per_direction = [
        ("coulomb", &report.coulomb),
        ("viscous", &report.viscous),
        ("stiction", &report.stiction),
        ("breakaway", &report.breakaway),
    ];
    for d in Direction::BOTH {
        if report.coulomb.get(d).is_none() {
            for name in ["coulomb", "viscous", "stiction"] {
                push(parameter_name(name, d), WarningKind::OneDirection);
            }
        }
        if report.breakaway.get(d).is_none() {
            push(parameter_name("breakaway", d), WarningKind::NoRestPeriods);
        }
    }
    if report.stiffness.is_none() {
        for name in ["stiffness", "damping"] {
            push(name, WarningKind::NoPresliding { resolution: samples.resolution });
        }
    }
    let mut estimates = vec![("mass", Some(report.mass))];
    for (name, values) in per_direction {
        estimates.extend(Direction::BOTH.map(|d| (parameter_name(name, d), values.get(d))));
    }
    estimates.extend([
        ("stribeck_velocity", report.stribeck_velocity),
        ("exponent", report.exponent),
        ("stiffness", report.stiffness),
    ]);
    for (name, estimate) in estimates {
        if let Some(e) = estimate {
            let relative_error = e.relative_error();
            if relative_error.is_nan() || relative_error > POORLY_DETERMINED {
                push(name, WarningKind::PoorlyDetermined { relative_error });
            }
        }
    }
    for (name, values) in per_direction {
        if let (Some(p), Some(n)) = (values.positive, values.negative) {
            let (difference, std_error) = (p.value - n.value, p.std_error.hypot(n.std_error));
            // Differences below 1 % of the level are no reason to keep the directions apart,
            // however well determined (a noise-free log's standard errors are tiny).
            let level = 0.5 * (p.value.abs() + n.value.abs());
            if difference.abs() > (2.0 * std_error).max(ASYMMETRY_FLOOR * level) {
                push(name, WarningKind::Asymmetric { difference, std_error });
            }
        }
    }
}
