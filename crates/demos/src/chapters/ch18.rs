//! Chapter 18, matrix math: 3D rotation as matrix products, and transforms as matrices.

use crate::helpers::{Ball3D, sprite, z_sort};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Variant};
use kinetica_core::geom::{Matrix, Point};
use kinetica_core::matrices::{Mat3, row_times};
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::{BOOK_FOCAL_LENGTH, Vec3};
use kinetica_core::{DisplayError, ObjectId, Stage};

crate::params! {
    /// RotateXY's constants.
    pub struct RotateXYParams {
        /// Number of balls.
        pub count: usize = 50 => restart("Balls", 1.0, 300.0, 1.0);
        /// Radians per frame per pixel of mouse offset from the vanishing point.
        pub sensitivity: f64 = 0.001 => live("Spin per pixel", 0.0, 0.005, 0.0001);
    }
}

/// RotateXY, the matrix version: chapter 15's 50 `Ball3D(15)`s at random positions in a
/// ±100 cube, spun every frame by `angleX = (mouseY − vpY)·0.001` and
/// `angleY = (mouseX − vpX)·0.001`, each rotation done as the book's 1 × 3 · 3 × 3 array
/// product (`matrixMultiply`), then projected with `fl = 250` about the stage centre and
/// z-sorted. It looks exactly like chapter 15's version.
#[derive(Debug)]
pub struct RotateXY {
    /// The balls.
    pub balls: Vec<Ball3D>,
    /// The constants.
    pub p: RotateXYParams,
}

/// The book's `rotateX`/`rotateY`: `[x y z] · M` through `matrixMultiply`.
fn rotate(ball: &mut Ball3D, m: &Mat3) {
    let [x, y, z] = row_times([ball.pos.x, ball.pos.y, ball.pos.z], m);
    ball.pos = Vec3::new(x, y, z);
}

impl BookDemo for RotateXY {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch18-rotate-xy",
        "RotateXY",
        18,
        "Ch 15's rotating 3D balls with rotations as matrix multiplies",
    )
    .mouse("move the mouse away from the centre to spin the balls");
    type Params = RotateXYParams;

    fn new(stage: &mut Stage<Self>, p: RotateXYParams) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let mut ball = Ball3D::new(stage, 15.0, 0xFF0000, false)?;
            let mut coord = || stage.random() * 200.0 - 100.0;
            ball.pos = Vec3::new(coord(), coord(), coord());
            balls.push(ball);
        }
        Ok(RotateXY { balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut RotateXYParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let vp = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let m = stage.mouse_position();
        let angle_x = Mat3::rotation_x((m.y - vp.y) * self.p.sensitivity);
        let angle_y = Mat3::rotation_y((m.x - vp.x) * self.p.sensitivity);
        for ball in &mut self.balls {
            rotate(ball, &angle_x);
            rotate(ball, &angle_y);
            ball.project(stage, BOOK_FOCAL_LENGTH, vp)?;
        }
        let ids: Vec<ObjectId> = self.balls.iter().map(|b| b.id).collect();
        let depths: Vec<f64> = self.balls.iter().map(|b| b.pos.z).collect();
        let root = stage.root();
        Ok(z_sort(stage, root, &ids, &depths)?)
    }
}

/// A red 100 × 100 box centred on its registration point (the chapter's sprite).
fn red_box<S>(stage: &mut Stage<S>) -> Result<ObjectId, DisplayError> {
    sprite(stage, |g| {
        g.begin_fill(0xFF0000, 1.0);
        g.draw_rect(-50.0, -50.0, 100.0, 100.0);
        g.end_fill();
    })
}

crate::params! {
    /// MatrixRotate's constant.
    pub struct MatrixRotateParams {
        /// Radians added to the angle each frame.
        pub speed: f64 = 0.05 => live("Speed (radians per frame)", -0.3, 0.3, 0.01);
    }
}

/// MatrixRotate: the red box spun through its `transform.matrix` alone: every frame
/// `angle += 0.05` and the matrix becomes `Matrix(cos, sin, −sin, cos, W/2, H/2)`.
#[derive(Debug)]
pub struct MatrixRotate {
    /// The box.
    pub boxed: ObjectId,
    /// The angle in radians.
    pub angle: f64,
    /// The constants.
    pub p: MatrixRotateParams,
}

impl BookDemo for MatrixRotate {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch18-matrix-rotate",
        "MatrixRotate",
        18,
        "Spinning red box through transform.matrix",
    );
    type Params = MatrixRotateParams;

    fn new(stage: &mut Stage<Self>, p: MatrixRotateParams) -> DemoResult<Self> {
        Ok(MatrixRotate { boxed: red_box(stage)?, angle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut MatrixRotateParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.angle += self.p.speed;
        let (sin, cos) = self.angle.sin_cos();
        let (cx, cy) = (stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        stage.get_mut(self.boxed)?.set_matrix(Matrix::new(cos, sin, -sin, cos, cx, cy));
        Ok(())
    }
}

crate::params! {
    /// The skew demos' constants.
    pub struct SkewParams {
        /// Skew per pixel of mouse offset from the centre.
        pub factor: f64 = 0.01 => live("Skew per pixel", 0.0, 0.05, 0.001);
        /// Skew on y too (SkewXY); SkewX skews on x only.
        pub skew_y: bool = true;
    }
}

/// SkewXY: a red 100×100 box centred on its registration point; every frame its
/// `transform.matrix` becomes `Matrix(1, skewY, skewX, 1, W/2, H/2)` with
/// `skewX = (mouseX − W/2)·0.01` and `skewY = (mouseY − H/2)·0.01`, a pseudo-3D skew.
#[derive(Debug)]
pub struct SkewXY {
    /// The box.
    pub boxed: ObjectId,
    /// The constants.
    pub p: SkewParams,
}

impl BookDemo for SkewXY {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch18-skew-xy",
        "SkewXY",
        18,
        "Mouse skews the box on both axes (pseudo-3D look)",
    )
    .mouse("move the mouse away from the centre to skew the box");
    type Params = SkewParams;

    fn new(stage: &mut Stage<Self>, p: SkewParams) -> DemoResult<Self> {
        Ok(SkewXY { boxed: red_box(stage)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut SkewParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (cx, cy) = (stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let m = stage.mouse_position();
        let skew_x = (m.x - cx) * self.p.factor;
        let skew_y = if self.p.skew_y { (m.y - cy) * self.p.factor } else { 0.0 };
        stage.get_mut(self.boxed)?.set_matrix(Matrix::new(1.0, skew_y, skew_x, 1.0, cx, cy));
        Ok(())
    }
}

/// SkewX: the same box skewed on x only, `Matrix(1, 0, skewX, 1, W/2, H/2)` with
/// `skewX = (mouseX − W/2)·0.01`.
pub struct SkewX;

impl Variant for SkewX {
    type Base = SkewXY;
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch18-skew-x", "SkewX", 18, "Mouse x skews the box horizontally")
            .mouse("move the mouse left and right to skew the box");
    const PARAMS: SkewParams = SkewParams { skew_y: false, ..SkewParams::BOOK };
}
