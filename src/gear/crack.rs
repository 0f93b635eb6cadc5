//! Tooth root crack on one pinion tooth (Tian 2004; Chen & Shao, Eng. Failure Analysis 18 (2011)
//! 2149).
//!
//! The crack starts at the root of the chosen pinion tooth, on the loaded side, and runs at the
//! angle nu to the tooth centre line with depth q. Its tip lies h_q = h_c - q sin(nu) from the centre
//! line, h_c being the half thickness where it starts (r_b1 sin(alpha2) when the root circle is below
//! the base circle). Sections wider than the crack tip (h_x > h_q) lose the part beyond it:
//! I = (h_q + h_x)^3 L / 12, A = (h_q + h_x) L. The model holds while q sin(nu) < h_c (the crack has
//! not reached the centre line); deeper cracks are refused. As in Chen & Shao (2011), the crack
//! changes only the tooth beam (bending, shear, axial terms); the Hertz and fillet-foundation terms
//! stay those of the healthy tooth.
//!
//! Along the face width z in [0, L] (z = 0 at the face where the crack is deepest) the depth is
//! - `uniform`: q0 for z < L_c, 0 beyond (through-width when L_c = L);
//! - `parabolic`: q0 sqrt(1 - z / L_c) for z < L_c, 0 beyond (Chen & Shao 2011);
//! - `linear`: q0 (1 - z / L_c) for z < L_c, 0 beyond;
//!
//! with L_c = length_pct / 100 L. The face is cut into N equal strips, each a tooth pair of width L/N
//! with the depth at its centre; the strips act in parallel.

use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::geometry::PairGeometry;
use super::pair_stiffness::ToothBeam;
use crate::InputError;

/// Shape of the crack depth along the face width (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CrackProfile {
    /// Constant depth over the cracked length.
    #[default]
    Uniform,
    /// q0 sqrt(1 - z / L_c).
    Parabolic,
    /// q0 (1 - z / L_c).
    Linear,
}

impl FromStr for CrackProfile {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "uniform" => Ok(Self::Uniform),
            "parabolic" => Ok(Self::Parabolic),
            "linear" => Ok(Self::Linear),
            other => Err(format!(
                "unknown crack profile '{other}' (uniform, parabolic, linear)"
            )),
        }
    }
}

/// The crack as the user gives it. The default is no crack (depth 0) at the reference angle 45 deg.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CrackParams {
    /// Depth q0 at the deepest face \[mm\]; 0 = healthy.
    pub depth_mm: f64,
    /// Angle nu between the crack and the tooth centre line \[deg\], in (0, 90]. Reference 45.
    pub angle_deg: f64,
    /// Cracked length L_c along the face width \[% of the face width\], in (0, 100].
    pub length_pct: f64,
    /// Depth profile along the face width.
    pub profile: CrackProfile,
    /// Index of the cracked pinion tooth, 0 <= tooth < z1 (see the angle convention in `tvms`).
    pub tooth: usize,
}

impl Default for CrackParams {
    fn default() -> Self {
        Self {
            depth_mm: 0.0,
            angle_deg: 45.0,
            length_pct: 100.0,
            profile: CrackProfile::Uniform,
            tooth: 0,
        }
    }
}

/// Half thickness h_c \[m\] of the pinion tooth where the root crack starts.
pub(crate) fn crack_start_half_thickness_m(geometry: &PairGeometry) -> f64 {
    ToothBeam::healthy(&geometry.pinion).root_half_thickness() * geometry.pinion.base_radius_m
}

/// Largest admissible depth \[mm\] at `angle_deg`: h_c / sin(nu) (exclusive).
pub fn max_depth_mm(geometry: &PairGeometry, angle_deg: f64) -> f64 {
    crack_start_half_thickness_m(geometry) * 1e3 / angle_deg.to_radians().sin()
}

impl CrackParams {
    /// Checks the crack against the pinion it sits on.
    pub(crate) fn validate(&self, geometry: &PairGeometry) -> Result<(), InputError> {
        InputError::check_non_negative("crack.depth_mm", self.depth_mm)?;
        let nu = self.angle_deg;
        if !(nu.is_finite() && nu > 0.0 && nu <= 90.0) {
            return Err(InputError::new(
                "crack.angle_deg",
                nu,
                "must be within (0, 90] deg",
            ));
        }
        let len = self.length_pct;
        if !(len.is_finite() && len > 0.0 && len <= 100.0) {
            return Err(InputError::new(
                "crack.length_pct",
                len,
                "must be within (0, 100] % of the face width",
            ));
        }
        let z1 = geometry.pinion.teeth as usize;
        if self.tooth >= z1 {
            return Err(InputError::new(
                "crack.tooth",
                self.tooth,
                format!("must be < {z1} (pinion teeth are numbered 0..{})", z1 - 1),
            ));
        }
        let limit = max_depth_mm(geometry, nu);
        if self.depth_mm >= limit {
            return Err(InputError::new(
                "crack.depth_mm",
                format!("{} mm", self.depth_mm),
                format!(
                    "must be < {limit:.3} mm at {nu} deg: q sin(nu) must stay below the half \
                     thickness {:.3} mm at the root, or the crack reaches the tooth centre line",
                    crack_start_half_thickness_m(geometry) * 1e3
                ),
            ));
        }
        Ok(())
    }

    /// Depth \[mm\] at the fraction `z_frac` = z / L of the face width.
    pub(crate) fn depth_at_mm(&self, z_frac: f64) -> f64 {
        let lc = self.length_pct / 100.0;
        if z_frac >= lc {
            return 0.0;
        }
        let rest = 1.0 - z_frac / lc;
        match self.profile {
            CrackProfile::Uniform => self.depth_mm,
            CrackProfile::Parabolic => self.depth_mm * rest.sqrt(),
            CrackProfile::Linear => self.depth_mm * rest,
        }
    }

    /// Depth \[m\] at the centre of each of `slices` equal strips of the face.
    pub(crate) fn slice_depths_m(&self, slices: usize) -> Vec<f64> {
        (0..slices)
            .map(|n| 1e-3 * self.depth_at_mm((n as f64 + 0.5) / slices as f64))
            .collect()
    }

    /// The cracked pinion tooth beam for depth `q_m` (healthy for q = 0).
    pub fn beam(&self, geometry: &PairGeometry, q_m: f64) -> ToothBeam {
        let healthy = ToothBeam::healthy(&geometry.pinion);
        if q_m <= 0.0 {
            return healthy;
        }
        let hc = crack_start_half_thickness_m(geometry);
        let hq = hc - q_m * self.angle_deg.to_radians().sin();
        healthy.with_crack(hq / geometry.pinion.base_radius_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gear::geometry::GearPairParams;

    fn reference() -> PairGeometry {
        PairGeometry::new(&GearPairParams::default()).unwrap()
    }

    #[test]
    fn profiles_follow_their_formulas() {
        let c = CrackParams {
            depth_mm: 4.0,
            length_pct: 50.0,
            profile: CrackProfile::Parabolic,
            ..Default::default()
        };
        // q0 sqrt(1 - z/Lc) at z/L = 0.25, Lc/L = 0.5: 4 sqrt(0.5).
        assert!((c.depth_at_mm(0.25) - 4.0 * 0.5f64.sqrt()).abs() < 1e-12);
        assert_eq!(c.depth_at_mm(0.6), 0.0);
        let lin = CrackParams {
            profile: CrackProfile::Linear,
            ..c
        };
        assert!((lin.depth_at_mm(0.25) - 2.0).abs() < 1e-12);
        let uni = CrackParams {
            profile: CrackProfile::Uniform,
            ..c
        };
        assert_eq!(uni.depth_at_mm(0.49), 4.0);
    }

    #[test]
    fn crack_reaching_the_centre_line_is_refused_with_the_limit_in_mm() {
        let g = reference();
        // h_c = r_b1 sin(alpha2) for the pinion (root below base): about 8.98 mm; at 45 deg the
        // limit is h_c / sin 45 deg, about 12.7 mm.
        let hc = crack_start_half_thickness_m(&g) * 1e3;
        let expected = g.pinion.base_radius_m * 1e3 * g.pinion.base_half_angle_rad.sin();
        assert!((hc - expected).abs() < 1e-9);
        let limit = max_depth_mm(&g, 45.0);
        let ok = CrackParams {
            depth_mm: limit * 0.999,
            ..Default::default()
        };
        assert!(ok.validate(&g).is_ok());
        let bad = CrackParams {
            depth_mm: limit,
            ..Default::default()
        };
        let msg = bad.validate(&g).unwrap_err().to_string();
        assert!(msg.contains("crack.depth_mm"), "{msg}");
        assert!(msg.contains(&format!("{limit:.3} mm")), "{msg}");
    }

    #[test]
    fn every_bad_crack_field_is_named() {
        let g = reference();
        let cases = [
            (
                "crack.depth_mm",
                CrackParams {
                    depth_mm: -1.0,
                    ..Default::default()
                },
            ),
            (
                "crack.depth_mm",
                CrackParams {
                    depth_mm: f64::NAN,
                    ..Default::default()
                },
            ),
            (
                "crack.angle_deg",
                CrackParams {
                    angle_deg: 0.0,
                    ..Default::default()
                },
            ),
            (
                "crack.angle_deg",
                CrackParams {
                    angle_deg: 95.0,
                    ..Default::default()
                },
            ),
            (
                "crack.length_pct",
                CrackParams {
                    length_pct: 0.0,
                    ..Default::default()
                },
            ),
            (
                "crack.length_pct",
                CrackParams {
                    length_pct: 101.0,
                    ..Default::default()
                },
            ),
            (
                "crack.tooth",
                CrackParams {
                    tooth: 23,
                    ..Default::default()
                },
            ),
        ];
        for (field, c) in cases {
            let e = c.validate(&g).unwrap_err();
            assert_eq!(e.field, field, "{e}");
        }
    }
}
