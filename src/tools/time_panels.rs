//! What the time-history figures (`helideck simulate --plot`, history_plot.rs; the dynamic mode's
//! figures, dynamic_plot.rs) draw with: the event colours, a panel over time, its legend, the shading of
//! event intervals and the axis range of a series. Drawing only.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::error::Error;

use super::png::Area;

/// Sliding (slide.active) and wheel lift-off (liftoff.active).
pub const SLIDE: RGBColor = RGBColor(230, 140, 0);
pub const LIFTOFF: RGBColor = RGBColor(200, 0, 40);
/// Wheel-load line colours, by gear in file order (the SH-2F's right, left, tail first).
pub const GEAR_COLOURS: [RGBColor; 8] = [
    RGBColor(255, 0, 0),
    RGBColor(0, 0, 255),
    RGBColor(0, 140, 70),
    RGBColor(150, 60, 200),
    RGBColor(0, 160, 190),
    RGBColor(140, 90, 40),
    RGBColor(230, 0, 180),
    RGBColor(90, 90, 90),
];

/// A panel over time on a bitmap.
pub type Chart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// "1 event", "3 events".
pub fn events(n: usize) -> String {
    if n == 1 { "1 event".into() } else { format!("{n} events") }
}

/// The range of a series padded by `pad` of its span on each side; (-1, 1) for no finite value.
pub fn range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() || !hi.is_finite() {
        return (-1.0, 1.0);
    }
    let span = (hi - lo).max(1e-9);
    (lo - pad * span, hi + pad * span)
}

/// How a panel looks: the width of its y labels (px) and how they are written.
#[derive(Clone, Copy)]
pub struct PanelStyle {
    pub y_label_px: u32,
    pub tick: fn(f64) -> String,
}

/// A panel on `area` over `x` by `y`, its mesh drawn (no minor lines).
pub fn chart<'a, 'b>(
    area: &'a Area<'b>,
    style: PanelStyle,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: &str,
    y_desc: &str,
) -> Result<Chart<'a, 'b>, Box<dyn Error>> {
    let mut c = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(30)
        .y_label_area_size(style.y_label_px)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    let tick = style.tick;
    c.configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .y_label_formatter(&|v| tick(*v))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    Ok(c)
}

/// The panel's legend at `pos`, on a light box.
pub fn legend<'a, 'b: 'a>(c: &mut Chart<'a, 'b>, pos: SeriesLabelPosition) -> Result<(), Box<dyn Error>> {
    c.configure_series_labels().position(pos).background_style(WHITE.mix(0.85)).border_style(BLACK).draw()?;
    Ok(())
}

/// Shades intervals `[a, b]` from `y.0` to `y.1`; an instant gets a sliver of `1 / slivers` of the time
/// axis, so that it is seen.
pub fn shade(
    c: &mut Chart<'_, '_>,
    iv: &[(f64, f64)],
    colour: RGBColor,
    y: (f64, f64),
    slivers: f64,
) -> Result<(), Box<dyn Error>> {
    let xr = c.x_range();
    let sliver = (xr.end - xr.start) / slivers;
    c.draw_series(iv.iter().map(|&(a, b)| {
        let (a, b) = if b - a < sliver { (a - 0.5 * sliver, a + 0.5 * sliver) } else { (a, b) };
        Rectangle::new([(a, y.0), (b, y.1)], colour.mix(0.3).filled())
    }))?;
    Ok(())
}
