//! modelDescription.xml (FMI 2.0.4 §2.2), generated from the [`VariableTable`] with
//! serde-xml-rs, and its GUID.
//!
//! The structs below mirror the elements of the schema `fmi2ModelDescription.xsd` that this
//! FMU uses; attributes are fields renamed `@name`. They derive `Deserialize` too, so that a
//! test can parse the generated file back and compare it with the table.

use serde::{Deserialize, Serialize};

use super::variables::{Causality, LOG_CATEGORIES, UNITS, VarType, Variability, VariableTable};

/// `modelName` and `modelIdentifier` (INTERFACE.md).
pub const MODEL_IDENTIFIER: &str = "ShellBearing";
/// `DefaultExperiment/@stopTime` \[s\]: the paper's 20000 steps of Δt = 0.002 at ν = 500 Hz.
pub const DEFAULT_STOP_TIME: f64 = 0.08;
/// `DefaultExperiment/@stepSize` \[s\]: ten internal steps of the default Δt (4 µs each).
pub const DEFAULT_STEP_SIZE: f64 = 4e-5;

/// `<fmiModelDescription>`, the root.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    /// "2.0".
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// "ShellBearing".
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// The GUID, checked by fmi2Instantiate.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// What the model is.
    #[serde(rename = "@description")]
    pub description: String,
    /// This crate and its version.
    #[serde(rename = "@generationTool")]
    pub generation_tool: String,
    /// The crate version.
    #[serde(rename = "@version")]
    pub version: String,
    /// "structured": `shell[1].p[3]`.
    #[serde(rename = "@variableNamingConvention")]
    pub variable_naming_convention: String,
    /// `<CoSimulation>`.
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    /// `<UnitDefinitions>`.
    #[serde(rename = "UnitDefinitions")]
    pub unit_definitions: UnitDefinitions,
    /// `<LogCategories>`.
    #[serde(rename = "LogCategories")]
    pub log_categories: LogCategories,
    /// `<DefaultExperiment>`.
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: DefaultExperiment,
    /// `<ModelVariables>`.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// `<ModelStructure>`.
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>` and its capability flags (FMI 2.0.4 §4.3.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    /// The shared library's name without extension.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// false.
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: String,
    /// true: fmi2DoStep takes any positive step.
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: String,
    /// false: inputs are held over a step.
    #[serde(rename = "@canInterpolateInputs")]
    pub can_interpolate_inputs: String,
    /// 0: fmi2GetRealOutputDerivatives is not provided.
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: String,
    /// false: steps are synchronous.
    #[serde(rename = "@canRunAsynchronuously")]
    pub can_run_asynchronuously: String,
    /// false: any number of instances.
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: String,
    /// true: the host's memory functions are never called.
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    pub can_not_use_memory_management_functions: String,
    /// true.
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub can_get_and_set_fmu_state: String,
    /// true.
    #[serde(rename = "@canSerializeFMUstate")]
    pub can_serialize_fmu_state: String,
    /// false: fmi2GetDirectionalDerivative returns fmi2Error.
    #[serde(rename = "@providesDirectionalDerivative")]
    pub provides_directional_derivative: String,
}

/// `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    /// One `<Unit>` per unit used.
    #[serde(rename = "Unit")]
    pub units: Vec<Unit>,
}

/// `<Unit name="…"><BaseUnit …/></Unit>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    /// The name used in `unit` attributes.
    #[serde(rename = "@name")]
    pub name: String,
    /// Its SI base units.
    #[serde(rename = "BaseUnit")]
    pub base_unit: BaseUnit,
}

/// `<BaseUnit>`: exponents of the SI base units (absent = 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct BaseUnit {
    /// kg.
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none", default)]
    pub kg: Option<i32>,
    /// m.
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none", default)]
    pub m: Option<i32>,
    /// s.
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none", default)]
    pub s: Option<i32>,
    /// rad.
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none", default)]
    pub rad: Option<i32>,
}

/// `<LogCategories>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    /// One `<Category>` per entry of [`LOG_CATEGORIES`].
    #[serde(rename = "Category")]
    pub categories: Vec<Category>,
}

/// `<Category name="…" description="…"/>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Category {
    /// Passed to the logger and accepted by fmi2SetDebugLogging.
    #[serde(rename = "@name")]
    pub name: String,
    /// What it logs.
    #[serde(rename = "@description")]
    pub description: String,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    /// 0.
    #[serde(rename = "@startTime")]
    pub start_time: String,
    /// [`DEFAULT_STOP_TIME`].
    #[serde(rename = "@stopTime")]
    pub stop_time: String,
    /// [`DEFAULT_STEP_SIZE`].
    #[serde(rename = "@stepSize")]
    pub step_size: String,
}

/// `<ModelVariables>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    /// The table, in order.
    #[serde(rename = "ScalarVariable")]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    /// Structured name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Value reference.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Description.
    #[serde(rename = "@description")]
    pub description: String,
    /// parameter, input, output.
    #[serde(rename = "@causality")]
    pub causality: String,
    /// constant, fixed, discrete, continuous.
    #[serde(rename = "@variability")]
    pub variability: String,
    /// exact, calculated (absent for inputs).
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    /// `<Real>`, if a Real.
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none", default)]
    pub real: Option<TypeAttributes>,
    /// `<Integer>`, if an Integer.
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none", default)]
    pub integer: Option<TypeAttributes>,
    /// `<Boolean>`, if a Boolean.
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none", default)]
    pub boolean: Option<TypeAttributes>,
}

/// The attributes of `<Real>`, `<Integer>` or `<Boolean>` used here.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct TypeAttributes {
    /// The unit (Real only).
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    pub unit: Option<String>,
    /// The start value.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<String>,
}

/// `<ModelStructure>` (FMI 2.0.4 §2.2.8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    /// Every output.
    #[serde(rename = "Outputs")]
    pub outputs: Unknowns,
    /// Every output with initial = calculated.
    #[serde(rename = "InitialUnknowns")]
    pub initial_unknowns: Unknowns,
}

/// A list of `<Unknown index="…"/>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    /// The unknowns.
    #[serde(rename = "Unknown")]
    pub unknowns: Vec<Unknown>,
}

/// `<Unknown index="…"/>`: `index` counts ScalarVariables from 1. `dependencies` is left out:
/// every output may depend on every input and parameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: usize,
}

fn flag(b: bool) -> String {
    b.to_string()
}

/// 64-bit FNV-1a, continued from `hash`.
fn fnv1a(mut hash: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        hash ^= u64::from(b);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

/// The GUID of a bundle: a hash of the crate version, N, K and every row of the table
/// (name, value reference, type, causality, variability, start, unit), written as a UUID.
/// Any change of the variable list changes it, so fmi2Instantiate refuses a
/// modelDescription.xml that does not describe the binary's variables.
pub fn guid(table: &VariableTable) -> String {
    let mut text = format!(
        "{} {} shells={} stations={}\n",
        MODEL_IDENTIFIER,
        env!("CARGO_PKG_VERSION"),
        table.shells(),
        table.stations()
    );
    for v in table.variables() {
        text.push_str(&format!(
            "{} {} {:?} {:?} {:?} {:?} {:?}\n",
            v.name,
            v.value_reference,
            v.var_type,
            v.causality,
            v.variability,
            v.start.map(|s| s.to_xml()),
            v.unit
        ));
    }
    let a = fnv1a(0xcbf2_9ce4_8422_2325, text.as_bytes());
    let b = fnv1a(0x84222325_cbf29ce4 ^ a, text.as_bytes());
    let h = (u128::from(a) << 64) | u128::from(b);
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The model description of a table.
pub fn model_description(table: &VariableTable) -> FmiModelDescription {
    let variables = table
        .variables()
        .iter()
        .map(|v| {
            let attributes = TypeAttributes {
                unit: v.unit.map(str::to_string),
                start: v.start.map(|s| s.to_xml()),
            };
            ScalarVariable {
                name: v.name.clone(),
                value_reference: v.value_reference,
                description: v.description.clone(),
                causality: v.causality.as_str().into(),
                variability: v.variability.as_str().into(),
                initial: v.initial.map(|i| i.as_str().into()),
                real: (v.var_type == VarType::Real).then(|| attributes.clone()),
                integer: (v.var_type == VarType::Integer).then(|| attributes.clone()),
                boolean: (v.var_type == VarType::Boolean).then(|| attributes.clone()),
            }
        })
        .collect();
    let outputs: Vec<Unknown> = table
        .variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| Unknown { index: i + 1 })
        .collect();
    // FMI 2.0.4 §2.2.8: InitialUnknowns of a Co-Simulation FMU are the outputs with
    // initial = approx or calculated (here: every output that is not a constant).
    let initial_unknowns = table
        .variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.variability != Variability::Constant)
        .map(|(i, _)| Unknown { index: i + 1 })
        .collect();
    let nonzero = |e: i32| (e != 0).then_some(e);
    FmiModelDescription {
        fmi_version: "2.0".into(),
        model_name: MODEL_IDENTIFIER.into(),
        guid: guid(table),
        description: format!(
            "Conforming shell gas journal bearing: {} shells, {} film stations a shell \
             (dynamic simulation after the paper, in SI units)",
            table.shells(),
            table.stations()
        ),
        generation_tool: format!("shell-bearing {}", env!("CARGO_PKG_VERSION")),
        version: env!("CARGO_PKG_VERSION").into(),
        variable_naming_convention: "structured".into(),
        co_simulation: CoSimulation {
            model_identifier: MODEL_IDENTIFIER.into(),
            needs_execution_tool: flag(false),
            can_handle_variable_communication_step_size: flag(true),
            can_interpolate_inputs: flag(false),
            max_output_derivative_order: "0".into(),
            can_run_asynchronuously: flag(false),
            can_be_instantiated_only_once_per_process: flag(false),
            can_not_use_memory_management_functions: flag(true),
            can_get_and_set_fmu_state: flag(true),
            can_serialize_fmu_state: flag(true),
            provides_directional_derivative: flag(false),
        },
        unit_definitions: UnitDefinitions {
            units: UNITS
                .iter()
                .map(|u| Unit {
                    name: u.name.into(),
                    base_unit: BaseUnit {
                        kg: nonzero(u.kg),
                        m: nonzero(u.m),
                        s: nonzero(u.s),
                        rad: nonzero(u.rad),
                    },
                })
                .collect(),
        },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(name, description)| Category {
                    name: (*name).into(),
                    description: (*description).into(),
                })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start_time: "0".into(),
            stop_time: format!("{DEFAULT_STOP_TIME:?}"),
            step_size: format!("{DEFAULT_STEP_SIZE:?}"),
        },
        model_variables: ModelVariables { variables },
        model_structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            initial_unknowns: Unknowns {
                unknowns: initial_unknowns,
            },
        },
    }
}

/// modelDescription.xml of a table, indented, as bundled.
pub fn to_xml(table: &VariableTable) -> String {
    let config = serde_xml_rs::SerdeXml::new().emitter(
        xml::EmitterConfig::new()
            .perform_indent(true)
            .indent_string("  "),
    );
    let mut text = config
        .to_string(&model_description(table))
        .expect("the model description serializes");
    text.push('\n');
    text
}

/// Parses a modelDescription.xml (the inverse of [`to_xml`], for tests and tools).
pub fn from_xml(text: &str) -> Result<FmiModelDescription, serde_xml_rs::Error> {
    serde_xml_rs::from_str(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_changes_with_the_bundle_size() {
        let a = guid(&VariableTable::new(4, 21));
        assert_eq!(a, guid(&VariableTable::new(4, 21)));
        assert_ne!(a, guid(&VariableTable::new(3, 11)));
        assert_ne!(a, guid(&VariableTable::new(4, 20)));
        assert_ne!(a, guid(&VariableTable::new(5, 21)));
        assert_eq!(a.len(), 38);
    }

    /// The generated XML, parsed back with serde-xml-rs, says what the table says: every
    /// variable with its reference, type, causality, variability, initial, unit and start;
    /// every unit used is defined; ModelStructure lists every output and the initial unknowns
    /// FMI 2.0.4 §2.2.8 requires; the GUID is the table's.
    #[test]
    fn parsed_xml_agrees_with_the_table() {
        use crate::fmi2::variables::{Initial, Scalar};
        for (shells, stations) in [(4, 21), (3, 11)] {
            let table = VariableTable::new(shells, stations);
            let md = from_xml(&to_xml(&table)).unwrap();
            assert_eq!(md.guid, guid(&table));
            assert_eq!(md.model_name, MODEL_IDENTIFIER);
            assert_eq!(md.co_simulation.model_identifier, MODEL_IDENTIFIER);
            assert_eq!(md.default_experiment.stop_time.parse::<f64>(), Ok(0.08));
            let vars = &md.model_variables.variables;
            assert_eq!(vars.len(), table.variables().len());
            let defined: Vec<&str> = md
                .unit_definitions
                .units
                .iter()
                .map(|u| u.name.as_str())
                .collect();
            for (x, v) in vars.iter().zip(table.variables()) {
                assert_eq!(x.name, v.name);
                assert_eq!(x.value_reference, v.value_reference);
                assert_eq!(x.causality, v.causality.as_str());
                assert_eq!(x.variability, v.variability.as_str());
                assert_eq!(x.initial.as_deref(), v.initial.map(|i| i.as_str()));
                let (attributes, kind) = match (&x.real, &x.integer, &x.boolean) {
                    (Some(a), None, None) => (a, VarType::Real),
                    (None, Some(a), None) => (a, VarType::Integer),
                    (None, None, Some(a)) => (a, VarType::Boolean),
                    other => panic!("{}: not exactly one type element: {other:?}", v.name),
                };
                assert_eq!(kind, v.var_type, "{}", v.name);
                assert_eq!(attributes.unit.as_deref(), v.unit, "{}", v.name);
                if let Some(unit) = &attributes.unit {
                    assert!(defined.contains(&unit.as_str()), "unit {unit} undefined");
                }
                let start = attributes.start.as_deref().map(|s| match v.var_type {
                    VarType::Real => Scalar::Real(s.parse().unwrap()),
                    VarType::Integer => Scalar::Integer(s.parse().unwrap()),
                    VarType::Boolean => Scalar::Boolean(s.parse().unwrap()),
                });
                // Reals round-trip exactly through their shortest representation.
                assert_eq!(start, v.start, "{}", v.name);
                // FMI 2.0.4 §2.2.7: inputs and parameters have a start, calculated outputs
                // none.
                match (v.causality, v.initial) {
                    (Causality::Output, Some(Initial::Calculated)) => assert!(start.is_none()),
                    _ => assert!(start.is_some(), "{} has no start", v.name),
                }
            }
            let outputs: Vec<usize> = md
                .model_structure
                .outputs
                .unknowns
                .iter()
                .map(|u| u.index)
                .collect();
            let expected: Vec<usize> = table
                .variables()
                .iter()
                .filter(|v| v.causality == Causality::Output)
                .map(|v| v.value_reference as usize + 1)
                .collect();
            assert_eq!(outputs, expected);
            assert_eq!(outputs.len(), 12 + shells * (11 + 3 * stations));
            let initial: Vec<usize> = md
                .model_structure
                .initial_unknowns
                .unknowns
                .iter()
                .map(|u| u.index)
                .collect();
            let expected: Vec<usize> = table
                .variables()
                .iter()
                .filter(|v| v.initial == Some(Initial::Calculated))
                .map(|v| v.value_reference as usize + 1)
                .collect();
            assert_eq!(initial, expected);
        }
    }

    #[test]
    fn xml_round_trips_through_serde_xml_rs() {
        let table = VariableTable::new(3, 11);
        let text = to_xml(&table);
        assert!(text.starts_with("<?xml"));
        let parsed = from_xml(&text).unwrap();
        assert_eq!(parsed, model_description(&table));
    }
}
