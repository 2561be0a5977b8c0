//! The runs of a request, laid out for the page: the error table as the examples print it, the
//! series of the plots, the friction map and the tuned `axis.toml`.

use serde::Serialize;
use stiction::paper::CircleRun;
use stiction::plants::{FrictionModel, StribeckConfig};
use stiction::simulation::{ErrorStats, Following};
use stiction::{Method, Setup, paper};

use crate::options::{PageError, Path, Request};

/// Everything the page shows for one request.
#[derive(Debug, Clone, Serialize)]
pub struct Response {
    /// The path run.
    pub path: Path,
    /// The gains of the PID and the reversed integral: K_P (A/m), K_I (A/(m s)), K_D (A s/m).
    pub gains: [f64; 3],
    /// The gain design's warnings (a bandwidth beyond a twentieth of the sample rate, ...).
    pub warnings: Vec<String>,
    /// The table's column headings, as the example prints them.
    pub columns: Vec<&'static str>,
    /// One row per method.
    pub rows: Vec<RunRow>,
    /// `ratio PID / reversed` of the maximum and rms radial errors, as the `circle` example
    /// prints it, when both ran on the circle.
    pub ratio: Option<[String; 2]>,
    /// The circle's radial error against angle per method: `x` in degrees, `y` in m.
    pub radial: Vec<Series>,
    /// Where the joints reverse around the circle, every this many degrees from 0 (the paper's
    /// 60 degrees: three horizontal joints, each reversing twice per revolution).
    pub reversal_spacing_deg: f64,
    /// The tracking error against time per method (the first joint's on the circle): `x` in s,
    /// `y` in m, over the measured stretch.
    pub error: Vec<Series>,
    /// The command current against time per method, the same samples: `y` in A.
    pub current: Vec<Series>,
    /// The axis's friction in steady sliding against velocity: `x` in m/s, `y` in N.
    pub friction_map: Series,
    /// The friction force the plant applied against the velocity, per method (the first joint's
    /// on the circle), over the measured stretch: `x` in m/s, `y` in N.
    pub friction_seen: Vec<Series>,
    /// The settings run, as a complete, commented `axis.toml` (what the page downloads).
    pub toml: String,
    /// The settings run, as the page's fields.
    pub options: crate::Options,
}

/// One method's row of the error table.
#[derive(Debug, Clone, Serialize)]
pub struct RunRow {
    /// The method's key.
    pub method: Method,
    /// The method as the example's table names it.
    pub label: String,
    /// The cells, in mm with the example's four decimals.
    pub cells: Vec<String>,
    /// Why the run did not follow its path (its errors then mean nothing), if it did not.
    pub not_followed: Option<String>,
}

/// A named curve.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Series {
    /// The legend's name.
    pub label: String,
    /// The abscissae.
    pub x: Vec<f64>,
    /// The ordinates.
    pub y: Vec<f64>,
}

impl Series {
    fn of(label: impl Into<String>, points: impl Iterator<Item = (f64, f64)>) -> Self {
        let (x, y) = points.unzip();
        Self { label: label.into(), x, y }
    }
}

/// Runs `request`.
///
/// # Errors
/// An option, the file or a run's configuration the library refuses, under its field.
pub(crate) fn respond(request: &Request) -> Result<Response, PageError> {
    let setup = request.setup()?;
    let methods = request.methods()?;
    let explain = |e: stiction::paper::Error| PageError::of(&e, request.path, &request.options);
    let explain_run =
        |e: stiction::simulation::Error| PageError::of(&e, request.path, &request.options);
    let scenario = setup.circle_scenario();
    let design = scenario.design().map_err(explain)?;
    let warnings = scenario
        .pole_placement()
        .map_err(explain)?
        .warnings(Some(scenario.velocity_filter))
        .iter()
        .map(ToString::to_string)
        .collect();
    let mut response = Response {
        path: request.path,
        gains: [design.pid.gains.kp, design.pid.gains.ki, design.pid.gains.kd],
        warnings,
        columns: Vec::new(),
        rows: Vec::new(),
        ratio: None,
        radial: Vec::new(),
        reversal_spacing_deg: paper::reported::PEAK_SPACING_DEG,
        error: Vec::new(),
        current: Vec::new(),
        friction_map: Series::default(),
        friction_seen: Vec::new(),
        toml: setup.to_commented_toml(),
        options: crate::Options::of(&setup),
    };
    if request.path == Path::Circle {
        let runs = methods
            .iter()
            .map(|&m| scenario.run_with_design(m, &design))
            .collect::<Result<Vec<_>, _>>()
            .map_err(explain)?;
        circle(&mut response, &runs, scenario.measure_from());
    } else {
        let from = setup.path.duration / 2.0;
        for &method in &methods {
            let record = setup
                .run_axis(design.build(method, setup.actuator.period).map_err(explain)?)
                .map_err(explain_run)?;
            let label = method.label();
            response.rows.push(row(
                method,
                label,
                &[record.tracking(from)],
                &record.following(from),
            ));
            let measured = || record.samples.iter().filter(|s| s.time >= from);
            response.error.push(Series::of(label, measured().map(|s| (s.time, s.error()))));
            response.current.push(Series::of(label, measured().map(|s| (s.time, s.current))));
            response
                .friction_seen
                .push(Series::of(label, measured().map(|s| (s.velocity, s.friction))));
        }
        response.columns = vec!["method", "max mm", "rms mm"];
    }
    response.friction_map = friction_map(&setup, &response.friction_seen)?;
    Ok(response)
}

/// The circle's rows and series, as the `circle` example prints and plots them.
fn circle(response: &mut Response, runs: &[CircleRun], from: f64) {
    response.columns =
        vec!["controller", "max radial mm", "rms radial mm", "max tracking mm", "rms tracking mm"];
    for run in runs {
        let label = run.method.label();
        response.rows.push(row(run.method, label, &[run.radial, run.tracking], &run.following));
        let mut radial: Vec<_> = run.radial_errors.iter().map(|s| (s.angle_deg, s.error)).collect();
        // Sorted by angle, so that the line goes round the circle once.
        radial.sort_by(|a, b| a.0.total_cmp(&b.0));
        let name = run.method.label();
        response.radial.push(Series::of(name, radial.into_iter()));
        let record = &run.record;
        let ticks = || (0..record.time.len()).filter(move |&i| record.time[i] >= from);
        let joint = |series: &[[f64; 6]], i: usize| series.get(i).map_or(f64::NAN, |s| s[0]);
        let error = ticks().map(|i| {
            (record.time[i], joint(&record.joint_reference, i) - joint(&record.joint_measured, i))
        });
        response.error.push(Series::of(name, error));
        let current = ticks().map(|i| (record.time[i], joint(&record.joint_command, i)));
        response.current.push(Series::of(name, current));
        let friction =
            ticks().map(|i| (joint(&record.joint_velocity, i), joint(&record.joint_friction, i)));
        response.friction_seen.push(Series::of(name, friction));
    }
    let pid = runs.iter().find(|r| r.method == Method::Pid);
    let reversed = runs.iter().find(|r| r.method == Method::ReversedIntegral);
    if let (Some(pid), Some(reversed)) = (pid, reversed) {
        let max = pid.radial.max / reversed.radial.max;
        let rms = pid.radial.rms / reversed.radial.rms;
        response.ratio = Some([format!("{max:.2}"), format!("{rms:.2}")]);
    }
}

/// A row: each statistic's maximum and rms in mm, as the examples print them.
fn row(method: Method, label: &str, stats: &[ErrorStats], following: &Following) -> RunRow {
    let cells =
        stats.iter().flat_map(|s| [s.max, s.rms]).map(|x| format!("{:.4}", x * 1e3)).collect();
    RunRow {
        method,
        label: label.to_owned(),
        cells,
        not_followed: following.verdict().err().map(|why| why.to_string()),
    }
}

/// The axis's friction in steady sliding (the model's own Stribeck map of it) over the
/// velocities the runs reached, each direction from a hundredth of the largest: a map is
/// discontinuous at rest.
fn friction_map(setup: &Setup, seen: &[Series]) -> Result<Series, PageError> {
    let s = setup.friction.steady_state();
    let map = StribeckConfig {
        coulomb: s.coulomb,
        stiction: s.stiction,
        stribeck_velocity: s.stribeck_velocity,
        exponent: s.exponent,
        viscous: s.viscous,
    }
    .build()
    .map_err(|e| PageError::new(crate::Field::File, e.to_string()))?;
    let fastest = seen.iter().flat_map(|s| &s.x).fold(0.0_f64, |m, v| m.max(v.abs()));
    let top = if fastest > 0.0 { fastest } else { 10.0 * s.stribeck_velocity };
    let velocities = (-200..=200).filter(|&k| k != 0).map(|k| top * f64::from(k) / 200.0);
    Ok(Series::of("steady-state map", velocities.map(|v| (v, map.force(v, 0.0)))))
}
