//! Track parameters (per rail, docs/model.md section 6) and their validation.

use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::InputError;

/// Zhai's vertical ballasted track, values **per rail** (the model carries one rail with its half
/// of the supports; see the [`track`](crate::track) module for how the two rails are lumped).
///
/// Defaults are the reference values of docs/model.md section 6 (representative values of Zhai's
/// group for a 60 kg/m rail on concrete sleepers).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackParams {
    /// Young's modulus of the rail steel \[Pa\].
    pub rail_youngs_modulus_pa: f64,
    /// Second moment of area of the rail section about the horizontal axis \[m^4\].
    pub rail_second_moment_m4: f64,
    /// Rail mass per unit length \[kg/m\].
    pub rail_mass_per_length_kg_m: f64,
    /// Sleeper spacing \[m\].
    pub sleeper_spacing_m: f64,
    /// Sleeper mass carried by one rail (half a sleeper) \[kg\].
    pub sleeper_mass_kg: f64,
    /// Rail pad (and fastening) vertical stiffness \[N/m\].
    pub pad_stiffness_n_m: f64,
    /// Rail pad vertical damping \[N s/m\].
    pub pad_damping_n_s_m: f64,
    /// Vibrating ballast mass under one sleeper end \[kg\].
    pub ballast_mass_kg: f64,
    /// Ballast vertical stiffness (sleeper to ballast block) \[N/m\].
    pub ballast_stiffness_n_m: f64,
    /// Ballast vertical damping \[N s/m\].
    pub ballast_damping_n_s_m: f64,
    /// Shear stiffness between neighbouring ballast blocks \[N/m\] (0 switches the coupling off).
    pub ballast_shear_stiffness_n_m: f64,
    /// Shear damping between neighbouring ballast blocks \[N s/m\].
    pub ballast_shear_damping_n_s_m: f64,
    /// Subgrade (formation) stiffness under one ballast block \[N/m\].
    pub subgrade_stiffness_n_m: f64,
    /// Subgrade damping under one ballast block \[N s/m\].
    pub subgrade_damping_n_s_m: f64,
    /// Number of rail modes kept as a fraction of the number of sleepers, in (0, 1].
    /// 1 keeps every mode the sleepers resolve (half-wavelengths down to one sleeper span; the
    /// highest is about 1.44 kHz for the reference rail, 1.7 times the 849 Hz mesh frequency).
    pub mode_ratio: f64,
    /// Track length kept beyond the vehicle at each end by [`Track::for_run`](super::Track::for_run)
    /// \[m\]: the simply supported rail ends disturb the deflection over a few metres only
    /// (decay length 1/beta ~ 0.9 m), the margin keeps end reflections away from the wheels.
    pub end_margin_m: f64,
    /// Which track model a run uses: the moving [`TrackModelKind::Window`] (default) or the
    /// [`TrackModelKind::Full`] track as long as the run (the reference it is checked against).
    pub model: TrackModelKind,
    /// Amplitude attenuation that the moving window's margins give a rail wave on its round trip
    /// from the wheels to the window's end and back, in (0, 1). Default 1e-3 (-60 dB); the margin
    /// follows from the least-decaying rail wave ([`TrackParams::window_margin_m`]).
    pub window_attenuation: f64,
}

/// The track model of a run (`[track] model = "window" | "full"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TrackModelKind {
    /// A window of fixed length that travels with the vehicle ([`crate::track::TrackWindow`]): the
    /// cost per step does not depend on the distance run.
    #[default]
    Window,
    /// A track as long as the run ([`Track::for_run`](super::Track::for_run)) with
    /// `end_margin_m` beyond the vehicle at both ends.
    Full,
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            rail_youngs_modulus_pa: 2.059e11,
            rail_second_moment_m4: 3.217e-5,
            rail_mass_per_length_kg_m: 60.64,
            sleeper_spacing_m: 0.6,
            sleeper_mass_kg: 125.5,
            pad_stiffness_n_m: 6.5e7,
            pad_damping_n_s_m: 7.5e4,
            ballast_mass_kg: 531.4,
            ballast_stiffness_n_m: 1.3775e8,
            ballast_damping_n_s_m: 5.88e4,
            ballast_shear_stiffness_n_m: 7.84e7,
            ballast_shear_damping_n_s_m: 8.0e4,
            subgrade_stiffness_n_m: 7.75e7,
            subgrade_damping_n_s_m: 3.115e4,
            mode_ratio: 1.0,
            end_margin_m: 20.0,
            model: TrackModelKind::Window,
            window_attenuation: 1e-3,
        }
    }
}

impl TrackParams {
    /// Check every field: masses, stiffnesses of the load path and geometry > 0, dampings and the
    /// ballast shear coupling >= 0, `mode_ratio` in (0, 1]. Field names are prefixed `track.`.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        let positive = [
            ("track.rail_youngs_modulus_pa", self.rail_youngs_modulus_pa),
            ("track.rail_second_moment_m4", self.rail_second_moment_m4),
            (
                "track.rail_mass_per_length_kg_m",
                self.rail_mass_per_length_kg_m,
            ),
            ("track.sleeper_spacing_m", self.sleeper_spacing_m),
            ("track.sleeper_mass_kg", self.sleeper_mass_kg),
            ("track.pad_stiffness_n_m", self.pad_stiffness_n_m),
            ("track.ballast_mass_kg", self.ballast_mass_kg),
            ("track.ballast_stiffness_n_m", self.ballast_stiffness_n_m),
            ("track.subgrade_stiffness_n_m", self.subgrade_stiffness_n_m),
        ];
        for (field, value) in positive {
            InputError::check_positive(field, value)?;
        }
        let non_negative = [
            ("track.pad_damping_n_s_m", self.pad_damping_n_s_m),
            ("track.ballast_damping_n_s_m", self.ballast_damping_n_s_m),
            (
                "track.ballast_shear_stiffness_n_m",
                self.ballast_shear_stiffness_n_m,
            ),
            (
                "track.ballast_shear_damping_n_s_m",
                self.ballast_shear_damping_n_s_m,
            ),
            ("track.subgrade_damping_n_s_m", self.subgrade_damping_n_s_m),
            ("track.end_margin_m", self.end_margin_m),
        ];
        for (field, value) in non_negative {
            InputError::check_non_negative(field, value)?;
        }
        if !(self.mode_ratio > 0.0 && self.mode_ratio <= 1.0) {
            return Err(InputError::new(
                "track.mode_ratio",
                self.mode_ratio,
                "must be within (0, 1]: more rail modes than sleepers alias onto lower modes at the supports",
            ));
        }
        if !(self.window_attenuation > 0.0 && self.window_attenuation < 1.0) {
            return Err(InputError::new(
                "track.window_attenuation",
                self.window_attenuation,
                "must be within (0, 1): the wave amplitude left after the round trip to the window's end",
            ));
        }
        Ok(())
    }

    /// Bending stiffness of the rail EI \[N m^2\].
    pub(crate) fn bending_stiffness_n_m2(&self) -> f64 {
        self.rail_youngs_modulus_pa * self.rail_second_moment_m4
    }

    /// Vertical stiffness of one support with pad, ballast and subgrade in series \[N/m\]:
    /// `1 / (1/k_p + 1/k_b + 1/k_f)` (exact for the static support when the shear coupling is off).
    pub fn support_stiffness_series_n_m(&self) -> f64 {
        1.0 / (1.0 / self.pad_stiffness_n_m
            + 1.0 / self.ballast_stiffness_n_m
            + 1.0 / self.subgrade_stiffness_n_m)
    }
}

/// Frequencies sampled by [`TrackParams::least_rail_decay`] over `(0, f_pp]`.
const DECAY_SCAN_POINTS: usize = 2000;

impl TrackParams {
    /// Pinned-pinned frequency of the rail between two sleepers \[Hz\]:
    /// `(pi / l_s)^2 sqrt(EI / m_r) / (2 pi)`, the top of the modal band with `mode_ratio = 1`.
    pub(crate) fn pinned_pinned_frequency_hz(&self) -> f64 {
        let ei_over_m = self.bending_stiffness_n_m2() / self.rail_mass_per_length_kg_m;
        (std::f64::consts::PI / self.sleeper_spacing_m).powi(2) * ei_over_m.sqrt()
            / std::f64::consts::TAU
    }

    /// Dynamic stiffness of one discrete support seen from the rail at circular frequency `omega`
    /// \[N/m\], complex: the pad `k_p + i omega c_p` in series with the sleeper mass on the ballast
    /// spring `k_b + i omega c_b`, in series with the ballast block mass on the subgrade
    /// `k_f + i omega c_f` (the chain of Zhai's support, without the shear coupling).
    pub(crate) fn support_dynamic_stiffness(&self, omega: f64) -> Complex64 {
        let c = |k: f64, d: f64| Complex64::new(k, omega * d);
        let w2 = omega * omega;
        let subgrade =
            c(self.subgrade_stiffness_n_m, self.subgrade_damping_n_s_m) - self.ballast_mass_kg * w2;
        let ballast = c(self.ballast_stiffness_n_m, self.ballast_damping_n_s_m);
        let on_sleeper = 1.0 / (1.0 / ballast + 1.0 / subgrade) - self.sleeper_mass_kg * w2;
        let pad = c(self.pad_stiffness_n_m, self.pad_damping_n_s_m);
        1.0 / (1.0 / pad + 1.0 / on_sleeper)
    }

    /// The least spatial decay rate of a free wave in the rail \[1/m\] over the modal band
    /// `(0, f_pp]`, and the frequency where it occurs \[Hz\]: `(gamma_min, f)`.
    ///
    /// The rail is an Euler-Bernoulli beam on the supports smeared over the sleeper spacing
    /// (Winkler foundation with the frequency-dependent stiffness per length
    /// `s(omega) = K_d(omega) / l_s`, [`support_dynamic_stiffness`](Self::support_dynamic_stiffness)).
    /// A wave `e^{i (kappa x - omega t)}` obeys `EI kappa^4 = m_r omega^2 - s(omega)`; of the four
    /// roots `kappa`, the one with the smallest `|Im kappa|` travels furthest, its amplitude
    /// falling as `e^{-|Im kappa| x}`. At `omega -> 0` this is the static decay of Hetenyi's beam
    /// on elastic foundation, `beta = (k / (4 EI))^(1/4)` (about 1.15 /m, 1/beta = 0.87 m, for the
    /// reference track); near the track's resonance (about 60 Hz, where waves cut on) the decay is
    /// least, about 0.28 /m for the reference track (a 3.6 m decay length). The smeared supports
    /// miss the pass band of the discrete supports at the pinned-pinned frequency (1.44 kHz),
    /// where the pads barely move: that part is checked by the window-against-full-track test.
    pub(crate) fn least_rail_decay(&self) -> (f64, f64) {
        let ei = self.bending_stiffness_n_m2();
        let f_top = self.pinned_pinned_frequency_hz();
        let mut best = (f64::INFINITY, 0.0);
        for i in 1..=DECAY_SCAN_POINTS {
            let f = f_top * i as f64 / DECAY_SCAN_POINTS as f64;
            let omega = std::f64::consts::TAU * f;
            let foundation = self.support_dynamic_stiffness(omega) / self.sleeper_spacing_m;
            let c = (self.rail_mass_per_length_kg_m * omega * omega - foundation) / ei;
            let root = c.powf(0.25);
            // The four roots are root * i^m; their imaginary parts are +-Im root, +-Re root.
            let gamma = root.im.abs().min(root.re.abs());
            if gamma < best.0 {
                best = (gamma, f);
            }
        }
        best
    }

    /// Margin the moving window keeps beyond the outer wheelsets at each end \[m\]:
    /// `d = ln(1 / A) / (2 gamma_min)`, so that the least-decaying rail wave
    /// ([`least_rail_decay`](Self::least_rail_decay)) radiated by a wheel comes back from the
    /// window's (pinned) end attenuated to `A = window_attenuation` of its amplitude after the
    /// round trip `2 d`. The same holds for the wake the window drops behind the vehicle. For the
    /// reference track and `A = 1e-3`, `d = 6.91 / 0.563 = 12.3 m` (14 times the static decay
    /// length 1/beta, where the static deflection has fallen to `e^{-14}`).
    pub(crate) fn window_margin_m(&self) -> f64 {
        let (gamma, _) = self.least_rail_decay();
        (1.0 / self.window_attenuation).ln() / (2.0 * gamma)
    }
}
