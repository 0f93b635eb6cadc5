//! The variable table a model declares: one [`Variable`] per FMI scalar variable.
//!
//! The same table drives the value-reference lookup of the C functions, the checks of what may
//! be set when, the modelDescription.xml, the GUID and the FMU documentation, so they cannot drift
//! apart. Start values are not written in the table: they are read from the model's defaults
//! ([`crate::fmi::FmuModel::new`]) by [`resolve`], so the documented default is the value the code uses.

use std::collections::HashMap;

use super::model::{FmuModel, ModelError};
use crate::fmi2_schema::InitialRule;
pub use crate::fmi2_schema::{Causality, Initial, Value, VarType, Variability, VariableClass};

/// Dependencies of an output or initial unknown (ModelStructure), by variable name.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum Dependencies {
    /// Attribute omitted: depends on all knowns (the safe default of the standard).
    #[default]
    All,
    /// Depends only on these variables (an empty list: on none of them).
    Only(Vec<String>),
}

/// One item of an [`EnumerationType`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumerationItem {
    /// Item name, e.g. `parabolic`.
    pub name: &'static str,
    /// Its Integer value (what fmi2GetInteger / fmi2SetInteger carry).
    pub value: i32,
    /// One-line description.
    pub description: &'static str,
}

/// An Enumeration type of the modelDescription's `TypeDefinitions` (FMI 2.0.5 section 2.2.3):
/// the variables that declare it are Enumeration variables, read and written with the Integer
/// functions, whose values are the items'.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumerationType {
    /// Type name (the variables' `declaredType`), e.g. `CrackProfile`.
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The items, in increasing value.
    pub items: &'static [EnumerationItem],
}

/// The declared `[min, max]` of a Real, Integer or Enumeration variable (either bound may be
/// absent; whole numbers for an Integer): the modelDescription's `min` and `max` attributes.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Range {
    /// Lower limit.
    pub min: Option<f64>,
    /// Upper limit.
    pub max: Option<f64>,
}

impl Range {
    /// Whether either limit is declared.
    pub(crate) fn is_declared(&self) -> bool {
        self.min.is_some() || self.max.is_some()
    }

    /// The error for `x` of variable `name` (in `unit`) outside the range or not finite
    /// ([`super::parameter::range_check`]).
    pub(crate) fn check(&self, name: &str, x: f64, unit: &str) -> Result<(), crate::InputError> {
        super::parameter::range_check(name, x, unit, self.min, self.max)
    }
}

/// One scalar variable of the table.
#[derive(Clone, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `gear_torque`, `crack.depth`, `drive[1].gear_torque`.
    pub name: String,
    /// Value reference (unique over the whole table, not only per type).
    pub vr: u32,
    /// Base type, causality, variability and initial (`initial: None`: the attribute is
    /// omitted; inputs must not have it), the vocabulary shared with the importer.
    pub class: VariableClass,
    /// Limits (Real, Integer or Enumeration); parameters are checked against them when
    /// initialisation ends.
    pub range: Range,
    /// Unit (Real only), spelled as in [`crate::fmi::units`], e.g. `N.m`, `m/s2`.
    pub unit: Option<String>,
    /// Unit a tool shows the value in (Real with a unit only; a pair known to
    /// [`crate::fmi::units::display_factor`], e.g. `mm` for `m`, `deg` for `rad`, `km/h` for
    /// `m/s`): the modelDescription's `displayUnit` and `DisplayUnit`.
    pub display_unit: Option<String>,
    /// The Enumeration type of an Enumeration variable.
    pub declared_type: Option<&'static EnumerationType>,
    /// One-line description.
    pub description: String,
    /// Direct dependencies of an output at communication points (on inputs).
    pub output_dependencies: Dependencies,
    /// Dependencies of an initial unknown (on inputs and parameters).
    pub initial_dependencies: Dependencies,
}

impl std::fmt::Debug for Variable {
    /// The fields in the table's first layout (`kind`, `causality`, `variability`, `initial`,
    /// `min`, `max` side by side): the GUID hashes this text ([`super::hash::guid`]), so grouping
    /// the fields into [`VariableClass`] and [`Range`] changed no FMU's GUID.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Variable")
            .field("name", &self.name)
            .field("vr", &self.vr)
            .field("kind", &self.class.var_type)
            .field("causality", &self.class.causality)
            .field("variability", &self.class.variability)
            .field("initial", &self.class.initial)
            .field("unit", &self.unit)
            .field("display_unit", &self.display_unit)
            .field("declared_type", &self.declared_type)
            .field("min", &self.range.min)
            .field("max", &self.range.max)
            .field("description", &self.description)
            .field("output_dependencies", &self.output_dependencies)
            .field("initial_dependencies", &self.initial_dependencies)
            .finish()
    }
}

impl Variable {
    fn new(name: &str, vr: u32, var_type: VarType, causality: Causality, var: Variability) -> Self {
        Self {
            name: name.to_string(),
            vr,
            class: VariableClass {
                var_type,
                causality,
                variability: var,
                initial: None,
            },
            range: Range::default(),
            unit: None,
            display_unit: None,
            declared_type: None,
            description: String::new(),
            output_dependencies: Dependencies::All,
            initial_dependencies: Dependencies::All,
        }
    }

    /// A fixed Real parameter (`initial="exact"`).
    pub fn parameter(name: &str, vr: u32) -> Self {
        Self::new(
            name,
            vr,
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
        )
        .initial(Initial::Exact)
    }

    /// A tunable Real parameter: may also be set between steps.
    pub fn tunable_parameter(name: &str, vr: u32) -> Self {
        Self::parameter(name, vr).variability(Variability::Tunable)
    }

    /// A continuous Real input.
    pub fn input(name: &str, vr: u32) -> Self {
        Self::new(
            name,
            vr,
            VarType::Real,
            Causality::Input,
            Variability::Continuous,
        )
    }

    /// A continuous Real output computed by the model (`initial="calculated"`).
    pub fn output(name: &str, vr: u32) -> Self {
        Self::new(
            name,
            vr,
            VarType::Real,
            Causality::Output,
            Variability::Continuous,
        )
        .initial(Initial::Calculated)
    }

    /// Change the base type (the constructors make Real variables).
    pub fn of_type(mut self, var_type: VarType) -> Self {
        self.class.var_type = var_type;
        if var_type != VarType::Real && self.class.variability == Variability::Continuous {
            self.class.variability = Variability::Discrete;
        }
        self
    }

    /// Set the variability.
    pub fn variability(mut self, v: Variability) -> Self {
        self.class.variability = v;
        self
    }

    /// Set `initial`.
    pub(crate) fn initial(mut self, i: Initial) -> Self {
        self.class.initial = Some(i);
        self
    }

    /// Set the unit.
    pub fn unit(mut self, unit: &str) -> Self {
        self.unit = Some(unit.to_string());
        self
    }

    /// Set the display unit (see [`Variable::display_unit`]).
    pub(crate) fn display_unit(mut self, unit: &str) -> Self {
        self.display_unit = Some(unit.to_string());
        self
    }

    /// Make it an Enumeration variable of type `t` (range: its smallest to its largest item).
    pub(crate) fn enumeration(mut self, t: &'static EnumerationType) -> Self {
        self = self.of_type(VarType::Enumeration);
        self.declared_type = Some(t);
        let values = || t.items.iter().map(|i| f64::from(i.value));
        self.range = Range {
            min: values().reduce(f64::min),
            max: values().reduce(f64::max),
        };
        self
    }

    /// Set the allowed range `[min, max]`.
    pub(crate) fn range(mut self, min: f64, max: f64) -> Self {
        self.range = Range {
            min: Some(min),
            max: Some(max),
        };
        self
    }

    /// Set the description.
    pub(crate) fn describe(mut self, text: &str) -> Self {
        self.description = text.to_string();
        self
    }

    /// The output depends directly (within a communication point) only on these inputs.
    pub fn depends_on(mut self, names: &[&str]) -> Self {
        self.output_dependencies =
            Dependencies::Only(names.iter().map(|s| s.to_string()).collect());
        self
    }

    /// At initialisation the output depends only on these inputs and parameters.
    pub(crate) fn initially_depends_on(mut self, names: &[&str]) -> Self {
        self.initial_dependencies =
            Dependencies::Only(names.iter().map(|s| s.to_string()).collect());
        self
    }

    /// Whether the standard requires a start value (FMI 2.0.5 section 2.2.7: inputs, and
    /// variables with `initial` exact or approx).
    pub(crate) fn needs_start(&self) -> bool {
        self.class.causality == Causality::Input
            || matches!(self.class.initial, Some(Initial::Exact | Initial::Approx))
    }

    /// Whether this variable may be set in `initializing` (instantiated / initialization mode)
    /// or, if false, between steps.
    pub(crate) fn settable(&self, initializing: bool) -> bool {
        class_settable(self.class, initializing)
    }

    /// Whether it belongs to ModelStructure/InitialUnknowns (outputs with initial approx or
    /// calculated, and calculated parameters).
    #[cfg(feature = "tools")]
    pub(crate) fn is_initial_unknown(&self) -> bool {
        (self.class.causality == Causality::Output
            && matches!(
                self.class.initial,
                Some(Initial::Approx | Initial::Calculated)
            ))
            || self.class.causality == Causality::CalculatedParameter
    }
}

/// A variable together with its start value from the model's defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedVariable {
    /// The declaration.
    pub var: Variable,
    /// The start value (present exactly when [`Variable::needs_start`]).
    pub start: Option<Value>,
}

/// A problem in a variable table (a programming error of the model, found by its tests).
#[derive(Debug, thiserror::Error)]
#[error("variable table of {model}: {problem}")]
pub struct TableError {
    /// Model identifier.
    pub model: String,
    /// What is wrong.
    pub problem: String,
}

/// Read the start values of `M`'s table from `M::new()` and check the table's consistency:
/// unique names and value references, legal causality/variability/initial combinations
/// (FMI 2.0.5 table in section 2.2.7), ranges only on Real variables, known dependency names.
pub fn resolve<M: FmuModel>() -> Result<Vec<ResolvedVariable>, TableError> {
    let err = |problem: String| TableError {
        model: M::MODEL_IDENTIFIER.to_string(),
        problem,
    };
    let mut vars = M::variables();
    // The layer's own parameter (src/fmi/limits.rs) joins the model's table.
    let limit = super::limits::max_step_variable::<M>();
    vars.push(limit.var.clone());
    check_unique(&vars).map_err(err)?;
    vars.pop();
    let defaults = M::new();
    let mut out = Vec::with_capacity(vars.len());
    for v in vars {
        check_variable(&v).map_err(err)?;
        let start = if v.needs_start() {
            Some(read_start(&defaults, &v).map_err(|e| err(format!("{}: {e}", v.name)))?)
        } else {
            None
        };
        out.push(ResolvedVariable { var: v, start });
    }
    out.push(limit);
    check_dependencies(&out).map_err(err)?;
    Ok(out)
}

fn check_unique(vars: &[Variable]) -> Result<(), String> {
    let mut names = HashMap::new();
    let mut vrs = HashMap::new();
    for v in vars {
        if names.insert(v.name.as_str(), ()).is_some() {
            return Err(format!("duplicate name {}", v.name));
        }
        if let Some(other) = vrs.insert(v.vr, v.name.as_str()) {
            return Err(format!(
                "value reference {} used by {other} and {}",
                v.vr, v.name
            ));
        }
    }
    Ok(())
}

fn check_variable(v: &Variable) -> Result<(), String> {
    let named = |e: crate::fmi2_schema::SchemaError| format!("{}: {e}", v.name);
    let rule = InitialRule::of(v.class.causality, v.class.variability);
    if v.class.initial.is_none() && rule.is_some_and(|r| r.default.is_some()) {
        // The exporter writes `initial` wherever the standard allows it, so the table says
        // what a reader of the modelDescription would otherwise have to look up.
        return Err(format!(
            "{}: causality {} with variability {} needs an explicit initial",
            v.name, v.class.causality, v.class.variability
        ));
    }
    v.class.check().map_err(named)?;
    match (v.class.var_type, v.declared_type) {
        (VarType::Enumeration, None) => {
            return Err(format!(
                "{}: an Enumeration variable needs its type (Variable::enumeration)",
                v.name
            ));
        }
        (VarType::Enumeration, Some(t)) if t.items.is_empty() => {
            return Err(format!(
                "{}: Enumeration type {} has no items",
                v.name, t.name
            ));
        }
        (VarType::Enumeration, _) | (_, None) => {}
        (_, Some(t)) => {
            return Err(format!(
                "{}: declares Enumeration type {} but is not an Enumeration",
                v.name, t.name
            ));
        }
    }
    if v.class.var_type != VarType::Real && v.unit.is_some() {
        return Err(format!("{}: a unit is for Real variables", v.name));
    }
    if let Some(d) = &v.display_unit {
        let known = v
            .unit
            .as_deref()
            .and_then(|u| super::units::display_factor(u, d))
            .is_some();
        if !known {
            return Err(format!(
                "{}: display unit {d} is not a known display unit of unit {:?}",
                v.name, v.unit
            ));
        }
    }
    let whole =
        |x: Option<f64>| x.is_none_or(|x| x.fract() == 0.0 && x.abs() <= f64::from(i32::MAX));
    let Range { min, max } = v.range;
    if matches!(v.class.var_type, VarType::Integer | VarType::Enumeration)
        && !(whole(min) && whole(max))
    {
        return Err(format!(
            "{}: an Integer range must be whole numbers",
            v.name
        ));
    }
    if matches!(v.class.var_type, VarType::Boolean | VarType::String) && v.range.is_declared() {
        return Err(format!(
            "{}: a range is for Real and Integer variables",
            v.name
        ));
    }
    if let (Some(lo), Some(hi)) = (min, max)
        && (lo > hi || lo.is_nan() || hi.is_nan())
    {
        return Err(format!("{}: min {lo} > max {hi}", v.name));
    }
    Ok(())
}

fn read_start<M: FmuModel>(m: &M, v: &Variable) -> Result<Value, ModelError> {
    Ok(match v.class.var_type {
        VarType::Real => Value::Real(m.get_real(v.vr)?),
        // Refused by `check_variable` before any start value is read.
        VarType::Integer | VarType::Enumeration => Value::Integer(m.get_integer(v.vr)?),
        VarType::Boolean => Value::Boolean(m.get_boolean(v.vr)?),
        VarType::String => Value::String(m.get_string(v.vr)?),
    })
}

fn check_dependencies(vars: &[ResolvedVariable]) -> Result<(), String> {
    let by_name: HashMap<&str, &Variable> =
        vars.iter().map(|r| (r.var.name.as_str(), &r.var)).collect();
    for r in vars {
        let lists = [
            (&r.var.output_dependencies, false),
            (&r.var.initial_dependencies, true),
        ];
        for (deps, initial) in lists {
            let Dependencies::Only(names) = deps else {
                continue;
            };
            for n in names {
                let Some(d) = by_name.get(n.as_str()) else {
                    return Err(format!("{} depends on unknown variable {n}", r.var.name));
                };
                let ok = d.class.causality == Causality::Input
                    || (initial && d.class.causality == Causality::Parameter);
                if !ok {
                    return Err(format!(
                        "{} cannot depend on {n} ({})",
                        r.var.name,
                        d.class.causality.name()
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Whether a variable of `class` may be set in `initializing` (instantiated / initialization
/// mode) or, if false, between steps: inputs always, tunable parameters always, other
/// parameters only while initializing (FMI 2.0, the table of which variables fmi2SetXXX may set
/// in which state).
#[inline]
pub(crate) fn class_settable(class: VariableClass, initializing: bool) -> bool {
    match class.causality {
        Causality::Input => true,
        Causality::Parameter => initializing || class.variability == Variability::Tunable,
        _ => false,
    }
}

/// Value references below this are looked up in a dense table (one slot each), the rest in a
/// hash map: the common tables number their variables from 0 to a few hundred.
const DENSE_VR_LIMIT: u32 = 4096;

/// Value-reference lookup built once per instance: a direct index for small references (every
/// fmi2Get/Set call looks up each of its references, so this is on the communication path), with
/// each variable's class beside its position, so that the checks of a call (type, causality,
/// variability) read one small entry per reference instead of the variable table.
#[derive(Clone, Debug)]
pub(crate) struct Lookup {
    dense: Vec<Entry>,
    /// `runs[vr]`: how many consecutive references from `vr` (itself included) are variables of
    /// exactly its class (0 where `dense` has no variable), for [`Lookup::run`].
    runs: Vec<u32>,
    sparse: HashMap<u32, Entry>,
}

/// A variable's position in the table and its class ([`Lookup`]).
#[derive(Clone, Copy, Debug)]
struct Entry {
    /// `usize::MAX`: no variable has this reference.
    index: usize,
    class: VariableClass,
}

impl Lookup {
    /// Index the table.
    pub(crate) fn new(vars: &[ResolvedVariable]) -> Self {
        let dense_len = vars
            .iter()
            .map(|r| r.var.vr)
            .filter(|&vr| vr < DENSE_VR_LIMIT)
            .max()
            .map_or(0, |vr| vr as usize + 1);
        let none = Entry {
            index: usize::MAX,
            class: VariableClass {
                var_type: VarType::Real,
                causality: Causality::Local,
                variability: Variability::Continuous,
                initial: None,
            },
        };
        let mut dense = vec![none; dense_len];
        let mut sparse = HashMap::new();
        for (index, r) in vars.iter().enumerate() {
            let entry = Entry {
                index,
                class: r.var.class,
            };
            match dense.get_mut(r.var.vr as usize) {
                Some(slot) => *slot = entry,
                None => {
                    sparse.insert(r.var.vr, entry);
                }
            }
        }
        let mut runs = vec![0u32; dense.len()];
        for i in (0..dense.len()).rev() {
            if dense[i].index == usize::MAX {
                continue;
            }
            runs[i] = match (dense.get(i + 1), runs.get(i + 1)) {
                (Some(next), Some(&after)) if after > 0 && next.class == dense[i].class => {
                    after + 1
                }
                _ => 1,
            };
        }
        Self {
            dense,
            runs,
            sparse,
        }
    }

    /// The run at the start of `vrs`: the class of the variable `vrs[0]` and how many of the
    /// first references of `vrs` are `vrs[0], vrs[0] + 1, ...`, all variables of that same class
    /// (at least 1). None when `vrs` is empty or `vrs[0]` is not in the dense table (unknown, or a
    /// large reference such as the layer's own parameter: looked up one by one).
    #[inline]
    pub fn run(&self, vrs: &[u32]) -> Option<(VariableClass, usize)> {
        let first = *vrs.first()?;
        let entry = self.dense.get(first as usize)?;
        if entry.index == usize::MAX {
            return None;
        }
        let longest = (self.runs[first as usize] as usize).min(vrs.len());
        let mut n = 1;
        while n < longest && vrs[n] == first + n as u32 {
            n += 1;
        }
        Some((entry.class, n))
    }

    /// Position in the table of the variable with value reference `vr`.
    #[inline]
    pub fn find(&self, vr: u32) -> Option<usize> {
        self.find_class(vr).map(|(i, _)| i)
    }

    /// Position and class of the variable with value reference `vr`.
    #[inline]
    pub fn find_class(&self, vr: u32) -> Option<(usize, VariableClass)> {
        let entry = match self.dense.get(vr as usize) {
            Some(e) => e,
            None => self.sparse.get(&vr)?,
        };
        (entry.index != usize::MAX).then_some((entry.index, entry.class))
    }
}

#[cfg(test)]
mod lookup_tests {
    use super::*;

    fn resolved(vr: u32) -> ResolvedVariable {
        ResolvedVariable {
            var: Variable::input(&format!("v{vr}"), vr),
            start: None,
        }
    }

    #[test]
    fn dense_and_sparse_references_are_found_and_unknown_ones_are_not() {
        let vars: Vec<_> = [0, 7, 4095, 4096, 1_000_000].map(resolved).into();
        let l = Lookup::new(&vars);
        for (i, r) in vars.iter().enumerate() {
            assert_eq!(l.find(r.var.vr), Some(i));
        }
        for vr in [1, 6, 8, 4094, 4097, 999_999, u32::MAX] {
            assert_eq!(l.find(vr), None, "{vr}");
        }
        assert_eq!(l.dense.len(), 4096);
    }

    #[test]
    fn a_run_is_consecutive_references_of_one_class_and_stops_at_any_change() {
        let output = |vr: u32| ResolvedVariable {
            var: Variable::output(&format!("y{vr}"), vr),
            start: None,
        };
        // inputs 0..=3, outputs 4..=5, a gap at 6, an input at 7, a sparse input at 5000
        let vars: Vec<_> = [
            resolved(0),
            resolved(1),
            resolved(2),
            resolved(3),
            output(4),
            output(5),
            resolved(7),
            resolved(5000),
        ]
        .into();
        let l = Lookup::new(&vars);
        let n = |vrs: &[u32]| l.run(vrs).map(|(_, n)| n);
        assert_eq!(
            n(&[0, 1, 2, 3, 4, 5]),
            Some(4),
            "stops where the class changes"
        );
        assert_eq!(n(&[4, 5, 6, 7]), Some(2), "stops at a gap");
        assert_eq!(n(&[1, 2, 2, 3]), Some(2), "stops at a repeat");
        assert_eq!(n(&[2, 1]), Some(1), "descending is no run");
        assert_eq!(n(&[1, 2]), Some(2), "stops at the end of the request");
        assert_eq!(n(&[7, 8]), Some(1));
        assert_eq!(n(&[6, 7]), None, "unknown first reference");
        assert_eq!(n(&[5000, 5001]), None, "sparse references go one by one");
        assert_eq!(n(&[]), None);
        assert_eq!(l.run(&[4, 5]).unwrap().0, vars[4].var.class);
    }
}
