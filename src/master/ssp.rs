//! SSP 1.0 system structure (SystemStructure.ssd) reading and writing, and `.ssp` packages
//! (a zip with SystemStructure.ssd and the FMUs under resources/), after the Modelica
//! Association's "System Structure and Parameterization" standard 1.0.
//!
//! Supported: one flat system of FMU components; component and system connectors with an
//! optional type (ssc:Real with unit, Integer, Boolean, String); connections between component
//! connectors; parameter bindings with inline `ssv:ParameterSet` values or an `.ssv` file in the
//! package (Real, Integer, Boolean, String). Names in a component's binding are that component's
//! variable names (after an optional `prefix`); names in the system's binding are
//! `component.variable`. Nested systems, signal dictionaries and parameter mappings are refused
//! or ignored with a clear error where they would change the meaning.
//!
//! fmpy's `simulate_ssp` reads the same files (it validates them against the SSP schema, which
//! this writer follows). Note that fmpy ignores the parameter bindings and needs every input
//! connector listed in the SSD to be connected.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use quick_xml::XmlVersion;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

use super::archive::{self, ArchiveError, UnpackBudget};
use super::imported_fmu::{Fmu, FmuError};
use super::model_description::UnitDefinition;
use super::system::{MasterError, System, VarRef};
use super::units::{self, DeclaredUnit};
use crate::fmi2_schema::{Value, VarType};

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// MIME type of an FMU component (the SSP default).
pub const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";

/// Why an SSD or SSP could not be read, written or turned into a [`System`].
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// Not well-formed XML.
    #[error("{file}: not well-formed XML: {message}")]
    Xml {
        /// File.
        file: String,
        /// Parser message.
        message: String,
    },
    /// A required element or attribute is missing or has a bad value.
    #[error("{file}: {what}")]
    Invalid {
        /// File.
        file: String,
        /// What is wrong (names the element, attribute and value).
        what: String,
    },
    /// A construct this reader does not support.
    #[error("{file}: {what} is not supported")]
    Unsupported {
        /// File.
        file: String,
        /// The construct.
        what: String,
    },
    /// The package could not be unpacked.
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    /// A file could not be read or written.
    #[error("cannot read or write {path}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
    /// An FMU of the system could not be loaded (the source names the FMU and why).
    #[error("component {component:?}")]
    Fmu {
        /// Component name.
        component: String,
        /// Why.
        source: Box<FmuError>,
    },
    /// The system could not be assembled (unknown variable, bad connection...).
    #[error(transparent)]
    Master(#[from] MasterError),
    /// A connection of the SSD could not be made (missing component, dangling connector,
    /// incompatible units...).
    #[error("{file}: connection {connection}")]
    Connection {
        /// File.
        file: String,
        /// `startElement.startConnector -> endElement.endConnector`.
        connection: String,
        /// Why.
        source: Box<MasterError>,
    },
    /// A parameter binding names a variable the component does not have, or gives a value of the
    /// wrong type or unit.
    #[error("{file}: parameter binding of {element}: parameter {parameter:?}: {why}")]
    Binding {
        /// File.
        file: String,
        /// `component "name"` or `the system "name"`.
        element: String,
        /// The parameter's name as written.
        parameter: String,
        /// Why.
        why: String,
    },
    /// A component's connector names no variable of its FMU.
    #[error(
        "{file}: component {component:?} declares the connector {connector:?}, which is no \
         variable of its FMU {source_file}"
    )]
    Connector {
        /// File.
        file: String,
        /// Component.
        component: String,
        /// Connector.
        connector: String,
        /// The component's FMU.
        source_file: String,
    },
}

/// Type of a connector, when given.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectorType {
    /// Base type.
    pub var_type: VarType,
    /// Unit (Real only).
    pub unit: Option<String>,
}

/// `ssd:Connector`.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    /// Name (the FMU variable name for a component connector).
    pub name: String,
    /// kind: input, output, parameter, calculatedParameter, inout.
    pub kind: String,
    /// Optional type.
    pub connector_type: Option<ConnectorType>,
}

/// One parameter value of an `ssv:ParameterSet`.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Name, relative to the element of the binding.
    pub name: String,
    /// Value.
    pub value: Value,
    /// Unit (Real only).
    pub unit: Option<String>,
}

/// `ssd:ParameterBinding`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParameterBinding {
    /// `.ssv` file in the package, if the values are not inline.
    pub source: Option<String>,
    /// Prefix stripped from the parameter names, if given.
    pub prefix: Option<String>,
    /// The values (inline, or read from `source` by [`SspPackage::open`]).
    pub parameters: Vec<Parameter>,
}

/// `ssd:Component`.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Instance name.
    pub name: String,
    /// The FMU, relative to the package root (e.g. `resources/GearTransmission.fmu`).
    pub source: String,
    /// MIME type; `None` means the default, an FMU.
    pub component_type: Option<String>,
    /// Connectors.
    pub connectors: Vec<Connector>,
    /// Parameter bindings (names are the component's variable names).
    pub parameter_bindings: Vec<ParameterBinding>,
}

/// `ssd:Connection` (an absent element means the enclosing system).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Connection {
    /// startElement
    pub start_element: Option<String>,
    /// startConnector
    pub start_connector: String,
    /// endElement
    pub end_element: Option<String>,
    /// endConnector
    pub end_connector: String,
}

/// `ssd:System` (flat).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SspSystem {
    /// Name.
    pub name: String,
    /// The system's own connectors.
    pub connectors: Vec<Connector>,
    /// Parameter bindings (names are `component.variable`).
    pub parameter_bindings: Vec<ParameterBinding>,
    /// Components in file order (the Gauss–Seidel order of the master).
    pub components: Vec<Component>,
    /// Connections.
    pub connections: Vec<Connection>,
}

/// `ssd:SystemStructureDescription`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SystemStructure {
    /// name
    pub name: String,
    /// version (written as "1.0")
    pub version: String,
    /// The system.
    pub system: SspSystem,
    /// DefaultExperiment startTime, s.
    pub start_time_s: Option<f64>,
    /// DefaultExperiment stopTime, s.
    pub stop_time_s: Option<f64>,
    /// `ssd:Units`: the units the connectors and parameters may use, with their SI BaseUnit.
    pub units: Vec<UnitDefinition>,
}

type Attrs = std::collections::HashMap<String, String>;

fn attrs_of(e: &BytesStart<'_>, file: &str) -> Result<Attrs, SspError> {
    let xml_err = |message: String| SspError::Xml {
        file: file.to_string(),
        message,
    };
    let mut map = Attrs::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|err| xml_err(err.to_string()))?;
        let value = attr
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|err| xml_err(err.to_string()))?;
        map.insert(
            attr.key.local_name().as_ref().to_string(),
            value.into_owned(),
        );
    }
    Ok(map)
}

/// Which list the next connector or binding belongs to.
#[derive(Clone, Copy, PartialEq)]
enum Owner {
    System,
    Component,
}

struct SsdReader<'a> {
    file: &'a str,
    stack: Vec<String>,
    ssd: SystemStructure,
    owner: Owner,
    in_system: bool,
    parameter: Option<String>,
}

impl SsdReader<'_> {
    fn invalid(&self, what: String) -> SspError {
        SspError::Invalid {
            file: self.file.to_string(),
            what,
        }
    }

    fn required(&self, attrs: &Attrs, element: &str, name: &str) -> Result<String, SspError> {
        attrs
            .get(name)
            .cloned()
            .ok_or_else(|| self.invalid(format!("{element} lacks the required attribute {name}")))
    }

    fn bindings(&mut self) -> &mut Vec<ParameterBinding> {
        match (self.owner, self.ssd.system.components.last_mut()) {
            (Owner::Component, Some(c)) => &mut c.parameter_bindings,
            _ => &mut self.ssd.system.parameter_bindings,
        }
    }

    fn connectors(&mut self) -> &mut Vec<Connector> {
        match (self.owner, self.ssd.system.components.last_mut()) {
            (Owner::Component, Some(c)) => &mut c.connectors,
            _ => &mut self.ssd.system.connectors,
        }
    }

    fn element(&mut self, name: &str, attrs: Attrs) -> Result<(), SspError> {
        let parent = self.stack.last().map(String::as_str).unwrap_or("");
        match (parent, name) {
            ("", "SystemStructureDescription") => {
                self.ssd.name = self.required(&attrs, name, "name")?;
                self.ssd.version = attrs.get("version").cloned().unwrap_or_default();
            }
            ("", "ParameterSet") => {}
            ("", other) => {
                return Err(self.invalid(format!("unexpected root element {other}")));
            }
            ("SystemStructureDescription", "System") => {
                self.ssd.system.name = self.required(&attrs, name, "name")?;
                self.in_system = true;
                self.owner = Owner::System;
            }
            ("Elements", "System") => {
                return Err(SspError::Unsupported {
                    file: self.file.to_string(),
                    what: "a nested ssd:System".into(),
                });
            }
            ("Elements", "Component") => {
                let component = Component {
                    name: self.required(&attrs, name, "name")?,
                    source: self.required(&attrs, name, "source")?,
                    component_type: attrs.get("type").cloned(),
                    connectors: Vec::new(),
                    parameter_bindings: Vec::new(),
                };
                self.ssd.system.components.push(component);
                self.owner = Owner::Component;
            }
            ("Connectors", "Connector") => {
                let connector = Connector {
                    name: self.required(&attrs, name, "name")?,
                    kind: self.required(&attrs, name, "kind")?,
                    connector_type: None,
                };
                self.connectors().push(connector);
            }
            ("Connector", type_name) => {
                if let Some(var_type) = type_from_name(type_name)
                    && let Some(connector) = self.connectors().last_mut()
                {
                    connector.connector_type = Some(ConnectorType {
                        var_type,
                        unit: attrs.get("unit").cloned(),
                    });
                }
            }
            ("ParameterBindings", "ParameterBinding") => {
                let binding = ParameterBinding {
                    source: attrs.get("source").cloned(),
                    prefix: attrs.get("prefix").cloned(),
                    parameters: Vec::new(),
                };
                self.bindings().push(binding);
            }
            ("ParameterBinding", "ParameterMapping") => {
                return Err(SspError::Unsupported {
                    file: self.file.to_string(),
                    what: "ssd:ParameterMapping".into(),
                });
            }
            ("Parameters", "Parameter") => {
                self.parameter = Some(self.required(&attrs, name, "name")?);
            }
            ("Parameter", type_name) => self.parameter_value(type_name, &attrs)?,
            ("Connections", "Connection") => {
                let connection = Connection {
                    start_element: attrs.get("startElement").cloned(),
                    start_connector: self.required(&attrs, name, "startConnector")?,
                    end_element: attrs.get("endElement").cloned(),
                    end_connector: self.required(&attrs, name, "endConnector")?,
                };
                self.ssd.system.connections.push(connection);
            }
            ("Units", "Unit") => {
                let unit = UnitDefinition {
                    name: self.required(&attrs, "ssc:Unit", "name")?,
                    base_unit: None,
                    display_units: Vec::new(),
                };
                self.ssd.units.push(unit);
            }
            ("Unit", "BaseUnit") => {
                let base =
                    units::base_unit_from(|k| attrs.get(k).map(String::as_str)).map_err(|why| {
                        let unit = self.ssd.units.last().map_or("", |u| u.name.as_str());
                        self.invalid(format!("ssc:Unit {unit:?}: {why}"))
                    })?;
                if let Some(unit) = self.ssd.units.last_mut() {
                    unit.base_unit = Some(base);
                }
            }
            ("SystemStructureDescription", "DefaultExperiment") => {
                self.ssd.start_time_s = self.number(&attrs, "startTime")?;
                self.ssd.stop_time_s = self.number(&attrs, "stopTime")?;
            }
            _ => {}
        }
        Ok(())
    }

    fn number(&self, attrs: &Attrs, name: &str) -> Result<Option<f64>, SspError> {
        attrs
            .get(name)
            .map(|t| {
                t.trim().parse().map_err(|_| {
                    self.invalid(format!("DefaultExperiment {name} = {t:?}: not a number"))
                })
            })
            .transpose()
    }

    fn parameter_value(&mut self, type_name: &str, attrs: &Attrs) -> Result<(), SspError> {
        let Some(param) = self.parameter.take() else {
            return Ok(());
        };
        let Some(var_type) = type_from_name(type_name) else {
            return Err(SspError::Unsupported {
                file: self.file.to_string(),
                what: format!("parameter {param:?} of type ssv:{type_name}"),
            });
        };
        let text = self.required(
            attrs,
            &format!("ssv:{type_name} of parameter {param:?}"),
            "value",
        )?;
        let value = Value::parse(var_type, &text).ok_or_else(|| {
            self.invalid(format!(
                "parameter {param:?}: value {text:?} is not a valid {var_type}"
            ))
        })?;
        let parameter = Parameter {
            name: param,
            value,
            unit: attrs.get("unit").cloned(),
        };
        match self.bindings().last_mut() {
            Some(binding) => binding.parameters.push(parameter),
            // A standalone .ssv file: collect into a system-level binding.
            None => self.ssd.system.parameter_bindings.push(ParameterBinding {
                parameters: vec![parameter],
                ..ParameterBinding::default()
            }),
        }
        Ok(())
    }

    fn end(&mut self, name: &str) {
        if name == "Component" {
            self.owner = Owner::System;
        }
    }
}

fn type_from_name(name: &str) -> Option<VarType> {
    match name {
        "Real" => Some(VarType::Real),
        "Integer" => Some(VarType::Integer),
        "Boolean" => Some(VarType::Boolean),
        "String" => Some(VarType::String),
        _ => None,
    }
}

fn parse_xml(xml: &str, file: &str) -> Result<SystemStructure, SspError> {
    let mut reader = SsdReader {
        file,
        stack: Vec::new(),
        ssd: SystemStructure::default(),
        owner: Owner::System,
        in_system: false,
        parameter: None,
    };
    let mut xml_reader = quick_xml::Reader::from_str(xml);
    loop {
        let event = xml_reader.read_event().map_err(|e| SspError::Xml {
            file: file.to_string(),
            message: e.to_string(),
        })?;
        match event {
            Event::Start(e) => {
                let name = e.local_name().as_ref().to_string();
                reader.element(&name, attrs_of(&e, file)?)?;
                reader.stack.push(name);
            }
            Event::Empty(e) => {
                let name = e.local_name().as_ref().to_string();
                reader.element(&name, attrs_of(&e, file)?)?;
                reader.end(&name);
            }
            Event::End(e) => {
                reader.stack.pop();
                reader.end(e.local_name().as_ref());
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(reader.ssd)
}

/// Parse the text of a SystemStructure.ssd.
pub fn read_ssd(xml: &str) -> Result<SystemStructure, SspError> {
    let ssd = parse_xml(xml, "SystemStructure.ssd")?;
    if ssd.system.name.is_empty() {
        return Err(SspError::Invalid {
            file: "SystemStructure.ssd".into(),
            what: "no ssd:System element".into(),
        });
    }
    Ok(ssd)
}

/// Parse the parameters of a standalone `.ssv` file (`ssv:ParameterSet`).
pub(crate) fn read_ssv(xml: &str, file: &str) -> Result<Vec<Parameter>, SspError> {
    let ssd = parse_xml(xml, file)?;
    Ok(ssd
        .system
        .parameter_bindings
        .into_iter()
        .flat_map(|b| b.parameters)
        .collect())
}

struct XmlOut {
    writer: quick_xml::Writer<Vec<u8>>,
}

impl XmlOut {
    fn start(&mut self, name: &str, attrs: &[(&str, &str)], empty: bool) {
        let mut e = BytesStart::new(name);
        for (k, v) in attrs {
            e.push_attribute((*k, *v));
        }
        let event = if empty {
            Event::Empty(e)
        } else {
            Event::Start(e)
        };
        // Writing into a Vec cannot fail.
        let _ = self.writer.write_event(event);
    }

    fn end(&mut self, name: &str) {
        let _ = self.writer.write_event(Event::End(BytesEnd::new(name)));
    }

    fn connectors(&mut self, connectors: &[Connector]) {
        if connectors.is_empty() {
            return;
        }
        self.start("ssd:Connectors", &[], false);
        for c in connectors {
            let attrs = [("name", c.name.as_str()), ("kind", c.kind.as_str())];
            match &c.connector_type {
                None => self.start("ssd:Connector", &attrs, true),
                Some(t) => {
                    self.start("ssd:Connector", &attrs, false);
                    let name = format!("ssc:{}", t.var_type);
                    match &t.unit {
                        Some(unit) if t.var_type == VarType::Real => {
                            self.start(&name, &[("unit", unit)], true)
                        }
                        _ => self.start(&name, &[], true),
                    }
                    self.end("ssd:Connector");
                }
            }
        }
        self.end("ssd:Connectors");
    }

    fn bindings(&mut self, bindings: &[ParameterBinding], set_name: &str) {
        if bindings.is_empty() {
            return;
        }
        self.start("ssd:ParameterBindings", &[], false);
        for b in bindings {
            let mut attrs = Vec::new();
            if let Some(prefix) = &b.prefix {
                attrs.push(("prefix", prefix.as_str()));
            }
            if let Some(source) = &b.source {
                attrs.push(("source", source.as_str()));
                self.start("ssd:ParameterBinding", &attrs, true);
                continue;
            }
            self.start("ssd:ParameterBinding", &attrs, false);
            self.start("ssd:ParameterValues", &[], false);
            self.start(
                "ssv:ParameterSet",
                &[("version", "1.0"), ("name", set_name)],
                false,
            );
            self.start("ssv:Parameters", &[], false);
            for p in &b.parameters {
                self.start("ssv:Parameter", &[("name", p.name.as_str())], false);
                let value = p.value.to_xml_text();
                let mut attrs = vec![("value", value.as_str())];
                if let (Some(unit), Value::Real(_)) = (&p.unit, &p.value) {
                    attrs.push(("unit", unit.as_str()));
                }
                self.start(&format!("ssv:{}", p.value.var_type()), &attrs, true);
                self.end("ssv:Parameter");
            }
            self.end("ssv:Parameters");
            self.end("ssv:ParameterSet");
            self.end("ssd:ParameterValues");
            self.end("ssd:ParameterBinding");
        }
        self.end("ssd:ParameterBindings");
    }
}

/// Write a SystemStructure.ssd (SSP 1.0 schema element order) for `ssd`.
pub(crate) fn write_ssd(ssd: &SystemStructure) -> String {
    let mut out = XmlOut {
        writer: quick_xml::Writer::new_with_indent(Vec::new(), b' ', 2),
    };
    let _ = out
        .writer
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    out.start(
        "ssd:SystemStructureDescription",
        &[
            ("xmlns:ssc", NS_SSC),
            ("xmlns:ssd", NS_SSD),
            ("xmlns:ssv", NS_SSV),
            ("version", "1.0"),
            ("name", ssd.name.as_str()),
        ],
        false,
    );
    let system = &ssd.system;
    out.start("ssd:System", &[("name", system.name.as_str())], false);
    out.connectors(&system.connectors);
    out.bindings(&system.parameter_bindings, &system.name);
    if !system.components.is_empty() {
        out.start("ssd:Elements", &[], false);
        for c in &system.components {
            let kind = c.component_type.as_deref().unwrap_or(FMU_TYPE);
            let attrs = [
                ("name", c.name.as_str()),
                ("type", kind),
                ("source", c.source.as_str()),
            ];
            out.start("ssd:Component", &attrs, false);
            out.connectors(&c.connectors);
            out.bindings(&c.parameter_bindings, &c.name);
            out.end("ssd:Component");
        }
        out.end("ssd:Elements");
    }
    if !system.connections.is_empty() {
        out.start("ssd:Connections", &[], false);
        for c in &system.connections {
            let mut attrs = Vec::new();
            if let Some(e) = &c.start_element {
                attrs.push(("startElement", e.as_str()));
            }
            attrs.push(("startConnector", c.start_connector.as_str()));
            if let Some(e) = &c.end_element {
                attrs.push(("endElement", e.as_str()));
            }
            attrs.push(("endConnector", c.end_connector.as_str()));
            out.start("ssd:Connection", &attrs, true);
        }
        out.end("ssd:Connections");
    }
    out.end("ssd:System");
    if !ssd.units.is_empty() {
        out.start("ssd:Units", &[], false);
        for unit in &ssd.units {
            out.start("ssc:Unit", &[("name", unit.name.as_str())], false);
            let base = unit
                .base_unit
                .unwrap_or(super::model_description::BaseUnit {
                    exponents: [0; 8],
                    factor: 1.0,
                    offset: 0.0,
                });
            let texts: Vec<(&str, String)> = units::BASE_UNIT_NAMES
                .iter()
                .zip(base.exponents)
                .filter(|(_, e)| *e != 0)
                .map(|(n, e)| (*n, e.to_string()))
                .chain(
                    (base.factor != 1.0)
                        .then(|| ("factor", Value::Real(base.factor).to_xml_text())),
                )
                .chain(
                    (base.offset != 0.0)
                        .then(|| ("offset", Value::Real(base.offset).to_xml_text())),
                )
                .collect();
            let attrs: Vec<(&str, &str)> = texts.iter().map(|(k, v)| (*k, v.as_str())).collect();
            out.start("ssc:BaseUnit", &attrs, true);
            out.end("ssc:Unit");
        }
        out.end("ssd:Units");
    }
    let (start, stop) = (
        ssd.start_time_s.map(|v| Value::Real(v).to_xml_text()),
        ssd.stop_time_s.map(|v| Value::Real(v).to_xml_text()),
    );
    if start.is_some() || stop.is_some() {
        let mut attrs = Vec::new();
        if let Some(s) = &start {
            attrs.push(("startTime", s.as_str()));
        }
        if let Some(s) = &stop {
            attrs.push(("stopTime", s.as_str()));
        }
        out.start("ssd:DefaultExperiment", &attrs, true);
    }
    out.end("ssd:SystemStructureDescription");
    let mut text = String::from_utf8_lossy(&out.writer.into_inner()).into_owned();
    text.push('\n');
    text
}

/// Write an `.ssp` package: SystemStructure.ssd plus each `(name inside the package, file)`
/// (e.g. `("resources/GearTransmission.fmu", path)`), deflate-compressed.
pub fn write_ssp(
    path: &Path,
    ssd: &SystemStructure,
    files: &[(&str, &Path)],
) -> Result<(), SspError> {
    let io_err = |p: &Path| {
        let p = p.to_path_buf();
        move |source| SspError::Io { path: p, source }
    };
    let zip_err = |e: zip::result::ZipError| SspError::Io {
        path: path.to_path_buf(),
        source: std::io::Error::other(e),
    };
    let file = std::fs::File::create(path).map_err(io_err(path))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("SystemStructure.ssd", options)
        .map_err(zip_err)?;
    zip.write_all(write_ssd(ssd).as_bytes())
        .map_err(io_err(path))?;
    for (name, source) in files {
        let bytes = std::fs::read(source).map_err(io_err(source))?;
        zip.start_file(*name, options).map_err(zip_err)?;
        zip.write_all(&bytes).map_err(io_err(path))?;
    }
    zip.finish().map_err(zip_err)?;
    Ok(())
}

/// An unpacked `.ssp`: its system structure and the folder holding its resources.
#[derive(Debug)]
pub struct SspPackage {
    /// The system structure (external `.ssv` bindings already read).
    pub ssd: SystemStructure,
    dir: tempfile::TempDir,
    source: PathBuf,
    budget: UnpackBudget,
}

/// Checks a package-relative reference (component source, .ssv source): no URI scheme, no
/// absolute path, no `..`; returns it normalised to its plain components, so that
/// `resources/./x.fmu`, `./resources/x.fmu` and `resources//x.fmu` are the same file.
fn package_path(package: &Path, reference: &str) -> Result<PathBuf, SspError> {
    let bad = |why: &str| SspError::Invalid {
        file: package.display().to_string(),
        what: format!("reference {reference:?} {why}"),
    };
    if reference.contains("://") || reference.starts_with("file:") {
        return Err(bad(
            "is a URI; only paths relative to the package are supported",
        ));
    }
    let relative = Path::new(reference);
    if relative.is_absolute() {
        return Err(bad("is absolute"));
    }
    if relative
        .components()
        .any(|c| matches!(c, std::path::Component::ParentDir))
    {
        return Err(bad("leaves the package ('..')"));
    }
    let normal: PathBuf = relative
        .components()
        .filter(|c| matches!(c, std::path::Component::Normal(_)))
        .collect();
    if normal.as_os_str().is_empty() {
        return Err(bad("names no file"));
    }
    Ok(normal)
}

impl SspPackage {
    /// Unpack `path` (safely, as an FMU is) and read its SystemStructure.ssd, with the default
    /// unpack budget.
    pub fn open(path: &Path) -> Result<Self, SspError> {
        Self::open_with(path, &UnpackBudget::default())
    }

    /// As [`SspPackage::open`], counting the package and, later, every FMU that
    /// [`SspPackage::load_system`] unpacks against `budget`.
    pub fn open_with(path: &Path, budget: &UnpackBudget) -> Result<Self, SspError> {
        let dir = archive::unpack_with(path, path, budget)?;
        let ssd_path = dir.path().join("SystemStructure.ssd");
        let xml = std::fs::read_to_string(&ssd_path).map_err(|source| SspError::Io {
            path: ssd_path.clone(),
            source,
        })?;
        let mut ssd = read_ssd(&xml)?;
        let system = &mut ssd.system;
        let bindings = system.parameter_bindings.iter_mut().chain(
            system
                .components
                .iter_mut()
                .flat_map(|c| c.parameter_bindings.iter_mut()),
        );
        for binding in bindings {
            if let Some(source) = &binding.source {
                let file = dir.path().join(package_path(path, source)?);
                let xml = std::fs::read_to_string(&file).map_err(|source| SspError::Io {
                    path: file.clone(),
                    source,
                })?;
                binding.parameters.extend(read_ssv(&xml, source)?);
            }
        }
        Ok(Self {
            ssd,
            dir,
            source: path.to_path_buf(),
            budget: budget.clone(),
        })
    }

    /// The folder the package was unpacked into.
    pub fn unpacked_dir(&self) -> &Path {
        self.dir.path()
    }

    /// Load every component's FMU (each distinct file once, after normalising its `source`) and
    /// build the [`System`]: components in file order,
    /// connections, and the parameter bindings as start values (system-level bindings after
    /// component-level ones, so they win, as SSP orders them).
    pub fn load_system(&self) -> Result<System, SspError> {
        let file = self.source.display().to_string();
        let mut system = System::new();
        let mut loaded: Vec<(PathBuf, Fmu)> = Vec::new();
        let mut fmus: Vec<Fmu> = Vec::new();
        for component in &self.ssd.system.components {
            if let Some(kind) = &component.component_type
                && kind != FMU_TYPE
            {
                return Err(SspError::Unsupported {
                    file: file.clone(),
                    what: format!("component {:?} of type {kind:?}", component.name),
                });
            }
            let relative = package_path(&self.source, &component.source)?;
            let existing = loaded.iter().find(|(s, _)| *s == relative);
            let fmu = match existing {
                Some((_, fmu)) => fmu.clone(),
                None => {
                    let shown = self.source.join(&relative);
                    let fmu = Fmu::load_in(&self.dir.path().join(&relative), &shown, &self.budget)
                        .map_err(|source| SspError::Fmu {
                            component: component.name.clone(),
                            source: Box::new(source),
                        })?;
                    loaded.push((relative, fmu.clone()));
                    fmu
                }
            };
            if let Some(c) = component
                .connectors
                .iter()
                .find(|c| fmu.model_description().variable(&c.name).is_none())
            {
                return Err(SspError::Connector {
                    file: file.clone(),
                    component: component.name.clone(),
                    connector: c.name.clone(),
                    source_file: component.source.clone(),
                });
            }
            system.add_component(&component.name, &fmu)?;
            fmus.push(fmu);
        }
        for c in &self.ssd.system.connections {
            let shown = format!(
                "{}.{} -> {}.{}",
                c.start_element.as_deref().unwrap_or("<system>"),
                c.start_connector,
                c.end_element.as_deref().unwrap_or("<system>"),
                c.end_connector
            );
            let (Some(from), Some(to)) = (&c.start_element, &c.end_element) else {
                return Err(SspError::Unsupported {
                    file: file.clone(),
                    what: format!("connection {shown} to the system's own connectors"),
                });
            };
            let from = VarRef::new(from.clone(), c.start_connector.clone());
            let to = VarRef::new(to.clone(), c.end_connector.clone());
            let connection_err = |source: MasterError| SspError::Connection {
                file: file.clone(),
                connection: shown.clone(),
                source: Box::new(source),
            };
            let from_unit = self.end_unit(&fmus, &from).map_err(connection_err)?;
            let to_unit = self.end_unit(&fmus, &to).map_err(connection_err)?;
            system
                .connect_in_units(from, to, from_unit, to_unit)
                .map_err(connection_err)?;
        }
        for (component, fmu) in self.ssd.system.components.iter().zip(&fmus) {
            for binding in &component.parameter_bindings {
                for p in &binding.parameters {
                    let name = strip_prefix(&p.name, binding.prefix.as_deref());
                    let var = VarRef::new(component.name.clone(), name);
                    let element = format!("component {:?}", component.name);
                    self.bind(&mut system, fmu, var, p, &element)?;
                }
            }
        }
        for binding in &self.ssd.system.parameter_bindings {
            for p in &binding.parameters {
                let element = format!("the system {:?}", self.ssd.system.name);
                let name = strip_prefix(&p.name, binding.prefix.as_deref());
                let var = split_system_name(&system, &name).ok_or_else(|| SspError::Binding {
                    file: file.clone(),
                    element: element.clone(),
                    parameter: p.name.clone(),
                    why: format!(
                        "does not start with a component name and '.' (components: {})",
                        system.component_names().join(", ")
                    ),
                })?;
                let fmu = &fmus[system
                    .component_names()
                    .iter()
                    .position(|n| *n == var.component)
                    .unwrap_or(0)];
                self.bind(&mut system, fmu, var, p, &element)?;
            }
        }
        Ok(system)
    }

    /// The unit of one end of a connection, when the FMU declares none and the SSD connector
    /// does (`None`: the FMU's own unit applies). A connector unit incompatible with the FMU's
    /// is refused.
    fn end_unit(&self, fmus: &[Fmu], var: &VarRef) -> Result<Option<DeclaredUnit>, MasterError> {
        let components = &self.ssd.system.components;
        let Some(i) = components.iter().position(|c| c.name == var.component) else {
            return Err(MasterError::UnknownComponent(var.component.clone()));
        };
        let md = fmus[i].model_description();
        let declared = md
            .variable(&var.variable)
            .ok_or_else(|| MasterError::UnknownVariable {
                component: var.component.clone(),
                variable: var.variable.clone(),
            })?;
        let definitions: [&[UnitDefinition]; 2] = [&md.unit_definitions, &self.ssd.units];
        let connector_unit = components[i]
            .connectors
            .iter()
            .find(|c| c.name == var.variable)
            .and_then(|c| c.connector_type.as_ref())
            .and_then(|t| t.unit.as_deref())
            .map(|u| DeclaredUnit::lookup(u, &definitions));
        let fmu_unit = declared
            .unit
            .as_deref()
            .map(|u| DeclaredUnit::lookup(u, &definitions));
        match (fmu_unit, connector_unit) {
            (Some(fmu_unit), Some(connector)) => {
                units::conversion(Some(&fmu_unit), Some(&connector)).map_err(|source| {
                    MasterError::Unit {
                        from: var.clone(),
                        to: VarRef::new(
                            var.component.clone(),
                            format!("<connector {}>", connector.name),
                        ),
                        source: Box::new(source),
                    }
                })?;
                Ok(Some(fmu_unit))
            }
            (fmu_unit, connector) => Ok(fmu_unit.or(connector)),
        }
    }

    /// One parameter of a binding as a start value: the variable must exist, the type fit
    /// (an SSV Integer is accepted for a Real), and a Real's unit be convertible to the FMU's.
    fn bind(
        &self,
        system: &mut System,
        fmu: &Fmu,
        var: VarRef,
        p: &Parameter,
        element: &str,
    ) -> Result<(), SspError> {
        let binding_err = |why: String| SspError::Binding {
            file: self.source.display().to_string(),
            element: element.to_string(),
            parameter: p.name.clone(),
            why,
        };
        let md = fmu.model_description();
        let Some(declared) = md.variable(&var.variable) else {
            return Err(binding_err(format!(
                "component {:?} has no variable {:?}",
                var.component, var.variable
            )));
        };
        let mut value = match (&p.value, declared.class.var_type) {
            (Value::Integer(i), VarType::Real) => Value::Real(f64::from(*i)),
            _ => p.value.clone(),
        };
        if let (Value::Real(x), Some(unit), Some(target)) =
            (&value, &p.unit, declared.unit.as_deref())
        {
            let definitions: [&[UnitDefinition]; 2] = [&md.unit_definitions, &self.ssd.units];
            let from = DeclaredUnit::lookup(unit, &definitions);
            let to = DeclaredUnit::lookup(target, &definitions);
            match units::conversion(Some(&from), Some(&to)) {
                Ok(None) => {}
                Ok(Some(c)) => value = Value::Real(c.apply(*x)),
                Err(e) => return Err(binding_err(e.to_string())),
            }
        }
        system
            .set_start(var, value)
            .map_err(|e| binding_err(e.to_string()))
    }
}

fn strip_prefix(name: &str, prefix: Option<&str>) -> String {
    match prefix {
        Some(prefix) => name.strip_prefix(prefix).unwrap_or(name).to_string(),
        None => name.to_string(),
    }
}

fn split_system_name(system: &System, name: &str) -> Option<VarRef> {
    system.component_names().into_iter().find_map(|component| {
        name.strip_prefix(component)
            .and_then(|rest| rest.strip_prefix('.'))
            .map(|variable| VarRef::new(component, variable))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand-written after the SSP 1.0 standard's examples, with namespace prefixes other tools use.
    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="loco">
  <ssd:System name="root" description="two drives">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding>
        <ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="crack">
            <ssv:Parameters>
              <ssv:Parameter name="drive1.crack.depth"><ssv:Real value="2.5e-3" unit="m"/></ssv:Parameter>
              <ssv:Parameter name="drive1.crack.tooth"><ssv:Integer value="3"/></ssv:Parameter>
            </ssv:Parameters>
          </ssv:ParameterSet>
        </ssd:ParameterValues>
      </ssd:ParameterBinding>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="track" source="resources/LocomotiveTrack.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="drive[1].motor_torque" kind="output"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="drive[1].gear_torque" kind="input"/>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="drive1" source="resources/GearTransmission.fmu">
        <ssd:Connectors>
          <ssd:Connector name="motor_torque" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="gear_torque" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding prefix="p.">
          <ssd:ParameterValues><ssv:ParameterSet version="1.0" name="d">
            <ssv:Parameters>
              <ssv:Parameter name="p.healthy"><ssv:Boolean value="false"/></ssv:Parameter>
              <ssv:Parameter name="p.label"><ssv:String value="front &amp; left"/></ssv:Parameter>
            </ssv:Parameters>
          </ssv:ParameterSet></ssd:ParameterValues>
        </ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="track" startConnector="drive[1].motor_torque" endElement="drive1" endConnector="motor_torque"/>
      <ssd:Connection startElement="drive1" startConnector="gear_torque" endElement="track" endConnector="drive[1].gear_torque"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5"/>
</ssd:SystemStructureDescription>"#;

    #[test]
    fn reads_a_hand_written_ssd() {
        let ssd = read_ssd(SSD).unwrap();
        assert_eq!(
            (ssd.name.as_str(), ssd.system.name.as_str()),
            ("loco", "root")
        );
        assert_eq!(ssd.stop_time_s, Some(0.5));
        let [track, drive] = &ssd.system.components[..] else {
            panic!()
        };
        assert_eq!(track.source, "resources/LocomotiveTrack.fmu");
        assert_eq!(track.connectors.len(), 2);
        let t = track.connectors[0].connector_type.as_ref().unwrap();
        assert_eq!(
            (t.var_type, t.unit.as_deref()),
            (VarType::Real, Some("N.m"))
        );
        assert_eq!(track.connectors[1].connector_type, None);
        assert_eq!(drive.component_type, None);
        let binding = &drive.parameter_bindings[0];
        assert_eq!(binding.prefix.as_deref(), Some("p."));
        assert_eq!(binding.parameters[0].value, Value::Boolean(false));
        assert_eq!(
            binding.parameters[1].value,
            Value::String("front & left".into())
        );
        let system_params = &ssd.system.parameter_bindings[0].parameters;
        assert_eq!(system_params[0].name, "drive1.crack.depth");
        assert_eq!(system_params[0].value, Value::Real(2.5e-3));
        assert_eq!(system_params[0].unit.as_deref(), Some("m"));
        assert_eq!(system_params[1].value, Value::Integer(3));
        assert_eq!(ssd.system.connections.len(), 2);
        assert_eq!(
            ssd.system.connections[1].end_connector,
            "drive[1].gear_torque"
        );
    }

    #[test]
    fn write_then_read_round_trips() {
        let ssd = read_ssd(SSD).unwrap();
        let text = write_ssd(&ssd);
        let mut back = read_ssd(&text).unwrap();
        // The writer states the default component type explicitly.
        assert_eq!(
            back.system.components[1].component_type.as_deref(),
            Some(FMU_TYPE)
        );
        back.system.components[1].component_type = None;
        assert_eq!(back, ssd);
    }

    #[test]
    fn refusals_are_clear() {
        let nested = SSD.replace(
            "<ssd:Elements>",
            "<ssd:Elements><ssd:System name=\"inner\"/>",
        );
        assert!(matches!(
            read_ssd(&nested),
            Err(SspError::Unsupported { .. })
        ));
        let bad = SSD.replace("value=\"3\"", "value=\"three\"");
        let msg = read_ssd(&bad).unwrap_err().to_string();
        assert!(
            msg.contains("drive1.crack.tooth") && msg.contains("three"),
            "{msg}"
        );
        let missing = SSD.replace("source=\"resources/GearTransmission.fmu\"", "");
        assert!(
            read_ssd(&missing)
                .unwrap_err()
                .to_string()
                .contains("source")
        );
        assert!(package_path(Path::new("x.ssp"), "../a.fmu").is_err());
        assert!(package_path(Path::new("x.ssp"), "/a.fmu").is_err());
        assert!(package_path(Path::new("x.ssp"), "http://h/a.fmu").is_err());
    }
}
