//! The industrial PID, and its reversed-integral variant (Eqs. 11-16).

use crate::{
    ConfigError, DirectionLatch, Law, Limits, Measurement, Output, Period, Real, Reference, Terms,
    VelocitySource,
    signal::{all_finite, all_finite_or},
    validate::{derived, non_negative, unit_interval},
};

/// Where the derivative term gets its rate from.
///
/// In files: `"differenced"` or `"velocities"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum DerivativeSource {
    /// Backward difference of the weighted error `c x_d - x` between samples (classic PID). The
    /// first sample after a reset contributes no derivative, so there is no kick.
    #[default]
    Differenced,
    /// The supplied velocities: `c x_d' - x'`. Use this when the reference carries its velocity
    /// and the drive measures or estimates velocity (as in the paper's `K_D e'`).
    Velocities,
}

/// How the integrator is kept from winding up while the output is limited.
///
/// In files: `"none"`, `"clamping"` or `{ back-calculation = { tracking_gain_per_s = ... } }`
/// (checked by [`PidConfig::validate`]; externally tagged, which needs no allocator).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case", deny_unknown_fields))]
pub enum AntiWindup<T> {
    /// None beyond the integrator limits.
    None,
    /// Conditional integration: while the output is limited, the integrator does not integrate
    /// errors that would push it further into the limit. The default.
    Clamping,
    /// Back-calculation: while the output is limited, the integrator tracks the value that would
    /// just reach the limit, `I' = K_b (u_limited - u_unlimited)`.
    ///
    /// Discretised exactly for the other terms held over the period: the integrator moves
    /// towards that value by the fraction `1 - exp(-K_b h)` of the excess, which is `K_b h` to
    /// first order (the textbook explicit update `I -= K_b h excess`) but never overshoots. The
    /// explicit update overshoots the limit once `K_b h > 1` and diverges once `K_b h > 2` (3000
    /// 1/s at 1 kHz already does); the exact one is stable for every `K_b >= 0` and keeps `K_b`'s
    /// meaning (a tracking time constant `1 / K_b`) independent of the sample time, where the
    /// implicit `K_b h / (1 + K_b h)` would slow the tracking as `h` grows. A very large `K_b`
    /// snaps the integrator to the limit in one sample.
    BackCalculation {
        /// Tracking gain `K_b`, 1/s, finite and `>= 0`; a common choice is `1 / sqrt(T_i T_d)` or
        /// `K_I / K_P`.
        #[cfg_attr(feature = "serde", serde(rename = "tracking_gain_per_s"))]
        tracking_gain: T,
    },
}

/// Whether the controller computes its own output or follows a given one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mode<T> {
    /// The control law drives the output.
    Automatic,
    /// The output is this value (clamped to the output limits) and the integrator tracks it, so
    /// that returning to [`Mode::Automatic`] does not bump the output (unless the integrator
    /// limits keep it from tracking; the reported terms then do not add up to the command). Update the value every
    /// sample to track an external signal (for example the actuator's actual current).
    Manual(T),
}

/// What the integrator does at a reversal of the direction of motion.
pub trait IntegratorReversal<T: Real>: Copy + core::fmt::Debug {
    /// Feeds one sample; `true` when the integrator must change sign now.
    fn update(&mut self, reference: &Reference<T>, measurement: &Measurement<T>) -> bool;
    /// Back to the state after construction.
    fn reset(&mut self);
    /// Whether this integrator never reverses. Such a PID, in a plain configuration, is the
    /// textbook law and takes a path of its own (one finiteness test, no limits, weights or
    /// filter to apply); a reversing one always takes the general step, which keeps a
    /// [`ReversedPid`]'s code on a microcontroller to one copy of the law. A constant, so the
    /// path is compiled out where it is not taken.
    const NEVER_REVERSES: bool = false;
}

/// The conventional integrator: it never reverses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NeverReverse;

impl<T: Real> IntegratorReversal<T> for NeverReverse {
    #[inline]
    fn update(&mut self, _: &Reference<T>, _: &Measurement<T>) -> bool {
        false
    }
    fn reset(&mut self) {}
    const NEVER_REVERSES: bool = true;
}

impl<T: Real> IntegratorReversal<T> for DirectionLatch<T> {
    #[inline]
    fn update(&mut self, reference: &Reference<T>, measurement: &Measurement<T>) -> bool {
        DirectionLatch::update(self, reference, measurement)
    }
    fn reset(&mut self) {
        DirectionLatch::reset(self);
    }
}

/// Proportional, integral and derivative gains of the parallel form.
///
/// Units, for a position loop whose command is in `U` (A for a current-driven actuator, N for a
/// force): `kp` in U/m, `ki` in U/(m·s), `kd` in U·s/m.
///
/// In files: `kp_a_per_m`, `ki_a_per_m_s`, `kd_a_s_per_m` (the command unit written `a`, see
/// `stiction_core::files`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains<T> {
    /// Proportional gain `K_P`, U/m.
    pub kp: T,
    /// Integral gain `K_I`, U/(m·s).
    pub ki: T,
    /// Derivative gain `K_D`, U·s/m.
    pub kd: T,
}

impl<T: Real> Gains<T> {
    /// Checks that each gain is finite and non-negative.
    pub fn validate(self) -> Result<Self, ConfigError> {
        non_negative("kp", self.kp)?;
        non_negative("ki", self.ki)?;
        non_negative("kd", self.kd)?;
        Ok(self)
    }

    /// The gains of the paper's practical law, Eq. 16, from the adaptive law's parameters.
    ///
    /// Eq. 10 maps the Slotine-Li law onto `K_P = K_D Λ` and `K_I = Γ Λ`; Eq. 16 then replaces the
    /// reversed integral of `e'` by its proportional effect `Γ e`, giving
    /// `kp = K_D Λ + Γ`, `ki = Γ Λ`, `kd = K_D`. Use with a [`ReversedPid`].
    ///
    /// `kd` is `K_D` (U·s/m), `lambda` is `Λ` (1/s), `gamma` is `Γ` (U/m).
    #[must_use]
    pub fn from_adaptive(kd: T, lambda: T, gamma: T) -> Self {
        Self { kp: kd * lambda + gamma, ki: gamma * lambda, kd }
    }
}

/// Everything that configures a [`Pid`] or [`ReversedPid`]; checked once by their constructors.
///
/// Start from [`PidConfig::new`] and override what you need:
///
/// ```
/// use stiction_controllers::{AntiWindup, DerivativeSource, Limits, PidConfig};
/// let config = PidConfig {
///     derivative_source: DerivativeSource::Velocities,
///     derivative_filter: 0.5e-3,                       // s
///     output_limits: Limits::new(-2.0, 2.0).unwrap(),  // A
///     anti_windup: AntiWindup::BackCalculation { tracking_gain: 200.0 },
///     ..PidConfig::new(2000.0, 2.0e5, 20.0)            // A/m, A/(m s), A s/m
/// };
/// ```
///
/// In files: `gains` (a [`Gains`] table), `proportional_weight`, `derivative_weight`,
/// `derivative_source`, `derivative_filter_s`, `velocity_feedforward_a_s_per_m`,
/// `acceleration_feedforward_a_s2_per_m`, `output_limits_a`, `integrator_limits_a` (each a
/// [`Limits`] table) and `anti_windup`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PidConfig<T> {
    /// The gains.
    pub gains: Gains<T>,
    /// Setpoint weight `b` of the proportional term, in `[0, 1]` (1: on error, 0: on measurement).
    pub proportional_weight: T,
    /// Setpoint weight `c` of the derivative term, in `[0, 1]` (1: derivative on error, 0:
    /// derivative on measurement, which avoids a kick on setpoint steps).
    pub derivative_weight: T,
    /// Where the derivative's rate comes from.
    pub derivative_source: DerivativeSource,
    /// Time constant `T_f` of the derivative's first-order low-pass filter, s, `>= 0` (0: none).
    pub derivative_filter: T,
    /// Velocity feed-forward gain `K_V`, U·s/m, `>= 0`.
    pub velocity_feedforward: T,
    /// Acceleration feed-forward gain `K_A`, U·s²/m, `>= 0` (the moving mass over the force
    /// constant, `m / K_t`, for a current-driven axis).
    pub acceleration_feedforward: T,
    /// Limits of the command, U (may be asymmetric).
    pub output_limits: Limits<T>,
    /// Limits of the integral term, U.
    pub integrator_limits: Limits<T>,
    /// Anti-windup while the output is limited.
    pub anti_windup: AntiWindup<T>,
}

impl<T: Real> PidConfig<T> {
    /// A parallel-form PID with these gains (U/m, U/(m·s), U·s/m), error-driven P and D,
    /// differenced unfiltered derivative, no feed-forward, no limits, and clamping anti-windup.
    #[must_use]
    pub fn new(kp: T, ki: T, kd: T) -> Self {
        Self {
            gains: Gains { kp, ki, kd },
            proportional_weight: T::one(),
            derivative_weight: T::one(),
            derivative_source: DerivativeSource::Differenced,
            derivative_filter: T::zero(),
            velocity_feedforward: T::zero(),
            acceleration_feedforward: T::zero(),
            output_limits: Limits::unbounded(),
            integrator_limits: Limits::unbounded(),
            anti_windup: AntiWindup::Clamping,
        }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        self.gains.validate()?;
        unit_interval("proportional_weight", self.proportional_weight)?;
        unit_interval("derivative_weight", self.derivative_weight)?;
        non_negative("derivative_filter", self.derivative_filter)?;
        non_negative("velocity_feedforward", self.velocity_feedforward)?;
        non_negative("acceleration_feedforward", self.acceleration_feedforward)?;
        if let AntiWindup::BackCalculation { tracking_gain } = self.anti_windup {
            non_negative("tracking_gain", tracking_gain)?;
        }
        Ok(self)
    }
}

/// Coefficients that depend on the period: computed once, when the law is built for its period,
/// so that a step only reads them.
///
/// `repr(C)`, its pole and gain apart, so that the filter reads its state by a load of its own.
/// Adjacent, they invite the compiler to read the filter's state with the field after it in one
/// 16-byte load, for one vector multiply by the pair; but the two state fields are stored
/// separately, and a load spanning two stores waits for both to reach the cache (no store
/// forwarding), a wait that would sit in the filter's dependency from sample to sample.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
struct PeriodCoefficients<T> {
    period: Period<T>,
    /// `a = T_f / (T_f + h)`, the derivative filter's pole.
    filter_pole: T,
    inverse_period: T,
    /// `1 - a`, the filter's input weight.
    filter_gain: T,
    /// `1 - exp(-K_b h)`, the fraction of the excess back-calculation removes per sample.
    tracking_fraction: T,
    /// Whether the filter changes anything: without one (`a = 0`, `1 - a = 1`) the step skips
    /// it, which also keeps the filter's state out of the sample-to-sample dependency chain.
    filtered: bool,
}

impl<T: Real> PeriodCoefficients<T> {
    fn new(period: Period<T>, filter_time_constant: T, anti_windup: AntiWindup<T>) -> Self {
        let tracking_gain = match anti_windup {
            AntiWindup::BackCalculation { tracking_gain } => tracking_gain,
            _ => T::zero(),
        };
        let seconds = period.seconds();
        // As ratios, so that no sum of two huge values overflows (`T_f + h` would, and silence
        // the derivative); `T_f = 0` gives `h / T_f = inf`, hence `a = 0` and `1 - a = 1`.
        let filter_pole = T::one() / (T::one() + seconds / filter_time_constant);
        let filter_gain = T::one() / (T::one() + filter_time_constant / seconds);
        Self {
            period,
            inverse_period: T::one() / seconds,
            filter_pole,
            filter_gain,
            filtered: filter_pole != T::zero() || filter_gain != T::one(),
            tracking_fraction: -(-tracking_gain * seconds).exp_m1(),
        }
    }
}

/// The dynamic state, kept apart from the configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PidState<T, R> {
    /// The integral term in command units (`u_I`, or `u_Irev` when reversing).
    integral: T,
    /// The filtered derivative rate `y_k`, m/s.
    rate: T,
    /// The last weighted derivative signal `c x_d - x`, for differencing; `None` after a reset.
    previous_signal: Option<T>,
    /// The last proportional error `b x_d - x`, for bumpless gain changes.
    proportional_error: T,
    reversal: R,
    last: Output<T>,
}

impl<T: Real, R> PidState<T, R> {
    fn new(reversal: R) -> Self {
        Self {
            integral: T::zero(),
            rate: T::zero(),
            previous_signal: None,
            proportional_error: T::zero(),
            reversal,
            last: Output::default(),
        }
    }
}

/// A parallel-form industrial PID for one axis; with `R = DirectionLatch` it is the
/// [`ReversedPid`].
///
/// ```
/// use stiction_controllers::{Controller, Measurement, Period, Pid, PidConfig, Reference};
/// let period = Period::new(1e-3).unwrap(); // 1 kHz
/// let mut pid = Pid::new(PidConfig::new(2000.0, 2.0e5, 20.0), period).unwrap();
/// let out = pid.step(&Reference::setpoint(1e-3), &Measurement::new(0.0, 0.0));
/// assert_eq!(out.terms.proportional, 2.0); // 2000 A/m * 1 mm
/// assert_eq!(out.command, out.terms.sum());
/// ```
///
/// One implementation serves both: [`Pid`] is generic over what happens to the integrator when the
/// axis reverses. [`Pid`] with the default [`NeverReverse`] is the conventional controller;
/// [`ReversedPid`] (a [`DirectionLatch`] in that slot) negates the integrator at each reversal of
/// the chosen velocity, which is exactly the paper's discrete law, Eqs. 13-14. Every other feature
/// (filtered derivative, setpoint weights, limits, anti-windup, bumpless gain changes, manual mode)
/// is shared.
///
/// # The law, per sample `k` with period `h`
///
/// ```text
/// P_k = K_P (b x_d - x)
/// D_k = K_D y_k,  y_k = a y_{k-1} + (1 - a) r_k,  a = T_f / (T_f + h)
///       r_k = ((c x_d - x)_k - (c x_d - x)_{k-1}) / h      (DerivativeSource::Differenced)
///       r_k = c x_d' - x'                                   (DerivativeSource::Velocities)
/// I_k = ±I_{k-1} + K_I e_k h                                (minus only at a reversal, Eq. 13)
/// F_k = K_V x_d' + K_A x_d''
/// u_k = clamp(P_k + I_k + D_k + F_k)
/// ```
///
/// The integrator is stored in command units (`K_I` is applied before accumulation), so changing
/// `K_I` never bumps the output, and the state is the term `u_I` (or `u_Irev`) itself.
///
/// # Cost of a step
///
/// One type serves every configuration, and what a configuration does not use costs a
/// predictable branch, not arithmetic; the commonest configuration has a path of its own:
///
/// - a conventional PID ([`Pid<T>`], whose integrator never reverses) in a *plain* configuration
///   ([`PidConfig::new`]'s: error-driven P, differenced D, no filter, no feed-forward, no limits)
///   in automatic mode runs the textbook law, `P + I + D` and nothing else, with the same
///   operations on the same values as the general law (whose weights, filter, feed-forward,
///   limits and anti-windup are identities for it). Whether a controller
///   is plain is decided when its configuration or mode changes, so that a step reads a flag.
///   Its one finiteness test is made on the command plus the inputs it does not read: a NaN or
///   an infinity carries through a sum, and through `K x` even for `K = 0`, so that this single
///   test covers the sample's inputs and every value the law would test. Whatever it does not
///   pass (a non-finite input, an overflow) goes the general way, which says what
///   to keep; in the general way
/// - a sample with a non-finite input is skipped by the rule every law of the crate shares
///   ([`Controller`](crate::Controller) is implemented once for all of them);
/// - the coefficients that depend on the period (`1 / h`, the filter's `a` and `1 - a`,
///   back-calculation's `1 - exp(-K_b h)`) are computed once, for the period the law is built
///   for; a step only reads them;
/// - without a derivative filter (`T_f = 0`) the filter is skipped, which also keeps its state out
///   of the sample-to-sample dependency chain;
/// - [`Limits::clamp`] is two compare-and-selects (`maxsd`, `minsd` on x86-64), no branch;
/// - the contract's finiteness tests (an overflowed state term restarts) are made on sums, one
///   per group, since a NaN or an infinity carries through a sum; only a sum that is not finite
///   (which overflowing finite values also give) has each value tested, out of line and
///   `#[cold]`, so that the rare work stays out of the inlined step;
/// - the anti-windup tests the command's own sum (`P + I + D + F`, in that order) against the
///   output limits, so that a finite sum inside them is the command as it is: no clamp, no
///   saturation test, no hold, and no restart test of the integral (a summand of a finite sum
///   is finite); only a sum outside the limits, or not finite, takes the general way;
/// - the state's dependency from one sample to the next is kept short, since a step is as slow
///   as that chain once the arithmetic fits the processor's width: while the output is inside
///   its limits, the integrator's chain is its sum and clamp, and the anti-windup (which only
///   acts beyond them) sits behind a branch to an out-of-line call, which the compiler cannot
///   turn into a select on the chain; and the filter's state is read by a load of its own, not
///   as half of a 16-byte load spanning two separately stored fields, which the processor cannot
///   forward from its store buffer.
///
/// The values are those of the straightforward law, operation for operation (a skipped filter
/// gives the input's sign of zero where `0 · y + r` would give `+0`, and the plain path's
/// feed-forward is `+0` where `0 · x_d'` may be `-0`). The feature set is not chosen by type: a
/// second type per feature would multiply the API and the code on a microcontroller, for a few
/// instructions. Nor does the general law split into an unchecked fast copy and an exact one for
/// the rest: that would put the law twice into the binary, which on a microcontroller costs more
/// than the few instructions it saves a step. The plain path is the conventional PID's only (the
/// integrator's reversal says at compile time whether it ever reverses), so that a reversed
/// PID's step is one copy of the law.
/// The crate's `examples/step_counts.rs` counts the instructions per step of each configuration
/// under callgrind; its `size/measure.sh` measures the code size on `thumbv7em-none-eabihf`;
/// the repository's `benches/README.md` has the measurements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pid<T, R = NeverReverse> {
    config: PidConfig<T>,
    mode: Mode<T>,
    /// Whether the configuration and the mode use no more than the textbook law (see
    /// [`Pid::plain_sample`]): decided when they change, so that a step only reads it.
    plain: bool,
    coefficients: PeriodCoefficients<T>,
    state: PidState<T, R>,
    initial_reversal: R,
}

/// The reversed-integral PID (Eqs. 11-14, and Eq. 16 with [`Gains::from_adaptive`]): the
/// integrator output changes sign whenever the direction of motion reverses.
///
/// The direction comes from a [`DirectionLatch`] on the chosen [`VelocitySource`] (the command
/// velocity, as in the paper's experiments, or the measured one) with a hysteresis band; see
/// [`crate::sign`] for how zeros, dwells and chatter are handled.
///
/// ```
/// use stiction_controllers::{
///     Controller, Measurement, Period, PidConfig, Reference, ReversedPid, VelocitySource,
/// };
/// let config = PidConfig::new(0.0, 1.0, 0.0);
/// let h = Period::new(1.0).unwrap();
/// let mut pid = ReversedPid::reversed(config, VelocitySource::Command, 0.0, h).unwrap();
/// let at_rest = Measurement::new(0.0, 0.0);
/// // Moving forward with 1 m of error for two samples: the integrator reaches 2.
/// pid.step(&Reference::new(1.0, 1.0, 0.0), &at_rest);
/// assert_eq!(pid.step(&Reference::new(1.0, 1.0, 0.0), &at_rest).terms.integral, 2.0);
/// // The command reverses: the integrator flips to -2, then integrates this sample's error.
/// assert_eq!(pid.step(&Reference::new(1.0, -1.0, 0.0), &at_rest).terms.integral, -1.0);
/// ```
pub type ReversedPid<T> = Pid<T, DirectionLatch<T>>;

impl<T: Real> Pid<T> {
    /// A conventional PID sampled every `period`; rejects an invalid configuration.
    pub fn new(config: PidConfig<T>, period: Period<T>) -> Result<Self, ConfigError> {
        Self::with_reversal(config, NeverReverse, period)
    }
}

impl<T: Real> ReversedPid<T> {
    /// A reversed-integral PID sampled every `period`, whose direction of motion is the sign of
    /// `velocity`, latched with a hysteresis band of half-width `hysteresis` (m/s, `>= 0`; 0 for
    /// the exact sign).
    pub fn reversed(
        config: PidConfig<T>,
        velocity: VelocitySource,
        hysteresis: T,
        period: Period<T>,
    ) -> Result<Self, ConfigError> {
        Self::with_reversal(config, DirectionLatch::new(velocity, hysteresis)?, period)
    }

    /// The latched direction of motion.
    #[must_use]
    pub fn direction(&self) -> crate::Direction {
        self.state.reversal.direction()
    }
}

impl<T: Real, R: IntegratorReversal<T>> Pid<T, R> {
    /// A PID with any integrator-reversal rule, sampled every `period`.
    pub fn with_reversal(
        config: PidConfig<T>,
        reversal: R,
        period: Period<T>,
    ) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        let coefficients =
            PeriodCoefficients::new(period, config.derivative_filter, config.anti_windup);
        Ok(Self {
            config,
            mode: Mode::Automatic,
            plain: plain(&config, Mode::Automatic),
            coefficients,
            state: PidState::new(reversal),
            initial_reversal: reversal,
        })
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &PidConfig<T> {
        &self.config
    }

    /// The period the PID was built for.
    #[must_use]
    pub fn period(&self) -> Period<T> {
        self.coefficients.period
    }

    /// The integral term in command units (`u_I`, or `u_Irev` for the reversed PID).
    #[must_use]
    pub fn integral(&self) -> T {
        self.state.integral
    }

    /// The current mode.
    #[must_use]
    pub fn mode(&self) -> Mode<T> {
        self.mode
    }

    /// Switches between automatic and manual; both directions are bumpless (see [`Mode`]).
    /// A non-finite manual value is ignored: the mode stays as it was.
    pub fn set_mode(&mut self, mode: Mode<T>) {
        if let Mode::Manual(value) = mode {
            if !value.is_finite() {
                return;
            }
        }
        self.mode = mode;
        self.plain = plain(&self.config, mode);
    }

    /// Changes the gains without bumping the output.
    ///
    /// The integrator absorbs the change of the proportional and derivative terms at the last
    /// sample, so that the same inputs give the same output as before the change (up to the
    /// integrator limits). Rejects invalid gains and keeps the old ones; also rejects gains
    /// whose bumpless rescale of the integrator would overflow ([`ErrorKind::Overflow`] naming
    /// `kp` or `kd`), keeping the old gains and integrator.
    ///
    /// [`ErrorKind::Overflow`]: crate::ErrorKind::Overflow
    pub fn set_gains(&mut self, gains: Gains<T>) -> Result<(), ConfigError> {
        let gains = gains.validate()?;
        let old = self.config.gains;
        let state = &self.state;
        let proportional = (old.kp - gains.kp) * state.proportional_error;
        derived("kp", gains.kp, state.integral + proportional)?;
        let integral = state.integral + proportional + (old.kd - gains.kd) * state.rate;
        derived("kd", gains.kd, integral)?;
        self.state.integral = self.config.integrator_limits.clamp(integral);
        self.config.gains = gains;
        Ok(())
    }

    /// One sample of the law from the current state, kept as the new state. An overflowed
    /// filter or integrator restarts and an overflowed command is held (see
    /// [`Output::recovered`]). The state is updated field by field (the direction in place), so
    /// that what does not change is not stored again.
    #[inline]
    fn law(&mut self, reference: &Reference<T>, measurement: &Measurement<T>) {
        let reversed = self.state.reversal.update(reference, measurement);
        let config = &self.config;
        let coefficients = &self.coefficients;
        let mut recovered = false;
        let start = if reversed {
            config.integrator_limits.clamp(-self.state.integral)
        } else {
            self.state.integral
        };

        let error = reference.position - measurement.position;
        let proportional_error =
            config.proportional_weight * reference.position - measurement.position;
        let (rate, signal) = self.derivative_rate(reference, measurement, coefficients);
        // An overflowing derivative filter restarts as after a reset (no rate, nothing to
        // difference).
        let (rate, previous_signal) = if all_finite(rate, signal) {
            (rate, self.next_signal(signal))
        } else {
            recovered = true;
            (T::zero(), None)
        };
        let proportional = config.gains.kp * proportional_error;
        let derivative = config.gains.kd * rate;
        let feedforward = config.velocity_feedforward * reference.velocity
            + config.acceleration_feedforward * reference.acceleration;
        let others = Terms { proportional, integral: T::zero(), derivative, feedforward };
        let (integral, next_integral, unsaturated) = self.integrate(start, error, &others);
        let (last, next_integral) = match unsaturated {
            // A finite sum inside the output limits is the command as it is, and its integral
            // (a summand) is finite too: nothing to clamp, hold or restart.
            Some(command) if command.is_finite() => {
                let terms = Terms { integral, ..others };
                (Output { command, terms, saturated: false, recovered }, next_integral)
            }
            _ => {
                // An overflowing integrator restarts from zero, like the filter.
                let (integral, next_integral) =
                    all_finite_or(integral, next_integral, T::zero(), &mut recovered);
                (self.command(Terms { integral, ..others }, recovered), next_integral)
            }
        };
        let state = &mut self.state;
        state.integral = next_integral;
        state.rate = rate;
        state.previous_signal = previous_signal;
        state.proportional_error = proportional_error;
        state.last = last;
    }

    /// One sample of the textbook law, for a configuration that uses nothing else (`plain`):
    /// `P = K_P e`, `I = ±I + K_I e h`, `D = K_D (e_k - e_{k-1}) / h`, the same operations on the
    /// same values as [`law`](Self::law) (whose limits, weights, filter and feed-forward
    /// are then identities), without their work. `None` when the command plus the inputs it does
    /// not read is not finite (a non-finite input, or a NaN or an infinity in any term, which
    /// carries through to that sum): the general step then skips the sample or sorts out which
    /// state term overflowed.
    #[inline]
    fn plain_sample(&self, r: &Reference<T>, m: &Measurement<T>) -> Option<PidState<T, R>> {
        let (state, gains, coefficients) = (&self.state, &self.config.gains, &self.coefficients);
        let mut reversal = state.reversal;
        let start = if reversal.update(r, m) { -state.integral } else { state.integral };
        let error = r.position - m.position;
        let rate = state
            .previous_signal
            .map_or(T::zero(), |previous| (error - previous) * coefficients.inverse_period);
        let integral = start + gains.ki * error * coefficients.period.seconds();
        let terms = Terms {
            proportional: gains.kp * error,
            integral,
            derivative: gains.kd * rate,
            feedforward: T::zero(),
        };
        let command = terms.sum();
        // The command carries the positions (through P): the other inputs come on top.
        let tested = command + r.velocity + r.acceleration + m.velocity;
        tested.is_finite().then_some(PidState {
            integral,
            rate,
            previous_signal: Some(error),
            proportional_error: error,
            reversal,
            last: Output { command, terms, saturated: false, recovered: false },
        })
    }

    /// The filtered derivative rate for this sample, and the weighted signal it is the rate of
    /// (`c x_d - x`, or `c x_d' - x'` from the velocities).
    #[inline]
    fn derivative_rate(
        &self,
        reference: &Reference<T>,
        measurement: &Measurement<T>,
        coefficients: &PeriodCoefficients<T>,
    ) -> (T, T) {
        let c = self.config.derivative_weight;
        let (raw, signal) = match self.config.derivative_source {
            DerivativeSource::Differenced => {
                let signal = c * reference.position - measurement.position;
                let raw = self.state.previous_signal.map_or(T::zero(), |previous| {
                    (signal - previous) * coefficients.inverse_period
                });
                (raw, signal)
            }
            DerivativeSource::Velocities => {
                let signal = c * reference.velocity - measurement.velocity;
                (signal, signal)
            }
        };
        if coefficients.filtered {
            (coefficients.filter_pole * self.state.rate + coefficients.filter_gain * raw, signal)
        } else {
            (raw, signal)
        }
    }

    /// The signal to difference at the next sample: this one's, for a differenced derivative.
    #[inline]
    fn next_signal(&self, signal: T) -> Option<T> {
        match self.config.derivative_source {
            DerivativeSource::Differenced => Some(signal),
            DerivativeSource::Velocities => None,
        }
    }

    /// The integral term used this sample, the integrator state to keep for the next one, and
    /// the terms' sum when it lies inside the output limits (`None` outside, or in manual mode;
    /// infinite on an unbounded side, which the caller tests). `others` holds the other terms
    /// (its integral is ignored).
    #[inline]
    fn integrate(&self, start: T, error: T, others: &Terms<T>) -> (T, T, Option<T>) {
        let limits = &self.config.integrator_limits;
        if let Mode::Manual(value) = self.mode {
            let sum = others.proportional + others.derivative + others.feedforward;
            let tracked = limits.clamp(self.config.output_limits.clamp(value) - sum);
            return (tracked, tracked, None);
        }
        let candidate =
            limits.clamp(start + self.config.gains.ki * error * self.coefficients.period.seconds());
        // The command's own sum, in its order, so that inside the limits it is the command.
        let unlimited = Terms { integral: candidate, ..*others }.sum();
        // Within the output limits there is no excess, and every anti-windup keeps the
        // candidate. A branch to a call, which the compiler cannot turn into a select: while
        // the output is unsaturated the integrator's dependency from sample to sample is then
        // its sum and clamp alone, not the excess and its tracking too (see "Cost of a step").
        if self.config.output_limits.contains(unlimited) {
            (candidate, candidate, Some(unlimited))
        } else {
            let (integral, next) = self.wind_back(start, candidate, unlimited);
            (integral, next, None)
        }
    }

    /// [`integrate`](Self::integrate) for a sum of terms `unlimited` outside the output limits
    /// (or NaN): what the anti-windup keeps of the `candidate` integral (from `start`). Out of
    /// line: see there.
    #[inline(never)]
    fn wind_back(&self, start: T, candidate: T, unlimited: T) -> (T, T) {
        let excess = unlimited - self.config.output_limits.clamp(unlimited);
        match self.config.anti_windup {
            // Integrate only what does not push further into the active limit.
            AntiWindup::Clamping if excess * (candidate - start) > T::zero() => (start, start),
            // An infinite excess (the other terms overflowed) has no finite value to track.
            AntiWindup::BackCalculation { .. } if excess.is_finite() => {
                let tracking = self.coefficients.tracking_fraction;
                (candidate, self.config.integrator_limits.clamp(candidate - tracking * excess))
            }
            _ => (candidate, candidate),
        }
    }

    /// The output for these terms: the manual value, or their sum within the output limits.
    #[inline]
    fn command(&self, terms: Terms<T>, recovered: bool) -> Output<T> {
        let outputs = &self.config.output_limits;
        match self.mode {
            Mode::Manual(value) => {
                Output { command: outputs.clamp(value), terms, saturated: false, recovered }
            }
            Mode::Automatic => {
                Output::limited(terms, terms.sum(), outputs, self.state.last.command, recovered)
            }
        }
    }
}

impl<T: Real, R: IntegratorReversal<T>> Law for Pid<T, R> {
    type Scalar = T;

    fn last(&self) -> Output<T> {
        self.state.last
    }

    /// The textbook law for a plain configuration, its inputs tested with its command; `None`
    /// leaves the rest (another configuration, a non-finite input, an overflow) to
    /// [`sample`](Law::sample).
    #[inline]
    fn fast(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Option<Output<T>> {
        // An optimisation barrier, no instruction of its own: the PID is read from memory at
        // each sample. Without it nothing in a caller's loop writes the gains and the period's
        // coefficients, so the compiler hoists them all into registers and carries the state
        // there too, more values than the registers hold, and the spills cost more than the
        // loads (under callgrind, `examples/step_counts.rs`: 69 instead of 56 instructions per
        // plain step, 131 instead of 117 for the full configuration).
        core::hint::black_box(&mut *self);
        if !R::NEVER_REVERSES || !self.plain {
            return None;
        }
        self.state = self.plain_sample(r, m)?;
        Some(self.state.last)
    }

    #[inline]
    fn sample(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Output<T> {
        self.law(r, m);
        self.state.last
    }

    fn clear(&mut self) {
        self.state = PidState::new(self.initial_reversal);
    }
}

/// Whether `config` in `mode` uses no more than the textbook PID: automatic, error-driven P and
/// differenced D, no filter, no feed-forward, no limits (hence no anti-windup either).
fn plain<T: Real>(config: &PidConfig<T>, mode: Mode<T>) -> bool {
    let unbounded = Limits::unbounded();
    matches!(mode, Mode::Automatic)
        && config.proportional_weight == T::one()
        && config.derivative_weight == T::one()
        && config.derivative_source == DerivativeSource::Differenced
        && config.derivative_filter == T::zero()
        && config.velocity_feedforward == T::zero()
        && config.acceleration_feedforward == T::zero()
        && config.output_limits == unbounded
        && config.integrator_limits == unbounded
}
