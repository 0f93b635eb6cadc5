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
    /// The interpolating polynomials of the recorded points, per output column, computed at the
    /// first derivative asked of the column (a master asks every order of every output once a
    /// step); forgotten whenever a point is recorded. Not part of the state: a restored copy
    /// computes them again, to the same bits.
    #[serde(skip)]
    polynomials: RefCell<Polynomials>,
}

/// [`SubstepHistory`]'s cache: for `max_degree`, the monomial coefficients of each column.
#[derive(Debug, Clone, Default)]
struct Polynomials {
    max_degree: usize,
    columns: Vec<Option<[f64; MAX_NODES]>>,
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
        self.polynomials.get_mut().columns.fill(None);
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
        let points = self.times.len();
        if points < 2 || order == 0 {
            return 0.0;
        }
        let degree = (points - 1).min(max_degree);
        if order > degree {
            return 0.0;
        }
        let last = points - 1;
        let t_end = self.times[last];
        let scale = (t_end - self.times[0]).abs().max(f64::MIN_POSITIVE);
        let mut cache = self.polynomials.borrow_mut();
        if cache.max_degree != max_degree {
            cache.max_degree = max_degree;
            cache.columns.fill(None);
        }
        if cache.columns.len() <= column {
            cache.columns.resize(column + 1, None);
        }
        let c = *cache.columns[column].get_or_insert_with(|| {
            // Indices of the interpolation nodes: evenly spread, both ends included.
            let mut s = [0.0; MAX_NODES];
            let mut y = [0.0; MAX_NODES];
            let nodes = (degree + 1).min(MAX_NODES);
            for (j, (sj, yj)) in s.iter_mut().zip(y.iter_mut()).take(nodes).enumerate() {
                let i = (j * last + (nodes - 1) / 2) / (nodes - 1);
                let i = if j == nodes - 1 { last } else { i };
                *sj = (self.times[i] - t_end) / scale;
                *yj = self.values[i][column];
            }
            monomial_coefficients(&s[..nodes], &y[..nodes])
        });
        // p(s) = sum c_k s^k with s = (t - t_end) / scale: p^(k)(t_end) = k! c_k / scale^k.
        let mut factorial = 1.0;
        for k in 1..=order {
            factorial *= k as f64;
        }
        factorial * c[order] / scale.powi(order as i32)
    }
}

/// Most interpolation nodes [`SubstepHistory::derivative`] uses (degree 15).
pub(crate) const MAX_NODES: usize = 16;

/// Coefficients `c` of `p(s) = sum_k c_k s^k` through the points `(s_j, y_j)` (distinct `s`):
/// Newton divided differences, then expansion of the Newton form.
fn monomial_coefficients(s: &[f64], y: &[f64]) -> [f64; MAX_NODES] {
    let n = s.len();
    let mut dd = [0.0; MAX_NODES];
    dd[..n].copy_from_slice(y);
    for level in 1..n {
        for i in (level..n).rev() {
            dd[i] = (dd[i] - dd[i - 1]) / (s[i] - s[i - level]);
        }
    }
    // Horner on the Newton form: p = dd[n-1]; p = p (s - s_i) + dd[i] for i = n-2..0.
    let mut c = [0.0; MAX_NODES];
    c[0] = dd[n - 1];
    // c has `len` = n - 1 - i coefficients before multiplying by (s - s_i): c <- c (s - s_i) + dd[i]
    for i in (0..n - 1).rev() {
        let len = n - 1 - i;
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
