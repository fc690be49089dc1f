//! The classic Bunnymark at 800×600: sprites with a velocity and gravity bouncing off the
//! walls and the floor, updated and drawn every frame, through Kinetica (display list, render
//! list, CPU or GPU backend) and through a hand-written tiny-skia loop as the baseline.

use kinetica_core::bitmap::BitmapData;
use kinetica_core::display::BitmapRef;
use kinetica_core::graphics::{GradientOptions, GradientType};
use kinetica_core::stage::Pcg32;
use kinetica_core::{Matrix, ObjectId, Rectangle, Stage};
use kinetica_render::Renderer;
use tiny_skia::{
    Color, FillRule, GradientStop, Paint, Path, PathBuilder, Pixmap, PixmapPaint, Point,
    RadialGradient, SpreadMode, Transform,
};

/// Stage width in pixels.
pub const WIDTH: f64 = 800.0;
/// Stage height in pixels.
pub const HEIGHT: f64 = 600.0;
/// Downward acceleration in pixels per frame², as in the classic benchmark.
pub const GRAVITY: f64 = 0.75;
/// Sprite box width: the classic bunny image is 26 × 37 pixels.
pub const SPRITE_W: f64 = 26.0;
/// Sprite box height.
pub const SPRITE_H: f64 = 37.0;

/// What each sprite shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// A `Bitmap` sharing one 26 × 37 BitmapData.
    Bitmap,
    /// A `Shape` whose Graphics holds one solid circle.
    Circle,
    /// A `Shape` whose Graphics holds a five-pointed star with a radial gradient fill.
    Star,
}

impl Mode {
    /// The three modes, in report order.
    pub const ALL: [Mode; 3] = [Mode::Bitmap, Mode::Circle, Mode::Star];

    /// Short name used in bench ids and in the report.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Bitmap => "bitmap",
            Mode::Circle => "circle",
            Mode::Star => "gradient_star",
        }
    }
}

/// One sprite's position and velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Horizontal speed, pixels per frame.
    pub vx: f64,
    /// Vertical speed, pixels per frame.
    pub vy: f64,
}

impl Motion {
    /// A sprite at the top-left corner with the classic random start speed.
    pub fn spawn(rng: &mut Pcg32) -> Motion {
        Motion { x: 0.0, y: 0.0, vx: rng.next_f64() * 10.0, vy: rng.next_f64() * 10.0 - 5.0 }
    }

    /// One frame: move, fall, bounce off the side walls, bounce (losing 15 %) off the floor
    /// with a random extra jump half of the time, stop at the ceiling.
    pub fn step(&mut self, rng: &mut Pcg32) {
        let (max_x, max_y) = (WIDTH - SPRITE_W, HEIGHT - SPRITE_H);
        self.x += self.vx;
        self.y += self.vy;
        self.vy += GRAVITY;
        if self.x > max_x {
            self.vx = -self.vx;
            self.x = max_x;
        } else if self.x < 0.0 {
            self.vx = -self.vx;
            self.x = 0.0;
        }
        if self.y > max_y {
            self.vy *= -0.85;
            self.y = max_y;
            if rng.next_f64() > 0.5 {
                self.vy -= rng.next_f64() * 6.0;
            }
        } else if self.y < 0.0 {
            self.vy = 0.0;
            self.y = 0.0;
        }
    }
}

fn spawn_all(n: usize, rng: &mut Pcg32) -> Vec<Motion> {
    (0..n).map(|_| Motion::spawn(rng)).collect()
}

/// The bunny picture: a light body with darker ears, transparent around them.
pub fn bunny_bitmap() -> BitmapData {
    let mut b = BitmapData::new(SPRITE_W as u32, SPRITE_H as u32, true, 0)
        .expect("26 × 37 is a valid bitmap size");
    b.fill_rect(Rectangle::new(3.0, 13.0, 20.0, 24.0), 0xFFF0F0F0);
    b.fill_rect(Rectangle::new(5.0, 0.0, 5.0, 14.0), 0xFFE0A0B0);
    b.fill_rect(Rectangle::new(16.0, 0.0, 5.0, 14.0), 0xFFE0A0B0);
    b.fill_rect(Rectangle::new(8.0, 18.0, 3.0, 3.0), 0xFF202020);
    b.fill_rect(Rectangle::new(15.0, 18.0, 3.0, 3.0), 0xFF202020);
    b
}

/// Star outline centred in the sprite box: 5 points, outer radius 16, inner radius 7.
pub fn star_points() -> Vec<(f64, f64)> {
    let (cx, cy) = (SPRITE_W / 2.0, SPRITE_H / 2.0);
    (0..10)
        .map(|i| {
            let r = if i % 2 == 0 { 16.0 } else { 7.0 };
            let a = -std::f64::consts::FRAC_PI_2 + i as f64 * std::f64::consts::PI / 5.0;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

const CIRCLE_COLOR: u32 = 0x3366FF;
const STAR_INNER: u32 = 0xFFFF66;
const STAR_OUTER: u32 = 0xFF3300;

/// Bunnymark through Kinetica: the sprites live on a [`Stage`]; the program keeps their
/// velocities in a `Vec` beside their ids, as a Rust program would keep them in its state.
pub struct KineticaBunnies {
    stage: Stage,
    ids: Vec<ObjectId>,
    motion: Vec<Motion>,
    rng: Pcg32,
    /// The 800×600 frame every render draws into, reused so a CPU frame allocates nothing.
    frame: Pixmap,
}

impl KineticaBunnies {
    /// `n` sprites of `mode` at the top-left corner of an 800×600 stage.
    pub fn new(mode: Mode, n: usize) -> KineticaBunnies {
        let mut stage: Stage = Stage::new(WIDTH, HEIGHT);
        let root = stage.root();
        let mut rng = Pcg32::new(0xB0AA);
        let motion = spawn_all(n, &mut rng);
        let bitmap = bunny_bitmap();
        let (bw, bh) = (bitmap.width(), bitmap.height());
        let key = stage.bitmaps_mut().insert(bitmap);
        let star = star_points();
        let mut ids = Vec::with_capacity(n);
        for _ in 0..n {
            let id = match mode {
                Mode::Bitmap => stage.display_mut().create_bitmap(BitmapRef::new(key, bw, bh)),
                Mode::Circle => {
                    let s = stage.create_sprite();
                    let g = stage.get_mut(s).expect("just made").graphics_mut();
                    g.begin_fill(CIRCLE_COLOR, 1.0);
                    g.draw_circle(SPRITE_W / 2.0, SPRITE_H / 2.0, 12.0);
                    g.end_fill();
                    s
                }
                Mode::Star => {
                    let s = stage.create_sprite();
                    let g = stage.get_mut(s).expect("just made").graphics_mut();
                    let (cx, cy) = (SPRITE_W / 2.0, SPRITE_H / 2.0);
                    g.begin_gradient_fill(
                        GradientType::Radial,
                        &[STAR_INNER, STAR_OUTER],
                        &[1.0, 1.0],
                        &[0.0, 255.0],
                        &GradientOptions::with_matrix(Matrix::gradient_box(
                            32.0,
                            32.0,
                            0.0,
                            cx - 16.0,
                            cy - 16.0,
                        )),
                    );
                    g.move_to(star[0].0, star[0].1);
                    for &(x, y) in &star[1..] {
                        g.line_to(x, y);
                    }
                    g.line_to(star[0].0, star[0].1);
                    g.end_fill();
                    s
                }
            };
            stage.add_child(root, id).expect("root is a container");
            ids.push(id);
        }
        let frame = Pixmap::new(WIDTH as u32, HEIGHT as u32).expect("800×600 is valid");
        KineticaBunnies { stage, ids, motion, rng, frame }
    }

    /// Number of sprites.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// Whether there are no sprites.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// The update half of a frame: step every sprite and move its display object.
    pub fn update(&mut self) {
        for (&id, m) in self.ids.iter().zip(self.motion.iter_mut()) {
            m.step(&mut self.rng);
            if let Ok(o) = self.stage.get_mut(id) {
                o.set_position(m.x, m.y);
            }
        }
    }

    /// The stage, to build a render list from.
    pub fn stage(&self) -> &Stage {
        &self.stage
    }

    /// The render half of a frame: the stage's render list drawn into the reused frame
    /// pixmap (the GPU backend reads its frame back into it, as a headless frame must).
    ///
    /// # Errors
    /// The renderer's error, as text.
    pub fn draw(&mut self, renderer: &mut Renderer) -> Result<(), String> {
        let list = self.stage.render_list();
        renderer.render_into(&list, &mut self.frame).map_err(|e| e.to_string())
    }
}

/// One whole Kinetica frame: update then render.
///
/// # Errors
/// The backend's error.
pub fn kinetica_frame(b: &mut KineticaBunnies, renderer: &mut Renderer) -> Result<(), String> {
    b.update();
    b.draw(renderer)
}

enum Sprite {
    Bitmap(Pixmap),
    Shape(Path, Paint<'static>),
}

/// The baseline: the same motion in a plain `Vec`, drawn by calling tiny-skia directly with
/// one prebuilt sprite (a pixmap blitted at whole pixels, or one path and paint translated
/// per sprite) — what a hand-written renderer that knows every sprite is alike would do.
pub struct DirectBunnies {
    motion: Vec<Motion>,
    rng: Pcg32,
    sprite: Sprite,
    pixmap: Pixmap,
}

fn rgb(c: u32) -> Color {
    Color::from_rgba8((c >> 16) as u8, (c >> 8) as u8, c as u8, 255)
}

impl DirectBunnies {
    /// `n` sprites of `mode`, with the same start as [`KineticaBunnies::new`].
    pub fn new(mode: Mode, n: usize) -> DirectBunnies {
        let mut rng = Pcg32::new(0xB0AA);
        let motion = spawn_all(n, &mut rng);
        let (cx, cy) = (SPRITE_W as f32 / 2.0, SPRITE_H as f32 / 2.0);
        let sprite = match mode {
            Mode::Bitmap => {
                let b = bunny_bitmap();
                let mut p = Pixmap::new(b.width(), b.height()).expect("valid size");
                for (dst, &argb) in p.pixels_mut().iter_mut().zip(b.pixels()) {
                    let c = tiny_skia::ColorU8::from_rgba(
                        (argb >> 16) as u8,
                        (argb >> 8) as u8,
                        argb as u8,
                        (argb >> 24) as u8,
                    );
                    *dst = c.premultiply();
                }
                Sprite::Bitmap(p)
            }
            Mode::Circle => {
                let path = PathBuilder::from_circle(cx, cy, 12.0).expect("valid circle");
                let mut paint = Paint::default();
                paint.set_color(rgb(CIRCLE_COLOR));
                Sprite::Shape(path, paint)
            }
            Mode::Star => {
                let pts = star_points();
                let mut pb = PathBuilder::new();
                pb.move_to(pts[0].0 as f32, pts[0].1 as f32);
                for &(x, y) in &pts[1..] {
                    pb.line_to(x as f32, y as f32);
                }
                pb.close();
                let path = pb.finish().expect("valid star");
                let c = Point::from_xy(cx, cy);
                let shader = RadialGradient::new(
                    c,
                    0.0,
                    c,
                    16.0,
                    vec![
                        GradientStop::new(0.0, rgb(STAR_INNER)),
                        GradientStop::new(1.0, rgb(STAR_OUTER)),
                    ],
                    SpreadMode::Pad,
                    Transform::identity(),
                )
                .expect("valid gradient");
                Sprite::Shape(path, Paint { shader, ..Paint::default() })
            }
        };
        let pixmap = Pixmap::new(WIDTH as u32, HEIGHT as u32).expect("800×600 is valid");
        DirectBunnies { motion, rng, sprite, pixmap }
    }

    /// One whole frame: update then draw.
    pub fn frame(&mut self) {
        for m in &mut self.motion {
            m.step(&mut self.rng);
        }
        self.pixmap.fill(Color::WHITE);
        for m in &self.motion {
            match &self.sprite {
                Sprite::Bitmap(p) => self.pixmap.draw_pixmap(
                    m.x as i32,
                    m.y as i32,
                    p.as_ref(),
                    &PixmapPaint::default(),
                    Transform::identity(),
                    None,
                ),
                Sprite::Shape(path, paint) => self.pixmap.fill_path(
                    path,
                    paint,
                    FillRule::Winding,
                    Transform::from_translate(m.x as f32, m.y as f32),
                    None,
                ),
            }
        }
    }
}

/// Premultiplied RGBA8 source-over of one pixel: `dst = src + dst · (1 − src alpha)`, each
/// channel rounded to nearest (the exact `x / 255` rounding, by the add-and-shift identity).
#[inline]
pub fn blend_over(dst: &mut [u8; 4], src: [u8; 4]) {
    let inv = 255 - u32::from(src[3]);
    for (d, s) in dst.iter_mut().zip(src) {
        let t = u32::from(*d) * inv + 128;
        *d = s.saturating_add(((t + (t >> 8)) >> 8) as u8);
    }
}

/// The floor under every Bunnymark frame: the same motion in a plain `Vec`, then the
/// 26 × 37 sprite, rasterised once, blended at whole pixels into an 800 × 600 premultiplied
/// RGBA buffer by a plain Rust loop (no tiny-skia, no display list, no transform). Nothing
/// that draws each sprite can do less per frame, so it is the baseline Kinetica's frames are
/// reported as a multiple of.
pub struct FloorBunnies {
    motion: Vec<Motion>,
    rng: Pcg32,
    /// The sprite's premultiplied pixels, row by row.
    sprite: Vec<[u8; 4]>,
    sprite_w: usize,
    sprite_h: usize,
    buffer: Vec<[u8; 4]>,
}

impl FloorBunnies {
    /// `n` sprites of `mode`, with the same start as [`KineticaBunnies::new`]. The sprite
    /// picture is the one [`DirectBunnies`] draws, rasterised once into a 26 × 37 image.
    pub fn new(mode: Mode, n: usize) -> FloorBunnies {
        let mut rng = Pcg32::new(0xB0AA);
        let motion = spawn_all(n, &mut rng);
        let (w, h) = (SPRITE_W as u32, SPRITE_H as u32);
        let mut image = Pixmap::new(w, h).expect("26 × 37 is valid");
        match DirectBunnies::new(mode, 0).sprite {
            Sprite::Bitmap(p) => image = p,
            Sprite::Shape(path, paint) => {
                image.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), None)
            }
        }
        let sprite =
            image.pixels().iter().map(|p| [p.red(), p.green(), p.blue(), p.alpha()]).collect();
        FloorBunnies {
            motion,
            rng,
            sprite,
            sprite_w: image.width() as usize,
            sprite_h: image.height() as usize,
            buffer: vec![[0; 4]; WIDTH as usize * HEIGHT as usize],
        }
    }

    /// One whole frame: update, clear to white, blend every sprite.
    pub fn frame(&mut self) {
        for m in &mut self.motion {
            m.step(&mut self.rng);
        }
        self.buffer.fill([255; 4]);
        let (bw, bh) = (WIDTH as usize, HEIGHT as usize);
        for m in &self.motion {
            // Whole pixels, as the direct baseline blits bitmaps; clipped to the buffer.
            let (x0, y0) = (m.x as usize, m.y as usize);
            let w = self.sprite_w.min(bw.saturating_sub(x0));
            for row in 0..self.sprite_h.min(bh.saturating_sub(y0)) {
                let src = &self.sprite[row * self.sprite_w..][..w];
                let dst = &mut self.buffer[(y0 + row) * bw + x0..][..w];
                for (d, &s) in dst.iter_mut().zip(src) {
                    // Opaque and clear pixels need no arithmetic: the least work, as a floor.
                    match s[3] {
                        0 => {}
                        255 => *d = s,
                        _ => blend_over(d, s),
                    }
                }
            }
        }
    }

    /// The frame buffer: 800 × 600 premultiplied RGBA pixels, row by row.
    pub fn buffer(&self) -> &[[u8; 4]] {
        &self.buffer
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sprites_stay_inside_the_stage_and_fall() {
        let mut rng = Pcg32::new(1);
        let mut m = Motion { x: 10.0, y: 0.0, vx: 3.0, vy: 0.0 };
        m.step(&mut rng);
        assert_eq!((m.x, m.y, m.vy), (13.0, 0.0, GRAVITY));
        for _ in 0..10_000 {
            m.step(&mut rng);
            assert!((0.0..=WIDTH - SPRITE_W).contains(&m.x));
            assert!((0.0..=HEIGHT - SPRITE_H).contains(&m.y));
        }
    }

    #[test]
    fn floor_bounce_loses_energy() {
        let mut rng = Pcg32::new(2);
        let mut m = Motion { x: 0.0, y: HEIGHT - SPRITE_H - 1.0, vx: 0.0, vy: 10.0 };
        m.step(&mut rng);
        assert_eq!(m.y, HEIGHT - SPRITE_H);
        assert!(m.vy <= -(10.0 + GRAVITY) * 0.85 + 1e-9, "bounced up, maybe with a jump");
        assert!(m.vy >= -(10.0 + GRAVITY) * 0.85 - 6.0);
    }

    #[test]
    fn kinetica_and_direct_scenes_move_alike() {
        for mode in Mode::ALL {
            let mut k = KineticaBunnies::new(mode, 50);
            let mut d = DirectBunnies::new(mode, 50);
            k.update();
            for m in &mut d.motion {
                m.step(&mut d.rng);
            }
            assert_eq!(k.motion, d.motion);
            assert_eq!(k.len(), 50);
            let mut cpu = Renderer::cpu();
            assert!(kinetica_frame(&mut k, &mut cpu).is_ok());
        }
    }

    #[test]
    fn ten_thousand_sprites_go_out_in_at_most_two_draws_on_the_gpu() {
        let Some(gpu) = kinetica_test_support::gpu_or_skip("Bunnymark batching") else {
            return;
        };
        let mut r: Renderer = gpu.into();
        for mode in Mode::ALL {
            let mut b = KineticaBunnies::new(mode, 10_000);
            kinetica_frame(&mut b, &mut r).unwrap();
            kinetica_frame(&mut b, &mut r).unwrap();
            let stats = r.last_frame_stats().expect("the GPU backend counts");
            assert_eq!(stats.records, 10_000, "{}", mode.name());
            assert!(stats.draw_calls <= 2, "{}: {stats:?}", mode.name());
            // A moving frame writes only the records (40 rows of 256, in runs) and the
            // globals: meshes, batches, ramps and the bitmap stay where they are.
            let rows = 10_000_usize.div_ceil(256) * 256 * 24 * 4;
            assert!(stats.upload_bytes <= rows + 16, "{}: {stats:?}", mode.name());
            assert!(stats.uploads <= 4, "{}: {stats:?}", mode.name());
        }
    }

    #[test]
    fn blend_over_is_premultiplied_source_over() {
        let mut d = [200, 100, 50, 255];
        blend_over(&mut d, [0, 0, 0, 0]);
        assert_eq!(d, [200, 100, 50, 255], "transparent leaves the pixel");
        blend_over(&mut d, [10, 20, 30, 255]);
        assert_eq!(d, [10, 20, 30, 255], "opaque replaces it");
        let mut d = [255, 255, 255, 255];
        blend_over(&mut d, [64, 0, 0, 128]);
        // 64 + 255·127/255 = 191; alpha 128 + 127 = 255.
        assert_eq!(d, [191, 127, 127, 255]);
        for v in 0..=255u32 {
            let mut d = [v as u8; 4];
            blend_over(&mut d, [0, 0, 0, 100]);
            assert_eq!(u32::from(d[0]), (v * 155 + 127) / 255, "exact rounding at {v}");
        }
    }

    #[test]
    fn floor_draws_what_direct_tiny_skia_draws() {
        for mode in Mode::ALL {
            let mut f = FloorBunnies::new(mode, 40);
            let mut d = DirectBunnies::new(mode, 40);
            f.frame();
            // The shape modes' baseline fills a path at a sub-pixel offset; compare its
            // motion there, and its pixels only where both blit whole-pixel images.
            d.frame();
            assert_eq!(f.motion, d.motion);
            if mode != Mode::Bitmap {
                continue;
            }
            let worst = f
                .buffer()
                .iter()
                .zip(d.pixmap.pixels())
                .map(|(a, b)| {
                    let b = [b.red(), b.green(), b.blue(), b.alpha()];
                    a.iter().zip(b).map(|(&x, y)| x.abs_diff(y)).max().unwrap_or(0)
                })
                .max()
                .unwrap_or(0);
            assert!(worst <= 1, "floor and tiny-skia differ by {worst} in a channel");
            assert!(f.buffer().iter().any(|p| *p != [255; 4]), "something was drawn");
        }
    }
}
