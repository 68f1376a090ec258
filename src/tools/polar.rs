//! The envelope's polar chart, drawn pixel by pixel on a bitmap: the ship seen from above, bow up, port on
//! the left; relative wind direction (where the wind comes from) round the circle, relative wind speed
//! outward as rings in kt; the allowable ship roll as colour bands with contour lines and a colour bar.
//! Presentation only: every number comes from the [`Envelope`].

use helideck::analysis::envelope::{Envelope, Limiter, SideChoice};
use helideck::models::helideck::SEARCH_BOUND_RAD;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

use super::output::Target;

use super::ToolError;
use super::png::{Area, draw_err};
use super::units::KN_PER_MPS;

/// What the colour shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Show {
    /// The smaller of the slide and lift-off rolls (the allowable roll), with the boundary where the
    /// limiting criterion changes.
    Allowable,
    /// The slide roll alone.
    Slide,
    /// The lift-off roll alone.
    Liftoff,
    /// Two discs side by side: slide and lift-off.
    Each,
}

/// The field one disc shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Field {
    Allowable,
    Slide,
    Liftoff,
}

impl Field {
    fn caption(self) -> &'static str {
        match self {
            Field::Allowable => "allowable roll: first slide or lift-off",
            Field::Slide => "roll at which the helicopter slides",
            Field::Liftoff => "roll at which a wheel lifts off",
        }
    }
}

/// Text and annotation of one chart.
pub struct Labels {
    /// First line: aircraft and what is shown.
    pub title: String,
    /// Second line: the condition.
    pub condition: String,
    /// Helicopter heading on deck, rad (+ nose to port), drawn in the ship symbol.
    pub heading_rad: f64,
}

/// Search bound in deg: where a criterion is not reached, the chart shows this value (">= 60").
fn bound_deg() -> f64 {
    SEARCH_BOUND_RAD.to_degrees()
}

/// Magnitudes in deg at one grid point for `field`, with the limiter (for the allowable field).
fn node(env: &Envelope, choice: SideChoice, i: usize, j: usize) -> (f64, f64) {
    let (s, l) = env.at(i, j).magnitudes(choice);
    let cap = |v: Option<f64>| v.map_or(bound_deg(), |r| r.to_degrees().min(bound_deg()));
    (cap(s), cap(l))
}

/// Bilinear interpolation of the (slide, lift-off) magnitudes in deg at direction `psi` (rad, periodic) and
/// speed `v` (m/s, within the grid).
fn sample(env: &Envelope, choice: SideChoice, psi: f64, v: f64) -> (f64, f64) {
    let g = &env.grid;
    let fi = psi.rem_euclid(std::f64::consts::TAU) / g.direction_step_rad();
    let i0 = (fi.floor() as usize) % g.directions;
    let i1 = (i0 + 1) % g.directions;
    let t = fi - fi.floor();
    let fj = (v / g.speed_step_mps()).clamp(0.0, (g.speeds - 1) as f64);
    let j0 = (fj.floor() as usize).min(g.speeds - 2);
    let u = fj - j0 as f64;
    let mut acc = (0.0, 0.0);
    for (i, wi) in [(i0, 1.0 - t), (i1, t)] {
        for (j, wj) in [(j0, 1.0 - u), (j0 + 1, u)] {
            let (s, l) = node(env, choice, i, j);
            acc.0 += wi * wj * s;
            acc.1 += wi * wj * l;
        }
    }
    acc
}

fn value(field: Field, (s, l): (f64, f64)) -> (f64, Limiter) {
    match field {
        Field::Allowable => {
            if l < s {
                (l, Limiter::Liftoff)
            } else {
                (s, Limiter::Slide)
            }
        }
        Field::Slide => (s, Limiter::Slide),
        Field::Liftoff => (l, Limiter::Liftoff),
    }
}

/// Colour scale: bands of `step` deg from 0 to `top`; values at or above `top` take the last band.
#[derive(Clone, Copy, Debug)]
struct Scale {
    step: f64,
    top: f64,
}

impl Scale {
    /// About ten bands across the values present, on a scale from 0 to at least 30 deg (so that a colour
    /// means the same roll on every chart of an ordinary deck), up to the 60-deg bound.
    fn for_values(min: f64, max: f64) -> Scale {
        let range = (max - min).max(1e-9);
        let step = [0.5, 1.0, 2.0, 2.5, 5.0].into_iter().find(|s| range / s <= 12.0).unwrap_or(5.0);
        let top = ((max.max(30.0) / step).ceil() * step).min(bound_deg());
        Scale { step, top }
    }

    fn bands(&self) -> usize {
        (self.top / self.step).round() as usize
    }

    fn band(&self, v: f64) -> usize {
        ((v / self.step).floor().max(0.0) as usize).min(self.bands() - 1)
    }

    fn colour(&self, band: usize) -> RGBColor {
        colour_map((band as f64 + 0.5) / self.bands() as f64)
    }
}

/// Red (little roll allowed) through pale yellow to blue (much roll allowed): ColorBrewer RdYlBu, reversed,
/// readable by most colour-blind viewers.
fn colour_map(x: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 7] = [
        (0.0, [165.0, 0.0, 38.0]),
        (0.17, [215.0, 48.0, 39.0]),
        (0.33, [244.0, 109.0, 67.0]),
        (0.5, [254.0, 224.0, 144.0]),
        (0.67, [171.0, 217.0, 233.0]),
        (0.83, [116.0, 173.0, 209.0]),
        (1.0, [49.0, 54.0, 149.0]),
    ];
    let x = x.clamp(0.0, 1.0);
    let k = STOPS.iter().position(|(p, _)| *p >= x).unwrap_or(STOPS.len() - 1).max(1);
    let ((p0, c0), (p1, c1)) = (STOPS[k - 1], STOPS[k]);
    let t = ((x - p0) / (p1 - p0)).clamp(0.0, 1.0);
    let c = |n: usize| (c0[n] + t * (c1[n] - c0[n])).round() as u8;
    RGBColor(c(0), c(1), c(2))
}

/// A "nice" ring spacing giving 3 to 6 rings.
fn ring_step_kt(max_kt: f64) -> f64 {
    [5.0, 10.0, 20.0, 25.0, 50.0, 100.0].into_iter().find(|s| max_kt / s <= 6.0).unwrap_or(100.0)
}

/// Screen offset (x right, y down) of a direction `psi` (from the bow, + toward port) at radius `r` px:
/// bow at the top, port on the left.
fn offset(psi: f64, r: f64) -> (f64, f64) {
    (-psi.sin() * r, -psi.cos() * r)
}

/// Bearing label: P30 (30 deg off the bow, from port), S30 (from starboard), 0 and 180.
fn bearing_label(deg: i64) -> String {
    let d = deg.rem_euclid(360);
    match d {
        0 => "0".into(),
        180 => "180".into(),
        d if d < 180 => format!("P{d}"),
        d => format!("S{}", 360 - d),
    }
}

fn text<'a>(size: f64, colour: RGBColor, h: HPos, v: VPos) -> TextStyle<'a> {
    TextStyle { font: ("sans-serif", size).into_font(), color: colour.to_backend_color(), pos: Pos::new(h, v) }
}

fn bold<'a>(size: f64, colour: RGBColor, h: HPos, v: VPos) -> TextStyle<'a> {
    TextStyle {
        font: ("sans-serif", size, FontStyle::Bold).into_font(),
        color: colour.to_backend_color(),
        pos: Pos::new(h, v),
    }
}

const INK: RGBColor = RGBColor(30, 30, 30);
const GRID: RGBColor = RGBColor(60, 60, 60);

/// Where one disc goes and what it shows.
#[derive(Clone, Copy)]
struct Disc {
    field: Field,
    /// Centre, px.
    c: (i32, i32),
    radius: i32,
    /// Helicopter heading on deck, rad, for the ship symbol.
    heading_rad: f64,
}

/// One disc.
fn disc(
    area: &Area<'_>,
    env: &Envelope,
    choice: SideChoice,
    scale: &Scale,
    d: &Disc,
    path: &Path,
) -> Result<(), ToolError> {
    let Disc { field, c, radius, heading_rad } = *d;
    let err = draw_err(path);
    let max_mps = env.grid.max_speed_mps;
    let rr = radius as f64;
    // raster: band colour, contour lines where the band changes, a heavy line where the limiter changes
    let size = (2 * radius + 1) as usize;
    let mut cell: Vec<Option<(usize, Limiter)>> = vec![None; size * size];
    // met on a level deck already: no roll is safe
    let mut level = vec![false; size * size];
    for y in 0..size {
        for x in 0..size {
            let (dx, dy) = (x as f64 - rr, y as f64 - rr);
            let r = dx.hypot(dy);
            if r > rr {
                continue;
            }
            let psi = (-dx).atan2(-dy);
            let (v, lim) = value(field, sample(env, choice, psi, r / rr * max_mps));
            cell[y * size + x] = Some((scale.band(v), lim));
            level[y * size + x] = v <= 0.0;
        }
    }
    for y in 0..size {
        for x in 0..size {
            let Some((b, lim)) = cell[y * size + x] else { continue };
            let right = if x + 1 < size { cell[y * size + x + 1] } else { None };
            let down = if y + 1 < size { cell[(y + 1) * size + x] } else { None };
            let band_edge = [right, down].iter().flatten().any(|(bb, _)| *bb != b);
            // lift-off sets the limit: diagonal hatching over the band colour
            let hatched = field == Field::Allowable && lim == Limiter::Liftoff && (x + y) % 12 == 0;
            let cross = level[y * size + x] && ((x + y) % 8 == 0 || (x + size - y) % 8 == 0);
            let colour = if cross {
                RGBColor(0, 0, 0)
            } else if band_edge {
                shade(scale.colour(b), 0.55)
            } else if hatched {
                shade(scale.colour(b), 0.45)
            } else {
                scale.colour(b)
            };
            area.draw_pixel((c.0 - radius + x as i32, c.1 - radius + y as i32), &colour).map_err(&err)?;
        }
    }
    // the boundary between slide-limited and lift-off-limited winds: a heavy black line (3 px)
    if field == Field::Allowable {
        for y in 1..size - 1 {
            for x in 1..size - 1 {
                let Some((_, lim)) = cell[y * size + x] else { continue };
                let right = cell[y * size + x + 1];
                let down = cell[(y + 1) * size + x];
                if [right, down].iter().flatten().any(|(_, l)| *l != lim) {
                    for (ddx, ddy) in [(0, 0), (-1, 0), (0, -1), (1, 0), (0, 1)] {
                        let p = (c.0 - radius + x as i32 + ddx, c.1 - radius + y as i32 + ddy);
                        area.draw_pixel(p, &BLACK).map_err(&err)?;
                    }
                }
            }
        }
    }
    contour_labels(area, &cell, size, scale, c, radius, path)?;

    // speed rings, labelled in kt just right of the bow line
    let max_kt = max_mps * KN_PER_MPS;
    let ring = ring_step_kt(max_kt);
    let mut k = ring;
    let ring_style = ShapeStyle { color: GRID.mix(0.8), filled: false, stroke_width: 1 };
    while k <= max_kt + 1e-9 {
        let r = (k / max_kt * rr).round() as i32;
        area.draw(&Circle::new(c, r, ring_style)).map_err(&err)?;
        let (ox, oy) = offset((-7f64).to_radians(), r as f64 - 10.0);
        let label = format!("{k:.0} kt");
        let pos = (c.0 + ox as i32, c.1 + oy as i32);
        let style = bold(15.0, INK, HPos::Left, VPos::Center);
        let (w, h) = area.estimate_text_size(&label, &style).map_err(&err)?;
        area.draw(&Rectangle::new(
            [(pos.0 - 2, pos.1 - h as i32 / 2 - 1), (pos.0 + w as i32 + 2, pos.1 + h as i32 / 2 + 1)],
            WHITE.mix(0.8).filled(),
        ))
        .map_err(&err)?;
        area.draw(&Text::new(label, pos, style)).map_err(&err)?;
        k += ring;
    }
    let rim = ShapeStyle { color: INK.to_rgba(), filled: false, stroke_width: 2 };
    area.draw(&Circle::new(c, radius, rim)).map_err(&err)?;

    // radial lines every 30 deg and bearing labels round the rim
    for deg in (0..360).step_by(30) {
        let psi = (deg as f64).to_radians();
        let (x0, y0) = offset(psi, 0.12 * rr);
        let (x1, y1) = offset(psi, rr);
        area.draw(&PathElement::new(
            vec![(c.0 + x0 as i32, c.1 + y0 as i32), (c.0 + x1 as i32, c.1 + y1 as i32)],
            ShapeStyle { color: GRID.mix(0.6), filled: false, stroke_width: 1 },
        ))
        .map_err(&err)?;
        let (lx, ly) = offset(psi, rr + 24.0);
        area.draw(&Text::new(
            bearing_label(deg),
            (c.0 + lx as i32, c.1 + ly as i32),
            bold(17.0, INK, HPos::Center, VPos::Center),
        ))
        .map_err(&err)?;
    }
    for deg in (0..360).step_by(10).filter(|d| d % 30 != 0) {
        let psi = (deg as f64).to_radians();
        let (x0, y0) = offset(psi, rr - 8.0);
        let (x1, y1) = offset(psi, rr);
        area.draw(&PathElement::new(
            vec![(c.0 + x0 as i32, c.1 + y0 as i32), (c.0 + x1 as i32, c.1 + y1 as i32)],
            ShapeStyle { color: INK.to_rgba(), filled: false, stroke_width: 1 },
        ))
        .map_err(&err)?;
    }
    let grey = RGBColor(90, 90, 90);
    let side_words = [
        ("PORT", (c.0 - radius - 4, c.1 + 22), HPos::Right),
        ("STARBOARD", (c.0 + radius + 4, c.1 + 22), HPos::Left),
        ("BOW", (c.0, c.1 - radius - 46), HPos::Center),
        ("STERN", (c.0, c.1 + radius + 46), HPos::Center),
    ];
    for (word, at, h) in side_words {
        area.draw(&Text::new(word, at, bold(15.0, grey, h, VPos::Center))).map_err(&err)?;
    }

    ship_symbol(area, c, 0.11 * rr, heading_rad, path)?;
    Ok(())
}

fn shade(k: RGBColor, f: f64) -> RGBColor {
    RGBColor((k.0 as f64 * f) as u8, (k.1 as f64 * f) as u8, (k.2 as f64 * f) as u8)
}

/// Rays (deg off the bow) along which contour values are written.
const LABEL_RAYS_DEG: [f64; 6] = [45.0, 97.0, 135.0, 225.0, 263.0, 315.0];

/// Writes each contour's value where it crosses the label rays (white box, at least 30 px apart on a ray).
fn contour_labels(
    area: &Area<'_>,
    cell: &[Option<(usize, Limiter)>],
    size: usize,
    scale: &Scale,
    c: (i32, i32),
    radius: i32,
    path: &Path,
) -> Result<(), ToolError> {
    let err = draw_err(path);
    let rr = radius as f64;
    let band_at = |r: f64, psi: f64| -> Option<usize> {
        let (dx, dy) = offset(psi, r);
        let (x, y) = ((rr + dx).round() as i64, (rr + dy).round() as i64);
        if x < 0 || y < 0 || x as usize >= size || y as usize >= size {
            return None;
        }
        cell[y as usize * size + x as usize].map(|(b, _)| b)
    };
    for ray in LABEL_RAYS_DEG {
        let psi = ray.to_radians();
        let mut last_label = f64::NEG_INFINITY;
        let mut prev = band_at(0.16 * rr, psi);
        let mut r = 0.16 * rr;
        while r < rr - 12.0 {
            r += 1.0;
            let b = band_at(r, psi);
            if let (Some(b0), Some(b1)) = (prev, b) {
                if b0 != b1 && r - last_label >= 30.0 {
                    let v = b0.max(b1) as f64 * scale.step;
                    let label = if scale.step < 1.0 { format!("{v:.1}") } else { format!("{v:.0}") };
                    let (dx, dy) = offset(psi, r);
                    let at = (c.0 + dx as i32, c.1 + dy as i32);
                    let style = bold(13.0, INK, HPos::Center, VPos::Center);
                    let (w, h) = area.estimate_text_size(&label, &style).map_err(&err)?;
                    let (hw, hh) = (w as i32 / 2 + 2, h as i32 / 2 + 1);
                    area.draw(&Rectangle::new(
                        [(at.0 - hw, at.1 - hh), (at.0 + hw, at.1 + hh)],
                        WHITE.mix(0.85).filled(),
                    ))
                    .map_err(&err)?;
                    area.draw(&Text::new(label, at, style)).map_err(&err)?;
                    last_label = r;
                }
            }
            prev = b;
        }
    }
    Ok(())
}

/// The ship seen from above, bow up, with the helicopter's axis (nose arrow) at its heading on deck.
fn ship_symbol(area: &Area<'_>, c: (i32, i32), half_len: f64, heading_rad: f64, path: &Path) -> Result<(), ToolError> {
    let err = draw_err(path);
    let w = 0.32 * half_len;
    let hull: Vec<(i32, i32)> = [
        (0.0, -half_len),
        (0.75 * w, -0.45 * half_len),
        (w, 0.1 * half_len),
        (0.85 * w, half_len),
        (-0.85 * w, half_len),
        (-w, 0.1 * half_len),
        (-0.75 * w, -0.45 * half_len),
    ]
    .iter()
    .map(|(x, y)| (c.0 + *x as i32, c.1 + *y as i32))
    .collect();
    area.draw(&Polygon::new(hull.clone(), RGBColor(225, 225, 225).filled())).map_err(&err)?;
    let mut outline = hull;
    outline.push(outline[0]);
    area.draw(&PathElement::new(outline, ShapeStyle { color: INK.to_rgba(), filled: false, stroke_width: 2 }))
        .map_err(&err)?;
    // helicopter on the flight deck aft: its axis, nose arrow
    let spot = (c.0 as f64, c.1 as f64 + 0.55 * half_len);
    let len = 0.38 * half_len;
    let (nx, ny) = offset(heading_rad, len);
    let tip = ((spot.0 + nx) as i32, (spot.1 + ny) as i32);
    let tail = ((spot.0 - nx) as i32, (spot.1 - ny) as i32);
    let heli = ShapeStyle { color: RGBColor(0, 90, 0).to_rgba(), filled: false, stroke_width: 2 };
    area.draw(&PathElement::new(vec![tail, tip], heli)).map_err(&err)?;
    let (ax, ay) = offset(heading_rad + 2.6, 0.2 * half_len);
    let (bx, by) = offset(heading_rad - 2.6, 0.2 * half_len);
    area.draw(&PathElement::new(
        vec![
            ((tip.0 as f64 + ax) as i32, (tip.1 as f64 + ay) as i32),
            tip,
            ((tip.0 as f64 + bx) as i32, (tip.1 as f64 + by) as i32),
        ],
        heli,
    ))
    .map_err(&err)?;
    Ok(())
}

/// Vertical colour bar with band ticks in deg.
fn colour_bar(
    area: &Area<'_>,
    scale: &Scale,
    x: i32,
    y0: i32,
    y1: i32,
    capped: bool,
    path: &Path,
) -> Result<(), ToolError> {
    let err = draw_err(path);
    let n = scale.bands();
    let hgt = (y1 - y0) as f64;
    let width = 28;
    for b in 0..n {
        let top = y1 - ((b + 1) as f64 / n as f64 * hgt).round() as i32;
        let bot = y1 - (b as f64 / n as f64 * hgt).round() as i32;
        area.draw(&Rectangle::new([(x, top), (x + width, bot)], scale.colour(b).filled())).map_err(&err)?;
    }
    area.draw(&Rectangle::new(
        [(x, y0), (x + width, y1)],
        ShapeStyle { color: INK.to_rgba(), filled: false, stroke_width: 1 },
    ))
    .map_err(&err)?;
    let every = (n as f64 / 12.0).ceil().max(1.0) as usize;
    for b in (0..=n).filter(|b| b % every == 0 || *b == n) {
        let y = y1 - (b as f64 / n as f64 * hgt).round() as i32;
        let v = b as f64 * scale.step;
        let label = if b == n && capped {
            format!("≥ {v}")
        } else if scale.step < 1.0 {
            format!("{v:.1}")
        } else {
            format!("{v:.0}")
        };
        area.draw(&PathElement::new(vec![(x + width, y), (x + width + 6, y)], INK)).map_err(&err)?;
        area.draw(&Text::new(label, (x + width + 10, y), text(16.0, INK, HPos::Left, VPos::Center))).map_err(&err)?;
    }
    area.draw(&Text::new("ship roll,", (x - 6, y0 - 44), bold(16.0, INK, HPos::Left, VPos::Center))).map_err(&err)?;
    area.draw(&Text::new("deg", (x - 6, y0 - 24), bold(16.0, INK, HPos::Left, VPos::Center))).map_err(&err)?;
    Ok(())
}

/// Writes the chart to `path` (PNG).
pub fn draw(
    target: &mut Target,
    env: &Envelope,
    choice: SideChoice,
    show: Show,
    labels: &Labels,
) -> Result<(), ToolError> {
    let path_buf = target.path().to_path_buf();
    let path = path_buf.as_path();
    let err = draw_err(path);
    let fields: Vec<Field> = match show {
        Show::Allowable => vec![Field::Allowable],
        Show::Slide => vec![Field::Slide],
        Show::Liftoff => vec![Field::Liftoff],
        Show::Each => vec![Field::Slide, Field::Liftoff],
    };
    // one scale for every disc of the chart
    let (mut lo, mut hi, mut capped) = (f64::INFINITY, f64::NEG_INFINITY, false);
    for i in 0..env.grid.directions {
        for j in 0..env.grid.speeds {
            for f in &fields {
                let (v, _) = value(*f, node(env, choice, i, j));
                lo = lo.min(v);
                hi = hi.max(v);
                // not reached within the search bound: drawn at the bound
                capped |= v >= bound_deg();
            }
        }
    }
    let scale = Scale::for_values(lo, hi);
    capped |= hi >= scale.top;

    let radius = 330;
    let disc_w = 2 * radius + 200;
    let cy = 540;
    let centre_x = |n: usize| 75 + radius + 40 + n as i32 * disc_w;
    let bar_x = centre_x(fields.len() - 1) + radius + 150;
    let (w, h) = (bar_x as u32 + 110, (cy + radius) as u32 + 190);
    super::png::write(target, (w, h), |root| {
        root.draw(&Text::new(labels.title.clone(), (24, 28), bold(24.0, INK, HPos::Left, VPos::Center)))
            .map_err(&err)?;
        root.draw(&Text::new(labels.condition.clone(), (24, 60), text(17.0, INK, HPos::Left, VPos::Center)))
            .map_err(&err)?;
        let side_text = match choice {
            SideChoice::Loaded => {
                "read on the side the wind loads (starboard down for a wind from port; smaller side for head/tail wind)"
            }
            SideChoice::Fixed(helideck::models::helideck::Side::Starboard) => "starboard side down",
            SideChoice::Fixed(helideck::models::helideck::Side::Port) => "port side down",
            SideChoice::Fixed(helideck::models::helideck::Side::Both) => {
                "either side down, whichever limit is smaller (the roll amplitude allowed)"
            }
        };
        root.draw(&Text::new(format!("Ship roll {side_text}"), (24, 88), text(17.0, INK, HPos::Left, VPos::Center)))
            .map_err(&err)?;

        for (n, f) in fields.iter().enumerate() {
            let cx = centre_x(n);
            if fields.len() > 1 {
                root.draw(&Text::new(f.caption(), (cx, 128), bold(19.0, INK, HPos::Center, VPos::Center)))
                    .map_err(&err)?;
            }
            disc(
                root,
                env,
                choice,
                &scale,
                &Disc { field: *f, c: (cx, cy), radius, heading_rad: labels.heading_rad },
                path,
            )?;
        }
        colour_bar(root, &scale, bar_x, cy - radius + 40, cy + radius - 40, capped, path)?;

        let mut notes = vec![
        "Round the circle: relative wind direction, where the wind comes FROM, deg off the bow (P = from port, S = from starboard).".to_string(),
        format!(
            "Outward: relative wind speed over the deck, kt.  Colour bands every {} deg of ship roll; darker lines are their contours.",
            scale.step
        ),
    ];
        let liftoff_limits =
            fields.contains(&Field::Allowable) && env.points.iter().any(|p| p.allowable(choice).1 == Limiter::Liftoff);
        if liftoff_limits {
            notes.push("Hatched: a wheel lifts off before the helicopter slides (lift-off sets the limit); heavy line: its boundary. Elsewhere sliding sets it.".into());
        } else if fields.contains(&Field::Allowable) {
            notes.push("Sliding sets the limit everywhere on this chart (it comes before wheel lift-off).".into());
        }
        let level_unsafe = env.points.iter().any(|p| {
            fields.iter().any(|f| {
                let (sl, li) = p.magnitudes(choice);
                match f {
                    Field::Allowable => sl == Some(0.0) || li == Some(0.0),
                    Field::Slide => sl == Some(0.0),
                    Field::Liftoff => li == Some(0.0),
                }
            })
        });
        if level_unsafe {
            notes.push(
                "Cross-hatched: no roll is safe; the helicopter slides or lifts a wheel with the deck level.".into(),
            );
        }
        if capped {
            notes.push(format!(
                "Top colour: not reached within {:.0} deg, or at or above the top of the scale.",
                bound_deg()
            ));
        }
        for (k, n) in notes.iter().enumerate() {
            root.draw(&Text::new(
                n.clone(),
                (24, h as i32 - 22 * (notes.len() - k) as i32 - 8),
                text(15.0, INK, HPos::Left, VPos::Center),
            ))
            .map_err(&err)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bearings_read_port_and_starboard() {
        assert_eq!(bearing_label(0), "0");
        assert_eq!(bearing_label(90), "P90");
        assert_eq!(bearing_label(270), "S90");
        assert_eq!(bearing_label(330), "S30");
    }

    #[test]
    fn port_is_drawn_on_the_left_and_the_bow_at_the_top() {
        let (x, _) = offset(90f64.to_radians(), 1.0);
        assert!(x < -0.99);
        let (_, y) = offset(0.0, 1.0);
        assert!(y < -0.99);
    }
}
