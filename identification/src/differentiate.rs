//! Savitzky-Golay smoothing differentiators: the value, slope and curvature of the least-squares
//! polynomial through a centred window of samples.
//!
//! Written here: the crates found (savgol-rs 0.1, one release on nalgebra 0.32, smoothing only
//! in SciPy's `interp` mode; staged-sg-filter 0.2, smoothing only) neither differentiate nor are
//! maintained against this workspace's nalgebra, and the filter is twenty lines of least squares.
//!
//! # Properties
//!
//! - Zero lag: the window `-M..=M` is centred on the sample, so the estimate at `t_k` is of the
//!   signal at `t_k` (the filter is symmetric for the value and the curvature, antisymmetric for
//!   the slope). The first and last `M` samples have no full window and are dropped.
//! - Exact on polynomials up to the order: a polynomial of degree `<= p` through the window is
//!   its own least-squares fit.
//! - Noise gain: for white noise of standard deviation `sigma` on the samples, the estimate of
//!   derivative `d` has standard deviation `sigma sqrt(sum_j c_j^2) / T^d`, with `c_j` the
//!   coefficients for unit period ([`SavitzkyGolay::noise_gain`]). For the slope with `p <= 2`,
//!   `sum_j c_j^2 = 1 / sum_j j^2 = 3 / (M (M + 1) (2M + 1))`.
//! - Quantization: rounding to a step `q` is, for a moving signal, close to white noise of
//!   standard deviation `q / sqrt(12)`, so the same gain applies (5 um gives 1.44 um). At rest
//!   or creeping slower than one step per window it is not white: the reading is constant or
//!   one staircase step, and the slope estimate is either zero or one step's transient of about
//!   `q / (window T)` (see [`IdentifyConfig`](super::IdentifyConfig) for the thresholds built on
//!   this).

use nalgebra::DMatrix;

use super::IdentifyError;

/// A Savitzky-Golay filter: window of `2M + 1` samples, polynomial order `p < 2M + 1`.
///
/// ```
/// use stiction_identification::SavitzkyGolay;
///
/// // A cubic fit differentiates a parabola exactly: x = t^2 sampled every 1 ms has x' = 2t and
/// // x'' = 2 at every full window. 1e-9: rounding, amplified by 1 / T^2 for the second derivative.
/// let filter = SavitzkyGolay::new(7, 3)?;
/// let x: Vec<f64> = (0..20).map(|k| (f64::from(k) * 1e-3).powi(2)).collect();
/// let acceleration = filter.apply(&x, 2, 1e-3);
/// assert!(acceleration.iter().all(|a| (a - 2.0).abs() < 1e-9));
/// // The window must be odd.
/// assert!(SavitzkyGolay::new(8, 3).is_err());
/// # Ok::<(), stiction_identification::IdentifyError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SavitzkyGolay {
    half_width: usize,
    /// Rows `d = 0..=min(p, 2)`: the coefficients of derivative `d` for a unit period, applied
    /// as `sum_j c_j y_(k+j)`, `j = -M..=M`.
    coefficients: [Vec<f64>; 3],
}

impl SavitzkyGolay {
    /// The filter for `window` samples (odd, `>= 3`) and polynomial `order` (`>= 2`, so that
    /// the curvature is estimated, and `< window`).
    ///
    /// # Errors
    /// [`IdentifyError::Config`] naming `window` (even, below 3, or so large that the count of
    /// the fit's matrix entries, `window (order + 1)`, overflows) or `order` (below
    /// 2, not below the window, or so high that the fit's normal equations are singular).
    pub fn new(window: usize, order: usize) -> Result<Self, IdentifyError> {
        use stiction_core::{ConfigError, ErrorKind};
        if window < 3 || window % 2 == 0 {
            return Err(ConfigError::new("window", ErrorKind::OutOfRange).into());
        }
        if order < 2 {
            return Err(ConfigError::new("order", ErrorKind::TooSmall { minimum: 2.0 }).into());
        }
        if order >= window {
            let maximum = (window - 1) as f64;
            return Err(ConfigError::new("order", ErrorKind::TooLarge { maximum }).into());
        }
        // The least-squares matrix's size, which must not overflow (a direct caller's bound;
        // `identify` bounds the window by the log first).
        if window.checked_mul(order + 1).is_none() {
            return Err(ConfigError::new("window", ErrorKind::Overflow).into());
        }
        let half_width = window / 2;
        // Least squares for the polynomial's coefficients b in y(j) = sum_n b_n j^n: the rows of
        // the pseudo-inverse (A^T A)^-1 A^T give b_d; the d-th derivative at 0 is d! b_d. The
        // abscissae are scaled by M so that A^T A stays well conditioned at high orders.
        let m = half_width as f64;
        let a = DMatrix::from_fn(window, order + 1, |row, n| ((row as f64 - m) / m).powi(n as i32));
        // Full column rank for distinct abscissae; only an extreme order could make the normal
        // equations numerically singular.
        let normal = (a.transpose() * &a)
            .try_inverse()
            .ok_or_else(|| IdentifyError::from(ConfigError::new("order", ErrorKind::Overflow)))?;
        let pseudo = normal * a.transpose();
        let row = |d: usize| -> Vec<f64> {
            let factorial = [1.0, 1.0, 2.0][d];
            pseudo.row(d).iter().map(|c| c * factorial / m.powi(d as i32)).collect()
        };
        Ok(Self { half_width, coefficients: [row(0), row(1), row(2)] })
    }

    /// `M`: samples dropped at each end.
    #[must_use]
    pub fn half_width(&self) -> usize {
        self.half_width
    }

    /// The coefficients of derivative `derivative` (0, 1 or 2) for a unit period.
    ///
    /// # Panics
    /// If `derivative > 2`.
    #[must_use]
    pub fn coefficients(&self, derivative: usize) -> &[f64] {
        &self.coefficients[derivative]
    }

    /// The standard deviation of the estimate of derivative `derivative` (0, 1 or 2) for unit
    /// white noise on samples `period` (s) apart: `sqrt(sum_j c_j^2) / T^d`.
    #[must_use]
    pub fn noise_gain(&self, derivative: usize, period: f64) -> f64 {
        let sum: f64 = self.coefficients[derivative].iter().map(|c| c * c).sum();
        sum.sqrt() / period.powi(derivative as i32)
    }

    /// The curvature filter written as a smoothing of second differences: the kernel `h`
    /// (`2M - 1` taps, summing to 1) with `c_2 = h * [1, -2, 1]`, so that the curvature
    /// estimate is `sum_i h_i (y_(k+i+1) - 2 y_k+i + y_(k+i-1)) / T^2`.
    ///
    /// Why: the second difference of positions sampled under a force held over each period is
    /// exactly the mean of the two periods' accelerations, so smoothing the force, and the
    /// central difference of the positions (the velocity), with this same `h` keeps every
    /// linear term of `K_t i = m a + F_v v + ...` exact through the filter, however fast the
    /// motion changes within the window.
    #[must_use]
    pub fn curvature_kernel(&self) -> Vec<f64> {
        // c_2 sums to zero and has a zero first moment, so the double cumulative sum ends at
        // zero and the deconvolution is exact.
        let mut first = 0.0;
        let mut second = 0.0;
        let c = &self.coefficients[2];
        c[..c.len() - 2]
            .iter()
            .map(|x| {
                first += x;
                second += first;
                second
            })
            .collect()
    }

    /// Derivative `derivative` (0, 1 or 2) of `samples` taken `period` (s) apart, at each
    /// sample with a full window: `samples.len() - 2M` values (none if fewer samples), the
    /// first at sample `M`.
    #[must_use]
    pub fn apply(&self, samples: &[f64], derivative: usize, period: f64) -> Vec<f64> {
        let scale = period.powi(derivative as i32);
        let c = &self.coefficients[derivative];
        samples
            .windows(c.len())
            .map(|w| w.iter().zip(c).map(|(y, c)| y * c).sum::<f64>() / scale)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::SavitzkyGolay;
    use approx::assert_relative_eq;
    use rand_distr::{Distribution, StandardNormal};
    use rand_pcg::Pcg64;
    use rand_pcg::rand_core::SeedableRng;

    /// Every derivative of every polynomial up to the order is exact: to rounding (1e-9
    /// relative: the sums of 31 terms of values up to about 1e3, and the conditioning of the
    /// scaled normal equations at order 5, about 1e4, leave far less error than that).
    #[test]
    fn exact_on_polynomials_up_to_the_order() {
        let period = 1e-3;
        for (window, order) in [(5, 2), (7, 3), (21, 2), (31, 3), (31, 5)] {
            let filter = SavitzkyGolay::new(window, order).unwrap();
            let coefficients: Vec<f64> = (0..=order).map(|n| 0.3 - 0.17 * n as f64).collect();
            let poly = |t: f64, d: usize| -> f64 {
                coefficients
                    .iter()
                    .enumerate()
                    .filter(|&(n, _)| n >= d)
                    .map(|(n, b)| {
                        let falling: f64 = (0..d).map(|i| (n - i) as f64).product();
                        b * falling * t.powi((n - d) as i32)
                    })
                    .sum()
            };
            // Time in units of 10 ms so that the terms are of comparable size.
            let samples: Vec<f64> = (0..80).map(|k| poly(k as f64 * 0.1, 0)).collect();
            for d in 0..=2 {
                let out = filter.apply(&samples, d, period);
                assert_eq!(out.len(), samples.len() - window + 1);
                for (i, y) in out.iter().enumerate() {
                    let t = (i + filter.half_width()) as f64 * 0.1;
                    // d/dt in seconds: the unit of 0.1 per sample is 100 per second.
                    let exact = poly(t, d) * (0.1 / period).powi(d as i32);
                    assert_relative_eq!(*y, exact, max_relative = 1e-9, epsilon = 1e-9);
                }
            }
        }
    }

    /// The closed form of the slope's noise gain for `p <= 2`: `1 / sqrt(sum_j j^2) / T`.
    #[test]
    fn slope_noise_gain_closed_form() {
        for half in [2usize, 10, 15, 50] {
            let filter = SavitzkyGolay::new(2 * half + 1, 2).unwrap();
            let m = half as f64;
            let expected = (3.0 / (m * (m + 1.0) * (2.0 * m + 1.0))).sqrt() / 1e-3;
            assert_relative_eq!(filter.noise_gain(1, 1e-3), expected, max_relative = 1e-12);
        }
    }

    /// Seeded white noise through the filter: the sample standard deviation of each derivative
    /// matches the formula within 3 %. Why 3 %: 100 000 outputs of a filter 31 samples long are
    /// about 3 200 independent values, whose standard deviation has a relative sampling error of
    /// `1 / sqrt(2 * 3 200) = 1.3 %`; 3 % is more than twice that.
    #[test]
    fn noise_gain_matches_white_noise() {
        let filter = SavitzkyGolay::new(31, 3).unwrap();
        let mut rng = Pcg64::seed_from_u64(7);
        let sigma = 2e-6;
        let noise: Vec<f64> = (0..100_030)
            .map(|_| {
                let n: f64 = StandardNormal.sample(&mut rng);
                sigma * n
            })
            .collect();
        for d in 0..=2 {
            let out = filter.apply(&noise, d, 1e-3);
            let rms = (out.iter().map(|y| y * y).sum::<f64>() / out.len() as f64).sqrt();
            assert_relative_eq!(rms, sigma * filter.noise_gain(d, 1e-3), max_relative = 0.03);
        }
    }

    /// The curvature kernel reproduces the curvature coefficients and sums to 1.
    #[test]
    fn curvature_kernel_deconvolves() {
        for (window, order) in [(5, 2), (31, 3), (21, 4)] {
            let filter = SavitzkyGolay::new(window, order).unwrap();
            let h = filter.curvature_kernel();
            assert_eq!(h.len(), window - 2);
            assert_relative_eq!(h.iter().sum::<f64>(), 1.0, max_relative = 1e-12);
            let c = filter.coefficients(2);
            for (j, cj) in c.iter().enumerate() {
                let at =
                    |i: isize| if (0..h.len() as isize).contains(&i) { h[i as usize] } else { 0.0 };
                let j = j as isize;
                let convolved = at(j) - 2.0 * at(j - 1) + at(j - 2);
                assert_relative_eq!(convolved, *cj, epsilon = 1e-12);
            }
        }
    }

    /// Bad windows and orders name themselves.
    #[test]
    fn bad_window_and_order() {
        for (window, order, parameter) in
            [(4, 2, "window"), (1, 2, "window"), (5, 1, "order"), (5, 5, "order")]
        {
            match SavitzkyGolay::new(window, order) {
                Err(super::IdentifyError::Config(e)) => assert_eq!(e.parameter, parameter),
                other => panic!("{window}, {order}: {other:?}"),
            }
        }
    }
}
