//! [`AnyLaw`]: the crate's single-axis laws behind one type.

use crate::{
    AnyCompensator, Compensated, DwellReversedPid, Law, Measurement, Output, Pid, Real, Reference,
    ReversedPid, SlotineLi,
};

/// Any of the crate's single-axis laws, chosen at run time, as one [`Controller`]: the
/// conventional PID, the reversed-integral PID (the paper's, or the dwell-aware one), the
/// Slotine-Li law, or a PID plus any
/// compensator.
///
/// For code that picks its law from an option or a file and still wants one concrete type (one
/// array of axes, one closed loop, no allocation, no `dyn`). Each sample it runs the law it holds
/// exactly as that law runs alone, bit for bit (the PID's fast path included), and the rule of
/// the skipped sample is the same one every law applies.
///
/// ```
/// use stiction_controllers::*;
///
/// let config = PidConfig::new(1500.0, 1.0e5, 15.0); // A/m, A/(m s), A s/m
/// let h = Period::new(1e-3)?; // 1 kHz
/// let dither = Dither::new(DitherConfig::new(0.2, 250.0), h)?; // 0.2 A at 250 Hz
/// let mut laws: [AnyLaw<f64>; 4] = [
///     Pid::new(config, h)?.into(),
///     ReversedPid::reversed(config, VelocitySource::Command, 0.0, h)?.into(),
///     SlotineLi::new(SlotineLiConfig::new(0.055, 15.0, 100.0, 1000.0), h)?.into(),
///     Compensated::new(Pid::new(config, h)?, dither.into(), Limits::symmetric(2.0)?).into(),
/// ];
/// let reference = Reference::new(1e-4, 1e-3, 0.0); // m, m/s, m/s²
/// for law in &mut laws {
///     assert!(law.step(&reference, &Measurement::new(0.0, 0.0)).command > 0.0);
/// }
/// let names = laws.map(|law| law.name());
/// assert_eq!(names, ["pid", "reversed-pid", "slotine-li", "compensated"]);
/// # Ok::<(), ConfigError>(())
/// ```
///
/// [`Controller`]: crate::Controller
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyLaw<T> {
    /// A conventional [`Pid`].
    Pid(Pid<T>),
    /// A [`ReversedPid`].
    ReversedPid(ReversedPid<T>),
    /// A [`DwellReversedPid`].
    DwellReversedPid(DwellReversedPid<T>),
    /// A [`SlotineLi`] law.
    SlotineLi(SlotineLi<T>),
    /// A conventional PID plus any compensator.
    Compensated(Compensated<T, Pid<T>, AnyCompensator<T>>),
}

/// `$body` with `$law` bound to the law `$self` holds, whichever it is.
macro_rules! dispatch {
    ($self:expr, $law:ident => $body:expr) => {
        match $self {
            AnyLaw::Pid($law) => $body,
            AnyLaw::ReversedPid($law) => $body,
            AnyLaw::DwellReversedPid($law) => $body,
            AnyLaw::SlotineLi($law) => $body,
            AnyLaw::Compensated($law) => $body,
        }
    };
}

impl<T> AnyLaw<T> {
    /// The kind of law held, as its type is named in kebab case (`"pid"`, `"reversed-pid"`,
    /// `"dwell-reversed-pid"`, `"slotine-li"`, `"compensated"`; the compensator of a compensated law names itself,
    /// [`AnyCompensator::name`]): a short name for tables and options.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Pid(_) => "pid",
            Self::ReversedPid(_) => "reversed-pid",
            Self::DwellReversedPid(_) => "dwell-reversed-pid",
            Self::SlotineLi(_) => "slotine-li",
            Self::Compensated(_) => "compensated",
        }
    }
}

// Through `Law`, not `Controller`, so that the rule of the skipped sample stays in the one
// `Controller` implementation for every `Law`, and the PID keeps its fast path.
impl<T: Real> Law for AnyLaw<T> {
    type Scalar = T;

    #[inline]
    fn last(&self) -> Output<T> {
        dispatch!(self, law => Law::last(law))
    }

    #[inline]
    fn sample(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Output<T> {
        dispatch!(self, law => Law::sample(law, r, m))
    }

    fn clear(&mut self) {
        dispatch!(self, law => Law::clear(law));
    }

    #[inline]
    fn fast(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Option<Output<T>> {
        dispatch!(self, law => Law::fast(law, r, m))
    }
}

impl<T> From<Pid<T>> for AnyLaw<T> {
    fn from(law: Pid<T>) -> Self {
        Self::Pid(law)
    }
}

impl<T> From<ReversedPid<T>> for AnyLaw<T> {
    fn from(law: ReversedPid<T>) -> Self {
        Self::ReversedPid(law)
    }
}

impl<T> From<DwellReversedPid<T>> for AnyLaw<T> {
    fn from(law: DwellReversedPid<T>) -> Self {
        Self::DwellReversedPid(law)
    }
}

impl<T> From<SlotineLi<T>> for AnyLaw<T> {
    fn from(law: SlotineLi<T>) -> Self {
        Self::SlotineLi(law)
    }
}

impl<T> From<Compensated<T, Pid<T>, AnyCompensator<T>>> for AnyLaw<T> {
    fn from(law: Compensated<T, Pid<T>, AnyCompensator<T>>) -> Self {
        Self::Compensated(law)
    }
}
