//! The book's helper classes (Ball, Arrow, Ship …) as small structs that own a sprite on a
//! stage, so the demos read like the listings.

use kinetica_core::geom::Point;
use kinetica_core::kinematics::Segment;
use kinetica_core::motion::Body;
use kinetica_core::three::{Vec3, perspective_scale};
use kinetica_core::{DisplayError, Graphics, ObjectId, Stage};

/// The book's `Ball`: a filled circle sprite centred on its registration point, with the
/// velocity and mass the later chapters add.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ball {
    /// The sprite.
    pub id: ObjectId,
    /// Radius in pixels.
    pub radius: f64,
    /// Fill colour.
    pub color: u32,
    /// Velocity, pixels per frame.
    pub vel: Point,
    /// Mass (chapter 11).
    pub mass: f64,
}

impl Ball {
    /// `new Ball(radius, color)` added to the stage root at (0, 0).
    ///
    /// # Errors
    /// None in practice; the display calls are fallible in general.
    pub fn new<S>(stage: &mut Stage<S>, radius: f64, color: u32) -> Result<Ball, DisplayError> {
        let id = stage.create_sprite();
        let g = stage.graphics(id)?;
        g.begin_fill(color, 1.0);
        g.draw_circle(0.0, 0.0, radius);
        g.end_fill();
        let root = stage.root();
        stage.add_child(root, id)?;
        Ok(Ball { id, radius, color, vel: Point::ZERO, mass: 1.0 })
    }

    /// The same ball placed at (x, y).
    ///
    /// # Errors
    /// `StaleId`.
    pub fn at<S>(self, stage: &mut Stage<S>, x: f64, y: f64) -> Result<Ball, DisplayError> {
        stage.get_mut(self.id)?.set_position(x, y);
        Ok(self)
    }

    /// The sprite's (x, y).
    ///
    /// # Errors
    /// `StaleId`.
    pub fn pos<S>(&self, stage: &Stage<S>) -> Result<Point, DisplayError> {
        let o = stage.get(self.id)?;
        Ok(o.position())
    }

    /// Moves the sprite to `p`.
    ///
    /// # Errors
    /// `StaleId`.
    pub fn set_pos<S>(&self, stage: &mut Stage<S>, p: Point) -> Result<(), DisplayError> {
        stage.get_mut(self.id)?.set_position(p.x, p.y);
        Ok(())
    }

    /// `x += vx; y += vy`, returning the new position.
    ///
    /// # Errors
    /// `StaleId`.
    pub fn advance<S>(&self, stage: &mut Stage<S>) -> Result<Point, DisplayError> {
        let p = self.pos(stage)? + self.vel;
        self.set_pos(stage, p)?;
        Ok(p)
    }

    /// The half-size for edge tests: (radius, radius).
    pub fn half(&self) -> Point {
        Point::new(self.radius, self.radius)
    }

    /// Its velocity as an overlay at the sprite's position (none if the sprite is gone).
    pub fn overlays<S>(&self, stage: &Stage<S>) -> Vec<crate::Overlay> {
        self.pos(stage)
            .map(|at| vec![crate::Overlay::Velocity { at, velocity: self.vel }])
            .unwrap_or_default()
    }
}

/// Creates a sprite on the stage root, drawn by `draw`, and returns its id (the book's
/// `var s:Sprite = new Sprite(); addChild(s); s.graphics…`).
///
/// # Errors
/// None in practice; the display calls are fallible in general.
pub fn sprite<S>(
    stage: &mut Stage<S>,
    draw: impl FnOnce(&mut Graphics),
) -> Result<ObjectId, DisplayError> {
    let id = stage.create_sprite();
    draw(stage.graphics(id)?);
    let root = stage.root();
    stage.add_child(root, id)?;
    Ok(id)
}

/// The book's `Arrow` (chapter 3): a yellow arrow with a 1 px black outline pointing along
/// +x, bounds [−50, 50]², area 5000 px² (chapter 3). Returns the sprite, on the stage root.
///
/// # Errors
/// None in practice.
pub fn arrow<S>(stage: &mut Stage<S>) -> Result<ObjectId, DisplayError> {
    sprite(stage, |g| {
        g.line_style(1.0, 0, 1.0);
        g.begin_fill(0xFFFF00, 1.0);
        g.move_to(-50.0, -25.0);
        for (x, y) in [(0.0, -25.0), (0.0, -50.0), (50.0, 0.0), (0.0, 50.0), (0.0, 25.0)] {
            g.line_to(x, y);
        }
        g.line_to(-50.0, 25.0);
        g.line_to(-50.0, -25.0);
        g.end_fill();
    })
}

/// The book's `Ship` (chapter 5): white strokes only, pointing along +x; `draw_ship(g, true)`
/// adds the flame.
pub fn draw_ship(g: &mut Graphics, show_flame: bool) {
    g.clear();
    g.line_style(1.0, 0xFFFFFF, 1.0);
    g.move_to(10.0, 0.0);
    g.line_to(-10.0, 10.0);
    g.line_to(-5.0, 0.0);
    g.line_to(-10.0, -10.0);
    g.line_to(10.0, 0.0);
    if show_flame {
        g.move_to(-7.5, -5.0);
        g.line_to(-15.0, 0.0);
        g.line_to(-7.5, 5.0);
    }
}

/// A `Ball` sprite (filled circle of `body.radius`) for each body, added to the stage root in
/// order and placed at the body's position; returns their ids. For demos that keep their
/// physics in [`Body`] records and copy positions to the sprites each frame with [`sync`].
///
/// # Errors
/// None in practice.
pub fn ball_sprites<S>(
    stage: &mut Stage<S>,
    bodies: &[Body],
    mut color: impl FnMut(usize) -> u32,
) -> Result<Vec<ObjectId>, DisplayError> {
    let mut ids = Vec::with_capacity(bodies.len());
    for (i, b) in bodies.iter().enumerate() {
        let ball = Ball::new(stage, b.radius, color(i))?;
        ball.set_pos(stage, b.pos)?;
        ids.push(ball.id);
    }
    Ok(ids)
}

/// Copies each body's position to its sprite.
///
/// # Errors
/// `StaleId` if a sprite was disposed.
pub fn sync<S>(
    stage: &mut Stage<S>,
    ids: &[ObjectId],
    bodies: &[Body],
) -> Result<(), DisplayError> {
    for (&id, b) in ids.iter().zip(bodies) {
        stage.get_mut(id)?.set_position(b.pos.x, b.pos.y);
    }
    Ok(())
}

/// Velocity overlays for a set of bodies.
pub fn body_overlays(bodies: &[Body]) -> Vec<crate::Overlay> {
    bodies.iter().map(|b| crate::Overlay::Velocity { at: b.pos, velocity: b.vel }).collect()
}

/// The book's `Segment` sprite: replays [`Segment::drawing`] (a white capsule with a hairline
/// outline and two unfilled pin circles) into a new sprite on the stage root, placed like
/// `seg`. Keep it in step with [`place_segment`].
///
/// # Errors
/// None in practice.
pub fn segment_sprite<S>(stage: &mut Stage<S>, seg: &Segment) -> Result<ObjectId, DisplayError> {
    let d = seg.drawing();
    let id = sprite(stage, |g| {
        g.line_style(d.line_thickness, d.line_color, 1.0);
        g.begin_fill(d.fill, 1.0);
        let b = d.body;
        g.draw_round_rect(b.x, b.y, b.width, b.height, b.ellipse_width, Some(b.ellipse_height));
        g.end_fill();
        for pin in d.pins {
            g.draw_circle(pin.x, pin.y, pin.radius);
        }
    })?;
    place_segment(stage, id, seg)?;
    Ok(id)
}

/// A [`segment_sprite`] for each segment, in order (later ones draw over earlier ones, as
/// the book's `addChild` loops do).
///
/// # Errors
/// None in practice.
pub fn segment_sprites<S>(
    stage: &mut Stage<S>,
    segs: &[Segment],
) -> Result<Vec<ObjectId>, DisplayError> {
    segs.iter().map(|s| segment_sprite(stage, s)).collect()
}

/// [`place_segment`] for each (sprite, segment) pair.
///
/// # Errors
/// `StaleId`.
pub fn place_segments<S>(
    stage: &mut Stage<S>,
    ids: &[ObjectId],
    segs: &[Segment],
) -> Result<(), DisplayError> {
    for (&id, seg) in ids.iter().zip(segs) {
        place_segment(stage, id, seg)?;
    }
    Ok(())
}

/// Copies a segment's position and rotation to its sprite.
///
/// # Errors
/// `StaleId`.
pub fn place_segment<S>(
    stage: &mut Stage<S>,
    id: ObjectId,
    seg: &Segment,
) -> Result<(), DisplayError> {
    let o = stage.get_mut(id)?;
    o.set_position(seg.x, seg.y);
    o.set_rotation(seg.rotation());
    Ok(())
}

/// The chapter 16–17 `Triangle.draw`: fills each face (screen corners, its colour, `alpha`),
/// closing the path back to the first corner, in the given order. Clear `g` first.
pub fn draw_faces(g: &mut Graphics, faces: &[kinetica_core::three::Face], alpha: f64) {
    for f in faces {
        let [a, b, c] = f.points;
        g.begin_fill(f.color, alpha);
        g.move_to(a.x, a.y);
        g.line_to(b.x, b.y);
        g.line_to(c.x, c.y);
        g.line_to(a.x, a.y);
        g.end_fill();
    }
}

/// Flash `sortZ`: restacks `ids` (all children of `parent`) farthest first, so the largest
/// depth is at the bottom (stable for equal depths).
///
/// # Errors
/// `StaleId` or `NotAChild`.
pub fn z_sort<S>(
    stage: &mut Stage<S>,
    parent: ObjectId,
    ids: &[ObjectId],
    depths: &[f64],
) -> Result<(), DisplayError> {
    for (i, k) in kinetica_core::three::depth_order(depths).into_iter().enumerate() {
        stage.set_child_index(parent, ids[k], i)?;
    }
    Ok(())
}

/// The book's `ParentBox` (chapter 2): an unfilled 100 × 100 square outline (1 px black)
/// centred on its registration point, at (x, y) on the stage root.
///
/// # Errors
/// None in practice.
pub fn parent_box<S>(stage: &mut Stage<S>, x: f64, y: f64) -> Result<ObjectId, DisplayError> {
    let id = sprite(stage, |g| {
        g.line_style(1.0, 0, 1.0);
        g.draw_rect(-50.0, -50.0, 100.0, 100.0);
    })?;
    stage.get_mut(id)?.set_position(x, y);
    Ok(id)
}

/// The book's `Box` (chapter 9): a filled `width × height` rectangle centred on its
/// registration point (`drawRect(−w/2, −h/2, w, h)`), with a velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxShape {
    /// The sprite.
    pub id: ObjectId,
    /// Width in pixels.
    pub width: f64,
    /// Height in pixels.
    pub height: f64,
    /// Velocity, pixels per frame.
    pub vel: Point,
}

impl BoxShape {
    /// `new Box(width, height, color)` on the stage root at (0, 0); the book's defaults are
    /// 50, 50 and 0xff0000.
    ///
    /// # Errors
    /// None in practice.
    pub fn new<S>(
        stage: &mut Stage<S>,
        width: f64,
        height: f64,
        color: u32,
    ) -> Result<BoxShape, DisplayError> {
        let id = sprite(stage, |g| {
            g.begin_fill(color, 1.0);
            g.draw_rect(-width / 2.0, -height / 2.0, width, height);
            g.end_fill();
        })?;
        Ok(BoxShape { id, width, height, vel: Point::ZERO })
    }
}

/// The book's `Ball3D` (chapter 15): a ball sprite with a 3D position and velocity, drawn
/// at its perspective projection. `outlined` adds the black hairline of the book's z-order
/// variant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ball3D {
    /// The sprite.
    pub id: ObjectId,
    /// Radius in pixels at scale 1.
    pub radius: f64,
    /// `xpos`, `ypos`, `zpos`.
    pub pos: Vec3,
    /// `vx`, `vy`, `vz`.
    pub vel: Vec3,
    /// Mass (chapter 15's collisions).
    pub mass: f64,
}

impl Ball3D {
    /// `new Ball3D(radius, color)` on the stage root at the origin, with no velocity.
    ///
    /// # Errors
    /// None in practice.
    pub fn new<S>(
        stage: &mut Stage<S>,
        radius: f64,
        color: u32,
        outlined: bool,
    ) -> Result<Ball3D, DisplayError> {
        let id = sprite(stage, |g| {
            if outlined {
                g.line_style(0.0, 0, 1.0);
            }
            g.begin_fill(color, 1.0);
            g.draw_circle(0.0, 0.0, radius);
            g.end_fill();
        })?;
        Ok(Ball3D { id, radius, pos: Vec3::default(), vel: Vec3::default(), mass: 1.0 })
    }

    /// The book's projection: hidden when `zpos <= −fl` (behind the viewer), otherwise
    /// `scale = fl / (fl + zpos)`, `x = vpX + xpos·scale`, `y = vpY + ypos·scale`,
    /// `scaleX = scaleY = scale`. Returns the scale (0 when hidden).
    ///
    /// # Errors
    /// `StaleId`.
    pub fn project<S>(
        &self,
        stage: &mut Stage<S>,
        fl: f64,
        vp: Point,
    ) -> Result<f64, DisplayError> {
        let o = stage.get_mut(self.id)?;
        if self.pos.z <= -fl {
            o.set_visible(false);
            return Ok(0.0);
        }
        let scale = perspective_scale(fl, self.pos.z);
        o.set_visible(true);
        o.set_position(vp.x + self.pos.x * scale, vp.y + self.pos.y * scale);
        o.set_scale_x(scale);
        o.set_scale_y(scale);
        Ok(scale)
    }
}

/// The book's `Tree` (chapter 15) from its seven random numbers, in the book's draw order:
/// a white hairline trunk 140–160 px tall and two branches, its origin at the base of the
/// trunk. Returns the sprite, on the stage root.
///
/// # Errors
/// None in practice.
pub fn tree<S>(stage: &mut Stage<S>) -> Result<ObjectId, DisplayError> {
    let r: [f64; 7] = std::array::from_fn(|_| stage.random());
    sprite(stage, |g| {
        g.line_style(0.0, 0xFFFFFF, 1.0);
        g.line_to(0.0, -140.0 - r[0] * 20.0);
        g.move_to(0.0, -30.0 - r[1] * 30.0);
        g.line_to(r[2] * 80.0 - 40.0, -100.0 - r[3] * 40.0);
        g.move_to(0.0, -60.0 - r[4] * 40.0);
        g.line_to(r[5] * 60.0 - 30.0, -110.0 - r[6] * 20.0);
    })
}

/// An axis from a pair of held keys, as the book's keyboard demos read their KEY_DOWN/KEY_UP
/// flags (ch05's ship, ch06's friction ship, ch15's flying): `amount` while `positive` is
/// held, `−amount` while `negative` is, 0 for both or neither. The stage tracks which keys
/// are down ([`Stage::is_key_down`]), so no demo keeps flags of its own.
pub fn key_axis<S>(stage: &Stage<S>, negative: u32, positive: u32, amount: f64) -> f64 {
    match (stage.is_key_down(negative), stage.is_key_down(positive)) {
        (true, false) => -amount,
        (false, true) => amount,
        _ => 0.0,
    }
}

/// The book's drag demos' `onMouseUp`: on MOUSE_UP, whatever is being dragged is dropped
/// (`stopDrag()`); other events are ignored. Call it from a demo's `on_event`.
pub fn drop_on_release<S>(stage: &mut Stage<S>, event: &kinetica_core::events::Event) {
    if event.kind() == kinetica_core::events::EventType::MouseUp && stage.dragged().is_some() {
        stage.stop_drag();
    }
}

/// The picture the chapter 4 bitmap demos load (a 320 × 240 landscape drawn by
/// `scripts/make-picture`), embedded as the book's `[Embed]` does.
pub const PICTURE: &[u8] = include_bytes!("../assets/picture.png");

/// Where the same picture lies on disk, for demos that load it with the asynchronous
/// `Loader` as the book's `LoadAsset` does.
pub const PICTURE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/picture.png");

/// The embedded [`PICTURE`] as a Bitmap on the stage root at (0, 0) (the book's
/// `new Image()` of an `[Embed]` class).
///
/// # Errors
/// The decoder's error if the bundled file were corrupt, or a display error.
pub fn picture<S>(stage: &mut Stage<S>) -> Result<ObjectId, Box<dyn std::error::Error>> {
    let data = kinetica_render::assets::decode_image("picture.png", PICTURE)?;
    let id = stage.create_bitmap_from(data);
    let root = stage.root();
    stage.add_child(root, id)?;
    Ok(id)
}
