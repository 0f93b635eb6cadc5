//! Units of connected variables: the check that refuses a connection between incompatible units
//! and the linear conversion between compatible ones (km/h and m/s, degC and K).
//!
//! A unit is known by its name and, when declared, its SI `BaseUnit` (FMI 2.0 section 2.2.2,
//! `<UnitDefinitions>`; SSP 1.0 `ssc:Unit` in `ssd:Units`, the same element and attributes):
//! value_SI = factor * value + offset, with the exponents of kg, m, s, A, K, mol, cd and rad.
//! Two units are compatible when their exponents are equal; a value u in unit a is then
//! v = (factor_a u + offset_a - offset_b) / factor_b in unit b. Two units of the same name are
//! the same unit. A side without a unit is unit-less (not checked, nothing converted).

use super::model_description::{BaseUnit, UnitDefinition};

/// Names of the eight SI base-unit exponents of [`BaseUnit::exponents`], in order.
pub(crate) const BASE_UNIT_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// A unit name with its SI definition, if one was declared.
#[derive(Debug, Clone, PartialEq)]
pub struct DeclaredUnit {
    /// Name (the `unit` attribute).
    pub name: String,
    /// Its `BaseUnit`, if a UnitDefinitions (FMU) or Units (SSD) element declares it.
    pub base: Option<BaseUnit>,
}

impl DeclaredUnit {
    /// `name` with the first definition of that name found in `definitions` (in order).
    pub(crate) fn lookup(name: &str, definitions: &[&[UnitDefinition]]) -> Self {
        let base = definitions
            .iter()
            .flat_map(|defs| defs.iter())
            .find(|d| d.name == name)
            .and_then(|d| d.base_unit);
        Self {
            name: name.to_string(),
            base,
        }
    }
}

/// `target = scale * source + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conversion {
    /// factor_source / factor_target.
    pub scale: f64,
    /// (offset_source - offset_target) / factor_target.
    pub offset: f64,
}

impl Conversion {
    /// The value in the target unit.
    pub(crate) fn apply(&self, source: f64) -> f64 {
        self.scale * source + self.offset
    }
}

/// Why two units cannot be connected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// Different SI dimensions.
    #[error("unit {from:?} ({from_si}) is not compatible with unit {to:?} ({to_si})")]
    Incompatible {
        /// Source unit.
        from: String,
        /// Its SI dimension, e.g. `m s-1`.
        from_si: String,
        /// Target unit.
        to: String,
        /// Its SI dimension.
        to_si: String,
    },
    /// Different names and at least one without a BaseUnit: cannot be checked.
    #[error(
        "units {from:?} and {to:?} differ and {undefined:?} has no BaseUnit definition (neither \
         in the FMU's UnitDefinitions nor in the SSD's Units), so the values cannot be converted"
    )]
    Undefined {
        /// Source unit.
        from: String,
        /// Target unit.
        to: String,
        /// The one without a definition.
        undefined: String,
    },
}

/// The SI dimension of `base` as text (`kg m s-2`; `1` for a dimensionless unit).
pub(crate) fn dimension_text(base: &BaseUnit) -> String {
    let parts: Vec<String> = base
        .exponents
        .iter()
        .zip(BASE_UNIT_NAMES)
        .filter(|(e, _)| **e != 0)
        .map(|(e, n)| {
            if *e == 1 {
                n.to_string()
            } else {
                format!("{n}{e}")
            }
        })
        .collect();
    if parts.is_empty() {
        "1".to_string()
    } else {
        parts.join(" ")
    }
}

/// The conversion from `from` to `to`: `Ok(None)` when none is needed (a side without a unit,
/// the same name, or the same factor and offset), an error for incompatible or uncheckable
/// units.
pub(crate) fn conversion(
    from: Option<&DeclaredUnit>,
    to: Option<&DeclaredUnit>,
) -> Result<Option<Conversion>, UnitError> {
    let (Some(from), Some(to)) = (from, to) else {
        return Ok(None);
    };
    if from.name == to.name {
        return Ok(None);
    }
    let (a, b) = match (&from.base, &to.base) {
        (Some(a), Some(b)) => (a, b),
        (None, _) | (_, None) => {
            let undefined = if from.base.is_none() { from } else { to };
            return Err(UnitError::Undefined {
                from: from.name.clone(),
                to: to.name.clone(),
                undefined: undefined.name.clone(),
            });
        }
    };
    if a.exponents != b.exponents {
        return Err(UnitError::Incompatible {
            from: from.name.clone(),
            from_si: dimension_text(a),
            to: to.name.clone(),
            to_si: dimension_text(b),
        });
    }
    if a.factor == b.factor && a.offset == b.offset {
        return Ok(None);
    }
    Ok(Some(Conversion {
        scale: a.factor / b.factor,
        offset: (a.offset - b.offset) / b.factor,
    }))
}

/// A `BaseUnit` from its attributes (`get(name)` gives an attribute's text): the exponents
/// (integers, default 0), `factor` (default 1, finite and non-zero) and `offset` (default 0).
/// The error names the attribute and its value.
pub(crate) fn base_unit_from<'a>(
    get: impl Fn(&str) -> Option<&'a str>,
) -> Result<BaseUnit, String> {
    let mut exponents = [0; 8];
    for (slot, key) in exponents.iter_mut().zip(BASE_UNIT_NAMES) {
        if let Some(text) = get(key) {
            *slot = text
                .trim()
                .parse()
                .map_err(|_| format!("BaseUnit {key} = {text:?}: not an integer"))?;
        }
    }
    let real = |key: &str, default: f64| -> Result<f64, String> {
        match get(key) {
            None => Ok(default),
            Some(text) => text
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("BaseUnit {key} = {text:?}: not a finite number")),
        }
    };
    let factor = real("factor", 1.0)?;
    if factor == 0.0 {
        return Err("BaseUnit factor = 0: must be non-zero".to_string());
    }
    Ok(BaseUnit {
        exponents,
        factor,
        offset: real("offset", 0.0)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(name: &str, exponents: [i32; 8], factor: f64, offset: f64) -> DeclaredUnit {
        DeclaredUnit {
            name: name.into(),
            base: Some(BaseUnit {
                exponents,
                factor,
                offset,
            }),
        }
    }

    const SPEED: [i32; 8] = [0, 1, -1, 0, 0, 0, 0, 0];
    const TEMPERATURE: [i32; 8] = [0, 0, 0, 0, 1, 0, 0, 0];

    #[test]
    fn km_per_h_to_m_per_s_and_back() {
        // 1 km/h = 1000 m / 3600 s (SI definition of the hour and the kilometre).
        let kmh = unit("km/h", SPEED, 1.0 / 3.6, 0.0);
        let ms = unit("m/s", SPEED, 1.0, 0.0);
        let c = conversion(Some(&kmh), Some(&ms)).unwrap().unwrap();
        assert!((c.apply(100.0) - 27.777_777_777_777_78).abs() < 1e-12);
        let back = conversion(Some(&ms), Some(&kmh)).unwrap().unwrap();
        assert!((back.apply(c.apply(72.0)) - 72.0).abs() < 1e-12);
    }

    #[test]
    fn offsets_convert_celsius_to_kelvin() {
        // T/K = t/degC + 273.15 (the SI definition of the degree Celsius).
        let c = unit("degC", TEMPERATURE, 1.0, 273.15);
        let k = unit("K", TEMPERATURE, 1.0, 0.0);
        let f = conversion(Some(&c), Some(&k)).unwrap().unwrap();
        assert!((f.apply(20.0) - 293.15).abs() < 1e-12);
        let g = conversion(Some(&k), Some(&c)).unwrap().unwrap();
        assert!((g.apply(0.0) + 273.15).abs() < 1e-12);
    }

    #[test]
    fn incompatible_and_undefined_units_are_refused_by_name() {
        let ms = unit("m/s", SPEED, 1.0, 0.0);
        let n = unit("N", [1, 1, -2, 0, 0, 0, 0, 0], 1.0, 0.0);
        let err = conversion(Some(&ms), Some(&n)).unwrap_err().to_string();
        assert!(
            err.contains("\"m/s\"") && err.contains("m s-1") && err.contains("kg m s-2"),
            "{err}"
        );
        let bare = DeclaredUnit {
            name: "furlong/fortnight".into(),
            base: None,
        };
        let err = conversion(Some(&bare), Some(&ms)).unwrap_err().to_string();
        assert!(err.contains("furlong/fortnight"), "{err}");
        // Same name, or a side without unit: nothing to check or convert.
        assert_eq!(conversion(Some(&bare), Some(&bare.clone())), Ok(None));
        assert_eq!(conversion(None, Some(&ms)), Ok(None));
        // Same definition under two names: no conversion.
        let mps = unit("m.s-1", SPEED, 1.0, 0.0);
        assert_eq!(conversion(Some(&ms), Some(&mps)), Ok(None));
    }

    #[test]
    fn base_unit_attributes_are_checked() {
        let attrs = [("m", "1"), ("s", "-1"), ("factor", "0.5")];
        let get = |k: &str| attrs.iter().find(|(n, _)| *n == k).map(|(_, v)| *v);
        let b = base_unit_from(get).unwrap();
        assert_eq!(b.exponents, SPEED);
        assert_eq!((b.factor, b.offset), (0.5, 0.0));
        let bad = [("m", "one")];
        let get = |k: &str| bad.iter().find(|(n, _)| *n == k).map(|(_, v)| *v);
        assert!(base_unit_from(get).unwrap_err().contains("one"));
        let zero = [("factor", "0")];
        let get = |k: &str| zero.iter().find(|(n, _)| *n == k).map(|(_, v)| *v);
        assert!(base_unit_from(get).is_err());
    }
}
