//! The parts of an FMI 2.0 model description that follow from a variable table alone, written rather than
//! kept by hand: the ModelStructure (FMI 2.0.4 section 2.2.8: every output by its 1-based position in
//! ModelVariables, in order; as InitialUnknowns the outputs whose initial is approx or calculated and the
//! calculated parameters) and the `<!-- index N -->` comment before each ScalarVariable.
//!
//! helideck's writer (src/models/helideck/fmu/description.rs) writes its whole description with these;
//! the shipmotion description is kept as a file whose generated parts a test compares with these (and
//! `HELIDECK_BLESS=1` rewrites). build/main.rs refuses at build time a ModelStructure that disagrees.

use crate::fmi::core::variable::{Causality, Initial, Variable};

/// The `<!-- index N -->` comment that precedes the ScalarVariable at 1-based position `index`.
pub fn index_comment(index: usize) -> String {
    format!("<!-- index {index} -->")
}

/// The 1-based ModelVariables positions of the outputs, and of the initial unknowns.
pub fn structure<S>(variables: &[Variable<S>]) -> (Vec<usize>, Vec<usize>) {
    let positions = |keep: &dyn Fn(&Variable<S>) -> bool| -> Vec<usize> {
        variables.iter().enumerate().filter(|(_, v)| keep(v)).map(|(i, _)| i + 1).collect()
    };
    let outputs = positions(&|v| v.causality == Causality::Output);
    let initial = positions(&|v| {
        (v.causality == Causality::Output && matches!(v.initial, Initial::Approx | Initial::Calculated))
            || v.causality == Causality::CalculatedParameter
    });
    (outputs, initial)
}

/// The ModelStructure element, indented as in the committed files, from `  <ModelStructure>` to its
/// closing line (with its newline).
pub fn model_structure_xml<S>(variables: &[Variable<S>]) -> String {
    let (outputs, initial) = structure(variables);
    let mut s = String::from("  <ModelStructure>\n");
    for (element, list) in [("Outputs", &outputs), ("InitialUnknowns", &initial)] {
        s.push_str(&format!("    <{element}>\n"));
        for i in list.iter() {
            s.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
        }
        s.push_str(&format!("    </{element}>\n"));
    }
    s.push_str("  </ModelStructure>\n");
    s
}

/// `xml` with its ModelStructure and its index comments as the table gives them (the ScalarVariables in
/// table order): what a committed model description should read. `None` when `xml` has no ModelStructure
/// or a different number of ScalarVariables than the table.
pub fn with_generated_parts<S>(xml: &str, variables: &[Variable<S>]) -> Option<String> {
    let start = xml.find("  <ModelStructure>")?;
    let end = xml[start..].find("  </ModelStructure>\n")? + start + "  </ModelStructure>\n".len();
    let mut head = String::new();
    let mut n = 0;
    for line in xml[..start].split_inclusive('\n') {
        let body = line.trim_start();
        let bare = match body.strip_prefix("<!-- index ") {
            Some(rest) => rest.split_once("-->").map_or(body, |(_, after)| after),
            None => body,
        };
        if bare.starts_with("<ScalarVariable") {
            n += 1;
            let indent = &line[..line.len() - body.len()];
            head.push_str(&format!("{indent}{}{bare}", index_comment(n)));
        } else {
            head.push_str(line);
        }
    }
    (n == variables.len()).then(|| format!("{head}{}{}", model_structure_xml(variables), &xml[end..]))
}
