//! The regime map as a PNG image (`downhole sweep --png map.png`), in the colours of the one
//! palette of the regime states ([`downhole_map::palette`], shared with the app).
//!
//! Layout: one square cell per grid point, `--x` increasing to the right and `--y` increasing
//! upward (the first CSV row is the bottom-left cell). The fill colour is the lateral state
//! ([`LATERAL_COLORS`], the Okabe–Ito palette, grey for a diverged cell); the torsional state
//! is drawn inside the cell: a dot for bit stick-slip, a diagonal hatch for torsional
//! oscillation, nothing for smooth. Markers are black, or white on dark fills. Cells are
//! separated by a 1 px white line when they are at least 8 px wide. Tick labels (every value
//! when they fit, else every k-th) and the parameter names are drawn in a built-in 5×7
//! bitmap font (upper case), and a legend strip on the right lists every colour and pattern.
//!
//! The cell size is `600 / max(nx, ny)` pixels, clamped to 8..=48. The grid's position is
//! stored in a `tEXt` chunk with keyword `downhole-map`, e.g.
//! `left=70 top=34 cell=48 nx=2 ny=1 x=alpha_deg y=rpm`: cell (i, j) (0-based, i along x, j
//! along y) covers pixels `left + i·cell ..` horizontally and `top + (ny − 1 − j)·cell ..`
//! vertically.

use crate::error::{CliError, CliResult};
use crate::grid::Axis;
use downhole_model::{LateralState, TorsionalState};

pub use downhole_map::palette::{
    FAILED_COLOR as DIVERGED_COLOR, LATERAL_COLORS, Rgb, lateral_color, marker_color,
};

/// The result of one cell for the image: its states, or `None` if it diverged.
pub type CellState = Option<(LateralState, TorsionalState)>;

/// Background of the image.
const BACKGROUND: Rgb = [0xFF, 0xFF, 0xFF];
/// Text, ticks and frames.
const INK: Rgb = [0x00, 0x00, 0x00];
/// Fill of the torsional legend swatches.
const NEUTRAL: Rgb = [0xDD, 0xDD, 0xDD];

/// An RGB raster.
#[derive(Debug, Clone)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Row-major RGB bytes, top row first.
    pub pixels: Vec<u8>,
    /// The `tEXt` description of the grid's position (see the module docs).
    pub geometry: String,
}

impl Image {
    fn new(width: usize, height: usize) -> Self {
        let mut pixels = Vec::with_capacity(width * height * 3);
        for _ in 0..width * height {
            pixels.extend_from_slice(&BACKGROUND);
        }
        Self { width, height, pixels, geometry: String::new() }
    }

    fn set(&mut self, x: usize, y: usize, c: Rgb) {
        if x < self.width && y < self.height {
            let i = (y * self.width + x) * 3;
            self.pixels[i..i + 3].copy_from_slice(&c);
        }
    }

    fn rect(&mut self, x0: usize, y0: usize, w: usize, h: usize, c: Rgb) {
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                self.set(x, y, c);
            }
        }
    }

    /// Draw `text` (upper-cased) with its top-left corner at (x, y).
    fn text(&mut self, x: usize, y: usize, text: &str) {
        for (n, ch) in text.chars().enumerate() {
            let rows = glyph(ch);
            for (dy, bits) in rows.iter().enumerate() {
                for dx in 0..GLYPH_W {
                    if bits & (1 << (GLYPH_W - 1 - dx)) != 0 {
                        let px = x + n * ADVANCE + dx * SCALE;
                        self.rect(px, y + dy * SCALE, SCALE, SCALE, INK);
                    }
                }
            }
        }
    }

    /// One grid cell (or legend swatch) of `size` px at (x0, y0): fill and torsional marker.
    fn cell(&mut self, x0: usize, y0: usize, size: usize, state: CellState, gap: usize) {
        let fill = lateral_color(state.map(|s| s.0));
        let inner = size - gap;
        self.rect(x0, y0, inner, inner, fill);
        let mark = marker_color(fill);
        match state.map(|s| s.1) {
            Some(TorsionalState::BitStickSlip) => self.dot(x0, y0, inner, mark),
            Some(TorsionalState::TorsionalOscillation) => self.hatch(x0, y0, inner, mark),
            Some(TorsionalState::Smooth | TorsionalState::AtRest) | None => {}
        }
    }

    fn dot(&mut self, x0: usize, y0: usize, inner: usize, c: Rgb) {
        let r = (inner as f64 / 6.0).max(1.5);
        let mid = inner as f64 / 2.0;
        for dy in 0..inner {
            for dx in 0..inner {
                let (fx, fy) = (dx as f64 + 0.5 - mid, dy as f64 + 0.5 - mid);
                if fx * fx + fy * fy <= r * r {
                    self.set(x0 + dx, y0 + dy, c);
                }
            }
        }
    }

    fn hatch(&mut self, x0: usize, y0: usize, inner: usize, c: Rgb) {
        let period = (inner / 4).max(4);
        for dy in 0..inner {
            for dx in 0..inner {
                // Lines from bottom-left to top-right.
                if (dx + inner - 1 - dy).is_multiple_of(period) {
                    self.set(x0 + dx, y0 + dy, c);
                }
            }
        }
    }
}

/// Integer scale of the bitmap font.
const SCALE: usize = 2;
/// Glyph width and height in font pixels.
const GLYPH_W: usize = 5;
const GLYPH_H: usize = 7;
/// Horizontal advance of one character and height of a text line, in image pixels.
const ADVANCE: usize = (GLYPH_W + 1) * SCALE;
const LINE_H: usize = GLYPH_H * SCALE;

fn text_width(text: &str) -> usize {
    let n = text.chars().count();
    if n == 0 { 0 } else { n * ADVANCE - SCALE }
}

/// The 5×7 glyph of `ch` (upper case; unknown characters are drawn as `?`), one row per
/// byte, most significant of the low 5 bits on the left.
fn glyph(ch: char) -> [u8; 7] {
    match ch.to_ascii_uppercase() {
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        '_' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        '+' => [0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00],
        '/' => [0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        ':' => [0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00],
        ' ' => [0x00; 7],
        _ => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04],
    }
}

/// Smallest stride k ≥ 1 such that labels every k cells of `cell` px leave `need` px each.
fn stride(cell: usize, need: usize) -> usize {
    need.div_ceil(cell).max(1)
}

const MARGIN: usize = 10;
const TICK: usize = 4;
const SWATCH: usize = 14;
const LEGEND_ROW: usize = 20;

/// Draw the map of `states` (row order: `y` outer, `x` inner, as in the CSV).
pub fn render(x: &Axis, y: &Axis, states: &[CellState]) -> Image {
    let (nx, ny) = (x.values.len(), y.values.len());
    let cell = (600 / nx.max(ny).max(1)).clamp(8, 48);
    let gap = usize::from(cell >= 8);
    let xl: Vec<String> = x.values.iter().map(f64::to_string).collect();
    let yl: Vec<String> = y.values.iter().map(f64::to_string).collect();
    let ylab_w = yl.iter().map(|s| text_width(s)).max().unwrap_or(0);

    let left = MARGIN + ylab_w + TICK + 4;
    let top = MARGIN + LINE_H + 6;
    let grid_w = nx * cell;
    let grid_h = ny * cell;
    let xname_w = text_width(x.spec.name);
    let yname_w = text_width(y.spec.name);
    let bottom = top + grid_h + TICK + 2 + LINE_H + 6 + LINE_H + MARGIN;

    let torsional: [(TorsionalState, &str); 3] = [
        (TorsionalState::Smooth, "smooth or at rest (no mark)"),
        (TorsionalState::BitStickSlip, "bit stick-slip (dot)"),
        (TorsionalState::TorsionalOscillation, "torsional oscillation (hatch)"),
    ];
    let legend_x = (left + grid_w.max(xname_w)).max(MARGIN + yname_w) + 24;
    let legend_labels = LATERAL_COLORS
        .iter()
        .map(|(s, _)| s.as_str())
        .chain(["diverged", "lateral state", "torsional state"])
        .chain(torsional.iter().map(|t| t.1));
    let legend_w = SWATCH + 8 + legend_labels.map(text_width).max().unwrap_or(0) + MARGIN;
    let legend_rows = 2 + LATERAL_COLORS.len() + 1 + 1 + torsional.len();
    let legend_h = MARGIN + legend_rows * LEGEND_ROW + MARGIN;

    let mut img = Image::new(legend_x + legend_w, bottom.max(legend_h));
    img.geometry = format!(
        "left={left} top={top} cell={cell} nx={nx} ny={ny} x={} y={}",
        x.spec.name, y.spec.name
    );

    // Cells: the first row of the CSV (y index 0) at the bottom.
    for (idx, state) in states.iter().enumerate().take(nx * ny) {
        let (i, j) = (idx % nx, idx / nx);
        img.cell(left + i * cell, top + (ny - 1 - j) * cell, cell, *state, gap);
    }

    // Axes: frame lines on the left and bottom, ticks at cell centres, labels.
    img.rect(left - 1, top, 1, grid_h, INK);
    img.rect(left - 1, top + grid_h, grid_w + 1, 1, INK);
    let k = stride(cell, xl.iter().map(|s| text_width(s)).max().unwrap_or(0) + 6);
    for (i, label) in xl.iter().enumerate() {
        let cx = left + i * cell + cell / 2;
        img.rect(cx, top + grid_h + 1, 1, TICK, INK);
        if i.is_multiple_of(k) {
            let w = text_width(label);
            let lx = cx.saturating_sub(w / 2).max(left.saturating_sub(ylab_w));
            img.text(lx, top + grid_h + TICK + 2, label);
        }
    }
    let k = stride(cell, LINE_H + 4);
    for (j, label) in yl.iter().enumerate() {
        let cy = top + (ny - 1 - j) * cell + cell / 2;
        img.rect(left - 1 - TICK, cy, TICK, 1, INK);
        if j.is_multiple_of(k) {
            let w = text_width(label);
            img.text(left - 1 - TICK - 3 - w, cy.saturating_sub(LINE_H / 2), label);
        }
    }
    // Axis names: x centred under the tick labels, y above its tick labels.
    let xname_x = (left + grid_w / 2).saturating_sub(xname_w / 2).max(MARGIN);
    img.text(xname_x, top + grid_h + TICK + 2 + LINE_H + 6, x.spec.name);
    img.text(MARGIN, MARGIN, y.spec.name);

    // Legend strip.
    let mut row = MARGIN;
    img.text(legend_x, row, "lateral state");
    row += LEGEND_ROW;
    for (s, _) in LATERAL_COLORS {
        img.cell(legend_x, row, SWATCH + 1, Some((s, TorsionalState::Smooth)), 1);
        img.text(legend_x + SWATCH + 8, row, s.as_str());
        row += LEGEND_ROW;
    }
    img.cell(legend_x, row, SWATCH + 1, None, 1);
    img.text(legend_x + SWATCH + 8, row, "diverged");
    row += LEGEND_ROW + LEGEND_ROW / 2;
    img.text(legend_x, row, "torsional state");
    row += LEGEND_ROW;
    for (t, label) in torsional {
        img.rect(legend_x, row, SWATCH, SWATCH, NEUTRAL);
        match t {
            TorsionalState::BitStickSlip => img.dot(legend_x, row, SWATCH, INK),
            TorsionalState::TorsionalOscillation => img.hatch(legend_x, row, SWATCH, INK),
            TorsionalState::Smooth | TorsionalState::AtRest => {}
        }
        img.text(legend_x + SWATCH + 8, row, label);
        row += LEGEND_ROW;
    }
    img
}

/// Encode an image as an 8-bit RGB PNG with its geometry in a `tEXt` chunk.
pub fn encode(img: &Image) -> CliResult<Vec<u8>> {
    let err = |e: png::EncodingError| CliError::Io(format!("cannot encode the PNG: {e}"));
    let (w, h) = (
        u32::try_from(img.width).map_err(|_| CliError::Io("image too wide".into()))?,
        u32::try_from(img.height).map_err(|_| CliError::Io("image too tall".into()))?,
    );
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.add_text_chunk("downhole-map".into(), img.geometry.clone()).map_err(err)?;
        let mut writer = enc.write_header().map_err(err)?;
        writer.write_image_data(&img.pixels).map_err(err)?;
        writer.finish().map_err(err)?;
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::parse_axis;

    #[test]
    fn cells_are_placed_x_right_y_up() {
        let x = parse_axis("--x", "alpha_deg=0:90:45").unwrap();
        let y = parse_axis("--y", "rpm=60:120:60").unwrap();
        let pr = Some((LateralState::PureRotation, TorsionalState::Smooth));
        let ss = Some((LateralState::StickSlip, TorsionalState::Smooth));
        // Only the first cell (x = 0, y = 60) is pure rotation; it is drawn bottom-left.
        let mut states = vec![ss; 6];
        states[0] = pr;
        let img = render(&x, &y, &states);
        let cell = 48;
        let left: usize =
            img.geometry.split(' ').find_map(|f| f.strip_prefix("left=")).unwrap().parse().unwrap();
        let top: usize =
            img.geometry.split(' ').find_map(|f| f.strip_prefix("top=")).unwrap().parse().unwrap();
        let px = |x: usize, y: usize| {
            let i = (y * img.width + x) * 3;
            [img.pixels[i], img.pixels[i + 1], img.pixels[i + 2]]
        };
        assert_eq!(px(left + 2, top + cell + 2), lateral_color(Some(LateralState::PureRotation)));
        assert_eq!(px(left + 2, top + 2), lateral_color(Some(LateralState::StickSlip)));
        assert_eq!(
            px(left + 2 * cell + 2, top + cell + 2),
            lateral_color(Some(LateralState::StickSlip))
        );
        assert!(img.width >= left + 3 * cell && img.height >= top + 2 * cell);
        assert_eq!(img.pixels.len(), img.width * img.height * 3);
        let bytes = encode(&img).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
    }

    #[test]
    fn large_grids_fit() {
        let x = parse_axis("--x", "alpha_deg=0:90:0.5").unwrap();
        let y = parse_axis("--y", "rpm=0:300:1").unwrap();
        let img = render(&x, &y, &vec![None; x.values.len() * y.values.len()]);
        assert!(img.width >= 181 * 8 && img.height >= 301 * 8);
    }
}
