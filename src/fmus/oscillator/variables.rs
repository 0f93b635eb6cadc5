//! The Oscillator's value references: the input 0, outputs 1..=3, parameters 10..=15 (the
//! layer's first test table; the locomotive FMUs number inputs from 0, outputs from 100 and
//! parameters from 200).

/// Value reference of the input force, N.
pub const VR_FORCE: u32 = 0;
/// Value reference of the position output, m.
pub const VR_POSITION: u32 = 1;
/// Value reference of the velocity output, m/s.
pub const VR_VELOCITY: u32 = 2;
/// Value reference of the acceleration output, m/s2.
pub const VR_ACCELERATION: u32 = 3;
/// Value reference of the mass parameter, kg.
pub const VR_MASS: u32 = 10;
/// Value reference of the stiffness parameter, N/m.
pub(crate) const VR_STIFFNESS: u32 = 11;
/// Value reference of the damping parameter, N.s/m.
pub(crate) const VR_DAMPING: u32 = 12;
/// Value reference of the initial position parameter, m.
pub const VR_X0: u32 = 13;
/// Value reference of the initial velocity parameter, m/s.
pub(crate) const VR_V0: u32 = 14;
/// Value reference of the maximum internal step, s.
pub(crate) const VR_STEP: u32 = 15;
