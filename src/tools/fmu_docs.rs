//! The FMU's documentation (`documentation/index.html`) and the variable table of docs/FMU.md, both
//! generated from the aircraft's variable table (`helideck::models::helideck::fmu::Table`, derived from the table
//! modelDescription.xml generates; docs/FMU.md's is the built-in SH-2F's). The misuse table is docs/FMU.md's
//! "FMU behaviour under misuse" section, taken in at compile time, so it too exists once.
//!
//! Self-contained (std and `helideck::fmi` only): `tests/fmu_docs.rs` includes this file to prove
//! that docs/FMU.md's table is current.
#![allow(dead_code)]

use helideck::models::helideck::fmu::variables::{Causality, DEFAULT_STEP_SIZE, DisplayUnits, UNITS, Value};
use helideck::models::helideck::fmu::{DEFAULT_RESOURCE, Table, TableVariable};
use helideck::models::shipmotion::fmu as shipmotion;

/// docs/FMU.md (the FMUs' reference), as compiled in.
pub const FMU_MD: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/FMU.md"));
/// Where [`FMU_MD`] is, for messages.
pub const FMU_MD_PATH: &str = "docs/FMU.md";

/// Heading of the docs/FMU.md section holding the variable table.
pub const VARIABLES_HEADING: &str = "## The FMU's variables";
/// Heading of the docs/FMU.md section holding the misuse table.
pub const MISUSE_HEADING: &str = "## FMU behaviour under misuse";
/// The subsection of the misuse section that is the shipmotion FMU's (the part before it is helideck's).
pub const SHIP_MISUSE_HEADING: &str = "### The shipmotion FMU under misuse";

/// helideck's misuse rules and table (the misuse section up to the shipmotion subsection), as HTML.
fn helideck_misuse_html() -> String {
    let body = section(FMU_MD, MISUSE_HEADING).unwrap_or_default();
    markdown_html(body.split(SHIP_MISUSE_HEADING).next().unwrap_or_default())
}

/// The shipmotion FMU's misuse rules (the docs/FMU.md subsection), as HTML.
fn ship_misuse_html() -> String {
    let body = section(FMU_MD, MISUSE_HEADING).unwrap_or_default();
    body.split_once(&format!("{SHIP_MISUSE_HEADING}\n")).map(|(_, ship)| markdown_html(ship)).unwrap_or_default()
}

/// The body of a `## ` section of a markdown text (up to the next `## ` heading).
pub fn section<'a>(markdown: &'a str, heading: &str) -> Option<&'a str> {
    let start = markdown.find(&format!("{heading}\n"))? + heading.len() + 1;
    let rest = &markdown[start..];
    let end = rest.find("\n## ").map_or(rest.len(), |i| i + 1);
    Some(&rest[..end])
}

fn start_text(v: &TableVariable) -> String {
    match v.start {
        None => "calculated".into(),
        Some(Value::Real(x)) => format!("{x}"),
        Some(Value::Integer(x)) => x.to_string(),
        Some(Value::Boolean(x)) => x.to_string(),
        Some(Value::String(x)) => format!("\"{x}\""),
    }
}

fn unit_text(v: &TableVariable) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{u} (display {d})"),
        (Some(u), None) => u.to_string(),
        _ => "-".into(),
    }
}

fn kind_text(v: &TableVariable) -> String {
    format!("{} {}, {}", v.ty.name(), v.causality.name(), v.variability.name())
}

/// One line per declared display unit of helideck's model description: `deg = 57.29577951308232 x rad`.
pub fn display_units_text() -> String {
    display_units_text_of(UNITS)
}

/// One line per display unit of a model description's unit table.
pub fn display_units_text_of(units: &[(&str, DisplayUnits)]) -> String {
    let mut parts = Vec::new();
    for (unit, displays) in units {
        for (d, f, _) in displays.iter() {
            parts.push(format!("{d} = {f} x {unit}"));
        }
    }
    parts.join("; ")
}

/// docs/FMU.md's variable table (markdown): the built-in SH-2F's.
pub fn variables_markdown() -> String {
    variables_markdown_for(&Table::sh2f())
}

/// An aircraft's variable table (markdown), one row per variable in model-description order.
pub fn variables_markdown_for(table: &Table) -> String {
    let esc = |s: &str| s.replace('|', "\\|");
    let mut s = String::from("| name | vr | kind | unit | start | meaning and sign |\n|---|---|---|---|---|---|\n");
    for v in &table.variables {
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            v.name,
            v.vr,
            kind_text(v),
            esc(&unit_text(v)),
            start_text(v),
            esc(&v.description)
        ));
    }
    s
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// Inline markdown: `code` spans and escaped pipes.
fn inline_html(s: &str) -> String {
    let s = html_escape(&s.replace("\\|", "|"));
    let mut out = String::new();
    for (i, part) in s.split('`').enumerate() {
        if i % 2 == 1 {
            out.push_str(&format!("<code>{part}</code>"));
        } else {
            out.push_str(part);
        }
    }
    out
}

/// Splits a markdown table row on pipes that are not escaped.
fn cells(row: &str) -> Vec<String> {
    let inner = row.trim().trim_start_matches('|').trim_end_matches('|');
    let mut out = vec![String::new()];
    let mut chars = inner.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&'|') => {
                out.last_mut().expect("one cell").push_str("\\|");
                chars.next();
            }
            '|' => out.push(String::new()),
            _ => out.last_mut().expect("one cell").push(c),
        }
    }
    out.iter().map(|c| c.trim().to_string()).collect()
}

/// Paragraphs, bullet lists and tables of simple markdown as HTML.
pub fn markdown_html(md: &str) -> String {
    let mut html = String::new();
    let mut table: Vec<Vec<String>> = Vec::new();
    let mut para: Vec<&str> = Vec::new();
    let mut list: Vec<String> = Vec::new();
    let flush = |html: &mut String, table: &mut Vec<Vec<String>>, para: &mut Vec<&str>, list: &mut Vec<String>| {
        if !para.is_empty() {
            html.push_str(&format!("<p>{}</p>\n", inline_html(&para.join(" "))));
            para.clear();
        }
        if !list.is_empty() {
            html.push_str("<ul>\n");
            for item in list.iter() {
                html.push_str(&format!("<li>{}</li>\n", inline_html(item)));
            }
            html.push_str("</ul>\n");
            list.clear();
        }
        if !table.is_empty() {
            html.push_str("<table>\n");
            for (i, row) in table.iter().enumerate() {
                let tag = if i == 0 { "th" } else { "td" };
                html.push_str("<tr>");
                for c in row {
                    html.push_str(&format!("<{tag}>{}</{tag}>", inline_html(c)));
                }
                html.push_str("</tr>\n");
            }
            html.push_str("</table>\n");
            table.clear();
        }
    };
    for line in md.lines() {
        let t = line.trim();
        if t.starts_with('|') {
            if !para.is_empty() || !list.is_empty() {
                flush(&mut html, &mut Vec::new(), &mut para, &mut list);
            }
            let row = cells(t);
            if !row.iter().all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':')) {
                table.push(row);
            }
        } else if let Some(item) = t.strip_prefix("- ") {
            if !table.is_empty() || !para.is_empty() {
                flush(&mut html, &mut table, &mut para, &mut Vec::new());
            }
            list.push(item.to_string());
        } else if t.is_empty() {
            flush(&mut html, &mut table, &mut para, &mut list);
        } else if !list.is_empty() && line.starts_with("  ") {
            let last = list.last_mut().expect("non-empty");
            last.push(' ');
            last.push_str(t);
        } else {
            if !table.is_empty() || !list.is_empty() {
                flush(&mut html, &mut table, &mut Vec::new(), &mut list);
            }
            para.push(t);
        }
    }
    flush(&mut html, &mut table, &mut para, &mut list);
    html
}

fn variables_html(variables: &[TableVariable]) -> String {
    let mut s = String::from(
        "<table>\n<tr><th>name</th><th>vr</th><th>kind</th><th>unit</th><th>start</th><th>meaning and sign</th></tr>\n",
    );
    for v in variables {
        s.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            v.vr,
            kind_text(v),
            html_escape(&unit_text(v)),
            start_text(v),
            html_escape(&v.description)
        ));
    }
    s.push_str("</table>\n");
    s
}

/// The default FMU's `documentation/index.html` (linux64 only); `glibc` is the binary's newest glibc symbol
/// version, when known.
pub fn index_html(glibc: Option<&str>) -> String {
    index_html_for(&Table::sh2f(), DEFAULT_RESOURCE, glibc, false)
}

/// The binary line of "Limits": Linux with its glibc (when known), and Windows when the FMU ships it.
fn platform_html(glibc: Option<&str>, win64: bool) -> String {
    let mut platform = match glibc {
        Some(v) => format!(
            "Linux x86_64 (<code>binaries/linux64</code>) with glibc {v} or newer (the newest glibc symbol version the binary uses)"
        ),
        None => "Linux x86_64 (<code>binaries/linux64</code>)".to_string(),
    };
    if win64 {
        platform.push_str(" and Windows x86_64 (<code>binaries/win64</code>, Windows 10 or newer)");
    }
    platform
}

/// A documentation page: the common head and style, a title and the body.
pub fn page(title: &str, body: &str) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.4}}table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:0.2em 0.5em;vertical-align:top;text-align:left}}code{{font-size:95%}}</style>
</head><body>
{body}</body></html>
"#
    )
}

/// The frames-and-signs list both FMUs share: the ship outputs are the helicopter's inputs.
const FRAMES_HTML: &str = "<li>Right-handed everywhere: x forward, y to port (left), z up.</li>
<li>Ship roll positive = starboard side down; ship pitch positive = bow down (pitch applied before roll).</li>
<li>Deck accelerations are in deck axes at the motion-measurement point, gravity excluded; +y = deck accelerating to port.</li>
<li>Wind direction = where the relative wind comes from, from the bow, positive toward port (pi/2 = port beam).</li>";

/// `documentation/index.html` of the FMU whose variables are `table` and whose aircraft data file is
/// `resources/<resource>`.
pub fn index_html_for(table: &Table, resource: &str, glibc: Option<&str>, win64: bool) -> String {
    let count = |c: Causality| table.with_causality(c).count();
    let lashings = if table.lashing_names.is_empty() {
        "The file lists no lashings.".to_string()
    } else {
        format!(
            "With <code>securing.lashed</code> true its lashings ({}) hold the helicopter down, tension only: \
             <code>lashing.*.tension</code> and <code>securing.margin</code> report them.",
            html_escape(&table.lashing_names.join(", "))
        )
    };
    let sh2f = table.guid == helideck::models::helideck::fmu::variables::GUID;
    let eta = if sh2f {
        "friction-utilisation factor fitted to the reference data"
    } else {
        "friction-utilisation factor from the aircraft data file"
    };
    let criterion = if table.start_values().integer[helideck::models::helideck::fmu::variables::slot::SLIDE_CRITERION]
        == 1
    {
        "by default the slide criterion is lumped over the gear, |F_xy| against eta mu N (<code>slide.criterion</code> = 2 \
         judges each tyre within its own capacity and law)"
    } else {
        "by default the slide criterion is per tyre: the helicopter slides when no tyre forces within each tyre's eta mu N \
         and law (braked, locked, castoring) hold the in-plane load and yaw moment (<code>slide.criterion</code> = 1: \
         lumped over the gear)"
    };
    let past_liftoff = if table.gear_names.len() >= 4 {
        "With four or more contact points a point whose load would pull is taken off the deck and the rest re-solved \
         while they give a stable support (MODEL.md section 10); when the support is lost the last supported solution \
         is reported and the status is tipping."
    } else {
        "Past lift-off nothing is simulated: the lifted wheel reports 0, the others carry the load, and \
         <code>helo.*</code> report the onset values; the status is tipping."
    };
    let data_origin = if sh2f {
        "Inertias and the stopped/folded-rotor aerodynamics are estimates (marked in the data file); the turning-rotor and fuselage terms are fitted to the reference tables."
    } else {
        "Every number of the aircraft data carries its origin (public data, fit or estimate) in the data file; the \
         reference tables helideck is calibrated against are the SH-2F's, not this aircraft's."
    };
    let body = format!(
        r#"<h1>helideck {version}: helicopter on a moving ship deck (FMI 2.0 Co-Simulation)</h1>
<p>{about}.</p>
<p>The aircraft is the {aircraft}, on {gear_count} landing-gear contact points ({gears}) on a
deck that rolls, pitches and accelerates in a steady wind. {lashings} Two modes (<code>model.mode</code>):</p>
<ul>
<li>1, quasi-steady (the default): every communication step the FMU solves the equilibrium of the rigid
helicopter on its linear gear springs under gravity, ship-motion inertia and aerodynamics (fuselage plus the
turning, stopped or folded rotor), and reports the wheel loads, the helicopter's attitude on its gear,
whether it slides or a wheel lifts off, how far it is from each (margins), and the ship roll at which each
would start.</li>
<li>2, dynamic: the FMU integrates the helicopter's motion over the deck through time (a 6-DOF rigid body in
the deck's moving frame, gear springs and oleo dampers with one-sided contact, stick-slip tyres, lashings
that go slack and break): the tyres stick and slip, the helicopter slides (<code>slide.distance</code>),
wheels lift, it tips over (status 4, latched) or, with <code>landing.sinkRate</code> &gt; 0, lands.</li>
</ul>
<p>The aircraft data (every number with its origin) is <code>resources/{resource}</code>, read at
instantiation; the FMU's GUID follows from that file's bytes, so a changed file is refused.</p>

<h2>Frames and signs</h2>
<ul>
{frames}
<li>Gear forces are the deck's force on the helicopter in helicopter-on-deck axes: normal = +z, side = y (+ to port), drag = x (+ forward).</li>
<li>SI units throughout; display units deg, deg/s, deg/s2, kn, lbf and gn (standard gravity) are declared for tools.</li>
</ul>

<h2>Semantics</h2>
<ul>
<li>Inputs set before <code>fmi2DoStep(t, h)</code> hold over the step. Quasi-steady mode: the outputs after it
are the equilibrium for them. Dynamic mode: the motion is integrated over the step in equal internal steps no
longer than <code>dynamic.stepSize</code>, and the outputs are the state at <code>t + h</code>; a
<code>dynamic.stepSize</code> too long for the gear's stiffest mode is refused, never integrated.
A set between steps changes no output until the next step. Any step size (variable steps too); no stop time needed.</li>
<li>In Initialization Mode outputs are computed on demand from the present inputs and parameters. The
dynamic mode starts at rest in the quasi-steady equilibrium of the initial inputs, or in a touchdown.</li>
<li><code>ship.differentiateAngles</code> derives rates and accelerations from successive <code>ship.roll</code>/<code>ship.pitch</code>
by backward differences over the previous step (rates 0 on the first step, accelerations 0 on the first two).</li>
<li><code>output.limits</code> switches the limit-angle search (<code>limit.*</code>; <code>limit.valid</code> false when off).</li>
<li>FMU state: get/set and serialize (a versioned, checksummed {size}-byte record, the dynamic motion included, that a fresh instance restores bit for bit).</li>
<li>DefaultExperiment step {step} s. GUID <code>{guid}</code>.</li>
</ul>

<h2>Variables ({inputs} inputs, {params} parameters, {outputs} outputs)</h2>
<p>Display units (display value = factor x SI value): {displays}.</p>
{variables}

<h2>Limits of the model</h2>
<ul>
<li>Quasi-steady mode: no gear or helicopter dynamics. Gear natural frequencies are far above ship-motion frequencies, so each step is a static equilibrium.
Sliding is a verdict, not a motion: loads are those of the tyres holding; {criterion} ({eta}).
{past_liftoff}</li>
<li>Dynamic mode: a rigid airframe on its gear; gear damping is estimated where the data file gives none;
static and kinetic friction are equal; inputs are held, not interpolated, over a communication step; a
tip-over is latched when the c.g. passes the line of the wheels still on the deck, not followed further.</li>
<li>Limit angles are searched within 60 deg either side of a level deck.</li>
<li>{data_origin}</li>
<li>Binary: {platform}.</li>
</ul>

<h2>Behaviour under misuse</h2>
{misuse}"#,
        version = env!("CARGO_PKG_VERSION"),
        about = html_escape(&table.description),
        aircraft = html_escape(&table.aircraft_name),
        gear_count = table.gear_names.len(),
        gears = html_escape(&table.gear_names.join(", ")),
        lashings = lashings,
        resource = resource,
        frames = FRAMES_HTML,
        size = helideck::models::helideck::fmu::SERIALIZED_STATE_SIZE,
        step = DEFAULT_STEP_SIZE,
        guid = table.guid,
        inputs = count(Causality::Input),
        params = count(Causality::Parameter),
        outputs = count(Causality::Output),
        variables = variables_html(&table.variables),
        displays = display_units_text(),
        misuse = helideck_misuse_html(),
        platform = platform_html(glibc, win64),
    );
    page("helideck FMU", &body)
}

/// The shipmotion FMU's `documentation/index.html`, for a binary needing `glibc` (when known) and an FMU
/// that also ships `binaries/win64` when `win64`.
pub fn shipmotion_index_html(glibc: Option<&str>, win64: bool) -> String {
    use helideck::fmi::FmiModel;

    let model = shipmotion::ShipMotion::new();
    let variables = model.variables();
    let count = |c: Causality| variables.iter().filter(|v| v.causality == c).count();
    let body = format!(
        r#"<h1>shipmotion {version}: synthetic deck motion of a frigate (FMI 2.0 Co-Simulation)</h1>
<p>The deck motion at a frigate's landing spot in a seaway, and the relative wind over its deck: the
ship-motion generator of helideck (<code>helideck motion</code>) as an FMU, so that a co-simulation master runs
the ship beside the helicopter (<code>helideck.fmu</code>). Its outputs carry exactly the names, units and
frames of helideck's inputs, so a system connects them by name (the SSP system
<code>helideck-frigate.ssp</code> that <code>helideck package</code> writes does).</p>

<h2>Model</h2>
<ul>
<li>Sea: a Bretschneider spectrum, <code>S(w) = (5/16) Hs^2 wp^4 w^-5 exp(-(5/4) (wp/w)^4)</code>; a NATO
sea state gives the most probable significant wave height Hs and peak period Tp of the open-ocean table
(Bales 1983), which <code>sea.significantWaveHeight</code> and <code>sea.peakPeriod</code> override.
Long-crested, at <code>ship.headingToWaves</code> (pi = head seas, pi/2 beam seas from port, 0 following).</li>
<li>Ship: a frigate of FFG-7 class dimensions (124 m x 13.7 m), linear roll, pitch and heave responses
(second-order systems on the encounter frequency, effective wave slope, waterplane averaging), at
<code>ship.speed</code>; the landing spot 45 m aft of the motion centre and 5 m up. Natural periods and
damping are estimates.</li>
<li>Time series: a random-phase superposition of 256 components, the phases drawn from
<code>sea.seed</code> with an integer-only generator, so a seed gives the same record on every machine.
Rates and accelerations are the components' analytic derivatives; the deck acceleration at the spot
includes the rotational terms, gravity excluded.</li>
<li>Wind: the relative wind over the deck is the vector sum of the true wind (<code>wind.trueSpeed</code>,
<code>wind.trueDirection</code>, from the bow) and the ship's own speed.</li>
</ul>

<h2>Frames and signs</h2>
<ul>
{frames}
<li>SI units throughout; display units deg, deg/s, deg/s2, kn and gn (standard gravity) are declared for tools.</li>
</ul>

<h2>Semantics</h2>
<ul>
<li>The outputs at a communication point <code>t</code> are the record's sample at <code>t</code>: the
same values as <code>helideck motion</code>'s record for the same seed and parameters, bit for bit at the same
times, whatever the step size. Before the first step they are the sample at the start time. A master's sum
of steps drifts by ulps: a step's end within 1e-7 s of the microsecond grid (or of a multiple of the step) is
read on that grid, so libcosim's integer-nanosecond time and fmpy's and ecos's sums of steps give the same
outputs.</li>
<li>The seaway parameters are fixed (they choose the record); the true wind is tunable while stepping.</li>
<li>The generator (a few kB) is drawn when the outputs are first needed after the fixed parameters are set;
a step only evaluates it and allocates nothing.</li>
<li>FMU state: get/set and serialize (a versioned, checksummed record that a fresh instance restores bit for bit).</li>
<li>DefaultExperiment step {step} s. GUID <code>{guid}</code>.</li>
</ul>

<h2>Variables ({params} parameters, {outputs} outputs)</h2>
<p>Display units (display value = factor x SI value): {displays}.</p>
{variables_html}

<h2>Limits of the model</h2>
<ul>
<li>A linear seakeeping approximation: no roll-damping nonlinearity, no sway, surge or yaw (leaving out sway
overstates the lateral deck load in long beam waves, the conservative side).</li>
<li>One ship, built in; long-crested seas (the <code>helideck motion</code> command also spreads them).</li>
<li>Times within +-1e9 s of zero (the phases w t keep their precision there).</li>
<li>Binary: {platform}.</li>
</ul>

<h2>Behaviour under misuse</h2>
{misuse}"#,
        version = env!("CARGO_PKG_VERSION"),
        frames = FRAMES_HTML,
        step = shipmotion::DEFAULT_STEP_SIZE,
        guid = shipmotion::GUID,
        params = count(Causality::Parameter),
        outputs = count(Causality::Output),
        displays = display_units_text_of(shipmotion::UNITS),
        variables_html = variables_html(variables),
        platform = platform_html(glibc, win64),
        misuse = ship_misuse_html(),
    );
    page("shipmotion FMU", &body)
}
