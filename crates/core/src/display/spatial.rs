//! Coordinates, bounds and hit tests over the tree, all with explicit stacks.

use super::{DisplayError, DisplayList, MAX_SCALE, ObjectId, ObjectKind};
use crate::geom::{Matrix, Point, Rectangle};

/// The axis-aligned box around `r` transformed by `m` (Flash's loose bounds rule).
pub(crate) fn transform_rect(m: &Matrix, r: Rectangle) -> Rectangle {
    let corners = [
        Point::new(r.left(), r.top()),
        Point::new(r.right(), r.top()),
        Point::new(r.left(), r.bottom()),
        Point::new(r.right(), r.bottom()),
    ];
    let p = corners.map(|c| m.transform_point(c));
    let (mut l, mut t, mut rr, mut b) = (p[0].x, p[0].y, p[0].x, p[0].y);
    for q in &p[1..] {
        l = l.min(q.x);
        t = t.min(q.y);
        rr = rr.max(q.x);
        b = b.max(q.y);
    }
    Rectangle::from_edges(l, t, rr, b)
}

/// Union by edges, so zero-height boxes (an unstroked horizontal line) still count.
/// A TextField's box in its local space (an auto-sized box may have grown leftwards).
pub(crate) fn text_box(t: &crate::text::TextField) -> Rectangle {
    Rectangle::new(t.x_shift(), 0.0, t.width(), t.height())
}

fn union(a: Option<Rectangle>, b: Option<Rectangle>) -> Option<Rectangle> {
    match (a, b) {
        (None, x) | (x, None) => x,
        (Some(a), Some(b)) => Some(Rectangle::from_edges(
            a.left().min(b.left()),
            a.top().min(b.top()),
            a.right().max(b.right()),
            a.bottom().max(b.bottom()),
        )),
    }
}

/// Inclusive containment: edges count, as Flash's bounds hit tests.
fn contains_inclusive(r: &Rectangle, p: Point) -> bool {
    p.x >= r.left() && p.x <= r.right() && p.y >= r.top() && p.y <= r.bottom()
}

impl DisplayList {
    /// The local transform of `id` (Flash `transform.matrix`).
    pub fn matrix(&self, id: ObjectId) -> Result<Matrix, DisplayError> {
        Ok(self.get(id)?.matrix())
    }

    /// Assigns `transform.matrix`; see [`DisplayObject::set_matrix`](super::DisplayObject::set_matrix).
    pub fn set_matrix(&mut self, id: ObjectId, m: Matrix) -> Result<(), DisplayError> {
        self.get_mut(id)?.set_matrix(m);
        Ok(())
    }

    /// The local-to-stage transform (Flash `transform.concatenatedMatrix`): the object's own
    /// matrix followed by each ancestor's. For a detached branch it maps to the branch top.
    pub fn concatenated_matrix(&self, id: ObjectId) -> Result<Matrix, DisplayError> {
        let o = self.get(id)?;
        let mut m = o.matrix();
        let mut cur = o.parent;
        while let Some(p) = cur {
            let po = &self.objects[p];
            m = m.then(&po.matrix());
            cur = po.parent;
        }
        Ok(m)
    }

    /// Converts a point from `id`'s local space to stage space.
    pub fn local_to_global(&self, id: ObjectId, p: Point) -> Result<Point, DisplayError> {
        Ok(self.concatenated_matrix(id)?.transform_point(p))
    }

    /// Converts a stage point into `id`'s local space, through the full inverse of the
    /// concatenated transform (rotation and scale included).
    ///
    /// # Errors
    /// A stale id, or `NotInvertible` when a scale on the path is 0.
    pub fn global_to_local(&self, id: ObjectId, p: Point) -> Result<Point, DisplayError> {
        let inv = self.concatenated_matrix(id)?.inverse().ok_or(DisplayError::NotInvertible)?;
        Ok(inv.transform_point(p))
    }

    /// The last known pointer position in stage pixels ((0, 0) until the pointer moves).
    pub fn mouse_position(&self) -> Point {
        self.mouse
    }

    /// Sets the pointer position the `mouse_x`/`mouse_y` getters use. The stage does this
    /// from injected input; call it directly only in headless set-ups.
    pub fn set_mouse_position(&mut self, p: Point) {
        if p.is_finite() {
            self.mouse = p;
        }
    }

    /// The pointer's x in `id`'s local space (Flash `mouseX`).
    pub fn mouse_x(&self, id: ObjectId) -> Result<f64, DisplayError> {
        Ok(self.global_to_local(id, self.mouse)?.x)
    }

    /// The pointer's y in `id`'s local space (Flash `mouseY`).
    pub fn mouse_y(&self, id: ObjectId) -> Result<f64, DisplayError> {
        Ok(self.global_to_local(id, self.mouse)?.y)
    }

    pub(super) fn own_content(&self, id: ObjectId, strokes: bool) -> Option<Rectangle> {
        let o = &self.objects[id];
        match o.kind {
            ObjectKind::Bitmap => {
                o.bitmap.map(|b| Rectangle::new(0.0, 0.0, f64::from(b.width), f64::from(b.height)))
            }
            ObjectKind::TextField => o.text.as_deref().map(text_box),
            ObjectKind::Stage => None,
            _ if strokes => o.graphics.bounds(),
            _ => o.graphics.rect(),
        }
    }

    pub(super) fn own_hit(&self, id: ObjectId, local: Point) -> bool {
        let o = &self.objects[id];
        match o.kind {
            ObjectKind::Bitmap => o.bitmap.is_some_and(|b| {
                Rectangle::new(0.0, 0.0, f64::from(b.width), f64::from(b.height))
                    .contains_point(local)
            }),
            ObjectKind::TextField => {
                o.text.as_deref().is_some_and(|t| text_box(t).contains_point(local))
            }
            ObjectKind::Stage => false,
            _ => !o.graphics.is_empty() && o.graphics.hit_test(local),
        }
    }

    /// The box around `id`'s content and all descendants, in `id`'s local space; `None` when
    /// nothing is drawn anywhere in the branch. Invisible children count, as in Flash.
    pub fn content_bounds(
        &self,
        id: ObjectId,
        strokes: bool,
    ) -> Result<Option<Rectangle>, DisplayError> {
        self.get(id)?;
        struct Frame {
            id: ObjectId,
            next: usize,
            acc: Option<Rectangle>,
        }
        let mut stack = vec![Frame { id, next: 0, acc: self.own_content(id, strokes) }];
        loop {
            let top = stack.last_mut().expect("stack holds the start frame until it returns");
            let children = &self.objects[top.id].children;
            if top.next < children.len() {
                let c = children[top.next];
                top.next += 1;
                stack.push(Frame { id: c, next: 0, acc: self.own_content(c, strokes) });
                continue;
            }
            let done = stack.pop().expect("just looked at it");
            let Some(parent) = stack.last_mut() else {
                return Ok(done.acc);
            };
            let m = self.objects[done.id].matrix();
            parent.acc = union(parent.acc, done.acc.map(|r| transform_rect(&m, r)));
        }
    }

    fn bounds_in(
        &self,
        id: ObjectId,
        space: ObjectId,
        strokes: bool,
    ) -> Result<Rectangle, DisplayError> {
        let local = self.content_bounds(id, strokes)?;
        let to_space = if space == id {
            Matrix::IDENTITY
        } else {
            let inv =
                self.concatenated_matrix(space)?.inverse().ok_or(DisplayError::NotInvertible)?;
            self.concatenated_matrix(id)?.then(&inv)
        };
        Ok(local.map(|r| transform_rect(&to_space, r)).unwrap_or_default())
    }

    /// Flash `getBounds(space)`: the box around `id`'s local bounds (strokes included)
    /// transformed into `space`'s coordinates. An empty branch gives an all-zero rectangle.
    ///
    /// # Errors
    /// A stale id, or `NotInvertible` when `space` has a zero scale.
    pub fn get_bounds(&self, id: ObjectId, space: ObjectId) -> Result<Rectangle, DisplayError> {
        self.bounds_in(id, space, true)
    }

    /// Flash `getRect(space)`: as [`get_bounds`](Self::get_bounds) without strokes.
    ///
    /// # Errors
    /// As `get_bounds`.
    pub fn get_rect(&self, id: ObjectId, space: ObjectId) -> Result<Rectangle, DisplayError> {
        self.bounds_in(id, space, false)
    }

    fn parent_space_bounds(
        &self,
        id: ObjectId,
    ) -> Result<(Rectangle, Option<Rectangle>), DisplayError> {
        let local = self.content_bounds(id, true)?;
        let m = self.objects[id].matrix();
        Ok((local.map(|r| transform_rect(&m, r)).unwrap_or_default(), local))
    }

    /// Width of the bounds in the parent's space, strokes included (Flash `width`).
    pub fn width(&self, id: ObjectId) -> Result<f64, DisplayError> {
        Ok(self.parent_space_bounds(id)?.0.width)
    }

    /// Height of the bounds in the parent's space (Flash `height`).
    pub fn height(&self, id: ObjectId) -> Result<f64, DisplayError> {
        Ok(self.parent_space_bounds(id)?.0.height)
    }

    /// Sets `width` by rescaling, as Flash: unrotated, `scale_x = w / local width`. When the
    /// object is rotated, the scale of the axis that contributes more to the parent-space
    /// width is solved for, keeping the other one. An empty object, a negative or non-finite
    /// `w` are silent no-ops; the scale solved for is clamped to [`MAX_SCALE`].
    pub fn set_width(&mut self, id: ObjectId, w: f64) -> Result<(), DisplayError> {
        self.set_extent(id, w, true)
    }

    /// Sets `height` by rescaling; see [`set_width`](Self::set_width).
    pub fn set_height(&mut self, id: ObjectId, h: f64) -> Result<(), DisplayError> {
        self.set_extent(id, h, false)
    }

    fn set_extent(
        &mut self,
        id: ObjectId,
        target: f64,
        horizontal: bool,
    ) -> Result<(), DisplayError> {
        let (_, local) = self.parent_space_bounds(id)?;
        let Some(local) = local else { return Ok(()) };
        if !target.is_finite() || target < 0.0 {
            return Ok(());
        }
        self.touch();
        let o = &mut self.objects[id];
        let rad = o.rotation.to_radians();
        let (s, c) = (rad.sin().abs(), rad.cos().abs());
        let (lw, lh) = (local.width, local.height);
        // parent width = c·|sx|·lw + s·|sy|·lh ; parent height = s·|sx|·lw + c·|sy|·lh
        let (own_coef, other_coef, own_len, other_len) =
            if horizontal { (c, s, lw, lh) } else { (c, s, lh, lw) };
        let (mine, theirs) =
            if horizontal { (o.scale_x, o.scale_y) } else { (o.scale_y, o.scale_x) };
        let via_own = own_coef * own_len;
        let via_other = other_coef * other_len;
        if via_own >= via_other && via_own > 0.0 {
            // A tiny shape stretched to a huge size would need an infinite scale.
            let mag = ((target - via_other * theirs.abs()) / via_own).clamp(0.0, MAX_SCALE);
            let v = if mine < 0.0 { -mag } else { mag };
            if horizontal { o.scale_x = v } else { o.scale_y = v }
        } else if via_other > 0.0 {
            let mag = ((target - via_own * mine.abs()) / via_other).clamp(0.0, MAX_SCALE);
            let v = if theirs < 0.0 { -mag } else { mag };
            if horizontal { o.scale_y = v } else { o.scale_x = v }
        }
        Ok(())
    }

    /// Flash `hitTestObject`: whether the stage-space bounds of `a` and `b` overlap, edges
    /// touching included. An empty object hits nothing.
    pub fn hit_test_object(&self, a: ObjectId, b: ObjectId) -> Result<bool, DisplayError> {
        let ba = self.world_bounds(a)?;
        let bb = self.world_bounds(b)?;
        Ok(match (ba, bb) {
            (Some(p), Some(q)) => {
                p.left() <= q.right()
                    && q.left() <= p.right()
                    && p.top() <= q.bottom()
                    && q.top() <= p.bottom()
            }
            _ => false,
        })
    }

    fn world_bounds(&self, id: ObjectId) -> Result<Option<Rectangle>, DisplayError> {
        let local = self.content_bounds(id, true)?;
        let m = self.concatenated_matrix(id)?;
        Ok(local.map(|r| transform_rect(&m, r)))
    }

    /// Flash `hitTestPoint(x, y, shapeFlag)` with (x, y) in stage coordinates. Without
    /// `shape_flag`: inside the stage-space bounds (edges included). With it: inside the drawn
    /// shape of the object or any descendant (fills and strokes; `visible` is ignored, as in
    /// Flash); an object that is not on the stage never hits.
    pub fn hit_test_point(
        &self,
        id: ObjectId,
        x: f64,
        y: f64,
        shape_flag: bool,
    ) -> Result<bool, DisplayError> {
        let p = Point::new(x, y);
        if !shape_flag {
            return Ok(self.world_bounds(id)?.is_some_and(|r| contains_inclusive(&r, p)));
        }
        if !self.is_on_stage(id)? {
            return Ok(false);
        }
        let Ok(local) = self.global_to_local(id, p) else { return Ok(false) };
        Ok(self.shape_hit_subtree(id, local, false))
    }

    /// Whether any object in the branch (`id` included) has content under `local` (a point in
    /// `id`'s space); `visible_only` prunes hidden subtrees.
    fn shape_hit_subtree(&self, id: ObjectId, local: Point, visible_only: bool) -> bool {
        let mut stack = vec![(id, local)];
        while let Some((n, p)) = stack.pop() {
            let o = &self.objects[n];
            if visible_only && !o.visible {
                continue;
            }
            if self.own_hit(n, p) {
                return true;
            }
            for &c in &o.children {
                if let Some(q) = self.objects[c].parent_to_local(p) {
                    stack.push((c, q));
                }
            }
        }
        false
    }

    /// Flash `getObjectsUnderPoint`: every visible descendant of `parent` whose own content
    /// lies under the stage point `p`, in render order (bottom first).
    ///
    /// # Errors
    /// A stale id, a non-container, or `NotInvertible` for a zero-scale `parent`.
    pub fn get_objects_under_point(
        &self,
        parent: ObjectId,
        p: Point,
    ) -> Result<Vec<ObjectId>, DisplayError> {
        self.num_children(parent)?;
        let local = self.global_to_local(parent, p)?;
        let mut out = Vec::new();
        let mut stack: Vec<(ObjectId, Point)> = Vec::new();
        let push_children = |stack: &mut Vec<(ObjectId, Point)>, n: ObjectId, q: Point| {
            for &c in self.objects[n].children.iter().rev() {
                if let Some(local) = self.objects[c].parent_to_local(q) {
                    stack.push((c, local));
                }
            }
        };
        push_children(&mut stack, parent, local);
        while let Some((n, q)) = stack.pop() {
            if !self.objects[n].visible {
                continue;
            }
            if self.own_hit(n, q) {
                out.push(n);
            }
            push_children(&mut stack, n, q);
        }
        Ok(out)
    }

    /// The mouse target under the stage point `p`: the topmost visible content, resolved to
    /// the sprite that receives the event under Flash's rules (`mouse_enabled`,
    /// `mouse_children`, `hit_area`). The stage root when nothing else is hit.
    ///
    /// Answered from the spatial index when it is current for this tree (see
    /// [`update_mouse_index`](Self::update_mouse_index)), else by walking every object; both
    /// give the same object.
    pub fn mouse_target(&self, p: Point) -> ObjectId {
        self.indexed_mouse_target(p).unwrap_or_else(|| self.mouse_target_walk(p))
    }

    /// Whether the sprite `id`, tested as a whole, is hit: its live `hit_area`'s shape at the
    /// stage point `p` (hidden or not, as Flash), else its own visible branch at `local`.
    pub(super) fn whole_sprite_hit(&self, id: ObjectId, p: Point, local: Point) -> bool {
        match self.objects[id].hit_area {
            Some(area) if self.is_alive(area) => {
                self.global_to_local(area, p).is_ok_and(|q| self.shape_hit_subtree(area, q, false))
            }
            _ => self.shape_hit_subtree(id, local, true),
        }
    }

    /// [`mouse_target`](Self::mouse_target) by testing every object, top down.
    pub(super) fn mouse_target_walk(&self, p: Point) -> ObjectId {
        struct Frame {
            id: ObjectId,
            enabled: bool,
            next: usize,
            local: Point,
        }
        let root = self.root();
        let mut stack = vec![Frame {
            id: root,
            enabled: true,
            next: self.objects[root].children.len(),
            local: p,
        }];
        while let Some(top) = stack.last_mut() {
            if top.next == 0 {
                let done = stack.pop().expect("non-empty");
                if done.enabled && done.id != root && self.own_hit(done.id, done.local) {
                    return done.id;
                }
                continue;
            }
            top.next -= 1;
            let (parent_enabled, parent, q) = (top.enabled, top.id, top.local);
            let c = self.objects[parent].children[top.next];
            let co = &self.objects[c];
            if !co.visible {
                continue;
            }
            let Some(local) = co.parent_to_local(q) else { continue };
            if co.kind.is_interactive() {
                if co.mouse_enabled && (!co.mouse_children || co.hit_area.is_some()) {
                    if self.whole_sprite_hit(c, p, local) {
                        return c;
                    }
                } else if co.mouse_children {
                    stack.push(Frame {
                        id: c,
                        enabled: co.mouse_enabled,
                        next: co.children.len(),
                        local,
                    });
                }
            } else if parent_enabled && self.own_hit(c, local) {
                // A Shape or Bitmap is part of its container's content.
                return parent;
            }
        }
        root
    }
}
