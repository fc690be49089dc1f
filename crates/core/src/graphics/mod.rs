//! Flash's drawing API (`flash.display.Graphics`) as a recorder that builds a retained,
//! renderer-neutral model of fill and stroke paths; it never rasterizes.
//!
//! - [`Graphics`]: the drawing methods, with Flash's rules, plus bounds and hit tests.
//! - [`PathItem`], [`FillPath`], [`StrokePath`], [`Contour`], [`PathSegment`]: the model renderers
//!   read, in paint order.
//! - [`LineStyle`], [`Fill`], [`Gradient`] and the Flash style enums.
//! - [`GraphicsData`] and its parts: a drawing as data, for
//!   [`Graphics::draw_graphics_data`] and [`Graphics::read_graphics_data`].
//!
//! ```
//! use kinetica_core::{Graphics, Point, Rectangle};
//!
//! // The book's Arrow: outlined, filled yellow, pointing to +x.
//! let mut g = Graphics::new();
//! g.line_style(1.0, 0x000000, 1.0);
//! g.begin_fill(0xFFFF00, 1.0);
//! g.move_to(-50.0, -25.0);
//! for (x, y) in [(0.0, -25.0), (0.0, -50.0), (50.0, 0.0), (0.0, 50.0), (0.0, 25.0), (-50.0, 25.0)] {
//!     g.line_to(x, y);
//! }
//! g.end_fill(); // closes back to (-50, -25), stroked with the current line style
//!
//! assert_eq!(g.rect(), Some(Rectangle::new(-50.0, -50.0, 100.0, 100.0)));
//! assert_eq!(g.bounds(), Some(Rectangle::new(-50.5, -50.5, 101.0, 101.0)));
//! assert!(g.hit_test(Point::new(40.0, 0.0)));
//! assert!(!g.hit_test(Point::new(-40.0, 40.0)));
//! ```

mod bounds;
mod commands;
mod curves;
mod data;
mod gradient;
mod hit;
mod path;
mod shapes;
mod style;

/// The bitmap handle a bitmap fill records (defined in [`crate::bitmap`]).
pub use crate::bitmap::BitmapId;
pub use commands::{GraphicsError, GraphicsPathCommand, PERSPECTIVE_SPLITS, TriangleCulling};
pub use curves::control_point_through;
pub use data::{
    GraphicsBitmapFill, GraphicsData, GraphicsFill, GraphicsGradientFill, GraphicsPath,
    GraphicsSolidFill, GraphicsStroke, GraphicsTrianglePath,
};
pub use path::{
    Contour, DEFAULT_TOLERANCE, FillPath, MAX_FLATTEN_STEPS, PathItem, PathSegment, StrokePath,
};
pub use style::{
    BitmapFill, CapsStyle, Fill, FillRule, Gradient, GradientOptions, GradientStop, GradientType,
    InterpolationMethod, JointStyle, LineScaleMode, LineStyle, MAX_FOCAL_POINT_RATIO,
    MAX_THICKNESS, SpreadMethod,
};

use crate::geom::{Matrix, Point, Rectangle};
use bounds::Extent;
use hit::ItemIndex;

/// The fill that drawing commands currently add to.
#[derive(Debug, Clone)]
struct ActiveFill {
    fill: Fill,
    rule: FillRule,
    /// Index of its entry in `items`, made on the first segment.
    item: Option<usize>,
    /// Where the current contour began: the target of the closing line.
    start: Point,
    contour_open: bool,
}

/// The line style that drawing commands currently stroke with.
#[derive(Debug, Clone)]
struct ActiveStroke {
    style: LineStyle,
    paint: Fill,
    item: Option<usize>,
    contour_open: bool,
}

/// A drawing recorded through Flash's drawing API.
///
/// Commands build [`PathItem`]s in paint order: a fill and the strokes drawn while it is
/// open go on top of what came before, and strokes begun inside a fill paint above it.
/// The rules Flash follows, reproduced here:
///
/// - The pen starts at (0, 0), and [`clear`](Self::clear) puts it back there and forgets the
///   line style and fill.
/// - With no line style, lines are invisible (they only move the pen); fills need none.
/// - [`end_fill`](Self::end_fill) closes an open fill contour with a straight line to its
///   start, stroked with the line style current at that moment. Beginning a new fill ends
///   the previous one the same way. A fill never ended is still drawn, as closed.
/// - [`move_to`](Self::move_to) inside a fill starts a new contour; the fill treats the
///   previous one as closed, but no closing stroke is drawn for it.
/// - Fills are even-odd unless [`draw_path`](Self::draw_path) asks for non-zero;
///   [`draw_triangles`](Self::draw_triangles) fills each triangle solid.
/// - A command with a non-finite coordinate is dropped whole: no segment, no pen move.
///
/// Every accepted call bumps [`version`](Self::version), so renderers can cache by it.
/// Bounds are kept up to date as segments arrive, so [`bounds`](Self::bounds) and
/// [`rect`](Self::rect) cost O(1) and recording stays linear.
#[derive(Debug, Clone, Default)]
// `items` and `version` first: all a frame reads of an unchanged drawing, next to the
// display object's hot fields (see `DisplayObject`).
#[repr(C)]
pub struct Graphics {
    items: Vec<PathItem>,
    version: u64,
    /// Out of line: a frame reads only `items` and `version` of a drawing, and the rest
    /// (some 370 bytes) would spread each display object over six more cache lines.
    cold: Box<Cold>,
}

/// What a frame does not read: the hit-test index, the pen and its styles, the bounds.
#[derive(Debug, Clone, Default)]
struct Cold {
    /// Spatial summary of each item, parallel to `items`, for fast hit tests.
    index: Vec<ItemIndex>,
    pen: Point,
    fill: Option<ActiveFill>,
    stroke: Option<ActiveStroke>,
    /// All geometry, strokes at zero width (getRect).
    rect_extent: Extent,
    /// All geometry, strokes inflated by half their width (getBounds).
    bounds_extent: Extent,
}

impl Graphics {
    /// An empty drawing with the pen at (0, 0), no line style and no fill.
    pub fn new() -> Self {
        Graphics::default()
    }

    /// A counter bumped by every accepted call, `clear` included: while it stays the same,
    /// this drawing has not changed, so renderers can cache per (object, version). New
    /// values come from one process-wide counter, so they only grow and no two drawings
    /// are ever given the same one.
    pub fn version(&self) -> u64 {
        self.version
    }

    /// Whether nothing has been drawn: no segment in any fill or stroke.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The recorded paths in paint order, bottom first.
    pub fn paths(&self) -> &[PathItem] {
        &self.items
    }

    /// Where the next segment starts.
    pub fn pen(&self) -> Point {
        self.cold.pen
    }

    /// The current line style, or `None` when lines are invisible.
    pub fn current_line_style(&self) -> Option<&LineStyle> {
        self.cold.stroke.as_ref().map(|s| &s.style)
    }

    /// The fill being drawn, or `None` between `end_fill` and the next `begin_*fill`.
    pub fn current_fill(&self) -> Option<&Fill> {
        self.cold.fill.as_ref().map(|f| &f.fill)
    }

    /// Local bounds with strokes included, as Flash's `getBounds(self)`; `None` when empty.
    ///
    /// Curves count by their true extrema. Strokes widen the box by half their thickness
    /// (a hairline as 1 unit wide), which is exact for round caps and joins, Flash's
    /// defaults; square caps and miter joins can reach further.
    pub fn bounds(&self) -> Option<Rectangle> {
        self.cold.bounds_extent.to_rect()
    }

    /// Local bounds of the geometry without stroke widths, as Flash's `getRect(self)`;
    /// `None` when empty. Stroke-only paths count by their centre lines.
    pub fn rect(&self) -> Option<Rectangle> {
        self.cold.rect_extent.to_rect()
    }

    /// Whether the drawn shape covers `p` (local coordinates), as
    /// `hitTestPoint(x, y, true)` needs: inside a fill by its fill rule (curves exact,
    /// transparent fills included), or within half a stroke's width of its centre line
    /// (hairlines 1 unit wide; every stroke tested as round-capped and round-joined).
    /// A non-finite point hits nothing.
    pub fn hit_test(&self, p: Point) -> bool {
        if !p.is_finite() || !self.cold.bounds_extent.contains(p) {
            return false;
        }
        self.items.iter().zip(&self.cold.index).any(|(item, index)| match item {
            PathItem::Fill(f) => index.fill_contains(&f.contours, f.rule, p),
            PathItem::Stroke(s) => index.stroke_contains(&s.contours, s.style.half_width(), p),
        })
    }

    /// Moves to a version no drawing in the process has had, so (object, version) stays a
    /// unique cache key even across stages whose object ids coincide.
    fn bump(&mut self) {
        static NEXT_VERSION: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        self.version = NEXT_VERSION.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// Removes everything drawn, forgets the line style and fill, and puts the pen back at
    /// (0, 0).
    pub fn clear(&mut self) {
        let version = self.version;
        *self = Graphics::default();
        self.version = version;
        self.bump();
    }

    /// Sets the style of lines drawn from now on (Flash `lineStyle(thickness, color, alpha)`),
    /// other options at Flash's defaults; see [`LineStyle::new`] for the rounding and
    /// clamping. A NaN thickness means no thickness given: lines become invisible, as
    /// `lineStyle()` with no arguments.
    pub fn line_style(&mut self, thickness: f64, color: u32, alpha: f64) {
        if thickness.is_nan() {
            self.clear_line_style();
            return;
        }
        self.line_style_with(LineStyle::new(thickness, color, alpha));
    }

    /// Sets the full line style, optional tail included; the fields are normalised as by
    /// [`LineStyle::new`] and [`LineStyle::with_miter_limit`].
    pub fn line_style_with(&mut self, style: LineStyle) {
        let style = style.normalized();
        let paint = Fill::solid(style.color, style.alpha);
        self.cold.stroke = Some(ActiveStroke { style, paint, item: None, contour_open: false });
        self.bump();
    }

    /// Makes lines drawn from now on invisible, as Flash's `lineStyle()` with no arguments.
    pub fn clear_line_style(&mut self) {
        self.cold.stroke = None;
        self.bump();
    }

    /// Paints lines drawn from now on with a gradient instead of the line style's colour
    /// (Flash `lineGradientStyle`); thickness and the rest stay.
    ///
    /// Ignored, as in Flash, when there is no line style, or when [`Gradient::new`] rejects
    /// the arrays (different lengths, none at all) or the matrix.
    pub fn line_gradient_style(
        &mut self,
        kind: GradientType,
        colors: &[u32],
        alphas: &[f64],
        ratios: &[f64],
        options: &GradientOptions,
    ) {
        if self.cold.stroke.is_none() {
            return;
        }
        let Some(g) = Gradient::new(kind, colors, alphas, ratios, options) else { return };
        self.set_line_paint(Fill::Gradient(g));
    }

    /// Paints lines drawn from now on with a bitmap instead of the line style's colour
    /// (Flash `lineBitmapStyle(bitmap, matrix, repeat, smooth)`; Flash's defaults are no
    /// matrix, `repeat = true`, `smooth = false`). `None` as matrix is the identity: bitmap
    /// pixel (0, 0) at the local origin, as for `begin_bitmap_fill`. Thickness and the
    /// rest of the line style stay.
    ///
    /// Ignored, as in Flash, when there is no line style or the matrix is not finite.
    pub fn line_bitmap_style(
        &mut self,
        bitmap: BitmapId,
        matrix: Option<Matrix>,
        repeat: bool,
        smooth: bool,
    ) {
        let matrix = matrix.unwrap_or_default();
        if !matrix.is_finite() {
            return;
        }
        self.set_line_paint(Fill::Bitmap(BitmapFill { bitmap, matrix, repeat, smooth, uv: false }));
    }

    /// Paints lines drawn from now on with `paint`, keeping the line style; nothing without
    /// a line style.
    fn set_line_paint(&mut self, paint: Fill) {
        let Some(stroke) = &self.cold.stroke else { return };
        let style = stroke.style;
        self.cold.stroke = Some(ActiveStroke { style, paint, item: None, contour_open: false });
        self.bump();
    }

    /// Replaces this drawing with a copy of `source` (Flash `copyFrom`): its paths, and its
    /// state too, so drawing goes on as it would in `source`: the pen, the fill in
    /// progress and the line style (gradient or bitmap paint included). The copy gets a
    /// version of its own, so caches keyed by this drawing see the change.
    pub fn copy_from(&mut self, source: &Graphics) {
        self.clone_from(source);
        self.bump();
    }

    /// Lifts the pen and puts it at (x, y); draws nothing. Dropped if either is not finite.
    pub fn move_to(&mut self, x: f64, y: f64) {
        let p = Point::new(x, y);
        if !p.is_finite() {
            return;
        }
        self.cold.pen = p;
        if let Some(f) = &mut self.cold.fill {
            f.start = p;
            f.contour_open = false;
        }
        if let Some(s) = &mut self.cold.stroke {
            s.contour_open = false;
        }
        self.bump();
    }

    /// A straight line from the pen to (x, y), which becomes the pen. Dropped if either is
    /// not finite.
    pub fn line_to(&mut self, x: f64, y: f64) {
        self.segment(PathSegment::Line { to: Point::new(x, y) });
    }

    /// A quadratic Bézier from the pen through control (cx, cy) to (x, y) (Flash `curveTo`).
    /// Dropped if any coordinate is not finite.
    pub fn curve_to(&mut self, cx: f64, cy: f64, x: f64, y: f64) {
        self.segment(PathSegment::Quad { ctrl: Point::new(cx, cy), to: Point::new(x, y) });
    }

    /// A cubic Bézier from the pen with controls (c1x, c1y) and (c2x, c2y) to (x, y) (Flash
    /// `cubicCurveTo`). Dropped if any coordinate is not finite.
    pub fn cubic_curve_to(&mut self, c1x: f64, c1y: f64, c2x: f64, c2y: f64, x: f64, y: f64) {
        self.segment(PathSegment::Cubic {
            ctrl1: Point::new(c1x, c1y),
            ctrl2: Point::new(c2x, c2y),
            to: Point::new(x, y),
        });
    }

    /// Starts a solid fill (Flash `beginFill(color, alpha)`, alpha 1 by default in Flash:
    /// pass 1.0). Ends any fill in progress first. The colour keeps its low 24 bits; alpha
    /// clamps to 0..=1 and NaN gives 1.
    pub fn begin_fill(&mut self, color: u32, alpha: f64) {
        self.start_fill(Some(Fill::solid(color, alpha)));
    }

    /// Starts a gradient fill (Flash `beginGradientFill`). Ends any fill in progress first.
    ///
    /// When [`Gradient::new`] rejects the input (arrays of different lengths, no colours, a
    /// non-finite matrix), Flash fails silently: the previous fill still ends, and what is
    /// drawn next has no fill at all; the line style is untouched.
    pub fn begin_gradient_fill(
        &mut self,
        kind: GradientType,
        colors: &[u32],
        alphas: &[f64],
        ratios: &[f64],
        options: &GradientOptions,
    ) {
        let g = Gradient::new(kind, colors, alphas, ratios, options);
        self.start_fill(g.map(Fill::Gradient));
    }

    /// Starts a bitmap fill (Flash `beginBitmapFill(bitmap, matrix, repeat, smooth)`; Flash's
    /// defaults are no matrix, `repeat = true`, `smooth = false`). `None` as matrix is the
    /// identity. Ends any fill in progress first; a non-finite matrix gives no fill.
    pub fn begin_bitmap_fill(
        &mut self,
        bitmap: BitmapId,
        matrix: Option<Matrix>,
        repeat: bool,
        smooth: bool,
    ) {
        let matrix = matrix.unwrap_or_default();
        let fill = matrix.is_finite().then_some(Fill::Bitmap(BitmapFill {
            bitmap,
            matrix,
            repeat,
            smooth,
            uv: false,
        }));
        self.start_fill(fill);
    }

    /// Ends the fill in progress: an open contour is closed with a line back to its start,
    /// stroked with the current line style. Without a fill it does nothing but bump
    /// the version.
    pub fn end_fill(&mut self) {
        self.close_fill();
        self.cold.fill = None;
        self.bump();
    }

    fn close_fill(&mut self) {
        let Some(f) = &self.cold.fill else { return };
        if f.item.is_some() && f.contour_open && self.cold.pen != f.start {
            let start = f.start;
            self.segment(PathSegment::Line { to: start });
        }
    }

    fn start_fill(&mut self, fill: Option<Fill>) {
        self.close_fill();
        self.cold.fill = fill.map(|fill| ActiveFill {
            fill,
            rule: FillRule::EvenOdd,
            item: None,
            start: self.cold.pen,
            contour_open: false,
        });
        // Strokes from here on paint above the new fill.
        if let Some(s) = &mut self.cold.stroke {
            s.item = None;
            s.contour_open = false;
        }
        self.bump();
    }

    /// Sets the fill rule of the fill in progress (used by `draw_path`).
    fn set_fill_rule(&mut self, rule: FillRule) {
        if let Some(f) = &mut self.cold.fill {
            f.rule = rule;
            if let Some(PathItem::Fill(fp)) = f.item.map(|i| &mut self.items[i]) {
                fp.rule = rule;
            }
        }
    }

    /// Appends a finished fill item of closed line contours on top of everything drawn so
    /// far, with its hit-test index and bounds, and makes the active fill and stroke start
    /// new items so what they draw next paints above it.
    fn push_fill_item(&mut self, fill: Fill, rule: FillRule, contours: Vec<Contour>) {
        let mut index = ItemIndex::default();
        let mut all = Extent::EMPTY;
        for (ci, c) in contours.iter().enumerate() {
            for (k, (from, seg)) in c.segments_from().enumerate() {
                let mut e = Extent::EMPTY;
                e.add_point(from);
                e.add_segment(from, seg);
                index.push(ci, k, &e);
                all.union(&e);
            }
        }
        if all.is_empty() {
            return;
        }
        self.items.push(PathItem::Fill(FillPath { fill, rule, contours }));
        self.cold.index.push(index);
        self.cold.rect_extent.union(&all);
        self.cold.bounds_extent.union(&all);
        self.detach_items();
    }

    /// Makes the active fill and stroke open new items (and new contours) on their next
    /// segment.
    fn detach_items(&mut self) {
        if let Some(f) = &mut self.cold.fill {
            f.item = None;
            f.contour_open = false;
        }
        if let Some(s) = &mut self.cold.stroke {
            s.item = None;
            s.contour_open = false;
        }
    }

    /// Adds a segment from the pen to the active fill and stroke, then moves the pen.
    fn segment(&mut self, seg: PathSegment) {
        if !seg.is_finite() {
            return;
        }
        let from = self.cold.pen;
        let mut seg_ext = Extent::EMPTY;
        seg_ext.add_point(from);
        seg_ext.add_segment(from, &seg);
        if let Some(f) = &mut self.cold.fill {
            let idx = *f.item.get_or_insert_with(|| {
                self.items.push(PathItem::Fill(FillPath {
                    fill: f.fill.clone(),
                    rule: f.rule,
                    contours: Vec::new(),
                }));
                self.cold.index.push(ItemIndex::default());
                f.contour_open = false;
                self.items.len() - 1
            });
            let (c, k) = push_into(&mut self.items[idx], &mut f.contour_open, from, seg);
            self.cold.index[idx].push(c, k, &seg_ext);
            self.cold.bounds_extent.union(&seg_ext);
        }
        if let Some(s) = &mut self.cold.stroke {
            let idx = *s.item.get_or_insert_with(|| {
                self.items.push(PathItem::Stroke(StrokePath {
                    style: s.style,
                    paint: s.paint.clone(),
                    contours: Vec::new(),
                }));
                self.cold.index.push(ItemIndex::default());
                s.contour_open = false;
                self.items.len() - 1
            });
            let (c, k) = push_into(&mut self.items[idx], &mut s.contour_open, from, seg);
            self.cold.index[idx].push(c, k, &seg_ext);
            self.cold.bounds_extent.union(&seg_ext.inflated(s.style.half_width()));
        }
        if self.cold.fill.is_some() || self.cold.stroke.is_some() {
            self.cold.rect_extent.union(&seg_ext);
        }
        self.cold.pen = seg.end();
        self.bump();
    }
}

/// Appends `seg` to the item's open contour (starting one at `from` if needed) and returns
/// the (contour, segment) indices it landed at.
fn push_into(
    item: &mut PathItem,
    contour_open: &mut bool,
    from: Point,
    seg: PathSegment,
) -> (usize, usize) {
    let contours = item.contours_mut();
    if !*contour_open || contours.is_empty() {
        contours.push(Contour::new(from));
        *contour_open = true;
    }
    let ci = contours.len() - 1;
    let c = &mut contours[ci];
    c.segments.push(seg);
    (ci, c.segments.len() - 1)
}

#[cfg(test)]
mod tests;
