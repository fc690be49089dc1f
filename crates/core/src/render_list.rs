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
    /// non-finite number. The walk is iterative, so depth is limited only by memory.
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
fn walk<'a>(
    display: &'a DisplayList,
    start: ObjectId,
    matrix: Matrix,
    color_transform: ColorTransform,
    ignore_start: bool,
) -> (Vec<RenderItem<'a>>, Vec<FilterGroup<'a>>) {
    /// A container whose children are being walked: the next child to visit, the
    /// container's matrix and colour transform (its children's parent values), and the
    /// filter group to close once its last descendant is listed.
    struct Open<'a> {
        children: &'a [ObjectId],
        next: usize,
        matrix: Matrix,
        ct: ColorTransform,
        close: Option<usize>,
    }
    let mut items = Vec::new();
    // The whole stage draws about one item per object: reserving that once spares a large
    // list the copies of growing by doubling (a subtree's list grows as it goes).
    if start == display.root() {
        items.reserve(display.len());
    }
    let mut groups: Vec<FilterGroup<'a>> = Vec::new();
    // Only containers go on the stack (not every child with its parent's transforms), so
    // a wide stage costs no stack traffic per object.
    let mut open: Vec<Open<'a>> = Vec::new();
    let mut next = Some((start, matrix, color_transform));
    loop {
        let (id, parent_matrix, parent_ct) = match next.take() {
            Some(visit) => visit,
            None => {
                let Some(top) = open.last_mut() else { break };
                if let Some(&child) = top.children.get(top.next) {
                    top.next += 1;
                    (child, top.matrix, top.ct)
                } else {
                    if let Some(g) = top.close {
                        groups[g].end = items.len();
                    }
                    open.pop();
                    continue;
                }
            }
        };
        let Ok(obj) = display.get(id) else { continue };
        // `BitmapData.draw` ignores the source's own transform and visibility.
        let own = !(ignore_start && id == start);
        if own && !obj.visible() {
            continue;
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
            continue;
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
            groups.push(FilterGroup {
                object: id,
                start: items.len(),
                end: items.len(),
                matrix,
                filters,
            });
            close = Some(groups.len() - 1);
        }
        if let Some(content) = content {
            items.push(RenderItem {
                object: id,
                matrix,
                color_transform: ct,
                filters: if group { &[] } else { filters },
                content,
            });
        }
        // The children are drawn in order after the container's own graphics, above it.
        if !children.is_empty() {
            open.push(Open { children, next: 0, matrix, ct, close });
        }
    }
    (items, groups)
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
