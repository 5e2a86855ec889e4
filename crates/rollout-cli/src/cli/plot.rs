//! SVG charts for the command-line outputs: line charts (solid, dashed, markers), grouped bar
//! charts and multi-panel figures, drawn with `plotters` on its SVG backend only (no font or
//! bitmap stack). Every chart has a title, axis labels with units and a legend.

use super::CliError;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Figure size of one panel, pixels.
const PANEL_SIZE_PX: (u32, u32) = (900, 560);

/// Largest distance, in pixels of one panel, between a drawn line and the data it stands for:
/// lines are simplified (Ramer–Douglas–Peucker) to this tolerance before drawing, which keeps
/// every visible feature (peaks included) and bounds the SVG size by the picture rather than by
/// the number of recorded samples.
const LINE_TOLERANCE_PX: f64 = 0.5;

/// Tick labels along one axis: about this many, so their decimals follow from the span.
const TICKS_PER_AXIS: f64 = 10.0;

/// Most decimals a tick label shows.
const MAX_TICK_DECIMALS: i32 = 6;

/// Colour-blind-safe palette (Okabe–Ito), cycled over series.
const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(240, 228, 66),
];

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineStyle {
    /// A solid line.
    Solid,
    /// A dashed line (reference lines, limits, authority lines).
    Dashed,
    /// Unconnected markers (scatter).
    Markers,
}

/// One named series of (x, y) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Drawing style.
    pub style: LineStyle,
    /// Palette index override (so related series share a colour); `None` = by position.
    pub color: Option<usize>,
}

impl Series {
    /// A solid line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            style: LineStyle::Solid,
            color: None,
        }
    }

    /// A dashed line.
    pub fn dashed(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            style: LineStyle::Dashed,
            color: None,
        }
    }

    /// Markers only.
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            style: LineStyle::Markers,
            color: None,
        }
    }

    /// Uses palette colour `index` (cycled).
    pub fn with_color(mut self, index: usize) -> Self {
        self.color = Some(index);
        self
    }
}

/// A line chart with labelled axes and a legend.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label, with unit, e.g. `slip ratio λ [-]`.
    pub x_label: String,
    /// y-axis label, with unit.
    pub y_label: String,
    /// The series.
    pub series: Vec<Series>,
    /// Fixed x range; `None` = from the data.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; `None` = from the data.
    pub y_range: Option<(f64, f64)>,
}

impl LineChart {
    /// An empty chart.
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
            x_range: None,
            y_range: None,
        }
    }

    /// Adds a series.
    pub fn with(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Fixes the x range.
    pub fn x_range(mut self, min: f64, max: f64) -> Self {
        self.x_range = Some((min, max));
        self
    }

    /// Fixes the y range.
    pub fn y_range(mut self, min: f64, max: f64) -> Self {
        self.y_range = Some((min, max));
        self
    }

    /// Renders the chart as an SVG document.
    pub fn to_svg(&self) -> Result<String, CliError> {
        panels_svg(std::slice::from_ref(self), 1)
    }
}

/// Renders several line charts as panels of one SVG figure, `columns` panels per row.
pub fn panels_svg(charts: &[LineChart], columns: usize) -> Result<String, CliError> {
    let columns = columns.max(1);
    let rows = charts.len().div_ceil(columns).max(1);
    let size = (
        PANEL_SIZE_PX.0 * columns as u32,
        PANEL_SIZE_PX.1 * rows as u32,
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let areas = root.split_evenly((rows, columns));
        for (chart, area) in charts.iter().zip(areas.iter()) {
            draw_line_chart(chart, area)?;
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

fn plot_err(e: impl std::fmt::Display) -> CliError {
    CliError::failed(format!("plotting failed: {e}"))
}

fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Data range with 5 % padding; degenerate ranges are widened so the axis is drawable.
fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(1.0) {
        let pad = 0.5 * lo.abs().max(1.0);
        return (lo - pad, hi + pad);
    }
    (lo - 0.05 * span, hi + 0.05 * span)
}

/// The points of `points` a line through them needs within `tolerance_px`, with x and y
/// scaled to pixels by `scale` (Ramer–Douglas–Peucker; the first and last points are kept).
pub fn simplify(points: &[(f64, f64)], scale: (f64, f64), tolerance_px: f64) -> Vec<(f64, f64)> {
    if points.len() <= 2 {
        return points.to_vec();
    }
    let px = |p: (f64, f64)| (p.0 * scale.0, p.1 * scale.1);
    let mut keep = vec![false; points.len()];
    keep[0] = true;
    keep[points.len() - 1] = true;
    let mut stack = vec![(0, points.len() - 1)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (ax, ay) = px(points[a]);
        let (bx, by) = px(points[b]);
        let (dx, dy) = (bx - ax, by - ay);
        let len2 = dx * dx + dy * dy;
        let mut worst = (a, -1.0);
        for (k, &p) in points.iter().enumerate().take(b).skip(a + 1) {
            let (x, y) = px(p);
            // Distance to the segment a–b (to point a when the segment has no length).
            let t = if len2 > 0.0 {
                (((x - ax) * dx + (y - ay) * dy) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (ex, ey) = (x - (ax + t * dx), y - (ay + t * dy));
            let d2 = ex * ex + ey * ey;
            if d2 > worst.1 {
                worst = (k, d2);
            }
        }
        if worst.1 > tolerance_px * tolerance_px {
            keep[worst.0] = true;
            stack.push((a, worst.0));
            stack.push((worst.0, b));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect()
}

/// A tick label: decimals from the axis span (about [`TICKS_PER_AXIS`] ticks), and a value
/// that rounds to zero written `0`, never `-0.0`.
pub fn tick_label(value: f64, span: f64) -> String {
    let step = (span.abs() / TICKS_PER_AXIS).max(f64::MIN_POSITIVE);
    let decimals = (-step.log10().floor()).clamp(0.0, f64::from(MAX_TICK_DECIMALS)) as usize;
    let text = format!("{value:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_owned()
    } else {
        text
    }
}

fn draw_line_chart<DB: DrawingBackend>(
    chart: &LineChart,
    area: &DrawingArea<DB, Shift>,
) -> Result<(), CliError> {
    let finite = |s: &Series| {
        s.points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect::<Vec<_>>()
    };
    let (x0, x1) = chart.x_range.unwrap_or_else(|| {
        padded_range(
            chart
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0)),
        )
    });
    let (y0, y1) = chart.y_range.unwrap_or_else(|| {
        padded_range(
            chart
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1)),
        )
    });
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    let (x_span, y_span) = (x1 - x0, y1 - y0);
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .x_label_formatter(&|v| tick_label(*v, x_span))
        .y_label_formatter(&|v| tick_label(*v, y_span))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_err)?;
    let scale = (
        f64::from(area.dim_in_pixel().0) / x_span.abs().max(f64::MIN_POSITIVE),
        f64::from(area.dim_in_pixel().1) / y_span.abs().max(f64::MIN_POSITIVE),
    );
    let mut labelled: Vec<(String, LineStyle, RGBColor)> = Vec::new();
    for (i, s) in chart.series.iter().enumerate() {
        let c = color(s.color.unwrap_or(i));
        let pts = match s.style {
            LineStyle::Markers => finite(s),
            LineStyle::Solid | LineStyle::Dashed => simplify(&finite(s), scale, LINE_TOLERANCE_PX),
        };
        let anno = match s.style {
            LineStyle::Solid => ctx
                .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(plot_err)?,
            LineStyle::Dashed => ctx
                .draw_series(DashedLineSeries::new(pts, 10, 6, c.stroke_width(2)))
                .map_err(plot_err)?,
            LineStyle::Markers => ctx
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 3, c.filled())))
                .map_err(plot_err)?,
        };
        // One legend entry per series: a repeated label of the same look (the two corridor
        // lines, say) is not listed again.
        let label = s.label.trim().to_owned();
        let key = (label.clone(), s.style, c);
        if !label.is_empty() && !labelled.contains(&key) {
            labelled.push(key);
            let anno = anno.label(label);
            match s.style {
                LineStyle::Markers => {
                    anno.legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
                }
                // A dashed series gets a dashed mark: two dashes with a gap.
                LineStyle::Dashed => {
                    anno.legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new(vec![(0, 0), (8, 0)], c.stroke_width(2))
                            + PathElement::new(vec![(13, 0), (22, 0)], c.stroke_width(2))
                    });
                }
                LineStyle::Solid => {
                    anno.legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 22, y)], c.stroke_width(2))
                    });
                }
            }
        }
    }
    if chart.series.iter().any(|s| !s.label.is_empty()) {
        ctx.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(plot_err)?;
    }
    Ok(())
}

/// A grouped bar chart: one group of bars per category, one bar per named value set.
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label (what the categories are), e.g. `latency [ms]`.
    pub x_label: String,
    /// y-axis label, with unit.
    pub y_label: String,
    /// Category names along x.
    pub categories: Vec<String>,
    /// (legend label, one value per category).
    pub groups: Vec<(String, Vec<f64>)>,
}

/// Renders bar charts side by side in one SVG figure.
pub fn bar_panels_svg(charts: &[BarChart]) -> Result<String, CliError> {
    let n = charts.len().max(1);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (PANEL_SIZE_PX.0 * n as u32, PANEL_SIZE_PX.1))
            .into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let areas = root.split_evenly((1, n));
        for (chart, area) in charts.iter().zip(areas.iter()) {
            draw_bar_chart(chart, area)?;
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

fn draw_bar_chart<DB: DrawingBackend>(
    chart: &BarChart,
    area: &DrawingArea<DB, Shift>,
) -> Result<(), CliError> {
    let n = chart.categories.len().max(1);
    let values = || {
        chart
            .groups
            .iter()
            .flat_map(|(_, v)| v.iter().copied())
            .filter(|v| v.is_finite())
    };
    let top = values().fold(0.0_f64, f64::max);
    let bottom = values().fold(0.0_f64, f64::min);
    let top = if top - bottom <= 0.0 {
        bottom + 1.0
    } else {
        top + 0.12 * (top - bottom)
    };
    let categories = chart.categories.clone();
    // Categories sit at integer x; with at most n labels the mesh's key points are exactly
    // the integers, which the formatter names.
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), bottom..top)
        .map_err(plot_err)?;
    ctx.configure_mesh()
        .disable_x_mesh()
        .x_labels(n)
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .y_label_formatter(&|v| tick_label(*v, top - bottom))
        .x_label_formatter(&|x| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 {
                categories.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .draw()
        .map_err(plot_err)?;
    let width = 0.8 / chart.groups.len().max(1) as f64;
    for (g, (label, values)) in chart.groups.iter().enumerate() {
        let c = color(g);
        let anno = ctx
            .draw_series(
                values
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.is_finite())
                    .map(|(i, &v)| {
                        let x0 = i as f64 - 0.4 + width * g as f64;
                        Rectangle::new([(x0, 0.0), (x0 + 0.95 * width, v)], c.filled())
                    }),
            )
            .map_err(plot_err)?;
        anno.label(label.clone())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], c.filled()));
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(plot_err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_never_read_minus_zero() {
        // A tick a rounding error below zero is zero.
        assert_eq!(tick_label(-1e-17, 2.0), "0");
        assert_eq!(tick_label(-0.0, 100.0), "0");
        // Decimals follow the span: steps of 0.2 over 2, whole numbers over 100.
        assert_eq!(tick_label(-0.4, 2.2), "-0.4");
        assert_eq!(tick_label(250.0, 700.0), "250");
        assert_eq!(tick_label(0.05, 0.3), "0.05");
    }

    #[test]
    fn simplification_keeps_the_picture_with_far_fewer_points() {
        // 100,000 samples of a smooth curve with one narrow spike: the simplified line stays
        // within the tolerance of every sample and keeps the spike's top.
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                let x = f64::from(i) * 1e-4;
                let spike = if i == 40_000 { 5.0 } else { 0.0 };
                (x, x.sin() + spike)
            })
            .collect();
        let scale = (900.0 / 10.0, 560.0 / 7.0);
        let kept = simplify(&pts, scale, LINE_TOLERANCE_PX);
        assert!(kept.len() < 400, "{} points", kept.len());
        assert!(kept.contains(&pts[40_000]));
        assert_eq!(kept.first(), pts.first());
        assert_eq!(kept.last(), pts.last());
        // Every sample lies within the tolerance of the polyline through the kept points.
        let mut k = 0;
        for &(x, y) in &pts {
            while kept[k + 1].0 < x {
                k += 1;
            }
            // Perpendicular distance, in pixels, to the kept segment around x.
            let (a, b) = (kept[k], kept[k + 1]);
            let (ax, ay, bx, by) = (a.0 * scale.0, a.1 * scale.1, b.0 * scale.0, b.1 * scale.1);
            let (px, py) = (x * scale.0, y * scale.1);
            let (dx, dy) = (bx - ax, by - ay);
            let t = (((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            let d = (px - ax - t * dx).hypot(py - ay - t * dy);
            assert!(d <= LINE_TOLERANCE_PX + 1e-9, "x = {x}: {d} px");
        }
    }

    #[test]
    fn a_repeated_label_is_listed_once_and_dashed_series_get_dashed_marks() {
        let chart = LineChart::new("t", "x [m]", "y [m]")
            .with(Series::line("run", vec![(0.0, 0.0), (1.0, 1.0)]))
            .with(Series::dashed("corridor", vec![(0.0, 1.0), (1.0, 1.0)]).with_color(6))
            .with(Series::dashed("corridor ", vec![(0.0, -1.0), (1.0, -1.0)]).with_color(6));
        let svg = chart.to_svg().unwrap();
        let texts: Vec<&str> = svg.lines().map(str::trim).collect();
        assert_eq!(
            texts.iter().filter(|l| **l == "corridor").count(),
            1,
            "{svg}"
        );
        assert_eq!(texts.iter().filter(|l| **l == "run").count(), 1);
        // The legend's dashed mark: two short black segments (8 and 9 px) side by side.
        let short_black_paths = svg
            .lines()
            .filter(|l| l.contains("<polyline") && l.contains("#000000"))
            .filter(|l| {
                let pts = l.split("points=\"").nth(1).unwrap_or("");
                let xs: Vec<f64> = pts
                    .split_whitespace()
                    .filter_map(|p| p.split(',').next()?.parse().ok())
                    .collect();
                xs.len() == 2 && (xs[1] - xs[0]).abs() <= 9.0
            })
            .count();
        assert!(short_black_paths >= 2, "{svg}");
    }
}
