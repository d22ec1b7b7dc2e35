//! The plain data description of a chart: what the caller builds, what the renderers read.

use crate::color::{Color, Colormap, palette};

/// One chart: a title, two axes, data series, annotations, a legend and an optional colour bar.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Title drawn above the plot area; empty for none.
    pub title: String,
    /// Total width in px (including margins).
    pub width: u32,
    /// Total height in px (including margins).
    pub height: u32,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// Data series, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// Text labels at data coordinates, drawn on top of the series.
    pub annotations: Vec<Annotation>,
    /// Where the legend goes; only series with a name appear in it.
    pub legend: LegendPosition,
    /// A colour scale drawn at the right of the plot area, explaining per-point colours.
    /// Leave it `None` on a chart with a heat map: the heat map draws its own.
    pub colorbar: Option<ColorBar>,
    /// A heat map (grid of coloured cells) drawn under the series, with its colour bar.
    pub heatmap: Option<HeatMap>,
    /// Draw one data unit as the same number of px on both (linear) axes, widening the range
    /// of one of them as needed: polar plots and orbits, whose angles must be true.
    pub equal_aspect: bool,
}

impl Default for Chart {
    fn default() -> Self {
        Chart {
            title: String::new(),
            width: 720,
            height: 450,
            x: Axis::linear(""),
            y: Axis::linear(""),
            series: Vec::new(),
            annotations: Vec::new(),
            legend: LegendPosition::Auto,
            colorbar: None,
            heatmap: None,
            equal_aspect: false,
        }
    }
}

impl Chart {
    /// A 720 x 450 px chart with the given title and axes, no data and an automatic legend.
    pub fn new(title: impl Into<String>, x: Axis, y: Axis) -> Chart {
        Chart {
            title: title.into(),
            x,
            y,
            ..Chart::default()
        }
    }

    /// Sets the size in px.
    pub fn with_size(mut self, width: u32, height: u32) -> Chart {
        self.width = width;
        self.height = height;
        self
    }

    /// Appends a series.
    pub fn with_series(mut self, series: Series) -> Chart {
        self.series.push(series);
        self
    }

    /// Appends an annotation.
    pub fn with_annotation(mut self, annotation: Annotation) -> Chart {
        self.annotations.push(annotation);
        self
    }

    /// One data unit is the same length on both axes (see [`Chart::equal_aspect`]).
    pub fn with_equal_aspect(mut self) -> Chart {
        self.equal_aspect = true;
        self
    }

    /// Sets the legend position.
    pub fn with_legend(mut self, legend: LegendPosition) -> Chart {
        self.legend = legend;
        self
    }

    /// Sets the colour bar.
    pub fn with_colorbar(mut self, colorbar: ColorBar) -> Chart {
        self.colorbar = Some(colorbar);
        self
    }

    /// Sets the heat map (drawn under the series, with its own colour bar).
    pub fn with_heatmap(mut self, heatmap: HeatMap) -> Chart {
        self.heatmap = Some(heatmap);
        self
    }
}

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// Linear.
    #[default]
    Linear,
    /// Base-10 logarithmic; values <= 0 are not drawn.
    Log10,
}

/// One axis: its label, scale and range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Axis title, e.g. "Speed (rpm)"; the caller chooses the units.
    pub label: String,
    /// Linear or log10.
    pub scale: Scale,
    /// Fixed `(min, max)`, or `None` to fit the data: linear axes get 5 % padding,
    /// log axes are widened to whole decades.
    pub range: Option<(f64, f64)>,
    /// Values grow leftwards (x) or downwards (y) instead, e.g. level 0 on top of a kurtogram.
    pub reversed: bool,
}

impl Axis {
    /// A linear, auto-ranged axis.
    pub fn linear(label: impl Into<String>) -> Axis {
        Axis {
            label: label.into(),
            scale: Scale::Linear,
            range: None,
            reversed: false,
        }
    }

    /// A log10, auto-ranged axis.
    pub fn log10(label: impl Into<String>) -> Axis {
        Axis {
            label: label.into(),
            scale: Scale::Log10,
            range: None,
            reversed: false,
        }
    }

    /// Fixes the range to `min..max`.
    pub fn with_range(mut self, min: f64, max: f64) -> Axis {
        self.range = Some((min, max));
        self
    }

    /// Reverses the direction: x grows leftwards, y grows downwards.
    pub fn reversed(mut self) -> Axis {
        self.reversed = true;
        self
    }
}

/// A line and/or marker series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend entry; `None` keeps the series out of the legend.
    pub name: Option<String>,
    /// Data points `(x, y)`. A non-finite coordinate (or a non-positive one on a log axis)
    /// is skipped and breaks the line into separate pieces.
    pub points: Vec<(f64, f64)>,
    /// How the series is drawn.
    pub style: Style,
    /// Optional per-point colours (same length as `points`), overriding `style.color`
    /// for lines and markers: each segment changes colour half-way between its points.
    /// Build them from values with [`ColorBar::color`] or [`Series::colored_by`].
    pub colors: Option<Vec<Color>>,
}

impl Series {
    /// An unnamed series with the default style.
    pub fn new(points: Vec<(f64, f64)>) -> Series {
        Series {
            name: None,
            points,
            style: Style::default(),
            colors: None,
        }
    }

    /// Sets the legend name.
    pub fn named(mut self, name: impl Into<String>) -> Series {
        self.name = Some(name.into());
        self
    }

    /// Sets the style.
    pub fn with_style(mut self, style: Style) -> Series {
        self.style = style;
        self
    }

    /// Colours each point by `values[i]` through the colour bar's colormap and range.
    /// Missing values (shorter slice) or NaN give the colour bar's low-end colour.
    pub fn colored_by(mut self, values: &[f64], bar: &ColorBar) -> Series {
        let colors = (0..self.points.len())
            .map(|i| bar.color(values.get(i).copied().unwrap_or(f64::NAN)))
            .collect();
        self.colors = Some(colors);
        self
    }
}

/// Line pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dash {
    /// Continuous line.
    #[default]
    Solid,
    /// Long dashes.
    Dashed,
    /// Round dots.
    Dotted,
}

/// Marker shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MarkerShape {
    /// Circle.
    #[default]
    Circle,
    /// Axis-aligned square.
    Square,
    /// Upward triangle.
    Triangle,
    /// Diagonal cross (always drawn as strokes).
    Cross,
    /// Square rotated by 45 degrees.
    Diamond,
}

/// A marker drawn at each point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Marker {
    /// Shape.
    pub shape: MarkerShape,
    /// Outer size in px (diameter / side).
    pub size: f64,
    /// Filled with the series colour, or an outline on white.
    pub filled: bool,
}

impl Marker {
    /// A filled marker of the given shape, 7 px.
    pub fn new(shape: MarkerShape) -> Marker {
        Marker {
            shape,
            size: 7.0,
            filled: true,
        }
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// Line and marker colour (unless the series has per-point colours).
    pub color: Color,
    /// Line width in px.
    pub width: f64,
    /// Line pattern.
    pub dash: Dash,
    /// Optional marker at every point.
    pub marker: Option<Marker>,
    /// Draw a line through the points; `false` draws only the markers.
    pub line: bool,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            color: palette(0),
            width: 1.75,
            dash: Dash::Solid,
            marker: None,
            line: true,
        }
    }
}

impl Style {
    /// A solid line of the given colour.
    pub fn line(color: Color) -> Style {
        Style {
            color,
            ..Style::default()
        }
    }

    /// Markers only, no line.
    pub fn markers(color: Color, shape: MarkerShape) -> Style {
        Style {
            color,
            marker: Some(Marker::new(shape)),
            line: false,
            ..Style::default()
        }
    }

    /// Sets the line width in px.
    pub fn with_width(mut self, width: f64) -> Style {
        self.width = width;
        self
    }

    /// Sets the line pattern.
    pub fn with_dash(mut self, dash: Dash) -> Style {
        self.dash = dash;
        self
    }

    /// Adds a marker at every point.
    pub fn with_marker(mut self, marker: Marker) -> Style {
        self.marker = Some(marker);
        self
    }
}

/// Horizontal alignment of a text relative to its anchor point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TextAlign {
    /// Text starts at the anchor.
    #[default]
    Left,
    /// Text is centred on the anchor.
    Center,
    /// Text ends at the anchor.
    Right,
}

/// A text label placed at a data point.
#[derive(Debug, Clone, PartialEq)]
pub struct Annotation {
    /// Data x.
    pub x: f64,
    /// Data y.
    pub y: f64,
    /// Label text.
    pub text: String,
    /// Text (and marker) colour.
    pub color: Color,
    /// Optional marker drawn at the point itself.
    pub marker: Option<Marker>,
    /// Text offset from the point in px: `(right, up)`.
    pub offset: (f64, f64),
    /// Alignment of the text relative to the offset point.
    pub align: TextAlign,
}

impl Annotation {
    /// Dark-grey text 6 px right of and above `(x, y)`, no marker.
    pub fn new(x: f64, y: f64, text: impl Into<String>) -> Annotation {
        Annotation {
            x,
            y,
            text: text.into(),
            color: Color::hex(0x333333),
            marker: None,
            offset: (6.0, 6.0),
            align: TextAlign::Left,
        }
    }

    /// Adds a marker at the point.
    pub fn with_marker(mut self, marker: Marker) -> Annotation {
        self.marker = Some(marker);
        self
    }

    /// Sets the colour.
    pub fn with_color(mut self, color: Color) -> Annotation {
        self.color = color;
        self
    }
}

/// Where the legend is placed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendPosition {
    /// The inside corner that covers the fewest data points.
    #[default]
    Auto,
    /// Inside, top left.
    TopLeft,
    /// Inside, top right.
    TopRight,
    /// Inside, bottom left.
    BottomLeft,
    /// Inside, bottom right.
    BottomRight,
    /// To the right of the plot area (the plot area shrinks).
    OutsideRight,
    /// No legend.
    Hidden,
}

/// A colour scale: maps values in `min..=max` through a colormap; drawn right of the plot.
#[derive(Debug, Clone, PartialEq)]
pub struct ColorBar {
    /// Label drawn along the bar, e.g. "Log decrement".
    pub label: String,
    /// Value at the low end.
    pub min: f64,
    /// Value at the high end.
    pub max: f64,
    /// The colormap.
    pub colormap: Colormap,
    /// Linear, or log10 (equal colour steps per decade; needs `0 < min`).
    pub scale: Scale,
}

impl ColorBar {
    /// A linear colour bar over `min..=max`.
    pub fn new(label: impl Into<String>, min: f64, max: f64, colormap: Colormap) -> ColorBar {
        ColorBar {
            label: label.into(),
            min,
            max,
            colormap,
            scale: Scale::Linear,
        }
    }

    /// Sets the scale (log10: every decade gets the same share of the colormap).
    pub fn with_scale(mut self, scale: Scale) -> ColorBar {
        self.scale = scale;
        self
    }

    /// Where `value` falls on the bar: 0 at `min`, 1 at `max` (linear or in log10),
    /// not clamped. A log10 bar gives `-inf` for values <= 0.
    pub fn position(&self, value: f64) -> f64 {
        let (v, a, b) = match self.scale {
            Scale::Linear => (value, self.min, self.max),
            Scale::Log10 => (value.log10(), self.min.log10(), self.max.log10()),
        };
        let span = b - a;
        if span > 0.0 && span.is_finite() {
            (v - a) / span
        } else {
            0.5
        }
    }

    /// The colour of `value` (clamped to the range; NaN, and values <= 0 on a log10 bar,
    /// give the low end).
    pub fn color(&self, value: f64) -> Color {
        self.colormap.sample(self.position(value))
    }
}

/// The cell positions along one axis of a [`HeatMap`], in data units of that axis.
#[derive(Debug, Clone, PartialEq)]
pub enum Cells {
    /// `n + 1` edges of `n` cells, strictly increasing or strictly decreasing; spacing may vary.
    Edges(Vec<f64>),
    /// `n >= 2` cell centres, strictly increasing or strictly decreasing; spacing may vary.
    /// Inner edges lie half-way between neighbouring centres and the outer edges half a
    /// spacing beyond the end centres, measured on the axis' scale (so on a log10 axis the
    /// inner edges are geometric means, as for log-spaced CWT frequencies).
    Centers(Vec<f64>),
}

impl Cells {
    /// The number of values given.
    pub fn len(&self) -> usize {
        match self {
            Cells::Edges(v) | Cells::Centers(v) => v.len(),
        }
    }

    /// Whether no values are given.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A heat map: a grid of cells, each filled with the colour of its value, drawn under the
/// series of its [`Chart`] together with a colour bar (label, ticks, range).
///
/// - `z[r][c]` is the value of the cell in row `r` (along y, between the y cell edges `r`
///   and `r + 1`) and column `c` (along x, between the x cell edges `c` and `c + 1`).
///   Every row has the same length.
/// - Non-finite values (NaN, ±inf) leave their cell blank (the plot background shows).
/// - The colour range is `range`, or the finite minimum and maximum of `z`.
///   With a log10 colour scale ([`HeatMap::with_log_scale`]) every finite value must be > 0.
/// - Axes without a fixed range fit the heat map's outer edges exactly (no padding);
///   cells outside a fixed range are clipped.
/// - Size limit: the renderer draws at most [`HEATMAP_MAX_RECTS`] (200 000) rectangles.
///   Neighbouring cells smaller than 1 px are merged into blocks at least 1 px on each side,
///   and blocks grow further until their count is within the limit; a block is drawn in the
///   colour of the maximum of its finite values (so narrow peaks stay visible), blank if it
///   has none. Runs of equal colour along a row are then drawn as one rectangle. The same
///   cells are drawn in SVG and PNG.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// Cell positions along x (one column per cell).
    pub x: Cells,
    /// Cell positions along y (one row per cell).
    pub y: Cells,
    /// Values per row (y) and column (x): `z[r][c]`.
    pub z: Vec<Vec<f64>>,
    /// Colour bar label, with the units of `z`, e.g. "Magnitude (mm/s)".
    pub label: String,
    /// The colormap.
    pub colormap: Colormap,
    /// Linear or log10 colour scale.
    pub scale: Scale,
    /// Fixed colour range `(min, max)` (values outside take the end colours), or `None` to
    /// fit the finite values.
    pub range: Option<(f64, f64)>,
}

/// Most rectangles a [`HeatMap`] is drawn with (see there for how cells are merged).
pub const HEATMAP_MAX_RECTS: usize = 200_000;

impl HeatMap {
    /// A viridis, linear, auto-ranged heat map of `z[r][c]` on the given cells.
    pub fn new(x: Cells, y: Cells, z: Vec<Vec<f64>>, label: impl Into<String>) -> HeatMap {
        HeatMap {
            x,
            y,
            z,
            label: label.into(),
            colormap: Colormap::Viridis,
            scale: Scale::Linear,
            range: None,
        }
    }

    /// Uses a log10 colour scale (equal colour steps per decade; values must be > 0).
    pub fn with_log_scale(mut self) -> HeatMap {
        self.scale = Scale::Log10;
        self
    }

    /// Fixes the colour range.
    pub fn with_range(mut self, min: f64, max: f64) -> HeatMap {
        self.range = Some((min, max));
        self
    }

    /// Sets the colormap.
    pub fn with_colormap(mut self, colormap: Colormap) -> HeatMap {
        self.colormap = colormap;
        self
    }

    /// `(rows, columns)` of `z` (columns of the first row).
    pub fn shape(&self) -> (usize, usize) {
        (self.z.len(), self.z.first().map_or(0, Vec::len))
    }

    /// The colour bar the heat map is drawn with: its label, colormap, scale and the
    /// resolved range. Use it to colour overlays consistently.
    pub fn color_bar(&self) -> Result<ColorBar, crate::PlotError> {
        crate::heatmap::color_bar(self)
    }
}

/// Several charts laid out in a grid, rendered into one image.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Title above the grid; empty for none.
    pub title: String,
    /// Panels in row-major order; each keeps its own size.
    pub panels: Vec<Chart>,
    /// Number of columns (>= 1). Cells are as large as the largest panel.
    pub columns: usize,
}

impl Figure {
    /// An empty figure with the given title and column count.
    pub fn new(title: impl Into<String>, columns: usize) -> Figure {
        Figure {
            title: title.into(),
            panels: Vec::new(),
            columns,
        }
    }

    /// Appends a panel.
    pub fn with_panel(mut self, chart: Chart) -> Figure {
        self.panels.push(chart);
        self
    }
}
