//! A track window of fixed length that travels with the vehicle, advancing by whole sleeper spans.
//!
//! # Why a window
//! A track as long as the run ([`Track::for_run`]) carries `3 (distance / l_s)` degrees of freedom,
//! so the cost of every step grows with the duration. The rail's response to the wheels decays
//! along the rail ([`TrackParams::least_rail_decay`]): beyond a margin `d` of the outer wheelsets
//! the track no longer matters to the vehicle, and the rest of the track can be dropped. The window
//! is `wheel span + 2 d + l_s` long (rounded up to `2^a 3^b` spans like every track), with
//! `d = ln(1/A) / (2 gamma_min)` ([`TrackParams::window_margin_m`]), and moves with the vehicle.
//!
//! # How it advances (exactly, by one span)
//! With the sleepers at `x_i = i l_s`, `i = 1..N_s`, and `N_M = N_s` rail modes, the rail's modal
//! coordinates `q_k` and its displacements at the sleepers `w_i = z_r(x_i)` are one type-I
//! discrete sine transform apart (`w = s DST(q)`, `q = (2 / (N_s + 1)) DST(w) / s`, `s` the
//! mode-shape scale; module [`crate::track`]), a bijection. Shifting the window forward by one span
//! is then: transform the rail to its sleeper values, move every sleeper value, sleeper and ballast
//! block state one index back (`w_i <- w_{i+1}`), drop the rearmost, enter the new front sleeper
//! at rest (its rail value `w_{N_s} = 0` is the displacement of the old pinned end, so nothing
//! changes there), transform back. The same linear map is applied to the displacements, the
//! velocities and both accelerations of Zhai's two-step method. The only approximations are at
//! the window's ends: the rearmost sleeper's state is dropped (the new rear end is pinned) and the
//! front end stays pinned, where the margins make the response negligible. With `N_M < N_s`
//! (`mode_ratio < 1`) the transform back keeps the first `N_M` coefficients: the least-squares
//! fit of the shifted sleeper values by the modes kept.
//!
//! The wheels and the irregularity use absolute track positions; the window maps them to its own
//! coordinate `x - origin`, and its origin is a whole number of spans, so the sleepers sit at the
//! same absolute positions `i l_s` as on a full track.

use super::dst::Dst1;
use super::{Track, TrackParams};
use crate::InputError;

impl Track {
    /// A window track for a vehicle whose outer wheelsets are `wheel_span_m` apart: at least
    /// `wheel_span + 2 d + l_s` long, `d` = [`TrackParams::window_margin_m`] (the extra span is
    /// the window's travel between two advances; [`Track::new`] rounds the length up further).
    pub fn window(params: TrackParams, wheel_span_m: f64) -> Result<Self, InputError> {
        InputError::check_non_negative("vehicle wheel span [m]", wheel_span_m)?;
        params.validate()?;
        let length = wheel_span_m + 2.0 * params.window_margin_m() + params.sleeper_spacing_m;
        Self::new(params, length)
    }
}

/// Where a window [`Track`] lies on the line and how it advances (see the module documentation).
///
/// The window itself is an ordinary [`Track`] in local coordinates `[0, l]`; this holds its origin
/// on the line (a whole number of sleeper spans) and does the shifts.
#[derive(Debug, Clone)]
pub struct TrackWindow {
    spacing_m: f64,
    /// Absolute position of the window's local `x = 0` before any shift \[m\].
    origin0_m: f64,
    /// Lowest local position of the rearmost wheelset \[m\]: the window advances when it reaches
    /// `rear_low_m + l_s`.
    rear_low_m: f64,
    /// Whole spans advanced so far.
    shifts: u64,
    dst: Dst1,
    /// Scratch: rail displacements at the sleepers (unscaled), then their shifted transform.
    values: Vec<f64>,
    modal: Vec<f64>,
}

impl TrackWindow {
    /// The frame of window `track` for a vehicle of wheel span `wheel_span_m` whose rearmost
    /// wheelset starts at the absolute position `rear_wheel_start_m`: the rearmost wheelset is
    /// kept between `r` and `r + l_s` in local coordinates, `r = (l - span - l_s) / 2`, so both
    /// margins are at least `r`; the origin is the whole span that puts the start in that range.
    /// Fails if the window is too short for the span.
    pub(crate) fn new(
        track: &Track,
        wheel_span_m: f64,
        rear_wheel_start_m: f64,
    ) -> Result<Self, InputError> {
        let ls = track.params().sleeper_spacing_m;
        let rear_low_m = 0.5 * (track.length_m() - wheel_span_m - ls);
        if rear_low_m.is_nan() || rear_low_m <= 0.0 || !rear_wheel_start_m.is_finite() {
            return Err(InputError::new(
                "track window length [m]",
                track.length_m(),
                format!(
                    "must exceed the wheel span {wheel_span_m} m plus one sleeper span, and the \
                     start position ({rear_wheel_start_m} m) must be finite"
                ),
            ));
        }
        let origin0_m = ls * ((rear_wheel_start_m - rear_low_m) / ls).floor();
        let ns = track.sleeper_count();
        Ok(Self {
            spacing_m: ls,
            origin0_m,
            rear_low_m,
            shifts: 0,
            dst: Dst1::new(ns),
            values: vec![0.0; ns],
            modal: vec![0.0; ns],
        })
    }

    /// Absolute position of the window's local `x = 0` \[m\] (a whole number of sleeper spans).
    pub(crate) fn origin_m(&self) -> f64 {
        self.origin0_m + self.shifts as f64 * self.spacing_m
    }

    /// Local position in the window of the absolute position `x_m` \[m\].
    #[inline]
    pub(crate) fn to_local(&self, x_m: f64) -> f64 {
        x_m - self.origin_m()
    }

    /// Lowest local position of the rearmost wheelset \[m\] (also the least margin at each end).
    pub fn margin_m(&self) -> f64 {
        self.rear_low_m
    }

    /// Whole spans advanced since the start.
    pub(crate) fn shifts(&self) -> u64 {
        self.shifts
    }

    /// Set the spans advanced (restoring a saved state).
    pub(crate) fn set_shifts(&mut self, shifts: u64) {
        self.shifts = shifts;
    }

    /// Whole spans the window must advance to keep the rearmost wheelset, at the absolute
    /// position `rear_wheel_m`, below `margin + l_s` in local coordinates (0 almost always).
    #[inline]
    pub(crate) fn spans_due(&self, rear_wheel_m: f64) -> usize {
        let ahead = self.to_local(rear_wheel_m) - self.rear_low_m;
        if ahead < self.spacing_m {
            0
        } else {
            (ahead / self.spacing_m).floor() as usize
        }
    }

    /// Shift one track state vector `x` (displacements, velocities or accelerations; the window
    /// track's slice, `track.dofs()` long) forward by `spans` sleeper spans in place: the rail
    /// through its sleeper values, the sleepers and ballast blocks directly; the new front entries
    /// are at rest. Does not move the origin ([`commit`](Self::commit) does, once for all vectors).
    pub(crate) fn shift_state(&mut self, track: &Track, spans: usize, x: &mut [f64]) {
        let (nm, ns) = (track.mode_count(), track.sleeper_count());
        debug_assert_eq!(x.len(), track.dofs());
        let (q, rest) = x.split_at_mut(nm);
        let (zs, zb) = rest.split_at_mut(ns);
        // w_i = sum_k q_k sin(pi k i / (N_s + 1)): the rail at the sleepers over the mode scale.
        self.dst.transform(q, &mut self.values);
        shift_down(&mut self.values, spans);
        self.dst.transform(&self.values, &mut self.modal);
        let inverse = 2.0 / (ns + 1) as f64;
        for (qk, &m) in q.iter_mut().zip(&self.modal) {
            *qk = inverse * m;
        }
        shift_down(zs, spans);
        shift_down(zb, spans);
    }

    /// Move the origin forward by `spans` (after [`shift_state`](Self::shift_state) on every
    /// state vector).
    pub(crate) fn commit(&mut self, spans: usize) {
        self.shifts += spans as u64;
    }
}

/// `x_i <- x_{i + s}`, the last `s` entries zero.
fn shift_down(x: &mut [f64], s: usize) {
    let n = x.len();
    let s = s.min(n);
    x.copy_within(s.., 0);
    x[n - s..].fill(0.0);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::{RAIL_SHARE, WheelLoad};

    /// Wheel span of the reference locomotive (first to last wheelset) \[m\]: 2 x 5.73 + 2 x 1.5.
    const SPAN_M: f64 = 14.46;

    fn max_abs(x: &[f64]) -> f64 {
        x.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
    }

    /// Loads of the four wheelsets (lumped, 2 x 100 kN) with the rear one at local `rear_m`.
    fn loads(rear_m: f64) -> Vec<WheelLoad> {
        [SPAN_M, SPAN_M - 3.0, 3.0, 0.0]
            .iter()
            .map(|&d| WheelLoad {
                x_m: rear_m + d,
                force_n: 2.0e5,
            })
            .collect()
    }

    #[test]
    fn static_decay_and_margin_follow_the_beam_on_elastic_foundation() {
        // Hetenyi, Beams on Elastic Foundation (1946): at omega -> 0 the decay rate is
        // beta = (k / (4 EI))^(1/4), k = (pad, ballast, subgrade in series) / l_s; the scan's
        // lowest frequency is f_pp / 2000 = 0.7 Hz, where inertia is still negligible.
        let p = TrackParams::default();
        let k = p.support_stiffness_series_n_m() / p.sleeper_spacing_m;
        let beta = (k / (4.0 * p.bending_stiffness_n_m2())).powf(0.25);
        let omega = std::f64::consts::TAU * p.pinned_pinned_frequency_hz() / 2000.0;
        let c = (p.rail_mass_per_length_kg_m * omega * omega
            - p.support_dynamic_stiffness(omega) / p.sleeper_spacing_m)
            / p.bending_stiffness_n_m2();
        let root = c.powf(0.25);
        let gamma0 = root.im.abs().min(root.re.abs());
        assert!(
            (gamma0 / beta - 1.0).abs() < 0.01,
            "{gamma0} vs beta {beta}"
        );
        // The least decay over the band is below the static one (waves cut on near the track's
        // resonance), and the margin is ln(1/A) / (2 gamma_min).
        let (gamma, f) = p.least_rail_decay();
        println!(
            "beta {beta:.3} /m; least decay {gamma:.3} /m at {f:.1} Hz; margin {:.2} m",
            p.window_margin_m()
        );
        assert!(gamma < 0.5 * beta && (10.0..200.0).contains(&f));
        assert!((p.window_margin_m() - 1e3f64.ln() / (2.0 * gamma)).abs() < 1e-12);
        // Hetenyi deflection on the window: the rear wheelset at its lowest local position.
        let no_shear = TrackParams {
            ballast_shear_stiffness_n_m: 0.0,
            ballast_shear_damping_n_s_m: 0.0,
            ..TrackParams::default()
        };
        let mut track = Track::window(no_shear.clone(), SPAN_M).unwrap();
        let frame = TrackWindow::new(&track, SPAN_M, 20.0).unwrap();
        let x = frame.margin_m();
        let u = track
            .static_deflection(&[WheelLoad {
                x_m: x,
                force_n: 2.0e5,
            }])
            .unwrap();
        let w = track.rail_displacement(&u, x).unwrap();
        let w0 = RAIL_SHARE * 2.0e5 * beta / (2.0 * k);
        println!(
            "window: rail deflection {:.4} mm, Hetenyi {:.4} mm",
            w * 1e3,
            w0 * 1e3
        );
        assert!((w / w0 - 1.0).abs() < 0.10, "deflection {w} vs {w0}");
    }

    #[test]
    fn a_shift_moves_the_sleeper_values_exactly_one_span_back() {
        // Any state whose rearmost sleeper is at rest: after the shift, the rail at sleeper i is
        // the old rail at sleeper i + 1 (one DST pair, to rounding), the sleepers and blocks
        // likewise, and the new front sleeper is at rest.
        let track = Track::window(TrackParams::default(), SPAN_M).unwrap();
        let mut frame = TrackWindow::new(&track, SPAN_M, 20.0).unwrap();
        let (nm, ns) = (track.mode_count(), track.sleeper_count());
        assert_eq!(nm, ns, "mode_ratio 1 keeps one mode per sleeper");
        let mut x: Vec<f64> = (0..track.dofs())
            .map(|i| ((i * 7919 % 101) as f64 / 50.0 - 1.0) * 1e-3)
            .collect();
        let rail_at = |x: &[f64], i: usize| {
            track
                .rail_displacement(x, track.sleeper_position_m(i))
                .unwrap()
        };
        // Make the rail at sleeper 1 zero: subtract mode shapes' combination... simplest: set the
        // rail's sleeper values directly through the inverse transform.
        let mut dst = Dst1::new(ns);
        let mut w: Vec<f64> = (1..=ns).map(|i| rail_at(&x, i)).collect();
        w[0] = 0.0;
        let mut q = vec![0.0; ns];
        dst.transform(&w, &mut q);
        let scale = (2.0 / (track.params().rail_mass_per_length_kg_m * track.length_m())).sqrt();
        for (xk, qk) in x[..nm].iter_mut().zip(&q) {
            *xk = qk * 2.0 / (ns + 1) as f64 / scale;
        }
        assert!(rail_at(&x, 1).abs() < 1e-15);
        let before = x.clone();
        frame.shift_state(&track, 1, &mut x);
        frame.commit(1);
        for i in 1..ns {
            let (now, was) = (rail_at(&x, i), rail_at(&before, i + 1));
            assert!(
                (now - was).abs() < 1e-12 * max_abs(&w),
                "rail at sleeper {i}"
            );
        }
        assert!(rail_at(&x, ns).abs() < 1e-12 * max_abs(&w));
        for r in [track.sleepers(), track.ballast_blocks()] {
            let (a, b) = (&x[r.clone()], &before[r]);
            assert_eq!(&a[..ns - 1], &b[1..]);
            assert_eq!(a[ns - 1], 0.0);
        }
        assert_eq!(frame.shifts(), 1);
        assert!((frame.origin_m() - frame.origin0_m - 0.6).abs() < 1e-12);
    }

    #[test]
    fn the_shifted_static_state_is_the_static_state_one_span_back() {
        // The locomotive's static deflection in the window, shifted by one span, against the
        // static deflection solved directly with the loads one span further back: they differ
        // only by what the margins cut off (the deflection there is e^{-beta d} ~ 1e-6 of the
        // peak), far below the 1e-4 asked.
        let mut track = Track::window(TrackParams::default(), SPAN_M).unwrap();
        let mut frame = TrackWindow::new(&track, SPAN_M, 20.0).unwrap();
        let ls = track.params().sleeper_spacing_m;
        let rear = frame.margin_m() + ls + 0.17;
        assert_eq!(frame.spans_due(frame.origin_m() + rear), 1);
        let mut shifted = track.static_deflection(&loads(rear)).unwrap();
        frame.shift_state(&track, 1, &mut shifted);
        let direct = track.static_deflection(&loads(rear - ls)).unwrap();
        let diff: Vec<f64> = shifted.iter().zip(&direct).map(|(a, b)| a - b).collect();
        let e = max_abs(&diff) / max_abs(&direct);
        println!("shifted vs direct static state: max difference {e:.2e} of the largest entry");
        assert!(e < 1e-4, "{e}");
        // And the rail under each wheel, the contact's input, agrees as closely.
        for load in loads(rear - ls) {
            let (a, b) = (
                track.rail_displacement(&shifted, load.x_m).unwrap(),
                track.rail_displacement(&direct, load.x_m).unwrap(),
            );
            assert!((a - b).abs() < 1e-4 * b.abs(), "{a} vs {b}");
        }
    }
}
