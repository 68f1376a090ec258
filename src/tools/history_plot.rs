//! The PNG of a time-history run: deck roll, wheel normal loads and margins over time; sliding and
//! lift-off intervals shaded on every panel, their samples and starts marked on the roll panel.

use helideck::analysis::simulate::{Record, Summary, intervals};
use plotters::prelude::*;
use std::error::Error;

use super::ToolError;
use super::output::Target;
use super::png::Area;
use super::time_panels::{
    Chart, GEAR_COLOURS, LIFTOFF, PanelStyle, SLIDE, chart as panel, events, legend, range, shade,
};
use super::units::n_to_lbf;

/// A tick label with one decimal and no negative zero.
fn tick(v: f64) -> String {
    let s = format!("{v:.1}");
    if s == "-0.0" { "0.0".into() } else { s }
}

const STYLE: PanelStyle = PanelStyle { y_label_px: 70, tick };

/// Draws the three-panel figure (1400 x 1050 px) to `target` (PNG); `gears` names the aircraft's gears
/// in file order (one wheel-load line each, labelled with its FMU variable).
pub fn draw(
    target: &mut Target,
    outputs: &[Record],
    summary: &Summary,
    label: &str,
    gears: &[String],
) -> Result<(), ToolError> {
    let path = target.path().display().to_string();
    super::png::write(target, (1400, 1050), |root| {
        panels(root, outputs, summary, label, gears).map_err(|e| ToolError::new(format!("{path}: drawing failed: {e}")))
    })
}

fn panels(
    root: &Area<'_>,
    outputs: &[Record],
    summary: &Summary,
    label: &str,
    gears: &[String],
) -> Result<(), Box<dyn Error>> {
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(60);
    title.draw(&Text::new(
        format!("helideck simulate: {label}"),
        (20, 10),
        ("sans-serif", 18).into_font().color(&BLACK),
    ))?;
    let events = match (summary.first_slide_s, summary.first_liftoff_s) {
        (None, None) => "no sliding, no lift-off".to_string(),
        _ => format!(
            "shaded: sliding (orange, {}, first at {}), wheel lift-off (red, {}, first at {}); time at risk {:.1} s ({:.2} %)",
            events(summary.slide_events),
            summary.first_slide_s.map_or("-".into(), |t| format!("{t:.1} s")),
            events(summary.liftoff_events),
            summary.first_liftoff_s.map_or("-".into(), |t| format!("{t:.1} s")),
            summary.time_at_risk_s,
            100.0 * summary.risk_fraction
        ),
    };
    title.draw(&Text::new(events, (20, 36), ("sans-serif", 16).into_font().color(&RGBColor(60, 60, 60))))?;

    let panels = body.split_evenly((3, 1));
    let t0 = outputs.first().map_or(0.0, |o| o.time_s);
    let t1 = outputs.last().map_or(1.0, |o| o.time_s).max(t0 + 1e-6);
    let (slides, lifts) = (
        intervals(outputs, |o| o.result.assessment.slide_active),
        intervals(outputs, |o| o.result.assessment.liftoff_active),
    );

    // Panel 1: deck roll, samples in an event marked.
    let (r0, r1) = range(outputs.iter().map(|o| o.ship_roll_rad().to_degrees()), 0.1);
    let mut chart = panel(&panels[0], STYLE, (t0, t1), (r0, r1), "time, s", "ship roll, deg (+ stbd down)")?;
    shade_events(&mut chart, &slides, &lifts, (r0, r1))?;
    chart
        .draw_series(LineSeries::new(
            outputs.iter().map(|o| (o.time_s, o.ship_roll_rad().to_degrees())),
            BLUE.stroke_width(1),
        ))?
        .label("ship.roll")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .draw_series(
            outputs
                .iter()
                .filter(|o| o.result.assessment.slide_active && !o.result.assessment.liftoff_active)
                .map(|o| Circle::new((o.time_s, o.ship_roll_rad().to_degrees()), 4, SLIDE.filled())),
        )?
        .label("sliding (slide.active)")
        .legend(|(x, y)| Circle::new((x + 10, y), 4, SLIDE.filled()));
    chart
        .draw_series(
            outputs
                .iter()
                .filter(|o| o.result.assessment.liftoff_active)
                .map(|o| Circle::new((o.time_s, o.ship_roll_rad().to_degrees()), 4, LIFTOFF.filled())),
        )?
        .label("wheel off (liftoff.active)")
        .legend(|(x, y)| Circle::new((x + 10, y), 4, LIFTOFF.filled()));
    // event starts: triangles along the top edge, so that a short event in a long record is seen
    let top = r1 - 0.04 * (r1 - r0);
    chart.draw_series(slides.iter().map(|(a, _)| TriangleMarker::new((*a, top), 7, SLIDE.filled())))?;
    chart.draw_series(lifts.iter().map(|(a, _)| TriangleMarker::new((*a, top), 7, LIFTOFF.filled())))?;
    legend(&mut chart, SeriesLabelPosition::UpperRight)?;

    // Panel 2: wheel normal loads.
    let loads = |o: &Record, i: usize| n_to_lbf(o.result.assessment.gear_force_n[i].z);
    let n = gears.len().min(GEAR_COLOURS.len());
    let (l0, l1) = range(outputs.iter().flat_map(|o| (0..n).map(move |i| loads(o, i))), 0.08);
    let (l0, l1) = (l0.min(0.0), l1);
    let mut chart = panel(&panels[1], STYLE, (t0, t1), (l0, l1), "time, s", "wheel normal load, lbf")?;
    shade_events(&mut chart, &slides, &lifts, (l0, l1))?;
    for (i, (gear, colour)) in gears.iter().zip(GEAR_COLOURS).enumerate() {
        chart
            .draw_series(LineSeries::new(outputs.iter().map(|o| (o.time_s, loads(o, i))), colour.stroke_width(1)))?
            .label(format!("gear.{gear}.normalForce"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight)?;

    // Panel 3: margins (shown down to -1; the model clamps them at -1000).
    let m0 = outputs
        .iter()
        .flat_map(|o| [o.result.assessment.margins.slide, o.result.assessment.margins.liftoff])
        .fold(1.0, f64::min)
        .max(-1.0)
        - 0.05;
    let mut chart = panel(&panels[2], STYLE, (t0, t1), (m0, 1.05), "time, s", "margin (0 = at the limit)")?;
    shade_events(&mut chart, &slides, &lifts, (m0, 1.05))?;
    chart.draw_series(LineSeries::new([(t0, 0.0), (t1, 0.0)], BLACK.stroke_width(1)))?;
    for (name, colour, f) in [
        ("slide.margin", SLIDE, (|o: &Record| o.result.assessment.margins.slide) as fn(&Record) -> f64),
        ("liftoff.margin", LIFTOFF, |o: &Record| o.result.assessment.margins.liftoff),
    ] {
        chart
            .draw_series(LineSeries::new(outputs.iter().map(|o| (o.time_s, f(o).max(m0))), colour.stroke_width(1)))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    legend(&mut chart, SeriesLabelPosition::LowerRight)?;
    root.present()?;
    Ok(())
}

/// Shades the sliding and lift-off intervals across a panel (an instant gets a visible sliver, 1/400 of
/// the time axis).
fn shade_events(
    chart: &mut Chart<'_, '_>,
    slides: &[(f64, f64)],
    lifts: &[(f64, f64)],
    y: (f64, f64),
) -> Result<(), Box<dyn Error>> {
    shade(chart, slides, SLIDE, y, 400.0)?;
    shade(chart, lifts, LIFTOFF, y, 400.0)
}
