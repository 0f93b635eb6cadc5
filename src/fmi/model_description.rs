//! modelDescription.xml written from the variable table with quick-xml + serde, in the element
//! order of the FMI 2.0 schema (fmi2ModelDescription.xsd): CoSimulation, UnitDefinitions,
//! LogCategories, DefaultExperiment, ModelVariables, ModelStructure.

use std::collections::BTreeMap;

use serde::Serialize;

use super::hash::guid;
use super::logging::Category;
use super::model::FmuModel;
use super::units::base_unit;
use super::variables::{Dependencies, ResolvedVariable, TableError, VarType, resolve};
use crate::fmi2_schema::xs_double_text;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Root {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@license")]
    license: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(
        rename = "UnitDefinitions",
        skip_serializing_if = "UnitDefinitions::is_empty"
    )]
    units: UnitDefinitions,
    #[serde(
        rename = "TypeDefinitions",
        skip_serializing_if = "TypeDefinitions::is_empty"
    )]
    types: TypeDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

impl UnitDefinitions {
    fn is_empty(&self) -> bool {
        self.units.is_empty()
    }
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base: BaseUnitXml,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty")]
    display: Vec<DisplayUnitXml>,
}

/// `<DisplayUnit name factor>`: value_display = factor * value_unit.
#[derive(Serialize)]
struct DisplayUnitXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@factor")]
    factor: String,
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "SimpleType")]
    types: Vec<SimpleTypeXml>,
}

impl TypeDefinitions {
    fn is_empty(&self) -> bool {
        self.types.is_empty()
    }
}

#[derive(Serialize)]
struct SimpleTypeXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "Enumeration")]
    enumeration: EnumerationXml,
}

#[derive(Serialize)]
struct EnumerationXml {
    #[serde(rename = "Item")]
    items: Vec<ItemXml>,
}

#[derive(Serialize)]
struct ItemXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@value")]
    value: i32,
    #[serde(rename = "@description")]
    description: &'static str,
}

/// BaseUnit with zero exponents and a unit factor omitted (their schema defaults).
#[derive(Serialize)]
struct BaseUnitXml {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<CategoryXml>,
}

#[derive(Serialize)]
struct CategoryXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description", skip_serializing_if = "String::is_empty")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    value: TypeXml,
}

#[derive(Serialize)]
enum TypeXml {
    Real(RealXml),
    Integer(IntegerXml),
    Enumeration(EnumerationVarXml),
    Boolean(StartOnly),
    String(StartOnly),
}

#[derive(Serialize)]
struct RealXml {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct EnumerationVarXml {
    #[serde(rename = "@declaredType")]
    declared_type: &'static str,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct IntegerXml {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct StartOnly {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<Unknowns>,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<UnknownXml>,
}

#[derive(Serialize)]
struct UnknownXml {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
    /// One kind per dependency, present exactly when `dependencies` is (all `dependent`: no
    /// particular structure is claimed, which is true of every locogear model).
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<String>,
}

/// Why a modelDescription cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum DescriptionError {
    /// The variable table is inconsistent.
    #[error(transparent)]
    Table(#[from] TableError),
    /// A unit is not in [`crate::fmi::units`].
    #[error("unit {unit:?} of {variable} is not known to locogear::fmi::units")]
    UnknownUnit {
        /// The unit.
        unit: String,
        /// The variable using it.
        variable: String,
    },
    /// The XML serialiser failed.
    #[error("XML serialisation failed: {0}")]
    Xml(String),
}

fn unit_definitions(vars: &[ResolvedVariable]) -> Result<UnitDefinitions, DescriptionError> {
    let mut units = BTreeMap::new();
    // Display units per unit, each once, in name order.
    let mut displays: BTreeMap<String, BTreeMap<String, f64>> = BTreeMap::new();
    for r in vars {
        if let (Some(u), Some(d)) = (&r.var.unit, &r.var.display_unit) {
            // Checked by `variables::resolve`.
            if let Some(f) = super::units::display_factor(u, d) {
                displays.entry(u.clone()).or_default().insert(d.clone(), f);
            }
        }
    }
    for r in vars {
        let Some(u) = &r.var.unit else { continue };
        let b = base_unit(u).ok_or_else(|| DescriptionError::UnknownUnit {
            unit: u.clone(),
            variable: r.var.name.clone(),
        })?;
        let nz = |e: i32| (e != 0).then_some(e);
        units.insert(
            u.clone(),
            BaseUnitXml {
                kg: nz(b.kg),
                m: nz(b.m),
                s: nz(b.s),
                a: nz(b.a),
                k: nz(b.k),
                mol: nz(b.mol),
                cd: nz(b.cd),
                rad: nz(b.rad),
                factor: (b.factor != 1.0).then(|| xs_double_text(b.factor)),
            },
        );
    }
    Ok(UnitDefinitions {
        units: units
            .into_iter()
            .map(|(name, base)| Unit {
                display: displays
                    .get(&name)
                    .map(|d| {
                        d.iter()
                            .map(|(n, f)| DisplayUnitXml {
                                name: n.clone(),
                                factor: xs_double_text(*f),
                            })
                            .collect()
                    })
                    .unwrap_or_default(),
                name,
                base,
            })
            .collect(),
    })
}

fn scalar_variable(r: &ResolvedVariable) -> ScalarVariable {
    let v = &r.var;
    let start = r.start.as_ref().map(|s| s.to_xml_text());
    let value = match v.class.var_type {
        VarType::Real => TypeXml::Real(RealXml {
            unit: v.unit.clone(),
            display_unit: v.display_unit.clone(),
            min: v.range.min.map(xs_double_text),
            max: v.range.max.map(xs_double_text),
            start,
        }),
        VarType::Enumeration => TypeXml::Enumeration(EnumerationVarXml {
            // An Enumeration has its type (checked by `variables::resolve`).
            declared_type: v.declared_type.map_or("", |t| t.name),
            min: v.range.min.map(|x| (x as i64).to_string()),
            max: v.range.max.map(|x| (x as i64).to_string()),
            start,
        }),
        VarType::Integer => TypeXml::Integer(IntegerXml {
            // Integer limits are whole numbers (checked by `variables::resolve`).
            min: v.range.min.map(|x| (x as i64).to_string()),
            max: v.range.max.map(|x| (x as i64).to_string()),
            start,
        }),
        VarType::Boolean => TypeXml::Boolean(StartOnly { start }),
        VarType::String => TypeXml::String(StartOnly { start }),
    };
    ScalarVariable {
        name: v.name.clone(),
        vr: v.vr,
        description: v.description.clone(),
        causality: v.class.causality.name(),
        variability: v.class.variability.name(),
        initial: v.class.initial.map(|i| i.name()),
        value,
    }
}

/// The Enumeration types the variables declare, each once, in name order.
fn type_definitions(vars: &[ResolvedVariable]) -> TypeDefinitions {
    let mut types = BTreeMap::new();
    for t in vars.iter().filter_map(|r| r.var.declared_type) {
        types.insert(t.name, t);
    }
    TypeDefinitions {
        types: types
            .into_values()
            .map(|t| SimpleTypeXml {
                name: t.name,
                description: t.description,
                enumeration: EnumerationXml {
                    items: t
                        .items
                        .iter()
                        .map(|i| ItemXml {
                            name: i.name,
                            value: i.value,
                            description: i.description,
                        })
                        .collect(),
                },
            })
            .collect(),
    }
}

/// 1-based ModelVariables indices of `deps`, space separated (None: attribute omitted).
fn dependency_indices(vars: &[ResolvedVariable], deps: &Dependencies) -> Option<String> {
    let Dependencies::Only(names) = deps else {
        return None;
    };
    let mut idx: Vec<usize> = names
        .iter()
        .filter_map(|n| vars.iter().position(|r| &r.var.name == n))
        .map(|i| i + 1)
        .collect();
    idx.sort_unstable();
    Some(
        idx.iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(" "),
    )
}

fn model_structure(vars: &[ResolvedVariable]) -> ModelStructure {
    let pick = |keep: &dyn Fn(&ResolvedVariable) -> bool, initial: bool| {
        let unknowns: Vec<UnknownXml> = vars
            .iter()
            .enumerate()
            .filter(|(_, r)| keep(r))
            .map(|(i, r)| {
                let dependencies = dependency_indices(
                    vars,
                    if initial {
                        &r.var.initial_dependencies
                    } else {
                        &r.var.output_dependencies
                    },
                );
                let dependencies_kind = dependencies.as_ref().map(|d| {
                    d.split_whitespace()
                        .map(|_| "dependent")
                        .collect::<Vec<_>>()
                        .join(" ")
                });
                UnknownXml {
                    index: i + 1,
                    dependencies,
                    dependencies_kind,
                }
            })
            .collect();
        (!unknowns.is_empty()).then_some(Unknowns { unknowns })
    };
    ModelStructure {
        outputs: pick(
            &|r| r.var.class.causality == super::Causality::Output,
            false,
        ),
        initial_unknowns: pick(&|r| r.var.is_initial_unknown(), true),
    }
}

/// The modelDescription.xml of model `M`.
pub fn model_description<M: FmuModel>() -> Result<String, DescriptionError> {
    let vars = resolve::<M>()?;
    let info = M::info();
    let root = Root {
        fmi_version: "2.0",
        model_name: info.name,
        guid: guid::<M>(),
        description: info.description,
        version: info.version,
        license: "MIT",
        generation_tool: format!("locogear {}", env!("CARGO_PKG_VERSION")),
        naming: "structured",
        event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: M::MODEL_IDENTIFIER,
            variable_step: true,
            interpolate_inputs: M::CAN_INTERPOLATE_INPUTS,
            max_output_derivative_order: M::MAX_OUTPUT_DERIVATIVE_ORDER,
            asynchronous: false,
            once_per_process: false,
            no_memory_functions: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: false,
        },
        units: unit_definitions(&vars)?,
        types: type_definitions(&vars),
        log_categories: LogCategories {
            categories: Category::ALL
                .iter()
                .map(|c| CategoryXml {
                    name: c.name(),
                    description: c.description(),
                })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start: xs_double_text(info.start_time_s),
            stop: xs_double_text(info.stop_time_s),
            step: xs_double_text(info.step_size_s),
        },
        variables: ModelVariables {
            variables: vars.iter().map(scalar_variable).collect(),
        },
        structure: model_structure(&vars),
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    root.serialize(ser)
        .map_err(|e| DescriptionError::Xml(e.to_string()))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}
