//! Batch drawing: Flash's `drawPath` (command codes plus a flat coordinate list) and
//! `drawTriangles`.

use super::{Contour, FillRule, Graphics, PathSegment};
use crate::geom::{Matrix, Point};
use std::fmt;

/// One command of [`Graphics::draw_path`], with Flash's `GraphicsPathCommand` codes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GraphicsPathCommand {
    /// Code 0: does nothing and reads no data.
    NoOp,
    /// Code 1: `move_to(x, y)`, two numbers.
    MoveTo,
    /// Code 2: `line_to(x, y)`, two numbers.
    LineTo,
    /// Code 3: `curve_to(cx, cy, x, y)`, four numbers.
    CurveTo,
    /// Code 4: `move_to` reading four numbers, the first two ignored.
    WideMoveTo,
    /// Code 5: `line_to` reading four numbers, the first two ignored.
    WideLineTo,
    /// Code 6: `cubic_curve_to(c1x, c1y, c2x, c2y, x, y)`, six numbers.
    CubicCurveTo,
}

impl GraphicsPathCommand {
    /// The command for a Flash code, or `None` for an unknown one.
    pub fn from_code(code: i32) -> Option<Self> {
        use GraphicsPathCommand::*;
        Some(match code {
            0 => NoOp,
            1 => MoveTo,
            2 => LineTo,
            3 => CurveTo,
            4 => WideMoveTo,
            5 => WideLineTo,
            6 => CubicCurveTo,
            _ => return None,
        })
    }

    /// How many numbers the command reads from the data list.
    pub fn data_len(self) -> usize {
        use GraphicsPathCommand::*;
        match self {
            NoOp => 0,
            MoveTo | LineTo => 2,
            CurveTo | WideMoveTo | WideLineTo => 4,
            CubicCurveTo => 6,
        }
    }
}

/// How `draw_triangles` skips triangles by their orientation (Flash `TriangleCulling`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum TriangleCulling {
    /// Draw every triangle (Flash's default).
    #[default]
    None,
    /// Skip triangles that run clockwise on screen (y down), whose normal points into the
    /// screen.
    Positive,
    /// Skip triangles that run anticlockwise on screen.
    Negative,
}

/// Why a drawing call was refused. Flash throws for these; nothing is drawn.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum GraphicsError {
    /// `draw_triangles` vertex data must hold x, y pairs.
    OddVertexData {
        /// Length of the data given.
        len: usize,
    },
    /// Triangles need three indices (or three vertices) each.
    IncompleteTriangle {
        /// How many indices (or vertices) were given.
        count: usize,
    },
    /// `draw_triangles` uv data must hold 2 (u, v) or 3 (u, v, t) numbers per vertex.
    UvtLength {
        /// Length of the uv data given.
        len: usize,
        /// How many vertices there are.
        vertices: usize,
    },
}

impl fmt::Display for GraphicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GraphicsError::OddVertexData { len } => {
                write!(f, "triangle vertex data has {len} numbers; it must hold x, y pairs")
            }
            GraphicsError::IncompleteTriangle { count } => {
                write!(f, "{count} triangle corners given; triangles need a multiple of 3")
            }
            GraphicsError::UvtLength { len, vertices } => write!(
                f,
                "triangle uv data has {len} numbers for {vertices} vertices; it must hold 2 \
                 (u, v) or 3 (u, v, t) per vertex"
            ),
        }
    }
}

impl std::error::Error for GraphicsError {}

impl Graphics {
    /// Runs a list of commands on a flat list of coordinates (Flash `drawPath`), then sets
    /// the fill rule of the fill in progress to `winding` (no effect without a fill; the
    /// rule applies to that whole fill).
    ///
    /// As in Flash, drawing stops silently where the data runs out. A command whose numbers
    /// are not all finite is dropped but still consumes its data.
    pub fn draw_path(&mut self, commands: &[GraphicsPathCommand], data: &[f64], winding: FillRule) {
        use GraphicsPathCommand::*;
        let mut rest = data;
        for &cmd in commands {
            let n = cmd.data_len();
            if rest.len() < n {
                break;
            }
            let (d, tail) = rest.split_at(n);
            rest = tail;
            match cmd {
                NoOp => {}
                MoveTo => self.move_to(d[0], d[1]),
                WideMoveTo => self.move_to(d[2], d[3]),
                LineTo => self.line_to(d[0], d[1]),
                WideLineTo => self.line_to(d[2], d[3]),
                CurveTo => self.curve_to(d[0], d[1], d[2], d[3]),
                CubicCurveTo => self.cubic_curve_to(d[0], d[1], d[2], d[3], d[4], d[5]),
            }
        }
        self.set_fill_rule(winding);
        self.bump();
    }

    /// Runs Flash `GraphicsPathCommand` codes on a flat list of coordinates (Flash
    /// `drawPath` as it takes them, `Vector.<int>`), then sets the fill rule of the fill
    /// in progress to `winding`, as [`draw_path`](Self::draw_path) does.
    ///
    /// Codes 0 to 6 are [`GraphicsPathCommand`]s. An unknown code ends the call where it
    /// stands, as Flash Player does (Ruffle's tests of Flash record it): it reads no data,
    /// and no command after it runs; what came before stays drawn. Drawing also stops
    /// silently where the data runs out; a command whose numbers are not all finite is
    /// dropped but still consumes its data.
    pub fn draw_path_codes(&mut self, commands: &[i32], data: &[f64], winding: FillRule) {
        let known: Vec<GraphicsPathCommand> =
            commands.iter().map_while(|&c| GraphicsPathCommand::from_code(c)).collect();
        self.draw_path(&known, data, winding);
    }

    /// Draws triangles (Flash `drawTriangles(vertices, indices, uvtData, culling)`).
    ///
    /// `vertices` is a flat list of x, y pairs; `indices` picks three vertices per triangle,
    /// or `None` takes the vertices three at a time. Each triangle is filled solid with the
    /// current fill, so overlapping triangles of one call never cut holes in each other
    /// (they are recorded as one non-zero fill of consistently wound triangles, on top of
    /// everything drawn before), and its three edges are stroked with the current line
    /// style. The pen ends at the last drawn triangle's first corner.
    ///
    /// `uvt_data` gives each vertex a place on the bitmap of the current bitmap fill: two
    /// numbers per vertex (u, v, 0..1 across the bitmap) or three (u, v, t). Each
    /// triangle then maps its uv triangle onto its corners: an affine texture map,
    /// recorded as its own bitmap fill in uv space ([`BitmapFill::uv`](super::BitmapFill)),
    /// and the fill's own matrix is not used. With t (Flash's perspective 1/z) the map is
    /// perspective-correct: the triangle is split into [`PERSPECTIVE_SPLITS`]² pieces whose
    /// corners take their uv by 1/z-weighted interpolation, each piece mapped affinely. A
    /// triangle whose uv corners are collinear has no map and is not filled. With a solid
    /// or gradient fill the uv data is checked but unused.
    ///
    /// `culling` skips triangles by their winding on screen (y down), as Flash's
    /// `TriangleCulling`: `Positive` those running clockwise, `Negative` anticlockwise;
    /// zero-area triangles are never culled. A triangle with a non-finite corner (or uvt)
    /// is skipped.
    ///
    /// An index past the vertex list stops the call as Flash does: the triangles before it
    /// are drawn, that one and all after it are not, and the call still succeeds.
    /// Malformed lists are an `Err` and draw nothing: odd vertex data, a corner count that
    /// is not a multiple of 3, or uv data that is not 2 or 3 numbers per vertex.
    pub fn draw_triangles(
        &mut self,
        vertices: &[f64],
        indices: Option<&[usize]>,
        uvt_data: Option<&[f64]>,
        culling: TriangleCulling,
    ) -> Result<(), GraphicsError> {
        if !vertices.len().is_multiple_of(2) {
            return Err(GraphicsError::OddVertexData { len: vertices.len() });
        }
        let nv = vertices.len() / 2;
        let count = indices.map_or(nv, <[usize]>::len);
        if !count.is_multiple_of(3) {
            return Err(GraphicsError::IncompleteTriangle { count });
        }
        let uvt_stride = match uvt_data {
            None => 0,
            Some(uvt) if nv > 0 && uvt.len() == 2 * nv => 2,
            Some(uvt) if nv > 0 && uvt.len() == 3 * nv => 3,
            Some([]) if nv == 0 => 0,
            Some(uvt) => {
                return Err(GraphicsError::UvtLength { len: uvt.len(), vertices: nv });
            }
        };
        let vertex = |i: usize| Point::new(vertices[2 * i], vertices[2 * i + 1]);
        let uvt = |i: usize| -> [f64; 3] {
            let d = uvt_data.unwrap_or_default();
            match uvt_stride {
                2 => [d[2 * i], d[2 * i + 1], 1.0],
                3 => [d[3 * i], d[3 * i + 1], d[3 * i + 2]],
                _ => [0.0, 0.0, 1.0],
            }
        };
        // Flash stops at the first index past the vertex list.
        let usable = match indices {
            Some(ix) => ix.iter().position(|&i| i >= nv).unwrap_or(ix.len()) / 3,
            None => count / 3,
        };
        let corner_index = |k: usize| indices.map_or(k, |ix| ix[k]);
        let mapped = match self.current_fill() {
            Some(super::Fill::Bitmap(b)) if uvt_stride > 0 => Some(*b),
            _ => None,
        };
        let mut drawn: Vec<[Point; 3]> = Vec::new();
        let mut solid: Vec<Contour> = Vec::new();
        let mut pieces: Vec<(super::BitmapFill, Contour)> = Vec::new();
        for t in 0..usable {
            let ids = [corner_index(3 * t), corner_index(3 * t + 1), corner_index(3 * t + 2)];
            let [a, b, c] = ids.map(vertex);
            if !(a.is_finite() && b.is_finite() && c.is_finite()) {
                continue;
            }
            let cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            let culled = match culling {
                TriangleCulling::None => false,
                TriangleCulling::Positive => cross > 0.0,
                TriangleCulling::Negative => cross < 0.0,
            };
            if culled {
                continue;
            }
            let uv = ids.map(uvt);
            if uv.iter().flatten().any(|v| !v.is_finite()) {
                continue;
            }
            drawn.push([a, b, c]);
            if self.cold.fill.is_none() {
                continue;
            }
            match mapped {
                Some(fill) if uvt_stride == 3 => {
                    pieces.extend(perspective_pieces([a, b, c], uv, &fill));
                }
                Some(fill) => pieces.extend(mapped_piece([a, b, c], uv, &fill)),
                None => solid.push(wound(a, b, c)),
            }
        }
        if let Some(f) = &self.cold.fill {
            let fill = f.fill.clone();
            if !solid.is_empty() {
                self.push_fill_item(fill, FillRule::NonZero, solid);
            }
            for (b, contour) in pieces {
                self.push_fill_item(super::Fill::Bitmap(b), FillRule::NonZero, vec![contour]);
            }
        }
        if let Some(&[a, ..]) = drawn.last() {
            // The edges go to the line style only: the fill is recorded above.
            let fill = self.cold.fill.take();
            if self.cold.stroke.is_some() {
                for [a, b, c] in &drawn {
                    self.move_to(a.x, a.y);
                    self.line_to(b.x, b.y);
                    self.line_to(c.x, c.y);
                    self.line_to(a.x, a.y);
                }
            }
            self.cold.fill = fill;
            self.cold.pen = a;
            if let Some(f) = &mut self.cold.fill {
                f.start = a;
            }
            self.detach_items();
        }
        self.bump();
        Ok(())
    }
}

/// Pieces per edge a perspective-mapped triangle is split into (so 64 affine pieces per
/// triangle). Each piece's corners are exact; inside a piece the map is affine, so the
/// error grows with how much t varies across the triangle.
pub const PERSPECTIVE_SPLITS: usize = 8;

/// The closed contour a, b, c wound clockwise on screen, so that a non-zero fill of many
/// such triangles is their union.
fn wound(a: Point, b: Point, c: Point) -> Contour {
    let cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    let (b, c) = if cross < 0.0 { (c, b) } else { (b, c) };
    let mut contour = Contour::new(a);
    contour.segments.extend([b, c, a].map(|to| PathSegment::Line { to }));
    contour
}

/// The affine map from uv space to local space that takes each uv corner to its corner,
/// or `None` when the uv corners are collinear (no such map).
fn uv_matrix(p: [Point; 3], uv: [[f64; 2]; 3]) -> Option<Matrix> {
    let (du1, dv1) = (uv[1][0] - uv[0][0], uv[1][1] - uv[0][1]);
    let (du2, dv2) = (uv[2][0] - uv[0][0], uv[2][1] - uv[0][1]);
    let det = du1 * dv2 - du2 * dv1;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let (x1, y1) = (p[1].x - p[0].x, p[1].y - p[0].y);
    let (x2, y2) = (p[2].x - p[0].x, p[2].y - p[0].y);
    let a = (x1 * dv2 - x2 * dv1) / det;
    let b = (y1 * dv2 - y2 * dv1) / det;
    let c = (x2 * du1 - x1 * du2) / det;
    let d = (y2 * du1 - y1 * du2) / det;
    let tx = p[0].x - a * uv[0][0] - c * uv[0][1];
    let ty = p[0].y - b * uv[0][0] - d * uv[0][1];
    let m = Matrix::new(a, b, c, d, tx, ty);
    m.is_finite().then_some(m)
}

/// One triangle with its affine texture map; `None` when it has none.
fn mapped_piece(
    p: [Point; 3],
    uvt: [[f64; 3]; 3],
    fill: &super::BitmapFill,
) -> Option<(super::BitmapFill, Contour)> {
    let matrix = uv_matrix(p, uvt.map(|[u, v, _]| [u, v]))?;
    Some((super::BitmapFill { matrix, uv: true, ..*fill }, wound(p[0], p[1], p[2])))
}

/// A triangle with t split into affine pieces whose corners carry perspective-correct uv:
/// on screen, a point at barycentric weights w has uv = Σ wᵢ tᵢ uvᵢ / Σ wᵢ tᵢ. A triangle
/// with a t of zero or below (at or behind the eye) is not filled.
fn perspective_pieces(
    p: [Point; 3],
    uvt: [[f64; 3]; 3],
    fill: &super::BitmapFill,
) -> Vec<(super::BitmapFill, Contour)> {
    if uvt.iter().any(|c| c[2] <= 0.0) {
        return Vec::new();
    }
    let n = PERSPECTIVE_SPLITS;
    let at = |i: usize, j: usize| -> (Point, [f64; 2]) {
        let (w1, w2) = (i as f64 / n as f64, j as f64 / n as f64);
        let w = [1.0 - w1 - w2, w1, w2];
        let pos = Point::new(
            w[0] * p[0].x + w[1] * p[1].x + w[2] * p[2].x,
            w[0] * p[0].y + w[1] * p[1].y + w[2] * p[2].y,
        );
        let q: f64 = (0..3).map(|k| w[k] * uvt[k][2]).sum();
        let u: f64 = (0..3).map(|k| w[k] * uvt[k][2] * uvt[k][0]).sum::<f64>() / q;
        let v: f64 = (0..3).map(|k| w[k] * uvt[k][2] * uvt[k][1]).sum::<f64>() / q;
        (pos, [u, v])
    };
    let mut out = Vec::with_capacity(n * n);
    let mut piece = |a: (Point, [f64; 2]), b: (Point, [f64; 2]), c: (Point, [f64; 2])| {
        let uvt = [a.1, b.1, c.1].map(|[u, v]| [u, v, 1.0]);
        out.extend(mapped_piece([a.0, b.0, c.0], uvt, fill));
    };
    for i in 0..n {
        for j in 0..n - i {
            piece(at(i, j), at(i + 1, j), at(i, j + 1));
            if i + j + 1 < n {
                piece(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            }
        }
    }
    out
}
