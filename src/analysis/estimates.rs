//! The estimated aerodynamic tables of the shipped data files, written out as TOML so that the numbers in
//! `src/models/helideck/data/{sh2f,sh60b,nh90}.toml` are regenerated from their stated estimate, never typed by hand
//! (`helideck estimate-tables --aircraft NAME` prints them; a test checks the shipped files against them).

use crate::models::helideck::{AeroTable, FoldedEstimate, StripEstimate};

/// Azimuth step of the generated tables, deg.
pub const TABLE_STEP_DEG: f64 = 5.0;

/// Origin text of the stopped-rotor table.
pub fn stopped_origin(e: &StripEstimate) -> String {
    format!(
        "estimate: strip theory on {} flat blades (chord {} m, radius {} m, lift slope {:.6} per rad on the wind \
         component normal to each span, lift at mid-span) plus a hub drag area of {} m^2, all at the hub {} m above \
         the c.g.; rotor axes (x along blade no. 1), azimuth psi_WB",
        e.blades, e.chord_m, e.radius_m, e.lift_slope_per_rad, e.hub_drag_area_m2, e.hub_height_m
    )
}

/// Origin text of the folded-rotor table.
pub fn folded_origin(e: &FoldedEstimate) -> String {
    format!(
        "estimate: blades folded aft add {} m^2 of cross-flow side area centred at ({}, {}, {}) m from the c.g., no lift; \
         body axes, azimuth psi_WA",
        e.side_area_m2, e.centre_m[0], e.centre_m[1], e.centre_m[2]
    )
}

/// A table as the TOML the data file holds, under header `[header]`.
pub fn table_toml(header: &str, origin: &str, table: &AeroTable) -> String {
    let mut s = format!("[{header}.table]\norigin = \"{origin}\"\n");
    s.push_str("azimuth_unit = \"deg\"\n");
    s.push_str("# azimuth, Fx Fy Fz (m^2), Mx My Mz (m^3) at alpha_d = 0, then the same per rad of alpha_d\n");
    s.push_str("rows = [\n");
    for (psi, v) in table.rows() {
        let nums: Vec<String> = v.iter().map(|x| format!("{:.9}", if x.abs() < 5e-13 { 0.0 } else { *x })).collect();
        s.push_str(&format!("  [{:.1}, {}],\n", psi.to_degrees(), nums.join(", ")));
    }
    s.push_str("]\n");
    s
}

/// Names of the shipped data files (`src/models/helideck/data/<name>.toml`) whose rotor tables are estimated.
pub const AIRCRAFT_NAMES: [&str; 3] = ["sh2f", "sh60b", "nh90"];

/// The stopped- and folded-rotor estimates of a shipped data file, by its name ([`AIRCRAFT_NAMES`]).
pub fn estimates(name: &str) -> Option<(StripEstimate, FoldedEstimate)> {
    match name {
        "sh2f" => Some((StripEstimate::SH2F, FoldedEstimate::SH2F)),
        "sh60b" => Some((StripEstimate::SH60B, FoldedEstimate::SH60B)),
        "nh90" => Some((StripEstimate::NH90, FoldedEstimate::NH90)),
        _ => None,
    }
}

/// Both estimated tables of a shipped data file, as TOML; `None` for a name not in [`AIRCRAFT_NAMES`].
pub fn tables_toml(name: &str) -> Option<String> {
    let (stopped, folded) = estimates(name)?;
    Some(format!(
        "{}\n{}",
        table_toml("rotor.stopped", &stopped_origin(&stopped), &stopped.table(TABLE_STEP_DEG)),
        table_toml("rotor.folded", &folded_origin(&folded), &folded.table(TABLE_STEP_DEG))
    ))
}

/// Both estimated tables of the SH-2F file, as TOML.
pub fn sh2f_tables_toml() -> String {
    tables_toml("sh2f").expect("sh2f is a shipped data file")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shipped files, read as plain TOML (not through `Aircraft`), by name.
    fn shipped(name: &str) -> &'static str {
        match name {
            "sh2f" => include_str!("../models/helideck/data/sh2f.toml"),
            "sh60b" => include_str!("../models/helideck/data/sh60b.toml"),
            "nh90" => include_str!("../models/helideck/data/nh90.toml"),
            _ => panic!("no shipped file {name}"),
        }
    }

    fn table<'a>(doc: &'a toml::Value, state: &str) -> &'a toml::Value {
        doc.get("rotor").and_then(|r| r.get(state)).and_then(|s| s.get("table")).unwrap_or_else(|| {
            panic!("no [rotor.{state}.table]");
        })
    }

    #[test]
    fn shipped_rotor_tables_are_what_their_stated_estimates_print() {
        for name in AIRCRAFT_NAMES {
            let file: toml::Value = toml::from_str(shipped(name)).expect("a shipped file is valid TOML");
            let generated: toml::Value = toml::from_str(&tables_toml(name).unwrap()).expect("generated TOML parses");
            for state in ["stopped", "folded"] {
                let (f, g) = (table(&file, state), table(&generated, state));
                for key in ["origin", "azimuth_unit"] {
                    assert_eq!(f.get(key), g.get(key), "{name}: rotor.{state}.table.{key}");
                }
                let rows = |t: &toml::Value| t.get("rows").and_then(|r| r.as_array()).cloned().unwrap_or_default();
                let (fr, gr) = (rows(f), rows(g));
                assert_eq!(fr.len(), 72, "{name}: rotor.{state}.table has a row every {TABLE_STEP_DEG} deg");
                assert_eq!(
                    fr, gr,
                    "{name}: rotor.{state}.table.rows differ from `helideck estimate-tables --aircraft {name}`"
                );
            }
        }
    }

    #[test]
    fn only_shipped_names_have_estimated_tables() {
        assert!(tables_toml("sh-2f").is_none());
        assert_eq!(tables_toml("sh2f").unwrap(), sh2f_tables_toml());
    }
}
