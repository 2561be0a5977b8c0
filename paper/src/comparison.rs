//! The method comparison: every [`Method`] against every friction model under every
//! [`Condition`], on the paper's circle and on a point-to-point move with dwells.
//!
//! Each case is one closed-loop run of the 3-PRPS manipulator with the same controller on all six
//! joints, assembled with the conventions of [`CircleScenario`] (1 kHz control, 8 ms kinematics,
//! the paper's coil with 10 plant sub-steps, a 1 ms velocity filter, the pole-placement gains):
//!
//! - on the circle the figure of merit is the radial error over the measured revolution(s);
//! - on the point-to-point path ([`PointToPoint`]) it is the full tracking error `|p - p_d|` of
//!   the plate's centre over the moves and dwells, after an initial settle at rest.
//!
//! Conditions change the *plant*: friction 50 % above or below the nominal level the compensators
//! assume, or the paper's 5 µm position quantization with 1 µm of noise; apart from them
//! ([`Condition::ALL`]) the `real drive` ([`Condition::RealDrive`]: a current loop, a resonance
//! and cogging, [`DriveConfig::real`]). The designs ([`MethodDesign::paper`]) always assume the
//! nominal friction and an ideal model of the coil.
//!
//! The plant runs the circle's 10 sub-steps per period unless a friction model needs more (the
//! Karnopp band at +50 % friction needs 11).

use nalgebra::Vector3;
use serde::Serialize;
use stiction_kinematics::{ParallelMechanism, ThreePrps, ThreePrpsParams};
use stiction_trajectories::{Sequence, Shape, Trajectory};

use stiction_plants::{DriveConfig, FrictionKind};

use super::{CircleScenario, Method, MethodDesign, constants as paper};
use crate::Error;
use stiction_simulation::Axis;
use stiction_simulation::dynamics::Dynamics;
use stiction_simulation::{ErrorStats, Following, Record, Recording, radial_errors};

/// The path the plate follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PathKind {
    /// The paper's 1.5 mm circle; radial error.
    Circle,
    /// Moves and dwells ([`PointToPoint`]); tracking error.
    PointToPoint,
}

impl PathKind {
    /// Both paths.
    pub const ALL: [Self; 2] = [Self::Circle, Self::PointToPoint];

    /// A short label for tables.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Circle => "circle",
            Self::PointToPoint => "point-to-point",
        }
    }
}

/// What differs from the nominal plant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Condition {
    /// The plant has the nominal friction the compensators assume; ideal sensor.
    Nominal,
    /// Every friction parameter of the plant 50 % above nominal (the presets scale with the
    /// level).
    FrictionHigh,
    /// Every friction parameter 50 % below nominal.
    FrictionLow,
    /// Nominal friction, the paper's 5 µm sensor resolution and 1 µm (standard deviation) of
    /// position noise.
    Sensor,
    /// Nominal friction, ideal sensor, the comparison's drive train
    /// ([`MethodComparison::real_drive`]) in place of the ideal current source and rigid mass;
    /// not in [`ALL`](Self::ALL), so that the comparison's table stays the ideal drive's.
    RealDrive,
}

impl Condition {
    /// Every condition of the comparison's table ([`RealDrive`](Self::RealDrive) has its own).
    pub const ALL: [Self; 4] = [Self::Nominal, Self::FrictionHigh, Self::FrictionLow, Self::Sensor];

    /// A short label for tables.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Nominal => "nominal",
            Self::FrictionHigh => "friction +50%",
            Self::FrictionLow => "friction -50%",
            Self::Sensor => "5 µm + noise",
            Self::RealDrive => "real drive",
        }
    }

    /// The plant's friction level over the nominal one.
    #[must_use]
    pub fn friction_scale(self) -> f64 {
        match self {
            Self::FrictionHigh => 1.5,
            Self::FrictionLow => 0.5,
            Self::Nominal | Self::Sensor | Self::RealDrive => 1.0,
        }
    }
}

/// The point-to-point path: from home, minimum-jerk moves out along +x, across to -x, on a
/// diagonal to +y, across to -y and on a diagonal back to +x, with a dwell after each. Every
/// horizontal joint reverses several times and has to hold still in between, where stiction
/// shows as a standing error.
///
/// Every duration is a multiple of the 8 ms coarse period, so that each move ends on a coarse
/// sample, where the cubic Hermite fine interpolation of the joints reproduces a stop without
/// overshoot; the rounding residue that remains is removed by the methods'
/// [`COMMAND_BAND`](crate::COMMAND_BAND).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointToPoint {
    /// Rest at home before the first move, s; not measured.
    pub settle: f64,
    /// Distance of the outer points from home, m.
    pub span: f64,
    /// Duration of the first move, out from home, s.
    pub first_duration: f64,
    /// Duration of each later move (across, twice the span, or diagonal, `√2` spans), s.
    pub move_duration: f64,
    /// Dwell after each move, s.
    pub dwell: f64,
}

/// Segments of the point-to-point sequence: the settle, then five moves each with its dwell.
const POINT_TO_POINT_SEGMENTS: usize = 11;

impl PointToPoint {
    /// The comparison's path: 1.5 mm out in 0.32 s, then 0.4 s moves, 0.2 s dwells and settle:
    /// 3.12 s in all, peak plate speeds of 8.8 to 14 mm/s (the circle's: 9.4 mm/s).
    #[must_use]
    pub fn paper() -> Self {
        Self {
            settle: 0.2,
            span: paper::CIRCLE_RADIUS,
            first_duration: 0.32,
            move_duration: 0.4,
            dwell: 0.2,
        }
    }

    /// The path of the plate's centre about `home` (m).
    ///
    /// # Errors
    /// A non-positive duration or a non-finite point.
    pub fn path(
        &self,
        home: Vector3<f64>,
    ) -> Result<Sequence<Vector3<f64>, POINT_TO_POINT_SEGMENTS>, Error> {
        let first = Shape::MinimumJerk { duration: self.first_duration };
        let next = Shape::MinimumJerk { duration: self.move_duration };
        let at = |x: f64, y: f64| home + Vector3::new(x, y, 0.0);
        let s = self.span;
        Ok(Sequence::new(home)?
            .dwell(self.settle)?
            .move_to(at(s, 0.0), first)?
            .dwell(self.dwell)?
            .move_to(at(-s, 0.0), next)?
            .dwell(self.dwell)?
            .move_to(at(0.0, s), next)?
            .dwell(self.dwell)?
            .move_to(at(0.0, -s), next)?
            .dwell(self.dwell)?
            .move_to(at(s, 0.0), next)?
            .dwell(self.dwell)?)
    }
}

/// One run of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Case {
    /// The path.
    pub path: PathKind,
    /// The friction model of every joint.
    pub friction: FrictionKind,
    /// The plant's deviation from nominal.
    pub condition: Condition,
    /// The controller of every joint.
    pub method: Method,
}

/// The outcome of one [`Case`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CaseResult {
    /// The case.
    pub case: Case,
    /// Radial error (circle) or tracking error (point-to-point) over the measured interval, m.
    pub error: ErrorStats,
    /// Forward-kinematics evaluations that did not converge (0 in a healthy run).
    pub forward_failures: usize,
    /// How closely the plate followed the path over the measured interval (see
    /// [`Following::verdict`]); not part of the serialized result.
    #[serde(skip)]
    pub following: Following,
}

/// The whole comparison's settings; [`MethodComparison::paper`] gives the defaults.
///
/// ```
/// use stiction_paper::{Case, Condition, Method, MethodComparison, PathKind};
/// use stiction_plants::FrictionKind;
/// let comparison = MethodComparison::paper();
/// assert_eq!(comparison.cases().len(), 256);
/// let case = |method| Case {
///     path: PathKind::Circle,
///     friction: FrictionKind::Coulomb,
///     condition: Condition::Nominal,
///     method,
/// };
/// let pid = comparison.run(&case(Method::Pid))?;
/// let feedforward = comparison.run(&case(Method::FrictionFeedforward))?;
/// // With the exact Coulomb model the feed-forward leaves a tenth of the PID's radial error.
/// assert!(feedforward.error.max < 0.1 * pid.error.max);
/// # Ok::<(), stiction_paper::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MethodComparison {
    /// The circle experiment: its actuator, nominal friction level (its friction's Coulomb
    /// level), timing, sensor seed, bandwidth, filter and [`Dynamics`] apply to both paths (the
    /// friction model and the sensor are set per case).
    pub circle: CircleScenario,
    /// The point-to-point path.
    pub point_to_point: PointToPoint,
    /// Sensor resolution of [`Condition::Sensor`], m.
    pub sensor_resolution: f64,
    /// Sensor noise (standard deviation) of [`Condition::Sensor`], m.
    pub sensor_noise: f64,
    /// The drive train of [`Condition::RealDrive`].
    pub real_drive: DriveConfig<f64>,
    /// Compare on the circle axis's own friction model (scaled by the conditions) instead of
    /// the [`FRICTIONS`](Self::FRICTIONS) presets at its Coulomb level: the comparison of one's
    /// own, e.g. identified, axis.
    pub own_friction: bool,
}

impl MethodComparison {
    /// The friction models compared: Coulomb, the Stribeck map with Karnopp sticking, LuGre and
    /// the generalized Maxwell-slip model.
    pub const FRICTIONS: [FrictionKind; 4] =
        [FrictionKind::Coulomb, FrictionKind::Karnopp, FrictionKind::LuGre, FrictionKind::Gms];

    /// The paper's circle at 0.4 N with its 1 s revolution, one ramp-in, one warm-up and one
    /// measured revolution; [`PointToPoint::paper`]; 5 µm and 1 µm for the sensor condition;
    /// [`DriveConfig::real`] for the real drive.
    #[must_use]
    pub fn paper() -> Self {
        Self {
            circle: CircleScenario::paper(),
            point_to_point: PointToPoint::paper(),
            sensor_resolution: paper::SENSOR_RESOLUTION,
            sensor_noise: 1e-6,
            real_drive: DriveConfig::real(),
            own_friction: false,
        }
    }

    /// The friction models compared on the coupled plant ([`Dynamics::Coupled`]), which takes
    /// static maps only: Coulomb, and the Stribeck map with exact sticking in place of
    /// Karnopp's stick band on it (the plant's contact problem makes sticking exact; a band,
    /// like LuGre's bristle state, is a per-joint approximation of it). LuGre is left out.
    pub const COUPLED_FRICTIONS: [FrictionKind; 2] =
        [FrictionKind::Coulomb, FrictionKind::Stribeck];

    /// The friction models compared: [`FRICTIONS`](Self::FRICTIONS) (on the coupled plant
    /// [`COUPLED_FRICTIONS`](Self::COUPLED_FRICTIONS)), or the circle axis's own.
    #[must_use]
    pub fn frictions(&self) -> Vec<FrictionKind> {
        if self.own_friction {
            return vec![self.circle.axis.friction.kind()];
        }
        match self.circle.dynamics {
            Dynamics::Decoupled => Self::FRICTIONS.to_vec(),
            Dynamics::Coupled => Self::COUPLED_FRICTIONS.to_vec(),
        }
    }

    /// The methods compared: [`Method::ALL`], and on the coupled plant also
    /// [`Method::ManipulatorSlotineLi`], one law of all joints.
    #[must_use]
    pub fn methods(&self) -> Vec<Method> {
        let mut methods = Method::ALL.to_vec();
        if self.circle.dynamics == Dynamics::Coupled {
            methods.push(Method::ManipulatorSlotineLi);
        }
        methods
    }

    /// Every case: paths × friction models × conditions ([`Condition::ALL`]) ×
    /// [`methods`](Self::methods).
    #[must_use]
    pub fn cases(&self) -> Vec<Case> {
        self.cases_under(&Condition::ALL)
    }

    /// The cases under `conditions`, in the order of [`cases`](Self::cases): e.g. the real
    /// drive's table, `cases_under(&[Condition::RealDrive])`.
    #[must_use]
    pub fn cases_under(&self, conditions: &[Condition]) -> Vec<Case> {
        let mut cases = Vec::new();
        let frictions = self.frictions();
        let methods = self.methods();
        for path in PathKind::ALL {
            for &friction in &frictions {
                for &condition in conditions {
                    for &method in &methods {
                        cases.push(Case { path, friction, condition, method });
                    }
                }
            }
        }
        cases
    }

    /// The circle scenario of `case`: its friction kind, the plant's level, the sensor and the
    /// drive train.
    ///
    /// # Errors
    /// An invalid nominal friction level.
    pub fn scenario(&self, case: &Case) -> Result<CircleScenario, Error> {
        let (resolution, noise_std) = match case.condition {
            Condition::Sensor => (self.sensor_resolution, self.sensor_noise),
            _ => (0.0, 0.0),
        };
        let scale = case.condition.friction_scale();
        let circle = if self.own_friction {
            let friction = self.circle.axis.friction.scaled(scale)?;
            CircleScenario { axis: Axis { friction, ..self.circle.axis }, ..self.circle }
        } else {
            self.circle.with_friction(case.friction, self.nominal_coulomb() * scale)?
        };
        let circle = match case.condition {
            Condition::RealDrive => {
                CircleScenario { axis: Axis { drive: self.real_drive, ..circle.axis }, ..circle }
            }
            _ => circle,
        };
        Ok(circle.with_sensor(resolution, noise_std))
    }

    /// The nominal Coulomb level, N: that of the circle's friction.
    #[must_use]
    pub fn nominal_coulomb(&self) -> f64 {
        self.circle.axis.coulomb()
    }

    /// The design of `case`'s controllers: nominal friction of its kind, whatever the plant's,
    /// and the circle's PID gains when it has its own.
    ///
    /// # Errors
    /// An invalid axis, bandwidth or nominal friction level.
    pub fn design(&self, case: &Case) -> Result<MethodDesign, Error> {
        let pole = self.circle.pole_placement()?;
        let nominal = if self.own_friction {
            self.circle.axis.friction
        } else {
            case.friction.build(self.nominal_coulomb())?
        };
        let mut design =
            MethodDesign::paper(&pole, self.circle.axis.actuator.current_limit, &nominal);
        // The circle's own PID gains (a tuned `controller.gains`), as its scenario runs them.
        if let Some(gains) = self.circle.gains {
            design.pid.gains = gains.validate()?;
        }
        Ok(design)
    }

    /// Runs one case with its [`design`](Self::design).
    ///
    /// # Errors
    /// An invalid setting (a negative friction level, a non-positive period, ...) or a path out
    /// of reach.
    pub fn run(&self, case: &Case) -> Result<CaseResult, Error> {
        // The figure of merit is of the plate alone: the joints' series are not kept.
        let record = self.record_keeping(case, &self.design(case)?, Recording::Plate)?;
        Ok(CaseResult {
            case: *case,
            error: self.evaluate(case, &record),
            forward_failures: record.forward_failures,
            following: Following::of_plate(&record.plate, self.measured_from(case)),
        })
    }

    /// Simulates `case` with the controllers of `design` (for studies of the design itself) and
    /// returns the record, of what [`circle`](Self::circle)'s
    /// [`recording`](CircleScenario::recording) asks for (the whole record by default).
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn record(&self, case: &Case, design: &MethodDesign) -> Result<Record, Error> {
        self.record_keeping(case, design, self.circle.recording)
    }

    /// [`record`](Self::record) keeping what `recording` asks for.
    fn record_keeping(
        &self,
        case: &Case,
        design: &MethodDesign,
        recording: Recording,
    ) -> Result<Record, Error> {
        let scenario = CircleScenario { recording, ..self.scenario(case)? };
        let mechanism = CircleScenario::mechanism()?;
        match case.path {
            PathKind::Circle => {
                let path = scenario.circle(&mechanism)?;
                simulate(case.method, design, &scenario, mechanism, path, scenario.duration())
            }
            PathKind::PointToPoint => {
                let path = self.point_to_point.path(mechanism.home().translation.vector)?;
                let duration = path.duration().unwrap_or(0.0);
                simulate(case.method, design, &scenario, mechanism, path, duration)
            }
        }
    }

    /// The figure of merit of `case`'s `record`, m: the radial error over the circle's measured
    /// revolutions, or the tracking error after the point-to-point path's settle.
    #[must_use]
    pub fn evaluate(&self, case: &Case, record: &Record) -> ErrorStats {
        let home = Vector3::new(0.0, 0.0, ThreePrpsParams::<f64>::default().home_height);
        let from = self.measured_from(case);
        match case.path {
            PathKind::Circle => {
                let radial = radial_errors(&record.plate, home, paper::CIRCLE_RADIUS, from);
                ErrorStats::of(radial.iter().map(|s| s.error))
            }
            PathKind::PointToPoint => {
                let measured = record.plate.iter().filter(|s| s.time >= from);
                ErrorStats::of(measured.map(|s| (s.measured - s.reference).norm()))
            }
        }
    }

    /// When the measured interval of `case` starts, s: after the circle's ramp-in and warm-up,
    /// or after the point-to-point path's settle.
    #[must_use]
    pub fn measured_from(&self, case: &Case) -> f64 {
        match case.path {
            PathKind::Circle => self.circle.measure_from(),
            PathKind::PointToPoint => self.point_to_point.settle,
        }
    }
}

/// One closed-loop run of `method` from `design` along `path`, with `scenario`'s plant and sensing.
fn simulate<P>(
    method: Method,
    design: &MethodDesign,
    scenario: &CircleScenario,
    mechanism: ThreePrps<f64>,
    path: P,
    duration: f64,
) -> Result<Record, Error>
where
    P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
{
    if method == Method::ManipulatorSlotineLi {
        scenario.simulate_manipulator(mechanism, path, duration, design)
    } else {
        scenario.simulate_path(mechanism, path, duration, |h| design.build(method, h))
    }
}
