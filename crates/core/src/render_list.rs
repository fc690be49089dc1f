//! The render list: the visible display tree flattened in paint order, the one thing a
//! render backend reads.
//!
//! Each item carries everything needed to draw it without looking at the tree again: the
//! world matrix, the colour transform with every ancestor's folded in (`alpha` is part
//! of it), the filters, and what to draw — a [`Graphics`] (with a cache key of object id
//! and version) or a bitmap. Both backends read the same list, so they draw the same thing.

use crate::bitmap::BitmapLibrary;
use crate::display::{BitmapRef, DisplayList, ObjectId, ObjectKind};
use crate::filters::BitmapFilter;
use crate::geom::{ColorTransform, Matrix};
use crate::graphics::Graphics;
use crate::stage::{Stage, StageQuality};
use crate::text::TextField;

/// Identifies one version of one object's drawing, so backends can cache tessellations and
/// uploads: equal keys mean equal commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct GraphicsKey {
    /// The object that owns the Graphics.
    pub object: ObjectId,
    /// [`Graphics::version`] when the list was made.
    pub version: u64,
}

/// What one render item draws.
#[derive(Debug, Clone, Copy)]
pub enum RenderContent<'a> {
    /// Vector drawing.
    Graphics {
        /// The drawing.
        graphics: &'a Graphics,
        /// Its cache key.
        key: GraphicsKey,
    },
    /// A `Bitmap` object's pixels, looked up in [`RenderList::bitmaps`].
    Bitmap(BitmapRef),
    /// A `TextField`'s text, drawn from its glyph mask ([`TextField::rasterize`]) offset by
    /// its [`x_shift`](TextField::x_shift).
    Text(&'a TextField),
}

/// One thing to draw, in stage coordinates.
#[derive(Debug, Clone, Copy)]
pub struct RenderItem<'a> {
    /// The object this item comes from.
    pub object: ObjectId,
    /// Local to stage coordinates.
    pub matrix: Matrix,
    /// The concatenated colour transform, alpha included.
    pub color_transform: ColorTransform,
    /// The object's own filters (applied by backends that support them).
    pub filters: &'a [BitmapFilter],
    /// What to draw.
    pub content: RenderContent<'a>,
}

/// A container whose filters apply to its whole branch, as Flash filters a container's
/// composite: `items[start..end]` (its own graphics and every descendant) are drawn together
/// off-screen and then filtered. Groups are listed in paint order of their first item; an
/// inner group's range lies inside its outer group's and comes after it. A filtered object
/// without children is not a group: its item carries the filters.
#[derive(Debug, Clone, Copy)]
pub struct FilterGroup<'a> {
    /// The filtered container.
    pub object: ObjectId,
    /// First item of the branch.
    pub start: usize,
    /// One past the branch's last item.
    pub end: usize,
    /// The container's local-to-stage matrix (filters use its origin, not its scale).
    pub matrix: Matrix,
    /// The filters, in order.
    pub filters: &'a [BitmapFilter],
}

/// A frame's drawing, bottom to top, with the stage settings a backend needs.
#[derive(Debug, Clone)]
pub struct RenderList<'a> {
    /// Stage width in pixels.
    pub width: f64,
    /// Stage height in pixels.
    pub height: f64,
    /// `0xRRGGBB` painted under everything.
    pub background: u32,
    /// Anti-aliasing level.
    pub quality: StageQuality,
    /// Items in paint order: later items are drawn on top.
    pub items: Vec<RenderItem<'a>>,
    /// Pixels for bitmap items and bitmap fills.
    pub bitmaps: &'a BitmapLibrary,
    /// Filtered containers, whose item ranges are drawn and filtered as one.
    pub groups: Vec<FilterGroup<'a>>,
}

impl<'a> RenderList<'a> {
    /// Flattens the tree under `display.root()` for a stage of the given size.
    ///
    /// Invisible objects and their subtrees are skipped; so is any object whose effective
    /// alpha multiplier and offset make it fully transparent, and any whose matrix holds a
    /// non-finite number. The walk is iterative, so depth is limited only by memory. A stage
    /// whose root holds [`SPLIT_CHILDREN`] children or more is walked on two threads when the
    /// machine has two cores (each half of the root's children on one), with the same result.
    pub fn new(
        display: &'a DisplayList,
        bitmaps: &'a BitmapLibrary,
        width: f64,
        height: f64,
    ) -> Self {
        let walked =
            walk(display, display.root(), Matrix::IDENTITY, ColorTransform::IDENTITY, false);
        RenderList::assemble(walked, bitmaps, width, height)
    }

    /// A list of walked items and groups on a white background at the default quality.
    fn assemble(
        (items, groups): (Vec<RenderItem<'a>>, Vec<FilterGroup<'a>>),
        bitmaps: &'a BitmapLibrary,
        width: f64,
        height: f64,
    ) -> Self {
        RenderList {
            width,
            height,
            background: 0xFFFFFF,
            quality: StageQuality::default(),
            items,
            bitmaps,
            groups,
        }
    }
}

/// Flattens the tree under `start`, with `matrix` and `color_transform` as the parent's.
/// With `ignore_start`, `start`'s own transform, colour transform, visibility and filters
/// are skipped.
///
/// The stage's own walk, when the root holds at least [`SPLIT_CHILDREN`] children and the
/// machine has a second core, walks the first and second halves of the root's children at
/// the same time and joins the two lists: the same list, item for item.
fn walk<'a>(
    display: &'a DisplayList,
    start: ObjectId,
    matrix: Matrix,
    color_transform: ColorTransform,
    ignore_start: bool,
) -> (Vec<RenderItem<'a>>, Vec<FilterGroup<'a>>) {
    let mut walk = Walk::new(display, start, ignore_start);
    // The whole stage draws about one item per object: reserving that once spares a large
    // list the copies of growing by doubling (a subtree's list grows as it goes).
    if start == display.root() {
        walk.items.reserve(display.len());
    }
    let Some(top) = walk.visit(start, matrix, color_transform) else {
        return (walk.items, walk.groups);
    };
    let split = start == display.root()
        && !ignore_start
        && top.close.is_none()
        && top.children.len() >= SPLIT_CHILDREN
        && two_cores();
    if !split {
        walk.open.push(top);
        walk.run();
        return (walk.items, walk.groups);
    }
    let (first, second) = top.children.split_at(top.children.len() / 2);
    let mut other = Walk::new(display, start, ignore_start);
    other.items.reserve(second.len());
    std::thread::scope(|s| {
        let done = s.spawn(|| {
            other.open.push(Open { children: second, ..top });
            other.run();
        });
        walk.open.push(Open { children: first, ..top });
        walk.run();
        if let Err(panic) = done.join() {
            std::panic::resume_unwind(panic);
        }
    });
    let base = walk.items.len();
    walk.items.extend_from_slice(&other.items);
    walk.groups.extend(other.groups.into_iter().map(|g| FilterGroup {
        start: g.start + base,
        end: g.end + base,
        ..g
    }));
    (walk.items, walk.groups)
}

/// The fewest children of the root for the stage's walk to take two threads: below it, the
/// second thread costs more than it saves.
pub const SPLIT_CHILDREN: usize = 8192;

/// Whether the machine runs two threads at once (asked once).
fn two_cores() -> bool {
    static CORES: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get())) >= 2
}

/// A container whose children are being walked: the next child to visit, the container's
/// matrix and colour transform (its children's parent values), and the filter group to
/// close once its last descendant is listed.
#[derive(Clone, Copy)]
struct Open<'a> {
    children: &'a [ObjectId],
    next: usize,
    matrix: Matrix,
    ct: ColorTransform,
    close: Option<usize>,
}

/// One walk's lists and the containers it is inside.
struct Walk<'a> {
    display: &'a DisplayList,
    start: ObjectId,
    ignore_start: bool,
    items: Vec<RenderItem<'a>>,
    groups: Vec<FilterGroup<'a>>,
    /// Only containers go on the stack (not every child with its parent's transforms), so
    /// a wide stage costs no stack traffic per object.
    open: Vec<Open<'a>>,
}

impl<'a> Walk<'a> {
    fn new(display: &'a DisplayList, start: ObjectId, ignore_start: bool) -> Self {
        Walk {
            display,
            start,
            ignore_start,
            items: Vec::new(),
            groups: Vec::new(),
            open: Vec::new(),
        }
    }

    /// Visits every child left in the open containers, depth first, in paint order.
    fn run(&mut self) {
        while let Some(top) = self.open.last_mut() {
            if let Some(&child) = top.children.get(top.next) {
                top.next += 1;
                let (matrix, ct) = (top.matrix, top.ct);
                if let Some(open) = self.visit(child, matrix, ct) {
                    self.open.push(open);
                }
            } else {
                if let Some(g) = top.close {
                    self.groups[g].end = self.items.len();
                }
                self.open.pop();
            }
        }
    }

    /// Lists object `id` under its parent's matrix and colour transform (its item, and its
    /// group when it is a filtered container); returns it as a container to walk into when
    /// it is drawn and has children.
    fn visit(
        &mut self,
        id: ObjectId,
        parent_matrix: Matrix,
        parent_ct: ColorTransform,
    ) -> Option<Open<'a>> {
        let obj = self.display.get(id).ok()?;
        // `BitmapData.draw` ignores the source's own transform and visibility.
        let own = !(self.ignore_start && id == self.start);
        if own && !obj.visible() {
            return None;
        }
        let matrix = if obj.kind() == ObjectKind::Stage || !own {
            parent_matrix
        } else {
            obj.matrix().then(&parent_matrix)
        };
        // The object's `alpha` is its colour transform's alpha multiplier, as in Flash.
        let mut ct = parent_ct;
        if own {
            ct.concat(&obj.color_transform());
        }
        let invisible = ct.alpha_multiplier <= 0.0 && ct.alpha_offset <= 0.0;
        if invisible || !matrix.is_finite() {
            return None;
        }
        let content = match obj.bitmap() {
            Some(b) => Some(RenderContent::Bitmap(b)),
            None if obj.text_field().is_some_and(|t| !t.text().is_empty()) => {
                obj.text_field().map(RenderContent::Text)
            }
            None if !obj.graphics().is_empty() => Some(RenderContent::Graphics {
                graphics: obj.graphics(),
                key: GraphicsKey { object: id, version: obj.graphics().version() },
            }),
            None => None,
        };
        let filters: &'a [BitmapFilter] = if own { obj.filters() } else { &[] };
        let children = obj.children();
        let group = !filters.is_empty() && !children.is_empty();
        let mut close = None;
        if group {
            let start = self.items.len();
            self.groups.push(FilterGroup { object: id, start, end: start, matrix, filters });
            close = Some(self.groups.len() - 1);
        }
        if let Some(content) = content {
            self.items.push(RenderItem {
                object: id,
                matrix,
                color_transform: ct,
                filters: if group { &[] } else { filters },
                content,
            });
        }
        // The children are drawn in order after the container's own graphics, above it.
        (!children.is_empty()).then_some(Open { children, next: 0, matrix, ct, close })
    }
}

impl<'a> RenderList<'a> {
    /// The list `BitmapData.draw(source, matrix, color_transform)` draws: `source` and its
    /// children in `source`'s own coordinates mapped by `matrix`, ignoring `source`'s own
    /// transform, colour transform and visibility (as Flash), with `color_transform` applied
    /// to everything. The size is the target bitmap's; the background is unused.
    pub fn of_object(
        display: &'a DisplayList,
        bitmaps: &'a BitmapLibrary,
        source: ObjectId,
        matrix: Matrix,
        color_transform: ColorTransform,
        width: f64,
        height: f64,
    ) -> Self {
        RenderList::assemble(
            walk(display, source, matrix, color_transform, true),
            bitmaps,
            width,
            height,
        )
    }
}

impl<S> Stage<S> {
    /// This frame's render list: the stage's size, background and quality, its bitmaps, and
    /// the visible tree in paint order.
    pub fn render_list(&self) -> RenderList<'_> {
        let mut list = RenderList::new(
            self.display(),
            self.bitmaps(),
            self.stage_width(),
            self.stage_height(),
        );
        list.background = self.background_color();
        list.quality = self.quality();
        list
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn draw_square(stage: &mut Stage, id: ObjectId) {
        let g = stage.get_mut(id).unwrap().graphics_mut();
        g.begin_fill(0xFF0000, 1.0);
        g.draw_rect(0.0, 0.0, 10.0, 10.0);
    }

    /// An item as compared: object, matrix and colour transform (as bits), filter count,
    /// content key.
    type ItemSummary = (ObjectId, Vec<u64>, usize, u64);
    /// A group as compared: object and range.
    type GroupSummary = (ObjectId, usize, usize);

    /// Every item's and every group's summary.
    fn summary(list: &RenderList<'_>) -> (Vec<ItemSummary>, Vec<GroupSummary>) {
        let items = list
            .items
            .iter()
            .map(|i| {
                let m = i.matrix;
                let mut bits: Vec<u64> =
                    [m.a, m.b, m.c, m.d, m.tx, m.ty].iter().map(|v| v.to_bits()).collect();
                bits.extend(i.color_transform.fields().iter().map(|v| v.to_bits()));
                let content = match i.content {
                    RenderContent::Graphics { key, .. } => key.version,
                    RenderContent::Bitmap(_) => u64::MAX,
                    RenderContent::Text(_) => u64::MAX - 1,
                };
                (i.object, bits, i.filters.len(), content)
            })
            .collect();
        let groups = list.groups.iter().map(|g| (g.object, g.start, g.end)).collect();
        (items, groups)
    }

    #[test]
    fn a_wide_stage_walked_on_two_threads_lists_what_one_thread_lists() {
        let mut stage: Stage = Stage::new(100.0, 100.0);
        let root = stage.root();
        let n = SPLIT_CHILDREN * 2 + 7;
        for i in 0..n {
            // Shapes, with now and then a faded or hidden one, a nested sprite, and filtered
            // containers (groups) on both sides of the middle.
            let id = if i % 97 == 0 {
                let outer = stage.create_sprite();
                draw_square(&mut stage, outer);
                let inner = stage.create_shape();
                draw_square(&mut stage, inner);
                stage.add_child(outer, inner).unwrap();
                stage.get_mut(inner).unwrap().set_position(3.0, 4.0);
                if i % 2 == 0 {
                    let blur = crate::filters::BlurFilter::new(2.0, 2.0, 1);
                    stage.get_mut(outer).unwrap().set_filters(vec![blur.into()]);
                }
                outer
            } else {
                let s = stage.create_shape();
                draw_square(&mut stage, s);
                s
            };
            stage.add_child(root, id).unwrap();
            let o = stage.get_mut(id).unwrap();
            o.set_position(i as f64 * 0.01, (i % 13) as f64);
            o.set_rotation((i % 7) as f64 * 10.0);
            match i % 31 {
                0 => o.set_alpha(0.0),
                1 => o.set_visible(false),
                2 => o.set_alpha(0.5),
                _ => {}
            }
        }
        assert!(two_cores() || std::thread::available_parallelism().is_err());
        let split = stage.render_list();
        // The same tree walked as a `BitmapData.draw` of the stage, which never splits.
        let display = stage.display();
        let whole = RenderList::of_object(
            display,
            stage.bitmaps(),
            root,
            Matrix::IDENTITY,
            ColorTransform::IDENTITY,
            100.0,
            100.0,
        );
        let (a, b) = (summary(&split), summary(&whole));
        let middle = a.0.len() / 2;
        assert!(a.1.iter().filter(|g| g.1 > middle).count() > 20, "groups past the middle");
        assert!(a.0.len() > n * 9 / 10, "{}", a.0.len());
        assert!(a == b, "the split walk lists the same items and groups");
    }

    #[test]
    fn paint_order_and_concatenation() {
        let mut stage: Stage = Stage::new(100.0, 100.0);
        let root = stage.root();
        let parent = stage.create_sprite();
        let a = stage.create_shape();
        let b = stage.create_shape();
        for id in [parent, a, b] {
            draw_square(&mut stage, id);
        }
        stage.add_child(root, parent).unwrap();
        stage.add_child(parent, a).unwrap();
        stage.add_child(parent, b).unwrap();
        stage.get_mut(parent).unwrap().set_position(10.0, 20.0);
        stage.get_mut(parent).unwrap().set_alpha(0.5);
        stage.get_mut(b).unwrap().set_position(5.0, 0.0);
        stage.get_mut(b).unwrap().set_alpha(0.5);
        let list = stage.render_list();
        let order: Vec<_> = list.items.iter().map(|i| i.object).collect();
        assert_eq!(order, vec![parent, a, b], "a container's graphics draw beneath its children");
        let ib = &list.items[2];
        assert_eq!((ib.matrix.tx, ib.matrix.ty), (15.0, 20.0));
        assert_eq!(ib.color_transform.alpha_multiplier, 0.25);
        assert_eq!((list.width, list.height, list.background), (100.0, 100.0, 0xFFFFFF));
        match ib.content {
            RenderContent::Graphics { key, .. } => assert_eq!(key.object, b),
            _ => panic!("expected graphics"),
        }
    }

    #[test]
    fn invisible_and_transparent_subtrees_are_skipped() {
        let mut stage: Stage = Stage::new(100.0, 100.0);
        let root = stage.root();
        let hidden = stage.create_sprite();
        let child = stage.create_shape();
        let clear = stage.create_shape();
        draw_square(&mut stage, child);
        draw_square(&mut stage, clear);
        stage.add_child(root, hidden).unwrap();
        stage.add_child(hidden, child).unwrap();
        stage.add_child(root, clear).unwrap();
        stage.get_mut(hidden).unwrap().set_visible(false);
        stage.get_mut(clear).unwrap().set_alpha(0.0);
        assert!(stage.render_list().items.is_empty());
        stage.get_mut(hidden).unwrap().set_visible(true);
        assert_eq!(stage.render_list().items.len(), 1);
    }

    #[test]
    fn filtered_containers_group_their_branch() {
        use crate::filters::{BitmapFilter, BlurFilter};
        let mut stage: Stage = Stage::new(100.0, 100.0);
        let root = stage.root();
        let outer = stage.create_sprite();
        let inner = stage.create_sprite();
        let a = stage.create_shape();
        let b = stage.create_shape();
        let after = stage.create_shape();
        for id in [outer, a, b, after] {
            draw_square(&mut stage, id);
        }
        stage.add_child(root, outer).unwrap();
        stage.add_child(outer, inner).unwrap();
        stage.add_child(inner, a).unwrap();
        stage.add_child(outer, b).unwrap();
        stage.add_child(root, after).unwrap();
        let blur = vec![BitmapFilter::Blur(BlurFilter::default())];
        for id in [outer, inner, b] {
            stage.get_mut(id).unwrap().set_filters(blur.clone());
        }
        let list = stage.render_list();
        let order: Vec<_> = list.items.iter().map(|i| i.object).collect();
        assert_eq!(order, vec![outer, a, b, after]);
        let spans: Vec<_> = list.groups.iter().map(|g| (g.object, g.start, g.end)).collect();
        assert_eq!(spans, vec![(outer, 0, 3), (inner, 1, 2)]);
        assert!(list.items[0].filters.is_empty(), "the group carries the container's filters");
        assert_eq!(list.items[2].filters.len(), 1, "a leaf keeps its own");
    }

    #[test]
    fn deep_trees_flatten_without_recursion() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let mut parent = stage.root();
        for _ in 0..100_000 {
            let s = stage.create_sprite();
            stage.add_child(parent, s).unwrap();
            parent = s;
        }
        draw_square(&mut stage, parent);
        assert_eq!(stage.render_list().items.len(), 1);
    }
}
