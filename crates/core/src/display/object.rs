//! One node of the display list: its kind, content and Flash's per-object properties.

use super::{Graphics, ObjectId};
use crate::bitmap::BitmapId;
use crate::filters::BitmapFilter;
use crate::geom::{ColorTransform, Matrix, Point, rounding};
use crate::text::TextField;

/// Largest `|x|` or `|y|` an object may have, in pixels: Flash stores positions as 32-bit
/// twips, so `i32::MAX / 20` px is as far as it goes, and a larger value is clamped to it.
/// It keeps every position, and the bounds computed from it, finite.
pub const MAX_COORDINATE: f64 = 107_374_182.35;

/// Largest `|scale_x|` or `|scale_y|`: a million, far past any useful zoom; a larger
/// scale is clamped to it, so a position times a scale times a shape's size stays finite
/// (Flash's own matrices are 16.16 fixed point and overflow near 32,768).
pub const MAX_SCALE: f64 = 1_000_000.0;

#[inline]
fn clamp_coordinate(v: f64) -> f64 {
    v.clamp(-MAX_COORDINATE, MAX_COORDINATE)
}

#[inline]
fn clamp_scale(v: f64) -> f64 {
    v.clamp(-MAX_SCALE, MAX_SCALE)
}

/// How `x` and `y` are stored: Flash keeps positions in twips (1/20 px).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PixelSnap {
    /// Flash's behaviour: a set value is truncated toward zero to a multiple of 0.05 px, and
    /// read back as `twips × 0.05` (so 96.875 reads back as `96.85000000000001`, as the book
    /// traces). A value within float noise of a twip boundary counts as on it, so reading a
    /// position and setting it again never drifts.
    #[default]
    Twips,
    /// Positions are stored exactly, for games and for the book's f64 numbers.
    Exact,
}

impl PixelSnap {
    /// The value a position setter stores for `v` under this mode.
    #[inline]
    pub fn apply(self, v: f64) -> f64 {
        match self {
            PixelSnap::Exact => v,
            PixelSnap::Twips => {
                let t = v * 20.0;
                let r = rounding::round(t);
                let twips =
                    if (t - r).abs() <= 1e-9 * r.abs().max(1.0) { r } else { rounding::trunc(t) };
                twips * 0.05
            }
        }
    }
}

/// What a display object is. `#[non_exhaustive]` keeps room for `TextField`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ObjectKind {
    /// Graphics only; not a container and not interactive (Flash `Shape`).
    Shape,
    /// Graphics, children and mouse interaction (Flash `Sprite`; `MovieClip` maps here too).
    Sprite,
    /// A reference to bitmap pixels (Flash `Bitmap`); not interactive.
    Bitmap,
    /// Text (Flash `TextField`); drawn and hit as its box, not a container, and not a
    /// mouse target here (Kinetica's fields take no typed input).
    TextField,
    /// The root of the display list.
    Stage,
}

impl ObjectKind {
    /// Whether objects of this kind hold children (Flash `DisplayObjectContainer`).
    pub fn is_container(self) -> bool {
        matches!(self, ObjectKind::Sprite | ObjectKind::Stage)
    }

    /// Whether objects of this kind can be mouse targets (Flash `InteractiveObject`).
    pub fn is_interactive(self) -> bool {
        matches!(self, ObjectKind::Sprite | ObjectKind::Stage)
    }
}

/// When a `Bitmap` is drawn on whole device pixels (Flash `PixelSnapping`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PixelSnapping {
    /// Never snapped.
    Never,
    /// Its position is always rounded to whole device pixels.
    Always,
    /// Snapped when drawn unrotated and unscaled (Flash's default).
    #[default]
    Auto,
}

/// A Bitmap's reference to pixel data in the stage's
/// [`BitmapLibrary`](crate::bitmap::BitmapLibrary), with its size (all bounds and hit tests
/// need) and Flash's drawing flags.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BitmapRef {
    /// The BitmapData shown, in the stage's [`BitmapLibrary`](crate::bitmap::BitmapLibrary).
    pub id: BitmapId,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Bilinear filtering when scaled or rotated (Flash `smoothing`, default false).
    pub smoothing: bool,
    /// Pixel snapping (default [`PixelSnapping::Auto`]).
    pub pixel_snapping: PixelSnapping,
}

impl BitmapRef {
    /// A reference with Flash's defaults: no smoothing, automatic snapping.
    pub fn new(id: BitmapId, width: u32, height: u32) -> Self {
        BitmapRef { id, width, height, smoothing: false, pixel_snapping: PixelSnapping::Auto }
    }
}

/// A display object's data. Tree links are read-only here; change them through the
/// container methods of [`DisplayList`](super::DisplayList).
///
/// Numeric setters ignore NaN and infinities (a silent no-op, documented per setter), so a bad
/// value can never poison a transform.
#[derive(Clone)]
// Laid out in this order (hot first): what the render list reads of every object every frame
// (kind, visibility, transform, colour transform, content, children, filters) and what a
// position setter writes sit together in the first few cache lines, instead of wherever the
// compiler puts them among the names, the mouse flags and the drawing's style state. At
// 100,000 objects the render list is bound by those cache lines.
#[repr(C)]
pub struct DisplayObject {
    pub(crate) kind: ObjectKind,
    pub(crate) visible: bool,
    pub(crate) snap: PixelSnap,
    pub(crate) mouse_enabled: bool,
    pub(crate) mouse_children: bool,
    pub(crate) button_mode: bool,
    pub(crate) double_click_enabled: bool,
    pub(crate) x: f64,
    pub(crate) y: f64,
    /// Degrees, normalised to (−180, 180].
    pub(crate) rotation: f64,
    pub(crate) scale_x: f64,
    pub(crate) scale_y: f64,
    /// Radians between the y axis's angle and the x axis's angle; non-zero only after a
    /// skewing `transform.matrix` was assigned.
    pub(crate) skew: f64,
    pub(crate) color_transform: ColorTransform,
    pub(crate) bitmap: Option<BitmapRef>,
    pub(crate) text: Option<Box<TextField>>,
    pub(crate) children: Vec<ObjectId>,
    pub(crate) filters: Vec<BitmapFilter>,
    pub(crate) graphics: Graphics,
    pub(crate) parent: Option<ObjectId>,
    pub(crate) hit_area: Option<ObjectId>,
    pub(crate) name: String,
}

impl std::fmt::Debug for DisplayObject {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DisplayObject")
            .field("kind", &self.kind)
            .field("name", &self.name)
            .field("parent", &self.parent)
            .field("children", &self.children.len())
            .field("x", &self.x)
            .field("y", &self.y)
            .field("rotation", &self.rotation)
            .field("scale", &(self.scale_x, self.scale_y))
            .finish_non_exhaustive()
    }
}

pub use crate::motion::trig::normalize_degrees;

impl DisplayObject {
    pub(crate) fn new(kind: ObjectKind, snap: PixelSnap) -> Self {
        DisplayObject {
            kind,
            name: String::new(),
            parent: None,
            children: Vec::new(),
            graphics: Graphics::new(),
            bitmap: None,
            text: (kind == ObjectKind::TextField).then(Box::default),
            x: 0.0,
            y: 0.0,
            rotation: 0.0,
            scale_x: 1.0,
            scale_y: 1.0,
            skew: 0.0,
            visible: true,
            color_transform: ColorTransform::IDENTITY,
            filters: Vec::new(),
            mouse_enabled: true,
            mouse_children: true,
            button_mode: false,
            double_click_enabled: false,
            hit_area: None,
            snap,
        }
    }

    /// What kind of object this is.
    pub fn kind(&self) -> ObjectKind {
        self.kind
    }
    /// The container holding this object, if any (`None` also for the stage).
    pub fn parent(&self) -> Option<ObjectId> {
        self.parent
    }
    /// The children, bottom (drawn first) to top. Empty for non-containers.
    pub fn children(&self) -> &[ObjectId] {
        &self.children
    }
    /// Number of children (Flash `numChildren`).
    pub fn num_children(&self) -> usize {
        self.children.len()
    }

    /// The instance name (Flash `name`), empty by default.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Sets the instance name used by `get_child_by_name`.
    pub fn set_name(&mut self, name: impl Into<String>) {
        self.name = name.into();
    }

    /// The drawing API of this object. Bitmaps and the stage have an always-empty one that
    /// is never drawn.
    pub fn graphics(&self) -> &Graphics {
        &self.graphics
    }
    /// Mutable access to the drawing API (Flash `sprite.graphics`).
    pub fn graphics_mut(&mut self) -> &mut Graphics {
        &mut self.graphics
    }

    /// The bitmap a `Bitmap` shows; `None` for other kinds.
    pub fn bitmap(&self) -> Option<BitmapRef> {
        self.bitmap
    }
    /// Points a `Bitmap` at other pixels; ignored for other kinds (they cannot show one).
    pub fn set_bitmap(&mut self, bitmap: BitmapRef) {
        if self.kind == ObjectKind::Bitmap {
            self.bitmap = Some(bitmap);
        }
    }
    /// The text of a `TextField`; `None` for other kinds.
    pub fn text_field(&self) -> Option<&TextField> {
        self.text.as_deref()
    }
    /// The text of a `TextField` for changing (Flash `tf.text = …`, `tf.autoSize` …);
    /// `None` for other kinds.
    pub fn text_field_mut(&mut self) -> Option<&mut TextField> {
        self.text.as_deref_mut()
    }
    /// Turns a `Bitmap`'s smoothing on or off (Flash `bitmap.smoothing`); ignored for other
    /// kinds.
    pub fn set_smoothing(&mut self, smoothing: bool) {
        if let Some(b) = self.bitmap.as_mut() {
            b.smoothing = smoothing;
        }
    }
    /// Sets a `Bitmap`'s pixel snapping (Flash `bitmap.pixelSnapping`); ignored for other
    /// kinds.
    pub fn set_pixel_snapping(&mut self, snapping: PixelSnapping) {
        if let Some(b) = self.bitmap.as_mut() {
            b.pixel_snapping = snapping;
        }
    }

    /// Horizontal position in the parent's space.
    #[inline]
    pub fn x(&self) -> f64 {
        self.x
    }
    /// Vertical position in the parent's space (down is positive).
    #[inline]
    pub fn y(&self) -> f64 {
        self.y
    }
    /// Sets `x`, snapped per [`PixelSnap`] and clamped to ±[`MAX_COORDINATE`]. Non-finite
    /// values are ignored.
    #[inline]
    pub fn set_x(&mut self, x: f64) {
        if x.is_finite() && self.kind != ObjectKind::Stage {
            self.x = self.snap.apply(clamp_coordinate(x));
        }
    }
    /// Sets `y`, snapped per [`PixelSnap`] and clamped to ±[`MAX_COORDINATE`]. Non-finite
    /// values are ignored.
    #[inline]
    pub fn set_y(&mut self, y: f64) {
        if y.is_finite() && self.kind != ObjectKind::Stage {
            self.y = self.snap.apply(clamp_coordinate(y));
        }
    }
    /// `x` and `y` together: where the object sits in its parent's space.
    pub fn position(&self) -> Point {
        Point::new(self.x, self.y)
    }
    /// Sets both coordinates; see [`set_x`](Self::set_x).
    #[inline]
    pub fn set_position(&mut self, x: f64, y: f64) {
        self.set_x(x);
        self.set_y(y);
    }
    /// The snapping mode of this object's position, copied from its stage.
    pub fn pixel_snap(&self) -> PixelSnap {
        self.snap
    }

    /// Rotation in degrees, clockwise, read back in (−180, 180].
    pub fn rotation(&self) -> f64 {
        self.rotation
    }
    /// Sets the rotation in degrees; any finite value is accepted and wrapped (185 → −175).
    /// Non-finite values are ignored.
    pub fn set_rotation(&mut self, deg: f64) {
        if deg.is_finite() && self.kind != ObjectKind::Stage {
            self.rotation = normalize_degrees(deg);
        }
    }
    /// Horizontal scale, 1 = 100 %.
    pub fn scale_x(&self) -> f64 {
        self.scale_x
    }
    /// Vertical scale, 1 = 100 %.
    pub fn scale_y(&self) -> f64 {
        self.scale_y
    }
    /// Sets the horizontal scale (negative mirrors), clamped to ±[`MAX_SCALE`]. Non-finite
    /// values are ignored.
    pub fn set_scale_x(&mut self, s: f64) {
        if s.is_finite() && self.kind != ObjectKind::Stage {
            self.scale_x = clamp_scale(s);
        }
    }
    /// Sets the vertical scale (negative mirrors), clamped to ±[`MAX_SCALE`]. Non-finite
    /// values are ignored.
    pub fn set_scale_y(&mut self, s: f64) {
        if s.is_finite() && self.kind != ObjectKind::Stage {
            self.scale_y = clamp_scale(s);
        }
    }

    /// Opacity 0..1, which is the colour transform's alpha multiplier (as Flash).
    pub fn alpha(&self) -> f64 {
        self.color_transform.alpha_multiplier
    }
    /// Sets the opacity. Flash accepts values outside 0..1 and clamps only when drawing; so
    /// does this. Non-finite values are ignored.
    pub fn set_alpha(&mut self, alpha: f64) {
        if alpha.is_finite() {
            self.color_transform.alpha_multiplier = alpha;
        }
    }
    /// Whether the object and its children are drawn and can be mouse targets.
    pub fn visible(&self) -> bool {
        self.visible
    }
    /// Shows or hides the object.
    pub fn set_visible(&mut self, visible: bool) {
        self.visible = visible;
    }

    /// The local transform (Flash `transform.matrix`), composed from position, rotation,
    /// scale and any skew.
    pub fn matrix(&self) -> Matrix {
        if self.rotation == 0.0 && self.skew == 0.0 {
            return Matrix::new(self.scale_x, 0.0, 0.0, self.scale_y, self.x, self.y);
        }
        let rx = self.rotation.to_radians();
        let ry = rx + self.skew;
        let (sx, cx) = rx.sin_cos();
        let (sy, cy) = ry.sin_cos();
        Matrix::new(
            self.scale_x * cx,
            self.scale_x * sx,
            -self.scale_y * sy,
            self.scale_y * cy,
            self.x,
            self.y,
        )
    }
    /// Maps a point from the parent's space into this object's space; `None` when a zero
    /// scale collapses the transform. Unrotated objects skip the general inverse.
    pub(crate) fn parent_to_local(&self, p: Point) -> Option<Point> {
        if self.rotation == 0.0 && self.skew == 0.0 {
            if self.scale_x == 0.0 || self.scale_y == 0.0 {
                return None;
            }
            return Some(Point::new((p.x - self.x) / self.scale_x, (p.y - self.y) / self.scale_y));
        }
        self.matrix().inverse().map(|inv| inv.transform_point(p))
    }

    /// Assigns `transform.matrix`: position (snapped), rotation, scales and skew are read
    /// out of it as Flash does, the scales clamped to ±[`MAX_SCALE`] and the position to
    /// ±[`MAX_COORDINATE`]. A matrix holding NaN or infinities is ignored.
    pub fn set_matrix(&mut self, m: Matrix) {
        if !m.is_finite() || self.kind == ObjectKind::Stage {
            return;
        }
        // Scaled down first, so the column lengths of ±f64::MAX entries stay finite.
        let m = if [m.a, m.b, m.c, m.d].iter().any(|v| v.abs() > MAX_SCALE) {
            let k = MAX_SCALE / [m.a, m.b, m.c, m.d].iter().fold(0.0f64, |x, v| x.max(v.abs()));
            Matrix::new(m.a * k, m.b * k, m.c * k, m.d * k, m.tx, m.ty)
        } else {
            m
        };
        let mut sx = m.a.hypot(m.b);
        let mut sy = m.c.hypot(m.d);
        let rx = if sx == 0.0 { 0.0 } else { m.b.atan2(m.a) };
        let mut ry = if sy == 0.0 { rx } else { (-m.c).atan2(m.d) };
        if m.determinant() < 0.0 {
            // A mirror: report it as a negative scale rather than a half-turn skew.
            if sy != 0.0 {
                sy = -sy;
                ry += std::f64::consts::PI;
            } else {
                sx = -sx;
            }
        }
        let mut skew = ry - rx;
        skew =
            (skew + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        if skew.abs() < 1e-12 {
            skew = 0.0;
        }
        self.scale_x = clamp_scale(sx);
        self.scale_y = clamp_scale(sy);
        self.rotation = normalize_degrees(rx.to_degrees());
        self.skew = skew;
        self.set_x(m.tx);
        self.set_y(m.ty);
    }

    /// The colour transform (Flash `transform.colorTransform`); its alpha multiplier is `alpha`.
    pub fn color_transform(&self) -> ColorTransform {
        self.color_transform
    }
    /// Assigns the colour transform (this also sets `alpha`, as in Flash). A transform with
    /// a NaN or infinite field is ignored, as the other setters ignore such numbers.
    pub fn set_color_transform(&mut self, ct: ColorTransform) {
        if ct.fields().iter().all(|v| v.is_finite()) {
            self.color_transform = ct;
        }
    }

    /// The filter list. Read-only: assign a new list with [`set_filters`](Self::set_filters),
    /// as Flash requires.
    pub fn filters(&self) -> &[BitmapFilter] {
        &self.filters
    }
    /// Assigns the filter list.
    pub fn set_filters(&mut self, filters: Vec<BitmapFilter>) {
        self.filters = filters;
    }

    /// Whether this object can be the target of mouse events (default true). Only sprites
    /// and the stage are ever targets; for other kinds the flag is kept but has no effect.
    pub fn mouse_enabled(&self) -> bool {
        self.mouse_enabled
    }
    /// See [`mouse_enabled`](Self::mouse_enabled). A disabled sprite lets the pointer pass
    /// through its own content to whatever lies beneath.
    pub fn set_mouse_enabled(&mut self, v: bool) {
        self.mouse_enabled = v;
    }
    /// Whether children can be mouse targets (default true). When false, a hit anywhere in
    /// the subtree targets this object.
    pub fn mouse_children(&self) -> bool {
        self.mouse_children
    }
    /// See [`mouse_children`](Self::mouse_children).
    pub fn set_mouse_children(&mut self, v: bool) {
        self.mouse_children = v;
    }
    /// Whether the sprite acts as a button (hand cursor in the sandbox). Data only.
    pub fn button_mode(&self) -> bool {
        self.button_mode
    }
    /// See [`button_mode`](Self::button_mode).
    pub fn set_button_mode(&mut self, v: bool) {
        self.button_mode = v;
    }
    /// Whether two quick clicks give DOUBLE_CLICK (default false, as in Flash).
    pub fn double_click_enabled(&self) -> bool {
        self.double_click_enabled
    }
    /// See [`double_click_enabled`](Self::double_click_enabled).
    pub fn set_double_click_enabled(&mut self, v: bool) {
        self.double_click_enabled = v;
    }
    /// The object whose shape stands in for this sprite's in mouse hit tests.
    pub fn hit_area(&self) -> Option<ObjectId> {
        self.hit_area
    }
    /// Sets or clears the hit area (an id that later goes stale simply stops hitting).
    pub fn set_hit_area(&mut self, area: Option<ObjectId>) {
        self.hit_area = area;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twips_truncate_like_flash() {
        let s = PixelSnap::Twips;
        // 93.75 + (100 − 93.75)·0.5 = 96.875 → 1937 twips → 96.85000000000001.
        assert_eq!(s.apply(96.875), 96.85000000000001);
        assert_eq!(s.apply(99.975), 99.95);
        assert_eq!(s.apply(203.14159), 203.10000000000002);
        assert_eq!(s.apply(-1.07), -1.05);
        assert_eq!(s.apply(1.15), 1.1500000000000001);
        assert_eq!(PixelSnap::Exact.apply(96.875), 96.875);
        // Round trip of every snapped value is stable.
        for t in -4000..4000 {
            let v = s.apply(t as f64 * 0.05);
            assert_eq!(s.apply(v), v);
        }
    }

    #[test]
    fn rotation_reads_back_normalised() {
        let mut o = DisplayObject::new(ObjectKind::Sprite, PixelSnap::Exact);
        o.set_rotation(185.0);
        assert_eq!(o.rotation(), -175.0);
        o.set_rotation(180.0);
        assert_eq!(o.rotation(), 180.0);
        o.set_rotation(-180.0);
        assert_eq!(o.rotation(), 180.0);
        o.set_rotation(450.0);
        assert_eq!(o.rotation(), 90.0);
        o.set_rotation(f64::NAN);
        assert_eq!(o.rotation(), 90.0);
    }

    #[test]
    fn matrix_round_trip_and_decomposition() {
        let mut o = DisplayObject::new(ObjectKind::Sprite, PixelSnap::Exact);
        let a = 30f64.to_radians();
        o.set_matrix(Matrix::new(a.cos(), a.sin(), -a.sin(), a.cos(), 275.0, 200.0));
        assert_eq!((o.x(), o.y()), (275.0, 200.0));
        assert!((o.rotation() - 30.0).abs() < 1e-12);
        assert!((o.scale_x() - 1.0).abs() < 1e-12 && (o.scale_y() - 1.0).abs() < 1e-12);
        o.set_matrix(Matrix::scaling(2.0, -3.0));
        assert!((o.scale_x() - 2.0).abs() < 1e-12 && (o.scale_y() + 3.0).abs() < 1e-12);
        let m = o.matrix();
        assert!((m.a - 2.0).abs() < 1e-12 && (m.d + 3.0).abs() < 1e-12 && m.c.abs() < 1e-12);
        let skewed = Matrix::new(1.0, 0.0, 0.5, 1.0, 0.0, 0.0);
        o.set_matrix(skewed);
        let back = o.matrix();
        for (u, v) in [(back.a, 1.0), (back.b, 0.0), (back.c, 0.5), (back.d, 1.0)] {
            assert!((u - v).abs() < 1e-12, "{back:?}");
        }
        o.set_matrix(Matrix::new(f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0));
        assert!((o.matrix().c - 0.5).abs() < 1e-12);
    }

    #[test]
    fn alpha_is_the_alpha_multiplier_and_nan_is_ignored() {
        let mut o = DisplayObject::new(ObjectKind::Shape, PixelSnap::Twips);
        o.set_alpha(0.5);
        assert_eq!(o.color_transform().alpha_multiplier, 0.5);
        o.set_alpha(f64::INFINITY);
        assert_eq!(o.alpha(), 0.5);
        o.set_x(f64::NAN);
        assert_eq!(o.x(), 0.0);
    }
}
