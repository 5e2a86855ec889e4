//! SVG charts for the command-line outputs: line charts (solid, dashed, markers), grouped bar
//! charts and multi-panel figures, drawn with `plotters` on its SVG backend only (no font or
//! bitmap stack). Every chart has a title, axis labels with units and a legend.

use super::CliError;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Figure size of one panel, pixels.
const PANEL_SIZE_PX: (u32, u32) = (900, 560);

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
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_err)?;
    for (i, s) in chart.series.iter().enumerate() {
        let c = color(s.color.unwrap_or(i));
        let pts = finite(s);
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
        if !s.label.is_empty() {
            let style = s.style;
            anno.label(s.label.clone())
                .legend(move |(x, y)| match style {
                    LineStyle::Markers => Circle::new((x + 10, y), 4, c.filled()).into_dyn(),
                    _ => PathElement::new(vec![(x, y), (x + 22, y)], c.stroke_width(2)).into_dyn(),
                });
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
