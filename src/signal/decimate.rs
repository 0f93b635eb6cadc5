//! Anti-alias decimation of a multichannel stream by a whole factor `M` (docs/model.md section
//! 11.5): a linear-phase FIR low-pass designed by the window method with a Kaiser window, applied
//! only at the kept samples (polyphase: each block of `M` input rows is added, times its taps,
//! to the running sums of the outputs whose window holds it, as one small matrix product), one
//! input row at a time with constant memory.
//!
//! Design (Kaiser, "Nonrecursive digital filter design using the I0-sinh window function", Proc.
//! IEEE ISCAS 1974, 20-23; the formulas as in Oppenheim & Schafer, "Discrete-Time Signal
//! Processing", 3rd ed., 2010, section 7.6.1): for the output rate `fs_out = fs_in / M`, passband
//! edge `f_p = 0.4 fs_out` ([`PASSBAND_FRACTION`]) and stopband edge `f_s = 0.5 fs_out` (the
//! output Nyquist frequency, [`STOPBAND_FRACTION`]), with the design attenuation
//! `A = 70 dB` ([`DESIGN_ATTENUATION_DB`]),
//!
//! ```text
//! dw    = 2 pi (f_s - f_p) / fs_in = 2 pi 0.1 / M            transition width (rad/sample)
//! N - 1 = M ceil((A - 7.95) / (2.285 2 pi 0.1)) = 44 M        (Kaiser's order (A - 7.95) / (2.285 dw)
//!                                                              rounded up per output sample)
//! beta  = 0.1102 (A - 8.7)                                   (A > 50 dB)
//! w[n]  = I0(beta sqrt(1 - ((n - D) / D)^2)) / I0(beta)      n = 0..N-1
//! h[n]  = w[n] 2 f_c sinc(2 f_c (n - D)),  f_c = (f_p + f_s) / (2 fs_in) = 0.45 / M
//! ```
//!
//! normalised to `sum h = 1` (unit gain at 0 Hz). The window spans the same 44 output sample
//! periods for every `M`, so the taps of every step are samples of one continuous-time kernel:
//! runs at different integration or communication steps written at the same rate pass the same
//! filter (up to the sampling of the kernel), and their outputs compare point by point. The
//! delay `D = 22 M` is whole. The filter is symmetric, so its delay is exactly
//! `D` input samples at every frequency: output `k` is `y_k = sum_n h[n] x[k M + D - n]`, stamped
//! with the time of input `k M`, on the same time grid as keeping every `M`-th sample. The design
//! gives a stopband attenuation of at least 60 dB from `0.5 fs_out` to `fs_in / 2` and a passband
//! ripple below 0.01 dB up to `0.4 fs_out` ([`Decimator::taps`], checked in the tests over a
//! dense frequency grid). At the two ends of the record the input is continued by point
//! reflection, `x[-i] = 2 x[0] - x[i]` and `x[L + i] = 2 x[L] - x[L - i]`, which keeps a
//! straight line straight (positions and angles that grow with time are not bent at the ends).
//! Factor 1 passes every row through unchanged.

use std::f64::consts::PI;

use crate::InputError;

/// Passband edge as a fraction of the output rate: content up to `0.4 fs_out` is kept.
pub(crate) const PASSBAND_FRACTION: f64 = 0.4;
/// Stopband edge as a fraction of the output rate: the output Nyquist frequency.
pub(crate) const STOPBAND_FRACTION: f64 = 0.5;
/// Stopband attenuation the design aims at (dB); the guaranteed figure is
/// [`GUARANTEED_ATTENUATION_DB`].
pub(crate) const DESIGN_ATTENUATION_DB: f64 = 70.0;
/// Stopband attenuation the decimator guarantees from `0.5 fs_out` up (dB), checked in the tests.
pub const GUARANTEED_ATTENUATION_DB: f64 = 60.0;
/// Largest decimation factor: the filter has `44 M + 1` taps and keeps as many rows, so
/// `M = 1000` (a 50 Hz output at the 2e-5 s reference step) holds 44,001 rows.
pub(crate) const MAX_FACTOR: usize = 1000;

/// Modified Bessel function of the first kind, order 0, by its power series
/// `I0(x) = sum_k ((x/2)^k / k!)^2` (Abramowitz & Stegun 9.6.12), summed until the terms fall
/// below 1e-17 of the sum.
fn bessel_i0(x: f64) -> f64 {
    let half = 0.5 * x;
    let (mut sum, mut term, mut k) = (1.0, 1.0, 1.0);
    loop {
        term *= (half / k) * (half / k);
        sum += term;
        if term < 1e-17 * sum {
            return sum;
        }
        k += 1.0;
    }
}

/// `sin(pi x) / (pi x)`, 1 at 0.
fn sinc(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        (PI * x).sin() / (PI * x)
    }
}

/// The anti-alias low-pass for decimation by `factor` (module doc): `N` odd taps, symmetric,
/// summing to 1. Factor 1 gives the single tap `[1]`.
pub fn design_taps(factor: usize) -> Result<Vec<f64>, InputError> {
    if !(1..=MAX_FACTOR).contains(&factor) {
        return Err(InputError::new(
            "decimation factor",
            factor,
            format!("must be within 1..={MAX_FACTOR}"),
        ));
    }
    if factor == 1 {
        return Ok(vec![1.0]);
    }
    let m = factor as f64;
    let a = DESIGN_ATTENUATION_DB;
    // Kaiser's order for the transition width of one output sample period, times M: the same
    // window length in seconds for every M (module doc).
    let per_output =
        ((a - 7.95) / (2.285 * 2.0 * PI * (STOPBAND_FRACTION - PASSBAND_FRACTION))).ceil() as usize;
    let mut order = per_output * factor;
    if order % 2 == 1 {
        order += factor;
    }
    let delay = order / 2;
    let beta = 0.1102 * (a - 8.7);
    let fc = 0.5 * (PASSBAND_FRACTION + STOPBAND_FRACTION) / m;
    let i0_beta = bessel_i0(beta);
    let mut taps: Vec<f64> = (0..=order)
        .map(|n| {
            let r = (n as f64 - delay as f64) / delay as f64;
            let w = bessel_i0(beta * (1.0 - r * r).max(0.0).sqrt()) / i0_beta;
            w * 2.0 * fc * sinc(2.0 * fc * (n as f64 - delay as f64))
        })
        .collect();
    let sum: f64 = taps.iter().sum();
    for h in &mut taps {
        *h /= sum;
    }
    Ok(taps)
}

/// Magnitude of the response `|H(e^{j 2 pi f})|` of the FIR `taps` at `f_cycles_per_sample`
/// (the frequency over the input rate, 0 to 0.5).
pub fn magnitude(taps: &[f64], f_cycles_per_sample: f64) -> f64 {
    let w = 2.0 * PI * f_cycles_per_sample;
    let (re, im) = taps
        .iter()
        .enumerate()
        .fold((0.0, 0.0), |(re, im), (n, &h)| {
            let p = w * n as f64;
            (re + h * p.cos(), im - h * p.sin())
        });
    re.hypot(im)
}

/// Where a [`Decimator`] hands each output row: `emit(t_s, row)`; an error stops the stream.
pub(crate) type Emit<'a, E> = dyn FnMut(f64, &[f64]) -> Result<(), E> + 'a;

/// Streaming decimator of rows of `width` channels (module doc). Push the rows of a uniformly
/// sampled record in time order with [`Decimator::push`], then call [`Decimator::finish`] once;
/// both hand every output row to `emit`, in order, once its block is complete (output `k` waits
/// for the `D` rows after input `k M` and is emitted by the push that ends their block, at most
/// `L - 1` rows later; [`Decimator::finish`] emits the rest).
///
/// The running sums of the open outputs are updated once per block of `L = B M` input rows, as
/// one small matrix product (docs/model.md section 11.5): with `D = q M` (whole `q`, module doc),
/// the block `b` of rows `i = (b - 1) L + 1 + r`, `r = 0..L-1` (block 0 holds row 0 alone, at
/// `r = L - 1`), enters the `2 q + B` outputs `k = (b - 1) B - q + 1 + p`, `p = 0..2q+B-1`, with
/// the taps `T[p][r] = h[(p + 1) M - 1 - r]` (zero outside `0..N`), so
/// `S[2q+B x width] += T[2q+B x L] X[L x width]` ([`block_product`], vectorised for the widest
/// SIMD the processor has, chosen at run time; the width is padded with zero channels to a
/// multiple of [`WIDTH_MULTIPLE`] so that no tile is partial).
/// The block completes the outputs up to `b B - q`, which are emitted after its product (an
/// output whose window ends inside a block has zero taps for the block's later rows, so the
/// product gives its sum). The sums differ from row-by-row ones only by rounding (another order
/// of the additions). Each row of a block
/// is multiplied by the taps of all `2 q + B` outputs, zero for the outputs whose window it is
/// not in, so a non-finite input makes those outputs NaN too (a run stops at a non-finite state
/// before it records it).
#[derive(Debug, Clone)]
pub struct Decimator {
    factor: usize,
    taps: Vec<f64>,
    width: usize,
    /// The last `R = N + L` input rows, row `i` at slot `i mod R` (for the outputs near the
    /// ends).
    ring: Vec<f64>,
    /// `T` transposed, `L x (2q + B)` row-major: the taps `T[p][r]` of block row `r` for every
    /// open output `p` (struct doc), so that [`block_product`] reads a tile's taps as one
    /// contiguous group.
    taps_by_row: Vec<f64>,
    /// Open outputs per block product, `2 q + B`.
    open: usize,
    /// Rows per block, `L = B M`.
    block_rows: usize,
    /// Channels per row of `block` and `pending`: `width` padded to a multiple of
    /// [`WIDTH_MULTIPLE`].
    padded: usize,
    /// `X`, `L x padded` row-major: the rows of the current block, row `i` at `(i - 1) mod L`,
    /// the padding channels zero.
    block: Vec<f64>,
    /// Running sums of the outputs whose window has started, one padded row each: rows
    /// `base..base + 2q + B` hold the outputs `base_out..base_out + 2q + B`, the rows after
    /// them are zero (the sums of outputs not yet started). The window moves down `B` rows per
    /// block and is copied back to the top when it reaches the bottom, so that it is always one
    /// contiguous matrix for the product.
    pending: Vec<f64>,
    /// First row of the window in `pending`.
    base: usize,
    /// Output index held by row `base` (`(b - 1) B - q + 1` for the next block `b`; negative at
    /// the start).
    base_out: i64,
    /// Their times.
    times: Vec<f64>,
    /// Input row 0 (the centre of the reflection at the start).
    first: Vec<f64>,
    /// Input rows seen.
    count: u64,
    /// Index `k` of the next output row.
    next_out: u64,
    acc: Vec<f64>,
}

/// `B`: outputs completed per block product (struct doc). `2 q + B = 48` open outputs, whole
/// tiles of the 8-row kernels, and blocks of `4 M` rows, so that each kernel call does `4 M`
/// multiply-adds per sum it loads and stores.
pub(crate) const OUTPUTS_PER_BLOCK: usize = 4;

/// The block products' width is padded to a multiple of this (the SIMD kernels' tile).
const WIDTH_MULTIPLE: usize = 8;

/// Rows of [`Decimator::pending`] beyond its window (how many rows the window moves between
/// two copies back to the top).
const PENDING_SPARE_ROWS: usize = 16 * OUTPUTS_PER_BLOCK;

impl Decimator {
    /// A decimator by `factor` (1..=[`MAX_FACTOR`]) for rows of `width` channels.
    pub fn new(factor: usize, width: usize) -> Result<Self, InputError> {
        let taps = design_taps(factor)?;
        let n = taps.len();
        let delay = (n - 1) / 2;
        // The design's order is an even number of output periods (module doc): D = q M.
        debug_assert!(factor == 1 || delay % factor == 0);
        let q = delay / factor;
        let open = 2 * q + OUTPUTS_PER_BLOCK;
        let rows = OUTPUTS_PER_BLOCK * factor;
        let taps_by_row = (0..rows)
            .flat_map(|r| (0..open).map(move |p| (r, p)))
            .map(|(r, p)| match ((p + 1) * factor).checked_sub(1 + r) {
                Some(j) if j < n => taps[j],
                _ => 0.0,
            })
            .collect();
        let padded = width.div_ceil(WIDTH_MULTIPLE) * WIDTH_MULTIPLE;
        let ring_rows = n + rows;
        Ok(Self {
            factor,
            taps,
            width,
            ring: vec![0.0; ring_rows * width],
            taps_by_row,
            open,
            block_rows: rows,
            padded,
            block: vec![0.0; rows * padded],
            pending: vec![0.0; (open + PENDING_SPARE_ROWS) * padded],
            base: 0,
            base_out: -((q + OUTPUTS_PER_BLOCK) as i64) + 1,
            times: vec![0.0; ring_rows],
            first: Vec::with_capacity(width),
            count: 0,
            next_out: 0,
            acc: vec![0.0; width],
        })
    }

    /// The decimation factor `M`.
    #[cfg(feature = "tools")]
    pub(crate) fn factor(&self) -> usize {
        self.factor
    }

    /// The filter's taps (`N` of them, symmetric, summing to 1).
    pub fn taps(&self) -> &[f64] {
        &self.taps
    }

    /// The filter's delay `D = (N - 1) / 2` in input rows (compensated: outputs carry the time
    /// of input `k M`).
    pub fn delay(&self) -> usize {
        (self.taps.len() - 1) / 2
    }

    /// Most input rows after input `k M` that output `k` waits for before [`Decimator::push`]
    /// emits it: the delay `D` and the rest of its block, `D + L - 1` with `L = 4 M` (struct
    /// doc); 0 for factor 1.
    pub fn latency(&self) -> usize {
        if self.factor == 1 {
            0
        } else {
            self.delay() + self.block_rows - 1
        }
    }

    /// Takes input row `row` (its `width` channels) at time `t_s`; emits the output rows it
    /// completes. An error of `emit` stops and is returned.
    pub fn push<E>(&mut self, t_s: f64, row: &[f64], emit: &mut Emit<'_, E>) -> Result<(), E> {
        debug_assert_eq!(row.len(), self.width);
        if self.factor == 1 {
            self.count += 1;
            return emit(t_s, row);
        }
        let ring_rows = self.times.len() as u64;
        let slot = (self.count % ring_rows) as usize;
        let w = self.width;
        self.ring[slot * w..(slot + 1) * w].copy_from_slice(row);
        self.times[slot] = t_s;
        if self.count == 0 {
            self.first.clear();
            self.first.extend_from_slice(row);
        }
        let newest = self.count;
        self.count += 1;
        let l = self.block_rows as u64;
        // Row i at (i - 1) mod L of the block (struct doc); the block ends with i = b L.
        let r = ((newest + l - 1) % l) as usize;
        let padded = self.padded;
        self.block[r * padded..r * padded + w].copy_from_slice(row);
        if newest % l != 0 {
            return Ok(());
        }
        // The block is complete: its product completes the outputs whose window ends in it.
        let open = self.open;
        let sums = &mut self.pending[self.base * padded..(self.base + open) * padded];
        block_product(&self.taps_by_row, &self.block, padded, sums);
        let (m, d) = (self.factor as u64, self.delay() as u64);
        while self.next_out * m + d <= newest {
            self.emit_next(newest, false, emit)?;
        }
        // The next block's window: B rows down, its last B rows (new outputs) zero.
        self.base += OUTPUTS_PER_BLOCK;
        self.base_out += OUTPUTS_PER_BLOCK as i64;
        if (self.base + open) * padded > self.pending.len() {
            // The still open outputs' rows back to the top, the rest zero.
            let (base, still_open) = (self.base, open - OUTPUTS_PER_BLOCK);
            self.pending
                .copy_within(base * padded..(base + still_open) * padded, 0);
            self.pending[still_open * padded..].fill(0.0);
            self.base = 0;
        }
        Ok(())
    }

    /// Emits the output rows still waiting for rows after the end (the record continued by
    /// point reflection about its last row). Call once, after the last [`Decimator::push`].
    pub fn finish<E>(&mut self, emit: &mut Emit<'_, E>) -> Result<(), E> {
        if self.factor == 1 || self.count == 0 {
            return Ok(());
        }
        let last = self.count - 1;
        while self.next_out * self.factor as u64 <= last {
            self.emit_next(last, true, emit)?;
        }
        Ok(())
    }

    /// Computes and emits output `next_out`; `last` is the newest input row, the end of the
    /// record when `at_end`. In a push (not `at_end`), an output whose window starts at or after
    /// row 0 is read from the block sums (struct doc); the others are summed from the ring.
    fn emit_next<E>(&mut self, last: u64, at_end: bool, emit: &mut Emit<'_, E>) -> Result<(), E> {
        let ring_rows = self.times.len() as u64;
        let (m, d) = (self.factor as u64, self.delay() as i64);
        let centre = (self.next_out * m) as i64;
        let w = self.width;
        if !at_end && centre - d >= 0 {
            // Summed block by block in push, which calls this at the end of a block only:
            // output `next_out` is row `base + p` of `pending`, `p = next_out - base_out`.
            let p = (self.next_out as i64 - self.base_out) as usize;
            let start = (self.base + p) * self.padded;
            self.acc.copy_from_slice(&self.pending[start..start + w]);
        } else {
            self.acc.iter_mut().for_each(|a| *a = 0.0);
            let last_i = last as i64;
            let last_slot = (last % ring_rows) as usize;
            for (j, &h) in self.taps.iter().enumerate() {
                let (sign, c_first, c_last, i) = reflect(
                    centre + d - j as i64,
                    if at_end { last_i } else { i64::MAX },
                );
                let s = (i as u64 % ring_rows) as usize;
                for c in 0..w {
                    let x = sign * self.ring[s * w + c]
                        + c_first * self.first[c]
                        + c_last * self.ring[last_slot * w + c];
                    self.acc[c] += h * x;
                }
            }
        }
        let t = self.times[((centre as u64) % ring_rows) as usize];
        self.next_out += 1;
        emit(t, &self.acc)
    }
}

/// Outputs per tile of [`block_product`] (the open outputs, `2 q + B = 48`, are a whole number
/// of them; a remainder would go through the one-output loop).
const TILE_OUTPUTS: usize = 6;

/// `S += T X` for one block (struct doc): `sums` holds the open outputs' running sums, `open`
/// rows of `padded` channels; `block` the block's `L` rows of `padded` channels; `taps_by_row` is
/// `T` transposed (`L x open`). Tiles of 6 outputs by 8 channels (`padded` is a multiple of
/// [`WIDTH_MULTIPLE`]) keep their 48 sums in registers over the block's rows: 12 four-wide
/// multiply-adds per 2 loads of `X` and 6 of `T`. With FMA (detected at run time, as
/// `matrixmultiply`'s kernels did before) each multiply-add is one fused instruction, so the sums
/// carry one rounding less than a separate multiply and add.
fn block_product(taps_by_row: &[f64], block: &[f64], padded: usize, sums: &mut [f64]) {
    // The fused version only where its one target applies: elsewhere `mul_add` would be a
    // library call per multiply-add.
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("fma") && std::arch::is_x86_feature_detected!("avx2") {
        return block_product_fused(taps_by_row, block, padded, sums);
    }
    block_product_plain(taps_by_row, block, padded, sums);
}

/// [`block_product`] with fused multiply-adds (only called where the processor has AVX2 and
/// FMA).
#[cfg(target_arch = "x86_64")]
#[multiversion::multiversion(targets("x86_64+avx+avx2+fma"))]
fn block_product_fused(taps_by_row: &[f64], block: &[f64], padded: usize, sums: &mut [f64]) {
    block_product_tiles(taps_by_row, block, padded, sums, |t, x, acc| {
        t.mul_add(x, acc)
    });
}

/// [`block_product`] with a multiply and an add.
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn block_product_plain(taps_by_row: &[f64], block: &[f64], padded: usize, sums: &mut [f64]) {
    block_product_tiles(taps_by_row, block, padded, sums, |t, x, acc| t * x + acc);
}

/// The tile loops of [`block_product`], `madd(t, x, acc)` being `acc + t x`.
#[inline(always)]
fn block_product_tiles(
    taps_by_row: &[f64],
    block: &[f64],
    padded: usize,
    sums: &mut [f64],
    madd: impl Fn(f64, f64, f64) -> f64 + Copy,
) {
    const LANES: usize = WIDTH_MULTIPLE;
    let open = sums.len() / padded;
    debug_assert_eq!(taps_by_row.len(), block.len() / padded * open);
    let tiled = open - open % TILE_OUTPUTS;
    for p0 in (0..tiled).step_by(TILE_OUTPUTS) {
        for c0 in (0..padded).step_by(LANES) {
            let mut acc = [[0.0; LANES]; TILE_OUTPUTS];
            // One row of the block and its taps at a time; the tile's slices are at fixed
            // offsets of each, so their bounds checks do not depend on the row.
            for (row, taps) in block
                .chunks_exact(padded)
                .zip(taps_by_row.chunks_exact(open))
            {
                let x: &[f64; LANES] = row[c0..c0 + LANES].try_into().unwrap();
                let t: &[f64; TILE_OUTPUTS] = taps[p0..p0 + TILE_OUTPUTS].try_into().unwrap();
                for (a, &tp) in acc.iter_mut().zip(t) {
                    for (s, &xc) in a.iter_mut().zip(x) {
                        *s = madd(tp, xc, *s);
                    }
                }
            }
            for (i, a) in acc.iter().enumerate() {
                let row = &mut sums[(p0 + i) * padded + c0..][..LANES];
                for (s, v) in row.iter_mut().zip(a) {
                    *s += v;
                }
            }
        }
    }
    for p in tiled..open {
        let out = &mut sums[p * padded..(p + 1) * padded];
        for (row, taps) in block
            .chunks_exact(padded)
            .zip(taps_by_row.chunks_exact(open))
        {
            for (s, &x) in out.iter_mut().zip(row) {
                *s = madd(taps[p], x, *s);
            }
        }
    }
}

/// The extended record at index `i` as `sign x[j] + c_first x[0] + c_last x[last]` with
/// `0 <= j <= last` (point reflection about both ends, repeated for records shorter than the
/// filter): returns `(sign, c_first, c_last, j)`.
fn reflect(mut i: i64, last: i64) -> (f64, f64, f64, i64) {
    let (mut sign, mut c_first, mut c_last) = (1.0, 0.0, 0.0);
    if last == 0 {
        return (0.0, 1.0, 0.0, 0);
    }
    loop {
        if i < 0 {
            c_first += 2.0 * sign;
            sign = -sign;
            i = -i;
        } else if i > last {
            c_last += 2.0 * sign;
            sign = -sign;
            i = 2 * last - i;
        } else {
            return (sign, c_first, c_last, i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Decimates one channel in one go.
    fn decimate(x: &[f64], factor: usize) -> Vec<f64> {
        let mut d = Decimator::new(factor, 1).unwrap();
        let mut out = Vec::new();
        let mut emit = |_t: f64, y: &[f64]| -> Result<(), ()> {
            out.push(y[0]);
            Ok(())
        };
        for (i, &v) in x.iter().enumerate() {
            d.push(i as f64, &[v], &mut emit).unwrap();
        }
        d.finish(&mut emit).unwrap();
        out
    }

    #[test]
    fn each_output_comes_out_between_its_last_input_and_the_latency() {
        // Output k needs input k M + D; push emits it at the end of that input's block, at
        // most `latency` inputs after input k M, never before its window is complete.
        for factor in [2, 5, 10] {
            let mut d = Decimator::new(factor, 1).unwrap();
            let (delay, latency) = (d.delay(), d.latency());
            assert!(latency >= delay && latency < delay + 4 * factor);
            let mut emitted = 0usize;
            for i in 0..3000usize {
                let mut count = |_t: f64, _y: &[f64]| -> Result<(), ()> {
                    emitted += 1;
                    Ok(())
                };
                d.push(i as f64, &[(i as f64 * 0.37).sin()], &mut count)
                    .unwrap();
                // Outputs k with k M + D <= i are complete; those with k M + latency <= i are out.
                let complete = if i >= delay {
                    (i - delay) / factor + 1
                } else {
                    0
                };
                let due = if i >= latency {
                    (i - latency) / factor + 1
                } else {
                    0
                };
                assert!(
                    emitted <= complete,
                    "M {factor}, row {i}: {emitted} > {complete}"
                );
                assert!(emitted >= due, "M {factor}, row {i}: {emitted} < {due}");
            }
        }
    }

    #[test]
    fn bessel_i0_matches_tabulated_values() {
        // Abramowitz & Stegun Table 9.8: I0(1) = 1.266065878, I0(5) = 27.23987182.
        assert!((bessel_i0(1.0) - 1.266_065_878).abs() < 1e-9);
        assert!((bessel_i0(5.0) - 27.239_871_82).abs() < 1e-7);
        assert_eq!(bessel_i0(0.0), 1.0);
    }

    #[test]
    fn the_design_meets_its_stopband_and_passband_over_a_dense_grid() {
        for factor in [2, 3, 5, 10, 50] {
            let taps = design_taps(factor).unwrap();
            assert_eq!(taps.len() % 2, 1);
            let m = factor as f64;
            let grid = 4000;
            let mut worst_stop: f64 = 0.0;
            let mut worst_pass: f64 = 0.0;
            for i in 0..=grid {
                // Stopband: 0.5 fs_out .. fs_in / 2.
                let f =
                    STOPBAND_FRACTION / m + (0.5 - STOPBAND_FRACTION / m) * i as f64 / grid as f64;
                worst_stop = worst_stop.max(magnitude(&taps, f));
                // Passband: 0 .. 0.4 fs_out.
                let f = PASSBAND_FRACTION / m * i as f64 / grid as f64;
                worst_pass = worst_pass.max((magnitude(&taps, f) - 1.0).abs());
            }
            let stop_db = -20.0 * worst_stop.log10();
            let ripple_db = 20.0 * (1.0 + worst_pass).log10();
            assert!(
                stop_db >= GUARANTEED_ATTENUATION_DB,
                "M = {factor}: stopband {stop_db:.1} dB"
            );
            assert!(ripple_db < 0.01, "M = {factor}: ripple {ripple_db} dB");
        }
    }

    #[test]
    fn a_tone_above_the_output_nyquist_frequency_is_attenuated_by_60_db() {
        // 50 kHz in, 10 kHz out (M = 5): a 5.2 kHz tone (above 5 kHz) of amplitude 1 against a
        // 2 kHz tone (in the passband) of amplitude 1.
        let (fs, m) = (50_000.0, 5);
        let n = 50_000;
        let tone = |f: f64| -> Vec<f64> {
            (0..n)
                .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
                .collect()
        };
        let rms_mid = |y: &[f64]| {
            let mid = &y[y.len() / 4..3 * y.len() / 4];
            (mid.iter().map(|v| v * v).sum::<f64>() / mid.len() as f64).sqrt()
        };
        let high = decimate(&tone(5200.0), m);
        let low = decimate(&tone(2000.0), m);
        assert_eq!(high.len(), n / m);
        let ratio_db = 20.0 * (rms_mid(&high) / rms_mid(&low)).log10();
        assert!(ratio_db <= -60.0, "attenuation {ratio_db:.1} dB");
        // Kept every 5th sample, the 5.2 kHz tone would alias to 4.8 kHz at full amplitude.
        let kept: Vec<f64> = tone(5200.0).iter().step_by(m).copied().collect();
        assert!(rms_mid(&kept) > 0.7);
        // The passband tone keeps its amplitude (1 / sqrt 2 RMS) within 0.1 %.
        assert!((rms_mid(&low) * 2f64.sqrt() - 1.0).abs() < 1e-3);
    }

    #[test]
    fn the_delay_is_compensated_and_lines_stay_lines() {
        // A passband tone comes out in phase with the kept samples, point by point.
        let (fs, m, f) = (50_000.0, 5, 1000.0);
        let x: Vec<f64> = (0..20_000)
            .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
            .collect();
        let y = decimate(&x, m);
        let kept: Vec<f64> = x.iter().step_by(m).copied().collect();
        let mid = y.len() / 4..3 * y.len() / 4;
        let e = (mid.clone().map(|i| (y[i] - kept[i]).powi(2)).sum::<f64>()
            / mid.clone().map(|i| kept[i].powi(2)).sum::<f64>())
        .sqrt();
        assert!(e < 1e-3, "e = {e}");
        // A ramp (an angle at constant speed) is kept exactly, ends included.
        let ramp: Vec<f64> = (0..1003).map(|i| 3.0 + 0.25 * i as f64).collect();
        let y = decimate(&ramp, m);
        assert_eq!(y.len(), 201);
        for (k, v) in y.iter().enumerate() {
            let want = 3.0 + 0.25 * (k * m) as f64;
            assert!((v - want).abs() < 1e-9 * want, "k = {k}: {v} vs {want}");
        }
    }

    /// Reproducible values in [-1, 1) (a 64-bit LCG's top bits).
    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut state = seed;
        (0..n)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
            })
            .collect()
    }

    #[test]
    fn the_block_kernel_is_the_matrix_product_written_per_entry() {
        // 9 outputs (one whole tile of 6 and a remainder of 3), 5 rows, 16 channels.
        let (open, rows, padded) = (9, 5, 16);
        let taps = noise(rows * open, 1);
        let block = noise(rows * padded, 2);
        let start = noise(open * padded, 3);
        let mut expected = start.clone();
        for p in 0..open {
            for c in 0..padded {
                for r in 0..rows {
                    expected[p * padded + c] += taps[r * open + p] * block[r * padded + c];
                }
            }
        }
        let check = |sums: &[f64], what: &str| {
            for (i, (a, b)) in sums.iter().zip(&expected).enumerate() {
                assert!((a - b).abs() <= 1e-14, "{what} [{i}]: {a} vs {b}");
            }
        };
        let mut sums = start.clone();
        block_product(&taps, &block, padded, &mut sums);
        check(&sums, "dispatched");
        let mut sums = start.clone();
        block_product_plain(&taps, &block, padded, &mut sums);
        check(&sums, "plain");
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("fma") && std::arch::is_x86_feature_detected!("avx2")
        {
            let mut sums = start.clone();
            block_product_fused(&taps, &block, padded, &mut sums);
            check(&sums, "fused");
        }
    }

    #[test]
    fn streaming_many_channels_is_the_filter_written_per_output() {
        // y_k = sum_n h[n] x[k M + D - n], the record continued by point reflection at both
        // ends (module doc), against the block-product stream, on 13 channels (padded to 16).
        for factor in [2, 5, 7] {
            let (width, len) = (13, 1500);
            let x = noise(width * len, factor as u64);
            let mut d = Decimator::new(factor, width).unwrap();
            let (taps, delay) = (d.taps().to_vec(), d.delay() as i64);
            let mut out: Vec<Vec<f64>> = Vec::new();
            let mut emit = |_t: f64, y: &[f64]| -> Result<(), ()> {
                out.push(y.to_vec());
                Ok(())
            };
            for i in 0..len {
                d.push(i as f64, &x[i * width..(i + 1) * width], &mut emit)
                    .unwrap();
            }
            d.finish(&mut emit).unwrap();
            assert_eq!(out.len(), len.div_ceil(factor), "M = {factor}");
            let last = len as i64 - 1;
            for (k, y) in out.iter().enumerate() {
                for c in 0..width {
                    let at = |i: usize| x[i * width + c];
                    let expected: f64 = taps
                        .iter()
                        .enumerate()
                        .map(|(n, &h)| {
                            let (sign, c0, c1, j) =
                                reflect((k * factor) as i64 + delay - n as i64, last);
                            h * (sign * at(j as usize) + c0 * at(0) + c1 * at(len - 1))
                        })
                        .sum();
                    assert!(
                        (y[c] - expected).abs() <= 1e-13,
                        "M = {factor}, output {k}, channel {c}: {} vs {expected}",
                        y[c]
                    );
                }
            }
        }
    }

    #[test]
    fn streaming_gives_the_times_of_the_kept_rows_and_short_records_work() {
        let mut d = Decimator::new(4, 2).unwrap();
        let mut times = Vec::new();
        let mut emit = |t: f64, y: &[f64]| -> Result<(), ()> {
            assert_eq!(y.len(), 2);
            times.push(t);
            Ok(())
        };
        // Shorter than the filter (177 taps at M = 4): reflections on both ends.
        for i in 0..10 {
            d.push(i as f64 * 0.5, &[1.0, i as f64], &mut emit).unwrap();
        }
        d.finish(&mut emit).unwrap();
        assert_eq!(times, vec![0.0, 2.0, 4.0]);
        // Factor 1 passes rows through.
        let mut d = Decimator::new(1, 1).unwrap();
        let mut out = Vec::new();
        for i in 0..3 {
            d.push(i as f64, &[i as f64 * 2.0], &mut |t, y| -> Result<(), ()> {
                out.push((t, y[0]));
                Ok(())
            })
            .unwrap();
        }
        assert_eq!(out, vec![(0.0, 0.0), (1.0, 2.0), (2.0, 4.0)]);
        assert!(Decimator::new(0, 1).is_err());
        assert!(Decimator::new(MAX_FACTOR + 1, 1).is_err());
    }
}
