//! Chapters 16 and 17's demos against the book's numbers,
//! through their concrete state and the document's drawing. Frame n is the n-th
//! ENTER_FRAME, read after the handler. The mouse starts at the stage centre, (275, 200),
//! the vanishing point: no spin until it moves.

use kinetica_core::Stage;
use kinetica_core::events::Keyboard;
use kinetica_core::geom::Point;
use kinetica_core::graphics::{Fill, PathItem, PathSegment};
use kinetica_core::stage::StageInput;
use kinetica_core::three::models;
use kinetica_core::three::{Mesh, Point3D, RenderOptions, Triangle, Vec3, rotate_x, rotate_y};
use kinetica_demos::chapters::{ch16, ch17};
use kinetica_demos::{BookDemo, Overlay, Run, RunningDemo, Variant, start, start_variant};
use kinetica_render::CpuRenderer;
use std::f64::consts::{FRAC_PI_2, PI};

const VP: Point = Point::new(275.0, 200.0);
const FL: f64 = 250.0;

fn demo<D: BookDemo>() -> Run<D> {
    start::<D>(1).expect("demo starts")
}

fn variant<V: Variant>() -> Run<V::Base> {
    start_variant::<V>(1).expect("variant starts")
}

fn mouse<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) {
    p.stage.queue_input(StageInput::PointerMove { x, y });
}

fn key<D: BookDemo>(p: &mut Run<D>, key_code: u32) {
    p.stage.queue_input(StageInput::KeyDown { key_code, char_code: 0 });
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn near_pt(a: Point, b: Point, tol: f64) -> bool {
    near(a.x, b.x, tol) && near(a.y, b.y, tol)
}

fn near_v(a: Vec3, b: Vec3, tol: f64) -> bool {
    (a - b).length() <= tol
}

fn items<S>(stage: &Stage<S>) -> &[PathItem] {
    stage.get(stage.root()).unwrap().graphics().paths()
}

/// A contour's start and its straight segments' ends.
fn vertices(start: Point, segments: &[PathSegment]) -> (Point, Vec<Point>) {
    let ends = segments
        .iter()
        .map(|s| match *s {
            PathSegment::Line { to } => to,
            ref other => panic!("a straight line, got {other:?}"),
        })
        .collect();
    (start, ends)
}

/// The document's one hairline stroke: (start, vertices), checking it is black and 0 thick.
fn stroke<S>(stage: &Stage<S>) -> (Point, Vec<Point>) {
    let strokes: Vec<_> = items(stage)
        .iter()
        .filter_map(|i| match i {
            PathItem::Stroke(s) => Some(s),
            PathItem::Fill(_) => None,
        })
        .collect();
    let [s] = strokes[..] else { panic!("one stroke, got {}", strokes.len()) };
    assert_eq!((s.style.thickness, s.style.color), (0.0, 0x000000), "a black hairline");
    let [c] = &s.contours[..] else { panic!("one contour") };
    vertices(c.start, &c.segments)
}

/// The document's fills in paint order: (colour, alpha, first corner).
fn fills<S>(stage: &Stage<S>) -> Vec<(u32, f64, Point)> {
    items(stage)
        .iter()
        .filter_map(|i| match i {
            PathItem::Fill(f) => match f.fill {
                Fill::Solid { color, alpha } => Some((color, alpha, f.contours[0].start)),
                _ => panic!("solid fills only"),
            },
            PathItem::Stroke(_) => None,
        })
        .collect()
}

fn screen(p: &Point3D) -> Point {
    p.screen().expect("in front of the eye")
}

fn corners(mesh: &Mesh, t: usize) -> [usize; 3] {
    let Triangle { a, b, c, .. } = mesh.triangles[t];
    [a, b, c]
}

fn front_facing(mesh: &Mesh) -> Vec<usize> {
    (0..mesh.triangles.len()).filter(|&t| mesh.is_back_face(t) == Some(false)).collect()
}

fn pixels<D: BookDemo>(p: &Run<D>) -> Vec<u8> {
    CpuRenderer::new().render(&p.stage.render_list()).unwrap().into_raw()
}

#[test]
fn lines_3d1_projects_50_balls_and_draws_the_line_under_them() {
    for seed in 0..20 {
        let mut p = start::<ch16::Lines3D1>(seed).unwrap();
        assert_eq!(p.demo.balls.len(), 50);
        let at_start: Vec<Vec3> = p.demo.balls.iter().map(|b| b.pos).collect();
        for b in &p.demo.balls {
            assert_eq!(b.radius, 5.0);
            assert!([b.pos.x, b.pos.y, b.pos.z].iter().all(|v| (-100.0..100.0).contains(v)));
        }
        // the mouse on the vanishing point turns nothing.
        p.advance_frame();
        let root = p.stage.root();
        let mut at = Vec::new();
        for (b, start) in p.demo.balls.iter().zip(&at_start) {
            assert_eq!(b.pos, *start);
            // scale = fl / (fl + z), x = vpX + xpos·scale.
            let scale = FL / (FL + b.pos.z);
            let o = p.stage.get(b.id).unwrap();
            assert_eq!(p.stage.parent(b.id).unwrap(), Some(root));
            assert!(o.visible() && near(o.scale_x(), scale, 1e-12) && o.scale_y() == o.scale_x());
            let q = o.position();
            assert!(near_pt(q, VP + Point::new(b.pos.x, b.pos.y) * scale, 1e-9));
            at.push(q);
        }
        // The line through the balls' screen positions, on the document's graphics: beneath
        // its children, the balls.
        let (start, rest) = stroke(&p.stage);
        assert_eq!((start, rest.len()), (at[0], 49));
        assert_eq!(rest, at[1..]);
        assert_eq!(p.stage.render_list().items[0].object, root, "the line paints first");
    }
}

#[test]
fn lines_3d1_spins_by_the_mouse_and_hides_balls_behind_the_eye() {
    let mut p = demo::<ch16::Lines3D1>();
    // 100 px right of the vanishing point is angleY = 0.1 per frame;
    // rotateY(0.1) takes (0, 0, −100) to (9.983341664682815, 0, −99.50041652780259).
    p.demo.balls[0].pos = Vec3::new(0.0, 0.0, -100.0);
    let before: Vec<Vec3> = p.demo.balls.iter().map(|b| b.pos).collect();
    mouse(&mut p, 375.0, 200.0);
    p.advance_frame();
    let b0 = p.demo.balls[0].pos;
    assert!(near_v(b0, Vec3::new(9.983341664682815, 0.0, -99.50041652780259), 1e-12), "{b0:?}");
    // Every frame rotateX(angleX) then rotateY(angleY), cumulatively.
    mouse(&mut p, 375.0, 250.0);
    p.advance_frame();
    for (b, q) in p.demo.balls.iter().zip(&before).skip(1) {
        let want = rotate_y(rotate_x(rotate_y(*q, 0.1), 0.05), 0.1);
        assert!(near_v(b.pos, want, 1e-9));
    }
    // at z = −fl a ball is hidden and keeps its stale screen
    // position, which the line still runs through; at −249.999 it shows, 250 000× big.
    mouse(&mut p, 275.0, 200.0);
    p.advance_frame();
    let id = p.demo.balls[0].id;
    let stale = Point::new(p.stage.get(id).unwrap().x(), p.stage.get(id).unwrap().y());
    p.demo.balls[0].pos = Vec3::new(10.0, 10.0, -250.0);
    p.advance_frame();
    assert!(!p.stage.get(id).unwrap().visible());
    assert_eq!(stroke(&p.stage).0, stale);
    p.demo.balls[0].pos.z = -249.999;
    p.advance_frame();
    let o = p.stage.get(id).unwrap();
    assert!(o.visible() && near(o.scale_x(), 250.0 / 0.001, 1e-3));
    // The document's focal length reaches the projection (Ball3D has none of its own).
    p.demo.p.fl = 500.0;
    p.advance_frame();
    let b = p.demo.balls[5];
    assert!(near(p.stage.get(b.id).unwrap().scale_x(), 500.0 / (500.0 + b.pos.z), 1e-12));
}

#[test]
fn lines_3d2_is_lines_3d1_on_point3d_and_the_dotless_version_draws_only_lines() {
    let mut dots = demo::<ch16::Lines3D1>();
    let mut bare = variant::<ch16::Lines3D1NoDots>();
    let mut points = demo::<ch16::Lines3D2>();
    assert!(bare.demo.balls.iter().all(|b| b.radius == 0.0));
    assert_eq!(points.demo.points.len(), 50);
    for q in &points.demo.points {
        // the focal length 250, no centre; the vanishing point was set.
        assert_eq!((q.fl, q.center, q.vanishing_point), (250.0, Vec3::ZERO, VP));
        assert!([q.x, q.y, q.z].iter().all(|v| (-100.0..100.0).contains(v)));
    }
    let start: Vec<Vec3> = points.demo.points.iter().map(Point3D::position).collect();
    let mut reference = Vec::new();
    for n in 0..60 {
        let (x, y) = (275.0 + 4.0 * n as f64, 200.0 - 2.0 * n as f64);
        mouse(&mut dots, x, y);
        mouse(&mut bare, x, y);
        mouse(&mut points, x, y);
        dots.advance_frame();
        bare.advance_frame();
        points.advance_frame();
        reference.push((0.001 * (y - 200.0), 0.001 * (x - 275.0)));
        // Same seed, same draws, same arithmetic: the same line whichever way it is kept.
        let line = stroke(&points.stage);
        assert_eq!(stroke(&dots.stage), line, "frame {n}");
        assert_eq!(stroke(&bare.stage), line, "frame {n}");
        assert_eq!(line.1.len(), 49);
        let s: Vec<Point> = points.demo.points.iter().map(screen).collect();
        assert_eq!((line.0, &line.1[..]), (s[0], &s[1..]));
    }
    // Radius 0 balls draw nothing: the dotless version's pixels are Lines3D2's.
    assert!(pixels(&bare) == pixels(&points));
    assert!(pixels(&dots) != pixels(&points));
    // rotations keep each point's distance from the origin.
    for (q, s) in points.demo.points.iter().zip(&start) {
        let mut want = *s;
        for &(ax, ay) in &reference {
            want = rotate_y(rotate_x(want, ax), ay);
        }
        assert!(near(q.position().length(), s.length(), 1e-9));
        assert!(near_v(q.position(), want, 1e-9));
    }
}

#[test]
fn square_3d_draws_a_closed_outline_of_four_corners() {
    // four corners (±100, ±100, 100), no centre.
    let mut p = demo::<ch16::Square3D>();
    let want = [(-100.0, -100.0), (100.0, -100.0), (100.0, 100.0), (-100.0, 100.0)];
    assert_eq!(p.demo.points.len(), 4);
    for (q, (x, y)) in p.demo.points.iter().zip(want) {
        assert_eq!((q.x, q.y, q.z, q.center), (x, y, 100.0, Vec3::ZERO));
    }
    p.advance_frame();
    // At rest: scale 250 / 350 (scale = fl / (fl + z): z = 100 gives 0.7142857142857143).
    let k = 0.7142857142857143;
    let (start, rest) = stroke(&p.stage);
    assert!(near_pt(start, VP + Point::new(-100.0, -100.0) * k, 1e-9));
    assert_eq!(rest.len(), 4, "three sides and the closing lineTo");
    assert_eq!(rest[3], start);
    assert!(near_pt(rest[1], VP + Point::new(100.0, 100.0) * k, 1e-9));
    mouse(&mut p, 400.0, 100.0);
    p.run_frames(25);
    let (start, rest) = stroke(&p.stage);
    assert_eq!(rest[3], start, "still closed");
    assert_eq!(start, screen(&p.demo.points[0]));
}

#[test]
fn spinning_e_is_pushed_out_by_its_centre_and_inverts_without_it() {
    // twelve corners at z = 100, closed; setCenter(0, 0, 200).
    let mut p = demo::<ch16::SpinningE>();
    assert_eq!(p.demo.points.len(), 12);
    assert!(p.demo.points.iter().all(|q| q.z == 100.0));
    p.advance_frame();
    assert!(p.demo.points.iter().all(|q| q.center == Vec3::new(0.0, 0.0, 200.0)));
    let (start, rest) = stroke(&p.stage);
    // Corner 0 (−150, −250): scale 250 / (250 + 100 + 200).
    let k = 250.0 / 550.0;
    assert!(near_pt(start, VP + Point::new(-150.0, -250.0) * k, 1e-9));
    assert_eq!((rest.len(), rest[11]), (12, start));
    assert!(fills(&p.stage).is_empty(), "an outline only");
    // The corners reach ≈ 308 from the origin; pushed out 200 they never pass the
    // eye, bare they do and project mirrored.
    let extent = p.demo.points.iter().map(|q| q.position().length()).fold(0.0, f64::max);
    assert!(near(extent, (150.0f64 * 150.0 + 250.0 * 250.0 + 100.0 * 100.0).sqrt(), 1e-9));
    for (center_z, crosses) in [(200.0, false), (0.0, true)] {
        let mut p = demo::<ch16::SpinningE>();
        p.demo.p.center_z = center_z;
        mouse(&mut p, 275.0, 350.0);
        let mut behind = false;
        for _ in 0..80 {
            p.advance_frame();
            behind |= p.demo.points.iter().any(|q| !q.is_visible());
        }
        assert_eq!(behind, crosses, "centre z {center_z}");
    }
}

#[test]
fn filled_e_fills_pink_inside_its_outline() {
    // lineStyle(0); beginFill(0xffcccc); the closed E; endFill().
    let mut p = demo::<ch16::FilledE>();
    mouse(&mut p, 350.0, 260.0);
    p.run_frames(5);
    let f = fills(&p.stage);
    assert_eq!(f.len(), 1);
    assert_eq!((f[0].0, f[0].1, f[0].2), (0xffcccc, 1.0, screen(&p.demo.points[0])));
    let (start, rest) = stroke(&p.stage);
    assert_eq!((start, rest.len(), rest[11]), (f[0].2, 12, start));
    assert!(matches!(items(&p.stage)[0], PathItem::Fill(_)), "the outline on top");
    // The outline is SpinningE's for the same input.
    let mut e = demo::<ch16::SpinningE>();
    mouse(&mut e, 350.0, 260.0);
    e.run_frames(5);
    assert_eq!(stroke(&e.stage), (start, rest));
}

#[test]
fn triangles_fills_eleven_opaque_pink_triangles() {
    let mut p = demo::<ch16::Triangles>();
    let m = &p.demo.mesh;
    assert_eq!((m.points.len(), m.triangles.len()), (11, 11));
    let xy = [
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
    for (q, (x, y)) in m.points.iter().zip(xy) {
        assert_eq!((q.x, q.y, q.z), (x, y, 100.0));
        assert_eq!((q.center, q.vanishing_point), (Vec3::new(0.0, 0.0, 200.0), VP));
    }
    let tris = [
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
    for (t, want) in tris.iter().enumerate() {
        assert_eq!(corners(m, t), *want);
        assert_eq!(m.triangles[t].color, 0xffcccc);
    }
    // at rest all eleven face the viewer (wound clockwise).
    assert_eq!(front_facing(m).len(), 11);
    p.advance_frame();
    let f = fills(&p.stage);
    assert_eq!(f.len(), 11);
    for (t, (color, alpha, first)) in f.into_iter().enumerate() {
        assert_eq!((color, alpha), (0xffcccc, 1.0), "the first Triangle fills opaque");
        assert_eq!(first, screen(&p.demo.mesh.points[tris[t][0]]), "array order");
    }
    assert!(items(&p.stage).iter().all(|i| matches!(i, PathItem::Fill(_))), "no outline");
}

#[test]
fn cube_draws_twelve_glass_triangles_in_array_order() {
    let mut p = demo::<ch16::Cube>();
    let m = &p.demo.mesh;
    assert_eq!((m.points.len(), m.triangles.len()), (8, 12));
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
    let colors = [0x6666cc, 0x66cc66, 0xcc6666, 0xcc66cc, 0x66cccc, 0xcccc66];
    for (t, want) in tris.iter().enumerate() {
        assert_eq!(corners(m, t), *want);
        assert_eq!(m.triangles[t].color, colors[t / 2]);
    }
    for (i, q) in m.points.iter().enumerate() {
        let xy = [(-100.0, -100.0), (100.0, -100.0), (100.0, 100.0), (-100.0, 100.0)][i % 4];
        assert_eq!((q.x, q.y, q.z), (xy.0, xy.1, if i < 4 { -100.0 } else { 100.0 }));
    }
    // the corners' screen positions at rest.
    p.advance_frame();
    let want = [
        (203.5714, 128.5714),
        (346.4286, 128.5714),
        (346.4286, 271.4286),
        (203.5714, 271.4286),
        (229.5455, 154.5455),
        (320.4545, 154.5455),
        (320.4545, 245.4545),
        (229.5455, 245.4545),
    ];
    for (q, (x, y)) in p.demo.mesh.points.iter().zip(want) {
        assert!(near_pt(screen(q), Point::new(x, y), 1e-4));
    }
    // No culling: all twelve filled, in array order, half transparent (Triangle v2).
    let f = fills(&p.stage);
    assert_eq!(f.len(), 12);
    for (t, (color, alpha, first)) in f.into_iter().enumerate() {
        assert_eq!((color, alpha), (colors[t / 2], 0.5));
        assert_eq!(first, screen(&p.demo.mesh.points[tris[t][0]]));
    }
    // only the front's two triangles face the viewer at rest; turned half
    // round, the back's do.
    assert_eq!(front_facing(&p.demo.mesh), [0, 1]);
    let mut turned = p.demo.mesh.clone();
    turned.rotate_y(PI);
    assert_eq!((turned.is_back_face(0), turned.is_back_face(4)), (Some(true), Some(false)));
    // rotateY(π/2) takes corner (−100, −100, −100) to (100, −100, −100).
    let mut quarter = p.demo.mesh.clone();
    quarter.rotate_y(FRAC_PI_2);
    assert!(near_v(quarter.points[0].position(), Vec3::new(100.0, -100.0, -100.0), 1e-12));
    // 300 frames of spin keep every corner 173.2050808 from the centre.
    mouse(&mut p, 420.0, 120.0);
    p.run_frames(300);
    for q in &p.demo.mesh.points {
        assert!(near(q.position().length(), 173.2050808, 1e-7));
    }
    // Chapter 17's switches work on the cube too: culled at rest, two triangles remain.
    let mut solid = demo::<ch16::Cube>();
    solid.demo.p.cull = true;
    solid.advance_frame();
    assert_eq!(fills(&solid.stage).len(), 2);
}

#[test]
fn cube_move_points_offsets_the_points_and_keeps_the_other_axis() {
    // Offsets are assigned, not accumulated, and every KEY_DOWN adds both.
    let mut p = variant::<ch16::CubeMovePoints>();
    let start: Vec<Vec3> = p.demo.mesh.points.iter().map(Point3D::position).collect();
    let moved = |p: &Run<ch16::Cube>| p.demo.mesh.points[6].position() - start[6];
    key(&mut p, Keyboard::LEFT);
    p.advance_frame();
    assert_eq!(moved(&p), Vec3::new(-5.0, 0.0, 0.0));
    key(&mut p, Keyboard::UP);
    p.advance_frame();
    assert_eq!(moved(&p), Vec3::new(-10.0, -5.0, 0.0), "UP after LEFT moves (−5, −5)");
    key(&mut p, Keyboard::UP);
    key(&mut p, Keyboard::SPACE);
    p.advance_frame();
    assert_eq!(moved(&p), Vec3::new(-20.0, -15.0, 0.0), "any key repeats the last offsets");
    assert!(p.demo.mesh.points.iter().all(|q| q.center == Vec3::new(0.0, 0.0, 200.0)));
    // Moved points orbit the world origin as the cube turns; a moved centre does not.
    let mut orbit = variant::<ch16::CubeMovePoints>();
    let mut center = demo::<ch16::CubeMoveCenter>();
    for _ in 0..10 {
        key(&mut orbit, Keyboard::RIGHT);
        key(&mut center, Keyboard::RIGHT);
    }
    orbit.advance_frame();
    center.advance_frame();
    let centroid = |m: &Mesh| m.points.iter().fold(Vec3::ZERO, |a, q| a + q.position()) * 0.125;
    assert!(near_v(centroid(&orbit.demo.mesh), Vec3::new(50.0, 0.0, 0.0), 1e-9));
    mouse(&mut orbit, 375.0, 200.0);
    mouse(&mut center, 375.0, 200.0);
    orbit.run_frames(31);
    center.run_frames(31);
    let want = rotate_y(Vec3::new(50.0, 0.0, 0.0), 3.1);
    assert!(near_v(centroid(&orbit.demo.mesh), want, 1e-9), "swung to x ≈ −50");
    assert!(near_v(centroid(&center.demo.cube), Vec3::ZERO, 1e-9), "spins in place");
    assert_eq!(center.demo.cube.points[0].center, Vec3::new(50.0, 0.0, 200.0));
    // The plain Cube ignores the keys.
    let mut plain = demo::<ch16::Cube>();
    key(&mut plain, Keyboard::LEFT);
    plain.advance_frame();
    assert_eq!(plain.demo.mesh.points[6].position(), start[6]);
}

#[test]
fn pyramid_has_five_points_and_six_triangles() {
    let mut p = demo::<ch16::Pyramid>();
    let m = &p.demo.mesh;
    let pts = [
        (0.0, -200.0, 0.0),
        (200.0, 200.0, -200.0),
        (-200.0, 200.0, -200.0),
        (-200.0, 200.0, 200.0),
        (200.0, 200.0, 200.0),
    ];
    assert_eq!((m.points.len(), m.triangles.len()), (5, 6));
    for (q, (x, y, z)) in m.points.iter().zip(pts) {
        assert_eq!((q.x, q.y, q.z, q.center.z), (x, y, z, 200.0));
    }
    let tris = [
        ([0, 1, 2], 0x6666cc),
        ([0, 2, 3], 0x66cc66),
        ([0, 3, 4], 0xcc6666),
        ([0, 4, 1], 0x66cccc),
        ([1, 3, 2], 0xcc66cc),
        ([1, 4, 3], 0xcc66cc),
    ];
    for (t, (want, color)) in tris.iter().enumerate() {
        assert_eq!((corners(m, t), m.triangles[t].color), (*want, *color));
    }
    // at rest only triangle 0 faces the viewer.
    assert_eq!(front_facing(m), [0]);
    p.advance_frame();
    let f = fills(&p.stage);
    let colors: Vec<u32> = f.iter().map(|f| f.0).collect();
    assert_eq!(colors, tris.map(|t| t.1));
    assert!(f.iter().all(|f| f.1 == 0.5));
    // Its corners reach ≈ 346 from the centre, less than 200 + 250: never behind the eye.
    mouse(&mut p, 60.0, 390.0);
    for _ in 0..200 {
        p.advance_frame();
        assert!(p.demo.mesh.points.iter().all(Point3D::is_visible));
        assert_eq!(fills(&p.stage).len(), 6);
    }
}

#[test]
fn extruded_a_has_22_points_and_44_triangles() {
    let mut p = demo::<ch16::ExtrudedA>();
    let m = &p.demo.mesh;
    assert_eq!((m.points.len(), m.triangles.len()), (22, 44));
    for k in 0..11 {
        let (front, back) = (m.points[k], m.points[11 + k]);
        assert_eq!((front.z, back.z, back.x, back.y), (-50.0, 50.0, front.x, front.y));
    }
    let flat = models::letter_a();
    for t in 0..11 {
        assert_eq!(corners(m, t), corners(&flat, t), "0–10 are the flat A's");
    }
    for (t, want) in [(11, [11, 19, 12]), (21, [11, 21, 19]), (22, [0, 11, 1]), (43, [8, 19, 21])] {
        assert_eq!(corners(m, t), want);
    }
    for (t, tri) in m.triangles.iter().enumerate() {
        let color = match t {
            0..11 => 0x6666cc,
            11..22 => 0xcc6666,
            _ => 0xcccc66,
        };
        assert_eq!(tri.color, color, "triangle {t}");
    }
    // depths at rest, −50 but for the back's 50.
    for t in 0..44 {
        assert_eq!(m.depth(t), Some(if (11..22).contains(&t) { 50.0 } else { -50.0 }));
    }
    // 21 triangles face the viewer at rest.
    let mut want: Vec<usize> = (0..=10).collect();
    want.extend([28, 29, 32, 33, 38, 39, 40, 41, 42, 43]);
    assert_eq!(front_facing(m), want);
    // Chapter 16 draws all 44, in array order, at alpha 0.5.
    p.advance_frame();
    let f = fills(&p.stage);
    assert_eq!(f.len(), 44);
    for (t, (color, alpha, first)) in f.into_iter().enumerate() {
        assert_eq!((color, alpha), (p.demo.mesh.triangles[t].color, 0.5));
        assert_eq!(first, screen(&p.demo.mesh.points[corners(&p.demo.mesh, t)[0]]));
    }
}

/// The triangle indices the document drew, matched by first corner and colour to the draw
/// list `options` give on the same mesh.
fn drawn(p: &Run<ch16::ExtrudedA>, options: RenderOptions) -> Vec<usize> {
    let faces = p.demo.mesh.render(None, options);
    let f = fills(&p.stage);
    assert_eq!(f.len(), faces.len());
    for (face, (color, alpha, first)) in faces.iter().zip(f) {
        assert_eq!((face.color, face.points[0], alpha), (color, first, 1.0));
    }
    faces.iter().map(|f| f.triangle).collect()
}

#[test]
fn extruded_a_culling_fills_the_front_faces_in_array_order() {
    let cull_only = RenderOptions::new().with_cull_back_faces(true).with_depth_sort(false);
    let mut p = variant::<ch17::ExtrudedACulling>();
    p.advance_frame();
    // exactly 21 at rest, opaque, in their chapter 16 colours.
    let mut want: Vec<usize> = (0..=10).collect();
    want.extend([28, 29, 32, 33, 38, 39, 40, 41, 42, 43]);
    assert_eq!(drawn(&p, cull_only), want);
    // Turned, the order is still the array's, which is not farthest first (Fig 17-3).
    mouse(&mut p, 375.0, 300.0);
    p.run_frames(8);
    let order = drawn(&p, cull_only);
    assert!(order.windows(2).all(|w| w[0] < w[1]));
    let depths: Vec<f64> = order.iter().map(|&t| p.demo.mesh.depth(t).unwrap()).collect();
    assert!(depths.windows(2).any(|w| w[0] < w[1]), "a nearer face drawn before a farther one");
    for &t in &order {
        assert_eq!(p.demo.mesh.is_back_face(t), Some(false));
    }
}

#[test]
fn extruded_a_depth_sort_fills_farthest_first() {
    let mut p = variant::<ch17::ExtrudedADepthSort>();
    // unculled at rest the descending sort puts the back, 11–21, first;
    // ties keep array order.
    p.demo.p.cull = false;
    p.advance_frame();
    let mut want: Vec<usize> = (11..22).collect();
    want.extend((0..11).chain(22..44));
    assert_eq!(
        drawn(&p, RenderOptions::new().with_cull_back_faces(false).with_depth_sort(true)),
        want
    );
    p.demo.p.cull = true;
    mouse(&mut p, 375.0, 300.0);
    for _ in 0..40 {
        p.advance_frame();
        let order = drawn(&p, RenderOptions::default());
        let depths: Vec<f64> = order.iter().map(|&t| p.demo.mesh.depth(t).unwrap()).collect();
        assert!(depths.windows(2).all(|w| w[0] >= w[1]), "farthest (largest min z) first");
        let mut culled = order.clone();
        culled.sort_unstable();
        assert_eq!(culled, front_facing(&p.demo.mesh));
    }
}

#[test]
fn cylinder_generates_an_open_tube_of_20_faces() {
    let mut p = demo::<ch16::Cylinder>();
    let m = &p.demo.mesh;
    assert_eq!((m.points.len(), m.triangles.len()), (40, 40));
    let xyz = |i: usize| m.points[i].position();
    assert_eq!(xyz(0), Vec3::new(200.0, 0.0, -100.0));
    assert_eq!(xyz(1), Vec3::new(200.0, 0.0, 100.0));
    assert!(near_v(xyz(2), Vec3::new(190.2113032590307, 61.803398874989476, -100.0), 1e-12));
    assert!(near_v(xyz(39), Vec3::new(190.2113032590307, -61.80339887498953, 100.0), 1e-12));
    assert_eq!(corners(m, 0), [0, 3, 1]);
    assert_eq!(corners(m, 1), [0, 2, 3]);
    assert_eq!(corners(m, 38), [38, 1, 39]);
    assert_eq!(corners(m, 39), [38, 0, 1]);
    assert!(m.triangles.iter().all(|t| t.color == 0x6666cc));
    assert!(m.points.iter().all(|q| q.center == Vec3::new(0.0, 0.0, 200.0)));
    // wound as printed, seen from inside, all 40 count as front at
    // rest; turned side on, the near half is culled. Harmless here: nothing is culled.
    assert_eq!(front_facing(m).len(), 40);
    let mut side = m.clone();
    side.rotate_y(FRAC_PI_2);
    let near_half: Vec<usize> = (0..40)
        .filter(|&t| corners(&side, t).iter().map(|&i| side.points[i].z).sum::<f64>() < -300.0)
        .collect();
    assert!(near_half.len() >= 10, "{near_half:?}");
    assert!(near_half.iter().all(|&t| side.is_back_face(t) == Some(true)));
    mouse(&mut p, 375.0, 250.0);
    p.run_frames(3);
    let f = fills(&p.stage);
    assert_eq!(f.len(), 40);
    assert!(f.iter().all(|f| (f.0, f.1) == (0x6666cc, 0.5)));
    assert!(!items(&p.stage).iter().any(|i| matches!(i, PathItem::Stroke(_))));
    // The book's suggestion: a lineStyle in the Triangle outlines every triangle.
    p.demo.p.outline = true;
    p.advance_frame();
    let strokes = items(&p.stage).iter().filter(|i| matches!(i, PathItem::Stroke(_))).count();
    assert!(strokes > 0);
    // numFaces: 2 points and 2 triangles per face; a new count restarts the demo.
    p.run_frames(2);
    RunningDemo::set_param(&mut p, "faces", 7.0).unwrap();
    assert_eq!(RunningDemo::frame(&p), 0);
    let m = &p.demo.mesh;
    assert_eq!((m.points.len(), m.triangles.len()), (14, 14));
    assert_eq!((corners(m, 12), corners(m, 13)), ([12, 1, 13], [12, 0, 1]));
}

#[test]
fn extruded_a_lighting_shades_with_the_default_light() {
    // the front faces at rest get acos(−1/√3)/π = 0.6959…, so
    // 0xcccccc → 0x8d8d8d; at brightness 0.5 the factor halves: 0x464646.
    let mut p = demo::<ch17::ExtrudedALighting>();
    p.advance_frame();
    let f = fills(&p.stage);
    assert_eq!(f.len(), 21);
    let front = screen(&p.demo.model.points[0]);
    assert!(f.iter().any(|f| (f.0, f.1, f.2) == (0x8d8d8d, 1.0, front)));
    p.demo.p.brightness = 0.5;
    p.advance_frame();
    assert!(fills(&p.stage).iter().any(|f| (f.0, f.2) == (0x464646, front)));
}

#[test]
fn every_3d_demo_overlays_the_spin() {
    let mut p = demo::<ch16::Pyramid>();
    mouse(&mut p, 300.0, 260.0);
    p.advance_frame();
    let o = ch16::Pyramid::overlays(&p.demo, &p.stage);
    assert_eq!(
        o,
        [Overlay::Segment { from: VP, to: Point::new(300.0, 260.0) }, Overlay::Marker { at: VP }]
    );
}
