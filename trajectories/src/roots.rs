//! Root finding for the event computations: bisection and real polynomial roots on an interval.

use crate::Scalar;

/// A root of the continuous `f` in `[lo, hi]`, where `f(lo)` and `f(hi)` do not have the same
/// strict sign, to the resolution of `T` relative to the interval's width.
pub(crate) fn bisect<T: Scalar>(f: impl Fn(T) -> T, mut lo: T, mut hi: T) -> T {
    let f_lo = f(lo);
    if f_lo == T::zero() {
        return lo;
    }
    if f(hi) == T::zero() {
        return hi;
    }
    let negative_at_lo = f_lo < T::zero();
    let tolerance = T::default_epsilon() * (hi - lo);
    let two = T::one() + T::one();
    // Each halving gains one bit: the loop ends through the tolerance long before 200.
    for _ in 0..200 {
        let mid = (lo + hi) / two;
        if hi - lo <= tolerance || mid <= lo || mid >= hi {
            break;
        }
        let f_mid = f(mid);
        if f_mid == T::zero() {
            return mid;
        }
        if (f_mid < T::zero()) == negative_at_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo + hi) / two
}

/// The polynomial `sum c[k] x^k` at `x` (Horner).
pub(crate) fn horner<T: Scalar>(c: &[T], x: T) -> T {
    c.iter().rev().fold(T::zero(), |acc, &ck| acc * x + ck)
}

/// The most coefficients [`roots_in`] accepts (degree 5).
pub(crate) const MAX_COEFFICIENTS: usize = 6;

/// The real roots in `[lo, hi]` of the polynomial with coefficients `c` (lowest degree first, at
/// most [`MAX_COEFFICIENTS`]), in increasing order, written to `out`; returns how many.
///
/// The critical points (roots of the derivative, found recursively) split the interval into
/// pieces on which the polynomial is monotone; each piece holds a root exactly when its ends do
/// not have the same strict sign, and bisection finds it. Roots of even multiplicity are found
/// only when the polynomial evaluates to exactly zero there, which is all the event code needs:
/// it asks for sign changes.
pub(crate) fn roots_in<T: Scalar>(c: &[T], lo: T, hi: T, out: &mut [T; MAX_COEFFICIENTS]) -> usize {
    // Trailing zeros do not raise the degree.
    let len = c.iter().rposition(|&ck| ck != T::zero()).map_or(0, |i| i + 1);
    let c = &c[..len.min(MAX_COEFFICIENTS)];
    if c.len() <= 1 {
        return 0;
    }
    let mut derivative = [T::zero(); MAX_COEFFICIENTS];
    let mut factor = T::zero();
    for (d, &ck) in derivative.iter_mut().zip(&c[1..]) {
        factor += T::one();
        *d = ck * factor;
    }
    let mut critical = [T::zero(); MAX_COEFFICIENTS];
    let n_critical = roots_in(&derivative[..c.len() - 1], lo, hi, &mut critical);

    let mut count = 0;
    let mut push = |root: T, count: &mut usize| {
        if *count == 0 || out[*count - 1] < root {
            out[*count] = root;
            *count += 1;
        }
    };
    let mut a = lo;
    let ends = critical[..n_critical].iter().copied().chain(core::iter::once(hi));
    for b in ends {
        if b <= a {
            continue;
        }
        let (fa, fb) = (horner(c, a), horner(c, b));
        if fa == T::zero() {
            push(a, &mut count);
        } else if fb != T::zero() && (fa < T::zero()) != (fb < T::zero()) {
            push(bisect(|x| horner(c, x), a, b), &mut count);
        }
        a = b;
    }
    if horner(c, hi) == T::zero() {
        push(hi, &mut count);
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn finds_the_roots_of_a_quartic_with_four_real_roots() {
        // (x - 0.1)(x - 0.3)(x - 0.6)(x - 0.9), expanded.
        let r = [0.1, 0.3, 0.6, 0.9];
        let e1: f64 = r.iter().sum();
        let e2 = r[0] * r[1] + r[0] * r[2] + r[0] * r[3] + r[1] * r[2] + r[1] * r[3] + r[2] * r[3];
        let e3 = r[0] * r[1] * r[2] + r[0] * r[1] * r[3] + r[0] * r[2] * r[3] + r[1] * r[2] * r[3];
        let e4 = r[0] * r[1] * r[2] * r[3];
        let c = [e4, -e3, e2, -e1, 1.0];
        let mut out = [0.0; MAX_COEFFICIENTS];
        let n = roots_in(&c, 0.0, 1.0, &mut out);
        assert_eq!(n, 4);
        for (found, expected) in out[..n].iter().zip(r) {
            // Bisection to the f64 resolution; the roots are simple and well separated.
            assert_abs_diff_eq!(*found, expected, epsilon = 1e-12);
        }
        // Only the roots inside the interval.
        assert_eq!(roots_in(&c, 0.2, 0.7, &mut out), 2);
    }

    #[test]
    fn a_constant_has_no_roots_and_a_double_root_is_found_when_exact() {
        let mut out = [0.0_f64; MAX_COEFFICIENTS];
        assert_eq!(roots_in(&[2.0, 0.0, 0.0], 0.0, 1.0, &mut out), 0);
        // (x - 0.5)^2 is exactly zero at 0.5, a critical point.
        assert_eq!(roots_in(&[0.25, -1.0, 1.0], 0.0, 1.0, &mut out), 1);
        assert_eq!(out[0], 0.5);
    }
}
