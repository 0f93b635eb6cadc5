//! Reading an FMI 2.0 `modelDescription.xml` (FMI 2.0.4 standard, section 2.2) with quick-xml.
//!
//! Only what an importer needs is kept: the header attributes, the Co-Simulation element and its
//! capability flags, DefaultExperiment, LogCategories, UnitDefinitions, ModelVariables and
//! ModelStructure. Unknown elements and attributes are skipped, as the standard allows vendor
//! annotations.

use std::collections::HashMap;

use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};

pub use crate::fmi2_schema::{Causality, Initial, Value, VarType, Variability, VariableClass};

/// Why a modelDescription.xml could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ModelDescriptionError {
    /// Not well-formed XML.
    #[error("modelDescription.xml is not well-formed XML: {0}")]
    Xml(String),
    /// A required element or attribute is absent.
    #[error("modelDescription.xml: missing {what}")]
    Missing {
        /// What is missing, e.g. `attribute guid of fmiModelDescription`.
        what: String,
    },
    /// An attribute has a value outside its type or enumeration.
    #[error("modelDescription.xml: {element} {attribute} = {value:?}: {expected}")]
    BadAttribute {
        /// Element (and variable name where it applies).
        element: String,
        /// Attribute name.
        attribute: String,
        /// The offending text.
        value: String,
        /// What was expected.
        expected: String,
    },
}

/// The `<CoSimulation>` element.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CoSimulation {
    /// Name of the shared library (without extension) and prefix of nothing (FMI 2.0 exports
    /// unprefixed names from a shared library).
    pub model_identifier: String,
    /// needsExecutionTool
    pub needs_execution_tool: bool,
    /// canHandleVariableCommunicationStepSize
    pub can_handle_variable_communication_step_size: bool,
    /// canInterpolateInputs
    pub can_interpolate_inputs: bool,
    /// maxOutputDerivativeOrder
    pub max_output_derivative_order: u32,
    /// canRunAsynchronuously (sic, the standard's spelling)
    pub can_run_asynchronuously: bool,
    /// canBeInstantiatedOnlyOncePerProcess
    pub can_be_instantiated_only_once_per_process: bool,
    /// canNotUseMemoryManagementFunctions
    pub can_not_use_memory_management_functions: bool,
    /// canGetAndSetFMUstate
    pub can_get_and_set_fmu_state: bool,
    /// canSerializeFMUstate
    pub can_serialize_fmu_state: bool,
    /// providesDirectionalDerivative
    pub provides_directional_derivative: bool,
}

/// `<DefaultExperiment>`; every attribute optional.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DefaultExperiment {
    /// startTime, s
    pub start_time_s: Option<f64>,
    /// stopTime, s
    pub stop_time_s: Option<f64>,
    /// tolerance (relative)
    pub tolerance: Option<f64>,
    /// stepSize, s
    pub step_size_s: Option<f64>,
}

/// One `<Category>` of `<LogCategories>`.
#[derive(Debug, Clone, PartialEq)]
pub struct LogCategory {
    /// Category name passed to fmi2SetDebugLogging.
    pub name: String,
    /// Its description.
    pub description: Option<String>,
}

/// One `<Unit>` of `<UnitDefinitions>` with its SI `<BaseUnit>` exponents, if given.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDefinition {
    /// Unit name as used by the variables' `unit` attribute.
    pub name: String,
    /// Exponents of kg, m, s, A, K, mol, cd, rad, then factor and offset.
    pub base_unit: Option<BaseUnit>,
    /// Its `<DisplayUnit>`s.
    pub display_units: Vec<DisplayUnit>,
}

/// `<DisplayUnit name factor offset>` of a unit: value_display = factor * value_unit + offset.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    /// Name, as a variable's `displayUnit` gives it.
    pub name: String,
    /// factor (default 1)
    pub factor: f64,
    /// offset (default 0)
    pub offset: f64,
}

/// One `<SimpleType>` of `<TypeDefinitions>` that is an Enumeration, with its items.
#[derive(Debug, Clone, PartialEq)]
pub struct EnumerationType {
    /// Type name (a variable's `declaredType`).
    pub name: String,
    /// description
    pub description: Option<String>,
    /// Items `(name, value, description)`, in file order.
    pub items: Vec<(String, i32, Option<String>)>,
}

impl EnumerationType {
    /// The name of the item with `value`.
    pub fn item_name(&self, value: i32) -> Option<&str> {
        self.items
            .iter()
            .find(|(_, v, _)| *v == value)
            .map(|(n, _, _)| n.as_str())
    }
}

/// `<BaseUnit>`: value_SI = factor * value + offset, in kg^kg m^m s^s A^A K^K mol^mol cd^cd rad^rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseUnit {
    /// Exponents in the order kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i32; 8],
    /// factor
    pub factor: f64,
    /// offset
    pub offset: f64,
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// Unique name (structured names such as `drive[1].gear_torque` are kept verbatim).
    pub name: String,
    /// valueReference
    pub value_reference: u32,
    /// description
    pub description: Option<String>,
    /// Base type (the child element), causality (default local), variability (default
    /// continuous) and initial (when given), the vocabulary shared with the exporter.
    pub class: VariableClass,
    /// start, when given
    pub start: Option<Value>,
    /// unit (Real only), when given on the variable
    pub unit: Option<String>,
    /// declaredType, when given
    pub declared_type: Option<String>,
    /// displayUnit (Real only), when given
    pub display_unit: Option<String>,
}

/// How a known enters an unknown (`dependenciesKind`, FMI 2.0.5 section 2.2.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    /// No particular structure, `f(v)`.
    Dependent,
    /// Constant factor, `c v`.
    Constant,
    /// Factor fixed after initialisation, `p v`.
    Fixed,
    /// Factor that changes only when a tunable parameter changes.
    Tunable,
    /// Factor that changes only at events.
    Discrete,
}

impl DependencyKind {
    fn from_name(s: &str) -> Option<Self> {
        Some(match s {
            "dependent" => Self::Dependent,
            "constant" => Self::Constant,
            "fixed" => Self::Fixed,
            "tunable" => Self::Tunable,
            "discrete" => Self::Discrete,
            _ => return None,
        })
    }
}

/// One `<Unknown>` of the ModelStructure: a 1-based index into ModelVariables and its dependencies.
#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    pub index: usize,
    /// 1-based indices it depends on; `None` = not stated (depends on all).
    pub dependencies: Option<Vec<usize>>,
    /// The kind of each dependency, in the order of `dependencies`; `None` = not stated (all
    /// `dependent`).
    pub dependencies_kind: Option<Vec<DependencyKind>>,
}

/// `<ModelStructure>`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModelStructure {
    /// Outputs
    pub outputs: Vec<Unknown>,
    /// Derivatives
    pub derivatives: Vec<Unknown>,
    /// InitialUnknowns
    pub initial_unknowns: Vec<Unknown>,
}

/// What the importer knows about an FMU from its modelDescription.xml.
///
/// The exporter's modelDescription.xml of the Oscillator FMU, read back by the importer (both
/// use the vocabulary of [`crate::fmi2_schema`]); and a description the importer refuses:
///
/// ```
/// use locogear::fmi::model_description::model_description;
/// use locogear::fmus::oscillator::{Oscillator, VR_FORCE, VR_MASS};
/// use locogear::master::{Causality, ModelDescription, Value, VarType};
/// let xml = model_description::<Oscillator>().unwrap();
/// let md = ModelDescription::parse(&xml).unwrap();
/// assert_eq!(md.co_simulation.as_ref().unwrap().model_identifier, "Oscillator");
/// let by_vr = |vr| md.variables.iter().find(|v| v.value_reference == vr).unwrap();
/// let force = by_vr(VR_FORCE);
/// assert_eq!((force.class.causality, force.class.var_type), (Causality::Input, VarType::Real));
/// let mass = by_vr(VR_MASS);
/// assert_eq!(mass.class.causality, Causality::Parameter);
/// assert_eq!(mass.start, Some(Value::Real(1.0))); // the model's default mass, kg
///
/// let bad = xml.replacen(r#"causality="input""#, r#"causality="inpt""#, 1);
/// let err = ModelDescription::parse(&bad).unwrap_err().to_string();
/// assert!(err.contains("causality") && err.contains("inpt"), "{err}");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// fmiVersion (must start with "2." for this importer)
    pub fmi_version: String,
    /// modelName
    pub model_name: String,
    /// guid
    pub guid: String,
    /// description
    pub description: Option<String>,
    /// generationTool
    pub generation_tool: Option<String>,
    /// The CoSimulation element, if the FMU supports co-simulation.
    pub co_simulation: Option<CoSimulation>,
    /// DefaultExperiment, if given.
    pub default_experiment: Option<DefaultExperiment>,
    /// LogCategories
    pub log_categories: Vec<LogCategory>,
    /// UnitDefinitions
    pub unit_definitions: Vec<UnitDefinition>,
    /// The Enumeration types of TypeDefinitions (other simple types are not kept).
    pub enumeration_types: Vec<EnumerationType>,
    /// ModelVariables, in file order.
    pub variables: Vec<ScalarVariable>,
    /// ModelStructure
    pub model_structure: ModelStructure,
}

impl ModelDescription {
    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The Enumeration type named `name`.
    pub fn enumeration_type(&self, name: &str) -> Option<&EnumerationType> {
        self.enumeration_types.iter().find(|t| t.name == name)
    }

    /// Parse the text of a modelDescription.xml.
    pub fn parse(xml: &str) -> Result<Self, ModelDescriptionError> {
        Parser::default().run(xml)
    }
}

type Attrs = HashMap<String, String>;

fn attributes(e: &BytesStart<'_>) -> Result<Attrs, ModelDescriptionError> {
    let mut map = HashMap::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|err| ModelDescriptionError::Xml(err.to_string()))?;
        let key = attr.key.local_name().as_ref().to_string();
        let value = attr
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|err| ModelDescriptionError::Xml(err.to_string()))?;
        map.insert(key, value.into_owned());
    }
    Ok(map)
}

fn required(attrs: &Attrs, element: &str, name: &str) -> Result<String, ModelDescriptionError> {
    attrs
        .get(name)
        .cloned()
        .ok_or_else(|| ModelDescriptionError::Missing {
            what: format!("attribute {name} of {element}"),
        })
}

fn bad(element: &str, attribute: &str, value: &str, expected: &str) -> ModelDescriptionError {
    ModelDescriptionError::BadAttribute {
        element: element.to_string(),
        attribute: attribute.to_string(),
        value: value.to_string(),
        expected: expected.to_string(),
    }
}

fn flag(attrs: &Attrs, element: &str, name: &str) -> Result<bool, ModelDescriptionError> {
    match attrs.get(name).map(String::as_str) {
        None => Ok(false),
        Some("true" | "1") => Ok(true),
        Some("false" | "0") => Ok(false),
        Some(other) => Err(bad(element, name, other, "expected true or false")),
    }
}

fn number<T: std::str::FromStr>(
    attrs: &Attrs,
    element: &str,
    name: &str,
) -> Result<Option<T>, ModelDescriptionError> {
    match attrs.get(name) {
        None => Ok(None),
        Some(text) => text
            .trim()
            .parse()
            .map(Some)
            .map_err(|_| bad(element, name, text, "expected a number")),
    }
}

fn parse_enum<T>(
    attrs: &Attrs,
    element: &str,
    name: &str,
    from_name: fn(&str) -> Option<T>,
    choices: &str,
) -> Result<Option<T>, ModelDescriptionError> {
    match attrs.get(name) {
        None => Ok(None),
        Some(text) => from_name(text)
            .map(Some)
            .ok_or_else(|| bad(element, name, text, &format!("expected one of {choices}"))),
    }
}

fn parse_dependencies(
    attrs: &Attrs,
    element: &str,
) -> Result<Option<Vec<usize>>, ModelDescriptionError> {
    let Some(text) = attrs.get("dependencies") else {
        return Ok(None);
    };
    text.split_whitespace()
        .map(|t| {
            t.parse()
                .map_err(|_| bad(element, "dependencies", text, "expected indices"))
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

fn parse_dependencies_kind(
    attrs: &Attrs,
    element: &str,
) -> Result<Option<Vec<DependencyKind>>, ModelDescriptionError> {
    let Some(text) = attrs.get("dependenciesKind") else {
        return Ok(None);
    };
    text.split_whitespace()
        .map(|t| {
            DependencyKind::from_name(t).ok_or_else(|| {
                bad(
                    element,
                    "dependenciesKind",
                    text,
                    "expected dependent, constant, fixed, tunable or discrete",
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// A ScalarVariable whose attributes are read but whose type child is not yet seen.
struct PendingVariable {
    attrs: Attrs,
    variable: Option<ScalarVariable>,
}

#[derive(Default)]
struct Parser {
    stack: Vec<String>,
    header: Option<Attrs>,
    co_simulation: Option<CoSimulation>,
    default_experiment: Option<DefaultExperiment>,
    log_categories: Vec<LogCategory>,
    units: Vec<UnitDefinition>,
    enumerations: Vec<EnumerationType>,
    variables: Vec<ScalarVariable>,
    pending: Option<PendingVariable>,
    /// Name and description of the SimpleType being read.
    simple_type: Option<(String, Option<String>)>,
    structure: ModelStructure,
}

impl Parser {
    fn run(mut self, xml: &str) -> Result<ModelDescription, ModelDescriptionError> {
        let mut reader = quick_xml::Reader::from_str(xml);
        loop {
            let event = reader.read_event().map_err(|e| {
                ModelDescriptionError::Xml(format!("{e} at byte {}", reader.buffer_position()))
            })?;
            match event {
                Event::Start(e) => {
                    self.element(&e)?;
                    self.stack.push(e.local_name().as_ref().to_string());
                }
                Event::Empty(e) => {
                    self.element(&e)?;
                    self.end(e.local_name().as_ref())?;
                }
                Event::End(e) => {
                    self.stack.pop();
                    self.end(e.local_name().as_ref())?;
                }
                Event::Eof => break,
                _ => {}
            }
        }
        self.finish()
    }

    fn parent(&self) -> &str {
        self.stack.last().map(String::as_str).unwrap_or("")
    }

    fn element(&mut self, e: &BytesStart<'_>) -> Result<(), ModelDescriptionError> {
        let name = e.local_name().as_ref().to_string();
        let attrs = attributes(e)?;
        match (self.parent(), name.as_str()) {
            ("", "fmiModelDescription") => self.header = Some(attrs),
            ("fmiModelDescription", "CoSimulation") => {
                self.co_simulation = Some(co_simulation(&attrs)?)
            }
            ("fmiModelDescription", "DefaultExperiment") => {
                let el = "DefaultExperiment";
                self.default_experiment = Some(DefaultExperiment {
                    start_time_s: number(&attrs, el, "startTime")?,
                    stop_time_s: number(&attrs, el, "stopTime")?,
                    tolerance: number(&attrs, el, "tolerance")?,
                    step_size_s: number(&attrs, el, "stepSize")?,
                });
            }
            ("LogCategories", "Category") => self.log_categories.push(LogCategory {
                name: required(&attrs, "Category", "name")?,
                description: attrs.get("description").cloned(),
            }),
            ("UnitDefinitions", "Unit") => self.units.push(UnitDefinition {
                name: required(&attrs, "Unit", "name")?,
                base_unit: None,
                display_units: Vec::new(),
            }),
            ("Unit", "DisplayUnit") => {
                let display = DisplayUnit {
                    name: required(&attrs, "DisplayUnit", "name")?,
                    factor: number(&attrs, "DisplayUnit", "factor")?.unwrap_or(1.0),
                    offset: number(&attrs, "DisplayUnit", "offset")?.unwrap_or(0.0),
                };
                if let Some(unit) = self.units.last_mut() {
                    unit.display_units.push(display);
                }
            }
            ("TypeDefinitions", "SimpleType") => {
                self.simple_type = Some((
                    required(&attrs, "SimpleType", "name")?,
                    attrs.get("description").cloned(),
                ))
            }
            ("SimpleType", "Enumeration") => {
                if let Some((name, description)) = self.simple_type.clone() {
                    self.enumerations.push(EnumerationType {
                        name,
                        description,
                        items: Vec::new(),
                    });
                }
            }
            ("Enumeration", "Item") => {
                let value = number(&attrs, "Item", "value")?.ok_or_else(|| {
                    ModelDescriptionError::Missing {
                        what: "attribute value of Item".into(),
                    }
                })?;
                let item = (
                    required(&attrs, "Item", "name")?,
                    value,
                    attrs.get("description").cloned(),
                );
                if let Some(t) = self.enumerations.last_mut() {
                    t.items.push(item);
                }
            }
            ("Unit", "BaseUnit") => {
                if let Some(unit) = self.units.last_mut() {
                    unit.base_unit = Some(base_unit(&attrs)?);
                }
            }
            ("ModelVariables", "ScalarVariable") => {
                self.pending = Some(PendingVariable {
                    attrs,
                    variable: None,
                })
            }
            ("ScalarVariable", type_name) => self.variable_type(type_name, &attrs)?,
            ("Outputs" | "Derivatives" | "InitialUnknowns", "Unknown") => {
                let unknown = Unknown {
                    index: number(&attrs, "Unknown", "index")?.ok_or_else(|| {
                        ModelDescriptionError::Missing {
                            what: "attribute index of Unknown".into(),
                        }
                    })?,
                    dependencies: parse_dependencies(&attrs, "Unknown")?,
                    dependencies_kind: parse_dependencies_kind(&attrs, "Unknown")?,
                };
                let stated = unknown.dependencies.as_ref().map(Vec::len);
                if let Some(kinds) = &unknown.dependencies_kind
                    && stated != Some(kinds.len())
                {
                    return Err(bad(
                        "Unknown",
                        "dependenciesKind",
                        attrs.get("dependenciesKind").map_or("", |s| s.as_str()),
                        &format!(
                            "must have one entry per dependency ({})",
                            stated
                                .map_or("no dependencies attribute".to_string(), |n| n.to_string())
                        ),
                    ));
                }
                match self.parent() {
                    "Outputs" => self.structure.outputs.push(unknown),
                    "Derivatives" => self.structure.derivatives.push(unknown),
                    _ => self.structure.initial_unknowns.push(unknown),
                }
            }
            _ => {}
        }
        Ok(())
    }

    fn variable_type(
        &mut self,
        type_name: &str,
        attrs: &Attrs,
    ) -> Result<(), ModelDescriptionError> {
        let Some(var_type) = VarType::from_name(type_name) else {
            return Ok(());
        };
        let Some(pending) = self.pending.as_mut() else {
            return Ok(());
        };
        pending.variable = Some(scalar_variable(&pending.attrs, var_type, attrs)?);
        Ok(())
    }

    fn end(&mut self, name: &str) -> Result<(), ModelDescriptionError> {
        if name == "ScalarVariable"
            && let Some(pending) = self.pending.take()
        {
            let variable = pending
                .variable
                .ok_or_else(|| ModelDescriptionError::Missing {
                    what: format!(
                        "type element (Real, Integer, ...) of ScalarVariable {:?}",
                        pending.attrs.get("name").cloned().unwrap_or_default()
                    ),
                })?;
            self.variables.push(variable);
        }
        Ok(())
    }

    fn finish(self) -> Result<ModelDescription, ModelDescriptionError> {
        let header = self.header.ok_or_else(|| ModelDescriptionError::Missing {
            what: "root element fmiModelDescription".into(),
        })?;
        let root = "fmiModelDescription";
        let md = ModelDescription {
            fmi_version: required(&header, root, "fmiVersion")?,
            model_name: required(&header, root, "modelName")?,
            guid: required(&header, root, "guid")?,
            description: header.get("description").cloned(),
            generation_tool: header.get("generationTool").cloned(),
            co_simulation: self.co_simulation,
            default_experiment: self.default_experiment,
            log_categories: self.log_categories,
            unit_definitions: self.units,
            enumeration_types: self.enumerations,
            variables: self.variables,
            model_structure: self.structure,
        };
        let count = md.variables.len();
        let structure = &md.model_structure;
        for unknown in structure
            .outputs
            .iter()
            .chain(&structure.derivatives)
            .chain(&structure.initial_unknowns)
        {
            let all = std::iter::once(unknown.index)
                .chain(unknown.dependencies.iter().flatten().copied());
            for index in all {
                if index == 0 || index > count {
                    return Err(bad(
                        "ModelStructure Unknown",
                        "index",
                        &index.to_string(),
                        &format!("must be within 1..={count} (the number of ScalarVariables)"),
                    ));
                }
            }
        }
        Ok(md)
    }
}

/// Whether `name` is a C identifier: ASCII letters, digits and '_', not starting with a digit.
/// FMI 2.0 (section 2.2.1, modelIdentifier) uses the identifier as the prefix of the C function
/// names and as the file name of the binary, so anything else (a '/', a '.') is refused before
/// it can name a file outside the FMU.
pub(crate) fn is_c_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn co_simulation(attrs: &Attrs) -> Result<CoSimulation, ModelDescriptionError> {
    let el = "CoSimulation";
    let model_identifier = required(attrs, el, "modelIdentifier")?;
    if !is_c_identifier(&model_identifier) {
        return Err(bad(
            el,
            "modelIdentifier",
            &model_identifier,
            "must be a C identifier (ASCII letters, digits and '_', not starting with a digit): \
             FMI 2.0 uses it as the binary's file name and its functions' prefix",
        ));
    }
    Ok(CoSimulation {
        model_identifier,
        needs_execution_tool: flag(attrs, el, "needsExecutionTool")?,
        can_handle_variable_communication_step_size: flag(
            attrs,
            el,
            "canHandleVariableCommunicationStepSize",
        )?,
        can_interpolate_inputs: flag(attrs, el, "canInterpolateInputs")?,
        max_output_derivative_order: number(attrs, el, "maxOutputDerivativeOrder")?.unwrap_or(0),
        can_run_asynchronuously: flag(attrs, el, "canRunAsynchronuously")?,
        can_be_instantiated_only_once_per_process: flag(
            attrs,
            el,
            "canBeInstantiatedOnlyOncePerProcess",
        )?,
        can_not_use_memory_management_functions: flag(
            attrs,
            el,
            "canNotUseMemoryManagementFunctions",
        )?,
        can_get_and_set_fmu_state: flag(attrs, el, "canGetAndSetFMUstate")?,
        can_serialize_fmu_state: flag(attrs, el, "canSerializeFMUstate")?,
        provides_directional_derivative: flag(attrs, el, "providesDirectionalDerivative")?,
    })
}

fn base_unit(attrs: &Attrs) -> Result<BaseUnit, ModelDescriptionError> {
    let mut exponents = [0; 8];
    for (slot, key) in exponents
        .iter_mut()
        .zip(["kg", "m", "s", "A", "K", "mol", "cd", "rad"])
    {
        *slot = number(attrs, "BaseUnit", key)?.unwrap_or(0);
    }
    Ok(BaseUnit {
        exponents,
        factor: number(attrs, "BaseUnit", "factor")?.unwrap_or(1.0),
        offset: number(attrs, "BaseUnit", "offset")?.unwrap_or(0.0),
    })
}

fn scalar_variable(
    attrs: &Attrs,
    var_type: VarType,
    type_attrs: &Attrs,
) -> Result<ScalarVariable, ModelDescriptionError> {
    let name = required(attrs, "ScalarVariable", "name")?;
    let el = format!("ScalarVariable {name:?}");
    let value_reference =
        number(attrs, &el, "valueReference")?.ok_or_else(|| ModelDescriptionError::Missing {
            what: format!("attribute valueReference of {el}"),
        })?;
    let start = match type_attrs.get("start") {
        None => None,
        Some(text) => Some(
            Value::parse(var_type, text)
                .ok_or_else(|| bad(&el, "start", text, &format!("expected a {var_type} value")))?,
        ),
    };
    Ok(ScalarVariable {
        value_reference,
        description: attrs.get("description").cloned(),
        class: VariableClass {
            var_type,
            causality: parse_enum(
                attrs,
                &el,
                "causality",
                Causality::from_name,
                Causality::CHOICES,
            )?
            .unwrap_or_default(),
            variability: parse_enum(
                attrs,
                &el,
                "variability",
                Variability::from_name,
                Variability::CHOICES,
            )?
            .unwrap_or_default(),
            initial: parse_enum(attrs, &el, "initial", Initial::from_name, Initial::CHOICES)?,
        },
        start,
        unit: type_attrs.get("unit").cloned(),
        declared_type: type_attrs.get("declaredType").cloned(),
        display_unit: type_attrs.get("displayUnit").cloned(),
        name,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}" generationTool="hand">
  <CoSimulation modelIdentifier="m" canGetAndSetFMUstate="true" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions><Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit></UnitDefinitions>
  <LogCategories><Category name="logAll" description="everything"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="drive[1].torque" valueReference="3" causality="input"><Real start="1.5" unit="N.m"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="4" causality="parameter" variability="fixed"><Integer start="7"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="5" causality="output" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="s" valueReference="6" causality="parameter" variability="fixed"><String start="a&amp;b"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="3" dependencies="1" dependenciesKind="constant"/></Outputs>
    <InitialUnknowns><Unknown index="3"/></InitialUnknowns></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_header_variables_and_structure() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!((md.fmi_version.as_str(), md.guid.as_str()), ("2.0", "{1}"));
        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, "m");
        assert!(cs.can_get_and_set_fmu_state && !cs.can_serialize_fmu_state);
        assert_eq!(
            md.unit_definitions[0].base_unit.unwrap().exponents,
            [1, 2, -2, 0, 0, 0, 0, 0]
        );
        assert_eq!(md.default_experiment.unwrap().step_size_s, Some(1e-3));
        let t = md.variable("drive[1].torque").unwrap();
        assert_eq!(
            (t.value_reference, t.class.causality),
            (3, Causality::Input)
        );
        assert_eq!(
            (t.start.clone(), t.unit.as_deref()),
            (Some(Value::Real(1.5)), Some("N.m"))
        );
        assert_eq!(md.variable("n").unwrap().start, Some(Value::Integer(7)));
        assert_eq!(
            md.variable("s").unwrap().start,
            Some(Value::String("a&b".into()))
        );
        assert_eq!(
            md.variable("y").unwrap().class.initial,
            Some(Initial::Calculated)
        );
        assert_eq!(md.model_structure.outputs[0].dependencies, Some(vec![1]));
        assert_eq!(md.model_structure.initial_unknowns[0].dependencies, None);
        assert_eq!(
            md.model_structure.outputs[0].dependencies_kind,
            Some(vec![DependencyKind::Constant])
        );
        assert_eq!(
            md.model_structure.initial_unknowns[0].dependencies_kind,
            None
        );
    }

    #[test]
    fn dependencies_kind_needs_one_known_kind_per_dependency() {
        for (attrs, needle) in [
            (
                r#"dependencies="1" dependenciesKind="constant constant""#,
                "one entry per dependency",
            ),
            (
                r#"dependenciesKind="constant""#,
                "no dependencies attribute",
            ),
            (
                r#"dependencies="1" dependenciesKind="linear""#,
                "expected dependent",
            ),
        ] {
            let xml = XML.replace(r#"dependencies="1" dependenciesKind="constant""#, attrs);
            let e = ModelDescription::parse(&xml).unwrap_err().to_string();
            assert!(e.contains(needle), "{attrs}: {e}");
        }
    }

    #[test]
    fn bad_attributes_are_named() {
        let broken = XML.replace(r#"causality="input""#, r#"causality="inptu""#);
        let msg = ModelDescription::parse(&broken).unwrap_err().to_string();
        assert!(
            msg.contains("drive[1].torque") && msg.contains("inptu"),
            "{msg}"
        );
        let broken = XML.replace(r#"index="3" dependencies"#, r#"index="9" dependencies"#);
        let msg = ModelDescription::parse(&broken).unwrap_err().to_string();
        assert!(msg.contains("index") && msg.contains('9'), "{msg}");
        let broken = XML.replace(r#"guid="{1}""#, "");
        assert!(
            ModelDescription::parse(&broken)
                .unwrap_err()
                .to_string()
                .contains("guid")
        );
    }

    #[test]
    fn model_identifiers_must_be_c_identifiers() {
        for good in ["m", "_x1", "GearTransmission"] {
            assert!(is_c_identifier(good), "{good}");
        }
        for evil in ["", "1x", "../../../../tmp/x/evil", "a.b", "a/b", "a b", "é"] {
            assert!(!is_c_identifier(evil), "{evil}");
        }
        let broken = XML.replace(
            r#"modelIdentifier="m""#,
            r#"modelIdentifier="../../../../tmp/x/evil""#,
        );
        let msg = ModelDescription::parse(&broken).unwrap_err().to_string();
        assert_eq!(
            msg,
            "modelDescription.xml: CoSimulation modelIdentifier = \"../../../../tmp/x/evil\": must be \
             a C identifier (ASCII letters, digits and '_', not starting with a digit): FMI 2.0 uses \
             it as the binary's file name and its functions' prefix"
        );
    }

    #[test]
    fn reads_enumeration_types_and_display_units() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
  <CoSimulation modelIdentifier="m"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Profile" description="shape"><Enumeration>
    <Item name="uniform" value="0" description="flat"/><Item name="parabolic" value="1"/>
  </Enumeration></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="depth" valueReference="1" causality="parameter" variability="fixed" initial="exact"><Real unit="m" displayUnit="mm" start="0.005"/></ScalarVariable>
    <ScalarVariable name="profile" valueReference="2" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="Profile" start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;
        let md = ModelDescription::parse(xml).unwrap();
        let depth = md.variable("depth").unwrap();
        assert_eq!(depth.display_unit.as_deref(), Some("mm"));
        let m = &md.unit_definitions[0];
        assert_eq!(
            m.display_units,
            vec![DisplayUnit {
                name: "mm".into(),
                factor: 1000.0,
                offset: 0.0
            }]
        );
        let profile = md.variable("profile").unwrap();
        assert_eq!(profile.class.var_type, VarType::Enumeration);
        assert_eq!(profile.start, Some(Value::Integer(1)));
        let t = md
            .enumeration_type(profile.declared_type.as_deref().unwrap())
            .unwrap();
        assert_eq!(t.description.as_deref(), Some("shape"));
        assert_eq!(t.item_name(1), Some("parabolic"));
        assert_eq!(
            t.items[0],
            ("uniform".to_string(), 0, Some("flat".to_string()))
        );
        assert_eq!(t.item_name(2), None);
    }
}
