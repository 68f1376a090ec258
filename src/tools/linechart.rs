//! Line charts of the report: one figure is a title and a stack of panels sharing the x axis, each panel
//! a set of lines (solid or dashed, with gaps where a value is missing) and reference markers, with a
//! legend. Presentation only.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

use super::output::Target;

use super::ToolError;
use super::png::{Area, draw_err};

/// One line; `None` values leave a gap.
pub struct Line {
    pub label: String,
    pub points: Vec<(f64, Option<f64>)>,
    pub colour: RGBColor,
    pub dashed: bool,
}

/// Marker shapes for reference data.
#[derive(Clone, Copy)]
pub enum Shape {
    Circle,
    Triangle,
    Square,
}

/// Reference points drawn as markers.
pub struct Markers {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub colour: RGBColor,
    pub shape: Shape,
    pub filled: bool,
}

pub struct Panel {
    /// Y axis label with its unit.
    pub y_label: String,
    pub lines: Vec<Line>,
    pub markers: Vec<Markers>,
}

pub struct Figure {
    pub title: String,
    /// Lines under the title (the condition).
    pub subtitle: Vec<String>,
    /// X axis label with its unit.
    pub x_label: String,
    pub x_range: (f64, f64),
    /// Spacing of the labelled x ticks (from `x_range.0`).
    pub x_step: f64,
    pub panels: Vec<Panel>,
}

/// Colours that stay distinct in print and for most colour-blind readers (Okabe-Ito).
pub const BLUE: RGBColor = RGBColor(0, 114, 178);
pub const VERMILION: RGBColor = RGBColor(213, 94, 0);
pub const GREEN: RGBColor = RGBColor(0, 158, 115);
pub const BLACK_INK: RGBColor = RGBColor(30, 30, 30);

fn y_range(panel: &Panel) -> (f64, f64) {
    let ys = panel
        .lines
        .iter()
        .flat_map(|l| l.points.iter().filter_map(|p| p.1))
        .chain(panel.markers.iter().flat_map(|m| m.points.iter().map(|p| p.1)))
        .filter(|v| v.is_finite());
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = (hi - lo).max(1e-6 * hi.abs().max(1.0)).max(1e-9);
    let pad = 0.08 * span;
    let lo = if lo >= 0.0 && lo - pad < 0.0 { 0.0 } else { lo - pad };
    (lo, hi + pad)
}

/// Decimals for tick labels over a span.
fn decimals(span: f64) -> usize {
    if span >= 20.0 {
        0
    } else if span >= 2.0 {
        1
    } else {
        2
    }
}

/// An f64 axis with the figure's own tick positions (plotters picks only 1-2-5 steps, but angles read in
/// steps of 30 deg).
struct Ticked {
    inner: plotters::coord::types::RangedCoordf64,
    ticks: Vec<f64>,
}

impl plotters::coord::ranged1d::Ranged for Ticked {
    type ValueType = f64;
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;

    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() { vec![] } else { self.ticks.clone() }
    }
}

fn x_ticks(fig: &Figure) -> Vec<f64> {
    let (a, b) = fig.x_range;
    let n = ((b - a) / fig.x_step + 1e-9).floor() as usize;
    (0..=n).map(|k| a + k as f64 * fig.x_step).collect()
}

/// Contiguous runs of present values.
fn runs(points: &[(f64, Option<f64>)]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![];
    let mut cur = vec![];
    for (x, y) in points {
        match y {
            Some(y) if y.is_finite() => cur.push((*x, *y)),
            _ => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Width of the legend column right of each panel, px.
const LEGEND_W: u32 = 330;

/// The legend beside a panel: a line sample or marker, then the label.
fn legend(area: &Area<'_>, p: &Panel, path: &Path) -> Result<(), ToolError> {
    let err = draw_err(path);
    let font = TextStyle {
        font: ("sans-serif", 15).into_font(),
        color: BLACK_INK.to_backend_color(),
        pos: Pos::new(HPos::Left, VPos::Center),
    };
    let mut y = 18;
    for l in &p.lines {
        let style = ShapeStyle { color: l.colour.to_rgba(), filled: false, stroke_width: 3 };
        if l.dashed {
            for x0 in [4, 17, 30] {
                area.draw(&PathElement::new(vec![(x0, y), (x0 + 8, y)], style)).map_err(&err)?;
            }
        } else {
            area.draw(&PathElement::new(vec![(4, y), (38, y)], style)).map_err(&err)?;
        }
        area.draw(&Text::new(l.label.clone(), (46, y), font.clone())).map_err(&err)?;
        y += 21;
    }
    for m in &p.markers {
        let style = ShapeStyle { color: m.colour.to_rgba(), filled: m.filled, stroke_width: 2 };
        let c = (21, y);
        match m.shape {
            Shape::Circle => area.draw(&Circle::new(c, 6, style)),
            Shape::Triangle => area.draw(&TriangleMarker::new(c, 7, style)),
            Shape::Square => area.draw(&Rectangle::new([(c.0 - 5, c.1 - 5), (c.0 + 5, c.1 + 5)], style)),
        }
        .map_err(&err)?;
        area.draw(&Text::new(m.label.clone(), (46, y), font.clone())).map_err(&err)?;
        y += 21;
    }
    Ok(())
}

fn panel(area: &Area<'_>, fig: &Figure, p: &Panel, last: bool, path: &Path) -> Result<(), ToolError> {
    let err = draw_err(path);
    let (y0, y1) = y_range(p);
    let (w, _) = area.dim_in_pixel();
    let (area, legend_area) = area.split_horizontally(w.saturating_sub(LEGEND_W));
    let mut chart = ChartBuilder::on(&area)
        .margin_left(10)
        .margin_right(24)
        .margin_top(8)
        .margin_bottom(4)
        .x_label_area_size(if last { 52 } else { 28 })
        .y_label_area_size(84)
        .build_cartesian_2d(Ticked { inner: (fig.x_range.0..fig.x_range.1).into(), ticks: x_ticks(fig) }, y0..y1)
        .map_err(&err)?;
    let y_dec = decimals(y1 - y0);
    let x_dec = decimals(fig.x_step * 8.0);
    let y_fmt = move |v: &f64| format!("{v:.y_dec$}");
    let x_fmt = move |v: &f64| format!("{v:.x_dec$}");
    let mut mesh = chart.configure_mesh();
    mesh.y_desc(p.y_label.as_str())
        .label_style(("sans-serif", 17))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(200, 200, 200))
        .y_labels(8)
        .y_label_formatter(&y_fmt)
        .x_label_formatter(&x_fmt);
    if last {
        mesh.x_desc(fig.x_label.as_str());
    }
    mesh.draw().map_err(&err)?;
    for l in &p.lines {
        let style = ShapeStyle { color: l.colour.to_rgba(), filled: false, stroke_width: 3 };
        for run in runs(&l.points) {
            if l.dashed {
                chart.draw_series(DashedLineSeries::new(run, 10, 6, style)).map_err(&err)?;
            } else {
                chart.draw_series(LineSeries::new(run, style)).map_err(&err)?;
            }
        }
    }
    for m in &p.markers {
        let style = ShapeStyle { color: m.colour.to_rgba(), filled: m.filled, stroke_width: 2 };
        let pts = m.points.clone();
        match m.shape {
            Shape::Circle => chart.draw_series(pts.into_iter().map(|q| Circle::new(q, 6, style))).map_err(&err)?,
            Shape::Triangle => {
                chart.draw_series(pts.into_iter().map(|q| TriangleMarker::new(q, 7, style))).map_err(&err)?
            }
            Shape::Square => chart
                .draw_series(pts.into_iter().map(|q| EmptyElement::at(q) + Rectangle::new([(-5, -5), (5, 5)], style)))
                .map_err(&err)?,
        };
    }
    legend(&legend_area, p, path)?;
    Ok(())
}

/// Writes `fig` to `path` (PNG), `width` px wide, `panel_h` px per panel.
pub fn write(target: &mut Target, fig: &Figure, width: u32, panel_h: u32) -> Result<(), ToolError> {
    let path_buf = target.path().to_path_buf();
    let path = path_buf.as_path();
    let head = 44 + 24 * fig.subtitle.len() as u32;
    let h = head + panel_h * fig.panels.len() as u32 + 30;
    super::png::write(target, (width, h), |root| {
        let err = draw_err(path);
        let ink = BLACK_INK.to_backend_color();
        let bold = TextStyle {
            font: ("sans-serif", 24, FontStyle::Bold).into_font(),
            color: ink,
            pos: Pos::new(HPos::Left, VPos::Center),
        };
        root.draw(&Text::new(fig.title.clone(), (20, 24), bold)).map_err(&err)?;
        for (k, s) in fig.subtitle.iter().enumerate() {
            let st =
                TextStyle { font: ("sans-serif", 17).into_font(), color: ink, pos: Pos::new(HPos::Left, VPos::Center) };
            root.draw(&Text::new(s.clone(), (20, 54 + 24 * k as i32), st)).map_err(&err)?;
        }
        let body = root.clone().shrink((0, head), (width, h - head - 30));
        let areas = body.split_evenly((fig.panels.len(), 1));
        for (k, (a, p)) in areas.iter().zip(&fig.panels).enumerate() {
            panel(a, fig, p, k + 1 == fig.panels.len(), path)?;
        }
        Ok(())
    })
}
