//! Batch drawing: Flash's `drawPath` (command codes plus a flat coordinate list) and
//! `drawTriangles`.

use super::{FillRule, Graphics};
use crate::geom::Point;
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
    /// A triangle index names a vertex that does not exist.
    IndexOutOfRange {
        /// The bad index.
        index: usize,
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
            GraphicsError::IndexOutOfRange { index, vertices } => {
                write!(f, "triangle index {index} is out of range for {vertices} vertices")
            }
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

    /// Draws triangles (Flash `drawTriangles`, without UV data): `vertices` is a flat list
    /// of x, y pairs; `indices` picks three vertices per triangle, or `None` takes the
    /// vertices three at a time. Each triangle is a closed contour of the current fill and
    /// line style; the pen ends at the last triangle's first corner.
    ///
    /// Malformed input is an `Err` and draws nothing: odd vertex data, a corner count that
    /// is not a multiple of 3, or an index out of range. A triangle with a non-finite corner
    /// is skipped; degenerate (zero-area) triangles are never culled.
    pub fn draw_triangles(
        &mut self,
        vertices: &[f64],
        indices: Option<&[usize]>,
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
        if let Some(&index) = indices.and_then(|ix| ix.iter().find(|&&i| i >= nv)) {
            return Err(GraphicsError::IndexOutOfRange { index, vertices: nv });
        }
        let vertex = |i: usize| Point::new(vertices[2 * i], vertices[2 * i + 1]);
        let corner = |k: usize| vertex(indices.map_or(k, |ix| ix[k]));
        for t in 0..count / 3 {
            let (a, b, c) = (corner(3 * t), corner(3 * t + 1), corner(3 * t + 2));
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
            self.move_to(a.x, a.y);
            self.line_to(b.x, b.y);
            self.line_to(c.x, c.y);
            self.line_to(a.x, a.y);
        }
        self.bump();
        Ok(())
    }
}
