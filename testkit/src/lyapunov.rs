//! The accounting of the sampled Lyapunov identity of a Slotine-Li law (Eq. (6) of the paper
//! under a held command), period by period and over a run.
//!
//! Over a control period `h` the command is held and the estimates take their Euler step `d`;
//! with `f = dS/dt` for the tracking part `S` of `V`, exactly
//! `V_(k+1) - V_k = -h s_kᵀ K_D s_k + ∫_0^h (f(t) - f_k) dt - ½ dᵀ Γ⁻¹ d`. The trapezoid rule
//! gives the integral as `h/2 (f(t_(k+1)-) - f_k)` with remainder `-h³/12 f''(ξ)`, so a law that
//! is Eq. (6) sampled leaves, after those explicit terms, at most `h³/12 max|f''|` (doubled for
//! the sampling of the maximum) and roundings. The tests that use this derive it for their plant.

/// One control period's terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accounting {
    /// `V_(k+1) - V_k + h s_kᵀ K_D s_k`: the departure from Eq. (6)'s decrease.
    pub excess: f64,
    /// The trapezoid rule's integral `h/2 (f(t_(k+1)-) - f_k)`.
    pub trapezoid: f64,
    /// The estimates' step's term `½ dᵀ Γ⁻¹ d` (`h²/2 |Y_kᵀ s_k|²_Γ`).
    pub adaptation: f64,
    /// The bound `h³/12 max|f''|` on the trapezoid's remainder, `max|f''|` from the second
    /// differences of the sub-step samples.
    pub remainder: f64,
    /// `h max|f|`, the scale of the integral's terms (for rounding allowances).
    pub power: f64,
    /// The allowance for the test's own roundings, `64 eps (V_k + V_(k+1) + h max|f|)` (a few
    /// dozen operations on values up to those); a test adds what else its plant needs.
    pub rounding: f64,
    /// `h s_kᵀ K_D s_k`.
    pub dissipated: f64,
}

impl Accounting {
    /// The terms of a period of `h` over which `V` went from `before` to `after` and
    /// `h s_kᵀ K_D s_k` was `dissipated`, with `f` sampled at the period's start, its equally
    /// spaced sub-step points and its end (at least three samples), and the estimates' step's
    /// `adaptation` term `½ dᵀ Γ⁻¹ d`.
    ///
    /// # Panics
    /// With fewer than three samples of `f` (no second difference).
    #[must_use]
    pub fn new(
        h: f64,
        (before, after): (f64, f64),
        f: &[f64],
        dissipated: f64,
        adaptation: f64,
    ) -> Self {
        assert!(f.len() >= 3, "a second difference needs three samples of f");
        let (first, last) = (f[0], f[f.len() - 1]);
        let dt = h / (f.len() - 1) as f64;
        let curvature = f
            .windows(3)
            .map(|w| ((w[2] - 2.0 * w[1] + w[0]) / (dt * dt)).abs())
            .fold(0.0, f64::max);
        let power = h * f.iter().map(|x| x.abs()).fold(0.0, f64::max);
        Self {
            excess: after - before + dissipated,
            trapezoid: 0.5 * h * (last - first),
            adaptation,
            remainder: h.powi(3) / 12.0 * curvature,
            power,
            rounding: 64.0 * f64::EPSILON * (before + after + power),
            dissipated,
        }
    }

    /// The explicit discretisation terms, `trapezoid - adaptation`.
    #[must_use]
    pub fn predicted(&self) -> f64 {
        self.trapezoid - self.adaptation
    }

    /// What the excess may depart from its prediction by: `2 remainder + rounding`.
    #[must_use]
    pub fn bound(&self) -> f64 {
        2.0 * self.remainder + self.rounding
    }
}

/// A run's periods, summed: whether each held its bound, and how the discretisation's share of
/// the decrease compares between runs at two periods.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tally {
    /// The largest `|excess - predicted| / bound` of a period: at most 1 where every period holds
    /// the identity.
    pub worst: f64,
    /// `Σ bound`.
    pub bound: f64,
    /// `D = Σ h sᵀ K_D s`, Eq. (6)'s decrease over the run.
    pub dissipated: f64,
    /// `Σ excess = V(T) - V(0) + D`.
    pub excess: f64,
    /// `Σ (|trapezoid| + adaptation)`, the explicit terms' sizes.
    pub explicit: f64,
}

impl Tally {
    /// Adds period `p`.
    pub fn add(&mut self, p: &Accounting) {
        let residual = p.excess - p.predicted();
        self.worst = self.worst.max(residual.abs() / p.bound());
        self.bound += p.bound();
        self.dissipated += p.dissipated;
        self.excess += p.excess;
        self.explicit += p.trapezoid.abs() + p.adaptation;
    }

    /// The discretisation's share of the decrease, `(explicit + bound) / D`: it bounds
    /// `|V(0) - V(T) - D| / D` by the per-period checks, and is first order in `h`.
    #[must_use]
    pub fn share(&self) -> f64 {
        (self.explicit + self.bound) / self.dissipated
    }

    /// `Σ excess / D`: `V(T) - V(0) = (this - 1) D`, so `V` fell where it is below 1.
    #[must_use]
    pub fn excess_share(&self) -> f64 {
        self.excess / self.dissipated
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `f(t) = t²` over `h = 1` sampled at 0, 0.5 and 1: the trapezoid gives `½ (1 - 0)` for its
    /// integral `1/3`, whose remainder `h³/12 f'' = 1/6` is exactly that error.
    #[test]
    fn a_quadratic_has_the_trapezoid_remainder_bound_exactly() {
        let p = Accounting::new(1.0, (2.0, 1.5), &[0.0, 0.25, 1.0], 0.75, 0.125);
        assert_eq!(p.trapezoid, 0.5);
        assert_eq!(p.remainder, 1.0 / 6.0);
        // To a rounding of the subtraction.
        assert!((p.trapezoid - p.remainder - 1.0 / 3.0).abs() <= f64::EPSILON);
        assert_eq!((p.excess, p.predicted(), p.power), (0.25, 0.375, 1.0));
        assert_eq!(p.rounding, 64.0 * f64::EPSILON * 4.5);
    }

    #[test]
    fn a_run_sums_its_periods_and_keeps_the_worst() {
        let held = Accounting { excess: 1.0, trapezoid: 1.5, adaptation: 0.5, ..zero(1.0) };
        let missed = Accounting { excess: -1.0, trapezoid: -1.0, adaptation: 0.5, ..zero(2.0) };
        let mut run = Tally::default();
        run.add(&held);
        run.add(&missed);
        // Residuals 0 and 0.5 against bounds 2 and 4.
        assert_eq!((run.worst, run.bound, run.dissipated), (0.125, 6.0, 3.0));
        assert_eq!((run.excess, run.explicit), (0.0, 3.5));
        assert_eq!((run.share(), run.excess_share()), (9.5 / 3.0, 0.0));
    }

    /// A period with nothing but `remainder` and `dissipated` equal to `x`.
    fn zero(x: f64) -> Accounting {
        Accounting {
            excess: 0.0,
            trapezoid: 0.0,
            adaptation: 0.0,
            remainder: x,
            power: 0.0,
            rounding: 0.0,
            dissipated: x,
        }
    }
}
