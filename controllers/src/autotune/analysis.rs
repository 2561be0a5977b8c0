//! The arithmetic behind the autotuner's result: complex numbers, the frequency responses of the
//! probe filter, the zero-order hold, the plant model and the PID as this crate discretises it,
//! the friction-corrected fit of the plant at the oscillation, and the PID design.
//!
//! Hand-written rather than taken from `num-complex` and `libm`: a handful of operations on a
//! `Copy` pair is all the tuner needs, and libm's single-precision sine, cosine, exponential,
//! arc tangent and hypotenuse compute in double precision inside, which a Cortex-M4F does in
//! software (kilobytes of `__aeabi_d*` routines and their time). The kernels below use only the
//! four operations and the square root, in the scalar itself, on the bounded arguments the tuner
//! meets; they are accurate to the scalar's rounding for `f32` and to about `1e-11` for `f64`
//! (series cut where `f32` needs them; far below what the relay's measurement resolves). The
//! square root too: without `std`, `libm`'s is a software one (half a kilobyte with its table)
//! where the FPU has an instruction that no stable `core` function reaches.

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

    /// `e^{j angle}`, for `|angle| <= 8`.
    pub(crate) fn cis(angle: T) -> Self {
        let (sin, cos) = sin_cos(angle);
        Self::new(cos, sin)
    }

    pub(crate) fn real(re: T) -> Self {
        Self::new(re, T::zero())
    }

    pub(crate) fn scale(self, factor: T) -> Self {
        Self::new(self.re * factor, self.im * factor)
    }

    /// The magnitude (without `hypot`'s guard against overflow: the tuner's sums stay far from
    /// the scalar's range).
    pub(crate) fn norm(self) -> T {
        sqrt(self.re * self.re + self.im * self.im)
    }

    /// The angle, in `[-π, π]`.
    pub(crate) fn arg(self) -> T {
        atan2(self.im, self.re)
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

/// `c_0 x^n + c_1 x^(n-1) + ... + c_n` by Horner's rule, each coefficient an `f64` literal
/// converted where it is written (a loop over an `f64` array would convert at run time, which
/// is double-precision work in software on a single-precision FPU).
macro_rules! horner {
    ($x:expr; $first:expr $(, $c:expr)* $(,)?) => {{
        let x = $x;
        let sum: T = lit($first);
        $(let sum: T = sum * x + lit($c);)*
        sum
    }};
}

/// `(sin x, cos x)` for `|x| <= 8`: `x` less the nearest multiple `k` of `π/2` (in two parts, so
/// that the reduction loses no digit of `f64`), then Taylor series to the 13th and 14th power on
/// `|r| <= π/4` (truncation below `1e-12`), and the quadrant's signs. A NaN gives NaN.
pub(crate) fn sin_cos<T: Real>(x: T) -> (T, T) {
    const HALF_PI_HIGH: f64 = core::f64::consts::FRAC_PI_2;
    const HALF_PI_LOW: f64 = 6.123_233_995_736_766e-17;
    // Rounding to the nearest quadrant without `round`: a small integer by counting.
    let quarter = x / lit(HALF_PI_HIGH);
    let mut k = 0_i32;
    let mut nearest = T::zero();
    while (quarter - nearest) > lit(0.5) && k < 8 {
        nearest += T::one();
        k += 1;
    }
    while (quarter - nearest) < lit(-0.5) && k > -8 {
        nearest -= T::one();
        k -= 1;
    }
    let r = x - nearest * lit(HALF_PI_HIGH) - nearest * lit(HALF_PI_LOW);
    let r2 = r * r;
    // 1/(2n+1)! and 1/(2n)! with their signs, from the highest power down.
    let sin = r * horner!(r2;
        1.0 / 6_227_020_800.0,
        -1.0 / 39_916_800.0,
        1.0 / 362_880.0,
        -1.0 / 5_040.0,
        1.0 / 120.0,
        -1.0 / 6.0,
        1.0,
    );
    let cos = horner!(r2;
        -1.0 / 87_178_291_200.0,
        1.0 / 479_001_600.0,
        -1.0 / 3_628_800.0,
        1.0 / 40_320.0,
        -1.0 / 720.0,
        1.0 / 24.0,
        -0.5,
        1.0,
    );
    match k.rem_euclid(4) {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// `atan(z)` for `|z| <= 1`: two halvings `atan z = 2 atan(z / (1 + sqrt(1 + z²)))` bring `|z|`
/// below `tan(π/16) = 0.199`, where the series to the 13th power truncates below `1e-10`
/// (`1e-11` after the four times it is multiplied by).
fn atan_unit<T: Real>(z: T) -> T {
    let halve = |z: T| z / (T::one() + sqrt(T::one() + z * z));
    let z = halve(halve(z));
    let z2 = z * z;
    // (-1)^n / (2n+1) from the highest power down.
    let series = horner!(z2;
        1.0 / 13.0,
        -1.0 / 11.0,
        1.0 / 9.0,
        -1.0 / 7.0,
        1.0 / 5.0,
        -1.0 / 3.0,
        1.0,
    );
    z * series * lit(4.0)
}

/// The angle of `x + j y`, in `[-π, π]` (0 for the origin).
pub(crate) fn atan2<T: Real>(y: T, x: T) -> T {
    let pi: T = lit(core::f64::consts::PI);
    let half_pi: T = lit(core::f64::consts::FRAC_PI_2);
    if x == T::zero() && y == T::zero() {
        return T::zero();
    }
    if x.abs() >= y.abs() {
        let angle = atan_unit(y / x);
        if x > T::zero() {
            angle
        } else if y >= T::zero() {
            angle + pi
        } else {
            angle - pi
        }
    } else {
        let angle = atan_unit(x / y);
        if y > T::zero() { half_pi - angle } else { -half_pi - angle }
    }
}

/// `sqrt(y)`: `y` scaled by powers of 4 into `[0.5, 2)`, then Newton's iteration from
/// `(1 + y) / 2`, five steps (quadratic convergence from 6 % off: below `1e-20`). NaN for a
/// negative or NaN `y`, `y` itself for 0 and infinity.
pub(crate) fn sqrt<T: Real>(y: T) -> T {
    if y.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) || !y.is_finite() {
        return if y >= T::zero() { y } else { T::zero() / T::zero() };
    }
    let (four, half): (T, T) = (lit(4.0), lit(0.5));
    let (mut y, mut scale) = (y, T::one());
    // At most 600 steps either way: f64's range is 4^±540.
    for _ in 0..600 {
        if y >= lit(2.0) {
            (y, scale) = (y / four, scale * lit(2.0));
        } else if y < half {
            (y, scale) = (y * four, scale * half);
        } else {
            break;
        }
    }
    let mut x = (T::one() + y) * half;
    for _ in 0..5 {
        x = (x + y / x) * half;
    }
    x * scale
}

/// `e^x` for `-1 <= x <= 0`: the series to the 20th power (truncation below `1e-19`).
pub(crate) fn exp_unit<T: Real>(x: T) -> T {
    let (mut term, mut sum, mut n) = (T::one(), T::one(), T::zero());
    for _ in 0..20 {
        n += T::one();
        term = term * x / n;
        sum += term;
    }
    sum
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
        // `ω_c h <= 0.3` (checked by the configuration): both exponents within `[-0.9, 0]`.
        let zero = exp_unit(-crossover / spread * h);
        let pole = exp_unit(-crossover * spread * h);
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
    Complex::cis(-half).scale(sin_cos(half).0 / half)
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
/// leave `2^-40` of the interval (below `f32`'s resolution, within `f64`'s needs). With
/// `geometric`, the halvings are of the ratio (`sqrt(low high)`), for `0 < low < high` spanning
/// decades.
pub(crate) fn root<T: Real>(mut low: T, mut high: T, geometric: bool, f: impl Fn(T) -> T) -> T {
    for _ in 0..40 {
        let middle = if geometric { sqrt(low * high) } else { (low + high) / lit(2.0) };
        if f(middle) > T::zero() {
            low = middle;
        } else {
            high = middle;
        }
    }
    (low + high) / lit(2.0)
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::{atan2, exp_unit, sin_cos, sqrt};

    /// The kernels against the standard library over their ranges, in both scalars: `f64` to
    /// 1e-11 (the series' truncation), `f32` to 1e-6 (about ten of its units in the last place),
    /// where a wrong coefficient or quadrant would be off by far more.
    #[test]
    fn the_kernels_match_the_standard_library() {
        for i in -8000..=8000 {
            let x = f64::from(i) * 1e-3;
            let (sin, cos) = sin_cos(x);
            assert!((sin - x.sin()).abs() < 1e-11 && (cos - x.cos()).abs() < 1e-11, "{x}");
            let (sin, cos) = sin_cos(x as f32);
            assert!((f64::from(sin) - x.sin()).abs() < 1e-6, "{x}");
            assert!((f64::from(cos) - x.cos()).abs() < 1e-6, "{x}");
            for radius in [1e-3, 1.0, 1e3] {
                let (y, x) = (radius * x.sin(), radius * x.cos());
                assert!((atan2(y, x) - y.atan2(x)).abs() < 1e-11, "{y} {x}");
                let single = atan2(y as f32, x as f32);
                assert!((f64::from(single) - y.atan2(x)).abs() < 1e-6, "{y} {x}");
            }
        }
        for i in 0..=1000 {
            let x = -f64::from(i) * 1e-3;
            assert!((exp_unit(x) / x.exp() - 1.0).abs() < 1e-15, "{x}");
            assert!((f64::from(exp_unit(x as f32)) / x.exp() - 1.0).abs() < 1e-6, "{x}");
        }
        for y in [5e-324, 1e-300, 1e-3, 0.3, 1.0, 1.9, 2.0, 7.0, 1e300, f64::MAX] {
            // Within two units in the last place of each scalar.
            assert!((sqrt(y) / y.sqrt() - 1.0).abs() < 1e-15, "{y}");
            let single = y.clamp(f64::from(f32::MIN_POSITIVE), f64::from(f32::MAX)) as f32;
            assert!((sqrt(single) / single.sqrt() - 1.0).abs() < 3e-7, "{single}");
        }
        assert!(sqrt(-1.0_f64).is_nan() && sqrt(f64::NAN).is_nan());
        assert_eq!((sqrt(0.0), sqrt(f64::INFINITY)), (0.0, f64::INFINITY));
        assert_eq!(atan2(0.0, 0.0), 0.0);
        assert!(sin_cos(f64::NAN).0.is_nan());
    }
}
