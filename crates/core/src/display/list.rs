//! The arena and Flash's container methods, with their runtime errors as `Result`s.

use super::{BitmapRef, DisplayObject, ObjectId, ObjectKind, PixelSnap};
use crate::events::EventType;
use crate::geom::Point;
use slotmap::DenseSlotMap;
use std::fmt;
use std::ops::{Bound, RangeBounds};

/// Why a display-list operation failed; the Flash error it stands for is named in each case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum DisplayError {
    /// The id belongs to a disposed object.
    StaleId,
    /// The object is not a container (Shapes and Bitmaps hold no children).
    NotAContainer,
    /// An object cannot be added as a child of itself (Flash ArgumentError #2024).
    AddToSelf,
    /// The child is an ancestor of the container: adding it would make a cycle (#2150).
    AddAncestor,
    /// The stage cannot be a child of anything.
    AddStage,
    /// The object is not a child of this container (#2025).
    NotAChild,
    /// An index outside the valid range (RangeError #2006).
    IndexOutOfRange {
        /// The index asked for.
        index: usize,
        /// The number of valid positions: `0..len` (or `0..=len` when inserting).
        len: usize,
    },
    /// A transform on the path collapses space (scale 0), so the inverse does not exist.
    NotInvertible,
    /// The stage root cannot be disposed.
    DisposeStage,
}

impl fmt::Display for DisplayError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DisplayError::StaleId => {
                write!(f, "display object id is stale: the object was disposed")
            }
            DisplayError::NotAContainer => {
                write!(
                    f,
                    "the object is not a container (only sprites and the stage hold children)"
                )
            }
            DisplayError::AddToSelf => write!(f, "an object cannot be added as a child of itself"),
            DisplayError::AddAncestor => write!(
                f,
                "an object cannot be added as a child of one of its own descendants (it would make a cycle)"
            ),
            DisplayError::AddStage => write!(f, "the stage cannot be added as a child"),
            DisplayError::NotAChild => {
                write!(f, "the supplied display object must be a child of the container")
            }
            DisplayError::IndexOutOfRange { index, len } => {
                write!(f, "the supplied index {index} is out of bounds (valid: below {len})")
            }
            DisplayError::NotInvertible => write!(
                f,
                "a transform on the object's path has scale 0, so there is no inverse transform"
            ),
            DisplayError::DisposeStage => write!(f, "the stage root cannot be disposed"),
        }
    }
}

impl std::error::Error for DisplayError {}

/// A tree change waiting to be dispatched by the stage.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TreeEvent {
    /// ADDED, REMOVED, ADDED_TO_STAGE or REMOVED_FROM_STAGE.
    pub(crate) kind: EventType,
    /// The object the event is about.
    pub(crate) target: ObjectId,
    /// Its ancestors at the time of the change, nearest first (the capture/bubble path of
    /// ADDED and REMOVED; empty for the stage events, which do not bubble).
    pub(crate) path: Vec<ObjectId>,
}

/// The arena of display objects and the tree rooted at the stage.
#[derive(Debug, Clone)]
pub struct DisplayList {
    /// Dense: the objects lie packed in creation order and an id is checked against an
    /// 8-byte slot of its own, so a frame that moves and lists 100,000 objects reads
    /// consecutive memory instead of an extra cache line per object for the check.
    pub(crate) objects: DenseSlotMap<ObjectId, DisplayObject>,
    root: ObjectId,
    snap: PixelSnap,
    pub(crate) mouse: Point,
    pending: Vec<TreeEvent>,
    watch: [bool; 4],
    /// Bumped by every change that can move what the pointer hits (mutable access to any
    /// object, any container change), so the hit index knows when it is stale.
    pub(crate) revision: u64,
    pub(crate) hit_index: super::hit_index::HitIndex,
}

impl Default for DisplayList {
    fn default() -> Self {
        DisplayList::new()
    }
}

const WATCHED: [EventType; 4] =
    [EventType::Added, EventType::Removed, EventType::AddedToStage, EventType::RemovedFromStage];

impl DisplayList {
    /// A list holding only the stage root, with twip snapping on.
    pub fn new() -> Self {
        let mut objects = DenseSlotMap::with_key();
        let root = objects.insert(DisplayObject::new(ObjectKind::Stage, PixelSnap::Twips));
        DisplayList {
            objects,
            root,
            snap: PixelSnap::Twips,
            mouse: Point::ZERO,
            pending: Vec::new(),
            watch: [false; 4],
            revision: 0,
            hit_index: Default::default(),
        }
    }

    /// The stage root, which is always on the list.
    pub fn root(&self) -> ObjectId {
        self.root
    }

    /// Number of live objects, the stage included.
    pub fn len(&self) -> usize {
        self.objects.len()
    }

    /// Always false: the stage root is always there.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Whether the id still refers to a live object.
    pub fn is_alive(&self, id: ObjectId) -> bool {
        self.objects.contains_key(id)
    }

    /// How new position values are snapped.
    pub fn pixel_snap(&self) -> PixelSnap {
        self.snap
    }

    /// Switches snapping for every object; positions already stored keep their values, and
    /// later sets follow the new mode.
    pub fn set_pixel_snap(&mut self, snap: PixelSnap) {
        self.snap = snap;
        for o in self.objects.values_mut() {
            o.snap = snap;
        }
    }

    /// Creates a detached object of `kind` (a second stage is refused: `AddStage`).
    pub fn create(&mut self, kind: ObjectKind) -> Result<ObjectId, DisplayError> {
        if kind == ObjectKind::Stage {
            return Err(DisplayError::AddStage);
        }
        Ok(self.objects.insert(DisplayObject::new(kind, self.snap)))
    }

    /// A new, detached `Sprite` at (0, 0): it exists but is not drawn until added.
    pub fn create_sprite(&mut self) -> ObjectId {
        self.objects.insert(DisplayObject::new(ObjectKind::Sprite, self.snap))
    }

    /// A new, detached `Shape`.
    pub fn create_shape(&mut self) -> ObjectId {
        self.objects.insert(DisplayObject::new(ObjectKind::Shape, self.snap))
    }

    /// A new, detached `TextField`: empty, 100×100, black 12-px text.
    pub fn create_text_field(&mut self) -> ObjectId {
        self.objects.insert(DisplayObject::new(ObjectKind::TextField, self.snap))
    }

    /// A new, detached `Bitmap` showing `bitmap`.
    pub fn create_bitmap(&mut self, bitmap: BitmapRef) -> ObjectId {
        let mut o = DisplayObject::new(ObjectKind::Bitmap, self.snap);
        o.bitmap = Some(bitmap);
        self.objects.insert(o)
    }

    /// Read access to an object's properties.
    #[inline]
    pub fn get(&self, id: ObjectId) -> Result<&DisplayObject, DisplayError> {
        self.objects.get(id).ok_or(DisplayError::StaleId)
    }

    /// Write access to an object's properties. Counts as a change to the tree (the pointer's
    /// hit index is rebuilt before it is used again), whether or not anything is written.
    #[inline]
    pub fn get_mut(&mut self, id: ObjectId) -> Result<&mut DisplayObject, DisplayError> {
        self.touch();
        self.objects.get_mut(id).ok_or(DisplayError::StaleId)
    }

    /// Records a change that may alter what the pointer hits.
    pub(crate) fn touch(&mut self) {
        self.revision = self.revision.wrapping_add(1);
    }

    fn container(&self, id: ObjectId) -> Result<&DisplayObject, DisplayError> {
        let o = self.get(id)?;
        if o.kind.is_container() { Ok(o) } else { Err(DisplayError::NotAContainer) }
    }

    /// The parent of `id` (`None` when detached, and for the stage).
    pub fn parent(&self, id: ObjectId) -> Result<Option<ObjectId>, DisplayError> {
        Ok(self.get(id)?.parent)
    }

    /// Whether `id` is on the display list (the stage root is among its ancestors, or it is
    /// the root).
    pub fn is_on_stage(&self, id: ObjectId) -> Result<bool, DisplayError> {
        let mut cur = id;
        self.get(id)?;
        while let Some(p) = self.objects[cur].parent {
            cur = p;
        }
        Ok(cur == self.root)
    }

    /// Whether `node` lies strictly below `ancestor`, walking up without allocating.
    fn is_descendant(&self, node: ObjectId, ancestor: ObjectId) -> bool {
        let mut cur = self.objects.get(node).and_then(|o| o.parent);
        while let Some(c) = cur {
            if c == ancestor {
                return true;
            }
            cur = self.objects[c].parent;
        }
        false
    }

    /// Ancestors of `id`, nearest first.
    pub fn ancestors(&self, id: ObjectId) -> Result<Vec<ObjectId>, DisplayError> {
        let mut out = Vec::new();
        let mut cur = self.get(id)?.parent;
        while let Some(p) = cur {
            out.push(p);
            cur = self.objects[p].parent;
        }
        Ok(out)
    }

    /// `id` and all its descendants, in render order (pre-order, bottom child first).
    pub fn subtree(&self, id: ObjectId) -> Result<Vec<ObjectId>, DisplayError> {
        self.get(id)?;
        let mut out = Vec::new();
        let mut stack = vec![id];
        while let Some(n) = stack.pop() {
            out.push(n);
            stack.extend(self.objects[n].children.iter().rev().copied());
        }
        Ok(out)
    }

    // ---- container methods -------------------------------------------------------------

    /// Number of children of a container (Flash `numChildren`).
    pub fn num_children(&self, parent: ObjectId) -> Result<usize, DisplayError> {
        Ok(self.container(parent)?.children.len())
    }

    /// Adds `child` on top of `parent`'s children. A child that already has a parent is
    /// moved (one parent only, keeping its local x/y, so its stage position jumps by the
    /// parents' offset); re-adding to the same parent moves it to the top and records
    /// no ADDED/REMOVED (it never left).
    ///
    /// # Errors
    /// A stale id, a non-container parent, adding an object to itself or to one of its own
    /// descendants, adding the stage.
    pub fn add_child(&mut self, parent: ObjectId, child: ObjectId) -> Result<(), DisplayError> {
        let n = self.num_children(parent)?;
        let same = self.get(child)?.parent == Some(parent);
        self.add_child_at(parent, child, if same { n - 1 } else { n })
    }

    /// Inserts `child` at `index` (0 = bottom) in `parent`; later children shift up.
    ///
    /// # Errors
    /// As [`add_child`](Self::add_child), plus `IndexOutOfRange` when `index > num_children`
    /// (for a child already in `parent`, when `index >= num_children`).
    pub fn add_child_at(
        &mut self,
        parent: ObjectId,
        child: ObjectId,
        index: usize,
    ) -> Result<(), DisplayError> {
        let len = self.container(parent)?.children.len();
        let c = self.get(child)?;
        if c.kind == ObjectKind::Stage {
            return Err(DisplayError::AddStage);
        }
        if child == parent {
            return Err(DisplayError::AddToSelf);
        }
        let old_parent = c.parent;
        if old_parent == Some(parent) {
            if index >= len {
                return Err(DisplayError::IndexOutOfRange { index, len });
            }
            let list = &mut self.objects[parent].children;
            let from = list.iter().position(|&k| k == child).ok_or(DisplayError::NotAChild)?;
            let moved = list.remove(from);
            list.insert(index, moved);
            self.touch();
            return Ok(());
        }
        if index > len {
            return Err(DisplayError::IndexOutOfRange { index, len: len + 1 });
        }
        // A childless object cannot be anyone's ancestor: skipping the walk keeps building a
        // deep chain linear.
        if !self.objects[child].children.is_empty() && self.is_descendant(parent, child) {
            return Err(DisplayError::AddAncestor);
        }
        if let Some(op) = old_parent {
            self.detach(op, child);
        }
        self.objects[parent].children.insert(index, child);
        self.objects[child].parent = Some(parent);
        self.touch();
        self.record_added(child);
        Ok(())
    }

    /// Removes `child` from `parent` without destroying it: its graphics and properties are
    /// kept for when it is added again.
    ///
    /// # Errors
    /// A stale id, a non-container, or `NotAChild`.
    pub fn remove_child(&mut self, parent: ObjectId, child: ObjectId) -> Result<(), DisplayError> {
        self.container(parent)?;
        if self.get(child)?.parent != Some(parent) {
            return Err(DisplayError::NotAChild);
        }
        self.detach(parent, child);
        Ok(())
    }

    /// Removes and returns the child at `index`.
    ///
    /// # Errors
    /// A stale id, a non-container, or `IndexOutOfRange`.
    pub fn remove_child_at(
        &mut self,
        parent: ObjectId,
        index: usize,
    ) -> Result<ObjectId, DisplayError> {
        let child = self.get_child_at(parent, index)?;
        self.detach(parent, child);
        Ok(child)
    }

    /// Removes the children whose indices fall in `range` (Flash `removeChildren(begin, end)`,
    /// but with a Rust range: `..` removes all, `1..3` removes indices 1 and 2).
    ///
    /// # Errors
    /// A stale id, a non-container, or `IndexOutOfRange` when the range reaches past the last
    /// child or starts after it ends.
    pub fn remove_children(
        &mut self,
        parent: ObjectId,
        range: impl RangeBounds<usize>,
    ) -> Result<Vec<ObjectId>, DisplayError> {
        let len = self.num_children(parent)?;
        let start = match range.start_bound() {
            Bound::Included(&s) => s,
            Bound::Excluded(&s) => s.saturating_add(1),
            Bound::Unbounded => 0,
        };
        let end = match range.end_bound() {
            Bound::Included(&e) => e.saturating_add(1),
            Bound::Excluded(&e) => e,
            Bound::Unbounded => len,
        };
        if end > len {
            return Err(DisplayError::IndexOutOfRange { index: end - 1, len });
        }
        if start > end {
            return Err(DisplayError::IndexOutOfRange { index: start, len: end });
        }
        let removed: Vec<ObjectId> = self.objects[parent].children[start..end].to_vec();
        if self.watching_removals() {
            for &c in &removed {
                self.detach(parent, c);
            }
        } else {
            self.objects[parent].children.drain(start..end);
            self.touch();
            for &c in &removed {
                self.objects[c].parent = None;
            }
        }
        Ok(removed)
    }

    /// The child at `index` (0 = bottom).
    ///
    /// # Errors
    /// A stale id, a non-container, or `IndexOutOfRange`.
    pub fn get_child_at(&self, parent: ObjectId, index: usize) -> Result<ObjectId, DisplayError> {
        let children = &self.container(parent)?.children;
        children
            .get(index)
            .copied()
            .ok_or(DisplayError::IndexOutOfRange { index, len: children.len() })
    }

    /// The first child (bottom up) whose `name` equals `name`, or `None` (as Flash's null).
    ///
    /// # Errors
    /// A stale id or a non-container.
    pub fn get_child_by_name(
        &self,
        parent: ObjectId,
        name: &str,
    ) -> Result<Option<ObjectId>, DisplayError> {
        let children = &self.container(parent)?.children;
        Ok(children.iter().copied().find(|&c| self.objects[c].name == name))
    }

    /// The index of `child` in `parent`.
    ///
    /// # Errors
    /// A stale id, a non-container, or `NotAChild`.
    pub fn get_child_index(
        &self,
        parent: ObjectId,
        child: ObjectId,
    ) -> Result<usize, DisplayError> {
        let p = self.container(parent)?;
        if self.get(child)?.parent != Some(parent) {
            return Err(DisplayError::NotAChild);
        }
        p.children.iter().position(|&c| c == child).ok_or(DisplayError::NotAChild)
    }

    /// Moves `child` to `index`, shifting the others; indices stay contiguous. Looping
    /// `set_child_index(sorted[i], i)` leaves the display order equal to `sorted` (ch. 15).
    ///
    /// # Errors
    /// A stale id, a non-container, `NotAChild`, or `IndexOutOfRange` (`index >= num_children`).
    pub fn set_child_index(
        &mut self,
        parent: ObjectId,
        child: ObjectId,
        index: usize,
    ) -> Result<(), DisplayError> {
        let from = self.get_child_index(parent, child)?;
        let list = &mut self.objects[parent].children;
        let len = list.len();
        if index >= len {
            return Err(DisplayError::IndexOutOfRange { index, len });
        }
        if from < index {
            list[from..=index].rotate_left(1);
        } else if from > index {
            list[index..=from].rotate_right(1);
        }
        self.touch();
        Ok(())
    }

    /// Swaps the positions of two children.
    ///
    /// # Errors
    /// A stale id, a non-container, or `NotAChild` for either.
    pub fn swap_children(
        &mut self,
        parent: ObjectId,
        a: ObjectId,
        b: ObjectId,
    ) -> Result<(), DisplayError> {
        let i = self.get_child_index(parent, a)?;
        let j = self.get_child_index(parent, b)?;
        self.objects[parent].children.swap(i, j);
        self.touch();
        Ok(())
    }

    /// Swaps the children at two indices.
    ///
    /// # Errors
    /// A stale id, a non-container, or `IndexOutOfRange` for either.
    pub fn swap_children_at(
        &mut self,
        parent: ObjectId,
        i: usize,
        j: usize,
    ) -> Result<(), DisplayError> {
        self.get_child_at(parent, i)?;
        self.get_child_at(parent, j)?;
        self.objects[parent].children.swap(i, j);
        self.touch();
        Ok(())
    }

    /// Whether `other` is `parent` itself or one of its descendants (Flash `contains`).
    ///
    /// # Errors
    /// A stale id or a non-container.
    pub fn contains(&self, parent: ObjectId, other: ObjectId) -> Result<bool, DisplayError> {
        self.container(parent)?;
        self.get(other)?;
        let mut cur = Some(other);
        while let Some(c) = cur {
            if c == parent {
                return Ok(true);
            }
            cur = self.objects[c].parent;
        }
        Ok(false)
    }

    /// Destroys `id` and all its descendants (Flash would leave them to the garbage
    /// collector). It is first removed from its parent; every id in the branch goes stale.
    /// Returns the disposed ids.
    ///
    /// # Errors
    /// A stale id, or `DisposeStage` for the root.
    pub fn dispose(&mut self, id: ObjectId) -> Result<Vec<ObjectId>, DisplayError> {
        if id == self.root {
            return Err(DisplayError::DisposeStage);
        }
        if let Some(p) = self.get(id)?.parent {
            self.detach(p, id);
        }
        let ids = self.subtree(id)?;
        for &k in &ids {
            self.objects.remove(k);
        }
        self.touch();
        Ok(ids)
    }

    // ---- tree events ----------------------------------------------------------------------

    /// Tells the list which tree events someone listens to; others are not recorded.
    pub(crate) fn set_watch(&mut self, kind: EventType, on: bool) {
        if let Some(i) = WATCHED.iter().position(|&k| k == kind) {
            self.watch[i] = on;
        }
    }

    fn watching_removals(&self) -> bool {
        self.watch[1] || self.watch[3]
    }

    /// Takes the recorded tree events, oldest first.
    pub(crate) fn take_tree_events(&mut self) -> Vec<TreeEvent> {
        std::mem::take(&mut self.pending)
    }

    /// Whether tree events are waiting.
    pub(crate) fn has_tree_events(&self) -> bool {
        !self.pending.is_empty()
    }

    fn detach(&mut self, parent: ObjectId, child: ObjectId) {
        if self.watch[1] {
            let path = self.ancestors(child).unwrap_or_default();
            self.pending.push(TreeEvent { kind: EventType::Removed, target: child, path });
        }
        if self.watch[3] && self.is_on_stage(child).unwrap_or(false) {
            for k in self.subtree(child).unwrap_or_default() {
                self.pending.push(TreeEvent {
                    kind: EventType::RemovedFromStage,
                    target: k,
                    path: Vec::new(),
                });
            }
        }
        let list = &mut self.objects[parent].children;
        if let Some(i) = list.iter().rposition(|&c| c == child) {
            list.remove(i);
        }
        self.objects[child].parent = None;
        self.touch();
    }

    fn record_added(&mut self, child: ObjectId) {
        if self.watch[0] {
            let path = self.ancestors(child).unwrap_or_default();
            self.pending.push(TreeEvent { kind: EventType::Added, target: child, path });
        }
        if self.watch[2] && self.is_on_stage(child).unwrap_or(false) {
            for k in self.subtree(child).unwrap_or_default() {
                self.pending.push(TreeEvent {
                    kind: EventType::AddedToStage,
                    target: k,
                    path: Vec::new(),
                });
            }
        }
    }
}

impl DisplayList {
    /// The drawing of `id` as data (Flash `DisplayObject.graphics.readGraphicsData(recurse)`,
    /// see [`Graphics::read_graphics_data`](crate::Graphics::read_graphics_data)); with
    /// `recurse`, each child's data follows, depth first, bottom child first. Each
    /// object's data is in its own coordinates: no child transform is applied (not checked
    /// against Flash Player, which documents only that children are included).
    pub fn read_graphics_data(
        &self,
        id: ObjectId,
        recurse: bool,
    ) -> Result<Vec<crate::graphics::GraphicsData>, DisplayError> {
        let mut out = Vec::new();
        let mut stack = vec![id];
        while let Some(next) = stack.pop() {
            let o = self.get(next)?;
            out.extend(o.graphics().read_graphics_data());
            if recurse {
                stack.extend(o.children().iter().rev());
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod read_graphics_data_tests {
    use super::*;

    #[test]
    fn recursion_adds_the_children_depth_first() {
        let mut list = DisplayList::new();
        let [parent, a, b, a_child] = [(); 4].map(|()| list.create_sprite());
        list.add_child(parent, a).unwrap();
        list.add_child(parent, b).unwrap();
        list.add_child(a, a_child).unwrap();
        let colours = [(parent, 1), (a, 2), (b, 4), (a_child, 3)];
        for (id, colour) in colours {
            let g = list.get_mut(id).unwrap().graphics_mut();
            g.begin_fill(colour, 1.0);
            g.draw_rect(0.0, 0.0, 1.0, 1.0);
        }
        let fills = |data: Vec<crate::graphics::GraphicsData>| -> Vec<u32> {
            data.iter()
                .filter_map(|d| match d {
                    crate::graphics::GraphicsData::SolidFill(f) => Some(f.color),
                    _ => None,
                })
                .collect()
        };
        assert_eq!(fills(list.read_graphics_data(parent, false).unwrap()), [1]);
        assert_eq!(fills(list.read_graphics_data(parent, true).unwrap()), [1, 2, 3, 4]);
        list.remove_child(parent, a).unwrap();
        assert_eq!(fills(list.read_graphics_data(parent, true).unwrap()), [1, 4]);
    }
}
