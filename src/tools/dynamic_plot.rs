//! The PNGs of the dynamic mode: a run (deck roll, wheel loads, slide distance, events marked), a
//! touchdown (gear loads, c.g. height and sink speed through the first second) and the comparison with
//! the quasi-steady verdict on the same record. Drawing only: the numbers come from src/analysis.

use helideck::analysis::dynamic::{Comparison, DynamicSummary};
use helideck::analysis::simulate::{Record, intervals};
use plotters::prelude::*;
use std::error::Error;

use super::ToolError;
use super::output::Target;
use super::png::Area;
use super::time_panels::{self, Chart, GEAR_COLOURS, LIFTOFF, PanelStyle, SLIDE, events, legend, range};
use super::units::n_to_lbf;

const PARTIAL: RGBColor = RGBColor(230, 210, 0);
const DYN: RGBColor = RGBColor(0, 90, 200);

/// A tick label: whole numbers from 100 up, else two decimals; no negative zero.
fn tick(v: f64) -> String {
    let s = if v.abs() >= 100.0 { format!("{v:.0}") } else { format!("{v:.2}") };
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') { s.trim_start_matches('-').into() } else { s }
}

const STYLE: PanelStyle = PanelStyle { y_label_px: 80, tick };

fn chart<'a, 'b>(
    area: &'a Area<'b>,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: &str,
    y_desc: &str,
) -> Result<Chart<'a, 'b>, Box<dyn Error>> {
    time_panels::chart(area, STYLE, x, y, x_desc, y_desc)
}

/// Shades intervals (an instant gets a visible sliver, 1/500 of the time axis).
fn shade(c: &mut Chart<'_, '_>, iv: &[(f64, f64)], colour: RGBColor, y: (f64, f64)) -> Result<(), Box<dyn Error>> {
    time_panels::shade(c, iv, colour, y, 500.0)
}

fn title(root: &Area<'_>, line1: &str, line2: &str) -> Result<(), Box<dyn Error>> {
    root.draw(&Text::new(line1.to_string(), (20, 10), ("sans-serif", 18).into_font().color(&BLACK)))?;
    root.draw(&Text::new(line2.to_string(), (20, 36), ("sans-serif", 16).into_font().color(&RGBColor(60, 60, 60))))?;
    Ok(())
}

fn write(target: &mut Target, draw: impl FnOnce(&Area<'_>) -> Result<(), Box<dyn Error>>) -> Result<(), ToolError> {
    let path = target.path().display().to_string();
    super::png::write(target, (1400, 1050), |root| {
        draw(root).map_err(|e| ToolError::new(format!("{path}: drawing failed: {e}")))
    })
}

fn dyn_of(o: &Record) -> helideck::models::helideck::DynamicReport {
    o.result.dynamic.expect("a dynamic-mode record")
}

/// Cumulative path of the c.g. over the deck while gross sliding, m, per record (the summary's sum).
fn slide_path(outputs: &[Record]) -> Vec<f64> {
    let mut path = 0.0;
    let mut v = Vec::with_capacity(outputs.len());
    for (k, o) in outputs.iter().enumerate() {
        let d = dyn_of(o);
        if d.slide_active && k > 0 {
            path += (d.displacement_m.xy() - dyn_of(&outputs[k - 1]).displacement_m.xy()).norm();
        }
        v.push(path);
    }
    v
}

/// A dynamic-mode run: deck roll with the events shaded (gross slide, partial slip, wheel off) and the
/// tip-over marked, wheel normal loads, slide distance and the path slid.
pub fn draw_dynamic(
    target: &mut Target,
    outputs: &[Record],
    d: &DynamicSummary,
    label: &str,
    gears: &[String],
) -> Result<(), ToolError> {
    write(target, |root| {
        root.fill(&WHITE)?;
        let (top, body) = root.split_vertically(60);
        let events = format!(
            "shaded: gross slide (orange, {}, {:.3} m of path), partial slip (yellow), wheel off (red, {}){}",
            events(d.slide_events.len()),
            d.total_slide_m,
            events(d.wheel_off.len()),
            d.tipped_over_s.map_or(String::new(), |t| format!("; tipped over at {t:.1} s (black line)"))
        );
        title(&top, &format!("helideck simulate --mode dynamic: {label}"), &events)?;
        let panels = body.split_evenly((3, 1));
        let t0 = outputs.first().map_or(0.0, |o| o.time_s);
        let t1 = outputs.last().map_or(1.0, |o| o.time_s).max(t0 + 1e-6);
        let slides = intervals(outputs, |o| dyn_of(o).slide_active);
        let partial = intervals(outputs, |o| {
            let x = dyn_of(o);
            x.slipping != 0 && !x.slide_active
        });
        let lifts = intervals(outputs, |o| dyn_of(o).liftoff_active);
        let mark = |c: &mut Chart<'_, '_>, y: (f64, f64)| -> Result<(), Box<dyn Error>> {
            shade(c, &partial, PARTIAL, y)?;
            shade(c, &slides, SLIDE, y)?;
            shade(c, &lifts, LIFTOFF, y)?;
            if let Some(t) = d.tipped_over_s {
                c.draw_series(LineSeries::new([(t, y.0), (t, y.1)], BLACK.stroke_width(3)))?;
            }
            Ok(())
        };

        let y = range(
            outputs.iter().flat_map(|o| [o.ship_roll_rad().to_degrees(), dyn_of(o).attitude_rpy_rad.x.to_degrees()]),
            0.1,
        );
        let mut c = chart(&panels[0], (t0, t1), y, "time, s", "roll, deg (+ stbd down)")?;
        mark(&mut c, y)?;
        c.draw_series(LineSeries::new(
            outputs.iter().map(|o| (o.time_s, o.ship_roll_rad().to_degrees())),
            BLUE.stroke_width(1),
        ))?
        .label("ship.roll")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        c.draw_series(LineSeries::new(
            outputs.iter().map(|o| (o.time_s, dyn_of(o).attitude_rpy_rad.x.to_degrees())),
            BLACK.stroke_width(1),
        ))?
        .label("helo.roll (on the deck)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        legend(&mut c, SeriesLabelPosition::UpperRight)?;

        let n = gears.len().min(GEAR_COLOURS.len());
        let y = range(outputs.iter().flat_map(|o| o.gear_forces()[..n].iter().map(|f| n_to_lbf(f.z))), 0.08);
        let y = (y.0.min(0.0), y.1);
        let mut c = chart(&panels[1], (t0, t1), y, "time, s", "wheel normal load, lbf")?;
        mark(&mut c, y)?;
        for (i, (g, colour)) in gears.iter().zip(GEAR_COLOURS).enumerate() {
            c.draw_series(LineSeries::new(
                outputs.iter().map(|o| (o.time_s, n_to_lbf(o.gear_forces()[i].z))),
                colour.stroke_width(1),
            ))?
            .label(format!("gear.{g}.normalForce"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        }
        legend(&mut c, SeriesLabelPosition::UpperRight)?;

        let path = slide_path(outputs);
        let y =
            range(path.iter().copied().chain(outputs.iter().map(|o| dyn_of(o).slide_distance_m)).chain([0.0]), 0.08);
        let mut c = chart(&panels[2], (t0, t1), y, "time, s", "m")?;
        mark(&mut c, y)?;
        c.draw_series(LineSeries::new(
            outputs.iter().map(|o| (o.time_s, dyn_of(o).slide_distance_m)),
            DYN.stroke_width(2),
        ))?
        .label("slide.distance (from the start)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], DYN));
        c.draw_series(LineSeries::new(outputs.iter().zip(&path).map(|(o, p)| (o.time_s, *p)), SLIDE.stroke_width(2)))?
            .label("path slid (gross slides, summed)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], SLIDE));
        legend(&mut c, SeriesLabelPosition::UpperLeft)?;
        root.present()?;
        Ok(())
    })
}

/// A touchdown (`--sink-rate`): gear normal loads with their static loads dashed, c.g. height and
/// vertical speed over the deck, through the trace (time from the start).
pub fn draw_touchdown(target: &mut Target, trace: &[Record], label: &str, gears: &[String]) -> Result<(), ToolError> {
    write(target, |root| {
        root.fill(&WHITE)?;
        let (top, body) = root.split_vertically(60);
        let t0 = trace.first().map_or(0.0, |o| o.time_s);
        let t1 = trace.last().map_or(1.0, |o| o.time_s - t0).max(1e-6);
        let n = gears.len().min(GEAR_COLOURS.len());
        let statics: Vec<f64> = trace
            .first()
            .map_or(Vec::new(), |o| o.result.assessment.gear_forces().iter().map(|f| n_to_lbf(f.z)).collect());
        title(
            &top,
            &format!("helideck simulate --mode dynamic --sink-rate: {label}"),
            "gear normal loads through the first second (dashed: the static loads of the same inputs), c.g. height and sink speed over the deck",
        )?;
        let panels = body.split_evenly((3, 1));
        let y = range(
            trace
                .iter()
                .flat_map(|o| o.gear_forces()[..n].iter().map(|f| n_to_lbf(f.z)))
                .chain(statics.iter().copied()),
            0.08,
        );
        let y = (y.0.min(0.0), y.1);
        let mut c = chart(&panels[0], (0.0, t1), y, "time from the start, s", "gear normal load, lbf")?;
        for (i, (g, colour)) in gears.iter().zip(GEAR_COLOURS).enumerate() {
            c.draw_series(LineSeries::new(
                trace.iter().map(|o| (o.time_s - t0, n_to_lbf(o.gear_forces()[i].z))),
                colour.stroke_width(2),
            ))?
            .label(format!("gear.{g}.normalForce"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
            if let Some(s) = statics.get(i) {
                c.draw_series(DashedLineSeries::new([(0.0, *s), (t1, *s)], 8, 6, colour.stroke_width(1)))?;
            }
        }
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        let y = range(trace.iter().map(|o| dyn_of(o).displacement_m.z), 0.08);
        let mut c = chart(&panels[1], (0.0, t1), y, "time from the start, s", "helo.z, m (H axes, + up)")?;
        c.draw_series(LineSeries::new(
            trace.iter().map(|o| (o.time_s - t0, dyn_of(o).displacement_m.z)),
            DYN.stroke_width(2),
        ))?
        .label("helo.z (c.g. displacement)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], DYN));
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        let y = range(trace.iter().map(|o| dyn_of(o).velocity_mps.z), 0.08);
        let mut c = chart(&panels[2], (0.0, t1), y, "time from the start, s", "helo.vz, m/s (H axes, + up)")?;
        c.draw_series(LineSeries::new([(0.0, 0.0), (t1, 0.0)], BLACK.stroke_width(1)))?;
        c.draw_series(LineSeries::new(
            trace.iter().map(|o| (o.time_s - t0, dyn_of(o).velocity_mps.z)),
            LIFTOFF.stroke_width(2),
        ))?
        .label("helo.vz (c.g. velocity)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], LIFTOFF));
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        root.present()?;
        Ok(())
    })
}

/// `--mode both`: the quasi-steady "sliding" instants next to what the dynamic mode slid.
pub fn draw_comparison(
    target: &mut Target,
    qs: &[Record],
    dynamic: &[Record],
    cmp: &Comparison,
    label: &str,
) -> Result<(), ToolError> {
    write(target, |root| {
        root.fill(&WHITE)?;
        let (top, body) = root.split_vertically(60);
        title(
            &top,
            &format!("helideck simulate --mode both: {label}"),
            &format!(
                "quasi-steady sliding (orange): {}, {:.1} s;  dynamic gross slides (blue): {}, {:.1} s, {:.3} m of path",
                events(cmp.qs_slide_events),
                cmp.qs_slide_time_s,
                events(cmp.dynamic.slide_events.len()),
                cmp.dyn_slide_time_s,
                cmp.dynamic.total_slide_m
            ),
        )?;
        let panels = body.split_evenly((3, 1));
        let t0 = qs.first().map_or(0.0, |o| o.time_s);
        let t1 = qs.last().map_or(1.0, |o| o.time_s).max(t0 + 1e-6);
        let qs_slides = intervals(qs, |o| o.reported().slide_active);
        let dyn_slides = intervals(dynamic, |o| o.reported().slide_active);
        let mark = |c: &mut Chart<'_, '_>, y: (f64, f64)| -> Result<(), Box<dyn Error>> {
            let mid = 0.5 * (y.0 + y.1);
            shade(c, &qs_slides, SLIDE, (mid, y.1))?;
            shade(c, &dyn_slides, DYN, (y.0, mid))
        };

        let y = range(qs.iter().map(|o| o.ship_roll_rad().to_degrees()), 0.1);
        let mut c = chart(&panels[0], (t0, t1), y, "time, s", "ship roll, deg")?;
        mark(&mut c, y)?;
        c.draw_series(LineSeries::new(
            qs.iter().map(|o| (o.time_s, o.ship_roll_rad().to_degrees())),
            BLACK.stroke_width(1),
        ))?
        .label("ship.roll (upper band: quasi-steady sliding, lower: dynamic sliding)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        c.draw_series(
            qs.iter()
                .filter(|o| o.reported().slide_active)
                .map(|o| Circle::new((o.time_s, o.ship_roll_rad().to_degrees()), 3, SLIDE.filled())),
        )?
        .label("quasi-steady slide.active")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, SLIDE.filled()));
        legend(&mut c, SeriesLabelPosition::UpperRight)?;

        let path = slide_path(dynamic);
        let y =
            range(path.iter().copied().chain(dynamic.iter().map(|o| dyn_of(o).slide_distance_m)).chain([0.0]), 0.08);
        let mut c = chart(&panels[1], (t0, t1), y, "time, s", "m")?;
        mark(&mut c, y)?;
        c.draw_series(LineSeries::new(dynamic.iter().zip(&path).map(|(o, p)| (o.time_s, *p)), DYN.stroke_width(2)))?
            .label("dynamic: path slid (summed)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], DYN));
        c.draw_series(LineSeries::new(
            dynamic.iter().map(|o| (o.time_s, dyn_of(o).slide_distance_m)),
            GEAR_COLOURS[2].stroke_width(1),
        ))?
        .label("dynamic: slide.distance (from the start)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GEAR_COLOURS[2]));
        legend(&mut c, SeriesLabelPosition::UpperLeft)?;

        let lo = qs.iter().chain(dynamic).map(|o| o.reported().slide_margin).fold(1.0, f64::min).max(-1.0) - 0.05;
        let y = (lo, 1.05);
        let mut c = chart(&panels[2], (t0, t1), y, "time, s", "slide margin (0 = at the limit)")?;
        mark(&mut c, y)?;
        c.draw_series(LineSeries::new([(t0, 0.0), (t1, 0.0)], BLACK.stroke_width(1)))?;
        c.draw_series(LineSeries::new(
            qs.iter().map(|o| (o.time_s, o.reported().slide_margin.max(lo))),
            SLIDE.stroke_width(1),
        ))?
        .label("quasi-steady slide.margin")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], SLIDE));
        c.draw_series(LineSeries::new(
            dynamic.iter().map(|o| (o.time_s, o.reported().slide_margin.max(lo))),
            DYN.stroke_width(1),
        ))?
        .label("dynamic slide.margin (friction in use)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], DYN));
        legend(&mut c, SeriesLabelPosition::LowerRight)?;
        root.present()?;
        Ok(())
    })
}
