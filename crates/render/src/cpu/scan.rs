//! Non-anti-aliased coverage by Flash's pixel-centre rule, for `StageQuality::Low`.
//!
//! A pixel is inside when its centre is; a centre lying exactly on an edge belongs to the
//! shape on the edge's right or below it — the top-left rule of Flash Player and of GPU
//! rasterisers (so the GPU backend already follows it). tiny-skia's non-AA scan converter
//! rounds the other way (ties go right and down), so `draw_rect(10.5, 10.5, 5, 5)` would
//! fill columns 11–15 instead of 10–14; this module computes the coverage itself and
//! tiny-skia only paints through it.

use tiny_skia::{FillRule, Mask, Paint, Path, PathSegment, Pixmap, Rect, Transform};

/// Flattening tolerance in device pixels: under a twip, so a curve's chords never move a
/// pixel centre across an edge that the curve itself would not.
const TOLERANCE: f64 = 0.02;

/// Most chords per curve.
const MAX_STEPS: usize = 256;

/// One non-horizontal edge, top to bottom, with its winding direction.
#[derive(Clone, Copy)]
struct Edge {
    top: (f64, f64),
    bottom: (f64, f64),
    winding: i32,
}

/// Fills the device-space `path` into `target` with `paint` (anti-aliasing off), covering
/// exactly the pixels whose centres are inside by `rule` and the top-left tie rule.
pub(crate) fn fill(target: &mut Pixmap, path: &Path, rule: FillRule, paint: &Paint<'_>) {
    let (w, h) = (target.width(), target.height());
    let edges = edges(path);
    let Some(mask) = coverage(&edges, rule, w, h) else { return };
    let Some(rect) = Rect::from_xywh(0.0, 0.0, w as f32, h as f32) else { return };
    let paint = Paint { anti_alias: false, ..paint.clone() };
    target.fill_rect(rect, &paint, Transform::identity(), Some(&mask));
}

/// The path's contours as closed polygons of edges (curves flattened), horizontal edges
/// left out: they never cross a row of pixel centres.
fn edges(path: &Path) -> Vec<Edge> {
    let mut out = Vec::new();
    let (mut start, mut at) = ((0.0, 0.0), (0.0, 0.0));
    let mut push = |a: (f64, f64), b: (f64, f64)| {
        if a.1 != b.1 && a.0.is_finite() && a.1.is_finite() && b.0.is_finite() && b.1.is_finite() {
            let (top, bottom, winding) = if a.1 < b.1 { (a, b, 1) } else { (b, a, -1) };
            out.push(Edge { top, bottom, winding });
        }
    };
    let pt = |p: tiny_skia::Point| (f64::from(p.x), f64::from(p.y));
    for seg in path.segments() {
        match seg {
            PathSegment::MoveTo(p) => {
                push(at, start);
                start = pt(p);
                at = start;
            }
            PathSegment::LineTo(p) => {
                let p = pt(p);
                push(at, p);
                at = p;
            }
            PathSegment::QuadTo(c, p) => {
                let (c, p) = (pt(c), pt(p));
                let dev = (at.0 - 2.0 * c.0 + p.0).hypot(at.1 - 2.0 * c.1 + p.1) / 4.0;
                let n = steps(dev);
                let mut prev = at;
                for i in 1..=n {
                    let t = i as f64 / n as f64;
                    let u = 1.0 - t;
                    let q = (
                        u * u * at.0 + 2.0 * u * t * c.0 + t * t * p.0,
                        u * u * at.1 + 2.0 * u * t * c.1 + t * t * p.1,
                    );
                    push(prev, q);
                    prev = q;
                }
                at = p;
            }
            PathSegment::CubicTo(c1, c2, p) => {
                let (c1, c2, p) = (pt(c1), pt(c2), pt(p));
                let d1 = (at.0 - 2.0 * c1.0 + c2.0).hypot(at.1 - 2.0 * c1.1 + c2.1);
                let d2 = (c1.0 - 2.0 * c2.0 + p.0).hypot(c1.1 - 2.0 * c2.1 + p.1);
                let n = steps(d1.max(d2) * 0.75);
                let mut prev = at;
                for i in 1..=n {
                    let t = i as f64 / n as f64;
                    let u = 1.0 - t;
                    let (a, b, c, d) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
                    let q = (
                        a * at.0 + b * c1.0 + c * c2.0 + d * p.0,
                        a * at.1 + b * c1.1 + c * c2.1 + d * p.1,
                    );
                    push(prev, q);
                    prev = q;
                }
                at = p;
            }
            PathSegment::Close => {
                push(at, start);
                at = start;
            }
        }
    }
    push(at, start);
    out
}

/// Chords for a curve whose control polygon strays `dev` pixels from its chord: the error
/// of `n` uniform chords falls as `dev / n²`.
fn steps(dev: f64) -> usize {
    if dev.is_finite() { ((dev / TOLERANCE).sqrt().ceil() as usize).clamp(1, MAX_STEPS) } else { 1 }
}

/// The coverage mask of `edges` on a `w × h` target: 255 where a pixel centre is inside.
/// `None` when no pixel is.
fn coverage(edges: &[Edge], rule: FillRule, w: u32, h: u32) -> Option<Mask> {
    if edges.is_empty() {
        return None;
    }
    let top = edges.iter().fold(f64::INFINITY, |m, e| m.min(e.top.1));
    let bottom = edges.iter().fold(f64::NEG_INFINITY, |m, e| m.max(e.bottom.1));
    // Rows whose centre y + 0.5 lies in [top, bottom).
    let first = ((top - 0.5).ceil().max(0.0)) as u32;
    let last = ((bottom - 0.5).ceil().min(f64::from(h))) as u32;
    if first >= last {
        return None;
    }
    let mut sorted: Vec<Edge> = edges.to_vec();
    sorted.sort_by(|a, b| a.top.1.total_cmp(&b.top.1));
    let mut mask = Mask::new(w, h)?;
    let data = mask.data_mut();
    let mut next = 0;
    let mut active: Vec<Edge> = Vec::new();
    let mut crossings: Vec<(f64, i32)> = Vec::new();
    let mut any = false;
    for row in first..last {
        let yc = f64::from(row) + 0.5;
        // An edge holds the centres with top ≤ y < bottom: a centre on a top edge is in,
        // on a bottom edge out.
        while next < sorted.len() && sorted[next].top.1 <= yc {
            active.push(sorted[next]);
            next += 1;
        }
        active.retain(|e| e.bottom.1 > yc);
        crossings.clear();
        crossings.extend(active.iter().filter(|e| e.top.1 <= yc).map(|e| {
            let f = (yc - e.top.1) / (e.bottom.1 - e.top.1);
            (e.top.0 + (e.bottom.0 - e.top.0) * f, e.winding)
        }));
        crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
        let line = &mut data[row as usize * w as usize..(row as usize + 1) * w as usize];
        let mut winding = 0;
        for pair in crossings.windows(2) {
            winding += pair[0].1;
            let inside = match rule {
                FillRule::EvenOdd => winding % 2 != 0,
                FillRule::Winding => winding != 0,
            };
            if !inside {
                continue;
            }
            // Centres x + 0.5 in [enter, leave): on the left edge in, on the right edge out.
            let from = (pair[0].0 - 0.5).ceil().clamp(0.0, f64::from(w)) as usize;
            let to = (pair[1].0 - 0.5).ceil().clamp(0.0, f64::from(w)) as usize;
            if from < to {
                line[from..to].fill(255);
                any = true;
            }
        }
    }
    any.then_some(mask)
}

#[cfg(test)]
mod tests {
    use super::*;
    use tiny_skia::PathBuilder;

    fn covered(path: &Path, rule: FillRule) -> Vec<(u32, u32)> {
        let Some(mask) = coverage(&edges(path), rule, 40, 40) else { return Vec::new() };
        (0..40u32)
            .flat_map(|y| (0..40u32).map(move |x| (x, y)))
            .filter(|&(x, y)| mask.data()[(y * 40 + x) as usize] == 255)
            .collect()
    }

    #[test]
    fn ties_on_rect_edges_go_to_the_top_left() {
        let path = PathBuilder::from_rect(Rect::from_xywh(10.5, 10.5, 5.0, 5.0).unwrap());
        let px = covered(&path, FillRule::EvenOdd);
        assert_eq!(px.len(), 25);
        assert!(px.iter().all(|&(x, y)| (10..15).contains(&x) && (10..15).contains(&y)));
    }

    #[test]
    fn ties_on_diagonals_follow_the_edge_side() {
        let tri = |pts: [(f32, f32); 3]| {
            let mut pb = PathBuilder::new();
            pb.move_to(pts[0].0, pts[0].1);
            pb.line_to(pts[1].0, pts[1].1);
            pb.line_to(pts[2].0, pts[2].1);
            pb.close();
            covered(&pb.finish().unwrap(), FillRule::Winding)
        };
        // (15, 15)'s centre lies on each hypotenuse: in where it is a left edge, out where it
        // is a right edge.
        let right_edge_a = tri([(10.5, 10.5), (20.5, 10.5), (10.5, 20.5)]);
        let right_edge_b = tri([(10.5, 10.5), (20.5, 20.5), (10.5, 20.5)]);
        let left_edge_a = tri([(20.5, 10.5), (20.5, 20.5), (10.5, 20.5)]);
        let left_edge_b = tri([(10.5, 10.5), (20.5, 10.5), (20.5, 20.5)]);
        assert!(!right_edge_a.contains(&(15, 15)) && right_edge_a.contains(&(14, 15)));
        assert!(!right_edge_b.contains(&(15, 15)) && right_edge_b.contains(&(14, 15)));
        assert!(left_edge_a.contains(&(15, 15)) && !left_edge_a.contains(&(14, 15)));
        assert!(left_edge_b.contains(&(15, 15)) && !left_edge_b.contains(&(14, 15)));
    }

    #[test]
    fn fill_rules_and_curves() {
        let mut pb = PathBuilder::new();
        pb.push_rect(Rect::from_xywh(0.0, 0.0, 20.0, 20.0).unwrap());
        pb.push_rect(Rect::from_xywh(5.0, 5.0, 10.0, 10.0).unwrap());
        let path = pb.finish().unwrap();
        assert_eq!(covered(&path, FillRule::EvenOdd).len(), 300);
        assert_eq!(covered(&path, FillRule::Winding).len(), 400);
        let circle = PathBuilder::from_circle(20.0, 20.0, 10.0).unwrap();
        let n = covered(&circle, FillRule::Winding).len() as f64;
        assert!((n - std::f64::consts::PI * 100.0).abs() < 12.0, "{n}");
        assert!(
            covered(&PathBuilder::from_circle(-50.0, 20.0, 5.0).unwrap(), FillRule::Winding)
                .is_empty()
        );
    }
}
