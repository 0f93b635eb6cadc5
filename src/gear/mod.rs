//! Involute spur gear pair: geometry, contact kinematics along the line of action, potential-energy
//! mesh stiffness, the pinion tooth root crack, and the TVMS table used by the dynamics.
//!
//! - [`geometry`]: radii, contact ratio, path of contact, single/double contact zones, validation.
//! - [`pair_stiffness`]: one tooth pair by the potential energy method (Hertz, bending, shear, axial,
//!   straight segment below the base circle, Sainsot fillet foundation).
//! - [`crack`]: the root crack (Tian 2004; Chen & Shao 2011) and its profile along the face width.
//! - [`tvms`]: the table over one pinion revolution and the periodic lookup `stiffness(angle)`,
//!   with the pinion angle convention.
//! - [`quadrature`]: Gauss–Legendre rules.
//!
//! One call builds everything:
//!
//! ```
//! use locogear::gear::{CrackParams, GearPairParams, TableParams, TvmsTable};
//! let crack = CrackParams { depth_mm: 5.0, ..Default::default() };
//! let table = TvmsTable::build(&GearPairParams::default(), &crack, &TableParams::default()).unwrap();
//! let k = table.stiffness(0.3); // N/m at pinion angle 0.3 rad
//! assert!(k > 1e9 && k < 5e9);
//! ```
//!
//! The defaults are the reference traction gear of docs/model.md section 3 (z1 = 23, z2 = 120, m = 10 mm,
//! 20 deg, ha* = 1, hf* = 1.25, c* = 0.25, rho_f* = 0.38, face 125 mm, E = 206 GPa, nu = 0.3, bores
//! 45 / 110 mm; crack at 45 deg). They are representative values from the research group's published
//! models and standard practice: the paper's own parameter table (Chen, Zhai & Wang, MSSP 115 (2019))
//! is not available.

pub mod crack;
pub mod geometry;
pub mod pair_stiffness;
pub mod quadrature;
pub mod tvms;

pub use crack::{CrackParams, CrackProfile};
pub use geometry::{GearPairParams, PairGeometry};
pub use tvms::{AngleRange, CrackedPair, MIN_POINTS_PER_MESH, TableParams, TvmsTable};
