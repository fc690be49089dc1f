//! Chapter 4, rendering techniques: the drawing API, gradients, colour transforms, filters,
//! bitmaps and loaded or embedded pictures.

use crate::helpers::{PICTURE_PATH, picture, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::bitmap::BitmapData;
use kinetica_core::events::{Event, EventType};
use kinetica_core::filters::{BitmapFilter, BlurFilter, DropShadowFilter};
use kinetica_core::geom::{ColorTransform, Matrix, Point};
use kinetica_core::graphics::{GradientOptions, GradientType};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};
use kinetica_render::assets::{IO_ERROR, Loader};
use std::f64::consts::PI;

/// DrawingCurves: on every mouse move the curve from (100, 200) to (300, 200) is redrawn
/// with the mouse as its control point; it gets about halfway there (T64).
///
/// Book bug: the listing registers `MouseEvent.CLICK` for its `onMouseMove` handler; the
/// text says to move the mouse, so this port listens for MOUSE_MOVE (spec ch01-04 #20).
#[derive(Debug)]
pub struct DrawingCurves {
    /// The document's own graphics (a full-stage sprite here).
    pub canvas: ObjectId,
}

impl BookDemo for DrawingCurves {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-drawing-curves",
        "DrawingCurves",
        4,
        "curveTo with the mouse as the control point",
    )
    .mouse("move the mouse: it is the curve's control point");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        Ok(DrawingCurves { canvas: sprite(stage, |_| {})? })
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseMove {
            let m = stage.mouse_position();
            let g = stage.graphics(self.canvas)?;
            g.clear();
            g.line_style(1.0, 0, 1.0);
            g.move_to(100.0, 200.0);
            g.curve_to(m.x, m.y, 300.0, 200.0);
        }
        Ok(())
    }
}

/// GradientFillRadial: GradientFill's 100×100 square at (0, 0) with a 1 px black outline,
/// filled with a radial white-to-red gradient in `createGradientBox(100, 100, 0, 0, 0)`:
/// white at the box centre, red from 50 px out (T81).
#[derive(Debug)]
pub struct GradientFillRadial {
    /// The square.
    pub square: ObjectId,
}

impl BookDemo for GradientFillRadial {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill-radial",
        "GradientFillRadial",
        4,
        "GradientType.RADIAL: white centre to red edge in a 100x100 square",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let square = sprite(stage, |g| {
            g.line_style(1.0, 0, 1.0);
            let options =
                GradientOptions::with_matrix(Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0));
            g.begin_gradient_fill(
                GradientType::Radial,
                &[0xFFFFFF, 0xFF0000],
                &[1.0, 1.0],
                &[0.0, 255.0],
                &options,
            );
            g.draw_rect(0.0, 0.0, 100.0, 100.0);
            g.end_fill();
        })?;
        Ok(GradientFillRadial { square })
    }
}

// ---- Colour transforms, filters, bitmaps and assets -----------------------------------------

crate::params! {
    /// TransformColor's colour transform, the same for red, green and blue.
    pub struct TransformColorParams {
        /// Red, green and blue multiplier.
        pub multiplier: f64 = -1.0 => live("Multiplier", -1.0, 1.0, 0.05);
        /// Red, green and blue offset.
        pub offset: f64 = 255.0 => live("Offset", -255.0, 255.0, 1.0);
    }
}

/// TransformColor: the embedded picture (320 × 240, at (0, 0)) under
/// `ColorTransform(−1, −1, −1, 1, 255, 255, 255, 0)`: every channel becomes `255 − old`, a
/// negative image; alpha is untouched. The sliders change the three multipliers and the three
/// offsets together (the book invites playing with them).
#[derive(Debug)]
pub struct TransformColor {
    /// The Bitmap.
    pub pic: ObjectId,
    /// The constants.
    pub p: TransformColorParams,
}

impl TransformColor {
    fn transform(&self) -> ColorTransform {
        let (m, o) = (self.p.multiplier, self.p.offset);
        ColorTransform::new(m, m, m, 1.0, o, o, o, 0.0)
    }
}

impl BookDemo for TransformColor {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-transform-color",
        "TransformColor",
        4,
        "ColorTransform turns an embedded picture into its negative",
    );
    type Params = TransformColorParams;

    fn new(stage: &mut Stage<Self>, p: TransformColorParams) -> DemoResult<Self> {
        let demo = TransformColor { pic: picture(stage)?, p };
        stage.get_mut(demo.pic)?.set_color_transform(demo.transform());
        Ok(demo)
    }

    fn params_mut(&mut self) -> Option<&mut TransformColorParams> {
        Some(&mut self.p)
    }

    // The book sets the transform once; re-assigning it each frame lets the sliders act.
    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ct = self.transform();
        stage.get_mut(self.pic)?.set_color_transform(ct);
        Ok(())
    }
}

crate::params! {
    /// Filters' blur.
    pub struct FiltersParams {
        /// `blurX` and `blurY` in pixels.
        pub blur: f64 = 5.0 => live("Blur", 0.0, 50.0, 1.0);
        /// Box-blur passes (`BitmapFilterQuality` 1 low, 2 medium, 3 high).
        pub quality: u32 = 3 => live("Quality", 1.0, 3.0, 1.0);
    }
}

/// Filters: a yellow square `drawRect(100, 100, 100, 100)` with a 2 px black outline whose
/// `filters` array is assigned `[BlurFilter(5, 5, 3)]`: a blurry yellow box. (The book calls
/// quality 3 "medium"; it is `BitmapFilterQuality.HIGH`, three box passes.)
#[derive(Debug)]
pub struct Filters {
    /// The square.
    pub sprite: ObjectId,
    /// The constants.
    pub p: FiltersParams,
}

impl BookDemo for Filters {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch04-filters", "Filters", 4, "BlurFilter(5,5,3) on a yellow square");
    type Params = FiltersParams;

    fn new(stage: &mut Stage<Self>, p: FiltersParams) -> DemoResult<Self> {
        let sprite = sprite(stage, |g| {
            g.line_style(2.0, 0, 1.0);
            g.begin_fill(0xFFFF00, 1.0);
            g.draw_rect(100.0, 100.0, 100.0, 100.0);
            g.end_fill();
        })?;
        let mut demo = Filters { sprite, p };
        demo.enter_frame(stage)?;
        Ok(demo)
    }

    fn params_mut(&mut self) -> Option<&mut FiltersParams> {
        Some(&mut self.p)
    }

    // Flash does not watch a filter's properties: a changed slider is assigned anew.
    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let blur = BlurFilter::new(self.p.blur, self.p.blur, self.p.quality);
        stage.get_mut(self.sprite)?.set_filters(vec![BitmapFilter::Blur(blur)]);
        Ok(())
    }
}

/// AnimatedFilters: a yellow 100 × 100 square (2 px outline) centred at (200, 200) with
/// `DropShadowFilter(0, 0, 0, 1, 20, 20, .3)`. Every frame the shadow's `distance` becomes
/// −(distance to the mouse)/10 and its `angle` the mouse's direction in degrees, and the
/// filter is assigned again: the shadow falls away from the mouse, as if lit by it.
#[derive(Debug)]
pub struct AnimatedFilters {
    /// The square.
    pub sprite: ObjectId,
    /// The shadow, re-assigned every frame.
    pub filter: DropShadowFilter,
}

impl BookDemo for AnimatedFilters {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-animated-filters",
        "AnimatedFilters",
        4,
        "Drop shadow falls away from the mouse, as if lit by it",
    )
    .mouse("move the mouse around the square: it is the light");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let sprite = sprite(stage, |g| {
            g.line_style(2.0, 0, 1.0);
            g.begin_fill(0xFFFF00, 1.0);
            g.draw_rect(-50.0, -50.0, 100.0, 100.0);
            g.end_fill();
        })?;
        stage.get_mut(sprite)?.set_position(200.0, 200.0);
        let filter = DropShadowFilter {
            distance: 0.0,
            angle: 0.0,
            blur_x: 20.0,
            blur_y: 20.0,
            strength: 0.3,
            ..DropShadowFilter::default()
        };
        Ok(AnimatedFilters { sprite, filter })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let m = stage.mouse_position();
        let s = stage.get_mut(self.sprite)?;
        let (dx, dy) = (m.x - s.x(), m.y - s.y());
        self.filter.distance = -(dx * dx + dy * dy).sqrt() / 10.0;
        self.filter.angle = dy.atan2(dx).to_degrees();
        s.set_filters(vec![BitmapFilter::DropShadow(self.filter)]);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let at = Point::new(200.0, 200.0);
        vec![Overlay::Segment { from: at, to: stage.mouse_position() }]
    }
}

/// BitmapRedSquare: the book's first BitmapData, `new BitmapData(100, 100, false, 0xff0000)`
/// shown through `new Bitmap(...)` at (0, 0): a red square made of pixels, not a vector. The
/// book shows it inline, not as a class of its own.
#[derive(Debug)]
pub struct BitmapRedSquare {
    /// The Bitmap.
    pub bitmap: ObjectId,
}

impl BookDemo for BitmapRedSquare {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-bitmap-red-square",
        "BitmapRedSquare",
        4,
        "100x100 red BitmapData in a Bitmap: pixels, not vectors",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let bitmap = stage.create_bitmap_from(BitmapData::new(100, 100, false, 0xFF0000)?);
        let root = stage.root();
        stage.add_child(root, bitmap)?;
        Ok(BitmapRedSquare { bitmap })
    }
}

crate::params! {
    /// SprayPaint's constants.
    pub struct SprayPaintParams {
        /// The spray's radius in pixels.
        pub size: f64 = 50.0 => live("Size", 1.0, 200.0, 1.0);
        /// Pixels set per frame.
        pub density: u32 = 50 => live("Density", 1.0, 500.0, 1.0);
        /// `bmp.filters = [new BlurFilter(2, 2, 3)]` (the variant).
        pub blur: bool = false;
    }
}

/// SprayPaint: a transparent stage-sized BitmapData (0x00000000) in a Bitmap. Pressing the
/// mouse picks a random opaque colour; every frame while it is held, `density` = 50 pixels
/// are set at the mouse plus a random angle in [0, 2π) and radius in [0, `size` = 50).
///
/// Book errata, fixed as the spec recommends: the listing registers both handlers for
/// `MouseEvent.CLICK`, where the text means MOUSE_DOWN and MOUSE_UP; and it computes the colour
/// as `random · 0xffffffff + 0xff000000`, which wraps to random alpha, where the text says a
/// random 24-bit colour plus 0xFF000000 (opaque): the port uses the latter.
#[derive(Debug)]
pub struct SprayPaint {
    /// The Bitmap showing the canvas.
    pub bmp: ObjectId,
    /// The canvas's key in the stage's bitmap library.
    pub canvas: u64,
    /// The spray colour, `0xAARRGGBB`.
    pub color: u32,
    /// Whether the button is held.
    pub spraying: bool,
    /// The constants.
    pub p: SprayPaintParams,
}

impl BookDemo for SprayPaint {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-spray-paint",
        "SprayPaint",
        4,
        "Random-colour pixel spray around the mouse while the button is held",
    )
    .mouse("hold the mouse button and move: it sprays");
    type Params = SprayPaintParams;

    fn new(stage: &mut Stage<Self>, p: SprayPaintParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width() as u32, stage.stage_height() as u32);
        let bmp = stage.create_bitmap_from(BitmapData::new(w, h, true, 0x0000_0000)?);
        let canvas = stage.get(bmp)?.bitmap().ok_or("a Bitmap has its data")?.key;
        if p.blur {
            let blur = BlurFilter::new(2.0, 2.0, 3);
            stage.get_mut(bmp)?.set_filters(vec![BitmapFilter::Blur(blur)]);
        }
        let root = stage.root();
        stage.add_child(root, bmp)?;
        Ok(SprayPaint { bmp, canvas, color: 0, spraying: false, p })
    }

    fn params_mut(&mut self) -> Option<&mut SprayPaintParams> {
        Some(&mut self.p)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        match event.kind() {
            EventType::MouseDown => {
                self.color = (stage.random() * f64::from(0xFF_FFFF)) as u32 + 0xFF00_0000;
                self.spraying = true;
            }
            EventType::MouseUp => self.spraying = false,
            _ => {}
        }
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if !self.spraying {
            return Ok(());
        }
        let m = stage.mouse_position();
        for _ in 0..self.p.density {
            let angle = stage.random() * PI * 2.0;
            let radius = stage.random() * self.p.size;
            let (x, y) = (m.x + angle.cos() * radius, m.y + angle.sin() * radius);
            let canvas = stage.bitmaps_mut().get_mut(self.canvas).ok_or("canvas disposed")?;
            canvas.set_pixel32(x, y, self.color);
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: stage.mouse_position() }]
    }
}

/// SprayPaint with `bmp.filters = [new BlurFilter(2, 2, 3)]` on the Bitmap, which "really
/// makes it obvious that you are dealing with bitmaps, not vectors".
pub struct SprayPaintBlur;

impl Variant for SprayPaintBlur {
    type Base = SprayPaint;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-spray-paint-blur",
        "SprayPaintBlur",
        4,
        "SprayPaint with BlurFilter(2,2,3) on the bitmap",
    )
    .mouse("hold the mouse button and move: it sprays");
    const PARAMS: SprayPaintParams = SprayPaintParams { blur: true, ..SprayPaintParams::BOOK };
}

crate::params! {
    /// LoadAsset's switch for the failing case.
    pub struct LoadAssetParams {
        /// Ask for a file that does not exist, to see IO_ERROR.
        pub missing: bool = false => restart("Load a missing file", 0.0, 1.0, 1.0);
    }
}

/// LoadAsset: a `Loader` on the display list loads the picture at run time
/// (`loader.load(new URLRequest("picture.jpg"))`); it appears at (0, 0) a frame later, when
/// COMPLETE is traced. With `missing` it asks for a file that is not there: IO_ERROR is
/// traced, with the reason, and the stage stays empty (the book does not show this case).
#[derive(Debug)]
pub struct LoadAsset {
    /// The loader.
    pub loader: Loader,
}

impl BookDemo for LoadAsset {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-load-asset",
        "LoadAsset",
        4,
        "Loader fetches picture.jpg at run time, shown at (0,0)",
    );
    type Params = LoadAssetParams;

    fn new(stage: &mut Stage<Self>, p: LoadAssetParams) -> DemoResult<Self> {
        let loader = Loader::new(stage);
        let root = stage.root();
        stage.add_child(root, loader.object())?;
        stage.add_event_listener(loader.object(), EventType::Complete, |me: &mut Self, s, _| {
            s.trace(format!("complete: {} bytes", me.loader.bytes_loaded()));
            Ok(())
        });
        stage.add_event_listener(loader.object(), IO_ERROR, |me: &mut Self, s, _| {
            let why = me.loader.error().map_or_else(String::new, |e| e.to_string());
            s.trace(format!("ioError: {why}"));
            Ok(())
        });
        let path = if p.missing { MISSING_PICTURE } else { PICTURE_PATH };
        loader.load(stage, path);
        Ok(LoadAsset { loader })
    }
}

/// Where LoadAsset looks when asked for a missing file.
const MISSING_PICTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/no-such-picture.png");

/// EmbedAsset: the picture embedded at compile time (`[Embed(source="picture.jpg")]`, here
/// `include_bytes!`) and instantiated as a Bitmap at (0, 0).
#[derive(Debug)]
pub struct EmbedAsset {
    /// The Bitmap.
    pub img: ObjectId,
}

impl BookDemo for EmbedAsset {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-embed-asset",
        "EmbedAsset",
        4,
        "Embedded picture.jpg bitmap shown at (0,0)",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        Ok(EmbedAsset { img: picture(stage)? })
    }
}
