//! Configuration of the wheel-rail contact (`[contact]` table of a scenario).

use serde::{Deserialize, Serialize};

use crate::InputError;

/// Wheel-rail contact parameters. Every field has a documented default (the reference locomotive
/// of Chen, Zhai & Wang 2019 on 60 kg/m rail); unknown keys are rejected.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactParams {
    /// Wheel rolling radius R (m). Default 0.625 (docs/model.md section 5). Enters Zhai's Hertz
    /// constant `G = 4.57e-8 R^-0.149`, the longitudinal curvature of the contact and the creepage.
    pub wheel_radius_m: f64,
    /// Transverse radius of the rail head crown (m). Default 0.3, the crown radius of the 60 kg/m
    /// (CHN60 / UIC60-class) rail head. The wheel tread is conical (no transverse curvature) and the
    /// rail is straight along the track, so the Hertz curvature sums are `1/R` along x and
    /// `1/rail_head_transverse_radius_m` across.
    pub rail_head_transverse_radius_m: f64,
    /// Young's modulus of wheel and rail steel (Pa). Default 2.059e11 (docs/model.md section 6).
    pub young_modulus_pa: f64,
    /// Poisson's ratio of wheel and rail steel (-). Default 0.3. Must lie in [0, 0.5] (Kalker table).
    pub poisson_ratio: f64,
    /// Adhesion (friction) coefficient mu (-) of the Shen-Hedrick-Elkins limit `mu N`. Default 0.3,
    /// a dry clean rail; use about 0.1-0.15 for wet or contaminated rail.
    pub adhesion_coefficient: f64,
    /// Speed below which the creepage denominator is regularised (m/s): `xi = slip /
    /// sqrt(v^2 + v_ref^2)`. Default 1.0 m/s: 6.5e-4 relative change of the creepage at 100 km/h,
    /// while it bounds the creep "damping" near standstill: for the reference wheelset (f11 =
    /// 3.5e7 N for both wheels, J = 120 kg m^2) the spin rate `f11 R^2 / (J v_ref)` is 1.2e5 1/s, so
    /// dt = 1e-5 s stays inside the explicit stability limit even at rest (see
    /// [`super::ContactModel::creep_slip_damping_n_s_per_m`]).
    pub creep_reference_speed_m_s: f64,
    /// Number of wheel-rail contacts lumped into one wheelset of the planar model (-). Default 2
    /// (left and right wheel, docs/model.md section 5: "a planar model lumps both sides"); 1 for a
    /// half-vehicle model. Used by the `wheelset_*` methods of [`super::ContactModel`].
    pub contacts_per_wheelset: u32,
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            wheel_radius_m: 0.625,
            rail_head_transverse_radius_m: 0.3,
            young_modulus_pa: 2.059e11,
            poisson_ratio: 0.3,
            adhesion_coefficient: 0.3,
            creep_reference_speed_m_s: 1.0,
            contacts_per_wheelset: 2,
        }
    }
}

impl ContactParams {
    /// Check every field; errors name the field (prefixed `contact.`), the value and the limit.
    pub(crate) fn validate(&self) -> Result<(), InputError> {
        InputError::check_range("contact.wheel_radius_m", self.wheel_radius_m, 0.1, 2.0)?;
        InputError::check_positive(
            "contact.rail_head_transverse_radius_m",
            self.rail_head_transverse_radius_m,
        )?;
        InputError::check_positive("contact.young_modulus_pa", self.young_modulus_pa)?;
        InputError::check_range("contact.poisson_ratio", self.poisson_ratio, 0.0, 0.5)?;
        InputError::check_range(
            "contact.adhesion_coefficient",
            self.adhesion_coefficient,
            0.0,
            1.0,
        )?;
        InputError::check_positive(
            "contact.creep_reference_speed_m_s",
            self.creep_reference_speed_m_s,
        )?;
        if !(1..=2).contains(&self.contacts_per_wheelset) {
            return Err(InputError::new(
                "contact.contacts_per_wheelset",
                self.contacts_per_wheelset,
                "must be 1 (half vehicle) or 2 (both wheels lumped)",
            ));
        }
        Ok(())
    }

    /// Shear modulus `G = E / (2 (1 + nu))` (Pa).
    pub(crate) fn shear_modulus_pa(&self) -> f64 {
        self.young_modulus_pa / (2.0 * (1.0 + self.poisson_ratio))
    }

    /// Contact modulus `E* = E / (2 (1 - nu^2))` (Pa) of two bodies of the same steel.
    pub(crate) fn contact_modulus_pa(&self) -> f64 {
        self.young_modulus_pa / (2.0 * (1.0 - self.poisson_ratio * self.poisson_ratio))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_round_trip_through_toml() {
        let p = ContactParams::default();
        p.validate().unwrap();
        let text = toml::to_string(&p).unwrap();
        let back: ContactParams = toml::from_str(&text).unwrap();
        assert_eq!(back, p);
        let partial: ContactParams = toml::from_str("adhesion_coefficient = 0.12").unwrap();
        assert_eq!(partial.adhesion_coefficient, 0.12);
        assert_eq!(partial.wheel_radius_m, 0.625);
    }

    #[test]
    fn unknown_keys_and_bad_values_are_rejected() {
        assert!(toml::from_str::<ContactParams>("friction = 0.3").is_err());
        let p = ContactParams {
            adhesion_coefficient: -0.1,
            ..Default::default()
        };
        let msg = p.validate().unwrap_err().to_string();
        assert!(
            msg.contains("contact.adhesion_coefficient") && msg.contains("-0.1"),
            "{msg}"
        );
        let p = ContactParams {
            creep_reference_speed_m_s: 0.0,
            ..Default::default()
        };
        assert!(p.validate().is_err());
        let p = ContactParams {
            contacts_per_wheelset: 4,
            ..Default::default()
        };
        assert!(
            p.validate()
                .unwrap_err()
                .to_string()
                .contains("contacts_per_wheelset")
        );
        let p = ContactParams {
            poisson_ratio: f64::NAN,
            ..Default::default()
        };
        assert!(p.validate().is_err());
    }
}
