//! The book's helper classes shared by the demos: what each draws and how it behaves.

use kinetica_core::Stage;
use kinetica_core::events::Keyboard;
use kinetica_core::geom::Point;
use kinetica_core::stage::StageInput;
use kinetica_core::three::Vec3;
use kinetica_demos::helpers::{
    Ball3D, BoxShape, PICTURE_PATH, key_axis, parent_box, picture, tree,
};

fn stage() -> Stage<()> {
    let mut s = Stage::new(550.0, 400.0);
    s.set_pixel_snap(kinetica_core::display::PixelSnap::Exact);
    s
}

#[test]
fn parent_box_and_box_are_centred_on_their_registration_point() {
    let mut s = stage();
    let id = parent_box(&mut s, 60.0, 60.0).unwrap();
    // Chapter 4: drawRect(−50, −50, 100, 100) at (60, 60) covers [10, 110]² (plus the 1 px line).
    let b = s.get_bounds(id, s.root()).unwrap();
    assert!((b.x - 9.5).abs() < 1e-9 && (b.width - 101.0).abs() < 1e-9, "{b:?}");
    let boxed = BoxShape::new(&mut s, 50.0, 30.0, 0xFF0000).unwrap();
    let size = (s.width(boxed.id).unwrap(), s.height(boxed.id).unwrap());
    assert_eq!(size, (50.0, 30.0), "fill only: height == h");
    let b = s.get_bounds(boxed.id, boxed.id).unwrap();
    assert_eq!((b.x, b.y), (-25.0, -15.0));
}

#[test]
fn ball3d_projects_and_hides_behind_the_viewer() {
    let mut s = stage();
    let mut ball = Ball3D::new(&mut s, 15.0, 0xFF0000, false).unwrap();
    ball.pos = Vec3::new(100.0, -50.0, 250.0);
    let vp = Point::new(275.0, 200.0);
    // fl 250: scale = 250 / (250 + 250) = 0.5.
    assert_eq!(ball.project(&mut s, 250.0, vp).unwrap(), 0.5);
    let o = s.get(ball.id).unwrap();
    assert_eq!((o.x(), o.y(), o.scale_x(), o.visible()), (325.0, 175.0, 0.5, true));
    ball.pos.z = -250.0;
    assert_eq!(ball.project(&mut s, 250.0, vp).unwrap(), 0.0);
    assert!(!s.get(ball.id).unwrap().visible());
}

#[test]
fn trees_are_140_to_160_px_tall_with_two_branches() {
    let mut s = stage();
    s.set_seed(3);
    for _ in 0..20 {
        let t = tree(&mut s).unwrap();
        let b = s.get_bounds(t, t).unwrap();
        assert!(b.y <= -140.0 && b.y >= -160.5, "{b:?}");
        assert!(b.x >= -41.0 && b.x + b.width <= 41.0);
    }
}

#[test]
fn key_axis_reads_the_keys_the_stage_holds() {
    let mut s = stage();
    let axis = |s: &Stage<()>| key_axis(s, Keyboard::LEFT, Keyboard::RIGHT, 2.0);
    assert_eq!(axis(&s), 0.0);
    s.queue_input(StageInput::KeyDown { key_code: Keyboard::LEFT, char_code: 0 });
    s.advance_frame(&mut ());
    assert_eq!(axis(&s), -2.0);
    s.queue_input(StageInput::KeyDown { key_code: Keyboard::RIGHT, char_code: 0 });
    s.advance_frame(&mut ());
    assert_eq!(axis(&s), 0.0, "both held cancel");
    s.queue_input(StageInput::KeyUp { key_code: Keyboard::LEFT, char_code: 0 });
    s.advance_frame(&mut ());
    assert_eq!(axis(&s), 2.0);
}

#[test]
fn the_bundled_picture_loads_embedded_and_from_disk() {
    let mut s = stage();
    let id = picture(&mut s).unwrap();
    assert_eq!((s.width(id).unwrap(), s.height(id).unwrap()), (320.0, 240.0));
    let from_disk = kinetica_render::assets::load_image(PICTURE_PATH).unwrap();
    assert_eq!((from_disk.width(), from_disk.height()), (320, 240));
}
