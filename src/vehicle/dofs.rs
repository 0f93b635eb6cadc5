//! Index layout of the vehicle degrees of freedom.
//!
//! All coordinates are absolute displacements from the unloaded geometry (springs at their free
//! length, bodies at their nominal positions), x forward, z up, pitch counter-clockwise from x
//! toward z. The longitudinal coordinates include the rigid travel: `x = V t + ...`.
//!
//! | range | body | coordinates |
//! |---|---|---|
//! | 0..3 | car body | x, z, pitch |
//! | 3..9 | bogie frames j = 0, 1 (front, rear) | x, z, pitch |
//! | 9..21 | wheelsets k = 0..3 (leading first) | x, z, spin (positive rolling forward) |
//! | 21..33 | motor housings k = 0..3 | x, z, pitch |
//! | 33..37 | pinion (rotor) angles of the drives k = 0..3 | angle (drive-unit convention) |
//!
//! The first [`BODY_DOFS`] are the mechanical bodies (the LocomotiveTrack FMU state); the pinion
//! angles belong to the drive units and follow them in the monolithic model.

/// Offset of the longitudinal coordinate within a body.
pub(crate) const X: usize = 0;
/// Offset of the vertical coordinate within a body.
pub(crate) const Z: usize = 1;
/// Offset of the rotation (pitch, or spin for a wheelset) within a body.
pub(crate) const ROT: usize = 2;

/// Car body base index.
pub(crate) const CARBODY: usize = 0;
/// Number of bogies, wheelsets (= drives, = motors).
pub(crate) const BOGIES: usize = 2;
/// Number of wheelsets, motors and drives.
pub(crate) const AXLES: usize = 4;
/// Body DOFs (car body, bogies, wheelsets, motors).
pub(crate) const BODY_DOFS: usize = 33;
/// All vehicle DOFs with the four pinion angles.
pub const VEHICLE_DOFS: usize = BODY_DOFS + AXLES;

/// Base index of bogie `j` (0 = front).
pub(crate) const fn bogie(j: usize) -> usize {
    3 + 3 * j
}

/// Base index of wheelset `k` (0 = leading).
pub const fn wheelset(k: usize) -> usize {
    9 + 3 * k
}

/// Base index of the motor of drive `k`.
pub(crate) const fn motor(k: usize) -> usize {
    21 + 3 * k
}

/// Index of the pinion angle of drive `k`.
pub const fn pinion(k: usize) -> usize {
    BODY_DOFS + k
}

/// Bogie (0 = front) carrying wheelset `k`.
pub(crate) const fn bogie_of(k: usize) -> usize {
    k / 2
}

/// Name of vehicle DOF `i` (1-based body numbers, as in the output channels), e.g. `wheelset[2].z`.
pub(crate) fn dof_name(i: usize) -> String {
    const LINEAR: [&str; 3] = ["x", "z", "pitch"];
    const WHEEL: [&str; 3] = ["x", "z", "spin"];
    match i {
        0..3 => format!("carbody.{}", LINEAR[i]),
        3..9 => format!("bogie[{}].{}", (i - 3) / 3 + 1, LINEAR[(i - 3) % 3]),
        9..21 => format!("wheelset[{}].{}", (i - 9) / 3 + 1, WHEEL[(i - 9) % 3]),
        21..33 => format!("motor[{}].{}", (i - 21) / 3 + 1, LINEAR[(i - 21) % 3]),
        33..37 => format!("drive[{}].pinion_angle", i - 33 + 1),
        _ => format!("vehicle dof {i}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_is_contiguous_and_named() {
        assert_eq!(bogie(1) + 3, wheelset(0));
        assert_eq!(wheelset(3) + 3, motor(0));
        assert_eq!(motor(3) + 3, BODY_DOFS);
        assert_eq!(pinion(3) + 1, VEHICLE_DOFS);
        assert_eq!(dof_name(wheelset(1) + Z), "wheelset[2].z");
        assert_eq!(dof_name(motor(3) + ROT), "motor[4].pitch");
        assert_eq!(dof_name(pinion(0)), "drive[1].pinion_angle");
        assert_eq!(dof_name(bogie(1) + X), "bogie[2].x");
    }
}
