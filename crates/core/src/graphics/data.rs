//! Flash's `IGraphicsData` family: drawings as plain data, drawn by
//! [`Graphics::draw_graphics_data`] and read back by [`Graphics::read_graphics_data`].

use super::{
    BitmapFill, CapsStyle, Fill, FillRule, Gradient, GradientOptions, GradientType, Graphics,
    GraphicsError, JointStyle, LineScaleMode, LineStyle, PathItem, PathSegment, TriangleCulling,
};
use crate::bitmap::BitmapId;
use crate::geom::Matrix;

/// A path as Flash's `GraphicsPath`: `GraphicsPathCommand` codes, their coordinates, and
/// the fill rule (Flash's `GraphicsPathWinding`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GraphicsPath {
    /// Command codes, as [`Graphics::draw_path_codes`] reads them.
    pub commands: Vec<i32>,
    /// Flat coordinates for the commands.
    pub data: Vec<f64>,
    /// The fill rule of the fill in progress.
    pub winding: FillRule,
}

/// A solid fill, as Flash's `GraphicsSolidFill`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraphicsSolidFill {
    /// 24-bit RGB colour.
    pub color: u32,
    /// Opacity, 0 to 1.
    pub alpha: f64,
}

/// A gradient fill, as Flash's `GraphicsGradientFill`: the arguments of
/// `begin_gradient_fill`.
#[derive(Debug, Clone, PartialEq)]
pub struct GraphicsGradientFill {
    /// Linear or radial.
    pub kind: GradientType,
    /// 24-bit RGB colours.
    pub colors: Vec<u32>,
    /// One opacity per colour.
    pub alphas: Vec<f64>,
    /// One ratio (0 to 255) per colour.
    pub ratios: Vec<f64>,
    /// Matrix, spread, interpolation and focal point.
    pub options: GradientOptions,
}

/// A bitmap fill, as Flash's `GraphicsBitmapFill`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraphicsBitmapFill {
    /// Which bitmap.
    pub bitmap: BitmapId,
    /// Bitmap pixels to local space (`None` in Flash is the identity).
    pub matrix: Matrix,
    /// Tile (true) or stretch the edge pixels (false).
    pub repeat: bool,
    /// Bilinear (true) or nearest-neighbour sampling.
    pub smooth: bool,
    /// Not in Flash: the matrix starts from uv space (0..1 across the bitmap), as
    /// [`BitmapFill::uv`]; it is how a read-back `draw_triangles` texture map is drawn again.
    pub uv: bool,
}

/// The paint of a [`GraphicsStroke`]: Flash's `IGraphicsFill`.
#[derive(Debug, Clone, PartialEq)]
pub enum GraphicsFill {
    /// One colour.
    Solid(GraphicsSolidFill),
    /// A gradient, as `line_gradient_style`.
    Gradient(GraphicsGradientFill),
    /// A bitmap, as `line_bitmap_style`.
    Bitmap(GraphicsBitmapFill),
}

/// A line style, as Flash's `GraphicsStroke`. Two strokes are equal when all their fields
/// are, a NaN thickness (no line) counting as equal to another NaN.
#[derive(Debug, Clone)]
pub struct GraphicsStroke {
    /// Thickness as `line_style` takes it; NaN means no line (lines become invisible).
    pub thickness: f64,
    /// Snap to whole pixels.
    pub pixel_hinting: bool,
    /// Which transforms scale the thickness.
    pub scale_mode: LineScaleMode,
    /// End caps.
    pub caps: CapsStyle,
    /// Corner joins.
    pub joints: JointStyle,
    /// Miter limit.
    pub miter_limit: f64,
    /// The paint; `None` is black and opaque, as `line_style` with no colour.
    pub fill: Option<GraphicsFill>,
}

impl PartialEq for GraphicsStroke {
    fn eq(&self, o: &Self) -> bool {
        let same_thickness =
            self.thickness == o.thickness || (self.thickness.is_nan() && o.thickness.is_nan());
        same_thickness
            && self.pixel_hinting == o.pixel_hinting
            && self.scale_mode == o.scale_mode
            && self.caps == o.caps
            && self.joints == o.joints
            && self.miter_limit == o.miter_limit
            && self.fill == o.fill
    }
}

impl GraphicsStroke {
    /// `GraphicsStroke(NaN)`: ends the line style, so later paths draw no lines.
    pub fn none() -> Self {
        GraphicsStroke { thickness: f64::NAN, ..GraphicsStroke::from_style(&LineStyle::default()) }
    }

    /// The geometry of `style`, painted with its solid colour.
    pub fn from_style(style: &LineStyle) -> Self {
        GraphicsStroke {
            thickness: style.thickness,
            pixel_hinting: style.pixel_hinting,
            scale_mode: style.scale_mode,
            caps: style.caps,
            joints: style.joints,
            miter_limit: style.miter_limit,
            fill: Some(GraphicsFill::Solid(GraphicsSolidFill {
                color: style.color,
                alpha: style.alpha,
            })),
        }
    }
}

/// Triangles, as Flash's `GraphicsTrianglePath`: the arguments of `draw_triangles`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GraphicsTrianglePath {
    /// Flat x, y pairs.
    pub vertices: Vec<f64>,
    /// Three vertex indices per triangle, or `None` for the vertices three at a time.
    pub indices: Option<Vec<usize>>,
    /// u, v or u, v, t per vertex, for a bitmap fill.
    pub uvt_data: Option<Vec<f64>>,
    /// Which triangles to skip by winding.
    pub culling: TriangleCulling,
}

/// One entry of a drawing as data (Flash's `IGraphicsData`).
#[derive(Debug, Clone, PartialEq)]
pub enum GraphicsData {
    /// Draws a path.
    Path(GraphicsPath),
    /// Begins a solid fill.
    SolidFill(GraphicsSolidFill),
    /// Begins a gradient fill.
    GradientFill(GraphicsGradientFill),
    /// Begins a bitmap fill.
    BitmapFill(GraphicsBitmapFill),
    /// Sets (or, with a NaN thickness, ends) the line style.
    Stroke(GraphicsStroke),
    /// Ends the fill (Flash's `GraphicsEndFill`).
    EndFill,
    /// Draws triangles.
    TrianglePath(GraphicsTrianglePath),
}

impl GraphicsGradientFill {
    fn from_gradient(g: &Gradient) -> Self {
        GraphicsGradientFill {
            kind: g.kind,
            colors: g.stops.iter().map(|s| s.color).collect(),
            alphas: g.stops.iter().map(|s| s.alpha).collect(),
            ratios: g.stops.iter().map(|s| f64::from(s.ratio)).collect(),
            options: GradientOptions {
                matrix: g.matrix,
                spread: g.spread,
                interpolation: g.interpolation,
                focal_point_ratio: g.focal_point_ratio,
            },
        }
    }
}

impl GraphicsBitmapFill {
    fn from_fill(b: &BitmapFill) -> Self {
        GraphicsBitmapFill {
            bitmap: b.bitmap,
            matrix: b.matrix,
            repeat: b.repeat,
            smooth: b.smooth,
            uv: b.uv,
        }
    }
}

/// The data entry that begins `fill`.
fn fill_data(fill: &Fill) -> GraphicsData {
    match fill {
        Fill::Solid { color, alpha } => {
            GraphicsData::SolidFill(GraphicsSolidFill { color: *color, alpha: *alpha })
        }
        Fill::Gradient(g) => GraphicsData::GradientFill(GraphicsGradientFill::from_gradient(g)),
        Fill::Bitmap(b) => GraphicsData::BitmapFill(GraphicsBitmapFill::from_fill(b)),
    }
}

/// The item's contours as one path; fill contours that stop short of their start get
/// the closing line the fill implies, so drawing the path again gives the same outline.
fn path_data(item: &PathItem, winding: FillRule, close: bool) -> GraphicsPath {
    let mut path = GraphicsPath { winding, ..GraphicsPath::default() };
    for c in item.contours() {
        path.commands.push(1);
        path.data.extend([c.start.x, c.start.y]);
        for s in &c.segments {
            match *s {
                PathSegment::Line { to } => {
                    path.commands.push(2);
                    path.data.extend([to.x, to.y]);
                }
                PathSegment::Quad { ctrl, to } => {
                    path.commands.push(3);
                    path.data.extend([ctrl.x, ctrl.y, to.x, to.y]);
                }
                PathSegment::Cubic { ctrl1, ctrl2, to } => {
                    path.commands.push(6);
                    path.data.extend([ctrl1.x, ctrl1.y, ctrl2.x, ctrl2.y, to.x, to.y]);
                }
            }
        }
        if close && !c.is_closed() {
            path.commands.push(2);
            path.data.extend([c.start.x, c.start.y]);
        }
    }
    path
}

impl Graphics {
    /// Runs a list of drawing data (Flash `drawGraphicsData`): each fill entry begins a
    /// fill, [`GraphicsData::EndFill`] ends it, a stroke sets or ends the line style, and
    /// paths and triangle paths draw with what is current, exactly as the matching
    /// calls would.
    ///
    /// A triangle path that `draw_triangles` refuses stops the list there with its error;
    /// what came before stays drawn (Flash throws at that entry too). A stroke gradient or
    /// fill gradient that [`Gradient::new`] refuses is ignored as the calls ignore it.
    pub fn draw_graphics_data(&mut self, data: &[GraphicsData]) -> Result<(), GraphicsError> {
        for entry in data {
            match entry {
                GraphicsData::Path(p) => self.draw_path_codes(&p.commands, &p.data, p.winding),
                GraphicsData::SolidFill(f) => self.begin_fill(f.color, f.alpha),
                GraphicsData::GradientFill(g) => {
                    self.begin_gradient_fill(g.kind, &g.colors, &g.alphas, &g.ratios, &g.options);
                }
                GraphicsData::BitmapFill(b) if b.uv => {
                    let fill = b.matrix.is_finite().then_some(Fill::Bitmap(BitmapFill {
                        bitmap: b.bitmap,
                        matrix: b.matrix,
                        repeat: b.repeat,
                        smooth: b.smooth,
                        uv: true,
                    }));
                    self.start_fill(fill);
                }
                GraphicsData::BitmapFill(b) => {
                    self.begin_bitmap_fill(b.bitmap, Some(b.matrix), b.repeat, b.smooth);
                }
                GraphicsData::Stroke(s) => self.apply_stroke(s),
                GraphicsData::EndFill => self.end_fill(),
                GraphicsData::TrianglePath(t) => self.draw_triangles(
                    &t.vertices,
                    t.indices.as_deref(),
                    t.uvt_data.as_deref(),
                    t.culling,
                )?,
            }
        }
        Ok(())
    }

    fn apply_stroke(&mut self, s: &GraphicsStroke) {
        if s.thickness.is_nan() {
            self.clear_line_style();
            return;
        }
        let (color, alpha) = match &s.fill {
            Some(GraphicsFill::Solid(f)) => (f.color, f.alpha),
            _ => (0, 1.0),
        };
        self.line_style_with(
            LineStyle::new(s.thickness, color, alpha)
                .with_pixel_hinting(s.pixel_hinting)
                .with_scale_mode(s.scale_mode)
                .with_caps(s.caps)
                .with_joints(s.joints)
                .with_miter_limit(s.miter_limit),
        );
        match &s.fill {
            Some(GraphicsFill::Gradient(g)) => {
                self.line_gradient_style(g.kind, &g.colors, &g.alphas, &g.ratios, &g.options);
            }
            Some(GraphicsFill::Bitmap(b)) => {
                self.set_line_paint(Fill::Bitmap(BitmapFill {
                    bitmap: b.bitmap,
                    matrix: b.matrix,
                    repeat: b.repeat,
                    smooth: b.smooth,
                    uv: b.uv,
                }));
            }
            Some(GraphicsFill::Solid(_)) | None => {}
        }
    }

    /// The drawing as data (Flash `readGraphicsData`), in paint order, such that
    /// [`draw_graphics_data`](Self::draw_graphics_data) on an empty drawing gives the same
    /// pixels and reads back the same list.
    ///
    /// As Flash does, shapes come back as the path segments they were recorded as:
    /// `draw_circle`, `draw_ellipse` and the round rectangles as move-to, line-to and
    /// curve-to commands, `draw_triangles` as the triangles it filled. Each fill is
    /// its fill entry, one path (fill rule as its winding, open contours closed by a
    /// line) and [`GraphicsData::EndFill`]; each run of lines is its
    /// [`GraphicsStroke`], one path, and `GraphicsStroke(NaN)` to end it. The current
    /// fill and line style themselves are not part of the data. Flash's `recurse`
    /// (children's drawings too) is
    /// [`DisplayList::read_graphics_data`](crate::display::DisplayList::read_graphics_data),
    /// since a drawing alone has no children.
    pub fn read_graphics_data(&self) -> Vec<GraphicsData> {
        let mut out = Vec::new();
        for item in self.paths() {
            match item {
                PathItem::Fill(f) => {
                    out.push(fill_data(&f.fill));
                    out.push(GraphicsData::Path(path_data(item, f.rule, true)));
                    out.push(GraphicsData::EndFill);
                }
                PathItem::Stroke(s) => {
                    let mut stroke = GraphicsStroke::from_style(&s.style);
                    stroke.fill = Some(match &s.paint {
                        Fill::Solid { color, alpha } => {
                            GraphicsFill::Solid(GraphicsSolidFill { color: *color, alpha: *alpha })
                        }
                        Fill::Gradient(g) => {
                            GraphicsFill::Gradient(GraphicsGradientFill::from_gradient(g))
                        }
                        Fill::Bitmap(b) => GraphicsFill::Bitmap(GraphicsBitmapFill::from_fill(b)),
                    });
                    out.push(GraphicsData::Stroke(stroke));
                    out.push(GraphicsData::Path(path_data(item, FillRule::EvenOdd, false)));
                    out.push(GraphicsData::Stroke(GraphicsStroke::none()));
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{Point, Rectangle};

    /// A drawing with every kind of entry: shapes, curves, a gradient stroke, a bitmap
    /// stroke, triangles with and without uv, a non-zero path.
    fn everything() -> Graphics {
        let mut g = Graphics::new();
        g.line_style(3.0, 0x112233, 0.5);
        g.begin_fill(0xFF0000, 0.75);
        g.draw_circle(50.0, 50.0, 20.0);
        g.move_to(0.0, 0.0);
        g.line_to(10.0, 0.0);
        g.line_to(10.0, 10.0); // left open: the fill closes it
        g.end_fill();
        g.line_gradient_style(
            GradientType::Linear,
            &[0xFF, 0xFF00],
            &[1.0, 0.5],
            &[0.0, 255.0],
            &GradientOptions::with_matrix(Matrix::gradient_box(40.0, 40.0, 0.3, 0.0, 0.0)),
        );
        g.cubic_curve_to(5.0, 40.0, 30.0, 40.0, 40.0, 0.0);
        g.line_bitmap_style(BitmapId(4), Some(Matrix::scaling(2.0, 2.0)), true, false);
        g.draw_round_rect_complex(60.0, 0.0, 30.0, 20.0, 2.0, 4.0, 6.0, 8.0);
        g.clear_line_style();
        g.begin_bitmap_fill(BitmapId(4), None, false, true);
        let v = [0.0, 60.0, 30.0, 60.0, 30.0, 90.0, 0.0, 90.0];
        g.draw_triangles(&v, Some(&[0, 1, 2, 0, 2, 3]), None, TriangleCulling::None).unwrap();
        let uv = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
        g.draw_triangles(&v, Some(&[0, 1, 2]), Some(&uv), TriangleCulling::None).unwrap();
        g.begin_fill(0x00FF00, 1.0);
        g.draw_path_codes(
            &[1, 2, 2, 2, 2],
            &[0.0, 0.0, 20.0, 0.0, 0.0, 20.0, 20.0, 20.0, 0.0, 0.0],
            FillRule::NonZero,
        );
        g.end_fill();
        g
    }

    #[test]
    fn read_then_draw_gives_the_same_drawing_and_data() {
        let g = everything();
        let data = g.read_graphics_data();
        let mut h = Graphics::new();
        h.draw_graphics_data(&data).unwrap();
        let again = h.read_graphics_data();
        for (i, (a, b)) in again.iter().zip(&data).enumerate() {
            assert_eq!(a, b, "entry {i} reads back the same");
        }
        assert_eq!(again.len(), data.len());
        // The same items, except the open contour now ends with its closing line.
        assert_eq!(h.paths().len(), g.paths().len());
        for (a, b) in g.paths().iter().zip(h.paths()) {
            assert_eq!(std::mem::discriminant(a), std::mem::discriminant(b));
            assert_eq!(a.geometry_bounds(), b.geometry_bounds());
        }
        assert_eq!(h.bounds(), g.bounds());
        for p in [Point::new(50.0, 50.0), Point::new(8.0, 2.0), Point::new(10.0, 75.0)] {
            assert_eq!(h.hit_test(p), g.hit_test(p), "{p:?}");
        }
    }

    #[test]
    fn shapes_read_back_as_segments() {
        let mut g = Graphics::new();
        g.begin_fill(0x0000FF, 1.0);
        g.draw_circle(0.0, 0.0, 10.0);
        g.end_fill();
        let data = g.read_graphics_data();
        assert_eq!(data.len(), 3);
        assert_eq!(data[0], GraphicsData::SolidFill(GraphicsSolidFill { color: 0xFF, alpha: 1.0 }));
        let GraphicsData::Path(p) = &data[1] else { panic!("a path") };
        // move_to, then eight curve_to: Flash's own segments for drawCircle.
        assert_eq!(p.commands, [1, 3, 3, 3, 3, 3, 3, 3, 3]);
        assert_eq!(p.data.len(), 2 + 8 * 4);
        assert_eq!(&p.data[..2], &[10.0, 0.0]);
        assert_eq!(p.winding, FillRule::EvenOdd);
        assert_eq!(data[2], GraphicsData::EndFill);
        // A stroke reads as stroke, path, stroke(NaN).
        let mut s = Graphics::new();
        s.line_style(2.0, 0xFF0000, 1.0);
        s.line_to(5.0, 5.0);
        let data = s.read_graphics_data();
        let GraphicsData::Stroke(st) = &data[0] else { panic!("a stroke") };
        assert_eq!(st.thickness, 2.0);
        assert_eq!(
            st.fill,
            Some(GraphicsFill::Solid(GraphicsSolidFill { color: 0xFF0000, alpha: 1.0 }))
        );
        assert_eq!(
            data[1],
            GraphicsData::Path(GraphicsPath {
                commands: vec![1, 2],
                data: vec![0.0, 0.0, 5.0, 5.0],
                winding: FillRule::EvenOdd
            })
        );
        let GraphicsData::Stroke(end) = &data[2] else { panic!("the end of the lines") };
        assert!(end.thickness.is_nan());
    }

    #[test]
    fn draw_graphics_data_runs_each_entry() {
        let mut g = Graphics::new();
        let data = [
            GraphicsData::Stroke(GraphicsStroke {
                fill: Some(GraphicsFill::Solid(GraphicsSolidFill { color: 0xFF, alpha: 1.0 })),
                ..GraphicsStroke::from_style(&LineStyle::new(4.0, 0, 1.0))
            }),
            GraphicsData::SolidFill(GraphicsSolidFill { color: 0xFF0000, alpha: 1.0 }),
            GraphicsData::Path(GraphicsPath {
                commands: vec![1, 2, 2],
                data: vec![0.0, 0.0, 10.0, 0.0, 10.0, 10.0],
                winding: FillRule::NonZero,
            }),
            GraphicsData::EndFill,
            GraphicsData::Stroke(GraphicsStroke::none()),
            GraphicsData::TrianglePath(GraphicsTrianglePath {
                vertices: vec![0.0, 0.0, 1.0],
                ..GraphicsTrianglePath::default()
            }),
            GraphicsData::EndFill,
        ];
        let e = g.draw_graphics_data(&data);
        assert_eq!(e, Err(GraphicsError::OddVertexData { len: 3 }), "the bad triangles stop it");
        assert!(g.current_line_style().is_none() && g.current_fill().is_none());
        assert_eq!(g.rect(), Some(Rectangle::new(0.0, 0.0, 10.0, 10.0)));
        assert_eq!(g.bounds(), Some(Rectangle::new(-2.0, -2.0, 14.0, 14.0)));
        let PathItem::Fill(f) = &g.paths()[0] else { panic!("the fill first") };
        assert_eq!(f.rule, FillRule::NonZero);
        assert_eq!(f.contours[0].segments.len(), 3, "two lines and the closing one");
        let PathItem::Stroke(s) = &g.paths()[1] else { panic!("then its outline") };
        assert_eq!(s.paint, Fill::solid(0xFF, 1.0));
        assert_eq!(s.style.thickness, 4.0);
    }
}
