//! The general n-axis Slotine-Li adaptive controller (the manipulator form), of which Eq. 2 is
//! the one-axis case.
//!
//! For `N` coupled joints `q` with rigid-body dynamics `M(q) q'' + C(q, q') q' + g(q) + F(q') = u`
//! whose `P` unknown parameters `a` enter linearly,
//! `Y(q, q', q_r', q_r'') a = M(q) q_r'' + C(q, q') q_r' + g(q) + F(q')`:
//!
//! ```text
//! e = q_d - q,   s = e' + Λ e = q_r' - q',   q_r' = q_d' + Λ e,   q_r'' = q_d'' + Λ e'
//! u  = Y â + K_D s
//! â' = Γ (Yᵀ s) - σ â          (then projected onto [lower, upper] per parameter)
//! ```
//!
//! # Sign convention
//!
//! As in the paper (Eqs. 2-8), the error is `e = q_d - q` and the sliding variable is
//! `s = φ = q_r' - q'`. Slotine and Li's own papers write `ẽ = q - q_d = -e` and
//! `s_SL = q' - q_r' = -s` (so `q_r' = q_d' - Λ ẽ`), and then `u = Y â - K_D s_SL`,
//! `â' = -Γ Yᵀ s_SL`: the same law. The Lyapunov function below is even in `s`, so it reads
//! the same in both conventions.
//!
//! # Stability
//!
//! With `V = ½ sᵀ M s + ½ ãᵀ Γ⁻¹ ã` (`ã = a - â`), an exact regressor and `σ = 0`, the closed
//! loop `M s' + C s = Y ã - K_D s` and the skew-symmetry of `M' - 2C` (Christoffel `C`) give
//! `V' = -sᵀ K_D s`. The one-axis law of the paper has `Y = [x_r'', sgn(x')]` and `a = (m, δ)`.
//! The regressor is supplied by the user through [`Regressor`], from all four signals of
//! [`RegressorSignals`]; [`MassCoulombViscous`] covers the decoupled case, independent axes with
//! mass, Coulomb and viscous friction each.
//!
//! # Projection
//!
//! After each update every estimate is clamped to its `[lower, upper]` (either may be
//! infinite). `Γ` is diagonal, so this clamp is the orthogonal projection onto the box in the
//! metric `ãᵀ Γ⁻¹ ã` (the box and the metric are both axis-aligned, so the nearest point is
//! found coordinate by coordinate). A projection onto a convex set never moves a point further
//! from any point of the set; if the true parameters lie within their bounds, the projection
//! can therefore only lower the adaptation term `½ ãᵀ Γ⁻¹ ã` of `V`, and `V' <= -sᵀ K_D s` still
//! holds, while the estimates stay bounded whatever the disturbance. A parameter with
//! `Γ_i = 0` is frozen and never projected away from its (in-bounds) initial value.
//! A full (non-diagonal) `Γ` would need the projection in its own metric, not a clamp.

use nalgebra::{SMatrix, SVector};

use crate::{
    ConfigError, Measurement, Period, Real, Reference, SignShape, VelocitySource,
    validate::{finite, non_negative, positive},
};

/// The signals a regressor may depend on, all per axis (joint): the measured state `q`, `q'`,
/// and the reference `q_r'`, `q_r''`, so a coupled model can form `M(q) q_r''` and
/// `C(q, q') q_r'`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegressorSignals<T, const N: usize> {
    /// Measured position `x`, m.
    pub position: SVector<T, N>,
    /// Measured velocity `x'`, m/s.
    pub velocity: SVector<T, N>,
    /// Command velocity `x_d'`, m/s.
    pub command_velocity: SVector<T, N>,
    /// Reference velocity `x_r' = x_d' + Λ e`, m/s.
    pub reference_velocity: SVector<T, N>,
    /// Reference acceleration `x_r'' = x_d'' + Λ e'`, m/s².
    pub reference_acceleration: SVector<T, N>,
}

/// The regressor `Y` of a model that is linear in its `P` parameters: `Y a` is the force (or
/// command) the model needs to follow `q_r''`,
/// `Y(q, q', q_r', q_r'') a = M(q) q_r'' + C(q, q') q_r' + g(q) + F(q')`.
///
/// For [`MultiAxisSlotineLi`]'s Lyapunov argument, `C` must be the one for which `M' - 2C` is
/// skew-symmetric (from the Christoffel symbols).
pub trait Regressor<T: Real, const N: usize, const P: usize> {
    /// Evaluates `Y` (an `N x P` matrix). Must not panic or allocate. A regressor that cannot be
    /// evaluated at these signals (e.g. its forward kinematics fail) returns a matrix with a
    /// non-finite entry: the controller then skips the sample, as it does a non-finite input.
    fn regressor(&self, signals: &RegressorSignals<T, N>) -> SMatrix<T, N, P>;
}

/// Independent axes, each with mass, Coulomb and viscous friction: `P = 3 N` parameters ordered
/// `(m_0, F_c0, b_0, m_1, F_c1, b_1, ...)`; axis `i` needs `m_i x_r''_i + F_ci sgn(x'_i) + b_i x'_i`.
///
/// The Coulomb column is the [`SignShape`] of the chosen [`VelocitySource`]: the textbook form is
/// the hard sign of the measured velocity.
///
/// In files: `velocity`, `sign`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassCoulombViscous<T> {
    velocity: VelocitySource,
    sign: SignShape<T>,
}

impl<T: Real> MassCoulombViscous<T> {
    /// The regressor whose Coulomb column is `sign` of `velocity`; rejects an invalid shape.
    pub fn new(velocity: VelocitySource, sign: SignShape<T>) -> Result<Self, ConfigError> {
        Ok(Self { velocity, sign: sign.validate()? })
    }

    /// The velocity the Coulomb column takes the sign of.
    #[must_use]
    pub fn velocity(&self) -> VelocitySource {
        self.velocity
    }

    /// The shape of that sign.
    #[must_use]
    pub fn sign(&self) -> SignShape<T> {
        self.sign
    }
}

impl<T: Real, const N: usize, const P: usize> Regressor<T, N, P> for MassCoulombViscous<T> {
    fn regressor(&self, signals: &RegressorSignals<T, N>) -> SMatrix<T, N, P> {
        const { assert!(P == 3 * N, "MassCoulombViscous needs P = 3 N parameters") };
        let mut y = SMatrix::<T, N, P>::zeros();
        for i in 0..N {
            let velocity = self.velocity.pick(signals.command_velocity[i], signals.velocity[i]);
            let sign = self.sign.sign(velocity);
            y[(i, 3 * i)] = signals.reference_acceleration[i];
            y[(i, 3 * i + 1)] = sign;
            y[(i, 3 * i + 2)] = signals.velocity[i];
        }
        y
    }
}

/// Configuration of [`MultiAxisSlotineLi`]; all gains are diagonal.
///
/// In files: `kd_a_s_per_m` and `lambda_per_s` (arrays of `N`), `gamma` and `initial_estimate`
/// (arrays of `P`, in each parameter's own unit), `projection` (an array of `P`
/// [`Limits`](crate::Limits) tables: `lower[i]` and `upper[i]`, a bound left out infinite),
/// `leakage_per_s`, `dead_zone_m_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiAxisConfig<T, const N: usize, const P: usize> {
    /// `K_D` per axis, the sliding-surface gain, U·s/m, `>= 0`.
    pub kd: SVector<T, N>,
    /// `Λ` per axis, 1/s, `> 0`.
    pub lambda: SVector<T, N>,
    /// Adaptation gain per parameter, `>= 0` (0 freezes that parameter at its initial value).
    pub gamma: SVector<T, P>,
    /// Parameter estimates at start and after a reset; within `[lower, upper]`.
    pub initial_estimate: SVector<T, P>,
    /// Projection lower bound per parameter (may be `-inf`).
    pub lower: SVector<T, P>,
    /// Projection upper bound per parameter (may be `+inf`).
    pub upper: SVector<T, P>,
    /// σ-modification leakage rate, 1/s, `>= 0`.
    pub leakage: T,
    /// Dead zone on `|s|` (Euclidean norm), m/s, `>= 0`.
    pub dead_zone: T,
}

impl<T: Real, const N: usize, const P: usize> MultiAxisConfig<T, N, P> {
    /// Uniform gains, estimates starting at zero, no projection, leakage or dead zone.
    #[must_use]
    pub fn uniform(kd: T, lambda: T, gamma: T) -> Self {
        let inf = T::one() / T::zero();
        Self {
            kd: SVector::repeat(kd),
            lambda: SVector::repeat(lambda),
            gamma: SVector::repeat(gamma),
            initial_estimate: SVector::zeros(),
            lower: SVector::repeat(-inf),
            upper: SVector::repeat(inf),
            leakage: T::zero(),
            dead_zone: T::zero(),
        }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        for (&kd, &lambda) in self.kd.iter().zip(self.lambda.iter()) {
            non_negative("kd", kd)?;
            positive("lambda", lambda)?;
        }
        for i in 0..P {
            non_negative("gamma", self.gamma[i])?;
            finite("initial_estimate", self.initial_estimate[i])?;
            crate::Limits::named("lower", "upper", self.lower[i], self.upper[i])?
                .check_contains("initial_estimate", self.initial_estimate[i])?;
        }
        non_negative("leakage", self.leakage)?;
        non_negative("dead_zone", self.dead_zone)?;
        Ok(self)
    }
}

/// What [`MultiAxisSlotineLi::step`] returns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiAxisOutput<T, const N: usize> {
    /// The command per axis, `Y â + K_D s`.
    pub command: SVector<T, N>,
    /// The model-based part `Y â`.
    pub model: SVector<T, N>,
    /// The feedback part `K_D s`.
    pub feedback: SVector<T, N>,
    /// Whether this sample recovered from an overflow, as [`Output::recovered`] describes: if an
    /// estimate would have become non-finite, all restarted from their initial values; a
    /// command that would have been non-finite was replaced by the previous one.
    ///
    /// [`Output::recovered`]: crate::Output::recovered
    pub recovered: bool,
}

/// The n-axis Slotine-Li adaptive controller with a user-supplied regressor.
///
/// ```
/// use nalgebra::Vector2;
/// use stiction_controllers::{
///     MassCoulombViscous, Measurement, MultiAxisConfig, MultiAxisSlotineLi, Period, Reference,
///     SignShape, VelocitySource,
/// };
/// let regressor = MassCoulombViscous::new(VelocitySource::Command, SignShape::Hard).unwrap();
/// let config = MultiAxisConfig::<f64, 2, 6>::uniform(20.0, 50.0, 10.0);
/// let mut law = MultiAxisSlotineLi::new(config, regressor, Period::new(1e-3).unwrap()).unwrap();
/// let reference = Reference { position: Vector2::new(1e-3, 0.0), velocity: Vector2::new(1e-2, 0.0),
///                             acceleration: Vector2::zeros() };
/// let measured = Measurement { position: Vector2::zeros(), velocity: Vector2::zeros() };
/// let out = law.step(&reference, &measured);
/// assert!(out.command[0] > 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiAxisSlotineLi<T, R, const N: usize, const P: usize> {
    config: MultiAxisConfig<T, N, P>,
    regressor: R,
    period: Period<T>,
    estimate: SVector<T, P>,
    last: Option<MultiAxisOutput<T, N>>,
}

impl<T: Real, R: Regressor<T, N, P>, const N: usize, const P: usize>
    MultiAxisSlotineLi<T, R, N, P>
{
    /// The law for a checked configuration and a regressor, sampled every `period`.
    pub fn new(
        config: MultiAxisConfig<T, N, P>,
        regressor: R,
        period: Period<T>,
    ) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        Ok(Self { config, regressor, period, estimate: config.initial_estimate, last: None })
    }

    /// The period the law was built for.
    #[must_use]
    pub fn period(&self) -> Period<T> {
        self.period
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &MultiAxisConfig<T, N, P> {
        &self.config
    }

    /// The parameter estimates `â`.
    #[must_use]
    pub fn estimate(&self) -> &SVector<T, P> {
        &self.estimate
    }

    /// Back to the initial estimates.
    pub fn reset(&mut self) {
        self.estimate = self.config.initial_estimate;
        self.last = None;
    }

    /// Runs one sample, one period after the previous one. A non-finite input, or a regressor
    /// with a non-finite entry, holds the last output (zero before the first sample) and leaves
    /// the estimates untouched; the latter is reported as [`MultiAxisOutput::recovered`], since
    /// the command it would have given is not finite.
    pub fn step(
        &mut self,
        reference: &Reference<SVector<T, N>>,
        measurement: &Measurement<SVector<T, N>>,
    ) -> MultiAxisOutput<T, N> {
        let finite_inputs = [reference.position, reference.velocity, reference.acceleration]
            .iter()
            .chain([measurement.position, measurement.velocity].iter())
            .all(|v| v.iter().all(|x| x.is_finite()));
        if !finite_inputs {
            return self.held();
        }
        let c = &self.config;
        let error = reference.position - measurement.position;
        let error_rate = reference.velocity - measurement.velocity;
        let s = error_rate + c.lambda.component_mul(&error);
        let signals = RegressorSignals {
            position: measurement.position,
            velocity: measurement.velocity,
            command_velocity: reference.velocity,
            reference_velocity: reference.velocity + c.lambda.component_mul(&error),
            reference_acceleration: reference.acceleration + c.lambda.component_mul(&error_rate),
        };
        let y = self.regressor.regressor(&signals);
        if !y.iter().all(|x| x.is_finite()) {
            return MultiAxisOutput { recovered: true, ..self.held() };
        }
        let mut estimate = self.adapt(&y, &s, self.period.seconds());
        // Estimates that would overflow restart from their initial values (never stay frozen):
        // all of them, as they were fitted together.
        let recovered = !estimate.iter().all(|x| x.is_finite());
        if recovered {
            estimate = c.initial_estimate;
        }
        self.estimate = estimate;
        let model = y * estimate;
        let feedback = c.kd.component_mul(&s);
        let output = MultiAxisOutput { command: model + feedback, model, feedback, recovered };
        if !output.command.iter().all(|x| x.is_finite()) {
            return MultiAxisOutput { recovered: true, ..self.held() };
        }
        self.last = Some(output);
        output
    }

    fn held(&self) -> MultiAxisOutput<T, N> {
        self.last.unwrap_or(MultiAxisOutput {
            command: SVector::zeros(),
            model: SVector::zeros(),
            feedback: SVector::zeros(),
            recovered: false,
        })
    }

    /// `â_k = Π(â_{k-1} + h (Γ Yᵀ s - σ â_{k-1}))`.
    fn adapt(&self, y: &SMatrix<T, N, P>, s: &SVector<T, N>, period: T) -> SVector<T, P> {
        let c = &self.config;
        let driving = if s.norm() > c.dead_zone {
            c.gamma.component_mul(&(y.transpose() * s))
        } else {
            SVector::zeros()
        };
        let mut next = self.estimate + (driving - self.estimate * c.leakage) * period;
        for i in 0..P {
            next[i] = next[i].clamp(c.lower[i], c.upper[i]);
        }
        next
    }
}
