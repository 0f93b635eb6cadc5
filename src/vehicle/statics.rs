//! Static equilibrium of the bodies with prescribed wheelset heights.
//!
//! The suspension is linear, so the generalised force is `Q(u) = Q(0) - K u` exactly; `K` is built
//! column by column from unit displacements of the force function (the same code as the dynamics,
//! so statics and dynamics cannot disagree) and `K u = Q(u0)` is solved by LU (nalgebra) over the
//! free coordinates. The wheelset heights are given (the track and contact deflections decide them),
//! the car body x is held at a reference value (it is the rigid travel: the longitudinal balance of
//! the external loads is reported instead), the wheelset spins carry no stiffness and stay put.
//! The normal forces the rails must supply are the reactions at the prescribed wheelset heights.

use nalgebra::{DMatrix, DVector};

use super::dofs::{self, AXLES, BODY_DOFS, CARBODY, ROT, X, Z};
use super::model::{Vehicle, VehicleLoads};
use crate::InputError;

/// Static state of the bodies.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticSolution {
    /// Body displacements (m, rad) from the unloaded geometry.
    pub u: [f64; BODY_DOFS],
    /// Normal force the rails supply to each wheelset (N, up).
    pub wheel_loads_n: [f64; AXLES],
    /// Unbalanced longitudinal force on the car body (N): the sum of the external longitudinal
    /// loads (creep forces plus coupler); zero when traction balances the train.
    pub longitudinal_residual_n: f64,
}

impl Vehicle {
    /// Coordinates held fixed by [`static_solution`](Self::static_solution): wheelset z and spin,
    /// car body x.
    fn is_held(i: usize) -> bool {
        if i == CARBODY + X {
            return true;
        }
        (0..AXLES).any(|k| i == dofs::wheelset(k) + Z || i == dofs::wheelset(k) + ROT)
    }

    /// Static equilibrium with wheelset `k` at height `wheelset_z_m[k]` (m, up), the car body x at
    /// `carbody_x_m`, under the external `loads` (their normal forces are ignored: they are the
    /// unknown reactions). Fails if the suspension leaves a body unrestrained.
    pub(crate) fn static_solution(
        &self,
        wheelset_z_m: &[f64; AXLES],
        carbody_x_m: f64,
        loads: &VehicleLoads,
    ) -> Result<StaticSolution, InputError> {
        let mut loads = *loads;
        for w in &mut loads.wheel_rail {
            w.normal_n = 0.0;
        }
        let free: Vec<usize> = (0..BODY_DOFS).filter(|&i| !Self::is_held(i)).collect();
        let mut u = [0.0; BODY_DOFS];
        u[CARBODY + X] = carbody_x_m;
        for k in 0..AXLES {
            u[dofs::wheelset(k) + Z] = wheelset_z_m[k];
        }
        let zero_v = [0.0; BODY_DOFS];
        let mut f0 = [0.0; BODY_DOFS];
        self.forces(&u, &zero_v, &loads, &mut f0);
        let n = free.len();
        let mut stiffness = DMatrix::<f64>::zeros(n, n);
        let mut f1 = [0.0; BODY_DOFS];
        for (col, &j) in free.iter().enumerate() {
            let mut up = u;
            up[j] += 1.0;
            self.forces(&up, &zero_v, &loads, &mut f1);
            for (row, &i) in free.iter().enumerate() {
                stiffness[(row, col)] = f0[i] - f1[i];
            }
        }
        let rhs = DVector::from_iterator(n, free.iter().map(|&i| f0[i]));
        let du = stiffness.lu().solve(&rhs).ok_or_else(|| {
            InputError::new(
                "vehicle suspension",
                "singular stiffness",
                "every body must be restrained by a spring",
            )
        })?;
        for (row, &i) in free.iter().enumerate() {
            u[i] += du[row];
        }
        self.forces(&u, &zero_v, &loads, &mut f1);
        let wheel_loads_n = std::array::from_fn(|k| -f1[dofs::wheelset(k) + Z]);
        Ok(StaticSolution {
            u,
            wheel_loads_n,
            longitudinal_residual_n: f1[CARBODY + X],
        })
    }
}
