//! Zhai's ballasted track ([`crate::track::Track`]) as the [`TrackModel`] of the coupled model.
//!
//! Sign conventions, checked against both modules: the track measures its displacements
//! **downward** from the unloaded equilibrium, the vehicle its z **upward**; the contact
//! compression of wheelset `k` is `dz = -u_z,k - z_r(x_k) - z_0(x_k)` (wheel down, rail down, rail
//! dip down, [`super::assembly`]); the Hertz force `P = (dz / G)^1.5` pushes the wheelset **up**
//! (`+P` on its z) and the rails **down**: the track receives `+P` as its (downward) wheel load,
//! i.e. the reaction `-P` in the vehicle's upward z. A [`crate::track::WheelLoad`] is the lumped
//! force of the wheelset on both rails, as the planar vehicle's contact force is.

use super::track_model::TrackModel;
use crate::InputError;
use crate::track::{RailPoints, Track, TrackModelKind, TrackParams, TrackWindow, WheelLoad};
use crate::vehicle::dofs::AXLES;

/// The Zhai track with the rail mode shapes sampled under the four wheelsets: a full track (as
/// long as the run, positions on the line are its own coordinate) or a window that travels with
/// the vehicle ([`TrackWindow`]: positions on the line are mapped to the window's coordinate).
///
/// Per evaluation: [`TrackModel::rail_displacements`] samples the shapes at the wheel positions
/// once ([`Track::locate`]); [`TrackModel::accelerations`] projects the contact forces with the
/// same samples ([`Track::accelerations_at`]). No allocation per evaluation.
#[derive(Debug, Clone)]
pub struct ZhaiTrack {
    track: Track,
    points: RailPoints,
    window: Option<TrackWindow>,
    start_position_m: f64,
}

impl ZhaiTrack {
    /// Wraps a full track (positions on the line are the track's own coordinate).
    pub(crate) fn new(track: Track) -> Self {
        let points = track.rail_points(AXLES);
        let start_position_m = track.start_position_m();
        Self {
            track,
            points,
            window: None,
            start_position_m,
        }
    }

    /// A moving window ([`Track::window`]) for a vehicle of wheel span `wheel_span_m` whose
    /// rearmost wheelset starts at the line position `rear_wheel_start_m`.
    pub fn window(
        params: TrackParams,
        wheel_span_m: f64,
        rear_wheel_start_m: f64,
    ) -> Result<Self, InputError> {
        let track = Track::window(params, wheel_span_m)?;
        let window = TrackWindow::new(&track, wheel_span_m, rear_wheel_start_m)?;
        let points = track.rail_points(AXLES);
        Ok(Self {
            track,
            points,
            window: Some(window),
            start_position_m: rear_wheel_start_m,
        })
    }

    /// The track of a run as `params.model` asks: a window ([`ZhaiTrack::window`]), or a full
    /// track ([`Track::for_run`]) on which the vehicle of wheel span `wheel_span_m` (first to last
    /// wheelset) travels `distance_m`. Either way the rearmost wheelset starts at
    /// [`start_position_m`](Self::start_position_m) = `end_margin_m` on the line, so both models
    /// put the wheels, sleepers and irregularity at the same line positions.
    pub fn for_run(
        params: TrackParams,
        wheel_span_m: f64,
        distance_m: f64,
    ) -> Result<Self, InputError> {
        match params.model {
            TrackModelKind::Full => {
                Ok(Self::new(Track::for_run(params, wheel_span_m, distance_m)?))
            }
            TrackModelKind::Window => {
                let start = params.end_margin_m;
                Self::window(params, wheel_span_m, start)
            }
        }
    }

    /// Where the rearmost wheelset starts on the line (m).
    pub fn start_position_m(&self) -> f64 {
        self.start_position_m
    }

    /// The track (in its own coordinate).
    pub fn track(&self) -> &Track {
        &self.track
    }

    /// The window's frame, if this is a moving window.
    pub(crate) fn window_frame(&self) -> Option<&TrackWindow> {
        self.window.as_ref()
    }

    /// Whole spans the window advanced (0 for a full track).
    pub(crate) fn window_shifts(&self) -> u64 {
        self.window.as_ref().map_or(0, TrackWindow::shifts)
    }

    /// Restore the spans advanced (a saved state); no effect on a full track.
    pub(crate) fn set_window_shifts(&mut self, shifts: u64) {
        if let Some(w) = &mut self.window {
            w.set_shifts(shifts);
        }
    }

    /// Line positions to the track's coordinate.
    fn local(&self, x_m: &[f64; AXLES]) -> [f64; AXLES] {
        match &self.window {
            Some(w) => x_m.map(|x| w.to_local(x)),
            None => *x_m,
        }
    }
}

impl TrackModel for ZhaiTrack {
    fn dofs(&self) -> usize {
        self.track.dofs()
    }

    fn length_m(&self) -> f64 {
        if self.window.is_some() {
            f64::INFINITY
        } else {
            self.track.length_m()
        }
    }

    fn rail_displacements(
        &mut self,
        u: &[f64],
        _v: &[f64],
        x_m: &[f64; AXLES],
        z_out: &mut [f64; AXLES],
    ) -> Result<(), InputError> {
        let local = self.local(x_m);
        self.track.locate(&mut self.points, &local)?;
        self.track.rail_displacements_at(&self.points, u, z_out)
    }

    fn accelerations(
        &mut self,
        u: &[f64],
        v: &[f64],
        forces_n: &[f64; AXLES],
        a: &mut [f64],
    ) -> Result<(), InputError> {
        self.track.accelerations_at(u, v, &self.points, forces_n, a)
    }

    fn static_state(
        &mut self,
        x_m: &[f64; AXLES],
        forces_n: &[f64; AXLES],
    ) -> Result<Vec<f64>, InputError> {
        let loads: Vec<WheelLoad> = self
            .local(x_m)
            .iter()
            .zip(forces_n)
            .map(|(&x_m, &force_n)| WheelLoad { x_m, force_n })
            .collect();
        self.track.static_deflection(&loads)
    }

    fn highest_circular_frequency(&self) -> f64 {
        self.track.highest_circular_frequency()
    }

    fn rail_shape_gram(&self, x_m: &[f64; AXLES]) -> Result<[[f64; AXLES]; AXLES], InputError> {
        let mut points = self.track.rail_points(AXLES);
        self.track.locate(&mut points, &self.local(x_m))?;
        let n = self.track.dofs();
        let nm = self.track.mode_count();
        let mut out = [[0.0; AXLES]; AXLES];
        // z_i . z_j = sum_k Z_k(x_i) Z_k(x_j): read the sampled shapes back through unit modal
        // states (rail displacement at x_i for q = e_k is Z_k(x_i)).
        let mut shapes = vec![[0.0; AXLES]; nm];
        let mut unit = vec![0.0; n];
        for (k, row) in shapes.iter_mut().enumerate() {
            unit[k] = 1.0;
            for (i, z) in row.iter_mut().enumerate() {
                *z = self.track.rail_state_at(&points, i, &unit, &unit)?.0;
            }
            unit[k] = 0.0;
        }
        for row in &shapes {
            for i in 0..AXLES {
                for j in 0..AXLES {
                    out[i][j] += row[i] * row[j];
                }
            }
        }
        Ok(out)
    }

    fn dof_name(&self, i: usize) -> String {
        self.track.dof_name(i)
    }

    fn window_spans_due(&self, rear_wheel_x_m: f64) -> usize {
        self.window
            .as_ref()
            .map_or(0, |w| w.spans_due(rear_wheel_x_m))
    }

    fn shift_window(&mut self, spans: usize, vectors: [&mut [f64]; 4]) {
        if let Some(w) = &mut self.window {
            for x in vectors {
                w.shift_state(&self.track, spans, x);
            }
            w.commit(spans);
        }
    }
}
