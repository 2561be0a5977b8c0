//! Line plots written as PNG and SVG, with an embedded font so they render on any machine.

use std::path::Path;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// One line of a plot.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label; empty to leave the line out of the legend.
    pub label: String,
    /// The points, in plot units.
    pub points: Vec<(f64, f64)>,
    /// Line colour.
    pub colour: RGBColor,
    /// How the points are drawn.
    pub stroke: Stroke,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line through the points.
    Solid,
    /// A dashed line (for references and commands).
    Dashed,
    /// A dot at each point (for measured samples).
    Dots,
}

impl Series {
    /// A solid line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, colour: RGBColor) -> Self {
        Self { label: label.into(), points, colour, stroke: Stroke::Solid }
    }

    /// A dashed line.
    pub fn dashed(label: impl Into<String>, points: Vec<(f64, f64)>, colour: RGBColor) -> Self {
        Self { stroke: Stroke::Dashed, ..Self::line(label, points, colour) }
    }

    /// A dot at each point.
    pub fn dots(label: impl Into<String>, points: Vec<(f64, f64)>, colour: RGBColor) -> Self {
        Self { stroke: Stroke::Dots, ..Self::line(label, points, colour) }
    }
}

/// One panel: a title, axis labels and its lines.
#[derive(Debug, Clone)]
pub struct Panel {
    /// Panel title.
    pub title: String,
    /// X axis label, with unit.
    pub x_label: String,
    /// Y axis label, with unit.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
}

/// Colours used across the project's figures.
pub mod colours {
    use plotters::style::RGBColor;
    /// The conventional PID.
    pub const PID: RGBColor = RGBColor(200, 40, 40);
    /// The reversed-integral PID.
    pub const REVERSED: RGBColor = RGBColor(30, 90, 200);
    /// Commands and references.
    pub const COMMAND: RGBColor = RGBColor(90, 90, 90);
    /// A third line.
    pub const OTHER: RGBColor = RGBColor(20, 140, 60);
}

/// A plotting failure (file system or drawing backend), as text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlotError(pub String);

impl core::fmt::Display for PlotError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "plot: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

fn plot_error(e: impl core::fmt::Display) -> PlotError {
    PlotError(e.to_string())
}

/// Registers the embedded DejaVu Sans as the plots' font (idempotent).
fn register_font() -> Result<(), PlotError> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
            .is_ok()
    });
    if ok { Ok(()) } else { Err(PlotError("cannot load the embedded font".into())) }
}

/// Writes `panels` stacked vertically to `<stem>.png` and `<stem>.svg`; returns both paths.
///
/// # Errors
/// The folder cannot be written, or the drawing backend fails.
pub fn write(stem: &Path, panels: &[Panel]) -> Result<[std::path::PathBuf; 2], PlotError> {
    register_font()?;
    if let Some(folder) = stem.parent() {
        std::fs::create_dir_all(folder).map_err(plot_error)?;
    }
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let size = (1000, 360 * panels.len().max(1) as u32);
    draw(BitMapBackend::new(&png, size).into_drawing_area(), panels)?;
    draw(SVGBackend::new(&svg, size).into_drawing_area(), panels)?;
    Ok([png, svg])
}

fn draw<B: DrawingBackend>(
    root: DrawingArea<B, plotters::coord::Shift>,
    panels: &[Panel],
) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(plot_error)?;
    for (area, panel) in root.split_evenly((panels.len().max(1), 1)).iter().zip(panels) {
        draw_panel(area, panel)?;
    }
    root.present().map_err(plot_error)
}

/// An axis range, `(low, high)`.
type Range = (f64, f64);

/// The axis ranges of `panel`: its finite points' extent, padded.
///
/// # Errors
/// No finite point, or an extent that is not a finite, non-empty range once padded (values near
/// `f64::MAX`, or so large that the padding vanishes): plotters would loop for ever over such an
/// axis.
fn bounds(panel: &Panel) -> Result<(Range, Range), PlotError> {
    let points = panel.series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) =
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in points.filter(|(x, y)| x.is_finite() && y.is_finite()) {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if x0 > x1 {
        return Err(PlotError(format!("panel \"{}\" has no finite point to plot", panel.title)));
    }
    if x0 == x1 {
        (x0, x1) = (x0 - 1.0, x1 + 1.0);
    }
    let pad = if y1 > y0 { 0.08 * (y1 - y0) } else { 1.0 };
    // Headroom for the legend: a band above the curves, so that an upper corner is free for it
    // (see `emptiest_corner`) however the curves fill the plot.
    let legend = if panel.series.iter().any(|s| !s.label.is_empty()) { 3.0 * pad } else { 0.0 };
    let (y0, y1) = (y0 - pad, y1 + pad + legend);
    let usable = |low: f64, high: f64| low.is_finite() && high.is_finite() && low < high;
    if usable(x0, x1) && usable(y0, y1) {
        Ok(((x0, x1), (y0, y1)))
    } else {
        Err(PlotError(format!(
            "panel \"{}\" spans x {x0:e} to {x1:e}, y {y0:e} to {y1:e}: not a plottable range",
            panel.title
        )))
    }
}

/// An axis tick as plotters writes it (at most five decimals), except that a tick which rounds to
/// zero reads `0.0`: the key points of a range through zero land a rounding error either side of
/// it, and plotters printed the negative one as `-0.0`.
fn tick_label(value: &f64) -> String {
    // Half the last printed decimal: everything below prints as zero anyway, only its sign goes.
    const PRINTS_AS_ZERO: f64 = 5e-6;
    let value = if value.abs() < PRINTS_AS_ZERO { 0.0 } else { *value };
    RangedCoordf64::format(&value)
}

fn draw_panel<B: DrawingBackend>(
    area: &DrawingArea<B, plotters::coord::Shift>,
    panel: &Panel,
) -> Result<(), PlotError> {
    let ((x0, x1), (y0, y1)) = bounds(panel)?;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .x_label_formatter(&tick_label)
        .y_label_formatter(&tick_label)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(plot_error)?;
    for series in &panel.series {
        // Width 1: plotters draws wider, nearly vertical segments with spurious spikes.
        let style = ShapeStyle::from(&series.colour).stroke_width(1);
        let colour = series.colour;
        let points = series.points.iter().copied();
        let drawn = match series.stroke {
            Stroke::Solid => chart.draw_series(LineSeries::new(points, style)),
            Stroke::Dashed => chart.draw_series(DashedLineSeries::new(points, 6, 4, style)),
            Stroke::Dots => chart.draw_series(points.map(|p| Circle::new(p, 1, style.filled()))),
        };
        let drawn = drawn.map_err(plot_error)?;
        // An empty label keeps a line out of the legend (a second line of the same meaning).
        if !series.label.is_empty() {
            drawn.label(series.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        }
    }
    chart
        .configure_series_labels()
        .position(emptiest_corner(panel, (x0, x1), (y0, y1)))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(plot_error)
}

/// The corner of the plot whose box (a third of the width, a quarter of the height) the fewest
/// points of `panel` fall in: where the legend hides the least of the curves.
fn emptiest_corner(
    panel: &Panel,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> SeriesLabelPosition {
    let (w, h) = ((x1 - x0) / 3.0, (y1 - y0) / 4.0);
    let corners = [
        (SeriesLabelPosition::UpperRight, x1 - w..=x1, y1 - h..=y1),
        (SeriesLabelPosition::UpperLeft, x0..=x0 + w, y1 - h..=y1),
        (SeriesLabelPosition::LowerRight, x1 - w..=x1, y0..=y0 + h),
        (SeriesLabelPosition::LowerLeft, x0..=x0 + w, y0..=y0 + h),
    ];
    let points = || panel.series.iter().flat_map(|s| s.points.iter());
    let inside =
        |(_, xs, ys): &(_, std::ops::RangeInclusive<f64>, std::ops::RangeInclusive<f64>)| {
            points().filter(|(x, y)| xs.contains(x) && ys.contains(y)).count()
        };
    // `min_by_key` keeps the first of equal counts: the upper right, plotters' usual place.
    corners.into_iter().min_by_key(inside).map_or(SeriesLabelPosition::UpperRight, |c| c.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panel(points: Vec<(f64, f64)>) -> Panel {
        Panel {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![Series::line("s", points, colours::PID)],
        }
    }

    #[test]
    fn the_legend_goes_to_the_corner_the_curves_leave_free() {
        // A rising line fills the lower left and the upper right.
        let rising = panel((0..=100).map(|i| (f64::from(i), f64::from(i))).collect());
        let corner = emptiest_corner(&rising, (0.0, 100.0), (0.0, 100.0));
        assert!(matches!(corner, SeriesLabelPosition::UpperLeft), "{corner:?}");
        // A falling one fills the upper left and the lower right.
        let falling = panel((0..=100).map(|i| (f64::from(i), f64::from(100 - i))).collect());
        let corner = emptiest_corner(&falling, (0.0, 100.0), (0.0, 100.0));
        assert!(matches!(corner, SeriesLabelPosition::UpperRight), "{corner:?}");
    }

    #[test]
    fn a_tick_at_zero_has_no_sign() {
        assert_eq!(tick_label(&-1.7e-17), "0.0");
        assert_eq!(tick_label(&-0.0), "0.0");
        assert_eq!(tick_label(&-0.25), "-0.25");
        assert_eq!(tick_label(&1e-4), "0.0001");
    }

    #[test]
    fn ranges_without_a_finite_extent_are_refused() {
        // No point at all, only non-finite points, or an extent whose padding overflows: each
        // used to give an infinite or empty axis on which plotters never finished.
        for points in [
            vec![],
            vec![(f64::NAN, 1.0), (0.0, f64::INFINITY)],
            vec![(0.0, -f64::MAX), (1.0, f64::MAX)],
            vec![(1e300, 0.0)],
        ] {
            assert!(bounds(&panel(points.clone())).is_err(), "{points:?}");
        }
        let folder = std::env::temp_dir().join(format!("stiction-figures-{}", std::process::id()));
        assert!(write(&folder.join("empty"), &[panel(vec![])]).is_err());
        let _ = std::fs::remove_dir_all(&folder);
    }

    #[test]
    fn ordinary_ranges_are_padded() {
        // Lines without a legend entry: no headroom for one.
        let unlabelled = |points| {
            let mut panel = panel(points);
            panel.series[0].label.clear();
            panel
        };
        let ((x0, x1), (y0, y1)) = bounds(&unlabelled(vec![(0.0, 1.0), (2.0, 3.0)])).unwrap();
        // 8 % of the y extent either side; x unpadded. Exact in binary up to rounding of 0.16.
        assert_eq!((x0, x1), (0.0, 2.0));
        approx::assert_relative_eq!(y0, 0.84, max_relative = 1e-15);
        approx::assert_relative_eq!(y1, 3.16, max_relative = 1e-15);
        // A single point gets a unit range around it.
        assert_eq!(bounds(&unlabelled(vec![(5.0, 2.0)])).unwrap(), ((4.0, 6.0), (1.0, 3.0)));
        // With a legend, three paddings more above the curves (0.48): room for it.
        let (_, (_, y1)) = bounds(&panel(vec![(0.0, 1.0), (2.0, 3.0)])).unwrap();
        approx::assert_relative_eq!(y1, 3.64, max_relative = 1e-15);
    }
}
