//! Chapter 15, 3D basics.

use crate::helpers::{tree, z_sort};
use crate::registry::{BookDemo, DemoInfo, DemoResult};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::{BOOK_FOCAL_LENGTH, Vec3, perspective_scale, wrap_depth};
use kinetica_core::{ObjectId, Stage};

const FLOOR: f64 = 50.0;
const GRAVITY: f64 = 0.3;
const FRICTION: f64 = 0.98;
const DEPTH: f64 = 10000.0;

/// Trees2: 100 trees on a ground plane (y = 50) over a black stage, x ∈ [−1000, 1000),
/// z ∈ [0, 10000). You fly through them: UP/DOWN accelerate in z, LEFT/RIGHT sideways, SPACE
/// lifts you against `gravity` 0.3; all trees share one velocity, damped by `friction` 0.98
/// after moving. Each frame: accelerate, then per tree move, clamp to the floor, wrap z
/// (`< −fl` → `+10000`, `> 10000 − fl` → `−10000`) and project (`alpha = scale`); then
/// friction and a z-sort. vy is not reset on landing, as in the book (spec P32).
#[derive(Debug)]
pub struct Trees2 {
    /// The trees' 3D positions.
    pub trees: Vec<Vec3>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The shared velocity.
    pub vel: Vec3,
    /// The acceleration the held keys give.
    pub acc: Vec3,
}

impl BookDemo for Trees2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-trees2",
        "Trees2",
        15,
        "Trees plus sideways motion and flying up, then falling; black background",
    )
    .keys("UP/DOWN fly forward/back, LEFT/RIGHT sideways, SPACE up")
    .background(0x000000);
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let (mut trees, mut ids) = (Vec::new(), Vec::new());
        for _ in 0..100 {
            ids.push(tree(stage)?);
            let x = stage.random() * 2000.0 - 1000.0;
            trees.push(Vec3::new(x, FLOOR, stage.random() * DEPTH));
        }
        Ok(Trees2 { trees, ids, vel: Vec3::default(), acc: Vec3::default() })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.vel += self.acc;
        self.vel.y -= GRAVITY;
        let vp = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        for (tree, &id) in self.trees.iter_mut().zip(&self.ids) {
            *tree += self.vel;
            tree.y = tree.y.max(FLOOR);
            tree.z = wrap_depth(tree.z, BOOK_FOCAL_LENGTH, DEPTH);
            let scale = perspective_scale(BOOK_FOCAL_LENGTH, tree.z);
            let o = stage.get_mut(id)?;
            o.set_position(vp.x + tree.x * scale, vp.y + tree.y * scale);
            o.set_scale_x(scale);
            o.set_scale_y(scale);
            o.set_alpha(scale);
        }
        self.vel = self.vel * FRICTION;
        let depths: Vec<f64> = self.trees.iter().map(|t| t.z).collect();
        let root = stage.root();
        Ok(z_sort(stage, root, &self.ids, &depths)?)
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data() else { return Ok(()) };
        let down = event.kind() == EventType::KeyDown;
        let set = |v: f64| if down { v } else { 0.0 };
        match key.key_code {
            Keyboard::UP => self.acc.z = set(-1.0),
            Keyboard::DOWN => self.acc.z = set(1.0),
            Keyboard::LEFT => self.acc.x = set(1.0),
            Keyboard::RIGHT => self.acc.x = set(-1.0),
            Keyboard::SPACE => self.acc.y = set(1.0),
            _ => {}
        }
        Ok(())
    }
}
