//! PNG output for the charts: plotters draws into an RGB buffer, which is written with the best zlib
//! compression and adaptive filtering (about a third smaller than plotters' own default encoder, so that
//! charts stay small enough to commit and mail).

use image::ImageEncoder;
use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use plotters::prelude::*;
use std::path::Path;

use super::ToolError;
use super::output::Target;

/// A drawing area over an in-memory bitmap.
pub type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

/// Maps a plotters drawing error to a tool error naming the file.
pub fn draw_err<E: std::error::Error + Send + Sync>(path: &Path) -> impl Fn(DrawingAreaErrorKind<E>) -> ToolError + '_ {
    move |e| ToolError::new(format!("{}: drawing failed: {e}", path.display()))
}

/// Draws a `w` x `h` picture on a white background with `draw` and writes it to `target` as PNG (staged
/// beside its path, renamed into place by [`super::output::commit`]).
pub fn write(
    target: &mut Target,
    (w, h): (u32, u32),
    draw: impl FnOnce(&Area<'_>) -> Result<(), ToolError>,
) -> Result<(), ToolError> {
    let path = target.path().to_path_buf();
    let mut buf = vec![255u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        draw(&root)?;
        root.present().map_err(draw_err(&path))?;
    }
    let mut bytes = Vec::new();
    let enc = PngEncoder::new_with_quality(&mut bytes, CompressionType::Best, FilterType::Adaptive);
    enc.write_image(&buf, w, h, image::ColorType::Rgb8)
        .map_err(|e| ToolError::new(format!("{}: encoding PNG: {e}", path.display())))?;
    target.write_all(&bytes)
}
