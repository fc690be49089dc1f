//! Fill and stroke paths of the drawing model as triangle meshes, through lyon.

use kinetica_core::Point;
use kinetica_core::graphics::{CapsStyle, Contour, FillRule, JointStyle, PathSegment};
use lyon::math::point;
use lyon::path::Path;
use lyon::tessellation::{
    BuffersBuilder, FillOptions, FillTessellator, FillVertex, LineCap, LineJoin, StrokeOptions,
    StrokeTessellator, StrokeVertex, VertexBuffers,
};
use std::sync::atomic::{AtomicU64, Ordering};

/// Flattening tolerance in device pixels at the scale a mesh was made for. Within the cache's
/// ×2 scale band the error stays under twice this.
pub(crate) const DEVICE_TOLERANCE: f64 = 0.1;

/// Triangles in the space they were tessellated in (local or device), with a unique id so
/// draw batches can tell whether their concatenated buffers are still current.
#[derive(Debug)]
pub(crate) struct Mesh {
    /// Unique over the process; a new tessellation always gets a new id.
    pub id: u64,
    /// Vertex positions.
    pub vertices: Vec<[f32; 2]>,
    /// Triangle list indices into `vertices`.
    pub indices: Vec<u32>,
}

/// Where a frame's element finds its mesh again, should its batch need building: the
/// tessellation cache's path slot, or the frame builder's quad of that size. Both keep the
/// mesh at least until the next frame is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum MeshSource {
    /// Path `index` of `object`'s drawing, in the tessellation cache.
    Path { object: kinetica_core::ObjectId, index: u32 },
    /// The `width`×`height` quad.
    Quad { width: u32, height: u32 },
}

/// A mesh as a frame's elements name it: its id and sizes inline, so batching reads no
/// mesh and touches no reference count per element (at 100,000 elements of 100,000
/// distinct meshes those cache misses cost more than everything else).
#[derive(Debug, Clone, Copy)]
pub(crate) struct MeshRef {
    /// [`Mesh::id`].
    pub id: u64,
    /// Its number of vertices.
    pub vertices: u32,
    /// Its number of indices.
    pub indices: u32,
    /// Where it is kept.
    pub source: MeshSource,
}

fn next_id() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

impl Mesh {
    fn from_buffers(b: VertexBuffers<[f32; 2], u32>) -> Mesh {
        Mesh { id: next_id(), vertices: b.vertices, indices: b.indices }
    }

    /// Two triangles covering `0..w × 0..h` (a bitmap's pixel rectangle).
    pub(crate) fn rect(w: f32, h: f32) -> Mesh {
        Mesh {
            id: next_id(),
            vertices: vec![[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]],
            indices: vec![0, 1, 2, 0, 2, 3],
        }
    }

    /// This mesh's [`MeshRef`], found again at `source`.
    pub(crate) fn handle(&self, source: MeshSource) -> MeshRef {
        let count = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        MeshRef {
            id: self.id,
            vertices: count(self.vertices.len()),
            indices: count(self.indices.len()),
            source,
        }
    }

    /// Whether there is nothing to draw.
    pub(crate) fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }
}

/// Builds a lyon path from `contours`, mapping points through `map`; closes every contour
/// when `close_all` (fills) and otherwise only those returning exactly to their start, as the
/// CPU backend does. `None` when a mapped point is not finite.
fn build_path(contours: &[Contour], close_all: bool, map: &dyn Fn(Point) -> Point) -> Option<Path> {
    let mut b = Path::builder();
    let f = |p: Point| {
        let q = map(p);
        q.is_finite().then(|| point(q.x as f32, q.y as f32))
    };
    for c in contours.iter().filter(|c| !c.segments.is_empty()) {
        b.begin(f(c.start)?);
        for s in &c.segments {
            match *s {
                PathSegment::Line { to } => {
                    b.line_to(f(to)?);
                }
                PathSegment::Quad { ctrl, to } => {
                    b.quadratic_bezier_to(f(ctrl)?, f(to)?);
                }
                PathSegment::Cubic { ctrl1, ctrl2, to } => {
                    b.cubic_bezier_to(f(ctrl1)?, f(ctrl2)?, f(to)?);
                }
            }
        }
        b.end(close_all || c.is_closed());
    }
    Some(b.build())
}

/// Tessellates a fill with `tolerance` (in the units of the mapped points). `None` when the
/// geometry is not finite or lyon rejects it.
pub(crate) fn fill(
    contours: &[Contour],
    rule: FillRule,
    tolerance: f64,
    map: &dyn Fn(Point) -> Point,
) -> Option<Mesh> {
    let path = build_path(contours, true, map)?;
    let options = FillOptions::tolerance(tolerance as f32).with_fill_rule(match rule {
        FillRule::EvenOdd => lyon::tessellation::FillRule::EvenOdd,
        FillRule::NonZero => lyon::tessellation::FillRule::NonZero,
    });
    let mut buffers = VertexBuffers::new();
    FillTessellator::new()
        .tessellate_path(
            &path,
            &options,
            &mut BuffersBuilder::new(&mut buffers, |v: FillVertex| v.position().to_array()),
        )
        .ok()?;
    Some(Mesh::from_buffers(buffers))
}

/// The shape of a stroke's pen, in the units of the mapped points.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pen {
    /// Full width.
    pub width: f64,
    /// Ends of open contours.
    pub caps: CapsStyle,
    /// Corners.
    pub joints: JointStyle,
    /// Miter limit (≥ 1); past it a miter joint is bevelled.
    pub miter_limit: f64,
}

/// Tessellates a stroke with pen `pen` and `tolerance`. `None` when the geometry is not
/// finite or lyon rejects it.
pub(crate) fn stroke(
    contours: &[Contour],
    pen: &Pen,
    tolerance: f64,
    map: &dyn Fn(Point) -> Point,
) -> Option<Mesh> {
    let path = build_path(contours, false, map)?;
    let options = StrokeOptions::tolerance(tolerance as f32)
        .with_line_width(pen.width as f32)
        .with_line_cap(match pen.caps {
            CapsStyle::None => LineCap::Butt,
            CapsStyle::Round => LineCap::Round,
            CapsStyle::Square => LineCap::Square,
        })
        .with_line_join(match pen.joints {
            JointStyle::Round => LineJoin::Round,
            JointStyle::Bevel => LineJoin::Bevel,
            // lyon's Miter bevels past the limit, as Flash and tiny-skia do.
            JointStyle::Miter => LineJoin::Miter,
        })
        .with_miter_limit(pen.miter_limit.max(1.0) as f32);
    let mut buffers = VertexBuffers::new();
    StrokeTessellator::new()
        .tessellate_path(
            &path,
            &options,
            &mut BuffersBuilder::new(&mut buffers, |v: StrokeVertex| v.position().to_array()),
        )
        .ok()?;
    Some(Mesh::from_buffers(buffers))
}

/// Tessellates a hairline the way tiny-skia rasterises one (and so as Flash's 1-px lines
/// look): every flattened piece is a band 1 px tall along its minor axis (vertical for
/// flat pieces, horizontal for steep ones), not a 1-px-wide rectangle; open contours with
/// round or square caps are lengthened by π/8 or ½ px at each end. `map` takes points to
/// device pixels. `None` when the geometry is not finite.
pub(crate) fn hairline(
    contours: &[Contour],
    caps: CapsStyle,
    map: &dyn Fn(Point) -> Point,
) -> Option<Mesh> {
    let outset = match caps {
        CapsStyle::None => 0.0,
        CapsStyle::Round => std::f64::consts::PI / 8.0,
        CapsStyle::Square => 0.5,
    };
    let mut vertices: Vec<[f32; 2]> = Vec::new();
    let mut indices = Vec::new();
    for c in contours.iter().filter(|c| !c.segments.is_empty()) {
        let mut mapped = Contour::new(map(c.start));
        for s in &c.segments {
            mapped.segments.push(match *s {
                PathSegment::Line { to } => PathSegment::Line { to: map(to) },
                PathSegment::Quad { ctrl, to } => {
                    PathSegment::Quad { ctrl: map(ctrl), to: map(to) }
                }
                PathSegment::Cubic { ctrl1, ctrl2, to } => {
                    PathSegment::Cubic { ctrl1: map(ctrl1), ctrl2: map(ctrl2), to: map(to) }
                }
            });
        }
        let mut pts = hairline_points(&mapped);
        if pts.iter().any(|p| !p.is_finite()) {
            return None;
        }
        pts.dedup();
        if outset > 0.0 && !c.is_closed() {
            extend_end(&mut pts, outset);
            pts.reverse();
            extend_end(&mut pts, outset);
        }
        if pts.len() == 1 {
            // A dot: tiny-skia draws nothing for a zero-length butt hairline.
            continue;
        }
        for w in pts.windows(2) {
            let (p0, p1) = (w[0], w[1]);
            let d = p1 - p0;
            let o =
                if d.x.abs() >= d.y.abs() { Point::new(0.0, 0.5) } else { Point::new(0.5, 0.0) };
            let base = vertices.len() as u32;
            for q in [p0 + o, p1 + o, p1 - o, p0 - o] {
                vertices.push([q.x as f32, q.y as f32]);
            }
            indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    Some(Mesh { id: next_id(), vertices, indices })
}

/// A device-space contour flattened as tiny-skia flattens hairlines — uniform steps in `t`,
/// 2^level for quadratics and a power of two for cubics by its own flatness estimate — so the
/// pixels land where the CPU backend puts them (these chords can be ½ px off the curve).
fn hairline_points(c: &Contour) -> Vec<Point> {
    let mut out = vec![c.start];
    for (from, s) in c.segments_from() {
        let steps = match *s {
            PathSegment::Line { to } => {
                out.push(to);
                continue;
            }
            PathSegment::Quad { ctrl, .. } => {
                let cheap = |a: f64, b: f64| {
                    let (a, b) = (a.ceil() as u32, b.ceil() as u32);
                    if a > b { a + (b >> 1) } else { b + (a >> 1) }
                };
                let to = s.end();
                let d = cheap(
                    ((from.x + to.x) / 2.0 - ctrl.x).abs(),
                    ((from.y + to.y) / 2.0 - ctrl.y).abs(),
                );
                1usize << ((33 - d.leading_zeros()) >> 1).min(5)
            }
            PathSegment::Cubic { ctrl1, ctrl2, to } => {
                let p13 = to * (1.0 / 3.0) + from * (2.0 / 3.0);
                let p23 = from * (1.0 / 3.0) + to * (2.0 / 3.0);
                let diff = [ctrl1 - p13, ctrl2 - p23]
                    .iter()
                    .fold(0.0f64, |m, d| m.max(d.x.abs()).max(d.y.abs()));
                let mut tol = 1.0 / 8.0;
                let mut level = 9;
                for i in 0..9 {
                    if diff < tol {
                        level = i;
                        break;
                    }
                    tol *= 4.0;
                }
                1usize << level
            }
        };
        for i in 1..steps {
            out.push(s.point_at(from, i as f64 / steps as f64));
        }
        out.push(s.end());
    }
    out
}

/// Moves the last point of `pts` outward along the final direction by `by`; a contour that
/// is a single point becomes a horizontal piece, as tiny-skia's caps do.
fn extend_end(pts: &mut Vec<Point>, by: f64) {
    let Some(&last) = pts.last() else { return };
    let dir = pts.iter().rev().find(|&&p| p != last).map(|&p| last - p);
    match dir {
        Some(d) => {
            let len = d.x.hypot(d.y);
            if let Some(end) = pts.last_mut() {
                *end = last + d * (by / len);
            }
        }
        None => pts.push(last + Point::new(by, 0.0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, y: f64, s: f64) -> Contour {
        let mut c = Contour::new(Point::new(x, y));
        for (px, py) in [(x + s, y), (x + s, y + s), (x, y + s), (x, y)] {
            c.segments.push(PathSegment::Line { to: Point::new(px, py) });
        }
        c
    }

    fn area(m: &Mesh) -> f64 {
        m.indices
            .chunks(3)
            .map(|t| {
                let [a, b, c] = [0, 1, 2].map(|i| m.vertices[t[i] as usize]);
                let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
                f64::from(cross.abs()) / 2.0
            })
            .sum()
    }

    #[test]
    fn fill_rules_differ_on_overlapping_squares() {
        // Two overlapping squares wound the same way: even-odd leaves the 5×5 overlap out.
        let c = [square(0.0, 0.0, 10.0), square(5.0, 5.0, 10.0)];
        let id = |p| p;
        let eo = fill(&c, FillRule::EvenOdd, 0.1, &id).unwrap();
        let nz = fill(&c, FillRule::NonZero, 0.1, &id).unwrap();
        assert!((area(&eo) - 150.0).abs() < 1e-3, "{}", area(&eo));
        assert!((area(&nz) - 175.0).abs() < 1e-3, "{}", area(&nz));
        assert_ne!(eo.id, nz.id);
    }

    #[test]
    fn caps_add_area_to_open_strokes() {
        let mut c = Contour::new(Point::new(0.0, 0.0));
        c.segments.push(PathSegment::Line { to: Point::new(100.0, 0.0) });
        let pen = |caps| Pen { width: 10.0, caps, joints: JointStyle::Round, miter_limit: 3.0 };
        let id = |p| p;
        let butt = area(&stroke(&[c.clone()], &pen(CapsStyle::None), 0.01, &id).unwrap());
        let sq = area(&stroke(&[c.clone()], &pen(CapsStyle::Square), 0.01, &id).unwrap());
        let round = area(&stroke(&[c], &pen(CapsStyle::Round), 0.01, &id).unwrap());
        assert!((butt - 1000.0).abs() < 1e-2);
        assert!((sq - 1100.0).abs() < 1e-2);
        assert!((round - (1000.0 + std::f64::consts::PI * 25.0)).abs() < 0.5, "{round}");
    }

    #[test]
    fn hairlines_are_one_pixel_along_the_minor_axis() {
        // A 45° line 10 px across: the band is 1 px tall, so its area is 10, not 10·√2.
        let mut c = Contour::new(Point::new(0.0, 0.0));
        c.segments.push(PathSegment::Line { to: Point::new(10.0, 10.0) });
        let butt = hairline(&[c.clone()], CapsStyle::None, &|p| p).unwrap();
        assert!((area(&butt) - 10.0).abs() < 1e-4, "{}", area(&butt));
        // Square caps add ½ px along the line at each end.
        let square = hairline(&[c], CapsStyle::Square, &|p| p).unwrap();
        assert!((area(&square) - (10.0 + 1.0 / 2f64.sqrt())).abs() < 1e-4, "{}", area(&square));
    }

    #[test]
    fn non_finite_geometry_gives_none() {
        let c = [square(0.0, 0.0, 10.0)];
        assert!(fill(&c, FillRule::EvenOdd, 0.1, &|_| Point::new(f64::NAN, 0.0)).is_none());
    }
}
