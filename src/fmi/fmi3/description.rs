//! The FMI 3.0 model description (`modelDescription.xml` of a `-fmi3.fmu`) of a model, written from the
//! same variable table as its FMI 2.0 one and from that FMI 2.0 description's header: nothing is kept by
//! hand twice.
//!
//! From the table ([`Variable`] rows, in ModelVariables order):
//!
//! - one element per row, named by FMI 3.0's type ([`type_name`]: Real -> `Float64`, Integer -> `Int32`,
//!   Boolean -> `Boolean`), with the row's name, value reference, causality, variability, initial (omitted
//!   when FMI 2.0 omits it), description, start, min and max, and its unit and display unit through
//!   `declaredType` ([`declared_type`]);
//! - `<TypeDefinitions>` after the unit definitions: one `<Float64Type>` per unit and display unit the
//!   variables use (the Reference FMUs' form; a `unit` attribute on the variable is valid FMI 3.0 too, but
//!   fmi-sim 0.7 refuses it);
//! - before them the independent variable FMI 3.0 requires (section 2.4.7: exactly one), `time`, Float64,
//!   continuous, no start, unit `s` (declared type `s`) when the units declare it, at [`TIME_VALUE_REFERENCE`];
//! - ModelStructure: an `<Output>` per output and an `<InitialUnknown>` per initial unknown, by value
//!   reference, the same unknowns in the same order as FMI 2.0's ModelStructure
//!   ([`crate::fmi::fmi2::description::structure`], one rule for both). FMI 2.0 lists no dependencies
//!   (each unknown depends on every known); FMI 3.0 then lists none either, which means the same.
//!
//! From the FMI 2.0 description's text (read with quick-xml):
//!
//! - `modelName`, `description`, `version`, `author`, `copyright`, `license`, `variableNamingConvention`,
//!   `generationTool` (with this writer named after it); the GUID becomes the `instantiationToken`, as
//!   is (no braces: the FMI 3 face compares the token the importer passes with the same GUID as FMI 2.0's
//!   fmi2Instantiate);
//! - CoSimulation's `modelIdentifier`, `needsExecutionTool`, `canBeInstantiatedOnlyOncePerProcess`,
//!   `canHandleVariableCommunicationStepSize`, `maxOutputDerivativeOrder`, and FMI 2.0's `canGetAndSetFMUstate`,
//!   `canSerializeFMUstate` and `providesDirectionalDerivative` under FMI 3.0's names (`...FMUState`,
//!   `providesDirectionalDerivatives`); FMI 2.0's `canInterpolateInputs`, `canRunAsynchronuously` and
//!   `canNotUseMemoryManagementFunctions` have no FMI 3.0 counterpart and are left out; any other attribute
//!   is refused (so none is dropped unseen);
//! - `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>` as written, byte for byte: FMI 3.0's
//!   Unit, BaseUnit, DisplayUnit, Category and DefaultExperiment take FMI 2.0's attributes unchanged.
//!
//! And from the model: what its FMI 3 steps do ([`Capabilities3`]).
//!
//! FMI 2.0's descriptions name FMI 2.0's functions and statuses ("refused at fmi2Set* ... fmi2Error");
//! the FMI 3.0 twin says the same in FMI 3.0's words ([`fmi3_words`]): only those names differ.
//!
//! Checked against the FMI 3.0 XSD and fmpy's rules by tests/python/test_fmpy_fmi3.py; the twin rule by
//! tests/fmi3_description.rs.

use std::borrow::Cow;

use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};

use crate::fmi::core::variable::{Initial, Value, VarType, Variable};

/// The value reference of the independent variable `time`, the same in every model. No FMI 2.0 table has
/// a `time` (FMI 2.0 needs none), so it is reserved here: above every value reference a table uses
/// (helideck's end below 300, shipmotion's below 20), small enough that a value-reference index including
/// it stays a few kB. The writer refuses a table that uses it.
pub const TIME_VALUE_REFERENCE: u32 = 1000;

/// What a model's FMI 3.0 Co-Simulation steps do, declared in its description's `<CoSimulation>` (FMI 3.0
/// section 4.3.1); each model's FMU module supplies its one constant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capabilities3 {
    /// `hasEventMode`: the FMU accepts `eventModeUsed = true` and Event Mode (fmi3EnterEventMode,
    /// fmi3UpdateDiscreteStates, fmi3EnterStepMode), whether or not it ever asks for it.
    pub has_event_mode: bool,
    /// `mightReturnEarlyFromDoStep`: with `earlyReturnAllowed` a step may end before `t + h` at an event.
    pub might_return_early_from_do_step: bool,
    /// `canReturnEarlyAfterIntermediateUpdate`: an `earlyReturnRequested` from the intermediate update
    /// callback ends the step there.
    pub can_return_early_after_intermediate_update: bool,
    /// `providesIntermediateUpdate`: the FMU calls the importer's intermediate update callback inside a step.
    pub provides_intermediate_update: bool,
}

/// FMI 3.0's element name of an FMI 2.0 base type (FMI 3.0 section 2.4.7).
pub fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// FMI 2.0's function and status names in a description, in FMI 3.0's words: `fmi2Set*` -> `fmi3Set*`,
/// `fmi2Get*` -> `fmi3Get*`, `fmi2OK` / `fmi2Warning` / `fmi2Error` -> `fmi3OK` / ...; no other word
/// changes.
pub fn fmi3_words(text: &str) -> Cow<'_, str> {
    const WORDS: [(&str, &str); 5] = [
        ("fmi2Set*", "fmi3Set*"),
        ("fmi2Get*", "fmi3Get*"),
        ("fmi2OK", "fmi3OK"),
        ("fmi2Warning", "fmi3Warning"),
        ("fmi2Error", "fmi3Error"),
    ];
    if !text.contains("fmi2") {
        return Cow::Borrowed(text);
    }
    let mut s = text.to_string();
    for (from, to) in WORDS {
        s = s.replace(from, to);
    }
    Cow::Owned(s)
}

/// An XML attribute value: `&`, `<` and `"` escaped.
fn attr(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('"', "&quot;")
}

fn number(x: f64) -> String {
    format!("{x}")
}

/// The parts of an FMI 2.0 model description the FMI 3.0 one takes over.
struct Fmi2Head<'a> {
    /// fmiModelDescription's attributes, unescaped.
    root: Vec<(String, String)>,
    /// CoSimulation's attributes, unescaped.
    co_simulation: Vec<(String, String)>,
    /// The `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>` elements' text, in order.
    blocks: Vec<&'a str>,
    /// Whether an `<Unknown>` of ModelStructure lists dependencies.
    dependencies: bool,
    /// Whether UnitDefinitions declares the unit `s`.
    has_seconds: bool,
}

fn attributes(e: &BytesStart<'_>) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|e| format!("FMI 2.0 model description: {e}"))?;
        let value =
            a.normalized_value(XmlVersion::Implicit1_0).map_err(|e| format!("FMI 2.0 model description: {e}"))?;
        out.push((a.key.0.to_string(), value.into_owned()));
    }
    Ok(out)
}

/// Reads the header parts of an FMI 2.0 model description.
fn fmi2_head(xml: &str) -> Result<Fmi2Head<'_>, String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut head = Fmi2Head {
        root: Vec::new(),
        co_simulation: Vec::new(),
        blocks: Vec::new(),
        dependencies: false,
        has_seconds: false,
    };
    let mut path: Vec<String> = Vec::new();
    // the start of the copied element being read, and its depth
    let mut block: Option<usize> = None;
    loop {
        let before = usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX);
        let event = reader
            .read_event()
            .map_err(|e| format!("FMI 2.0 model description: XML error at byte {}: {e}", reader.error_position()))?;
        let after = usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX);
        let (e, opens) = match &event {
            Event::Start(e) => (e, true),
            Event::Empty(e) => (e, false),
            Event::End(_) => {
                path.pop();
                if path.len() == 1 {
                    if let Some(start) = block.take() {
                        head.blocks.push(&xml[start..after]);
                    }
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().0.to_string();
        match (path.len(), name.as_str()) {
            (0, "fmiModelDescription") => head.root = attributes(e)?,
            (0, other) => return Err(format!("FMI 2.0 model description: root element <{other}>")),
            (1, "CoSimulation") => head.co_simulation = attributes(e)?,
            (1, "UnitDefinitions" | "LogCategories" | "DefaultExperiment") => {
                if opens {
                    block = Some(before);
                } else {
                    head.blocks.push(&xml[before..after]);
                }
            }
            (1, "ModelExchange" | "TypeDefinitions" | "VendorAnnotations") => {
                return Err(format!("FMI 2.0 model description: <{name}> is not carried over to FMI 3.0"));
            }
            (2, "Unit") if path[1] == "UnitDefinitions" => {
                head.has_seconds |= attributes(e)?.iter().any(|(k, v)| k == "name" && v == "s");
            }
            (_, "Unknown") => {
                head.dependencies |= attributes(e)?.iter().any(|(k, _)| k == "dependencies" || k == "dependenciesKind");
            }
            _ => {}
        }
        if opens {
            path.push(name);
        }
    }
    if head.root.is_empty() || head.co_simulation.is_empty() {
        return Err("FMI 2.0 model description: no fmiModelDescription or CoSimulation element".into());
    }
    Ok(head)
}

fn get<'a>(attributes: &'a [(String, String)], name: &str) -> Option<&'a str> {
    attributes.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
}

/// CoSimulation's FMI 2.0 attributes and their FMI 3.0 names (`None`: no FMI 3.0 counterpart).
const CO_SIMULATION: [(&str, Option<&str>); 11] = [
    ("modelIdentifier", Some("modelIdentifier")),
    ("needsExecutionTool", Some("needsExecutionTool")),
    ("canBeInstantiatedOnlyOncePerProcess", Some("canBeInstantiatedOnlyOncePerProcess")),
    ("canGetAndSetFMUstate", Some("canGetAndSetFMUState")),
    ("canSerializeFMUstate", Some("canSerializeFMUState")),
    ("providesDirectionalDerivative", Some("providesDirectionalDerivatives")),
    ("canHandleVariableCommunicationStepSize", Some("canHandleVariableCommunicationStepSize")),
    ("maxOutputDerivativeOrder", Some("maxOutputDerivativeOrder")),
    ("canInterpolateInputs", None),
    ("canRunAsynchronuously", None),
    ("canNotUseMemoryManagementFunctions", None),
];

/// fmiModelDescription's FMI 2.0 attributes the FMI 3.0 root keeps, in the order written (after
/// `fmiVersion`, `modelName` and `instantiationToken`); `guid`, `generationTool` and
/// `numberOfEventIndicators` (FMI 3.0: Model Exchange's) are handled apart.
const ROOT_KEPT: [&str; 6] = ["description", "author", "version", "copyright", "license", "variableNamingConvention"];

/// The name of the `<Float64Type>` that carries a unit and display unit (FMI 3.0 section 2.4.3): a
/// variable names its unit through `declaredType`, as the Reference FMUs do, so that importers whose
/// parsers read units only from type definitions (fmi-sim 0.7) load the FMU; `None` without a unit.
pub fn declared_type(unit: Option<&str>, display_unit: Option<&str>) -> Option<String> {
    let u = unit?;
    Some(match display_unit {
        Some(d) => format!("{u} ({d})"),
        None => u.to_string(),
    })
}

/// The `<TypeDefinitions>` block: one `<Float64Type>` per unit and display unit the variables use, in order of
/// first use.
fn type_definitions<S: AsRef<str>>(variables: &[Variable<S>], seconds: bool) -> String {
    let mut seen: Vec<(&str, Option<&str>)> = Vec::new();
    if seconds {
        seen.push(("s", None));
    }
    for v in variables.iter().filter(|v| v.ty == VarType::Real) {
        if let Some(u) = v.unit {
            if !seen.contains(&(u, v.display_unit)) {
                seen.push((u, v.display_unit));
            }
        }
    }
    let mut s = String::from("<TypeDefinitions>\n");
    for (u, d) in &seen {
        let name = declared_type(Some(u), *d).expect("a unit");
        s.push_str(&format!("    <Float64Type name=\"{}\" unit=\"{}\"", attr(&name), attr(u)));
        if let Some(d) = d {
            s.push_str(&format!(" displayUnit=\"{}\"", attr(d)));
        }
        s.push_str("/>\n");
    }
    s.push_str("  </TypeDefinitions>");
    s
}

/// One variable's element.
fn variable<S: AsRef<str>>(s: &mut String, v: &Variable<S>) -> Result<(), String> {
    if v.ty == VarType::String {
        return Err(format!("{}: FMI 3.0 String variables are not written (no model has one)", v.name.as_ref()));
    }
    s.push_str(&format!(
        "    <{} name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
        type_name(v.ty),
        attr(v.name.as_ref()),
        v.vr,
        v.causality.name(),
        v.variability.name()
    ));
    let initial = match v.initial {
        Initial::Exact => Some("exact"),
        Initial::Approx => Some("approx"),
        Initial::Calculated => Some("calculated"),
        Initial::None => None,
    };
    if let Some(i) = initial {
        s.push_str(&format!(" initial=\"{i}\""));
    }
    s.push_str(&format!("\n      description=\"{}\"", attr(&fmi3_words(v.description.as_ref()))));
    if let Some(t) = declared_type(v.unit, v.display_unit) {
        s.push_str(&format!(" declaredType=\"{}\"", attr(&t)));
    }
    match v.start {
        Some(Value::Real(x)) => s.push_str(&format!(" start=\"{}\"", number(x))),
        Some(Value::Integer(x)) => s.push_str(&format!(" start=\"{x}\"")),
        Some(Value::Boolean(x)) => s.push_str(&format!(" start=\"{x}\"")),
        Some(Value::String(_)) | None => {}
    }
    if let Some(x) = v.min {
        s.push_str(&format!(" min=\"{}\"", number(x)));
    }
    if let Some(x) = v.max {
        s.push_str(&format!(" max=\"{}\"", number(x)));
    }
    s.push_str("/>\n");
    Ok(())
}

/// The FMI 3.0 model description of the model whose FMI 2.0 description is `fmi2_xml` and whose variables
/// are `variables` (the table `fmi2_xml` was written from or generated into), with the CoSimulation
/// capabilities `caps`. `Err` when `fmi2_xml` cannot be read or holds what FMI 3.0 would lose, or a row
/// takes [`TIME_VALUE_REFERENCE`] or the name `time`.
pub fn model_description_xml<S: AsRef<str>>(
    fmi2_xml: &str,
    variables: &[Variable<S>],
    caps: Capabilities3,
) -> Result<String, String> {
    let head = fmi2_head(fmi2_xml)?;
    if head.dependencies {
        return Err(
            "FMI 2.0 model description: ModelStructure lists dependencies; FMI 3.0's writer does not carry them".into(),
        );
    }
    if let Some(v) = variables.iter().find(|v| v.vr == TIME_VALUE_REFERENCE || v.name.as_ref() == "time") {
        return Err(format!(
            "{} (value reference {}): the name time and value reference {TIME_VALUE_REFERENCE} are FMI 3.0's independent variable's",
            v.name.as_ref(),
            v.vr
        ));
    }
    let root = |name: &str| get(&head.root, name);
    let model_name = root("modelName").ok_or("FMI 2.0 model description: no modelName")?;
    let guid = root("guid").ok_or("FMI 2.0 model description: no guid")?;
    let tool = match root("generationTool") {
        Some(t) => format!("{t}; FMI 3.0 from the same table by src/fmi/fmi3/description.rs"),
        None => "helideck (src/fmi/fmi3/description.rs)".to_string(),
    };

    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!--\n");
    for line in [
        format!(
            "{}: FMI 3.0 Co-Simulation model description, written by `helideck package`",
            model_name.replace("--", "- -")
        ),
        "(src/fmi/fmi3/description.rs) from the same variable table as the FMI 2.0 one: the same names, value".into(),
        "references, causality, variability, initial, start, range and units, the types in FMI 3.0's names".into(),
        format!(
            "(Float64, Int32, Boolean), and the independent variable time at value reference {TIME_VALUE_REFERENCE}."
        ),
        "The instantiationToken is the FMI 2.0 GUID.".into(),
    ] {
        s.push_str(&format!("  {line}\n"));
    }
    s.push_str("-->\n<fmiModelDescription\n  fmiVersion=\"3.0\"\n");
    s.push_str(&format!("  modelName=\"{}\"\n  instantiationToken=\"{}\"\n", attr(model_name), attr(guid)));
    for name in ROOT_KEPT {
        if let Some(value) = root(name) {
            s.push_str(&format!("  {name}=\"{}\"\n", attr(value)));
        }
    }
    s.push_str(&format!("  generationTool=\"{}\">\n\n  <CoSimulation", attr(&tool)));
    for (name, value) in &head.co_simulation {
        match CO_SIMULATION.iter().find(|(n, _)| n == name) {
            Some((_, Some(fmi3))) => s.push_str(&format!("\n    {fmi3}=\"{}\"", attr(value))),
            Some((_, None)) => {}
            None => return Err(format!("FMI 2.0 CoSimulation attribute {name}: no FMI 3.0 counterpart is known")),
        }
    }
    for (name, value) in [
        ("hasEventMode", caps.has_event_mode),
        ("mightReturnEarlyFromDoStep", caps.might_return_early_from_do_step),
        ("canReturnEarlyAfterIntermediateUpdate", caps.can_return_early_after_intermediate_update),
        ("providesIntermediateUpdate", caps.provides_intermediate_update),
        ("providesEvaluateDiscreteStates", false),
    ] {
        s.push_str(&format!("\n    {name}=\"{value}\""));
    }
    s.push_str("/>\n");
    for block in &head.blocks {
        s.push_str(&format!("\n  {block}\n"));
        if block.starts_with("<UnitDefinitions") {
            s.push_str(&format!("\n  {}\n", type_definitions(variables, head.has_seconds)));
        }
    }

    s.push_str("\n  <ModelVariables>\n");
    s.push_str(&format!(
        "    <Float64 name=\"time\" valueReference=\"{TIME_VALUE_REFERENCE}\" causality=\"independent\" variability=\"continuous\"\n      description=\"Simulation time (FMI 3.0's independent variable; no FMI 2.0 twin)\"{}/>\n",
        if head.has_seconds { " declaredType=\"s\"" } else { "" }
    ));
    for v in variables {
        variable(&mut s, v)?;
    }
    s.push_str("  </ModelVariables>\n\n  <ModelStructure>\n");
    let (outputs, initial) = crate::fmi::fmi2::description::structure(variables);
    for (element, positions) in [("Output", &outputs), ("InitialUnknown", &initial)] {
        for &i in positions.iter() {
            s.push_str(&format!("    <{element} valueReference=\"{}\"/>\n", variables[i - 1].vr));
        }
    }
    s.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(s)
}
