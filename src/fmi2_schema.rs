//! The FMI 2.0 vocabulary shared by the exporter ([`crate::fmi`]) and the importer
//! ([`crate::master`]): the `causality`, `variability` and `initial` attributes of a
//! ScalarVariable with their XML spellings and defaults, the base types, typed scalar values with
//! their xs:double / xs:int / xs:boolean text, and the standard's table of which
//! causality x variability x initial combinations are legal (FMI 2.0.5 section 2.2.7).
//!
//! This module depends on nothing else in the crate (no C boundary, no XML library): the
//! importer uses it without pulling in the export machinery, and the exporter without the
//! importer.

use std::fmt;

/// Defines a `Copy` enum of XML attribute values: `name()` (the spelling in
/// modelDescription.xml), `from_name()`, `CHOICES` and `Display`.
macro_rules! xml_enum {
    ($(#[$doc:meta])* $ty:ident {
        $($(#[$vdoc:meta])* $text:literal => $variant:ident),* $(,)?
    }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $ty {
            $($(#[$vdoc])* $variant,)*
        }

        impl $ty {
            /// Every value, in the standard's order.
            pub const ALL: &'static [Self] = &[$(Self::$variant),*];

            /// The attribute value as spelled in modelDescription.xml.
            pub fn name(self) -> &'static str {
                match self { $(Self::$variant => $text,)* }
            }

            /// The value spelled `text` in modelDescription.xml (case-sensitive, as the
            /// schema); `None` for anything else.
            pub fn from_name(text: &str) -> Option<Self> {
                match text { $($text => Some(Self::$variant),)* _ => None }
            }

            /// The legal spellings, space separated (for error messages).
            pub const CHOICES: &'static str = concat!($($text, " "),*);
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

xml_enum!(
    /// `causality` of a ScalarVariable (FMI 2.0.5 section 2.2.7).
    Causality {
        /// Independent parameter set by the user before initialisation.
        "parameter" => Parameter,
        /// Parameter computed from others during initialisation.
        "calculatedParameter" => CalculatedParameter,
        /// Value provided by the environment.
        "input" => Input,
        /// Value provided to the environment.
        "output" => Output,
        /// Internal value exposed for inspection (the default when the attribute is omitted).
        "local" => Local,
        /// The independent variable (time); Real and continuous only.
        "independent" => Independent,
    }
);

xml_enum!(
    /// `variability` of a ScalarVariable (FMI 2.0.5 section 2.2.7).
    Variability {
        /// Never changes.
        "constant" => Constant,
        /// Fixed after initialisation.
        "fixed" => Fixed,
        /// May change at communication points (tunable parameter).
        "tunable" => Tunable,
        /// Changes only at communication points.
        "discrete" => Discrete,
        /// Changes continuously in time (the default when the attribute is omitted).
        "continuous" => Continuous,
    }
);

xml_enum!(
    /// `initial` of a ScalarVariable (FMI 2.0.5 section 2.2.7).
    Initial {
        /// Initialised with the start value.
        "exact" => Exact,
        /// Start value is a guess, the value is computed during initialisation.
        "approx" => Approx,
        /// Computed from other variables; no start value.
        "calculated" => Calculated,
    }
);

xml_enum!(
    /// The FMI 2.0 base type of a variable: the child element of a ScalarVariable
    /// (Enumeration travels through the Integer functions).
    VarType {
        /// `fmi2Real` (f64).
        "Real" => Real,
        /// `fmi2Integer` (i32).
        "Integer" => Integer,
        /// `fmi2Boolean`.
        "Boolean" => Boolean,
        /// `fmi2String`.
        "String" => String,
        /// An Enumeration (an Integer whose values a type definition names).
        "Enumeration" => Enumeration,
    }
);

impl Default for Causality {
    /// `local`: the value when the attribute is omitted.
    fn default() -> Self {
        Self::Local
    }
}

impl Default for Variability {
    /// `continuous`: the value when the attribute is omitted.
    fn default() -> Self {
        Self::Continuous
    }
}

/// The `initial` values the standard allows for `causality` with `variability` and the one it
/// assumes when the attribute is omitted (FMI 2.0.5 section 2.2.7, the table of cases A to E).
/// `None`: the combination itself is not allowed (e.g. a constant input).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct InitialRule {
    /// The allowed values; empty where the attribute must be omitted (inputs, independent).
    pub allowed: &'static [Initial],
    /// The value meant when the attribute is omitted (`None` where it must be omitted).
    pub default: Option<Initial>,
}

impl InitialRule {
    /// Where the standard looks up `causality` x `variability`; `None` if the combination is
    /// not legal.
    pub fn of(causality: Causality, variability: Variability) -> Option<Self> {
        use Causality as C;
        use Initial as I;
        use Variability as V;
        const EXACT: InitialRule = InitialRule {
            allowed: &[I::Exact],
            default: Some(I::Exact),
        };
        const COMPUTED: InitialRule = InitialRule {
            allowed: &[I::Approx, I::Calculated],
            default: Some(I::Calculated),
        };
        const ANY: InitialRule = InitialRule {
            allowed: &[I::Exact, I::Approx, I::Calculated],
            default: Some(I::Calculated),
        };
        const NONE: InitialRule = InitialRule {
            allowed: &[],
            default: None,
        };
        match (causality, variability) {
            // Case A: constants.
            (C::Output | C::Local, V::Constant) => Some(EXACT),
            // Case E: parameters.
            (C::Parameter, V::Fixed | V::Tunable) => Some(EXACT),
            // Case B: calculated parameters and fixed or tunable locals.
            (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => Some(COMPUTED),
            // Case C: discrete and continuous outputs and locals.
            (C::Output | C::Local, V::Discrete | V::Continuous) => Some(ANY),
            // Case D: inputs and the independent variable carry no `initial`.
            (C::Input, V::Discrete | V::Continuous) | (C::Independent, V::Continuous) => Some(NONE),
            _ => None,
        }
    }
}

/// Why a variable's attributes break the FMI 2.0 rules.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub(crate) enum SchemaError {
    /// causality x variability is not in the standard's table.
    #[error("causality {causality} with variability {variability} is not allowed")]
    Combination {
        /// The causality.
        causality: Causality,
        /// The variability.
        variability: Variability,
    },
    /// `initial` is given where the standard forbids it or has a value it does not allow.
    #[error(
        "causality {causality} with variability {variability} does not allow initial {initial:?}"
    )]
    Initial {
        /// The causality.
        causality: Causality,
        /// The variability.
        variability: Variability,
        /// The attribute's spelling, or `None` where it is omitted.
        initial: Option<&'static str>,
    },
    /// A variability or causality that only Real variables may have.
    #[error("a {var_type} variable cannot be {what}")]
    RealOnly {
        /// The base type.
        var_type: VarType,
        /// `continuous` or `independent`.
        what: &'static str,
    },
}

/// Checks causality x variability x initial against the standard's table; `initial: None`
/// means the attribute is omitted (legal wherever the combination is, the default then applies).
/// Returns the effective `initial` (the given one or the default).
pub(crate) fn check_combination(
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
) -> Result<Option<Initial>, SchemaError> {
    let rule = InitialRule::of(causality, variability).ok_or(SchemaError::Combination {
        causality,
        variability,
    })?;
    match initial {
        None => Ok(rule.default),
        Some(i) if rule.allowed.contains(&i) => Ok(Some(i)),
        Some(i) => Err(SchemaError::Initial {
            causality,
            variability,
            initial: Some(i.name()),
        }),
    }
}

/// Checks that only Real variables are continuous or independent (FMI 2.0.5 section 2.2.7).
pub(crate) fn check_type(
    var_type: VarType,
    causality: Causality,
    variability: Variability,
) -> Result<(), SchemaError> {
    if var_type == VarType::Real {
        return Ok(());
    }
    let what = if variability == Variability::Continuous {
        "continuous"
    } else if causality == Causality::Independent {
        "independent"
    } else {
        return Ok(());
    };
    Err(SchemaError::RealOnly { var_type, what })
}

/// The four attributes that classify a ScalarVariable (FMI 2.0.5 section 2.2.7): base type,
/// causality, variability and `initial`. The exporter declares them in its variable table
/// ([`crate::fmi::Variable`]`::class`), the importer reads them from a modelDescription.xml
/// ([`crate::master::ScalarVariable`]`::class`), so both speak of a variable in the same terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct VariableClass {
    /// Base type (the child element of the ScalarVariable).
    pub var_type: VarType,
    /// `causality` (`local` when the attribute is omitted).
    pub causality: Causality,
    /// `variability` (`continuous` when the attribute is omitted).
    pub variability: Variability,
    /// `initial`; `None`: the attribute is omitted (the standard's default then applies).
    pub initial: Option<Initial>,
}

impl VariableClass {
    /// Checks the class against the standard's rules ([`check_combination`], [`check_type`]);
    /// returns the effective `initial` (the given one or the default).
    pub(crate) fn check(&self) -> Result<Option<Initial>, SchemaError> {
        let initial = check_combination(self.causality, self.variability, self.initial)?;
        check_type(self.var_type, self.causality, self.variability)?;
        Ok(initial)
    }
}

/// One scalar value of an FMI 2.0 base type (a start value, or a value read or written).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A Real.
    Real(f64),
    /// An Integer or Enumeration.
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
    /// A String.
    String(String),
}

impl Value {
    /// The type this value carries (Enumeration values report Integer).
    pub fn var_type(&self) -> VarType {
        match self {
            Self::Real(_) => VarType::Real,
            Self::Integer(_) => VarType::Integer,
            Self::Boolean(_) => VarType::Boolean,
            Self::String(_) => VarType::String,
        }
    }

    /// The value as a number for recording (Boolean: 0 or 1); `None` for strings.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Self::Real(v) => Some(*v),
            Self::Integer(v) => Some(f64::from(*v)),
            Self::Boolean(v) => Some(if *v { 1.0 } else { 0.0 }),
            Self::String(_) => None,
        }
    }

    /// Parse the text of an XML `start`/`value` attribute as `var_type` (xs:double, xs:int,
    /// xs:boolean with `true`/`false`/`1`/`0`). `None` when the text does not parse.
    pub fn parse(var_type: VarType, text: &str) -> Option<Self> {
        let text_trim = text.trim();
        match var_type {
            VarType::Real => parse_xs_double(text_trim).map(Self::Real),
            VarType::Integer | VarType::Enumeration => text_trim.parse().ok().map(Self::Integer),
            VarType::Boolean => match text_trim {
                "true" | "1" => Some(Self::Boolean(true)),
                "false" | "0" => Some(Self::Boolean(false)),
                _ => None,
            },
            VarType::String => Some(Self::String(text.to_string())),
        }
    }

    /// The value as the text of an XML attribute (round-trips through [`Value::parse`]).
    pub(crate) fn to_xml_text(&self) -> String {
        match self {
            Self::Real(v) => xs_double_text(*v),
            Self::Integer(v) => v.to_string(),
            Self::Boolean(v) => v.to_string(),
            Self::String(s) => s.clone(),
        }
    }
}

/// An xs:double as text: the shortest text that parses back to the same f64 (`{:?}`), and
/// `INF`, `-INF`, `NaN` as the schema spells them.
pub(crate) fn xs_double_text(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.into()
    } else {
        format!("{x:?}")
    }
}

/// xs:double: Rust's float syntax plus the schema's `INF`, `-INF` and `NaN`.
fn parse_xs_double(text: &str) -> Option<f64> {
    match text {
        "INF" | "+INF" => Some(f64::INFINITY),
        "-INF" => Some(f64::NEG_INFINITY),
        "NaN" => Some(f64::NAN),
        _ => text.parse().ok(),
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_xml_text())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_round_trip_and_unknown_ones_are_refused() {
        for &c in Causality::ALL {
            assert_eq!(Causality::from_name(c.name()), Some(c));
        }
        for &v in Variability::ALL {
            assert_eq!(Variability::from_name(v.name()), Some(v));
        }
        for &i in Initial::ALL {
            assert_eq!(Initial::from_name(i.name()), Some(i));
        }
        for &t in VarType::ALL {
            assert_eq!(VarType::from_name(t.name()), Some(t));
        }
        assert_eq!(Causality::from_name("Input"), None);
        assert_eq!(Causality::from_name("inptu"), None);
        assert_eq!(Causality::CalculatedParameter.name(), "calculatedParameter");
        assert_eq!(Causality::default(), Causality::Local);
        assert_eq!(Variability::default(), Variability::Continuous);
    }

    /// The FMI 2.0.5 table of section 2.2.7, cell by cell: the legal causality x variability
    /// combinations (15 of 30) and the `initial` case of each (A to E).
    #[test]
    fn combinations_follow_the_standard_table() {
        use Causality as C;
        use Initial as I;
        use Variability as V;
        let legal = C::ALL
            .iter()
            .flat_map(|&c| V::ALL.iter().map(move |&v| (c, v)))
            .filter(|&(c, v)| InitialRule::of(c, v).is_some())
            .count();
        // parameter x2, calculatedParameter x2, input x2, output x3, local x5, independent x1.
        assert_eq!(legal, 15);
        assert!(check_combination(C::Input, V::Constant, None).is_err());
        assert!(check_combination(C::Parameter, V::Continuous, Some(I::Exact)).is_err());
        assert!(check_combination(C::Independent, V::Discrete, None).is_err());
        assert_eq!(
            check_combination(C::Parameter, V::Fixed, None),
            Ok(Some(I::Exact))
        );
        assert!(check_combination(C::Parameter, V::Tunable, Some(I::Approx)).is_err());
        assert_eq!(
            check_combination(C::Output, V::Continuous, None),
            Ok(Some(I::Calculated))
        );
        assert_eq!(
            check_combination(C::Local, V::Fixed, Some(I::Approx)),
            Ok(Some(I::Approx))
        );
        assert!(check_combination(C::Local, V::Fixed, Some(I::Exact)).is_err());
        assert!(check_combination(C::Input, V::Continuous, Some(I::Exact)).is_err());
        assert_eq!(check_combination(C::Input, V::Continuous, None), Ok(None));
        assert_eq!(
            check_combination(C::Output, V::Constant, None),
            Ok(Some(I::Exact))
        );
    }

    #[test]
    fn only_real_variables_are_continuous() {
        use Causality as C;
        use Variability as V;
        assert!(check_type(VarType::Real, C::Output, V::Continuous).is_ok());
        assert!(check_type(VarType::Integer, C::Output, V::Discrete).is_ok());
        let e = check_type(VarType::Boolean, C::Output, V::Continuous).unwrap_err();
        assert_eq!(e.to_string(), "a Boolean variable cannot be continuous");
    }

    #[test]
    fn a_class_is_checked_by_both_rules() {
        let class = VariableClass {
            var_type: VarType::Integer,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: None,
        };
        assert_eq!(class.check(), Ok(Some(Initial::Calculated)));
        let continuous = VariableClass {
            variability: Variability::Continuous,
            ..class
        };
        assert_eq!(
            continuous.check().unwrap_err().to_string(),
            "a Integer variable cannot be continuous"
        );
        let constant_input = VariableClass {
            causality: Causality::Input,
            variability: Variability::Constant,
            ..class
        };
        assert!(matches!(
            constant_input.check(),
            Err(SchemaError::Combination { .. })
        ));
    }

    #[test]
    fn xml_text_round_trips() {
        for v in [
            Value::Real(0.1),
            Value::Real(-1.5e-300),
            Value::Real(f64::INFINITY),
            Value::Integer(-7),
            Value::Boolean(true),
            Value::String(" a b ".into()),
        ] {
            let back = Value::parse(v.var_type(), &v.to_xml_text()).unwrap();
            assert_eq!(back, v);
        }
        assert_eq!(
            Value::parse(VarType::Boolean, "1"),
            Some(Value::Boolean(true))
        );
        assert_eq!(Value::parse(VarType::Real, "abc"), None);
        assert_eq!(xs_double_text(f64::NEG_INFINITY), "-INF");
        assert_eq!(xs_double_text(1.0), "1.0");
    }
}
