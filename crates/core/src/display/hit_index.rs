//! A spatial index of the pointer's hit candidates, so a pointer move over 100,000 sprites
//! tests the few whose stage-space boxes hold the point instead of every sprite.
//!
//! [`DisplayList::mouse_target`]'s walk visits *units* top-down and stops at the first whose
//! exact test passes: a sprite tested as a whole (`mouse_children` off, or a `hit_area`), a
//! container's own content, or a Shape/Bitmap/TextField that stands for its container. The
//! index lists the same units in the same order, each with a padded stage-space box that holds
//! every point its exact test can pass, in a uniform grid. A query takes the units whose box
//! holds the point, top first, and runs the walk's own exact test on each, so the answer is
//! the walk's answer by construction; the boxes only prune.
//!
//! The index is valid for one tree revision: every mutable access to an object and every
//! container change bumps [`DisplayList`]'s revision, and a stale index is never consulted.

use super::spatial::transform_rect;
use super::{DisplayList, ObjectId};
use crate::geom::{Matrix, Point, Rectangle};
use std::collections::HashMap;

/// What a unit's exact test is, as the linear walk performs it.
#[derive(Debug, Clone, Copy)]
enum Test {
    /// `own_hit(obj)`, answering `target` (the object itself, or a Shape's container).
    Own { obj: ObjectId, target: ObjectId },
    /// The sprite tested as a whole: its hit area, or its visible subtree.
    Whole { sprite: ObjectId },
}

/// One hit candidate: its walk test and its padded stage box (left, top, right, bottom).
#[derive(Debug, Clone, Copy)]
struct Unit {
    test: Test,
    bbox: [f64; 4],
}

/// A unit covering more grid cells than this is kept in the always-tested list instead, so one
/// huge backdrop does not fill every cell.
const MAX_CELLS_PER_UNIT: usize = 16;

/// Most cells along one axis: bounds the grid's memory when objects are spread far apart.
const MAX_AXIS_CELLS: usize = 1024;

/// A rebuild costs about two walks, so an index has paid for itself once it answered this many
/// queries.
const PAYBACK_QUERIES: u32 = 2;

/// Most queries on one unchanged tree before a rebuild, however often builds were wasted.
const MAX_THRESHOLD: u32 = 64;

/// The grid of units built for one tree revision.
#[derive(Clone, Default)]
pub(crate) struct HitIndex {
    /// The tree revision this was built for; `None` before the first build.
    built_for: Option<u64>,
    /// Units in walk order: index 0 is tested first (topmost).
    units: Vec<Unit>,
    /// The union of the gridded boxes, grid origin and cell size.
    extent: [f64; 4],
    origin: (f64, f64),
    cell: (f64, f64),
    dims: (usize, usize),
    /// Cell `i`'s unit indices are `items[starts[i]..starts[i + 1]]`, ascending.
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Units tested for every point (huge or non-finite boxes), ascending.
    always: Vec<u32>,
    /// The revision the last stale queries saw, and how many there were.
    seen: Option<(u64, u32)>,
    /// Queries on one changed tree before it is indexed: 2, doubled after each build that
    /// went stale before it paid off, back to 2 after one that did.
    threshold: u32,
    /// Queries the current build has answered.
    answered: u32,
    /// Off: every query walks the tree.
    disabled: bool,
}

impl std::fmt::Debug for HitIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HitIndex")
            .field("built_for", &self.built_for)
            .field("units", &self.units.len())
            .field("dims", &self.dims)
            .field("always", &self.always.len())
            .field("disabled", &self.disabled)
            .finish_non_exhaustive()
    }
}

/// Grows a box by enough to cover rounding between the box's forward transform and the walk's
/// inverse one, so a boundary point the exact test accepts is never pruned.
fn padded(r: Rectangle) -> [f64; 4] {
    let (l, t, rr, b) = (r.left(), r.top(), r.right(), r.bottom());
    let mag = l.abs().max(t.abs()).max(rr.abs()).max(b.abs());
    let pad = 1e-6 * mag + 1e-6;
    [l - pad, t - pad, rr + pad, b + pad]
}

fn union(a: Option<[f64; 4]>, b: [f64; 4]) -> [f64; 4] {
    match a {
        None => b,
        Some(a) => [a[0].min(b[0]), a[1].min(b[1]), a[2].max(b[2]), a[3].max(b[3])],
    }
}

fn holds(b: &[f64; 4], p: Point) -> bool {
    p.x >= b[0] && p.x <= b[2] && p.y >= b[1] && p.y <= b[3]
}

impl DisplayList {
    /// Whether pointer queries may use the spatial index (on by default).
    pub fn mouse_index_enabled(&self) -> bool {
        !self.hit_index.disabled
    }

    /// Turns the pointer's spatial index on or off. Off, every
    /// [`mouse_target`](Self::mouse_target) walks the whole tree; the answers are the same
    /// either way, so this exists for comparisons and measurements.
    pub fn set_mouse_index_enabled(&mut self, on: bool) {
        self.hit_index.disabled = !on;
        if !on {
            self.hit_index = HitIndex { disabled: true, ..HitIndex::default() };
        }
    }

    /// Whether the index is built for the tree as it is now (so `mouse_target` uses it).
    pub fn mouse_index_is_current(&self) -> bool {
        !self.hit_index.disabled && self.hit_index.built_for == Some(self.revision)
    }

    /// Called before each pointer query (the stage does): rebuilds the index when the tree
    /// changed since it was built and enough queries (at first 2) saw the same changed tree.
    /// The first query after a change walks the tree instead, so a scene that changes every
    /// frame pays the walk, not a rebuild it would use once; a scene that holds still pays
    /// one rebuild and then answers from the index. A build that goes stale before it has
    /// answered two queries doubles the count needed for the next one (up to 64), so a
    /// scene that changes between every few queries settles on walking.
    pub fn update_mouse_index(&mut self) {
        let revision = self.revision;
        let ix = &mut self.hit_index;
        if ix.disabled {
            return;
        }
        if ix.built_for == Some(revision) {
            ix.answered = ix.answered.saturating_add(1);
            return;
        }
        if ix.built_for.take().is_some() {
            // The build just went stale: did it pay for itself?
            ix.threshold = if ix.answered >= PAYBACK_QUERIES {
                2
            } else {
                (ix.threshold.max(2) * 2).min(MAX_THRESHOLD)
            };
        }
        let n = match ix.seen {
            Some((rev, n)) if rev == revision => n + 1,
            _ => 1,
        };
        ix.seen = Some((revision, n));
        if n >= ix.threshold.max(2) {
            self.rebuild_mouse_index();
        }
    }

    /// Builds the index for the tree as it is now, whatever the policy of
    /// [`update_mouse_index`](Self::update_mouse_index) would do (ignored while disabled).
    /// Costs one walk over the stage tree plus the grid fill.
    pub fn rebuild_mouse_index(&mut self) {
        if self.hit_index.disabled {
            return;
        }
        let units = self.hit_units();
        let mut index = std::mem::take(&mut self.hit_index);
        index.fill(units);
        index.built_for = Some(self.revision);
        index.seen = None;
        index.answered = 0;
        self.hit_index = index;
    }

    /// The indexed answer to `mouse_target(p)`, or `None` when the index is stale or off.
    pub(super) fn indexed_mouse_target(&self, p: Point) -> Option<ObjectId> {
        if !self.mouse_index_is_current() {
            return None;
        }
        let ix = &self.hit_index;
        let cell = ix.cell_of(p);
        let from_cell: &[u32] = match cell {
            Some(c) => &ix.items[ix.starts[c] as usize..ix.starts[c + 1] as usize],
            None => &[],
        };
        let mut locals: HashMap<ObjectId, Option<Point>> = HashMap::new();
        // Both lists ascend: merging them visits candidates in walk order, top first.
        let (mut i, mut j) = (0, 0);
        loop {
            let next = match (from_cell.get(i), ix.always.get(j)) {
                (Some(&a), Some(&b)) if a <= b => {
                    i += 1;
                    if a == b {
                        j += 1;
                    }
                    a
                }
                (_, Some(&b)) => {
                    j += 1;
                    b
                }
                (Some(&a), None) => {
                    i += 1;
                    a
                }
                (None, None) => return Some(self.root()),
            };
            let unit = &ix.units[next as usize];
            if !holds(&unit.bbox, p) {
                continue;
            }
            let obj = match unit.test {
                Test::Own { obj, .. } => obj,
                Test::Whole { sprite } => sprite,
            };
            let Some(local) = self.walk_local(obj, p, &mut locals) else { continue };
            match unit.test {
                Test::Own { obj, target } if self.own_hit(obj, local) => return Some(target),
                Test::Whole { sprite } if self.whole_sprite_hit(sprite, p, local) => {
                    return Some(sprite);
                }
                _ => {}
            }
        }
    }

    /// `obj`'s local point as the walk computes it: stage point, then each object's
    /// `parent_to_local` from the root down. Memoised per query, so many candidates deep in
    /// one long chain cost one pass down it. `None` when a transform on the path collapses.
    fn walk_local(
        &self,
        obj: ObjectId,
        p: Point,
        memo: &mut HashMap<ObjectId, Option<Point>>,
    ) -> Option<Point> {
        let root = self.root();
        let mut path = Vec::new();
        let mut cur = obj;
        let mut start = Some(p);
        while cur != root {
            if let Some(&known) = memo.get(&cur) {
                start = known;
                break;
            }
            path.push(cur);
            cur = self.objects[cur].parent?;
        }
        let mut q = start;
        for &n in path.iter().rev() {
            q = q.and_then(|q| self.objects[n].parent_to_local(q));
            memo.insert(n, q);
        }
        q
    }

    /// The units of the walk in its order, each with its stage box; units that can never
    /// pass (no content, a collapsed transform) are left out.
    fn hit_units(&self) -> Vec<Unit> {
        struct Frame {
            id: ObjectId,
            enabled: bool,
            next: usize,
            world: Matrix,
        }
        let root = self.root();
        let mut units = Vec::new();
        // Many sprites may share one hit area: its branch is measured once.
        let mut area_boxes = HashMap::new();
        let mut stack = vec![Frame {
            id: root,
            enabled: true,
            next: self.objects[root].children.len(),
            world: Matrix::IDENTITY,
        }];
        while let Some(top) = stack.last_mut() {
            if top.next == 0 {
                let done = stack.pop().expect("non-empty");
                if done.enabled && done.id != root {
                    self.push_own(&mut units, done.id, done.id, &done.world);
                }
                continue;
            }
            top.next -= 1;
            let (parent_enabled, parent, parent_world) = (top.enabled, top.id, top.world);
            let c = self.objects[parent].children[top.next];
            let co = &self.objects[c];
            // The walk skips both, whatever the point.
            if !co.visible || co.parent_to_local(Point::ZERO).is_none() {
                continue;
            }
            let world = co.matrix().then(&parent_world);
            if co.kind.is_interactive() {
                if co.mouse_enabled && (!co.mouse_children || co.hit_area.is_some()) {
                    if let Some(bbox) = self.whole_sprite_box(c, &world, &mut area_boxes) {
                        units.push(Unit { test: Test::Whole { sprite: c }, bbox });
                    }
                } else if co.mouse_children {
                    stack.push(Frame {
                        id: c,
                        enabled: co.mouse_enabled,
                        next: co.children.len(),
                        world,
                    });
                }
            } else if parent_enabled {
                self.push_own(&mut units, c, parent, &world);
            }
        }
        units
    }

    fn push_own(&self, units: &mut Vec<Unit>, obj: ObjectId, target: ObjectId, world: &Matrix) {
        if let Some(r) = self.own_hit_box(obj) {
            units.push(Unit {
                test: Test::Own { obj, target },
                bbox: padded(transform_rect(world, r)),
            });
        }
    }

    /// The local box `own_hit` can pass in; `None` when it never passes. `Graphics::hit_test`
    /// rejects anything outside the stroke-inclusive bounds, so those bounds are the box.
    fn own_hit_box(&self, id: ObjectId) -> Option<Rectangle> {
        self.own_content(id, true)
    }

    /// The stage box of a sprite tested as a whole, matching `whole_sprite_hit`: its live hit
    /// area's whole branch (hidden parts count there), or else its own visible branch.
    fn whole_sprite_box(
        &self,
        sprite: ObjectId,
        world: &Matrix,
        area_boxes: &mut HashMap<ObjectId, Option<[f64; 4]>>,
    ) -> Option<[f64; 4]> {
        match self.objects[sprite].hit_area {
            Some(area) if self.is_alive(area) => *area_boxes.entry(area).or_insert_with(|| {
                let m = self.concatenated_matrix(area).ok()?;
                self.branch_box(area, &m, false)
            }),
            _ => self.branch_box(sprite, world, true),
        }
    }

    /// The union of the padded stage boxes of every object's own content in `id`'s branch,
    /// `world` being `id`'s transform; `visible_only` prunes hidden subtrees.
    fn branch_box(&self, id: ObjectId, world: &Matrix, visible_only: bool) -> Option<[f64; 4]> {
        let mut acc = None;
        let mut stack = vec![(id, *world)];
        while let Some((n, m)) = stack.pop() {
            let o = &self.objects[n];
            if visible_only && !o.visible {
                continue;
            }
            if let Some(r) = self.own_hit_box(n) {
                acc = Some(union(acc, padded(transform_rect(&m, r))));
            }
            for &c in &o.children {
                stack.push((c, self.objects[c].matrix().then(&m)));
            }
        }
        acc
    }
}

impl HitIndex {
    /// Lays `units` into a grid over their boxes, sized for about one unit per cell.
    fn fill(&mut self, units: Vec<Unit>) {
        self.always.clear();
        self.items.clear();
        self.starts.clear();
        let finite = |b: &[f64; 4]| b.iter().all(|v| v.is_finite());
        let mut ext: Option<[f64; 4]> = None;
        for u in units.iter().filter(|u| finite(&u.bbox)) {
            ext = Some(union(ext, u.bbox));
        }
        let ext = ext.unwrap_or([0.0, 0.0, 1.0, 1.0]);
        let (w, h) = ((ext[2] - ext[0]).max(1e-9), (ext[3] - ext[1]).max(1e-9));
        let target = (units.len() as f64).max(1.0);
        let cols = ((target * w / h).sqrt().ceil() as usize).clamp(1, MAX_AXIS_CELLS);
        let rows = ((target / cols as f64).ceil() as usize).clamp(1, MAX_AXIS_CELLS);
        self.origin = (ext[0], ext[1]);
        self.extent = ext;
        self.cell = (w / cols as f64, h / rows as f64);
        self.dims = (cols, rows);
        // Two passes (count, then place) keep each cell's list contiguous and ascending.
        let mut counts = vec![0u32; cols * rows + 1];
        let spans: Vec<Option<(usize, usize, usize, usize)>> = units
            .iter()
            .map(|u| {
                let s = finite(&u.bbox).then(|| self.span(&u.bbox))?;
                ((s.1 - s.0 + 1) * (s.3 - s.2 + 1) <= MAX_CELLS_PER_UNIT).then_some(s)
            })
            .collect();
        for (k, s) in spans.iter().enumerate() {
            match s {
                Some((c0, c1, r0, r1)) => {
                    for r in *r0..=*r1 {
                        for c in *c0..=*c1 {
                            counts[r * cols + c] += 1;
                        }
                    }
                }
                None => self.always.push(k as u32),
            }
        }
        let mut acc = 0u32;
        self.starts.reserve(counts.len());
        for c in &counts {
            self.starts.push(acc);
            acc += c;
        }
        self.items.resize(acc as usize, 0);
        let mut cursor = self.starts.clone();
        for (k, s) in spans.iter().enumerate() {
            if let Some((c0, c1, r0, r1)) = s {
                for r in *r0..=*r1 {
                    for c in *c0..=*c1 {
                        let slot = &mut cursor[r * cols + c];
                        self.items[*slot as usize] = k as u32;
                        *slot += 1;
                    }
                }
            }
        }
        self.units = units;
    }

    /// The column and row of a point in the grid, clamped to it. Monotonic in x and y, so
    /// a point inside a box always lands in one of the cells the box was placed in.
    fn col_row(&self, x: f64, y: f64) -> (usize, usize) {
        let (cols, rows) = self.dims;
        let c = ((x - self.origin.0) / self.cell.0).floor().max(0.0) as usize;
        let r = ((y - self.origin.1) / self.cell.1).floor().max(0.0) as usize;
        (c.min(cols - 1), r.min(rows - 1))
    }

    /// The cell columns and rows a box covers: (first col, last col, first row, last row).
    fn span(&self, b: &[f64; 4]) -> (usize, usize, usize, usize) {
        let (c0, r0) = self.col_row(b[0], b[1]);
        let (c1, r1) = self.col_row(b[2], b[3]);
        (c0, c1, r0, r1)
    }

    /// The cell holding `p`; `None` outside every gridded box (only always-tested units can
    /// hold it then).
    fn cell_of(&self, p: Point) -> Option<usize> {
        if !holds(&self.extent, p) {
            return None;
        }
        let (c, r) = self.col_row(p.x, p.y);
        Some(r * self.dims.0 + c)
    }
}
