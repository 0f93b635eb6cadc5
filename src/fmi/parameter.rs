//! A model's FMU parameters declared once each: [`Parameter`] gives the FMI name, value reference,
//! unit, the factor between the library's unit and the FMU's SI unit ([`Scale`]), the range, the
//! description, the library field it reads and writes (fn pointers) and the name the library's
//! [`InputError`]s give that field. From one table of them come the variable-table entries
//! ([`Parameter::variable`]), get/set by value reference ([`get_real`], [`set_real`],
//! [`get_integer`], [`set_integer`]), the range checks ([`check_ranges`], errors naming the FMU
//! parameter, its value and the limit) and the renaming of library errors to FMU names
//! ([`rename_error`]). The layer knows no model: `P` is the model's parameter struct.

use super::model::ModelError;
use super::variables::{Range, VarType, Variable};
use crate::InputError;

/// How a library value (in the unit of the library's field, e.g. mm) becomes the FMU's SI value.
/// The conversion of each unit pair is written here once, for the FMUs, the co-simulation
/// master's start values and the CLI alike.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    /// Same unit.
    One,
    /// mm in the library, m in the FMU.
    MilliToSi,
    /// GPa in the library, Pa in the FMU.
    GigaToSi,
    /// Percent in the library, a fraction in the FMU.
    PercentToFraction,
    /// Degrees in the library, radians in the FMU.
    DegreesToRadians,
}

impl Scale {
    /// FMU (SI) value of a library value.
    pub(crate) fn to_si(self, library: f64) -> f64 {
        match self {
            Scale::One => library,
            Scale::MilliToSi => library * 1e-3,
            Scale::GigaToSi => library * 1e9,
            Scale::PercentToFraction => library / 100.0,
            Scale::DegreesToRadians => library.to_radians(),
        }
    }

    /// Library value of an FMU (SI) value (the exact inverse operation of [`Scale::to_si`], so the
    /// library defaults round-trip bit for bit: see the GearTransmission tests).
    pub fn from_si(self, si: f64) -> f64 {
        match self {
            Scale::One => si,
            Scale::MilliToSi => si / 1e-3,
            Scale::GigaToSi => si / 1e9,
            Scale::PercentToFraction => si * 100.0,
            Scale::DegreesToRadians => si.to_degrees(),
        }
    }
}

/// Where a parameter's value lives in the model's parameter struct `P`.
pub enum Access<P> {
    /// A Real parameter: the library value (before [`Scale::to_si`]).
    Real {
        /// Read the library value.
        get: fn(&P) -> f64,
        /// Write the library value.
        set: fn(&mut P, f64),
    },
    /// An Integer parameter, kept as the master set it (checked when initialisation ends).
    Integer {
        /// Read the value.
        get: fn(&P) -> i32,
        /// Write the value.
        set: fn(&mut P, i32),
    },
}

/// One FMU parameter, declared once.
pub struct Parameter<P> {
    /// FMI name, e.g. `crack.depth`.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// FMU unit of a Real parameter (`"1"` if dimensionless, `""` for no unit attribute); `""`
    /// for an Integer.
    pub unit: &'static str,
    /// Library unit to FMU unit.
    pub scale: Scale,
    /// Lower limit in FMU units (None: unbounded; written as the modelDescription `min`).
    pub min: Option<f64>,
    /// Upper limit in FMU units (None: unbounded; `max`).
    pub max: Option<f64>,
    /// One-line description.
    pub description: &'static str,
    /// The names the library's [`InputError`]s give the field (e.g. `gear.module_mm`); errors
    /// naming one are renamed to this parameter by [`rename_error`]. Empty: the library never
    /// names it.
    pub library_fields: &'static [&'static str],
    /// The field it reads and writes.
    pub access: Access<P>,
}

impl<P> Parameter<P> {
    /// Its variable-table entry (a fixed parameter, `initial="exact"`).
    pub fn variable(&self) -> Variable {
        let mut v = Variable::parameter(self.name, self.vr).describe(self.description);
        if let Access::Integer { .. } = self.access {
            v = v.of_type(VarType::Integer);
        } else if !self.unit.is_empty() {
            v = v.unit(self.unit);
            if let Some(d) = self.display_unit() {
                v = v.display_unit(d);
            }
        }
        v.range = Range {
            min: self.min,
            max: self.max,
        };
        v
    }

    /// The unit a tool shows this Real parameter in: the library's unit (mm, deg, GPa, %), and
    /// km/h for a speed and deg for any angle (the modelDescription's `displayUnit`).
    pub(crate) fn display_unit(&self) -> Option<&'static str> {
        match (self.scale, self.unit) {
            (Scale::MilliToSi, "m") => Some("mm"),
            (Scale::DegreesToRadians | Scale::One, "rad") => Some("deg"),
            (Scale::GigaToSi, "Pa") => Some("GPa"),
            (Scale::PercentToFraction, "1") => Some("%"),
            (Scale::One, "m/s") => Some("km/h"),
            _ => None,
        }
    }

    /// The FMU value, as f64 (an Integer converted exactly).
    pub fn value(&self, p: &P) -> f64 {
        match self.access {
            Access::Real { get, .. } => self.scale.to_si(get(p)),
            Access::Integer { get, .. } => f64::from(get(p)),
        }
    }

    /// The FMU value with its unit, as error messages print it (`0.02 m`, `-1`, `7`).
    pub(crate) fn value_text(&self, p: &P) -> String {
        with_unit(self.value(p), self.unit)
    }

    /// The error of a value outside the declared range, if it is.
    pub(crate) fn check(&self, p: &P) -> Result<(), InputError> {
        range_check(self.name, self.value(p), self.unit, self.min, self.max)
    }
}

fn with_unit(x: f64, unit: &str) -> String {
    match unit {
        "" | "1" => x.to_string(),
        u => format!("{x} {u}"),
    }
}

/// Check `x` against `[min, max]` (absent bounds: only finiteness); the error names the
/// parameter, its value with its unit, and the finite bounds only (`must be >= 0 m`,
/// `must be within [0, 1]`, `must be finite`). Shared by [`check_ranges`] and the export layer's
/// check of every declared range.
pub(crate) fn range_check(
    name: &str,
    x: f64,
    unit: &str,
    min: Option<f64>,
    max: Option<f64>,
) -> Result<(), InputError> {
    let lo = min.filter(|v| v.is_finite());
    let hi = max.filter(|v| v.is_finite());
    let inside = x.is_finite() && lo.is_none_or(|lo| x >= lo) && hi.is_none_or(|hi| x <= hi);
    if inside {
        return Ok(());
    }
    let u = match unit {
        "" | "1" => String::new(),
        u => format!(" {u}"),
    };
    let limit = match (lo, hi) {
        (Some(lo), Some(hi)) => format!("must be within [{lo}, {hi}]{u}"),
        (Some(lo), None) => format!("must be finite and >= {lo}{u}"),
        (None, Some(hi)) => format!("must be finite and <= {hi}{u}"),
        (None, None) => "must be finite".to_string(),
    };
    Err(InputError::new(name, with_unit(x, unit), limit))
}

/// The parameter with value reference `vr`.
pub fn find<P>(table: &[Parameter<P>], vr: u32) -> Option<&Parameter<P>> {
    table.iter().find(|q| q.vr == vr)
}

/// The parameter named `name`.
pub fn named<'a, P>(table: &'a [Parameter<P>], name: &str) -> Option<&'a Parameter<P>> {
    table.iter().find(|q| q.name == name)
}

/// Read Real parameter `vr` in FMU units (None: not a Real parameter of the table).
pub(crate) fn get_real<P>(table: &[Parameter<P>], p: &P, vr: u32) -> Option<f64> {
    let q = find(table, vr)?;
    match q.access {
        Access::Real { get, .. } => Some(q.scale.to_si(get(p))),
        Access::Integer { .. } => None,
    }
}

/// Write Real parameter `vr` from its FMU value (false: not a Real parameter of the table).
pub(crate) fn set_real<P>(table: &[Parameter<P>], p: &mut P, vr: u32, x: f64) -> bool {
    match find(table, vr) {
        Some(
            q @ Parameter {
                access: Access::Real { set, .. },
                ..
            },
        ) => {
            set(p, q.scale.from_si(x));
            true
        }
        _ => false,
    }
}

/// Read Integer parameter `vr`.
pub(crate) fn get_integer<P>(table: &[Parameter<P>], p: &P, vr: u32) -> Option<i32> {
    match find(table, vr)?.access {
        Access::Integer { get, .. } => Some(get(p)),
        Access::Real { .. } => None,
    }
}

/// Write Integer parameter `vr` (false: not an Integer parameter of the table).
pub(crate) fn set_integer<P>(table: &[Parameter<P>], p: &mut P, vr: u32, x: i32) -> bool {
    match find(table, vr).map(|q| &q.access) {
        Some(Access::Integer { set, .. }) => {
            set(p, x);
            true
        }
        _ => false,
    }
}

/// Check every parameter against its declared range (the first one outside fails).
pub(crate) fn check_ranges<P>(table: &[Parameter<P>], p: &P) -> Result<(), InputError> {
    table.iter().try_for_each(|q| q.check(p))
}

/// Rename a library error to the FMU parameter it comes from (by [`Parameter::library_fields`]),
/// with the FMU value and unit, keeping the library's limit and its own naming in parentheses.
/// An error of no table field is returned as it is.
pub(crate) fn rename_error<P>(table: &[Parameter<P>], p: &P, e: InputError) -> ModelError {
    rename(table, p, e).into()
}

/// [`rename_error`] as an [`InputError`].
pub(crate) fn rename<P>(table: &[Parameter<P>], p: &P, e: InputError) -> InputError {
    let Some(q) = table
        .iter()
        .find(|q| q.library_fields.contains(&e.field.as_str()))
    else {
        return e;
    };
    if q.name == e.field {
        return e;
    }
    InputError::new(
        q.name,
        q.value_text(p),
        format!("{} (checked as {} = {})", e.limit, e.field, e.value),
    )
}

/// Declare a Real [`Parameter`] over a field path of the model's parameter struct:
///
/// ```text
/// fmu_real! { name: "crack.depth", vr: VR_CRACK_DEPTH, unit: "m", scale: MilliToSi,
///     min: Some(0.0), max: None, library: ["crack.depth_mm"], field: crack.depth_mm,
///     text: "Root crack depth" }
/// ```
///
/// `min`/`max` are in FMU units; `library` lists the names the library's errors give the field;
/// `field` is the path of the library value (in the library's unit) inside the struct.
#[macro_export]
macro_rules! fmu_real {
    (name: $name:literal, vr: $vr:expr, unit: $unit:literal, scale: $scale:ident, min: $min:expr,
     max: $max:expr, library: [$($lib:literal),*], field: $($field:ident).+, text: $text:literal) => {
        $crate::fmi::parameter::Parameter {
            name: $name,
            vr: $vr,
            unit: $unit,
            scale: $crate::fmi::parameter::Scale::$scale,
            min: $min,
            max: $max,
            description: $text,
            library_fields: &[$($lib),*],
            access: $crate::fmi::parameter::Access::Real {
                get: |p| p.$($field).+,
                set: |p, x| p.$($field).+ = x,
            },
        }
    };
}

/// Declare an Integer [`Parameter`] over an `i32` field of the model's parameter struct:
///
/// ```text
/// fmu_integer! { name: "table.slices", vr: VR_SLICES, min: Some(1.0), max: Some(10_000.0),
///     library: [], field: integers.slices, text: "Strips across the face width" }
/// ```
#[macro_export]
macro_rules! fmu_integer {
    (name: $name:literal, vr: $vr:expr, min: $min:expr, max: $max:expr,
     library: [$($lib:literal),*], field: $($field:ident).+, text: $text:literal) => {
        $crate::fmi::parameter::Parameter {
            name: $name,
            vr: $vr,
            unit: "",
            scale: $crate::fmi::parameter::Scale::One,
            min: $min,
            max: $max,
            description: $text,
            library_fields: &[$($lib),*],
            access: $crate::fmi::parameter::Access::Integer {
                get: |p| p.$($field).+,
                set: |p, x| p.$($field).+ = x,
            },
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Probe {
        depth_mm: f64,
        teeth: i32,
    }

    static TABLE: [Parameter<Probe>; 2] = [
        crate::fmu_real! { name: "crack.depth", vr: 7, unit: "m", scale: MilliToSi,
        min: Some(0.0), max: Some(f64::INFINITY), library: ["crack.depth_mm"],
        field: depth_mm, text: "depth" },
        crate::fmu_integer! { name: "teeth", vr: 8, min: Some(1.0), max: Some(1000.0),
        library: [], field: teeth, text: "teeth" },
    ];

    #[test]
    fn messages_name_only_the_finite_bounds_and_no_unit_one() {
        let e = range_check("crack.angle", f64::NAN, "rad", None, None).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid input: crack.angle = NaN rad: must be finite"
        );
        let e = range_check("mesh_damping_ratio", -1.0, "1", Some(0.0), Some(1.0)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid input: mesh_damping_ratio = -1: must be within [0, 1]"
        );
        let e = range_check("crack.depth", -0.001, "m", Some(0.0), Some(f64::INFINITY));
        assert_eq!(
            e.unwrap_err().to_string(),
            "invalid input: crack.depth = -0.001 m: must be finite and >= 0 m"
        );
        let e = range_check("x", 2.0, "s", Some(f64::NEG_INFINITY), Some(1.0)).unwrap_err();
        assert_eq!(e.limit, "must be finite and <= 1 s");
        assert!(range_check("x", 0.5, "s", Some(0.0), Some(1.0)).is_ok());
    }

    #[test]
    fn scales_round_trip_the_library_defaults_exactly() {
        // The reference gear's values (src/gear) must survive library -> SI -> library unchanged.
        for (scale, x) in [
            (Scale::MilliToSi, 10.0),
            (Scale::MilliToSi, 125.0),
            (Scale::DegreesToRadians, 20.0),
            (Scale::DegreesToRadians, 45.0),
            (Scale::GigaToSi, 206.0),
            (Scale::PercentToFraction, 100.0),
            (Scale::One, 0.07),
        ] {
            assert_eq!(scale.from_si(scale.to_si(x)), x, "{scale:?} {x}");
        }
        assert_eq!(Scale::MilliToSi.to_si(5.0), 5.0 * 1e-3);
    }

    #[test]
    fn the_table_gets_sets_checks_and_renames_by_value_reference() {
        let mut p = Probe::default();
        assert!(set_real(&TABLE, &mut p, 7, 0.005));
        assert_eq!(p.depth_mm, 0.005 / 1e-3);
        assert_eq!(
            get_real(&TABLE, &p, 7),
            Some(Scale::MilliToSi.to_si(p.depth_mm))
        );
        assert!(!set_real(&TABLE, &mut p, 8, 1.0), "8 is an Integer");
        assert_eq!(get_integer(&TABLE, &p, 7), None, "7 is a Real");
        assert!(set_integer(&TABLE, &mut p, 8, 100_000));
        let e = check_ranges(&TABLE, &p).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid input: teeth = 100000: must be within [1, 1000]"
        );
        p.teeth = 23;
        assert!(check_ranges(&TABLE, &p).is_ok());
        let renamed = rename(
            &TABLE,
            &p,
            InputError::new("crack.depth_mm", "5 mm", "must be < 4 mm"),
        );
        assert_eq!(renamed.field, "crack.depth");
        assert_eq!(renamed.value, "0.005 m");
        assert_eq!(
            renamed.limit,
            "must be < 4 mm (checked as crack.depth_mm = 5 mm)"
        );
        let other = InputError::new("gear.module_mm", 0, "must be > 0");
        assert_eq!(rename(&TABLE, &p, other.clone()), other);
        let v = TABLE[1].variable();
        assert_eq!(
            (v.class.var_type, v.range.min, v.range.max),
            (VarType::Integer, Some(1.0), Some(1000.0))
        );
    }
}
