//! The book's models (chapters 16–17): the square and letter E outlines, and the flat letter
//! A, cube, pyramid, extruded A and cylinder meshes, vertex for vertex.
//!
//! Meshes come with the book's centre offset (0, 0, [`MODEL_CENTER_Z`]) and a vanishing point
//! of (0, 0); call [`Mesh::set_vanishing_point`] with the stage centre.

use super::{Mesh, MeshError, Point3D, Triangle};

/// The depth the book pushes its solid models out to with `setCenter(0, 0, 200)`, so that they
/// stay in front of the eye while they spin.
pub const MODEL_CENTER_Z: f64 = 200.0;

fn points(xyz: &[(f64, f64, f64)]) -> Vec<Point3D> {
    xyz.iter().map(|&(x, y, z)| Point3D::new(x, y, z)).collect()
}

fn centred(mut mesh: Mesh) -> Mesh {
    mesh.set_center(0.0, 0.0, MODEL_CENTER_Z);
    mesh
}

fn mesh(points: Vec<Point3D>, tris: &[[usize; 3]], color: impl Fn(usize) -> u32) -> Mesh {
    let triangles =
        tris.iter().enumerate().map(|(i, t)| Triangle::new(t[0], t[1], t[2], color(i))).collect();
    // The tables below are fixed and in range; a mistake would surface in the tests.
    centred(Mesh { points, triangles })
}

/// `Square3D`: four corners of a 200 × 200 square at z = 100, for a closed outline. No centre.
pub fn square() -> Vec<Point3D> {
    points(&[
        (-100.0, -100.0, 100.0),
        (100.0, -100.0, 100.0),
        (100.0, 100.0, 100.0),
        (-100.0, 100.0, 100.0),
    ])
}

/// `SpinningE`: the 12-corner outline of a letter E at z = 100, without a centre offset. Its
/// corners reach ≈ 308 from the origin and so pass behind the eye while spinning; the book's fix
/// is `set_center(0, 0, 200)` on every point.
pub fn letter_e() -> Vec<Point3D> {
    let xy = [
        (-150.0, -250.0),
        (150.0, -250.0),
        (150.0, -150.0),
        (-50.0, -150.0),
        (-50.0, -50.0),
        (50.0, -50.0),
        (50.0, 50.0),
        (-50.0, 50.0),
        (-50.0, 150.0),
        (150.0, 150.0),
        (150.0, 250.0),
        (-150.0, 250.0),
    ];
    xy.iter().map(|&(x, y)| Point3D::new(x, y, 100.0)).collect()
}

const A_XY: [(f64, f64); 11] = [
    (-50.0, -250.0),
    (50.0, -250.0),
    (200.0, 250.0),
    (100.0, 250.0),
    (50.0, 100.0),
    (-50.0, 100.0),
    (-100.0, 250.0),
    (-200.0, 250.0),
    (0.0, -150.0),
    (50.0, 0.0),
    (-50.0, 0.0),
];

const A_TRIANGLES: [[usize; 3]; 11] = [
    [0, 1, 8],
    [1, 9, 8],
    [1, 2, 9],
    [2, 4, 9],
    [2, 3, 4],
    [4, 5, 9],
    [9, 5, 10],
    [5, 6, 7],
    [5, 7, 10],
    [0, 10, 7],
    [0, 8, 10],
];

const A_BACK_AND_SIDES: [[usize; 3]; 33] = [
    [11, 19, 12],
    [12, 19, 20],
    [12, 20, 13],
    [13, 20, 15],
    [13, 15, 14],
    [15, 20, 16],
    [20, 21, 16],
    [16, 18, 17],
    [16, 21, 18],
    [11, 18, 21],
    [11, 21, 19],
    [0, 11, 1],
    [11, 12, 1],
    [1, 12, 2],
    [12, 13, 2],
    [3, 2, 14],
    [2, 13, 14],
    [4, 3, 15],
    [3, 14, 15],
    [5, 4, 16],
    [4, 15, 16],
    [6, 5, 17],
    [5, 16, 17],
    [7, 6, 18],
    [6, 17, 18],
    [0, 7, 11],
    [7, 18, 11],
    [8, 9, 19],
    [9, 20, 19],
    [9, 10, 20],
    [10, 21, 20],
    [10, 8, 21],
    [8, 19, 21],
];

/// `Triangles.as`: a flat letter A of 11 points at z = 100 and 11 triangles, pink (0xffcccc).
pub fn letter_a() -> Mesh {
    let pts = A_XY.iter().map(|&(x, y)| Point3D::new(x, y, 100.0)).collect();
    mesh(pts, &A_TRIANGLES, |_| 0xffcccc)
}

/// The cube's face colours, in triangle-pair order: front, top, back, bottom, right, left.
pub const CUBE_COLORS: [u32; 6] = [0x6666cc, 0x66cc66, 0xcc6666, 0xcc66cc, 0x66cccc, 0xcccc66];

/// `Cube.as`: corners ±100 (0–3 the front at z = −100, 4–7 the back), two triangles per face.
pub fn cube() -> Mesh {
    let pts = points(&[
        (-100.0, -100.0, -100.0),
        (100.0, -100.0, -100.0),
        (100.0, 100.0, -100.0),
        (-100.0, 100.0, -100.0),
        (-100.0, -100.0, 100.0),
        (100.0, -100.0, 100.0),
        (100.0, 100.0, 100.0),
        (-100.0, 100.0, 100.0),
    ]);
    let tris = [
        [0, 1, 2],
        [0, 2, 3],
        [0, 5, 1],
        [0, 4, 5],
        [4, 6, 5],
        [4, 7, 6],
        [3, 2, 6],
        [3, 6, 7],
        [1, 5, 6],
        [1, 6, 2],
        [4, 0, 3],
        [4, 3, 7],
    ];
    mesh(pts, &tris, |i| CUBE_COLORS[i / 2])
}

/// `Pyramid.as`: apex (0, −200, 0) over a 400 × 400 base at y = 200; four sides and a
/// two-triangle base.
pub fn pyramid() -> Mesh {
    let pts = points(&[
        (0.0, -200.0, 0.0),
        (200.0, 200.0, -200.0),
        (-200.0, 200.0, -200.0),
        (-200.0, 200.0, 200.0),
        (200.0, 200.0, 200.0),
    ]);
    let tris = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1], [1, 3, 2], [1, 4, 3]];
    let colors = [0x6666cc, 0x66cc66, 0xcc6666, 0x66cccc, 0xcc66cc, 0xcc66cc];
    mesh(pts, &tris, |i| colors[i])
}

/// Colours for [`extruded_a`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ExtrudedAPalette {
    /// Chapter 16: front 0x6666cc, back 0xcc6666, sides 0xcccc66.
    Faces,
    /// Chapter 17's stated intent for the lit version: every triangle 0xcccccc.
    #[default]
    Uniform,
    /// Chapter 17's listing as printed: triangles 0–30 0xcccccc, 31–43 0xc00000 (the prose says
    /// they should all match).
    PrintedListing,
}

/// `ExtrudedA.as`: the letter A extruded to z = ±50; points 0–10 the front (z = −50), 11–21
/// the back, 44 triangles (0–10 front, 11–21 back, 22–43 sides).
pub fn extruded_a(palette: ExtrudedAPalette) -> Mesh {
    let mut pts: Vec<Point3D> = A_XY.iter().map(|&(x, y)| Point3D::new(x, y, -50.0)).collect();
    pts.extend(A_XY.iter().map(|&(x, y)| Point3D::new(x, y, 50.0)));
    let tris: Vec<[usize; 3]> = A_TRIANGLES.iter().chain(&A_BACK_AND_SIDES).copied().collect();
    mesh(pts, &tris, |i| match palette {
        ExtrudedAPalette::Faces if i < 11 => 0x6666cc,
        ExtrudedAPalette::Faces if i < 22 => 0xcc6666,
        ExtrudedAPalette::Faces => 0xcccc66,
        ExtrudedAPalette::Uniform => 0xcccccc,
        ExtrudedAPalette::PrintedListing if i <= 30 => 0xcccccc,
        ExtrudedAPalette::PrintedListing => 0xc00000,
    })
}

/// The most faces [`cylinder`] generates (two million triangles), so that a wild count is an
/// error rather than an allocation failure.
pub const MAX_CYLINDER_FACES: usize = 1_000_000;

/// Triangle order for [`cylinder`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CylinderWinding {
    /// As printed: clockwise seen from *inside* the tube, so with culling it renders
    /// inside-out. Harmless in chapter 16, which draws half-transparent without culling.
    Printed,
    /// Clockwise from outside, like the other models, so culling and lighting work.
    #[default]
    Corrected,
}

/// `Cylinder.as`: an open tube (no caps) of radius 200 along z from −100 to 100, `num_faces`
/// quads of two triangles, colour 0x6666cc. Points `2i` and `2i + 1` are the near and far ends
/// of the `i`-th edge. The book uses 20 faces.
///
/// # Errors
/// [`MeshError::FaceCount`] below 3 faces, which cannot enclose anything, or above
/// [`MAX_CYLINDER_FACES`].
pub fn cylinder(num_faces: usize, winding: CylinderWinding) -> Result<Mesh, MeshError> {
    if !(3..=MAX_CYLINDER_FACES).contains(&num_faces) {
        return Err(MeshError::FaceCount { min: 3, max: MAX_CYLINDER_FACES, got: num_faces });
    }
    let mut pts = Vec::with_capacity(2 * num_faces);
    for i in 0..num_faces {
        let angle = std::f64::consts::PI * 2.0 / num_faces as f64 * i as f64;
        let (x, y) = (angle.cos() * 200.0, angle.sin() * 200.0);
        pts.push(Point3D::new(x, y, -100.0));
        pts.push(Point3D::new(x, y, 100.0));
    }
    let mut tris = Vec::with_capacity(2 * num_faces);
    for f in 0..num_faces {
        let i = 2 * f;
        // The last face closes the tube onto points 0 and 1.
        let (n0, n1) = if f + 1 == num_faces { (0, 1) } else { (i + 2, i + 3) };
        match winding {
            CylinderWinding::Printed => {
                tris.push([i, n1, i + 1]);
                tris.push([i, n0, n1]);
            }
            CylinderWinding::Corrected => {
                tris.push([i, i + 1, n1]);
                tris.push([i, n1, n0]);
            }
        }
    }
    Ok(mesh(pts, &tris, |_| 0x6666cc))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;
    use crate::three::{Light, RenderOptions, Vec3, adjust_color};
    use std::f64::consts::{FRAC_PI_2, PI};

    fn front_facing(m: &Mesh) -> Vec<usize> {
        (0..m.triangles.len()).filter(|&t| m.is_back_face(t) == Some(false)).collect()
    }

    fn validate(m: &Mesh) {
        Mesh::new(m.points.clone(), m.triangles.clone()).unwrap();
    }

    #[test]
    fn counts() {
        assert_eq!(square().len(), 4);
        assert_eq!(letter_e().len(), 12);
        for (m, p, t) in [
            (letter_a(), 11, 11),
            (cube(), 8, 12),
            (pyramid(), 5, 6),
            (extruded_a(ExtrudedAPalette::Faces), 22, 44),
            (cylinder(20, CylinderWinding::Printed).unwrap(), 40, 40),
            (cylinder(20, CylinderWinding::Corrected).unwrap(), 40, 40),
        ] {
            validate(&m);
            assert_eq!((m.points.len(), m.triangles.len()), (p, t));
            assert!(m.points.iter().all(|p| p.center == Vec3::new(0.0, 0.0, 200.0)));
        }
        assert!(square().iter().chain(&letter_e()).all(|p| p.z == 100.0 && p.center == Vec3::ZERO));
    }

    #[test]
    fn a_data() {
        let flat = letter_a();
        let ex = extruded_a(ExtrudedAPalette::Faces);
        for (k, &(x, y)) in A_XY.iter().enumerate() {
            assert_eq!((flat.points[k].x, flat.points[k].y, flat.points[k].z), (x, y, 100.0));
            assert_eq!((ex.points[k].x, ex.points[k].y, ex.points[k].z), (x, y, -50.0));
            assert_eq!(
                (ex.points[11 + k].x, ex.points[11 + k].y, ex.points[11 + k].z),
                (x, y, 50.0)
            );
        }
        assert_eq!(flat.triangles[6], Triangle::new(9, 5, 10, 0xffcccc));
        assert_eq!(ex.triangles[43], Triangle::new(8, 19, 21, 0xcccc66));
        assert_eq!(ex.triangles[11], Triangle::new(11, 19, 12, 0xcc6666));
        assert_eq!(ex.triangles[0].color, 0x6666cc);
        let printed = extruded_a(ExtrudedAPalette::PrintedListing);
        assert_eq!(
            (printed.triangles[30].color, printed.triangles[31].color),
            (0xcccccc, 0xc00000)
        );
        assert!(
            extruded_a(ExtrudedAPalette::default()).triangles.iter().all(|t| t.color == 0xcccccc)
        );
    }

    #[test]
    fn cube_and_pyramid_data() {
        let c = cube();
        assert_eq!((c.points[2].x, c.points[2].y, c.points[2].z), (100.0, 100.0, -100.0));
        assert_eq!((c.points[6].x, c.points[6].y, c.points[6].z), (100.0, 100.0, 100.0));
        assert_eq!(c.triangles[2], Triangle::new(0, 5, 1, 0x66cc66));
        assert_eq!(c.triangles[11], Triangle::new(4, 3, 7, 0xcccc66));
        let p = pyramid();
        assert_eq!((p.points[0].y, p.points[3].x, p.points[3].z), (-200.0, -200.0, 200.0));
        assert_eq!(p.triangles[5], Triangle::new(1, 4, 3, 0xcc66cc));
        assert_eq!(p.triangles[3], Triangle::new(0, 4, 1, 0x66cccc));
    }

    #[test]
    fn cylinder_data() {
        let c = cylinder(20, CylinderWinding::Printed).unwrap();
        let xyz = |i: usize| (c.points[i].x, c.points[i].y, c.points[i].z);
        assert_eq!(xyz(0), (200.0, 0.0, -100.0));
        assert_eq!(xyz(1), (200.0, 0.0, 100.0));
        let p2 = xyz(2);
        assert!(
            (p2.0 - 190.2113032590307).abs() < 1e-12 && (p2.1 - 61.803398874989476).abs() < 1e-12
        );
        let p39 = xyz(39);
        assert!(
            (p39.0 - 190.2113032590307).abs() < 1e-12 && (p39.1 + 61.80339887498953).abs() < 1e-12
        );
        let idx = |t: usize| [c.triangles[t].a, c.triangles[t].b, c.triangles[t].c];
        assert_eq!(idx(0), [0, 3, 1]);
        assert_eq!(idx(1), [0, 2, 3]);
        assert_eq!(idx(38), [38, 1, 39]);
        assert_eq!(idx(39), [38, 0, 1]);
        assert_eq!(
            cylinder(2, CylinderWinding::Corrected),
            Err(MeshError::FaceCount { min: 3, max: MAX_CYLINDER_FACES, got: 2 })
        );
        assert!(cylinder(usize::MAX, CylinderWinding::Corrected).is_err());
        assert_eq!(cylinder(3, CylinderWinding::Printed).unwrap().triangles.len(), 6);
    }

    #[test]
    fn cube_screen_positions() {
        // vp (275, 200), centre (0, 0, 200).
        let mut c = cube();
        c.set_vanishing_point(275.0, 200.0);
        let expected = [
            (203.5714, 128.5714),
            (346.4286, 128.5714),
            (346.4286, 271.4286),
            (203.5714, 271.4286),
            (229.5455, 154.5455),
            (320.4545, 154.5455),
            (320.4545, 245.4545),
            (229.5455, 245.4545),
        ];
        for (p, (x, y)) in c.points.iter().zip(expected) {
            let s = p.screen().unwrap();
            assert!((s.x - x).abs() < 1e-4 && (s.y - y).abs() < 1e-4, "{s:?}");
        }
    }

    #[test]
    fn culling_at_rest() {
        let mut c = cube();
        c.set_vanishing_point(275.0, 200.0);
        assert_eq!(front_facing(&c), vec![0, 1]);
        c.rotate_y(PI);
        assert_eq!(c.is_back_face(0), Some(true));
        assert_eq!(c.is_back_face(4), Some(false));
        assert_eq!(front_facing(&pyramid()), vec![0]);
        assert_eq!(front_facing(&letter_a()).len(), 11);
        let ex = front_facing(&extruded_a(ExtrudedAPalette::Faces));
        let mut want: Vec<usize> = (0..=10).collect();
        want.extend([28, 29, 32, 33, 38, 39, 40, 41, 42, 43]);
        assert_eq!(ex, want);
        assert_eq!(ex.len(), 21);
        // The printed cylinder counts as all front at rest (seen from inside) and, turned side
        // on, culls its near half: it renders inside-out (the book's cylinder is wound clockwise).
        let mut printed = cylinder(20, CylinderWinding::Printed).unwrap();
        assert_eq!(front_facing(&printed).len(), 40);
        printed.rotate_y(FRAC_PI_2);
        let mut fixed = cylinder(20, CylinderWinding::Corrected).unwrap();
        assert!(front_facing(&fixed).is_empty(), "looking down the open tube from outside");
        fixed.rotate_y(FRAC_PI_2);
        let avg_z = |m: &Mesh, t: usize| {
            let [a, b, c] = m.corners(t).unwrap();
            (a.z + b.z + c.z) / 3.0
        };
        for t in 0..40 {
            // Faces close to the silhouette flip where the eye's tangent touches the tube, not at
            // z = 0, so compare only the clearly near and clearly far ones.
            let near = avg_z(&printed, t) < -100.0;
            let far = avg_z(&printed, t) > 0.0;
            if near {
                assert_eq!(printed.is_back_face(t), Some(true), "printed near {t}");
                assert_eq!(fixed.is_back_face(t), Some(false), "fixed near {t}");
            }
            if far {
                assert_eq!(printed.is_back_face(t), Some(false), "printed far {t}");
                assert_eq!(fixed.is_back_face(t), Some(true), "fixed far {t}");
            }
        }
    }

    #[test]
    fn depths_and_sort() {
        // ExtrudedA at rest: 0–10 depth −50, 11–21 50, sides −50; descending
        // sort puts 11–21 first.
        let ex = extruded_a(ExtrudedAPalette::Faces);
        for t in 0..44 {
            let want = if (11..22).contains(&t) { 50.0 } else { -50.0 };
            assert_eq!(ex.depth(t), Some(want));
        }
        let faces = ex.render(None, RenderOptions { cull_back_faces: false, depth_sort: true });
        let order: Vec<usize> = faces.iter().map(|f| f.triangle).collect();
        let mut want: Vec<usize> = (11..22).collect();
        want.extend((0..11).chain(22..44));
        assert_eq!(order, want, "stable: ties keep triangle order");
    }

    #[test]
    fn cube_normals_and_light() {
        let c = cube();
        assert_eq!(c.normal(0), Some(Vec3::new(0.0, 0.0, 40000.0)));
        let light = Light::default();
        let lit = 0.6959132760153036;
        let dark = 0.3040867239846964;
        let want = [
            (lit, 0x46468d),
            (lit, 0x468d46),
            (dark, 0x3e1f1f),
            (dark, 0x3e1f3e),
            (dark, 0x1f3e3e),
            (lit, 0x8d8d46),
        ];
        for (face, (f, color)) in want.into_iter().enumerate() {
            for t in [2 * face, 2 * face + 1] {
                let got = c.light_factor(t, &light).unwrap();
                assert!((got - f).abs() < 1e-12, "triangle {t}: {got}");
                assert_eq!(adjust_color(c.triangles[t].color, got), color, "triangle {t}");
            }
        }
        let half = Light::new(-100.0, -100.0, -100.0, 0.5);
        let f = c.light_factor(0, &half).unwrap();
        assert!((f - 0.3479566380076518).abs() < 1e-12);
        assert_eq!(adjust_color(0x6666cc, f), 0x232346);
        // Antiparallel light toward the viewer leaves the front face's colour unchanged.
        let front = Light::new(0.0, 0.0, -100.0, 1.0);
        assert_eq!(adjust_color(0x6666cc, c.light_factor(0, &front).unwrap()), 0x6666cc);
    }

    #[test]
    fn lit_extruded_a_draw_list() {
        // The final ExtrudedA: culled, depth sorted, shaded, drawn at rest.
        let mut ex = extruded_a(ExtrudedAPalette::Uniform);
        ex.set_vanishing_point(275.0, 200.0);
        let faces = ex.render(Some(&Light::default()), RenderOptions::default());
        assert_eq!(faces.len(), 21);
        assert!(faces.windows(2).all(|w| w[0].depth >= w[1].depth));
        for f in &faces {
            let factor = f.light_factor.unwrap();
            assert_eq!(f.color, adjust_color(0xcccccc, factor));
            let s = ex.corners(f.triangle).unwrap()[0].screen().unwrap();
            assert_eq!(f.points[0], s);
        }
        // Front faces of the A point at the viewer: factor acos(−1/√3)/π like the cube's.
        let f0 = faces.iter().find(|f| f.triangle == 0).unwrap();
        assert_eq!(f0.color, 0x8d8d8d);
        // Unlit, unsorted, unculled: chapter 16 order and colours.
        let all = ex.render(None, RenderOptions { cull_back_faces: false, depth_sort: false });
        assert_eq!(all.len(), 44);
        assert!(all.iter().enumerate().all(|(i, f)| f.triangle == i && f.light_factor.is_none()));
        assert!(all.iter().all(|f| f.points.iter().all(|p| *p != Point::ZERO)));
    }

    #[test]
    fn spinning_e_needs_its_centre() {
        // Tipped about x, the bare E swings a corner behind the eye.
        let mut e = letter_e();
        e.iter_mut().for_each(|p| p.rotate_x(1.95));
        assert!(e.iter().any(|p| p.screen().is_none()));
        let mut fixed = letter_e();
        fixed.iter_mut().for_each(|p| {
            p.set_center(0.0, 0.0, MODEL_CENTER_Z);
            p.rotate_x(1.95);
        });
        assert!(fixed.iter().all(|p| p.screen().is_some()));
    }
}
