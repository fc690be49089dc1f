//! The tessellation cache: meshes per Graphics path, kept while the object's drawing
//! ([`GraphicsKey`] version) is unchanged.
//!
//! Fills and normal strokes are tessellated in local space and reused while the on-screen
//! scale stays within [`SCALE_BAND`] of the one they were flattened for, so moving, rotating
//! or fading an object costs no tessellation. Strokes whose width is set in device pixels
//! (hairlines and strokes thinner than a pixel, the `None`/`Vertical`/`Horizontal` scale
//! modes) are tessellated in device space: reused while the object only moves, re-made when
//! its rotation, scale or skew changes (and, with pixel hinting, when it moves).

use super::tessellate::{Mesh, MeshRef, MeshSource};
use crate::limits;
use kinetica_core::Point;
use kinetica_core::display::ObjectId;
use kinetica_core::graphics::{Contour, Graphics, PathSegment};
use kinetica_core::render_list::GraphicsKey;
use slotmap::Key;
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Weak};

/// Which space a mesh was tessellated in, and so which transforms it stays valid for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum MeshSpace {
    /// Local coordinates, flattened for an on-screen scale of `scale`; valid for any matrix
    /// whose scale lies within `scale / 2 ..= scale * 2`.
    Local {
        /// Scale the curves were flattened for.
        scale: f64,
    },
    /// Device pixels for exactly this linear part (a, b, c, d) of the matrix, and for
    /// pixel-hinted strokes this translation too; used by strokes whose width is set in
    /// device pixels (hairlines, the `None`/`Vertical`/`Horizontal` scale modes, hinting).
    Device {
        /// Linear part the points were mapped through.
        linear: [f64; 4],
        /// Translation, when it was baked in too.
        translation: Option<[f64; 2]>,
    },
}

/// How far the on-screen scale may drift (as a factor either way) from the one a mesh was
/// tessellated for before its curves are flattened again.
pub const SCALE_BAND: f64 = 2.0;

impl MeshSpace {
    /// Whether a mesh made for `self` may be drawn where `wanted` is required.
    pub(crate) fn serves(&self, wanted: &MeshSpace) -> bool {
        match (self, wanted) {
            (MeshSpace::Local { scale: have }, MeshSpace::Local { scale: want }) => {
                *want >= have / SCALE_BAND && *want <= have * SCALE_BAND
            }
            (a @ MeshSpace::Device { .. }, b @ MeshSpace::Device { .. }) => a == b,
            _ => false,
        }
    }
}

struct Slot {
    space: MeshSpace,
    /// The mesh, and its handle (kept beside it so a hit reads nothing behind the `Arc`).
    mesh: Option<(Arc<Mesh>, MeshRef)>,
}

/// One path of a cached drawing: its mesh (once tessellated) and the box of its points.
#[derive(Default)]
struct PathSlot {
    mesh: Option<Slot>,
    /// The local box of every point of the path, control points included, measured once per
    /// version: `Some(None)` when the path has no point or a non-finite one.
    bounds: Option<Option<LocalBox>>,
    /// For a solid fill, its straight ARGB colour, noted the first time it is drawn.
    solid: Option<u32>,
}

struct Entry {
    version: u64,
    /// The last frame that drew it. Atomic so that threads building parts of one frame
    /// through a shared cache ([`TessellationCache::stamp`]) can mark what they drew.
    frame: AtomicU64,
    /// This version's commands as measured the first time it was asked about.
    measured: Option<Measured>,
    /// Path 0 lies in the entry itself (most drawings have one path): no pointer to chase
    /// per object per frame.
    first: PathSlot,
    /// Paths 1 and on.
    more: Vec<PathSlot>,
}

impl Entry {
    fn new(version: u64, frame: u64) -> Entry {
        Entry {
            version,
            frame: AtomicU64::new(frame),
            measured: None,
            first: PathSlot::default(),
            more: Vec::new(),
        }
    }

    fn path(&mut self, index: usize) -> &mut PathSlot {
        if index == 0 {
            return &mut self.first;
        }
        if self.more.len() < index {
            self.more.resize_with(index, PathSlot::default);
        }
        &mut self.more[index - 1]
    }

    fn peek(&self, index: usize) -> Option<&PathSlot> {
        if index == 0 { Some(&self.first) } else { self.more.get(index - 1) }
    }
}

/// A path's local box: the least and greatest x and y of its points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LocalBox {
    pub lo: Point,
    pub hi: Point,
}

/// What a tessellation depends on besides its [`MeshSpace`]: the contours and every
/// parameter the tessellator reads (kind, fill rule or pen, tolerance), as bits. Two paths
/// with equal keys in equal spaces tessellate to the same triangles, so they share a mesh.
#[derive(Clone, Copy)]
pub(crate) struct ShareKey<'a> {
    pub contours: &'a [Contour],
    pub params: [u64; 6],
}

/// A mesh other drawings with the same content may use, with what it was made from.
struct SharedMesh {
    contours: Vec<Contour>,
    params: [u64; 6],
    space: MeshSpace,
    /// Weak, so the mesh goes when the last drawing using it does.
    mesh: Weak<Mesh>,
}

/// Entries by object: a flat table indexed by the id's slot in the display list (which
/// holds one object per slot at a time), and a map for the rare id whose slot another
/// object already holds here (a second stage drawn by the same renderer).
#[derive(Default)]
struct Entries {
    flat: Vec<Option<(ObjectId, Entry)>>,
    /// How many places of `flat` hold an entry.
    in_flat: usize,
    overflow: HashMap<ObjectId, Entry>,
}

/// Slots past this many go to the map, so a strange id cannot make the table huge.
const FLAT_SLOTS: usize = 1 << 22;

impl Entries {
    fn get_or_insert(&mut self, id: ObjectId, make: impl FnOnce() -> Entry) -> &mut Entry {
        // The low half of the id's FFI form is its slot index; any other reading of it
        // would only cost a detour through the map, as ids are compared in full.
        let i = (id.data().as_ffi() & 0xFFFF_FFFF) as usize;
        if i < FLAT_SLOTS {
            if self.flat.len() <= i {
                self.flat.resize_with((i + 1).next_power_of_two().min(FLAT_SLOTS), || None);
            }
            let free = match &self.flat[i] {
                None => true,
                Some((held, _)) => *held == id,
            };
            if free {
                let place = &mut self.flat[i];
                if place.is_none() {
                    // An id that waited in the map while another held its slot moves in with
                    // its entry (meshes, box) instead of starting over.
                    let entry = self.overflow.remove(&id).unwrap_or_else(make);
                    *place = Some((id, entry));
                    self.in_flat += 1;
                }
                return &mut place.as_mut().expect("just filled").1;
            }
        }
        self.overflow.entry(id).or_insert_with(make)
    }

    /// How many entries there are.
    fn len(&self) -> usize {
        self.in_flat + self.overflow.len()
    }

    /// The entry of `id`, if it has one.
    fn get(&self, id: ObjectId) -> Option<&Entry> {
        let i = (id.data().as_ffi() & 0xFFFF_FFFF) as usize;
        match self.flat.get(i) {
            Some(Some((held, e))) if *held == id => Some(e),
            _ => self.overflow.get(&id),
        }
    }

    /// Keeps the entries `keep` accepts; returns whether any was dropped.
    fn retain(&mut self, mut keep: impl FnMut(&mut Entry) -> bool) -> bool {
        let mut dropped = false;
        for place in &mut self.flat {
            if place.as_mut().is_some_and(|(_, e)| !keep(e)) {
                *place = None;
                self.in_flat -= 1;
                dropped = true;
            }
        }
        let before = self.overflow.len();
        self.overflow.retain(|_, e| keep(e));
        dropped || self.overflow.len() < before
    }
}

/// Meshes per (object, path index), with a count of the tessellations each frame needed.
///
/// The per-object entries sit in a flat table indexed by the object id's slot (no hashing
/// per object per frame). Meshes are also shared by content: a path whose contours and
/// tessellation parameters equal those of a mesh already made for the same space (as
/// Bunnymark's identical circles on 100,000 objects) gets that very mesh, checked point for
/// point, so runs of such items can be drawn instanced.
#[derive(Default)]
pub(crate) struct TessellationCache {
    entries: Entries,
    shared: HashMap<u64, Vec<SharedMesh>>,
    /// Whether this frame let go of a mesh (a new version, a re-tessellation).
    released: bool,
    frame: u64,
    /// Entries marked as drawn this frame, each counted once: when it reaches the entry
    /// count, the frame drew every entry and none is dropped (no pass over them).
    stamped: usize,
    this_frame: usize,
    last_frame: usize,
    /// When false every lookup tessellates afresh (the benchmark's baseline).
    pub disabled: bool,
}

impl TessellationCache {
    /// Starts a frame: resets the tessellation count.
    pub(crate) fn begin_frame(&mut self) {
        self.frame += 1;
        self.stamped = 0;
        self.this_frame = 0;
    }

    /// Ends a frame: drops every object not drawn in it, and shared meshes no drawing holds
    /// any more, and publishes the count.
    pub(crate) fn end_frame(&mut self) {
        let frame = self.frame;
        let dropped = self.stamped < self.entries.len()
            && self.entries.retain(|e| *e.frame.get_mut() == frame);
        // Only when some mesh may have gone (replaced, or its objects left or changed): a
        // steady frame skips the walk.
        if dropped || std::mem::take(&mut self.released) {
            self.shared.retain(|_, list| {
                list.retain(|s| s.mesh.strong_count() > 0);
                !list.is_empty()
            });
        }
        self.last_frame = self.this_frame;
    }

    /// Tessellations done by the last completed frame.
    pub(crate) fn last_frame(&self) -> usize {
        self.last_frame
    }

    /// Path `index` of `key`'s entry (see [`entry`](Self::entry)).
    fn slot(&mut self, key: GraphicsKey, index: usize) -> &mut PathSlot {
        self.entry(key).path(index)
    }

    /// The entry of `key`, stamped with this frame, and emptied when its version changed.
    fn entry(&mut self, key: GraphicsKey) -> &mut Entry {
        let frame = self.frame;
        // Made unmarked (no frame is 0), so that marking it counts.
        let entry = self.entries.get_or_insert(key.object, || Entry::new(key.version, 0));
        if entry.version != key.version {
            // Emptied, but still marked if it was this frame (an object listed twice).
            let seen = *entry.frame.get_mut();
            *entry = Entry::new(key.version, seen);
            self.released = true;
        }
        let mark = entry.frame.get_mut();
        if *mark != frame {
            *mark = frame;
            self.stamped += 1;
        }
        entry
    }

    /// Counts `n` entries that threads marked through [`Known::stamp`] this frame.
    pub(crate) fn add_stamped(&mut self, n: usize) {
        self.stamped += n;
    }

    /// The entry of `key` when it holds this very version; changes nothing.
    fn current(&self, key: GraphicsKey) -> Option<&Entry> {
        self.entries.get(key.object).filter(|e| e.version == key.version)
    }

    /// What the cache holds for this version of `key`, read through one lookup without
    /// changing anything (but the mark of having been drawn, [`Known::stamp`]); `None` when
    /// it holds nothing for this version.
    pub(crate) fn known(&self, key: GraphicsKey) -> Option<Known<'_>> {
        let entry = self.current(key)?;
        Some(Known { entry, disabled: self.disabled, frame: self.frame })
    }

    /// Whether drawing `key` (whose commands are `graphics`) is within the segment limit
    /// ([`limits::drawable`]), counted once per version rather than walking every contour
    /// of every object every frame.
    pub(crate) fn drawable(&mut self, key: GraphicsKey, graphics: &Graphics) -> bool {
        let measure = || Measured {
            drawable: limits::drawable(graphics),
            paths: u32::try_from(graphics.paths().len()).unwrap_or(u32::MAX),
        };
        self.entry(key).measured.get_or_insert_with(measure).drawable
    }

    /// Notes that path `index` of `key` is a solid fill of colour `argb`.
    pub(crate) fn note_solid_fill(&mut self, key: GraphicsKey, index: usize, argb: u32) {
        self.slot(key, index).solid = Some(argb);
    }

    /// The mesh the cache holds for path `index` of `object`, without touching the entry.
    pub(crate) fn peek(&self, object: ObjectId, index: usize) -> Option<&Mesh> {
        let slot = self.entries.get(object)?.peek(index)?;
        slot.mesh.as_ref()?.mesh.as_ref().map(|(m, _)| &**m)
    }

    /// The local box of path `index` of drawing `key`, whose contours are `contours`,
    /// measured once per version; `None` when a point is not finite or there is none.
    pub(crate) fn local_box(
        &mut self,
        key: GraphicsKey,
        index: usize,
        contours: &[Contour],
    ) -> Option<LocalBox> {
        let slot = self.slot(key, index);
        *slot.bounds.get_or_insert_with(|| local_box_of(contours))
    }

    /// The mesh of path `index` of the drawing `key` in `space`, from the cache or made by
    /// `tessellate` (and counted). With a `share` key, a mesh of equal content made for an
    /// equal space (by any object) is reused before tessellating. `None` when there is
    /// nothing to draw.
    pub(crate) fn mesh(
        &mut self,
        key: GraphicsKey,
        index: usize,
        space: MeshSpace,
        share: Option<ShareKey<'_>>,
        tessellate: impl FnOnce() -> Option<Mesh>,
    ) -> Option<MeshRef> {
        let disabled = self.disabled;
        let slot = self.slot(key, index);
        if !disabled
            && let Some(s) = &slot.mesh
            && s.space.serves(&space)
        {
            return s.mesh.as_ref().map(|(_, r)| *r);
        }
        if !disabled && let Some(share) = share {
            let hash = share_hash(&share, &space);
            let found = self.shared.get(&hash).and_then(|list| {
                list.iter().find_map(|s| {
                    let same = s.space == space
                        && s.params == share.params
                        && same_contours(&s.contours, share.contours);
                    if same { s.mesh.upgrade() } else { None }
                })
            });
            if let Some(mesh) = found {
                self.released = true;
                let handle = mesh.handle(source(key, index));
                self.slot(key, index).mesh = Some(Slot { space, mesh: Some((mesh, handle)) });
                return Some(handle);
            }
            let handle = self.tessellate(key, index, space, tessellate);
            let weak = match &self.slot(key, index).mesh {
                Some(Slot { mesh: Some((m, _)), .. }) => Some(Arc::downgrade(m)),
                _ => None,
            };
            if let Some(weak) = weak {
                let list = self.shared.entry(hash).or_default();
                list.retain(|s| s.mesh.strong_count() > 0);
                list.push(SharedMesh {
                    contours: share.contours.to_vec(),
                    params: share.params,
                    space,
                    mesh: weak,
                });
            }
            return handle;
        }
        self.tessellate(key, index, space, tessellate)
    }

    fn tessellate(
        &mut self,
        key: GraphicsKey,
        index: usize,
        space: MeshSpace,
        tessellate: impl FnOnce() -> Option<Mesh>,
    ) -> Option<MeshRef> {
        self.this_frame += 1;
        self.released = true;
        let mesh = tessellate().filter(|m| !m.is_empty()).map(|m| {
            let handle = m.handle(source(key, index));
            (Arc::new(m), handle)
        });
        let handle = mesh.as_ref().map(|(_, h)| *h);
        self.slot(key, index).mesh = Some(Slot { space, mesh });
        handle
    }
}

/// A version of a drawing as measured once: whether it is within the segment limit, and
/// its number of paths (so a frame that finds everything cached reads nothing of the
/// drawing itself, whose object's cache lines are long gone at 100,000 objects).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Measured {
    /// [`limits::drawable`] of the commands.
    pub drawable: bool,
    /// How many paths they hold.
    pub paths: u32,
}

/// One drawing's entry as the cache holds it for the version asked about, read only
/// ([`TessellationCache::known`]).
#[derive(Clone, Copy)]
pub(crate) struct Known<'c> {
    entry: &'c Entry,
    disabled: bool,
    frame: u64,
}

impl Known<'_> {
    /// What [`TessellationCache::drawable`] measured of this version, once asked.
    pub(crate) fn measured(&self) -> Option<Measured> {
        self.entry.measured
    }

    /// Marks the entry as drawn this frame, as [`TessellationCache::drawable`] does; safe
    /// from threads sharing the cache. True when it was not marked yet: the caller then
    /// owes the cache one [`TessellationCache::add_stamped`].
    ///
    /// A load and a store, not a swap: a locked instruction per drawing costs a tenth of a
    /// 100,000-circle frame. Two threads marking one entry at the same moment (an object
    /// listed twice in one list) may then both count it, and the frame may keep an entry it
    /// did not draw until a later frame drops it: memory for a while, never a wrong draw.
    pub(crate) fn stamp(&self) -> bool {
        let fresh = self.entry.frame.load(Ordering::Relaxed) != self.frame;
        if fresh {
            self.entry.frame.store(self.frame, Ordering::Relaxed);
        }
        fresh
    }

    /// The box and colour of path `index` when it is a solid fill whose box was measured.
    pub(crate) fn solid_fill(&self, index: usize) -> Option<(LocalBox, u32)> {
        let slot = self.entry.peek(index)?;
        Some((slot.bounds??, slot.solid?))
    }

    /// The cached mesh of path `index` when it serves `space` (`Some(None)`: the path
    /// tessellated to nothing); `None` when it must be looked up or made by
    /// [`TessellationCache::mesh`], and always when the cache is off.
    pub(crate) fn cached_mesh(&self, index: usize, space: &MeshSpace) -> Option<Option<MeshRef>> {
        if self.disabled {
            return None;
        }
        let s = self.entry.peek(index)?.mesh.as_ref()?;
        s.space.serves(space).then(|| s.mesh.as_ref().map(|(_, r)| *r))
    }
}

/// Where a frame finds path `index` of drawing `key` again: in this cache.
fn source(key: GraphicsKey, index: usize) -> MeshSource {
    MeshSource::Path { object: key.object, index: u32::try_from(index).unwrap_or(u32::MAX) }
}

/// The box of every point of `contours` (curve control points included); `None` for no
/// point or a non-finite one.
pub(crate) fn local_box_of(contours: &[Contour]) -> Option<LocalBox> {
    let (mut lo, mut hi) = (
        Point::new(f64::INFINITY, f64::INFINITY),
        Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    let mut finite = true;
    let mut add = |p: Point| {
        finite &= p.is_finite();
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    };
    for c in contours.iter().filter(|c| !c.segments.is_empty()) {
        add(c.start);
        for s in &c.segments {
            match *s {
                PathSegment::Line { to } => add(to),
                PathSegment::Quad { ctrl, to } => {
                    add(ctrl);
                    add(to);
                }
                PathSegment::Cubic { ctrl1, ctrl2, to } => {
                    add(ctrl1);
                    add(ctrl2);
                    add(to);
                }
            }
        }
    }
    (finite && lo.x <= hi.x).then_some(LocalBox { lo, hi })
}

/// Every coordinate of a contour list, in order, as bits.
fn contour_bits(contours: &[Contour]) -> impl Iterator<Item = u64> + '_ {
    contours.iter().flat_map(|c| {
        let head = [c.segments.len() as u64, c.start.x.to_bits(), c.start.y.to_bits()];
        head.into_iter().chain(c.segments.iter().flat_map(|s| {
            let (tag, pts): (u64, [Point; 3]) = match *s {
                PathSegment::Line { to } => (0, [to, to, to]),
                PathSegment::Quad { ctrl, to } => (1, [ctrl, to, to]),
                PathSegment::Cubic { ctrl1, ctrl2, to } => (2, [ctrl1, ctrl2, to]),
            };
            std::iter::once(tag).chain(pts.into_iter().flat_map(|p| [p.x.to_bits(), p.y.to_bits()]))
        }))
    })
}

/// Whether two contour lists hold the same points bit for bit (so `-0.0` and `0.0`, which
/// a tessellator might treat differently, do not count as equal).
fn same_contours(a: &[Contour], b: &[Contour]) -> bool {
    a.len() == b.len() && contour_bits(a).eq(contour_bits(b))
}

fn share_hash(share: &ShareKey<'_>, space: &MeshSpace) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    share.params.hash(&mut h);
    match *space {
        MeshSpace::Local { scale } => (0u8, scale.to_bits()).hash(&mut h),
        MeshSpace::Device { linear, translation } => {
            (1u8, linear.map(f64::to_bits), translation.map(|t| t.map(f64::to_bits))).hash(&mut h)
        }
    }
    for bits in contour_bits(share.contours) {
        bits.hash(&mut h);
    }
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::Stage;

    fn key(stage: &mut Stage, version: u64) -> GraphicsKey {
        let object = stage.create_shape();
        GraphicsKey { object, version }
    }

    #[test]
    fn hits_within_the_scale_band_and_misses_outside_it() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let k = key(&mut stage, 1);
        let mut cache = TessellationCache::default();
        let rect = || Some(Mesh::rect(1.0, 1.0));
        cache.begin_frame();
        let first = cache.mesh(k, 0, MeshSpace::Local { scale: 1.0 }, None, rect).unwrap();
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1);
        for scale in [0.5, 1.0, 1.9, 2.0] {
            cache.begin_frame();
            let again = cache.mesh(k, 0, MeshSpace::Local { scale }, None, rect).unwrap();
            cache.end_frame();
            assert_eq!((again.id, cache.last_frame()), (first.id, 0), "scale {scale}");
        }
        cache.begin_frame();
        let bigger = cache.mesh(k, 0, MeshSpace::Local { scale: 2.5 }, None, rect).unwrap();
        cache.end_frame();
        assert_ne!(bigger.id, first.id);
        assert_eq!(cache.last_frame(), 1);
    }

    #[test]
    fn new_versions_device_spaces_and_dropped_objects_retessellate() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let k = key(&mut stage, 1);
        let mut cache = TessellationCache::default();
        let rect = || Some(Mesh::rect(1.0, 1.0));
        let dev = |a| MeshSpace::Device { linear: [a, 0.0, 0.0, 1.0], translation: None };
        cache.begin_frame();
        cache.mesh(k, 0, dev(1.0), None, rect);
        cache.mesh(k, 0, dev(1.0), None, rect);
        cache.mesh(k, 0, dev(2.0), None, rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 2);
        cache.begin_frame();
        cache.mesh(GraphicsKey { version: 2, ..k }, 0, dev(2.0), None, rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1, "a new version invalidates");
        cache.begin_frame();
        cache.end_frame();
        cache.begin_frame();
        cache.mesh(GraphicsKey { version: 2, ..k }, 0, dev(2.0), None, rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1, "an object missing from a frame is dropped");
        cache.disabled = true;
        cache.begin_frame();
        cache.mesh(GraphicsKey { version: 2, ..k }, 0, dev(2.0), None, rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1, "a disabled cache always tessellates");
    }

    fn contours(r: f64, start_x: f64) -> Vec<Contour> {
        let mut c = Contour::new(Point::new(start_x, 0.0));
        c.segments.push(PathSegment::Quad { ctrl: Point::new(r, r), to: Point::new(0.0, r) });
        c.segments.push(PathSegment::Line { to: Point::new(start_x, 0.0) });
        vec![c]
    }

    #[test]
    fn equal_content_in_an_equal_space_shares_one_mesh() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let (a, b, c, d) =
            (key(&mut stage, 1), key(&mut stage, 1), key(&mut stage, 1), key(&mut stage, 1));
        let mut cache = TessellationCache::default();
        let rect = || Some(Mesh::rect(1.0, 1.0));
        let same = contours(5.0, 5.0);
        let copy = contours(5.0, 5.0);
        let other = contours(6.0, 5.0);
        let params = [1, 0, 0.1f64.to_bits(), 0, 0, 0];
        fn share(c: &[Contour], params: [u64; 6]) -> Option<ShareKey<'_>> {
            Some(ShareKey { contours: c, params })
        }
        let local = MeshSpace::Local { scale: 1.0 };
        cache.begin_frame();
        let ma = cache.mesh(a, 0, local, share(&same, params), rect).unwrap();
        let mb = cache.mesh(b, 0, local, share(&copy, params), rect).unwrap();
        let mc = cache.mesh(c, 0, local, share(&other, params), rect).unwrap();
        // Another scale (inside the band, but a different flattening) is not shared.
        let md =
            cache.mesh(d, 0, MeshSpace::Local { scale: 1.5 }, share(&copy, params), rect).unwrap();
        cache.end_frame();
        assert_eq!(ma.id, mb.id, "equal contours and parameters: one mesh");
        assert_ne!(ma.id, mc.id, "different contours");
        assert_ne!(ma.id, md.id, "a different space");
        assert_eq!(cache.last_frame(), 3);
        assert_eq!(ma.source, source(a, 0));
        assert_eq!(mb.source, source(b, 0), "each element finds the mesh at its own path");
        assert_eq!(cache.peek(b.object, 0).map(|m| m.id), Some(ma.id));
        // Other parameters (say the fill rule) do not match either.
        cache.begin_frame();
        let rule = Some(ShareKey { contours: &copy, params: [1, 1, 0.1f64.to_bits(), 0, 0, 0] });
        let e = cache.mesh(GraphicsKey { version: 2, ..b }, 0, local, rule, rect).unwrap();
        assert_ne!(e.id, ma.id);
        // -0.0 and 0.0 are different contours to the tessellator, so to the cache.
        let signed = contours(5.0, -0.0);
        let zero = contours(5.0, 0.0);
        let m1 =
            cache.mesh(GraphicsKey { version: 2, ..c }, 0, local, share(&signed, params), rect);
        let m2 = cache.mesh(GraphicsKey { version: 2, ..d }, 0, local, share(&zero, params), rect);
        cache.end_frame();
        assert_ne!(m1.unwrap().id, m2.unwrap().id);
        assert_eq!(cache.last_frame(), 3);
        // A drawing that is gone lets its mesh go; the next equal drawing tessellates again.
        cache.begin_frame();
        cache.end_frame();
        assert!(cache.shared.is_empty(), "no drawing holds a mesh any more");
        cache.begin_frame();
        cache.mesh(a, 0, local, share(&same, params), rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1);
    }

    #[test]
    fn a_disabled_cache_shares_nothing() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let (a, b) = (key(&mut stage, 1), key(&mut stage, 1));
        let mut cache = TessellationCache { disabled: true, ..Default::default() };
        let rect = || Some(Mesh::rect(1.0, 1.0));
        let same = contours(5.0, 5.0);
        let share = Some(ShareKey { contours: &same, params: [0; 6] });
        let local = MeshSpace::Local { scale: 1.0 };
        cache.begin_frame();
        let ma = cache.mesh(a, 0, local, share, rect).unwrap();
        let mb = cache.mesh(b, 0, local, share, rect).unwrap();
        cache.end_frame();
        assert_ne!(ma.id, mb.id);
        assert_eq!(cache.last_frame(), 2);
    }

    #[test]
    fn local_boxes_and_drawability_are_kept_per_version() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let k = key(&mut stage, 1);
        let mut cache = TessellationCache::default();
        cache.begin_frame();
        let b = cache.local_box(k, 0, &contours(5.0, 2.0)).unwrap();
        assert_eq!((b.lo, b.hi), (Point::new(0.0, 0.0), Point::new(5.0, 5.0)));
        // Same version: the box is not measured again (even from other contours).
        let again = cache.local_box(k, 0, &contours(9.0, 2.0)).unwrap();
        assert_eq!(again, b);
        let next = GraphicsKey { version: 2, ..k };
        assert_eq!(cache.local_box(next, 0, &contours(9.0, 2.0)).unwrap().hi, Point::new(9.0, 9.0));
        assert_eq!(cache.local_box(next, 1, &[]), None, "no point");
        let mut bad = contours(5.0, 2.0);
        bad[0].segments.push(PathSegment::Line { to: Point::new(f64::NAN, 0.0) });
        assert_eq!(cache.local_box(next, 2, &bad), None, "a non-finite point");
        assert!(cache.drawable(next, &Graphics::new()));
        // Too many segments to draw: the same version keeps its answer, a new one measures.
        let mut huge = Graphics::new();
        huge.line_style(1.0, 0, 1.0);
        for i in 0..=crate::limits::MAX_PATH_SEGMENTS {
            huge.line_to(i as f64, 1.0);
        }
        assert!(cache.drawable(next, &huge), "kept for its version");
        assert!(!cache.drawable(GraphicsKey { version: 3, ..k }, &huge), "measured anew");
        cache.end_frame();
    }

    /// A frame that marks every entry skips the pass over them; one that misses any (however
    /// often the others were marked, from one thread or through shared reads) drops it.
    #[test]
    fn entries_not_drawn_are_dropped_whatever_the_marks_count() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let (a, b, c) = (key(&mut stage, 1), key(&mut stage, 1), key(&mut stage, 1));
        let mut cache = TessellationCache::default();
        let g = Graphics::new();
        cache.begin_frame();
        for k in [a, b, c] {
            assert!(cache.drawable(k, &g));
        }
        cache.end_frame();
        assert_eq!(cache.entries.len(), 3);
        // a marked three times (twice through shared reads), b once, c not at all.
        cache.begin_frame();
        assert!(cache.drawable(a, &g));
        let known = cache.known(a).unwrap();
        assert!(!known.stamp(), "already marked this frame");
        let n = usize::from(cache.known(b).unwrap().stamp()) + usize::from(known.stamp());
        assert_eq!(n, 1, "only b was new");
        cache.add_stamped(n);
        assert!(cache.drawable(a, &g));
        cache.end_frame();
        assert_eq!(cache.entries.len(), 2);
        assert!(cache.known(c).is_none(), "c was not drawn");
        // A new version of a drawn entry, marked before and after it was emptied, counts once.
        cache.begin_frame();
        assert!(cache.drawable(a, &g));
        assert!(cache.drawable(GraphicsKey { version: 2, ..a }, &g));
        cache.end_frame();
        assert_eq!(cache.entries.len(), 1, "b was not drawn");
        assert!(cache.known(GraphicsKey { version: 2, ..a }).is_some());
    }

    /// An id whose slot another live id holds (a second stage drawn by one renderer) goes
    /// to the overflow map and keeps its own entry.
    #[test]
    fn ids_of_two_stages_in_one_slot_keep_their_own_entries() {
        let mut one: Stage = Stage::new(10.0, 10.0);
        let mut two: Stage = Stage::new(10.0, 10.0);
        // A freed slot comes back with a new version: same slot, another id.
        let gone = two.create_shape();
        two.display_mut().dispose(gone).unwrap();
        let (a, b) = (key(&mut one, 1), key(&mut two, 1));
        assert_ne!(a.object, b.object);
        assert_eq!(a.object.data().as_ffi() & 0xFFFF_FFFF, b.object.data().as_ffi() & 0xFFFF_FFFF);
        let mut cache = TessellationCache::default();
        let rect = || Some(Mesh::rect(1.0, 1.0));
        let local = MeshSpace::Local { scale: 1.0 };
        for _ in 0..2 {
            cache.begin_frame();
            cache.mesh(a, 0, local, None, rect);
            cache.mesh(b, 0, local, None, rect);
            cache.end_frame();
        }
        assert_eq!(cache.last_frame(), 0, "both kept");
        assert_eq!(cache.entries.overflow.len(), 1);
    }
}
