//! The arithmetic behind the autotuner's result: complex numbers, the frequency responses of the
//! probe filter, the zero-order hold, the plant model and the PID as this crate discretises it,
//! the friction-corrected fit of the plant at the oscillation, and the PID design.
//!
//! Hand-written rather than taken from `num-complex`: a handful of operations on a `Copy` pair
//! is all the tuner needs, and keeping them here keeps the code a microcontroller carries small.

use crate::Real;
use core::ops::{Add, Div, Mul, Sub};
use stiction_core::lit;

/// A complex number `re + j im`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Complex<T> {
    pub(crate) re: T,
    pub(crate) im: T,
}

impl<T: Real> Complex<T> {
    pub(crate) fn new(re: T, im: T) -> Self {
        Self { re, im }
    }

    /// `e^{j angle}`.
    pub(crate) fn cis(angle: T) -> Self {
        Self::new(angle.cos(), angle.sin())
    }

    pub(crate) fn real(re: T) -> Self {
        Self::new(re, T::zero())
    }

    pub(crate) fn scale(self, factor: T) -> Self {
        Self::new(self.re * factor, self.im * factor)
    }

    pub(crate) fn norm(self) -> T {
        self.re.hypot(self.im)
    }

    pub(crate) fn arg(self) -> T {
        self.im.atan2(self.re)
    }
}

impl<T: Real> Add for Complex<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
}

impl<T: Real> Sub for Complex<T> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
}

impl<T: Real> Mul for Complex<T> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)
    }
}

impl<T: Real> Div for Complex<T> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let d = o.re * o.re + o.im * o.im;
        Self::new((self.re * o.re + self.im * o.im) / d, (self.im * o.re - self.re * o.im) / d)
    }
}

/// `1 - c e^{-j w h}`: the numerator or denominator of a first-order discrete section.
fn section<T: Real>(c: T, delay: Complex<T>) -> Complex<T> {
    Complex::real(T::one()) - delay.scale(c)
}

/// The probe filter the relay acts through: a lead from `crossover / SPREAD` to
/// `crossover * SPREAD` followed by a low-pass at `crossover * SPREAD`, each section the
/// pole-zero match of its continuous form, unity gain at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Probe<T> {
    /// The lead's zero `e^{-w_z h}`.
    pub(crate) zero: T,
    /// The lead's and the low-pass's pole `e^{-w_p h}`.
    pub(crate) pole: T,
    /// The lead's gain `(1 - pole) / (1 - zero)`, unity at rest.
    pub(crate) lead_gain: T,
}

/// How far the probe's corners sit either side of the requested crossover: the lead gives
/// 53 degrees at its centre, and with the low-pass the relay's loop crosses -180 degrees at about
/// twice the crossover, where a 1 kHz loop still has 20 samples a period for a 20 Hz request.
pub(crate) const SPREAD: f64 = 3.0;

impl<T: Real> Probe<T> {
    pub(crate) fn new(crossover: T, h: T) -> Self {
        let spread: T = lit(SPREAD);
        let zero = (-crossover / spread * h).exp();
        let pole = (-crossover * spread * h).exp();
        Self { zero, pole, lead_gain: (T::one() - pole) / (T::one() - zero) }
    }

    /// The response at `w` (rad/s) for a sample period `h`.
    pub(crate) fn response(&self, w: T, h: T) -> Complex<T> {
        let delay = Complex::cis(-w * h);
        let lead = section(self.zero, delay).scale(self.lead_gain) / section(self.pole, delay);
        let low_pass = Complex::real(T::one() - self.pole) / section(self.pole, delay);
        lead * low_pass
    }
}

/// The zero-order hold's response relative to the samples, `e^{-j w h / 2} sin(w h / 2) / (w h / 2)`.
pub(crate) fn hold<T: Real>(w: T, h: T) -> Complex<T> {
    let half = w * h / lit(2.0);
    Complex::cis(-half).scale(half.sin() / half)
}

/// The plant model: a mass of gain `G` behind a delay `tau`, `-G e^{-j w tau} / w^2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Mass<T> {
    /// `K_t / m` in m/(U s^2).
    pub(crate) gain: T,
    /// The delay beyond the hold's, s.
    pub(crate) delay: T,
}

impl<T: Real> Mass<T> {
    /// The mass whose response at `w` is `p`.
    pub(crate) fn fitted(p: Complex<T>, w: T) -> Self {
        let minus = p.scale(-T::one());
        Self { gain: p.norm() * w * w, delay: -minus.arg() / w }
    }

    /// The sampled response at `w`: the continuous one times the hold.
    pub(crate) fn sampled(&self, w: T, h: T) -> Complex<T> {
        hold(w, h) * Complex::cis(-w * self.delay).scale(-self.gain / (w * w))
    }
}

/// The crate's PID at `kp = 1` as it computes in discrete time, with `T_i = RATIO T_d` and a
/// differenced derivative through a first-order filter of pole `a`:
/// `1 + (h / T_i) / (1 - q) + T_d (1 - a) (1 - q) / (h (1 - a q))`, `q = e^{-j w h}`.
pub(crate) fn pid<T: Real>(w: T, h: T, derivative_time: T, filter_pole: T) -> Complex<T> {
    let delay = Complex::cis(-w * h);
    let integral_time = derivative_time * lit(RATIO);
    let one = Complex::real(T::one());
    let integral = Complex::real(h / integral_time) / (one - delay);
    let derivative = (one - delay).scale(derivative_time * (T::one() - filter_pole) / h)
        / section(filter_pole, delay);
    one + integral + derivative
}

/// `T_i / T_d`: 4, the classic ratio that puts the PID's two zeros together at `1 / (2 T_d)`.
pub(crate) const RATIO: f64 = 4.0;

/// The first root of `f` in `[low, high]`, where `f(low) > 0 > f(high)`, by bisection: 40 halvings
/// leave `2^-40` of the interval (below `f32`'s resolution, within `f64`'s needs).
pub(crate) fn root<T: Real>(mut low: T, mut high: T, f: impl Fn(T) -> T) -> T {
    for _ in 0..40 {
        let middle = (low + high) / lit(2.0);
        if f(middle) > T::zero() {
            low = middle;
        } else {
            high = middle;
        }
    }
    (low + high) / lit(2.0)
}
