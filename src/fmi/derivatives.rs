//! Input and output derivatives of Co-Simulation FMUs (FMI 2.0.4 section 4.2.1), model-side
//! helpers for [`super::FmuModel::set_real_input_derivative`] and
//! [`super::FmuModel::get_real_output_derivative`].
//!
//! - [`InputDerivatives`]: the derivatives a master set for Real inputs at a communication
//!   point; the model evaluates the input inside the step as the Taylor polynomial
//!   `u(t_c + tau) = u(t_c) + sum_k u^(k)(t_c) tau^k / k!` ([`taylor`]).
//! - [`SubstepHistory`]: a model's outputs at its internal sub-steps over the last communication
//!   step; the output derivatives at the step's end are those of the polynomial through these
//!   values (Lagrange interpolation, degree up to the model's maxOutputDerivativeOrder), so a
//!   master that re-expands that polynomial about the step's start recovers the sub-step values
//!   exactly (to rounding).

use std::cell::RefCell;

use serde::{Deserialize, Serialize};

/// `x0 + sum_{k>=1} d[k-1] tau^k / k!`.
pub(crate) fn taylor(x0: f64, d: &[f64], tau: f64) -> f64 {
    let mut sum = x0;
    let mut term = 1.0;
    for (k, dk) in d.iter().enumerate() {
        term *= tau / (k + 1) as f64;
        sum += dk * term;
    }
    sum
}

/// Derivatives of Real inputs set by the master for the next step, orders 1..=`max_order`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct InputDerivatives {
    max_order: usize,
    /// Per input slot: derivatives of orders 1..=max_order (zeros when not set).
    values: Vec<Vec<f64>>,
    any: bool,
    /// The highest order set since the last [`InputDerivatives::clear`] (0: none): the Taylor
    /// sums stop there, the orders above being zero.
    #[serde(default)]
    top: usize,
}

impl InputDerivatives {
    /// Room for `inputs` input slots and orders up to `max_order`.
    pub(crate) fn new(inputs: usize, max_order: usize) -> Self {
        Self {
            max_order,
            values: vec![vec![0.0; max_order]; inputs],
            any: false,
            top: 0,
        }
    }

    /// Set derivative `order` (1..=max_order) of input slot `slot`.
    pub(crate) fn set(&mut self, slot: usize, order: usize, value: f64) -> Result<(), String> {
        if order == 0 || order > self.max_order {
            return Err(format!(
                "derivative order {order}: this FMU takes input derivatives of orders 1 to {}",
                self.max_order
            ));
        }
        if !value.is_finite() {
            return Err(format!(
                "derivative of order {order} = {value}: must be finite"
            ));
        }
        let row = self
            .values
            .get_mut(slot)
            .ok_or_else(|| format!("input slot {slot} out of range"))?;
        row[order - 1] = value;
        self.any = true;
        self.top = self.top.max(order);
        Ok(())
    }

    /// Whether any derivative is set.
    pub(crate) fn is_set(&self) -> bool {
        self.any
    }

    /// The derivatives of slot `slot`, orders 1..=max_order.
    pub fn of(&self, slot: usize) -> &[f64] {
        &self.values[slot]
    }

    /// Input slot `slot` with value `x0` at the communication point, `tau` s later (the Taylor
    /// sum up to the highest order set: the same value as over every order, whose terms above
    /// are zero).
    pub fn value(&self, slot: usize, x0: f64, tau: f64) -> f64 {
        if self.any {
            taylor(x0, &self.values[slot][..self.top], tau)
        } else {
            x0
        }
    }

    /// The Taylor weights `tau^k / k!`, k = 1..=the highest order set, into `weights` (room for
    /// `max_order`), computed once for every slot evaluated at the same `tau` by
    /// [`InputDerivatives::value_with`]; the number of weights.
    pub(crate) fn weights(&self, tau: f64, weights: &mut [f64]) -> usize {
        let mut term = 1.0;
        for (k, w) in weights.iter_mut().take(self.top).enumerate() {
            // As in [`taylor`], so that both give the same bits.
            term *= tau / (k + 1) as f64;
            *w = term;
        }
        self.top
    }

    /// As [`InputDerivatives::value`], from the weights of [`InputDerivatives::weights`] at the
    /// same `tau`: `x0 + sum_k d[k] w[k]`, the same sum in the same order.
    pub(crate) fn value_with(&self, slot: usize, x0: f64, weights: &[f64]) -> f64 {
        if !self.any {
            return x0;
        }
        let mut sum = x0;
        for (d, w) in self.values[slot].iter().zip(weights) {
            sum += d * w;
        }
        sum
    }

    /// Forget every derivative (zero-order hold until new ones are set).
    pub(crate) fn clear(&mut self) {
        if self.any {
            for row in &mut self.values {
                row[..self.top].fill(0.0);
            }
            self.any = false;
            self.top = 0;
        }
    }
}

/// A model's outputs at the internal sub-steps of the last communication step.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct SubstepHistory {
    /// Sub-step times (s), increasing; the last is the current time.
    times: Vec<f64>,
    /// `values[i]`: the outputs at `times[i]`.
    values: Vec<Vec<f64>>,
    /// The derivatives of every order of the interpolating polynomial of the recorded points, per
    /// output column, computed at the first derivative asked of the column (a master asks every
    /// order of every output once a step, so one pass per column serves them all); forgotten
    /// whenever a point is recorded. Not part of the state: a restored copy computes them again,
    /// to the same bits.
    #[serde(skip)]
    polynomials: RefCell<Polynomials>,
}

/// [`SubstepHistory`]'s cache: for `max_degree`, the interpolation nodes (shared by every
/// column) and, per column, whether it is computed and the derivatives `p^(k)(t_end)`,
/// `k = 0..MAX_NODES` (entry 0 unused).
#[derive(Debug, Clone, Default)]
struct Polynomials {
    max_degree: usize,
    nodes: Option<Nodes>,
    computed: Vec<bool>,
    derivatives: Vec<[f64; MAX_NODES]>,
}

/// The interpolation nodes of the recorded points and the factors of the derivatives, the same
/// for every column: `count` nodes at `index` (both ends included, evenly spread), their
/// normalised times `s = (t - t_end) / scale`, and `k!` and `scale^k` per order `k`.
#[derive(Debug, Clone)]
struct Nodes {
    count: usize,
    index: [usize; MAX_NODES],
    s: [f64; MAX_NODES],
    factorial: [f64; MAX_NODES],
    scale_power: [f64; MAX_NODES],
}

/// The recorded points only (the cache of polynomials derives from them).
impl PartialEq for SubstepHistory {
    fn eq(&self, other: &Self) -> bool {
        self.times == other.times && self.values == other.values
    }
}

impl SubstepHistory {
    /// Forget the previous step; `t0`, `outputs`: the start of the new one.
    pub fn start(&mut self, t0: f64, outputs: &[f64]) {
        self.times.clear();
        self.push_into_cleared(t0, outputs);
    }

    fn push_into_cleared(&mut self, t: f64, outputs: &[f64]) {
        let cache = self.polynomials.get_mut();
        cache.computed.fill(false);
        cache.nodes = None;
        let i = self.times.len();
        self.times.push(t);
        if self.values.len() <= i {
            self.values.push(outputs.to_vec());
        } else {
            self.values[i].clear();
            self.values[i].extend_from_slice(outputs);
        }
    }

    /// The outputs at the end of the next sub-step.
    pub(crate) fn push(&mut self, t: f64, outputs: &[f64]) {
        self.push_into_cleared(t, outputs);
    }

    /// Sub-step points recorded (0 before the first step).
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether nothing is recorded.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Derivative `order` (>= 1) at the last point of output `column`, from the polynomial of
    /// degree `d = min(points - 1, max_degree)` through `d + 1` points spread evenly over the
    /// step (all points when there are at most `max_degree + 1`); 0 when `order > d` or before
    /// any step.
    pub(crate) fn derivative(&self, column: usize, order: usize, max_degree: usize) -> f64 {
        let mut out = [0.0];
        self.derivative_run(column, order, max_degree, &mut out);
        out[0]
    }

    /// [`SubstepHistory::derivative`] of `order` for the columns `first..first + out.len()`
    /// into `out`, with one look at the cache for all of them (a master asks an order of a
    /// block of outputs in one call).
    pub(crate) fn derivative_run(
        &self,
        first: usize,
        order: usize,
        max_degree: usize,
        out: &mut [f64],
    ) {
        let points = self.times.len();
        let degree = points.saturating_sub(1).min(max_degree);
        if points < 2 || order == 0 || order > degree {
            out.fill(0.0);
            return;
        }
        let mut guard = self.polynomials.borrow_mut();
        let cache = &mut *guard;
        if cache.max_degree != max_degree {
            cache.max_degree = max_degree;
            cache.computed.fill(false);
            cache.nodes = None;
        }
        let end = first + out.len();
        if cache.computed.len() < end {
            cache.computed.resize(end, false);
            cache.derivatives.resize(end, [0.0; MAX_NODES]);
        }
        let nodes = cache.nodes.get_or_insert_with(|| self.nodes(degree));
        for (column, o) in (first..end).zip(out.iter_mut()) {
            if !cache.computed[column] {
                cache.derivatives[column] = self.column_derivatives(nodes, column);
                cache.computed[column] = true;
            }
            *o = cache.derivatives[column][order];
        }
    }

    /// The nodes of the polynomial of `degree` (>= 1) through the recorded points.
    fn nodes(&self, degree: usize) -> Nodes {
        let last = self.times.len() - 1;
        let t_end = self.times[last];
        let scale = (t_end - self.times[0]).abs().max(f64::MIN_POSITIVE);
        let count = (degree + 1).min(MAX_NODES);
        let mut nodes = Nodes {
            count,
            index: [0; MAX_NODES],
            s: [0.0; MAX_NODES],
            factorial: [1.0; MAX_NODES],
            scale_power: [1.0; MAX_NODES],
        };
        for j in 0..count {
            let i = if j == count - 1 {
                last
            } else {
                (j * last + (count - 1) / 2) / (count - 1)
            };
            nodes.index[j] = i;
            nodes.s[j] = (self.times[i] - t_end) / scale;
        }
        for k in 1..count {
            nodes.factorial[k] = nodes.factorial[k - 1] * k as f64;
            nodes.scale_power[k] = scale.powi(k as i32);
        }
        nodes
    }

    /// `p^(k)(t_end)` for `k = 1..nodes.count - 1` (entry 0 and those above are 0) of the
    /// polynomial through the points of `column` at `nodes`.
    fn column_derivatives(&self, nodes: &Nodes, column: usize) -> [f64; MAX_NODES] {
        let mut y = [0.0; MAX_NODES];
        for (yj, &i) in y.iter_mut().zip(&nodes.index).take(nodes.count) {
            *yj = self.values[i][column];
        }
        let c = monomial_coefficients(&nodes.s, &y, nodes.count);
        // p(s) = sum c_k s^k with s = (t - t_end) / scale: p^(k)(t_end) = k! c_k / scale^k.
        let mut out = [0.0; MAX_NODES];
        for k in 1..nodes.count {
            out[k] = nodes.factorial[k] * c[k] / nodes.scale_power[k];
        }
        out
    }
}

/// Most interpolation nodes [`SubstepHistory::derivative`] uses (degree 15).
pub(crate) const MAX_NODES: usize = 16;

/// Coefficients `c` of `p(s) = sum_k c_k s^k` through the points `(s_j, y_j)` (distinct `s`):
/// Newton divided differences, then expansion of the Newton form.
/// The nodes are `s[..n]`, the values `y[..n]` (`1 <= n <= MAX_NODES`; entries beyond are
/// ignored, `n` above `MAX_NODES` is taken as `MAX_NODES`). Dispatched to [`newton_to_monomial`] with `n` as a constant: with loop bounds known
/// at compile time the small loops are unrolled (a degree-4 fit took ~500 instructions with
/// run-time bounds, the vectorised loops' set-up dominating trip counts of 1 to 4). The same
/// operations in the same order for every `n`, so the same bits.
fn monomial_coefficients(s: &[f64; MAX_NODES], y: &[f64; MAX_NODES], n: usize) -> [f64; MAX_NODES] {
    match n {
        0 | 1 => newton_to_monomial::<1>(s, y),
        2 => newton_to_monomial::<2>(s, y),
        3 => newton_to_monomial::<3>(s, y),
        4 => newton_to_monomial::<4>(s, y),
        5 => newton_to_monomial::<5>(s, y),
        6 => newton_to_monomial::<6>(s, y),
        7 => newton_to_monomial::<7>(s, y),
        8 => newton_to_monomial::<8>(s, y),
        9 => newton_to_monomial::<9>(s, y),
        10 => newton_to_monomial::<10>(s, y),
        11 => newton_to_monomial::<11>(s, y),
        12 => newton_to_monomial::<12>(s, y),
        13 => newton_to_monomial::<13>(s, y),
        14 => newton_to_monomial::<14>(s, y),
        15 => newton_to_monomial::<15>(s, y),
        _ => newton_to_monomial::<MAX_NODES>(s, y),
    }
}

/// [`monomial_coefficients`] for `N` nodes: Newton divided differences, then expansion of the
/// Newton form by Horner's scheme.
fn newton_to_monomial<const N: usize>(
    s: &[f64; MAX_NODES],
    y: &[f64; MAX_NODES],
) -> [f64; MAX_NODES] {
    let mut dd = [0.0; N];
    dd.copy_from_slice(&y[..N]);
    for level in 1..N {
        for i in (level..N).rev() {
            dd[i] = (dd[i] - dd[i - 1]) / (s[i] - s[i - level]);
        }
    }
    // Horner on the Newton form: p = dd[N-1]; p = p (s - s_i) + dd[i] for i = N-2..0.
    let mut c = [0.0; MAX_NODES];
    c[0] = dd[N - 1];
    // c has `len` = N - 1 - i coefficients before multiplying by (s - s_i): c <- c (s - s_i) + dd[i]
    for i in (0..N - 1).rev() {
        let len = N - 1 - i;
        for k in (1..=len).rev() {
            c[k] = c[k - 1] - s[i] * c[k];
        }
        c[0] = -s[i] * c[0] + dd[i];
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_derivatives_are_exact_and_reexpand_to_the_substep_values() {
        // A cubic sampled at 5 sub-steps: derivatives of every order at the end are the cubic's.
        // Written in s = (t - t0) / span so that every term is of order one over the step (the
        // derivatives a sub-step history can resolve).
        let (t0, dt) = (1.0, 2e-5);
        let span = 4.0 * dt;
        let p = |t: f64| {
            let s = (t - t0) / span;
            3.0 - 2.0 * s + 0.5 * s * s + 7.0 * s * s * s
        };
        let dp = [
            |s: f64, span: f64| (-2.0 + s + 21.0 * s * s) / span,
            |s: f64, span: f64| (1.0 + 42.0 * s) / (span * span),
            |_s: f64, span: f64| 42.0 / (span * span * span),
        ];
        let mut h = SubstepHistory::default();
        h.start(t0, &[p(t0)]);
        for i in 1..=4 {
            let t = t0 + i as f64 * dt;
            h.push(t, &[p(t)]);
        }
        let t1 = t0 + 4.0 * dt;
        for (k, d) in dp.iter().enumerate() {
            let got = h.derivative(0, k + 1, 8);
            let want = d(1.0, span);
            assert!(
                (got - want).abs() < 1e-6 * want.abs(),
                "order {}: {got} vs {want}",
                k + 1
            );
        }
        // The fourth derivative of a cubic is rounding only: its term over the step is nothing.
        let fourth = h.derivative(0, 4, 8) * span.powi(4) / 24.0;
        assert!(fourth.abs() < 1e-9, "{fourth}");
        // Taylor about t1 evaluated back at the sub-steps gives the values.
        let d: Vec<f64> = (1..=4).map(|k| h.derivative(0, k, 8)).collect();
        for i in 0..=4 {
            let t = t0 + i as f64 * dt;
            let back = taylor(p(t1), &d, t - t1);
            assert!((back - p(t)).abs() < 1e-9, "{back} vs {}", p(t));
        }
        // Degree limited to 1: the chord slope.
        let slope = (p(t1) - p(t0)) / (t1 - t0);
        assert!((h.derivative(0, 1, 1) - slope).abs() < 1e-6 * slope.abs());
        assert_eq!(h.derivative(0, 2, 1), 0.0);
    }

    #[test]
    fn a_new_point_replaces_the_polynomial_asked_before() {
        // The derivatives of the cached polynomial must not survive a new point: after the push
        // they are those of a history recorded in one go.
        let f = |t: f64| (3.0 * t).sin();
        let ts = [0.0, 0.1, 0.2, 0.3];
        let mut grown = SubstepHistory::default();
        grown.start(ts[0], &[f(ts[0]), 1.0]);
        for &t in &ts[1..3] {
            grown.push(t, &[f(t), 1.0]);
        }
        let before = grown.derivative(0, 1, 8);
        grown.push(ts[3], &[f(ts[3]), 1.0]);
        let mut fresh = SubstepHistory::default();
        fresh.start(ts[0], &[f(ts[0]), 1.0]);
        for &t in &ts[1..] {
            fresh.push(t, &[f(t), 1.0]);
        }
        for order in 1..=3 {
            assert_eq!(
                grown.derivative(0, order, 8).to_bits(),
                fresh.derivative(0, order, 8).to_bits()
            );
        }
        assert_ne!(before, grown.derivative(0, 1, 8));
        assert_eq!(grown, fresh);
    }

    #[test]
    fn uneven_substeps_interpolate_at_their_own_times() {
        // A cubic at uneven times (no model records these, a restored or hand-built history
        // might): the derivatives at the end are the cubic's, from nodes at the actual times.
        let p = |t: f64| 1.0 + 2.0 * t - 30.0 * t * t + 500.0 * t * t * t;
        let ts = [0.0, 0.01, 0.03, 0.06];
        let mut h = SubstepHistory::default();
        h.start(ts[0], &[p(ts[0])]);
        for &t in &ts[1..] {
            h.push(t, &[p(t)]);
        }
        let t = 0.06;
        let want = [2.0 - 60.0 * t + 1500.0 * t * t, -60.0 + 3000.0 * t, 3000.0];
        for (k, w) in want.iter().enumerate() {
            let got = h.derivative(0, k + 1, 8);
            assert!(
                (got - w).abs() < 1e-9 * w.abs(),
                "order {}: {got} vs {w}",
                k + 1
            );
        }
    }

    #[test]
    fn a_run_of_columns_gives_each_columns_derivatives() {
        // Three columns of different polynomials over five sub-steps; a run asked first (cold
        // cache), in pieces and past the degree gives what the columns asked one by one give.
        let ts: Vec<f64> = (0..5).map(|i| 1.0 + i as f64 * 2e-5).collect();
        let row = |t: f64| {
            let s = (t - 1.0) / 8e-5;
            [s * s, 1.0 - 3.0 * s + s * s * s, 2.0 * s * s * s * s]
        };
        let mut h = SubstepHistory::default();
        h.start(ts[0], &row(ts[0]));
        for &t in &ts[1..] {
            h.push(t, &row(t));
        }
        let fresh = h.clone();
        for order in 0..=6 {
            let each: Vec<u64> = (0..3)
                .map(|c| fresh.clone().derivative(c, order, 8).to_bits())
                .collect();
            let mut run = [0.0; 3];
            h.clone().derivative_run(0, order, 8, &mut run);
            assert_eq!(run.map(f64::to_bits).to_vec(), each, "order {order}");
            let mut tail = [0.0; 2];
            h.derivative_run(1, order, 8, &mut tail);
            assert_eq!(tail.map(f64::to_bits).to_vec(), each[1..], "order {order}");
        }
        // not all zero: the second derivative of s^2 over (8e-5 s)^2
        let mut second = [0.0; 3];
        h.derivative_run(0, 2, 8, &mut second);
        assert!(
            (second[0] - 2.0 / 6.4e-9).abs() < 1e-6 * second[0],
            "{second:?}"
        );
    }

    #[test]
    fn input_derivatives_follow_the_taylor_polynomial_and_are_refused_beyond_the_order() {
        let mut d = InputDerivatives::new(2, 2);
        assert_eq!(d.value(1, 5.0, 0.1), 5.0);
        d.set(1, 1, 2.0).unwrap();
        d.set(1, 2, 4.0).unwrap();
        assert!((d.value(1, 5.0, 0.1) - (5.0 + 0.2 + 0.02)).abs() < 1e-15);
        assert_eq!(d.value(0, 1.0, 0.1), 1.0);
        assert!(d.set(0, 3, 1.0).unwrap_err().contains("orders 1 to 2"));
        assert!(d.set(0, 1, f64::NAN).is_err());
        d.clear();
        assert_eq!(d.value(1, 5.0, 0.1), 5.0);
    }
}
