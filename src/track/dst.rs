//! Type-I discrete sine transform by FFT, with plans, twiddles and buffers made once (no
//! allocation per call).
//!
//! `F_k = sum_{j=1..N} y_j sin(pi j k / n)`, `k = 1..N`, with `n = N + 1`. The DST-I is its own
//! inverse up to the factor `2 / n`.
//!
//! **Even `n`** (the track makes `n` a power of two times a power of three): the odd symmetry and
//! the realness are both used, so one DST-I costs one complex FFT of length `n / 2` (the
//! `sinft` construction of Press et al., Numerical Recipes, section 12.3). With
//! `t_j = sin(pi j / n) (y_j + y_{n-j}) + (y_j - y_{n-j}) / 2` and its real DFT
//! `T_k = sum_j t_j exp(+2 pi i j k / n) = R_k + i I_k`:
//! `F_{2k} = I_k`, `F_1 = R_0 / 2`, `F_{2k+1} = F_{2k-1} + R_k` (the symmetric part of `t` gives the
//! differences of the odd outputs, the antisymmetric part the even ones). The real DFT of length
//! `n` comes from a complex FFT of `z_m = t_{2m} + i t_{2m+1}` (length `n/2`) by the usual split.
//!
//! **Two transforms at once** ([`Dst1::transform_complex`], even `n`): the DST-I is real-linear,
//! so the transform of `c = x + i w` is `F(x) + i F(w)`. With `t` the fold above applied to `c`
//! (now complex) and `C_k = sum_j t_j exp(-2 pi i j k / n)` its complex FFT of length `n`, the real
//! DFTs of the two real folds are `X_k = (C_k + conj C_{n-k}) / 2`, `W_k = (C_k - conj C_{n-k}) / (2 i)`,
//! and the output rules above become, for both at once, `F_{2k} = i (C_k - C_{n-k}) / 2`,
//! `F_1 = C_0 / 2`, `F_{2k+1} = F_{2k-1} + (C_k + C_{n-k}) / 2`: no twiddle factors, one FFT of
//! length `n` instead of two of length `n / 2` with their twiddled unfolds. The factor `1/2` is
//! applied to `t` (exact, a power of two).
//!
//! **Odd `n`**: the odd extension `(0, y_1..y_N, 0, -y_N..-y_1)` of length `2 n` has the DFT
//! `-2 i F_k`; a complex FFT of length `2 n` is used.

use std::sync::Arc;

use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};

/// A planned DST-I of size `N` (the number of sleepers).
#[derive(Clone)]
pub struct Dst1 {
    n_out: usize,
    fft: Arc<dyn Fft<f64>>,
    /// FFT buffer: length `n / 2` (even `n`) or `2 n` (odd `n`).
    buffer: Vec<Complex64>,
    scratch: Vec<Complex64>,
    /// Even `n`: `sin(pi j / n)`, `j = 0..n`.
    sines: Vec<f64>,
    /// Even `n`: `exp(-2 pi i k / n)`, `k = 0..n/2`.
    twiddles: Vec<Complex64>,
    /// Even `n`: zero-padded copy of a short input.
    padded: Vec<f64>,
    /// Even `n`: all outputs when fewer are asked for.
    full_out: Vec<f64>,
    /// Even `n`: the folded sequence `t_j`, `j = 0..n`.
    folded: Vec<f64>,
    /// Even `n`: the complex FFT of length `n` for two transforms at once.
    pair: Option<PairPlan>,
    /// Input `x + i w` of [`transform_pair`](Self::transform_pair) (zero-padded).
    pair_in: Vec<Complex64>,
    /// Output of [`transform_pair`](Self::transform_pair) before it is split.
    pair_out: Vec<Complex64>,
}

/// Even `n`: the plan and buffers of [`Dst1::transform_complex`].
#[derive(Clone)]
struct PairPlan {
    fft: Arc<dyn Fft<f64>>,
    /// Length `n`.
    buffer: Vec<Complex64>,
    scratch: Vec<Complex64>,
    /// `sin(pi j / n) / 2`, `j = 0..=n/2`.
    half_sines: Vec<f64>,
}

impl std::fmt::Debug for Dst1 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Dst1")
            .field("n", &self.n_out)
            .field("fft_len", &self.buffer.len())
            .finish()
    }
}

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

impl Dst1 {
    /// Plan a DST-I of size `n_out` (`N`).
    pub(crate) fn new(n_out: usize) -> Self {
        let n = n_out + 1;
        let even = n % 2 == 0;
        let fft_len = if even { n / 2 } else { 2 * n };
        let mut planner = FftPlanner::new();
        let fft = planner.plan_fft_forward(fft_len);
        let scratch = vec![ZERO; fft.get_inplace_scratch_len()];
        let pair = even.then(|| {
            let fft = planner.plan_fft_forward(n);
            let step = std::f64::consts::PI / n as f64;
            PairPlan {
                buffer: vec![ZERO; n],
                scratch: vec![ZERO; fft.get_inplace_scratch_len()],
                half_sines: (0..=n / 2).map(|j| 0.5 * (j as f64 * step).sin()).collect(),
                fft,
            }
        });
        let (sines, twiddles, padded) = if even {
            let step = std::f64::consts::PI / n as f64;
            let sines = (0..n).map(|j| (j as f64 * step).sin()).collect();
            let twiddles = (0..=n / 2)
                .map(|k| Complex64::from_polar(1.0, -2.0 * k as f64 * step))
                .collect();
            (sines, twiddles, vec![0.0; n_out])
        } else {
            (Vec::new(), Vec::new(), Vec::new())
        };
        Self {
            n_out,
            fft,
            buffer: vec![ZERO; fft_len],
            scratch,
            sines,
            twiddles,
            full_out: padded.clone(),
            folded: vec![0.0; n_out + 1],
            padded,
            pair,
            pair_in: vec![ZERO; n_out],
            pair_out: vec![ZERO; n_out],
        }
    }

    /// Size `N` of the transform.
    pub fn len(&self) -> usize {
        self.n_out
    }

    /// Whether the size is zero.
    pub fn is_empty(&self) -> bool {
        self.n_out == 0
    }

    /// Length of the complex FFT used per transform (`(N + 1) / 2` for odd `N`, else `2 (N + 1)`).
    pub fn fft_len(&self) -> usize {
        self.buffer.len()
    }

    /// Two transforms: `out_x[k-1] = sum_j x[j-1] sin(pi j k / (N+1))`, the same for `w`.
    /// Inputs shorter than `N` are zero-padded, outputs shorter than `N` receive the first entries.
    pub fn transform_pair(&mut self, x: &[f64], w: &[f64], out_x: &mut [f64], out_w: &mut [f64]) {
        if self.sines.is_empty() {
            self.load_odd_extension(x, w);
            self.fft
                .process_with_scratch(&mut self.buffer, &mut self.scratch);
            for (k, (ox, ow)) in out_x.iter_mut().zip(out_w.iter_mut()).enumerate() {
                let z = self.buffer[k + 1];
                *ox = -0.5 * z.im;
                *ow = 0.5 * z.re;
            }
        } else {
            let packed = x.iter().chain(std::iter::repeat(&0.0));
            let packed = packed.zip(w.iter().chain(std::iter::repeat(&0.0)));
            for (c, (&xk, &wk)) in self.pair_in.iter_mut().zip(packed) {
                *c = Complex64::new(xk, wk);
            }
            let (input, mut output) = (
                std::mem::take(&mut self.pair_in),
                std::mem::take(&mut self.pair_out),
            );
            self.transform_complex(&input, &mut output);
            for ((ox, ow), f) in out_x.iter_mut().zip(out_w.iter_mut()).zip(&output) {
                *ox = f.re;
                *ow = f.im;
            }
            (self.pair_in, self.pair_out) = (input, output);
        }
    }

    /// Two transforms packed as one complex sequence: `out[k-1] = sum_j c[j-1] sin(pi j k / n)`
    /// for `c = x + i w`, i.e. `F(x) + i F(w)` (see the module notes). Both slices have length `N`.
    pub(crate) fn transform_complex(&mut self, c: &[Complex64], out: &mut [Complex64]) {
        let n_out = self.n_out;
        assert!(
            c.len() == n_out && out.len() == n_out,
            "DST-I of size {n_out}: input {} and output {} values",
            c.len(),
            out.len()
        );
        let Some(plan) = &mut self.pair else {
            // Odd n: the odd extension of c; its DFT is -2 i F, so F = (i / 2) Z.
            let m = self.buffer.len();
            self.buffer.fill(ZERO);
            for (k, &ck) in c.iter().enumerate() {
                self.buffer[k + 1] = ck;
                self.buffer[m - k - 1] = -ck;
            }
            self.fft
                .process_with_scratch(&mut self.buffer, &mut self.scratch);
            for (o, z) in out.iter_mut().zip(&self.buffer[1..]) {
                *o = Complex64::new(-0.5 * z.im, 0.5 * z.re);
            }
            return;
        };
        fold_pair(c, &plan.half_sines, &mut plan.buffer);
        plan.fft
            .process_with_scratch(&mut plan.buffer, &mut plan.scratch);
        unfold_pair(&plan.buffer, out);
    }

    /// One transform: `out[k-1] = sum_j x[j-1] sin(pi j k / (N+1))` (zero-padded / truncated).
    pub(crate) fn transform(&mut self, x: &[f64], out: &mut [f64]) {
        debug_assert!(x.len() <= self.n_out && out.len() <= self.n_out);
        if self.sines.is_empty() {
            self.load_odd_extension(x, &[]);
            self.fft
                .process_with_scratch(&mut self.buffer, &mut self.scratch);
            for (k, o) in out.iter_mut().enumerate() {
                *o = -0.5 * self.buffer[k + 1].im;
            }
            return;
        }
        self.fold_into_buffer(x);
        self.fft
            .process_with_scratch(&mut self.buffer, &mut self.scratch);
        // Real DFT X_k (forward sign) of the folded sequence from the half-length complex FFT:
        // X_k = (Z_k + conj Z_{h-k}) / 2 - (i/2) exp(-2 pi i k / n) (Z_k - conj Z_{h-k}).
        // Then with T_k = conj X_k = R_k + i I_k: F_1 = R_0 / 2, F_{2k} = I_k = -Im X_k,
        // F_{2k+1} = F_{2k-1} + R_k.
        if out.len() == self.n_out {
            Self::unfold(&self.buffer, &self.twiddles, out);
        } else {
            Self::unfold(&self.buffer, &self.twiddles, &mut self.full_out);
            out.copy_from_slice(&self.full_out[..out.len()]);
        }
    }

    /// From the half-length FFT `z` of the folded sequence to all `N = 2 h - 1` outputs.
    fn unfold(z: &[Complex64], twiddles: &[Complex64], out: &mut [f64]) {
        let h = z.len();
        debug_assert_eq!(out.len(), 2 * h - 1);
        // Pass 1 (independent per k): out[2k-1] = F_{2k} = -Im X_k, out[2k] = R_k = Re X_k.
        out[0] = 0.5 * (z[0].re + z[0].im); // F_1 = R_0 / 2 = (Re Z_0 + Im Z_0) / 2
        let terms = z[1..].iter().zip(z[1..].iter().rev()).zip(&twiddles[1..h]);
        for (((&zk, &zhk), &w), pair) in terms.zip(out[1..].chunks_exact_mut(2)) {
            let zc = zhk.conj();
            let (sum, rotated) = (zk + zc, w * (zk - zc));
            // X_k = sum / 2 - (i / 2) rotated
            pair[0] = -0.5 * (sum.im - rotated.re);
            pair[1] = 0.5 * (sum.re + rotated.im);
        }
        // Pass 2: F_{2k+1} = F_{2k-1} + R_k (a running sum over the odd outputs).
        let mut odd = out[0];
        for f in out.iter_mut().skip(2).step_by(2) {
            odd += *f;
            *f = odd;
        }
    }

    /// Even `n`: `t_j = sin(pi j / n) (y_j + y_{n-j}) + (y_j - y_{n-j}) / 2` (`t_0 = 0`), packed as
    /// `z_m = t_{2m} + i t_{2m+1}` into the FFT buffer. Short inputs are zero-padded first.
    fn fold_into_buffer(&mut self, x: &[f64]) {
        let n = self.n_out + 1;
        let y: &[f64] = if x.len() == self.n_out {
            x
        } else {
            self.padded[..x.len()].copy_from_slice(x);
            self.padded[x.len()..].fill(0.0);
            &self.padded
        };
        // With a = y_j, b = y_{n-j}: t_j = s_j (a + b) + (a - b)/2 and t_{n-j} = s_j (a + b) - (a - b)/2,
        // so one pass over j = 1..n/2 fills both halves of the flat sequence `folded`.
        let h = n / 2;
        let t = &mut self.folded;
        t[0] = 0.0;
        let (front, back) = t[1..].split_at_mut(h); // front: t_1..t_h, back: t_{h+1}..t_{n-1}
        let pairs = y[..h]
            .iter()
            .zip(y[h - 1..].iter().rev())
            .zip(&self.sines[1..=h]);
        for (((&a, &b), &sj), tj) in pairs.zip(front.iter_mut()) {
            *tj = sj * (a + b) + 0.5 * (a - b);
        }
        let pairs = y[..h - 1]
            .iter()
            .zip(y[h..].iter().rev())
            .zip(&self.sines[1..h]);
        for (((&a, &b), &sj), tnj) in pairs.zip(back.iter_mut().rev()) {
            *tnj = sj * (a + b) - 0.5 * (a - b);
        }
        for (z, pair) in self.buffer.iter_mut().zip(t.chunks_exact(2)) {
            *z = Complex64::new(pair[0], pair[1]);
        }
    }

    /// Odd `n`: write the odd extension of `x + i w` (length `2 n`) into the FFT buffer.
    fn load_odd_extension(&mut self, x: &[f64], w: &[f64]) {
        let m = self.buffer.len();
        self.buffer.fill(ZERO);
        for (k, &xk) in x.iter().enumerate() {
            self.buffer[k + 1].re = xk;
            self.buffer[m - k - 1].re = -xk;
        }
        for (k, &wk) in w.iter().enumerate() {
            self.buffer[k + 1].im = wk;
            self.buffer[m - k - 1].im = -wk;
        }
    }
}

/// The fold of [`Dst1::transform_complex`] into the FFT buffer (length `n`, even):
/// `t_j / 2 = (s_j / 2) (c_j + c_{n-j}) + (c_j - c_{n-j}) / 4`, `t_{n-j} / 2` likewise with the
/// difference subtracted; `t_0 = 0`, `t_h / 2 = c_h` (`h = n / 2`, `half_sines[j] = s_j / 2`).
/// Compiled also for AVX2 ([`crate::simd`]).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn fold_pair(c: &[Complex64], half_sines: &[f64], buf: &mut [Complex64]) {
    let n = buf.len();
    let h = n / 2;
    let hs = &half_sines[..=h];
    buf[0] = ZERO;
    buf[h] = c[h - 1];
    for j in 1..h {
        let (a, b) = (c[j - 1], c[n - 1 - j]);
        let (sum, diff) = ((a + b) * hs[j], (a - b) * 0.25);
        buf[j] = sum + diff;
        buf[n - j] = sum - diff;
    }
}

/// The outputs of [`Dst1::transform_complex`] from the FFT `C` of the fold:
/// `F_1 = C_0 / 2`, `F_{2k} = i (C_k - C_{n-k}) / 2`, `F_{2k+1} = F_{2k-1} + (C_k + C_{n-k}) / 2`
/// (the halves are in `C` already). Compiled also for AVX2 ([`crate::simd`]).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn unfold_pair(buf: &[Complex64], out: &mut [Complex64]) {
    let n = buf.len();
    let h = n / 2;
    let mut odd = buf[0];
    out[0] = odd;
    for k in 1..h {
        let (a, b) = (buf[k], buf[n - k]);
        let d = a - b;
        out[2 * k - 1] = Complex64::new(-d.im, d.re);
        odd += a + b;
        out[2 * k] = odd;
    }
}
