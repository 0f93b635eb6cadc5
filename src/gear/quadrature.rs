//! Gauss–Legendre quadrature on an interval.
//!
//! The nodes are the roots of the Legendre polynomial P_n, found by Newton's method from the
//! asymptotic first guess x_i = cos(pi (i - 1/4) / (n + 1/2)); the weights are
//! w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2) (Abramowitz & Stegun, Handbook of Mathematical Functions,
//! 25.4.29; the same Newton scheme as Golub & Welsch's check values). An n-point rule integrates
//! polynomials of degree 2n - 1 exactly; for the smooth integrands of the potential energy method
//! it converges exponentially.

/// An n-point Gauss–Legendre rule on [-1, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

/// Legendre polynomial P_n(x) and its derivative, by the three-term recurrence
/// (k + 1) P_{k+1} = (2k + 1) x P_k - k P_{k-1}.
fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p_prev, mut p) = (1.0, x);
    for k in 1..n {
        let k = k as f64;
        let p_next = ((2.0 * k + 1.0) * x * p - k * p_prev) / (k + 1.0);
        p_prev = p;
        p = p_next;
    }
    let dp = n as f64 * (x * p - p_prev) / (x * x - 1.0);
    (p, dp)
}

impl GaussLegendre {
    /// The rule with `n >= 1` points (n = 0 is taken as 1).
    pub fn new(n: usize) -> Self {
        let n = n.max(1);
        if n == 1 {
            return Self {
                nodes: vec![0.0],
                weights: vec![2.0],
            };
        }
        let mut nodes = Vec::with_capacity(n);
        let mut weights = Vec::with_capacity(n);
        for i in 1..=n {
            let mut x = (std::f64::consts::PI * (i as f64 - 0.25) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (p, dp) = legendre_with_derivative(n, x);
                let step = p / dp;
                x -= step;
                if step.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre_with_derivative(n, x);
            nodes.push(x);
            weights.push(2.0 / ((1.0 - x * x) * dp * dp));
        }
        Self { nodes, weights }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false: a rule has at least one point.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Calls `f(x, w)` for every node mapped to [lo, hi] with its weight scaled by (hi - lo)/2,
    /// so that the sum of w f(x) approximates the integral of f over [lo, hi].
    pub(crate) fn for_each_node(&self, lo: f64, hi: f64, mut f: impl FnMut(f64, f64)) {
        let half = 0.5 * (hi - lo);
        let mid = 0.5 * (hi + lo);
        for (&x, &w) in self.nodes.iter().zip(&self.weights) {
            f(mid + half * x, half * w);
        }
    }

    /// Integral of `f` over [lo, hi].
    pub fn integrate(&self, lo: f64, hi: f64, f: impl Fn(f64) -> f64) -> f64 {
        let mut sum = 0.0;
        self.for_each_node(lo, hi, |x, w| sum += w * f(x));
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials_up_to_degree_2n_minus_1() {
        // Integral of x^k over [0, 2] is 2^(k+1)/(k+1) (elementary calculus).
        for n in 1..=12 {
            let rule = GaussLegendre::new(n);
            for k in 0..2 * n {
                let exact = 2f64.powi(k as i32 + 1) / (k as f64 + 1.0);
                let got = rule.integrate(0.0, 2.0, |x| x.powi(k as i32));
                assert!(
                    (got - exact).abs() <= 1e-13 * exact,
                    "n={n} k={k}: {got} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn five_point_nodes_match_the_tabulated_values() {
        // Abramowitz & Stegun Table 25.4: n = 5 nodes 0, +-0.538469310105683, +-0.906179845938664,
        // weights 0.568888888888889, 0.478628670499366, 0.236926885056189.
        let rule = GaussLegendre::new(5);
        let mut nodes = rule.nodes.clone();
        nodes.sort_by(f64::total_cmp);
        let expected = [
            -0.906179845938664,
            -0.538469310105683,
            0.0,
            0.538469310105683,
        ];
        for (a, b) in nodes.iter().zip(expected) {
            assert!((a - b).abs() < 1e-14, "{a} vs {b}");
        }
        let w_mid = rule.weights[rule.nodes.iter().position(|x| x.abs() < 1e-12).unwrap()];
        assert!((w_mid - 0.568888888888889).abs() < 1e-14);
    }
}
