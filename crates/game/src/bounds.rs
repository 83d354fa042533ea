//! The paper's formulas, computed exactly (PAPER-NOTES.md, with its errata).
//!
//! Rates are per unit time; the target has speed 1, the tracker speed
//! `sigma`; `lambda >= 1` is the localization precision.

/// GreedyTrack's worst-case rate of distance growth in the plane:
/// `1 - sqrt(1 - 1/lambda^2)` (tight: the tangent adversary attains it).
///
/// ```
/// let r = trackability_game::bounds::greedy_rate(2.0);
/// assert!((r - 1.339746e-1).abs() < 1e-7);
/// ```
pub fn greedy_rate(lambda: f64) -> f64 {
    1.0 - (1.0 - 1.0 / (lambda * lambda)).sqrt()
}

/// The tracker speed that cancels the noise: `(1 - 1/lambda^2)^(-1/2)`.
pub fn sigma_star(lambda: f64) -> f64 {
    1.0 / (1.0 - 1.0 / (lambda * lambda)).sqrt()
}

/// The largest alpha that keeps the phase strategy's Gap Invariant against
/// a tracker of speed `sigma`: the root of
/// `alpha = sqrt(5 + 4 sqrt(1 - alpha^2/(4 lambda^2))) - 2 sigma`
/// (erratum 1: the paper's 0.927 replaces a square root by an upper bound).
/// Zero if no positive alpha is feasible.
///
/// ```
/// use trackability_game::bounds::alpha_max;
/// assert!((alpha_max(1.0, 1.0) - 0.9237).abs() < 1e-4);
/// assert!((alpha_max(2.0, 1.0) - 0.9796).abs() < 1e-4);
/// ```
pub fn alpha_max(lambda: f64, sigma: f64) -> f64 {
    let f = |a: f64| {
        (5.0 + 4.0 * (1.0 - a * a / (4.0 * lambda * lambda)).sqrt()).sqrt() - 2.0 * sigma - a
    };
    if f(0.0) <= 0.0 {
        return 0.0;
    }
    let hi_limit = (2.0 * lambda).min(1.0);
    if f(hi_limit) >= 0.0 {
        return hi_limit;
    }
    let (mut lo, mut hi) = (0.0, hi_limit);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) >= 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The phase strategy's guaranteed growth factor `d_{i+1}/d_i` against a
/// tracker of speed `sigma`: the tracker at best walks `2 sigma d_i` from
/// its start straight towards the base midpoint q_c, leaving
/// `sqrt((sqrt(4 - A) + 1 - 2 sigma)^2 + A)`, `A = alpha^2/lambda^2`;
/// for sigma = 1 this is `sqrt(5 - 4 sqrt(1 - alpha^2/(4 lambda^2)))`.
pub fn phase_growth_factor(lambda: f64, alpha: f64, sigma: f64) -> f64 {
    let a = alpha * alpha / (lambda * lambda);
    let axis = (4.0 - a).sqrt() + 1.0 - 2.0 * sigma;
    (axis * axis + a).sqrt()
}

/// The phase strategy's guaranteed per-phase rate (phase length `2 d_i`):
/// `(growth factor - 1) / 2`. Erratum 2: test against this exact value,
/// not the paper's Taylor expression.
///
/// ```
/// let r = trackability_game::bounds::phase_rate(2.0, 0.927, 1.0);
/// assert!((r - 2.652124e-2).abs() < 1e-8);
/// ```
pub fn phase_rate(lambda: f64, alpha: f64, sigma: f64) -> f64 {
    (phase_growth_factor(lambda, alpha, sigma) - 1.0) / 2.0
}

/// The speed up to which the phase target (alpha fixed) still keeps
/// `D(t_i) >= D(0)`: the smaller root of
/// `4 s^2 - (12 - A) s + (8 - A/2) = 0`, `A = alpha^2/lambda^2` (erratum 4).
///
/// ```
/// let s = trackability_game::bounds::sigma_low(2.0, 0.68);
/// assert!((s - 1.015115).abs() < 1e-6);
/// ```
pub fn sigma_low(lambda: f64, alpha: f64) -> f64 {
    let a = alpha * alpha / (lambda * lambda);
    let (qa, qb, qc) = (4.0, -(12.0 - a), 8.0 - a / 2.0);
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0);
    // The smaller root, in the cancellation-free form.
    2.0 * qc / (-qb + disc.sqrt())
}

/// The largest tracker speed in `[1, sigma*(lambda)]` against which the
/// phase target, with alpha = [`alpha_max`]`(lambda, sigma)` chosen per
/// speed from the exact condition, still forces growth: the root of
/// `phase_growth_factor(lambda, alpha_max(lambda, s), s) = 1` (bisection to
/// rounding). `growth(s)` generalises the factor (T8 passes the phases as
/// played); `None` uses [`phase_growth_factor`].
pub fn speed_threshold(lambda: f64, growth: Option<&dyn Fn(f64, f64) -> f64>) -> f64 {
    let g = |s: f64| {
        let a = alpha_max(lambda, s);
        match growth {
            Some(f) => f(a, s),
            None => phase_growth_factor(lambda, a, s),
        }
    };
    let (mut lo, mut hi) = (1.0, sigma_star(lambda));
    if g(lo) <= 1.0 {
        return lo;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 1.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The speed bound's improvement factor: how much of sigma*'s margin over
/// 1 the phase target still defeats, `(sigma* - 1)/(sigma_m - 1)` with
/// `sigma_m` = [`speed_threshold`] (the paper's omitted remark says 5.32
/// for lambda >= 2; computed exactly it is 5.2535 at lambda 2).
///
/// ```
/// let f = trackability_game::bounds::speed_factor(2.0);
/// assert!((f - 5.2535).abs() < 1e-4);
/// let s = trackability_game::bounds::speed_threshold(2.0, None);
/// assert!((s - 1.029447).abs() < 1e-6);
/// ```
pub fn speed_factor(lambda: f64) -> f64 {
    (sigma_star(lambda) - 1.0) / (speed_threshold(lambda, None) - 1.0)
}

/// ModifiedGreedy's per-phase rate bound among obstacles with geodesic
/// error: `2 / (lambda + 1)` (erratum 3 concerns only its proof).
pub fn modified_greedy_rate(lambda: f64) -> f64 {
    2.0 / (lambda + 1.0)
}

/// The gadget target's per-phase rate lower bound among obstacles:
/// `1 / (2 + 2 lambda)`.
pub fn gadget_rate(lambda: f64) -> f64 {
    1.0 / (2.0 + 2.0 * lambda)
}

/// Least-squares slope of `ln y` on `ln x`.
pub fn log_log_slope(xs: &[f64], ys: &[f64]) -> f64 {
    let n = xs.len().min(ys.len()) as f64;
    let lx: Vec<f64> = xs.iter().map(|x| x.ln()).collect();
    let ly: Vec<f64> = ys.iter().map(|y| y.ln()).collect();
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let num: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    num / den
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    /// PAPER-NOTES.md, "Reference values".
    #[test]
    fn reference_table_rates() {
        let rows = [
            (2.0, 1.339746e-01, 2.652124e-02, 0.6667, 0.1667),
            (4.0, 3.175416e-02, 6.691421e-03, 0.4000, 0.1000),
            (8.0, 7.843258e-03, 1.676976e-03, 0.2222, 0.0556),
            (16.0, 1.955036e-03, 4.195063e-04, 0.1176, 0.0294),
        ];
        for (l, greedy, lower, t6, t7) in rows {
            assert_abs_diff_eq!(greedy_rate(l), greedy, epsilon = greedy * 1e-6);
            assert_abs_diff_eq!(phase_rate(l, 0.927, 1.0), lower, epsilon = lower * 1e-6);
            assert_abs_diff_eq!(modified_greedy_rate(l), t6, epsilon = 5e-5);
            assert_abs_diff_eq!(gadget_rate(l), t7, epsilon = 5e-5);
        }
        for (l, ratio) in [(2.0, 5.05), (4.0, 4.75), (8.0, 4.68), (16.0, 4.66)] {
            assert_abs_diff_eq!(
                greedy_rate(l) / phase_rate(l, 0.927, 1.0),
                ratio,
                epsilon = 0.005
            );
        }
    }

    #[test]
    fn reference_table_speeds() {
        for (l, star, low, ratio) in [
            (2.0, 1.154701, 1.015115, 10.23),
            (4.0, 1.032796, 1.003652, 8.98),
            (20.0, 1.001252, 1.000145, 8.66),
        ] {
            assert_abs_diff_eq!(sigma_star(l), star, epsilon = 1e-6);
            assert_abs_diff_eq!(sigma_low(l, 0.68), low, epsilon = 1e-6);
            assert_abs_diff_eq!(
                (sigma_star(l) - 1.0) / (sigma_low(l, 0.68) - 1.0),
                ratio,
                epsilon = 0.01
            );
        }
    }

    #[test]
    fn alpha_max_values_and_erratum() {
        assert_abs_diff_eq!(alpha_max(1.0, 1.0), 0.9237, epsilon = 1e-4);
        assert_abs_diff_eq!(alpha_max(1.5, 1.0), 0.9644, epsilon = 1e-4);
        assert_abs_diff_eq!(alpha_max(2.0, 1.0), 0.9796, epsilon = 1e-4);
        assert_abs_diff_eq!(alpha_max(2.0, sigma_star(2.0)), 0.681, epsilon = 1e-3);
        // 0.927 is not feasible at lambda = 1.
        assert!(alpha_max(1.0, 1.0) < 0.927);
        // The root satisfies its equation.
        let (l, s) = (3.0, 1.0);
        let a = alpha_max(l, s);
        let rhs = (5.0 + 4.0 * (1.0 - a * a / (4.0 * l * l)).sqrt()).sqrt() - 2.0 * s;
        assert_abs_diff_eq!(a, rhs, epsilon = 1e-12);
    }

    #[test]
    fn growth_at_sigma_low_is_at_least_one() {
        for l in [2.0, 4.0, 8.0, 20.0] {
            assert!(phase_growth_factor(l, 0.68, sigma_low(l, 0.68)) >= 1.0);
        }
        assert_abs_diff_eq!(
            phase_growth_factor(2.0, 0.9, 1.0),
            (5.0 - 4.0 * (1.0f64 - 0.81 / 16.0).sqrt()).sqrt(),
            epsilon = 1e-15
        );
    }

    #[test]
    fn slope_of_a_power_law() {
        let xs = [1.0, 2.0, 4.0, 8.0];
        let ys: Vec<f64> = xs.iter().map(|x: &f64| 3.0 * x.powf(-2.0)).collect();
        assert_abs_diff_eq!(log_log_slope(&xs, &ys), -2.0, epsilon = 1e-12);
    }
}
