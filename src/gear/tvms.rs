//! Time-varying mesh stiffness (TVMS) over one pinion revolution, as a table and a fast lookup.
//!
//! # Pinion angle convention
//!
//! - The pinion angle theta \[rad\] increases in the driving direction: the direction of rotation in
//!   which each pinion tooth's contact point runs along the line of action from the start of contact
//!   A (the gear tip on the pinion flank, near the pinion root) to the end of contact E (the pinion
//!   tip). The contact advances r_b1 d theta along the line of action.
//! - Pinion teeth are numbered in the order they enter the mesh: tooth j starts its engagement
//!   (contact at A) at theta = j 2 pi / z1. So theta = 0 is the start of engagement of tooth 0, and
//!   the cracked tooth c (`CrackParams::tooth`, default 0) engages over
//!   [2 pi c / z1, 2 pi c / z1 + eps p_b / r_b1).
//! - The lookup accepts any real angle and wraps it periodically (period 2 pi).
//!
//! A mesh period is 2 pi / z1 = p_b / r_b1. Within the cracked tooth's engagement the first
//! (eps - 1) p_b / r_b1 is double contact with the preceding tooth, then single contact up to
//! p_b / r_b1, then double contact with the following tooth.
//!
//! # Table
//!
//! `points_per_mesh` points per mesh period, z1 periods: theta_i = i 2 pi / (z1 points_per_mesh).
//! The pair stiffness is evaluated on the grid d_j = j p_b / points_per_mesh along the path of
//! contact, which every pair visits, so the healthy table is exactly (bitwise) periodic with the mesh
//! period. The pairs in contact add in parallel; each strip of the face is one pair of width L/N.

use serde::{Deserialize, Serialize};

use super::crack::CrackParams;
use super::geometry::{GearPairParams, PairGeometry};
use super::pair_stiffness::{MeshModel, SectionMoments, tooth_compliance};
use super::quadrature::GaussLegendre;
use crate::InputError;

/// Fewest table points per mesh period: the mean mesh stiffness of a coarser table is not within
/// 1 % of the converged one. The error of the mean against a 4096-point table falls about as
/// 44 % / N and scatters with N (docs/model.md section 3.4): below 1 % from N = 48 on, 0.7 % at
/// most from N = 64 on (tests/gear_tvms.rs). 7 points moved the mean by 6 %.
pub const MIN_POINTS_PER_MESH: usize = 64;

/// Largest table (z1 x points_per_mesh points, 8 bytes each).
pub(crate) const MAX_TABLE_POINTS: u64 = 10_000_000;

/// Resolution of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TableParams {
    /// Table points per mesh period, in [[`MIN_POINTS_PER_MESH`] = 64, 100000]. Default 256.
    pub points_per_mesh: usize,
    /// Strips across the face width for the crack, in [1, 10000]. Default 40.
    pub slices: usize,
    /// Gauss–Legendre nodes per integration cell, in [1, 64]. The involute is cut into cells no
    /// wider than the table step (the angle between neighbouring contact points) and at the
    /// crack's section change. Default 4 (doubling it changes the mean by about 1e-13 relative at 256 points per mesh,
    /// about 2e-13 at 64; see the tests).
    pub quadrature_points: usize,
}

impl Default for TableParams {
    fn default() -> Self {
        Self {
            points_per_mesh: 256,
            slices: 40,
            quadrature_points: 4,
        }
    }
}

impl TableParams {
    /// Checks the ranges documented on the fields.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        for (field, v, lo, hi) in [
            (
                "table.points_per_mesh",
                self.points_per_mesh,
                MIN_POINTS_PER_MESH,
                100_000,
            ),
            ("table.slices", self.slices, 1, 10_000),
            ("table.quadrature_points", self.quadrature_points, 1, 64),
        ] {
            if !(lo..=hi).contains(&v) {
                return Err(InputError::new(
                    field,
                    v,
                    format!("must be within [{lo}, {hi}]"),
                ));
            }
        }
        Ok(())
    }
}

/// An interval of pinion angle \[rad\]; `end_rad` may exceed 2 pi (take angles modulo 2 pi).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AngleRange {
    /// Start \[rad\].
    pub start_rad: f64,
    /// End \[rad\] (exclusive), >= start.
    pub end_rad: f64,
}

/// The TVMS table over one pinion revolution with its periodic, linearly interpolated lookup.
/// Serialisable so that an FMU can save its whole state (FMI 2.0 serialised FMU state).
///
/// A healthy table repeats with the mesh period (docs/model.md section 3); a root crack on
/// tooth 0 lowers the stiffness only while that tooth is in mesh, and most where it carries the
/// load alone:
///
/// ```
/// use locogear::gear::{CrackParams, GearPairParams, TableParams, TvmsTable};
/// let gear = GearPairParams::default(); // z1 = 23, z2 = 120, m = 10 mm
/// let table = TableParams { points_per_mesh: 64, ..Default::default() };
/// let healthy = TvmsTable::healthy(&gear, &table).unwrap();
/// let n = healthy.points_per_mesh();
/// let v = healthy.values();
/// assert!((0..n).all(|i| v[i] == v[i + n])); // exactly periodic, one mesh period apart
///
/// let cracked_at = |depth_mm: f64| {
///     let crack = CrackParams { depth_mm, ..Default::default() };
///     TvmsTable::build(&gear, &crack, &table).unwrap()
/// };
/// let cracked = cracked_at(5.0);
/// let single = cracked.cracked_tooth_single_contact();
/// let drop_at = |t: &TvmsTable| 1.0 - t.mean_over(single) / healthy.mean_over(single);
/// let drop = drop_at(&cracked);
/// // A deeper crack weakens the tooth more (Chen & Shao 2011); the limit is 12.7 mm here.
/// assert!(drop > 0.0 && drop_at(&cracked_at(10.0)) > drop, "single-contact drop {drop}");
/// // One tooth in 23 is cracked: the mean over a revolution drops far less.
/// assert!(cracked.mean() < healthy.mean() && cracked.mean() > (1.0 - drop) * healthy.mean());
/// // Away from the cracked tooth's engagement the two tables agree.
/// let far = cracked.cracked_tooth_engagement().end_rad + 0.5;
/// assert_eq!(cracked.stiffness(far), healthy.stiffness(far));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TvmsTable {
    /// z1 points_per_mesh values plus the first one repeated, so that i + 1 is always valid.
    values: Vec<f64>,
    pairs: Vec<u8>,
    index_per_rad: f64,
    len_f: f64,
    inv_len: f64,
    last: usize,
    points_per_mesh: usize,
    mean: f64,
    min: f64,
    max: f64,
    cracked_tooth: usize,
    geometry: PairGeometry,
}

/// Healthy pair stiffness and the pinion-independent compliance on the contact grid.
struct PairGrid {
    step_m: f64,
    /// Everything but the pinion tooth beam (per unit width times E).
    rest: Vec<f64>,
    /// Pinion load angle alpha1 at each grid point.
    alpha1: Vec<f64>,
    /// Healthy pair stiffness over the full face \[N/m\].
    healthy: Vec<f64>,
}

impl PairGrid {
    fn new(model: &MeshModel, table: &TableParams, rule: &GaussLegendre) -> Self {
        let g = &model.geometry;
        let step_m = g.base_pitch_m / table.points_per_mesh as f64;
        let n = (0..)
            .take_while(|&j| (j as f64) * step_m < g.path_length_m)
            .count();
        let d: Vec<f64> = (0..n).map(|j| j as f64 * step_m).collect();
        let alpha1: Vec<f64> = d.iter().map(|&d| g.pinion_load_angle(d)).collect();
        let gear_lows: Vec<f64> = d.iter().map(|&d| -g.gear_load_angle(d)).collect();
        let gear_m = model
            .gear
            .moments_along(&gear_lows, rule, step_m / g.gear.base_radius_m);
        let rest: Vec<f64> = d
            .iter()
            .zip(&gear_m)
            .map(|(&d, m)| model.rest_compliance(d, m))
            .collect();
        let mut grid = Self {
            step_m,
            rest,
            alpha1,
            healthy: Vec::new(),
        };
        grid.healthy = grid.stiffness(model, &model.pinion, rule, g.face_width_m);
        grid
    }

    /// Pair stiffness \[N/m\] over `width_m` on the grid for the pinion tooth `beam`.
    fn stiffness(
        &self,
        model: &MeshModel,
        beam: &super::pair_stiffness::ToothBeam,
        rule: &GaussLegendre,
        width_m: f64,
    ) -> Vec<f64> {
        let g = &model.geometry;
        let lows: Vec<f64> = self.alpha1.iter().map(|a| -a).collect();
        let moments: Vec<SectionMoments> =
            beam.moments_along(&lows, rule, self.step_m / g.pinion.base_radius_m);
        let ew = g.youngs_modulus_pa * width_m;
        moments
            .iter()
            .zip(&self.alpha1)
            .zip(&self.rest)
            .map(|((m, &a1), &rest)| ew / (rest + tooth_compliance(m, a1, g.poisson_ratio)))
            .collect()
    }

    /// Stiffness of the cracked pair on the grid: the face strips in parallel.
    fn cracked(
        &self,
        model: &MeshModel,
        crack: &CrackParams,
        table: &TableParams,
        rule: &GaussLegendre,
    ) -> Vec<f64> {
        let g = &model.geometry;
        let mut depths = crack.slice_depths_m(table.slices);
        depths.sort_by(f64::total_cmp);
        let strip_m = g.face_width_m / table.slices as f64;
        let mut total = vec![0.0; self.healthy.len()];
        let mut i = 0;
        while i < depths.len() {
            let q = depths[i];
            let count = depths[i..].iter().take_while(|&&x| x == q).count();
            let beam = crack.beam(g, q);
            let strips = self.stiffness(model, &beam, rule, strip_m * count as f64);
            for (t, k) in total.iter_mut().zip(strips) {
                *t += k;
            }
            i += count;
        }
        total
    }
}

/// A gear pair, the crack on its pinion and the table resolution, checked together once: what
/// the TVMS tables are built from. [`CrackedPair::new`] is the only way in, so the geometry is
/// built once and the tables need no further checks.
#[derive(Debug, Clone, PartialEq)]
pub struct CrackedPair {
    geometry: PairGeometry,
    crack: CrackParams,
    table: TableParams,
}

impl CrackedPair {
    /// Builds the geometry of `gear` and checks `table` and `crack` against it (the crack's
    /// depth limit `h_c / sin(nu)` and tooth index depend on the pinion); the error names the
    /// field, the value and the limit.
    pub fn new(
        gear: &GearPairParams,
        crack: &CrackParams,
        table: &TableParams,
    ) -> Result<Self, InputError> {
        let geometry = PairGeometry::new(gear)?;
        table.validate()?;
        let points = table.points_per_mesh as u64 * u64::from(geometry.pinion.teeth);
        if points > MAX_TABLE_POINTS {
            return Err(InputError::new(
                "table.points_per_mesh",
                table.points_per_mesh,
                format!(
                    "pinion_teeth x points_per_mesh = {points} must be <= {MAX_TABLE_POINTS} table points"
                ),
            ));
        }
        crack.validate(&geometry)?;
        Ok(Self {
            geometry,
            crack: *crack,
            table: *table,
        })
    }

    /// The pair's geometry.
    pub(crate) fn geometry(&self) -> &PairGeometry {
        &self.geometry
    }

    /// The crack (depth 0 = healthy).
    pub fn crack(&self) -> &CrackParams {
        &self.crack
    }

    /// The table of the pair with its crack ([`TvmsTable::build`]).
    pub fn table(&self) -> TvmsTable {
        let (model, rule, grid) = self.grid();
        let cracked = if self.crack.depth_mm > 0.0 {
            grid.cracked(&model, &self.crack, &self.table, &rule)
        } else {
            grid.healthy.clone()
        };
        self.assemble(self.crack.tooth, &grid.healthy, &cracked)
    }

    /// The healthy table (as [`TvmsTable::healthy`]) and the table with the crack (the healthy
    /// one again when the depth is 0), from one evaluation of the healthy pair stiffness.
    pub fn healthy_and_cracked(&self) -> (TvmsTable, TvmsTable) {
        let (model, rule, grid) = self.grid();
        let healthy = self.assemble(CrackParams::default().tooth, &grid.healthy, &grid.healthy);
        let cracked = if self.crack.depth_mm > 0.0 {
            let cracked = grid.cracked(&model, &self.crack, &self.table, &rule);
            self.assemble(self.crack.tooth, &grid.healthy, &cracked)
        } else {
            healthy.clone()
        };
        (healthy, cracked)
    }

    fn grid(&self) -> (MeshModel, GaussLegendre, PairGrid) {
        let model = MeshModel::new(&self.geometry);
        let rule = GaussLegendre::new(self.table.quadrature_points);
        let grid = PairGrid::new(&model, &self.table, &rule);
        (model, rule, grid)
    }

    fn assemble(&self, cracked_tooth: usize, healthy: &[f64], cracked: &[f64]) -> TvmsTable {
        TvmsTable::assemble(
            self.geometry,
            self.table.points_per_mesh,
            cracked_tooth,
            healthy,
            cracked,
        )
    }
}

impl TvmsTable {
    /// Builds the table for the pair `gear` with the pinion crack `crack` (depth 0 = healthy).
    pub fn build(
        gear: &GearPairParams,
        crack: &CrackParams,
        table: &TableParams,
    ) -> Result<Self, InputError> {
        Ok(CrackedPair::new(gear, crack, table)?.table())
    }

    /// The healthy table (no crack).
    pub fn healthy(gear: &GearPairParams, table: &TableParams) -> Result<Self, InputError> {
        Self::build(gear, &CrackParams::default(), table)
    }

    /// Sums the pairs in contact at every table point: the pair k periods behind the newest one
    /// sits at grid point i + k points_per_mesh and belongs to tooth (period - k) mod z1.
    fn assemble(
        geometry: PairGeometry,
        ppm: usize,
        cracked_tooth: usize,
        healthy: &[f64],
        cracked: &[f64],
    ) -> Self {
        let z1 = geometry.pinion.teeth as usize;
        let n = z1 * ppm;
        let mut values = Vec::with_capacity(n + 1);
        let mut pairs = Vec::with_capacity(n);
        for period in 0..z1 {
            for i in 0..ppm {
                let mut k_total = 0.0;
                let mut count = 0u8;
                for (k, j) in (i..healthy.len()).step_by(ppm).enumerate() {
                    let tooth = (period + z1 - k % z1) % z1;
                    k_total += if tooth == cracked_tooth {
                        cracked[j]
                    } else {
                        healthy[j]
                    };
                    count += 1;
                }
                values.push(k_total);
                pairs.push(count);
            }
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        values.push(values[0]);
        let len_f = n as f64;
        Self {
            values,
            pairs,
            index_per_rad: len_f / std::f64::consts::TAU,
            len_f,
            inv_len: 1.0 / len_f,
            last: n - 1,
            points_per_mesh: ppm,
            mean,
            min,
            max,
            cracked_tooth,
            geometry,
        }
    }

    /// Mesh stiffness \[N/m\] at the pinion angle `pinion_angle_rad` (any real value; periodic with
    /// 2 pi), linearly interpolated in the table. No allocation, no division. NaN gives NaN.
    #[inline]
    pub fn stiffness(&self, pinion_angle_rad: f64) -> f64 {
        let x = pinion_angle_rad * self.index_per_rad;
        let x = x - self.len_f * crate::simd::floor(x * self.inv_len);
        // `as usize` saturates (NaN -> 0); the clamp guards x == len after rounding.
        let i = (x as usize).min(self.last);
        let frac = x - i as f64;
        let k0 = self.values[i];
        k0 + frac * (self.values[i + 1] - k0)
    }

    /// Mean stiffness over the revolution \[N/m\] (mean of the table points).
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// Smallest table value \[N/m\].
    pub fn min(&self) -> f64 {
        self.min
    }

    /// Largest table value \[N/m\].
    pub fn max(&self) -> f64 {
        self.max
    }

    /// Table values \[N/m\], one per point (z1 points_per_mesh).
    pub fn values(&self) -> &[f64] {
        &self.values[..self.pairs.len()]
    }

    /// Pinion angle \[rad\] of table point `i`.
    pub fn angle(&self, i: usize) -> f64 {
        i as f64 / self.index_per_rad
    }

    /// Pairs in contact at every table point.
    pub fn pairs_at_points(&self) -> &[u8] {
        &self.pairs
    }

    /// Points per mesh period.
    pub fn points_per_mesh(&self) -> usize {
        self.points_per_mesh
    }

    /// The pair geometry the table was built for.
    pub fn geometry(&self) -> &PairGeometry {
        &self.geometry
    }

    /// Mesh period 2 pi / z1 \[rad\].
    pub fn mesh_period_rad(&self) -> f64 {
        std::f64::consts::TAU / f64::from(self.geometry.pinion.teeth)
    }

    /// Index of the cracked pinion tooth (meaningful when the crack depth is > 0).
    pub fn cracked_tooth(&self) -> usize {
        self.cracked_tooth
    }

    /// Number of tooth pairs in contact at `pinion_angle_rad` (exact geometry, not the table).
    pub fn pairs_in_contact(&self, pinion_angle_rad: f64) -> usize {
        let g = &self.geometry;
        let period = self.mesh_period_rad();
        let phase = pinion_angle_rad - period * (pinion_angle_rad / period).floor();
        let u = phase * g.pinion.base_radius_m;
        (0..3)
            .take_while(|&k| u + k as f64 * g.base_pitch_m < g.path_length_m)
            .count()
    }

    /// Pinion angles over which the cracked tooth is in contact.
    pub fn cracked_tooth_engagement(&self) -> AngleRange {
        let g = &self.geometry;
        let start = self.cracked_tooth as f64 * self.mesh_period_rad();
        AngleRange {
            start_rad: start,
            end_rad: start + g.path_length_m / g.pinion.base_radius_m,
        }
    }

    /// Pinion angles over which the cracked tooth carries the load alone.
    pub fn cracked_tooth_single_contact(&self) -> AngleRange {
        let g = &self.geometry;
        let start = self.cracked_tooth as f64 * self.mesh_period_rad();
        let zone = g.contact_zones().single;
        AngleRange {
            start_rad: start + zone.start_m / g.pinion.base_radius_m,
            end_rad: start + zone.end_m / g.pinion.base_radius_m,
        }
    }

    /// Indices of the table points inside `range` (angles taken modulo 2 pi).
    pub fn points_in(&self, range: AngleRange) -> Vec<usize> {
        let tau = std::f64::consts::TAU;
        let width = range.end_rad - range.start_rad;
        (0..self.pairs.len())
            .filter(|&i| (self.angle(i) - range.start_rad).rem_euclid(tau) < width)
            .collect()
    }

    /// Mean of the table points inside `range` \[N/m\] (NaN if none).
    pub fn mean_over(&self, range: AngleRange) -> f64 {
        let idx = self.points_in(range);
        idx.iter().map(|&i| self.values[i]).sum::<f64>() / idx.len() as f64
    }
}
