//! The crack of every case of a study: even steps in depth (scenario D) or length (scenario W),
//! case 0 healthy.

use serde::{Deserialize, Serialize};

use super::config::{CrackGrowth, StudyConfig};
use crate::InputError;
use crate::gear::{CrackParams, CrackProfile, PairGeometry, crack};

/// One case: its crack and the sizes reported against it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StudyCase {
    /// Case number, 0 = healthy.
    pub index: usize,
    /// Crack depth at the starting face \[mm\] (0 for the healthy case).
    pub depth_mm: f64,
    /// Crack depth \[% of the limit h_c / sin(nu)\].
    pub depth_pct: f64,
    /// Cracked length along the face width \[% of the face width\] (0 for the healthy case).
    pub length_pct: f64,
    /// The crack given to the scenario (depth 0 = healthy).
    pub crack: CrackParams,
}

impl StudyCase {
    /// The crack size the study varies \[%\]: depth percent of the limit (D) or length percent of
    /// the face width (W).
    pub(crate) fn size_pct(&self, growth: CrackGrowth) -> f64 {
        match growth {
            CrackGrowth::Depth => self.depth_pct,
            CrackGrowth::Width => self.length_pct,
        }
    }

    /// Whether the pinion is healthy in this case.
    pub(crate) fn is_healthy(&self) -> bool {
        self.depth_mm == 0.0
    }
}

/// The cases of a study, case 0 healthy, then even steps up to the largest crack:
/// - D: depth `i / (n - 1) * max_crack_pct` % of the limit, uniform over the whole face;
/// - W: depth `width_depth_pct` % of the limit at the starting face, length `i / (n - 1) * 100` %
///   of the face width with the `width_profile` taper.
///
/// The limit is `crack::max_depth_mm` = h_c / sin(nu) at the base scenario's crack angle (Chen &
/// Shao 2011). The crack angle and the cracked tooth come from `cfg.base.crack`.
pub fn build_cases(cfg: &StudyConfig) -> Result<Vec<StudyCase>, InputError> {
    cfg.validate()?;
    let geometry = PairGeometry::new(&cfg.base.gear)?;
    let template = CrackParams {
        depth_mm: 0.0,
        ..cfg.base.crack
    };
    template.validate(&geometry)?;
    let limit_mm = crack::max_depth_mm(&geometry, template.angle_deg);
    let last = (cfg.cases - 1) as f64;
    let cases = (0..cfg.cases)
        .map(|i| {
            let step = i as f64 / last;
            let (depth_pct, length_pct, profile) = match cfg.growth {
                CrackGrowth::Depth => (step * cfg.max_crack_pct, 100.0, CrackProfile::Uniform),
                CrackGrowth::Width => (cfg.width_depth_pct, step * 100.0, cfg.width_profile),
            };
            let healthy = i == 0;
            let depth_mm = if healthy {
                0.0
            } else {
                depth_pct / 100.0 * limit_mm
            };
            StudyCase {
                index: i,
                depth_mm,
                depth_pct: if healthy { 0.0 } else { depth_pct },
                length_pct: if healthy { 0.0 } else { length_pct },
                crack: CrackParams {
                    depth_mm,
                    // CrackParams needs a length in (0, 100]; the healthy case has no crack at all.
                    length_pct: if healthy { 100.0 } else { length_pct },
                    profile,
                    ..template
                },
            }
        })
        .collect();
    Ok(cases)
}

/// The depth limit h_c / sin(nu) \[mm\] of the study's pinion and crack angle.
pub fn depth_limit_mm(cfg: &StudyConfig) -> Result<f64, InputError> {
    let geometry = PairGeometry::new(&cfg.base.gear)?;
    Ok(crack::max_depth_mm(&geometry, cfg.base.crack.angle_deg))
}
