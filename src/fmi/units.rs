//! Units of the variable tables and their SI base-unit exponents, for the UnitDefinitions of
//! modelDescription.xml (FMI 2.0.5 section 2.2.2: `BaseUnit` with exponents of kg, m, s, A, K,
//! mol, cd, rad and a factor/offset to SI).
//!
//! A unit is written as a product of symbols with optional integer exponents, `.` between
//! factors and at most one `/`: `N.m`, `m/s2`, `kg.m2`, `N.s/m`, `rad/s`. Known symbols are the
//! SI base units, `N`, `Pa`, `J`, `W`, `Hz`, `mm` (factor 1e-3) and `deg` (factor pi/180); `1`
//! means dimensionless.

/// SI exponents and scale of one unit.
#[cfg(feature = "tools")]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub(crate) struct BaseUnit {
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of A.
    pub a: i32,
    /// Exponent of K.
    pub k: i32,
    /// Exponent of mol.
    pub mol: i32,
    /// Exponent of cd.
    pub cd: i32,
    /// Exponent of rad.
    pub rad: i32,
    /// value_SI = factor * value + offset.
    pub factor: f64,
}

#[cfg(feature = "tools")]
impl BaseUnit {
    fn one() -> Self {
        Self {
            factor: 1.0,
            ..Self::default()
        }
    }

    fn times(self, o: BaseUnit, power: i32) -> Self {
        Self {
            kg: self.kg + power * o.kg,
            m: self.m + power * o.m,
            s: self.s + power * o.s,
            a: self.a + power * o.a,
            k: self.k + power * o.k,
            mol: self.mol + power * o.mol,
            cd: self.cd + power * o.cd,
            rad: self.rad + power * o.rad,
            factor: self.factor * o.factor.powi(power),
        }
    }
}

#[cfg(feature = "tools")]
fn symbol(sym: &str) -> Option<BaseUnit> {
    let u = |kg, m, s| BaseUnit {
        kg,
        m,
        s,
        ..BaseUnit::one()
    };
    Some(match sym {
        "kg" => u(1, 0, 0),
        "m" => u(0, 1, 0),
        "s" => u(0, 0, 1),
        "N" => u(1, 1, -2),
        "Pa" => u(1, -1, -2),
        "J" => u(1, 2, -2),
        "W" => u(1, 2, -3),
        "Hz" => u(0, 0, -1),
        "mm" => BaseUnit {
            factor: 1e-3,
            ..u(0, 1, 0)
        },
        "A" => BaseUnit { a: 1, ..u(0, 0, 0) },
        "K" => BaseUnit { k: 1, ..u(0, 0, 0) },
        "mol" => BaseUnit {
            mol: 1,
            ..u(0, 0, 0)
        },
        "cd" => BaseUnit {
            cd: 1,
            ..u(0, 0, 0)
        },
        "rad" => BaseUnit {
            rad: 1,
            ..u(0, 0, 0)
        },
        "deg" => BaseUnit {
            rad: 1,
            factor: std::f64::consts::PI / 180.0,
            ..u(0, 0, 0)
        },
        _ => return None,
    })
}

#[cfg(feature = "tools")]
fn factor(text: &str) -> Option<(BaseUnit, i32)> {
    let split = text
        .find(|c: char| c.is_ascii_digit() || c == '-')
        .unwrap_or(text.len());
    let (sym, exp) = text.split_at(split);
    let power = if exp.is_empty() { 1 } else { exp.parse().ok()? };
    Some((symbol(sym)?, power))
}

/// SI exponents of `unit`, or `None` when it uses an unknown symbol.
#[cfg(feature = "tools")]
pub(crate) fn base_unit(unit: &str) -> Option<BaseUnit> {
    if unit == "1" {
        return Some(BaseUnit::one());
    }
    let (num, den) = match unit.split_once('/') {
        Some((n, d)) => (n, Some(d)),
        None => (unit, None),
    };
    let mut out = BaseUnit::one();
    for (part, sign) in [(Some(num), 1), (den, -1)] {
        let Some(part) = part else { continue };
        for f in part.split('.') {
            let (b, p) = factor(f)?;
            out = out.times(b, sign * p);
        }
    }
    Some(out)
}

/// The display units the FMUs declare, `(unit, display unit, factor)` with
/// `value_display = factor * value_unit` (FMI 2.0.5 section 2.2.2, `DisplayUnit`: offset 0): the
/// units engineers read the SI values in (the library's own units, docs/architecture.md
/// section 3).
pub(crate) const DISPLAY_UNITS: [(&str, &str, f64); 6] = [
    ("m", "mm", 1e3),
    ("rad", "deg", 180.0 / std::f64::consts::PI),
    ("m/s", "km/h", 3.6),
    ("Pa", "GPa", 1e-9),
    ("1", "%", 100.0),
    ("rad/s", "rpm", 60.0 / (2.0 * std::f64::consts::PI)),
];

/// The factor from `unit` to its display unit `display` ([`DISPLAY_UNITS`]), if declared.
pub(crate) fn display_factor(unit: &str, display: &str) -> Option<f64> {
    DISPLAY_UNITS
        .iter()
        .find(|(u, d, _)| *u == unit && *d == display)
        .map(|(_, _, f)| *f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_units_convert_as_their_names_say() {
        // 5 mm crack depth, 45 deg crack angle, 100 km/h: the library's units of the same values.
        assert_eq!(display_factor("m", "mm").unwrap() * 0.005, 5.0);
        assert!(
            (display_factor("rad", "deg").unwrap() * std::f64::consts::FRAC_PI_4 - 45.0).abs()
                < 1e-12
        );
        assert!((display_factor("m/s", "km/h").unwrap() * (100.0 / 3.6) - 100.0).abs() < 1e-12);
        assert!((display_factor("Pa", "GPa").unwrap() * 206e9 - 206.0).abs() < 1e-12);
        assert_eq!(display_factor("m", "km"), None);
    }

    #[test]
    fn derived_units_reduce_to_si_exponents() {
        // SI brochure (BIPM, 9th ed.), table 4: N = kg m s-2; hence N.m = kg m2 s-2,
        // N/m = kg s-2, N.s/m = kg s-1, m/s2 = m s-2.
        let n_m = base_unit("N.m").unwrap();
        assert_eq!((n_m.kg, n_m.m, n_m.s), (1, 2, -2));
        let k = base_unit("N/m").unwrap();
        assert_eq!((k.kg, k.m, k.s), (1, 0, -2));
        let c = base_unit("N.s/m").unwrap();
        assert_eq!((c.kg, c.m, c.s), (1, 0, -1));
        let a = base_unit("m/s2").unwrap();
        assert_eq!((a.kg, a.m, a.s), (0, 1, -2));
        let j = base_unit("kg.m2").unwrap();
        assert_eq!((j.kg, j.m), (1, 2));
        assert_eq!(base_unit("mm").unwrap().factor, 1e-3);
        assert!(base_unit("furlong").is_none());
    }
}
