//! Triangle meshes (chapters 16–17): triangles sharing `Point3D` vertices, backface culling in
//! screen space, depth by minimum z, flat shading, and the resulting draw list as data.

use super::rotation::{rotate_x_sc, rotate_y_sc, rotate_z_sc};
use super::{Light, Point3D, Vec3, adjust_color};
use crate::geom::Point;
use std::fmt;

/// A triangle by vertex index into its mesh's points, with its base colour (`0xRRGGBB`).
///
/// List the corners clockwise as seen from **outside** the solid: then a front face is
/// clockwise on the y-down screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Triangle {
    /// First corner.
    pub a: usize,
    /// Second corner.
    pub b: usize,
    /// Third corner.
    pub c: usize,
    /// Base colour.
    pub color: u32,
}

impl Triangle {
    /// A triangle from three vertex indices and a colour.
    pub const fn new(a: usize, b: usize, c: usize, color: u32) -> Triangle {
        Triangle { a, b, c, color }
    }
}

/// The book's `isBackFace` on screen positions: true when `A, B, C` run counter-clockwise on a
/// y-down screen (`cax·bcy > cay·bcx`). Collinear corners are not back faces.
pub fn is_back_face(a: Point, b: Point, c: Point) -> bool {
    let (cax, cay) = (c.x - a.x, c.y - a.y);
    let (bcx, bcy) = (b.x - c.x, b.y - c.y);
    cax * bcy > cay * bcx
}

/// The book's face normal `(A − B) × (B − C)`, from model-space corners. With the book's
/// winding it points into the solid.
pub fn face_normal(a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    (a - b).cross(b - c)
}

/// A triangle's depth for sorting: the smallest z of its corners ("the value that works best").
/// The centre offset is not included, as in the book.
pub fn triangle_depth(a: Vec3, b: Vec3, c: Vec3) -> f64 {
    a.z.min(b.z).min(c.z)
}

/// Why a mesh could not be built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum MeshError {
    /// A triangle refers to a vertex that does not exist.
    IndexOutOfRange {
        /// Which triangle.
        triangle: usize,
        /// The bad vertex index.
        index: usize,
        /// How many points the mesh has.
        points: usize,
    },
    /// A generated model was asked for a number of faces outside `min..=max`.
    FaceCount {
        /// The fewest allowed.
        min: usize,
        /// The most allowed.
        max: usize,
        /// What was asked for.
        got: usize,
    },
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::IndexOutOfRange { triangle, index, points } => write!(
                f,
                "triangle {triangle} uses vertex {index} but the mesh has only {points} points"
            ),
            MeshError::FaceCount { min, max, got } => {
                write!(f, "the model needs {min} to {max} faces, got {got}")
            }
        }
    }
}

impl std::error::Error for MeshError {}

/// Which steps of the chapter-17 `Triangle` to apply when building a draw list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct RenderOptions {
    /// Skip triangles facing away (chapter 17's `isBackFace`). Off reproduces chapter 16.
    pub cull_back_faces: bool,
    /// Sort farthest first by minimum z. Off keeps the triangle order (Fig 17-3's artefacts).
    pub depth_sort: bool,
}

impl Default for RenderOptions {
    /// Both on: the book's final `ExtrudedA`.
    fn default() -> Self {
        RenderOptions::new()
    }
}

impl RenderOptions {
    /// Both steps on, as [`Default`]: the book's final `ExtrudedA`.
    pub const fn new() -> Self {
        RenderOptions { cull_back_faces: true, depth_sort: true }
    }
    /// These options with back-face culling on or off.
    #[must_use]
    pub const fn with_cull_back_faces(mut self, on: bool) -> Self {
        self.cull_back_faces = on;
        self
    }
    /// These options with depth sorting on or off.
    #[must_use]
    pub const fn with_depth_sort(mut self, on: bool) -> Self {
        self.depth_sort = on;
        self
    }
}

/// One triangle ready to fill: screen corners, colour after lighting, and its depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    /// Index of the triangle in its mesh.
    pub triangle: usize,
    /// Screen corners, in the triangle's order.
    pub points: [Point; 3],
    /// Minimum model-space z, the sort key.
    pub depth: f64,
    /// Fill colour `0xRRGGBB`: the base colour, scaled by the light factor when lit.
    pub color: u32,
    /// The light factor, when a light was given.
    pub light_factor: Option<f64>,
}

/// A reusable draw list: the faces of the last [`Mesh::render_into`] in drawing order.
#[derive(Debug, Clone, Default)]
pub struct FaceList {
    faces: Vec<Face>,
    unsorted: Vec<Face>,
    screen: Vec<Option<Point>>,
    keyed: Vec<(i64, usize)>,
}

impl FaceList {
    /// An empty list.
    pub fn new() -> FaceList {
        FaceList::default()
    }

    /// The faces, first to draw first.
    pub fn faces(&self) -> &[Face] {
        &self.faces
    }
}

/// Vertices and the triangles that share them, as the book's models hold them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Shared vertices; rotating one moves every triangle that uses it.
    pub points: Vec<Point3D>,
    /// Triangles by vertex index.
    pub triangles: Vec<Triangle>,
}

impl Mesh {
    /// A mesh from its parts.
    ///
    /// # Errors
    /// [`MeshError::IndexOutOfRange`] when a triangle names a vertex that does not exist.
    pub fn new(points: Vec<Point3D>, triangles: Vec<Triangle>) -> Result<Mesh, MeshError> {
        for (i, t) in triangles.iter().enumerate() {
            for index in [t.a, t.b, t.c] {
                if index >= points.len() {
                    return Err(MeshError::IndexOutOfRange {
                        triangle: i,
                        index,
                        points: points.len(),
                    });
                }
            }
        }
        Ok(Mesh { points, triangles })
    }

    /// Rotates every vertex about the model's x axis.
    pub fn rotate_x(&mut self, angle: f64) {
        let (s, c) = angle.sin_cos();
        self.points.iter_mut().for_each(|p| p.set_position(rotate_x_sc(p.position(), s, c)));
    }

    /// Rotates every vertex about the model's y axis.
    pub fn rotate_y(&mut self, angle: f64) {
        let (s, c) = angle.sin_cos();
        self.points.iter_mut().for_each(|p| p.set_position(rotate_y_sc(p.position(), s, c)));
    }

    /// Rotates every vertex about the model's z axis.
    pub fn rotate_z(&mut self, angle: f64) {
        let (s, c) = angle.sin_cos();
        self.points.iter_mut().for_each(|p| p.set_position(rotate_z_sc(p.position(), s, c)));
    }

    /// Sets every vertex's centre offset.
    pub fn set_center(&mut self, cx: f64, cy: f64, cz: f64) {
        self.points.iter_mut().for_each(|p| p.set_center(cx, cy, cz));
    }

    /// Sets every vertex's vanishing point.
    pub fn set_vanishing_point(&mut self, vp_x: f64, vp_y: f64) {
        self.points.iter_mut().for_each(|p| p.set_vanishing_point(vp_x, vp_y));
    }

    /// The three corners of triangle `t`, or `None` for a bad index.
    pub fn corners(&self, t: usize) -> Option<[&Point3D; 3]> {
        let tri = self.triangles.get(t)?;
        Some([self.points.get(tri.a)?, self.points.get(tri.b)?, self.points.get(tri.c)?])
    }

    /// Whether triangle `t` faces away on screen; `None` for a bad index or when a corner is at
    /// or behind the eye (the test means nothing there).
    pub fn is_back_face(&self, t: usize) -> Option<bool> {
        let [a, b, c] = self.corners(t)?;
        Some(is_back_face(a.screen()?, b.screen()?, c.screen()?))
    }

    /// Triangle `t`'s depth (minimum model-space z); `None` for a bad index.
    pub fn depth(&self, t: usize) -> Option<f64> {
        let [a, b, c] = self.corners(t)?;
        Some(triangle_depth(a.position(), b.position(), c.position()))
    }

    /// Triangle `t`'s model-space normal; `None` for a bad index.
    pub fn normal(&self, t: usize) -> Option<Vec3> {
        let [a, b, c] = self.corners(t)?;
        Some(face_normal(a.position(), b.position(), c.position()))
    }

    /// Triangle `t`'s light factor under `light`; `None` for a bad index.
    pub fn light_factor(&self, t: usize, light: &Light) -> Option<f64> {
        Some(light.factor(self.normal(t)?))
    }

    /// The draw list for this frame; see [`render_into`](Self::render_into).
    pub fn render(&self, light: Option<&Light>, options: RenderOptions) -> Vec<Face> {
        let mut list = FaceList::new();
        self.render_into(light, options, &mut list);
        list.faces
    }

    /// Builds the draw list into `list`, reusing its memory: each vertex is projected once,
    /// then every triangle whose corners are all in front of the eye is kept unless culled,
    /// shaded when `light` is given, and the list sorted farthest first (stable) when asked.
    ///
    /// Triangles with a corner at or behind the eye, or naming a missing vertex, are left out;
    /// the book draws them garbled (it has no guard).
    pub fn render_into(&self, light: Option<&Light>, options: RenderOptions, list: &mut FaceList) {
        list.faces.clear();
        list.screen.clear();
        list.screen.extend(self.points.iter().map(Point3D::screen));
        for (i, t) in self.triangles.iter().enumerate() {
            let screen = |k: usize| list.screen.get(k).copied().flatten();
            let (Some(sa), Some(sb), Some(sc)) = (screen(t.a), screen(t.b), screen(t.c)) else {
                continue;
            };
            if options.cull_back_faces && is_back_face(sa, sb, sc) {
                continue;
            }
            let (a, b, c) = (
                self.points[t.a].position(),
                self.points[t.b].position(),
                self.points[t.c].position(),
            );
            let factor = light.map(|l| l.factor(face_normal(a, b, c)));
            list.faces.push(Face {
                triangle: i,
                points: [sa, sb, sc],
                depth: triangle_depth(a, b, c),
                color: factor.map_or(t.color & 0xFF_FFFF, |f| adjust_color(t.color, f)),
                light_factor: factor,
            });
        }
        if options.depth_sort {
            // Sort small (key, index) pairs, then gather, rather than moving whole faces.
            super::zsort::sort_keyed(list.faces.iter().map(|f| f.depth), &mut list.keyed);
            std::mem::swap(&mut list.faces, &mut list.unsorted);
            list.faces.clear();
            list.faces.extend(list.keyed.iter().map(|&(_, i)| list.unsorted[i]));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn screen_winding() {
        let (a, b, c) = (Point::new(0.0, 0.0), Point::new(10.0, 0.0), Point::new(10.0, 10.0));
        assert!(!is_back_face(a, b, c));
        assert!(is_back_face(a, c, b));
        assert!(!is_back_face(a, Point::new(5.0, 5.0), Point::new(10.0, 10.0)));
    }

    #[test]
    fn depth_is_minimum_z() {
        let d = triangle_depth(
            Vec3::new(0.0, 0.0, 200.0),
            Vec3::new(0.0, 0.0, 250.0),
            Vec3::new(0.0, 0.0, 300.0),
        );
        assert_eq!(d, 200.0);
    }

    #[test]
    fn bad_meshes() {
        let pts = vec![Point3D::default(); 3];
        let e = Mesh::new(pts.clone(), vec![Triangle::new(0, 1, 3, 0)]).unwrap_err();
        assert_eq!(e, MeshError::IndexOutOfRange { triangle: 0, index: 3, points: 3 });
        assert!(e.to_string().contains("vertex 3"));
        // Fields are public, so a later bad index is skipped rather than panicking.
        let mut m = Mesh::new(pts, vec![Triangle::new(0, 1, 2, 0)]).unwrap();
        m.triangles.push(Triangle::new(0, 9, 2, 0));
        assert_eq!(m.corners(1), None);
        assert_eq!(m.is_back_face(1), None);
        assert_eq!(m.depth(7), None);
        assert_eq!(m.normal(1), None);
        assert_eq!(m.light_factor(1, &Light::default()), None);
        let faces = m.render(None, RenderOptions { cull_back_faces: false, depth_sort: true });
        assert_eq!(faces.len(), 1, "the degenerate triangle is kept, the bad one skipped");
        // a degenerate (zero-area) triangle under a light is black.
        let lit = m.render(Some(&Light::default()), RenderOptions::default());
        assert_eq!((lit.len(), lit[0].color, lit[0].light_factor), (1, 0x000000, Some(0.0)));
        assert!(Mesh::default().render(None, RenderOptions::default()).is_empty());
        assert!(!MeshError::FaceCount { min: 3, max: 9, got: 1 }.to_string().is_empty());
    }

    #[test]
    fn behind_the_eye_is_left_out() {
        let pts = vec![
            Point3D::new(0.0, 0.0, 0.0),
            Point3D::new(10.0, 0.0, 0.0),
            Point3D::new(10.0, 10.0, -300.0),
        ];
        let m = Mesh::new(pts, vec![Triangle::new(0, 1, 2, 0xffffff)]).unwrap();
        assert_eq!(m.is_back_face(0), None);
        assert!(m.render(None, RenderOptions::default()).is_empty());
    }
}
