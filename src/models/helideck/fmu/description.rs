//! Writes the model description (`modelDescription.xml`) of an aircraft's FMU from its variable table
//! ([`Table`]). The part before `<ModelVariables>` (capabilities, units, log categories, default
//! experiment) is the committed modelDescription/modelDescription.xml's, with the table's modelName (the
//! aircraft's name), GUID and description, and for any aircraft but the built-in SH-2F a header comment
//! of its own; ModelVariables and ModelStructure are written from the table. For the built-in SH-2F the
//! result is the committed file byte for byte (tests/fmu_aircraft.rs).
//!
//! [`model_description_fmi3_xml`] writes the FMI 3.0 twin from the same table and this text's header, with
//! helideck's FMI 3.0 capabilities ([`CAPABILITIES_FMI3`]).

use super::AIRCRAFT_RESOURCE;
use super::table::{Table, TableVariable};
use super::variables::{Causality, GUID, Initial, MODEL_DESCRIPTION_XML, Value, VarType};
use crate::fmi::fmi3::description::Capabilities3;

/// An XML attribute value: `&`, `<` and `"` escaped.
fn attr(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('"', "&quot;")
}

/// Replaces the value of `name="..."` in `tag` (the first occurrence).
fn replace_attr(tag: &str, name: &str, value: &str) -> String {
    let key = format!("\n  {name}=\"");
    let Some(at) = tag.find(&key) else { return tag.to_string() };
    let from = at + key.len();
    let to = from + tag[from..].find('"').expect("a closed attribute");
    format!("{}{}{}", &tag[..from], attr(value), &tag[to..])
}

fn number(x: f64) -> String {
    format!("{x}")
}

fn group_comment(c: Causality) -> &'static str {
    match c {
        Causality::Input => {
            "<!-- Inputs: held over each communication step (ship motion at the motion-measurement point, wind, collective) -->"
        }
        Causality::Parameter => "<!-- Parameters -->",
        Causality::Output => "<!-- Outputs: the quasi-steady equilibrium for the inputs held over the last step -->",
        _ => "<!-- Other variables -->",
    }
}

fn scalar_variable(s: &mut String, index: usize, v: &TableVariable) {
    s.push_str(&format!(
        "    {}<ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
        crate::fmi::fmi2::description::index_comment(index),
        attr(&v.name),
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
    s.push_str(&format!("\n      description=\"{}\">\n      <{}", attr(&v.description), v.ty.name()));
    if let Some(u) = v.unit {
        s.push_str(&format!(" unit=\"{}\"", attr(u)));
    }
    if let Some(d) = v.display_unit {
        s.push_str(&format!(" displayUnit=\"{}\"", attr(d)));
    }
    match v.start {
        Some(Value::Real(x)) => s.push_str(&format!(" start=\"{}\"", number(x))),
        Some(Value::Integer(x)) => s.push_str(&format!(" start=\"{x}\"")),
        Some(Value::Boolean(x)) => s.push_str(&format!(" start=\"{x}\"")),
        Some(Value::String(x)) => s.push_str(&format!(" start=\"{}\"", attr(x))),
        None => {}
    }
    if let Some(x) = v.min {
        s.push_str(&format!(" min=\"{}\"", number(x)));
    }
    if let Some(x) = v.max {
        s.push_str(&format!(" max=\"{}\"", number(x)));
    }
    s.push_str("/></ScalarVariable>\n");
}

/// The XML declaration and header comment of another aircraft's model description (the committed file's
/// comment describes the built-in SH-2F and how the file is the source of truth).
fn prologue(table: &Table) -> String {
    let lashings = if table.lashing_names.is_empty() {
        "no lashings".to_string()
    } else {
        format!("lashings {}", table.lashing_names.join(", "))
    };
    let text = format!(
        "helideck FMU interface for the aircraft data file of {} (shipped in this FMU as resources/{AIRCRAFT_RESOURCE}), written by `helideck package` for that file (src/models/helideck/fmu/description.rs) from its variable table: the variables of the committed modelDescription/modelDescription.xml, the per-gear and per-lashing ones named after this file's contact points ({}) and {lashings}, with their value references by the rule of docs/INTERFACE.md \"Variables of an aircraft file\". Names, units and signs follow docs/INTERFACE.md; frames and signs are those of docs/MODEL.md section 2 (x forward, y to port, z up; deck roll positive starboard side down, deck pitch positive bow down). Value references are unique across all types.",
        table.aircraft_name,
        table.gear_names.join(", ")
    );
    // the comment wrapped at 104 columns, as the committed file's; `--` may not appear inside a comment
    let text = text.replace("--", "- -");
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!--\n");
    let mut line = String::new();
    for word in text.split(' ') {
        if !line.is_empty() && line.len() + 1 + word.len() > 102 {
            out.push_str(&format!("  {line}\n"));
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    out.push_str(&format!("  {line}\n-->\n"));
    out
}

/// The model description of the FMU whose variables are `table`.
pub fn model_description_xml(table: &Table) -> String {
    let template = MODEL_DESCRIPTION_XML;
    let head_end = template.find("  <ModelVariables>").expect("the committed model description has ModelVariables");
    let head = &template[..head_end];
    let tag_start = head.find("<fmiModelDescription").expect("the root element");
    let tag_end = tag_start + head[tag_start..].find('>').expect("a closed root tag");
    let tag = replace_attr(&head[tag_start..tag_end], "modelName", &table.model_name);
    let tag = replace_attr(&tag, "guid", &table.guid);
    let tag = replace_attr(&tag, "description", &table.description);
    let prologue = if table.guid == GUID { head[..tag_start].to_string() } else { prologue(table) };
    let mut s = format!("{prologue}{tag}{}", &head[tag_end..]);
    s.push_str("  <ModelVariables>\n");
    let mut group = None;
    for (i, v) in table.variables.iter().enumerate() {
        if group != Some(v.causality) {
            if group.is_some() {
                s.push('\n');
            }
            s.push_str(&format!("    {}\n", group_comment(v.causality)));
            group = Some(v.causality);
        }
        scalar_variable(&mut s, i + 1, v);
    }
    s.push_str("  </ModelVariables>\n\n");
    s.push_str(&crate::fmi::fmi2::description::model_structure_xml(&table.variables));
    s.push_str("</fmiModelDescription>\n");
    debug_assert!(table.variables.iter().all(|v| v.ty != VarType::String));
    s
}

/// What helideck's FMI 3.0 steps do: in the dynamic mode (`model.mode = 2`) a step locates the events
/// inside it (a change of `slide.active`, `liftoff.active` or `status`, or a lashing breaking) and may
/// return early there; it calls the intermediate update callback and ends where the importer asks; it
/// accepts Event Mode and asks for it (`eventHandlingNeeded`) when a flag changed.
pub const CAPABILITIES_FMI3: Capabilities3 = Capabilities3 {
    has_event_mode: true,
    // the model says whether its steps may end early; this declares it
    might_return_early_from_do_step: <super::Helideck as crate::fmi::FmiModel>::RETURNS_EARLY,
    can_return_early_after_intermediate_update: true,
    provides_intermediate_update: true,
};

/// The FMI 3.0 model description of the FMU whose variables are `table`: the FMI 2.0 one's header and
/// the same rows, in FMI 3.0's words ([`crate::fmi::fmi3::description`]).
pub fn model_description_fmi3_xml(table: &Table) -> String {
    crate::fmi::fmi3::description::model_description_xml(
        &model_description_xml(table),
        &table.variables,
        CAPABILITIES_FMI3,
    )
    .expect("the FMI 2.0 writer's description has an FMI 3.0 twin")
}
