//! PNG line charts shared by the commands (`stiffness --plot`, `analyze`, `study`).
//!
//! One figure is a vertical stack of [`Panel`]s; each panel holds one or more [`Series`] on common
//! axes. Text is drawn with the DejaVu Sans font embedded in the binary, so plotting needs no system
//! font libraries.

use std::path::Path;
use std::sync::Once;

use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// The embedded font (Bitstream Vera licence, see assets/fonts/LICENSE-DejaVu.txt).
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
const FONT_FAMILY: &str = "sans-serif";
static REGISTER_FONT: Once = Once::new();

/// Colours cycled over the series of a panel (colour-blind friendly Okabe-Ito palette).
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SeriesStyle {
    /// A line through the points (the default).
    #[default]
    Line,
    /// A line with a marker at every point: results computed at a few cases.
    LineWithMarkers,
    /// Thin dashed vertical lines over the whole y range at the x of every point (its y is
    /// ignored): marked frequencies or orders.
    VerticalMarks,
}

/// One curve: a label for the legend and its (x, y) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points in drawing order.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub style: SeriesStyle,
}

impl Series {
    /// A series from a label and points.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            style: SeriesStyle::Line,
        }
    }

    /// A series from separate x and y slices (zipped to the shorter length).
    pub fn from_xy(label: impl Into<String>, x: &[f64], y: &[f64]) -> Self {
        Self::new(label, x.iter().copied().zip(y.iter().copied()).collect())
    }

    /// Vertical marks at `xs` ([`SeriesStyle::VerticalMarks`]).
    pub fn vertical_marks(label: impl Into<String>, xs: &[f64]) -> Self {
        Self {
            style: SeriesStyle::VerticalMarks,
            ..Self::new(label, xs.iter().map(|&x| (x, f64::NAN)).collect())
        }
    }

    /// The same series drawn with a marker at every point.
    pub(crate) fn with_markers(mut self) -> Self {
        self.style = SeriesStyle::LineWithMarkers;
        self
    }
}

/// Amplitudes in dB re `reference`, `20 log10(a / reference)`, never below `floor_db` (zero and
/// negative amplitudes give the floor): the scale of the study's order spectra and of `locogear
/// plot`'s spectra in Hz.
pub fn amplitude_db(amplitudes: &[f64], reference: f64, floor_db: f64) -> Vec<f64> {
    let reference = reference.max(f64::MIN_POSITIVE);
    amplitudes
        .iter()
        .map(|&a| {
            let db = 20.0 * (a / reference).log10();
            if db.is_nan() {
                floor_db
            } else {
                db.max(floor_db)
            }
        })
        .collect()
}

/// The mesh harmonics `k f_mesh` (k = 1..=`harmonics`) and their sidebands
/// `k f_mesh +- j f_shaft` (j = 1..=`sidebands`) up to `f_max`, in the unit of the arguments (Hz
/// or orders): `(harmonics, sidebands)`, each ascending. The frequencies a cracked tooth
/// modulates (docs/model.md section 11).
pub fn mesh_marks(
    f_mesh: f64,
    f_shaft: f64,
    harmonics: usize,
    sidebands: usize,
    f_max: f64,
) -> (Vec<f64>, Vec<f64>) {
    let mut mesh = Vec::new();
    let mut side = Vec::new();
    for k in 1..=harmonics {
        let centre = k as f64 * f_mesh;
        if centre <= f_max {
            mesh.push(centre);
        }
        for j in 1..=sidebands {
            for f in [centre - j as f64 * f_shaft, centre + j as f64 * f_shaft] {
                if f > 0.0 && f <= f_max {
                    side.push(f);
                }
            }
        }
    }
    side.sort_by(f64::total_cmp);
    (mesh, side)
}

/// One chart of a figure: title, axis labels (with units) and its series.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Caption above the chart.
    pub title: String,
    /// X axis label, with unit, e.g. `pinion angle [deg]`.
    pub x_label: String,
    /// Y axis label, with unit.
    pub y_label: String,
    /// Curves drawn on this chart.
    pub series: Vec<Series>,
}

impl Panel {
    /// A panel with no series yet.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
        }
    }

    /// Adds a series (builder style).
    pub fn with(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }
}

/// Why a figure could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// A panel has no finite point to draw.
    #[error("plot panel '{0}' has no finite data to draw")]
    NoData(String),
    /// The drawing backend failed (file not writable, encoder error...).
    #[error("cannot draw '{path}': {message}")]
    Backend {
        /// Target file.
        path: String,
        /// Backend message.
        message: String,
    },
}

/// Writes a square icon of `size_px` pixels: a gear wheel (`teeth` teeth) above `label`, in a
/// rounded frame. The FMU packages carry one as `model.png` (src/fmi/package.rs).
pub(crate) fn save_icon_png(
    path: &Path,
    label: &str,
    teeth: u32,
    size_px: u32,
) -> Result<(), PlotError> {
    REGISTER_FONT.call_once(|| {
        // The font bytes are a valid TTF shipped with the crate; failure would be a build defect.
        let _ = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT);
    });
    let backend_err = |e: &dyn std::fmt::Display| PlotError::Backend {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let s = f64::from(size_px.max(32));
    let px = |x: f64| x.round() as i32;
    let root = BitMapBackend::new(path, (s as u32, s as u32)).into_drawing_area();
    let blue = RGBColor(31, 78, 121);
    root.fill(&WHITE).map_err(|e| backend_err(&e))?;
    let frame = [(px(0.03 * s), px(0.03 * s)), (px(0.97 * s), px(0.97 * s))];
    root.draw(&Rectangle::new(
        frame,
        blue.stroke_width((s / 40.0).max(1.0) as u32),
    ))
    .map_err(|e| backend_err(&e))?;
    // Gear outline: tips at radius r_tip, roots at r_root, each tooth a trapezoid.
    let (cx, cy, r_tip) = (0.5 * s, 0.42 * s, 0.3 * s);
    let r_root = 0.8 * r_tip;
    let n = teeth.max(6);
    let pitch = std::f64::consts::TAU / f64::from(n);
    let mut outline = Vec::with_capacity(4 * n as usize);
    for k in 0..n {
        let a = f64::from(k) * pitch;
        for (da, r) in [(0.0, r_root), (0.2, r_tip), (0.5, r_tip), (0.7, r_root)] {
            let phi = a + da * pitch;
            outline.push((px(cx + r * phi.cos()), px(cy + r * phi.sin())));
        }
    }
    root.draw(&Polygon::new(outline, blue.filled()))
        .map_err(|e| backend_err(&e))?;
    root.draw(&Circle::new(
        (px(cx), px(cy)),
        px(0.25 * r_tip),
        WHITE.filled(),
    ))
    .map_err(|e| backend_err(&e))?;
    // The label, shrunk until it fits the frame.
    let mut font_px = 0.16 * s;
    let font = loop {
        let f = (FONT_FAMILY, font_px).into_font().color(&blue);
        let (w, _) = root
            .estimate_text_size(label, &f)
            .map_err(|e| backend_err(&e))?;
        if f64::from(w) <= 0.88 * s || font_px < 6.0 {
            break (f, f64::from(w));
        }
        font_px *= 0.9;
    };
    root.draw_text(label, &font.0, (px(0.5 * s - 0.5 * font.1), px(0.8 * s)))
        .map_err(|e| backend_err(&e))?;
    root.present().map_err(|e| backend_err(&e))?;
    Ok(())
}

/// Writes `panels` stacked vertically into a PNG of `width` x (`panel_height` x panels) pixels.
pub fn save_png(
    path: &Path,
    panels: &[Panel],
    width: u32,
    panel_height: u32,
) -> Result<(), PlotError> {
    REGISTER_FONT.call_once(|| {
        // The font bytes are a valid TTF shipped with the crate; failure would be a build defect.
        let _ = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT);
    });
    let backend_err = |e: &dyn std::fmt::Display| PlotError::Backend {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let height = panel_height.max(1) * panels.len().max(1) as u32;
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| backend_err(&e))?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (panel, area) in panels.iter().zip(areas.iter()) {
        draw_panel(panel, area).map_err(|e| match e {
            DrawFailure::NoData => PlotError::NoData(panel.title.clone()),
            DrawFailure::Backend(m) => backend_err(&m),
        })?;
    }
    root.present().map_err(|e| backend_err(&e))?;
    Ok(())
}

/// Width in pixels of one decimation bucket: dense curves are drawn as one min and one max per
/// bucket, since plotters' wide polylines grow miter spikes at sub-pixel zig-zags.
const PIXELS_PER_BUCKET: u32 = 2;

/// Finite points of `points`, reduced to the minimum and maximum (in x order) of each of `buckets`
/// equal x intervals of `x_range` when there are more than two points per bucket, so that peaks and
/// steps survive the thinning.
fn decimate_min_max(points: &[(f64, f64)], x_range: (f64, f64), buckets: usize) -> Vec<(f64, f64)> {
    let finite: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let span = x_range.1 - x_range.0;
    if finite.len() <= 2 * buckets || span <= 0.0 {
        return finite;
    }
    let bucket_of = |x: f64| (((x - x_range.0) / span * buckets as f64) as usize).min(buckets - 1);
    let mut out = Vec::with_capacity(2 * buckets + 2);
    let mut start = 0;
    while start < finite.len() {
        let b = bucket_of(finite[start].0);
        let mut end = start + 1;
        while end < finite.len() && bucket_of(finite[end].0) == b {
            end += 1;
        }
        let run = &finite[start..end];
        let (imin, imax) = run.iter().enumerate().fold((0, 0), |(lo, hi), (i, p)| {
            (
                if p.1 < run[lo].1 { i } else { lo },
                if p.1 > run[hi].1 { i } else { hi },
            )
        });
        let (first, second) = if imin <= imax {
            (imin, imax)
        } else {
            (imax, imin)
        };
        out.push(run[first]);
        if second != first {
            out.push(run[second]);
        }
        start = end;
    }
    out
}

/// How the ticks of one axis are written: values scaled by a power of 1000 (whose SI prefix
/// joins the axis unit, e.g. N/m -> GN/m) with as many decimals as the axis span needs, and
/// values within a rounding error of zero written as `0` (no `-5.551e-17` ticks).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisFormat {
    /// Power of ten the values are divided by (a multiple of 3).
    pub exponent: i32,
    /// Decimals written after scaling.
    pub decimals: usize,
    /// Scaled values smaller than this in magnitude are written as 0.
    zero_below: f64,
}

impl AxisFormat {
    /// The format of an axis from `lo` to `hi`.
    pub fn for_range(lo: f64, hi: f64) -> Self {
        let largest = lo.abs().max(hi.abs());
        let exponent = if largest > 0.0 && largest.is_finite() {
            // Plain values in [0.01, 1e5); else scale so that the largest tick lies in [1, 1000).
            if (1e-2..1e5).contains(&largest) {
                0
            } else {
                3 * (largest.log10() / 3.0).floor() as i32
            }
        } else {
            0
        };
        let scale = 10f64.powi(exponent);
        let span = ((hi - lo) / scale).abs();
        // Ticks are about a tenth of the span apart: one significant digit more than that.
        let decimals = if span > 0.0 && span.is_finite() {
            (2 - span.log10().floor() as i32).clamp(0, 9) as usize
        } else {
            3
        };
        Self {
            exponent,
            decimals,
            zero_below: 1e-9 * span.max(f64::MIN_POSITIVE),
        }
    }

    /// The tick text of `v`.
    pub fn tick(&self, v: f64) -> String {
        let x = v / 10f64.powi(self.exponent);
        if x.abs() < self.zero_below {
            return "0".to_string();
        }
        let text = format!("{x:.*}", self.decimals);
        let text = if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        };
        if text == "-0" { "0".to_string() } else { text }
    }

    /// `label` with the scale in its unit: `mesh stiffness [N/m]` -> `mesh stiffness [GN/m]`
    /// for an SI prefix that fits the unit, else `... [-] (x 1e9)`.
    pub(crate) fn axis_label(&self, label: &str) -> String {
        if self.exponent == 0 {
            return label.to_string();
        }
        let prefix = match self.exponent {
            12 => Some("T"),
            9 => Some("G"),
            6 => Some("M"),
            3 => Some("k"),
            -3 => Some("m"),
            -6 => Some("µ"),
            -9 => Some("n"),
            -12 => Some("p"),
            _ => None,
        };
        // Units that take an SI prefix: start with a letter, and not dimensionless or a ratio.
        let takes_prefix = |unit: &str| {
            unit.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
                && !["dB", "deg", "order", "rev"]
                    .iter()
                    .any(|u| unit.starts_with(u))
                && !unit.contains(' ')
        };
        if let (Some(open), true, Some(p)) = (label.rfind('['), label.ends_with(']'), prefix) {
            let unit = &label[open + 1..label.len() - 1];
            if takes_prefix(unit) {
                return format!("{}[{p}{unit}]", &label[..open]);
            }
        }
        format!("{label} (x 1e{})", self.exponent)
    }
}

enum DrawFailure {
    NoData,
    Backend(String),
}

/// Axis range of all finite points of a panel (vertical marks do not widen it), padded so that
/// flat curves stay visible.
fn data_range(panel: &Panel) -> Option<((f64, f64), (f64, f64))> {
    let finite = panel
        .series
        .iter()
        .filter(|s| s.style != SeriesStyle::VerticalMarks)
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite());
    let mut range: Option<((f64, f64), (f64, f64))> = None;
    for &(x, y) in finite {
        let ((x0, x1), (y0, y1)) = range.get_or_insert(((x, x), (y, y)));
        *x0 = x0.min(x);
        *x1 = x1.max(x);
        *y0 = y0.min(y);
        *y1 = y1.max(y);
    }
    range.map(|((x0, x1), (y0, y1))| {
        let pad = |lo: f64, hi: f64, frac: f64| {
            let span = hi - lo;
            let p = if span > 0.0 {
                span * frac
            } else {
                lo.abs().max(1.0) * 0.05
            };
            (lo - p, hi + p)
        };
        let (x0, x1) = if x1 > x0 { (x0, x1) } else { pad(x0, x1, 0.0) };
        ((x0, x1), pad(y0, y1, 0.05))
    })
}

/// Line width \[px\] and opacity of line series `index` of a panel with `lines` line series:
/// with two or more, the first (the reference, e.g. the healthy case) is a wide translucent band
/// under the others, so that a later curve that coincides with it over most of the range (the
/// cracked case) does not hide it. A lone curve is 1 px wide (dense signals stay crisp).
fn line_look(index: usize, lines: usize) -> (u32, f64) {
    if lines > 1 && index == 0 {
        (6, 0.4)
    } else if lines > 1 {
        (2, 1.0)
    } else {
        (1, 1.0)
    }
}

/// Legend font size \[px\] and line pitch \[px\].
const LEGEND_FONT_PX: u32 = 14;
const LEGEND_PITCH_PX: i32 = 22;
/// Length of a legend's line sample \[px\].
const LEGEND_SAMPLE_PX: i32 = 26;

fn draw_panel(
    panel: &Panel,
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
) -> Result<(), DrawFailure> {
    let be = |e: &dyn std::fmt::Display| DrawFailure::Backend(e.to_string());
    let ((x0, x1), (y0, y1)) = data_range(panel).ok_or(DrawFailure::NoData)?;
    let (fx, fy) = (AxisFormat::for_range(x0, x1), AxisFormat::for_range(y0, y1));
    // The legend goes in a column right of the chart, outside the data.
    let font = (FONT_FAMILY, f64::from(LEGEND_FONT_PX))
        .into_font()
        .color(&BLACK);
    let mut text_w = 0;
    for s in panel.series.iter().filter(|s| !s.label.is_empty()) {
        let (w, _) = area
            .estimate_text_size(&s.label, &font)
            .map_err(|e| be(&e))?;
        text_w = text_w.max(w);
    }
    let width = area.dim_in_pixel().0;
    let legend_w = if text_w == 0 {
        0
    } else {
        (text_w + LEGEND_SAMPLE_PX as u32 + 24).min(width * 2 / 5)
    };
    let (chart_area, legend_area) = area.split_horizontally(width - legend_w);
    let mut chart = ChartBuilder::on(&chart_area)
        .caption(&panel.title, (FONT_FAMILY, 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| be(&e))?;
    let (x_desc, y_desc) = (fx.axis_label(&panel.x_label), fy.axis_label(&panel.y_label));
    chart
        .configure_mesh()
        .x_desc(&x_desc)
        .y_desc(&y_desc)
        .label_style((FONT_FAMILY, 14))
        .x_label_formatter(&|v| fx.tick(*v))
        .y_label_formatter(&|v| fy.tick(*v))
        .draw()
        .map_err(|e| be(&e))?;
    let buckets = (chart.plotting_area().dim_in_pixel().0 / PIXELS_PER_BUCKET).max(1) as usize;
    let lines = panel
        .series
        .iter()
        .filter(|s| s.style != SeriesStyle::VerticalMarks)
        .count();
    let mut legend = Vec::new();
    let mut line_index = 0;
    for (i, series) in panel.series.iter().enumerate() {
        let colour = PALETTE[i % PALETTE.len()];
        match series.style {
            SeriesStyle::VerticalMarks => {
                let style = colour.mix(0.8).stroke_width(1);
                for &(x, _) in series.points.iter().filter(|(x, _)| (x0..=x1).contains(x)) {
                    chart
                        .draw_series(DashedLineSeries::new([(x, y0), (x, y1)], 6, 4, style))
                        .map_err(|e| be(&e))?;
                }
                legend.push((series.label.as_str(), style, true, false));
            }
            SeriesStyle::Line | SeriesStyle::LineWithMarkers => {
                let (w, alpha) = line_look(line_index, lines);
                line_index += 1;
                let style = colour.mix(alpha).stroke_width(w);
                let points = decimate_min_max(&series.points, (x0, x1), buckets);
                if w > 1 {
                    // One path per segment: a wide polyline grows miter spikes far out of the
                    // chart where a dense curve turns sharply.
                    chart
                        .draw_series(
                            points
                                .windows(2)
                                .map(|p| PathElement::new(vec![p[0], p[1]], style)),
                        )
                        .map_err(|e| be(&e))?;
                } else {
                    chart
                        .draw_series(LineSeries::new(points, style))
                        .map_err(|e| be(&e))?;
                }
                let markers = series.style == SeriesStyle::LineWithMarkers;
                if markers {
                    let finite = series
                        .points
                        .iter()
                        .copied()
                        .filter(|(x, y)| x.is_finite() && y.is_finite());
                    chart
                        .draw_series(finite.map(|p| Circle::new(p, 4, colour.filled())))
                        .map_err(|e| be(&e))?;
                }
                legend.push((series.label.as_str(), style, false, markers));
            }
        }
    }
    // The legend column: a line sample (dashed for marks, with a dot for markers) and the label.
    for (j, (label, style, dashed, markers)) in
        legend.iter().filter(|(l, ..)| !l.is_empty()).enumerate()
    {
        let y = 40 + LEGEND_PITCH_PX * j as i32;
        let (a, b) = (6, 6 + LEGEND_SAMPLE_PX);
        if *dashed {
            legend_area
                .draw(&DashedPathElement::new(vec![(a, y), (b, y)], 5, 3, *style))
                .map_err(|e| be(&e))?;
        } else {
            legend_area
                .draw(&PathElement::new(vec![(a, y), (b, y)], *style))
                .map_err(|e| be(&e))?;
        }
        if *markers {
            legend_area
                .draw(&Circle::new(((a + b) / 2, y), 4, style.color.filled()))
                .map_err(|e| be(&e))?;
        }
        legend_area
            .draw_text(label, &font, (b + 8, y - 8))
            .map_err(|e| be(&e))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_a_png_with_the_requested_size() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("fig.png");
        let sine: Vec<(f64, f64)> = (0..100)
            .map(|i| (i as f64 * 0.1, (i as f64 * 0.1).sin()))
            .collect();
        let panels = [
            Panel::new("sine", "x [rad]", "y [-]").with(Series::new("sin", sine.clone())),
            Panel::new("flat", "x [rad]", "y [-]")
                .with(Series::new("one", vec![(0.0, 1.0), (1.0, 1.0)])),
        ];
        save_png(&path, &panels, 640, 300).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        // IHDR width and height, big endian, at bytes 16..24.
        let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
        let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
        assert_eq!((w, h), (640, 600));
    }

    #[test]
    fn decimation_keeps_the_extremes_of_each_bucket() {
        let pts: Vec<(f64, f64)> = (0..10_000)
            .map(|i| (i as f64, ((i * 7919) % 1000) as f64))
            .collect();
        let out = decimate_min_max(&pts, (0.0, 10_000.0), 100);
        assert!(out.len() <= 200, "{}", out.len());
        // every bucket of 100 consecutive points keeps its own max and min
        for b in 0..100 {
            let chunk = &pts[b * 100..(b + 1) * 100];
            let max = chunk.iter().map(|p| p.1).fold(f64::MIN, f64::max);
            let min = chunk.iter().map(|p| p.1).fold(f64::MAX, f64::min);
            let kept: Vec<f64> = out
                .iter()
                .filter(|p| (p.0 as usize) / 100 == b)
                .map(|p| p.1)
                .collect();
            assert!(kept.contains(&max) && kept.contains(&min), "bucket {b}");
        }
        assert!(out.windows(2).all(|w| w[0].0 < w[1].0), "x order kept");
        let few = vec![(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0)];
        assert_eq!(
            decimate_min_max(&few, (0.0, 2.0), 10),
            vec![(0.0, 1.0), (2.0, 3.0)]
        );
    }

    #[test]
    fn ticks_are_engineering_values_with_the_prefix_in_the_unit() {
        // A stiffness axis of 1.9e9..2.4e9 N/m: ticks in GN/m, not "2.400e9".
        let f = AxisFormat::for_range(1.9e9, 2.4e9);
        assert_eq!(f.exponent, 9);
        assert_eq!(f.tick(2.4e9), "2.4");
        assert_eq!(f.tick(2.05e9), "2.05");
        assert_eq!(
            f.axis_label("mesh stiffness [N/m]"),
            "mesh stiffness [GN/m]"
        );
        // A symmetric axis: a tick at a rounding error of zero is written 0.
        let f = AxisFormat::for_range(-1.0, 1.0);
        assert_eq!(f.exponent, 0);
        assert_eq!(f.tick(-5.551e-17), "0");
        assert_eq!(f.tick(-0.25), "-0.25");
        assert_eq!(f.tick(0.0), "0");
        assert_eq!(f.axis_label("y [-]"), "y [-]");
        // Moderate values stay plain; small ones take a prefix or a factor.
        let f = AxisFormat::for_range(-100.0, 10.0);
        assert_eq!((f.exponent, f.tick(-40.0)), (0, "-40".to_string()));
        let f = AxisFormat::for_range(0.0, 1.5e-4);
        assert_eq!(f.exponent, -6);
        assert_eq!(f.tick(1.5e-4), "150");
        assert_eq!(f.axis_label("dte [m]"), "dte [µm]");
        assert_eq!(f.axis_label("ratio [-]"), "ratio [-] (x 1e-6)");
        assert_eq!(f.axis_label("level [dB re 1]"), "level [dB re 1] (x 1e-6)");
        let f = AxisFormat::for_range(2.0e5, 2.3e5);
        assert_eq!(f.axis_label("axle load [N]"), "axle load [kN]");
        assert_eq!(f.tick(2.25e5), "225");
    }

    #[test]
    fn mesh_marks_are_the_harmonics_and_their_sidebands() {
        // 848.8 Hz mesh of a 36.9 Hz pinion (23 teeth at 100 km/h, docs/model.md section 11).
        let (mesh, side) = mesh_marks(848.8, 36.9, 3, 1, 2000.0);
        assert_eq!(mesh, vec![848.8, 1697.6]);
        let want = [848.8 - 36.9, 848.8 + 36.9, 1697.6 - 36.9, 1697.6 + 36.9];
        assert_eq!(side.len(), 4);
        for (a, b) in side.iter().zip(want) {
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
        assert_eq!(
            amplitude_db(&[1.0, 0.1, 0.0], 1.0, -100.0),
            vec![0.0, -20.0, -100.0]
        );
    }

    #[test]
    fn styled_series_draw() {
        let dir = tempfile::tempdir().unwrap();
        let pts: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, (i * i) as f64)).collect();
        let panel = Panel::new("styles", "crack [%]", "k [N/m]")
            .with(Series::new("healthy", pts.clone()))
            .with(Series::new("cracked", pts).with_markers())
            .with(Series::vertical_marks("marks", &[1.5, 2.5, 99.0]));
        save_png(&dir.path().join("s.png"), &[panel], 640, 300).unwrap();
        assert!(dir.path().join("s.png").is_file());
    }

    #[test]
    fn panel_without_finite_data_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let panels =
            [Panel::new("empty", "x", "y").with(Series::new("nan", vec![(f64::NAN, 1.0)]))];
        let err = save_png(&dir.path().join("e.png"), &panels, 100, 100).unwrap_err();
        assert!(matches!(err, PlotError::NoData(ref t) if t == "empty"));
    }
}
