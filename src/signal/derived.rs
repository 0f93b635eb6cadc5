//! Regular, residual and difference signals of a synchronous average, by zeroing order bins
//! (McFadden, "Detecting fatigue cracks in gears by amplitude and phase demodulation of the
//! meshing vibration", J. Vib. Acoust. 108 (1986) 165-170; Lebold, McClintic, Campbell, Byington
//! & Maynard, "Review of vibration analysis methods for gearbox diagnostics and prognostics",
//! 54th MFPT meeting, 2000).
//!
//! With `z` teeth on the monitored shaft, `H` mesh harmonics, `S` shaft harmonics and `B`
//! sideband orders, and `M` points per revolution (orders up to `M/2`), the order sets are
//! - shaft orders `{1, .., S}`;
//! - mesh orders `{h z : h = 1..H, h z <= M/2}`;
//! - sidebands `{h z +- b : b = 1..B}` of every kept mesh order, within `1..=M/2`, minus the
//!   shaft and mesh orders already listed.
//!
//! and, each order removed in both of its DFT bins `k` and `M - k` so the signals stay real,
//! - regular `r` = only the shaft, mesh and sideband orders kept (order 0, the mean, excluded);
//! - residual = the average without order 0, the shaft orders and the mesh orders;
//! - difference `d` = the residual without the sidebands as well,
//!
//! so that `average = mean + r + d` exactly.

use std::collections::BTreeSet;

use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::spectrum::{OrderFft, keep_order_bins, zero_order_bins};
use crate::InputError;

/// Which orders make up the regular meshing components.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DerivedConfig {
    /// Teeth `z` on the monitored shaft's gear [-]: its mesh order (default 23, the pinion).
    pub teeth: usize,
    /// Shaft harmonics `S` treated as regular: orders 1..=S [-] (default 3: the shaft's
    /// unbalance, misalignment and eccentricity orders; a root crack's once-per-revolution
    /// impulse spreads over all orders and survives their removal).
    pub shaft_harmonics: usize,
    /// Mesh harmonics `H` treated as regular [-] (default 5; harmonics above `M/2` are skipped).
    pub mesh_harmonics: usize,
    /// Sideband orders `B` around each mesh harmonic [-] (default 1, "first-order sidebands").
    pub sideband_orders: usize,
}

impl Default for DerivedConfig {
    fn default() -> Self {
        Self {
            teeth: 23,
            shaft_harmonics: 3,
            mesh_harmonics: 5,
            sideband_orders: 1,
        }
    }
}

/// The order sets of the module doc for one waveform length.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OrderSets {
    /// Shaft orders `1..=S`.
    pub shaft: Vec<usize>,
    /// Mesh harmonic orders `h z` (ascending), first the fundamental `z`.
    pub mesh: Vec<usize>,
    /// Sideband orders of the mesh harmonics (ascending, disjoint from shaft and mesh).
    pub sidebands: Vec<usize>,
}

impl OrderSets {
    /// Builds the sets for waveforms of `points_per_rev` points.
    ///
    /// Fails when `z = 0`, `H = 0`, or the mesh fundamental plus its sidebands exceed the Nyquist
    /// order `M/2` (raise `points_per_rev`).
    pub fn new(cfg: &DerivedConfig, points_per_rev: usize) -> Result<Self, InputError> {
        let nyq = points_per_rev / 2;
        if cfg.teeth == 0 {
            return Err(InputError::new("derived.teeth", 0, "must be >= 1"));
        }
        if cfg.mesh_harmonics == 0 {
            return Err(InputError::new("derived.mesh_harmonics", 0, "must be >= 1"));
        }
        if cfg.teeth + cfg.sideband_orders > nyq {
            return Err(InputError::new(
                "derived.teeth",
                cfg.teeth,
                format!(
                    "mesh order + {} sideband orders must be <= the Nyquist order {nyq} \
                     (raise asa.points_per_rev)",
                    cfg.sideband_orders
                ),
            ));
        }
        let shaft: BTreeSet<usize> = (1..=cfg.shaft_harmonics.min(nyq)).collect();
        let mesh: BTreeSet<usize> = (1..=cfg.mesh_harmonics)
            .map(|h| h * cfg.teeth)
            .filter(|&o| o <= nyq)
            .collect();
        let mut sidebands = BTreeSet::new();
        for &o in &mesh {
            for b in 1..=cfg.sideband_orders {
                if o > b {
                    sidebands.insert(o - b);
                }
                if o + b <= nyq {
                    sidebands.insert(o + b);
                }
            }
        }
        let sidebands = sidebands
            .difference(&shaft.union(&mesh).copied().collect())
            .copied()
            .collect();
        Ok(Self {
            shaft: shaft.into_iter().collect(),
            mesh: mesh.into_iter().collect(),
            sidebands,
        })
    }

    /// Orders kept in the regular signal: shaft, mesh and sidebands.
    pub fn regular(&self) -> Vec<usize> {
        let mut v: Vec<usize> = [&self.shaft[..], &self.mesh, &self.sidebands].concat();
        v.sort_unstable();
        v
    }

    /// Orders removed to form the residual: 0, shaft and mesh.
    pub fn residual_removed(&self) -> Vec<usize> {
        let mut v: Vec<usize> = [&[0][..], &self.shaft, &self.mesh].concat();
        v.sort_unstable();
        v
    }

    /// Orders removed to form the difference signal: 0 and every regular order.
    pub fn difference_removed(&self) -> Vec<usize> {
        let mut v = self.regular();
        v.insert(0, 0);
        v
    }

    /// The first-order sidebands of the mesh fundamental, `z - 1` and `z + 1` (those that exist).
    pub(crate) fn fundamental_sidebands(&self) -> Vec<usize> {
        let z = self.mesh[0];
        [z.wrapping_sub(1), z + 1]
            .into_iter()
            .filter(|o| self.sidebands.contains(o))
            .collect()
    }
}

/// The three derived signals, each `M` points over one revolution.
#[derive(Debug, Clone, PartialEq)]
pub struct DerivedSignals {
    /// Regular meshing components (shaft, mesh, sidebands).
    pub regular: Vec<f64>,
    /// Average minus mean, shaft orders and mesh harmonics.
    pub residual: Vec<f64>,
    /// Residual minus the mesh sidebands.
    pub difference: Vec<f64>,
}

/// Derived signals from the DFT `spec` of the average (computed once by the caller).
pub fn derived_signals(
    fft: &OrderFft,
    spec: &[Complex64],
    sets: &OrderSets,
) -> Result<DerivedSignals, InputError> {
    let filtered = |keep: bool, orders: &[usize]| -> Result<Vec<f64>, InputError> {
        let mut s = spec.to_vec();
        if keep {
            keep_order_bins(&mut s, orders)?;
        } else {
            zero_order_bins(&mut s, orders)?;
        }
        fft.inverse_real(s)
    };
    Ok(DerivedSignals {
        regular: filtered(true, &sets.regular())?,
        residual: filtered(false, &sets.residual_removed())?,
        difference: filtered(false, &sets.difference_removed())?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_sets_of_the_pinion() {
        // z = 23, M = 1024: mesh orders 23, 46, .., 115; sidebands 22, 24, 45, 47, ...
        let sets = OrderSets::new(&DerivedConfig::default(), 1024).unwrap();
        assert_eq!(sets.shaft, vec![1, 2, 3]);
        assert_eq!(sets.mesh, vec![23, 46, 69, 92, 115]);
        assert_eq!(
            sets.sidebands,
            vec![22, 24, 45, 47, 68, 70, 91, 93, 114, 116]
        );
        assert_eq!(sets.fundamental_sidebands(), vec![22, 24]);
        // A 120-tooth gear on 256 points: only the fundamental fits below order 128.
        let gear = DerivedConfig {
            teeth: 120,
            ..DerivedConfig::default()
        };
        let sets = OrderSets::new(&gear, 256).unwrap();
        assert_eq!(sets.mesh, vec![120]);
        assert_eq!(sets.sidebands, vec![119, 121]);
        assert!(OrderSets::new(&gear, 128).is_err());
    }
}
