//! GPU batching on the book's demos: for every demo golden case (the table in
//! `golden/table.rs`), the GPU backend's frame issues at most one draw call per paint
//! change in its render list, counted here from the list itself: a change is any step from
//! one path or bitmap to the next whose paint differs (solid, gradient, a bitmap of another
//! BitmapData), and every text item and filtered item or group is a paint of its own (a
//! texture the frame makes).
//!
//! Without an adapter the test fails loudly; set `KINETICA_SKIP_GPU=1` to skip on purpose.

// The table's tolerances are for CPU-versus-frozen-image checks; this test needs only ids.
#[allow(dead_code)]
#[path = "golden/table.rs"]
mod table;

use kinetica_core::Matrix;
use kinetica_core::bitmap::BitmapId;
use kinetica_core::graphics::{Fill, PathItem};
use kinetica_core::render_list::{RenderContent, RenderList};
use kinetica_core::stage::InputScript;
use kinetica_demos::find;
use kinetica_render::limits::MAX_FILTERS;
use kinetica_test_support::gpu_or_skip;
use table::GOLDENS;

/// What one drawn thing paints with, as far as batching goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Paint {
    Solid,
    Gradient,
    Bitmap(BitmapId),
    /// A texture of its own (text, a filtered item or group), numbered in paint order.
    Own(usize),
}

/// The paint of every drawn thing of `list`, in paint order.
fn paints(list: &RenderList<'_>) -> Vec<Paint> {
    let fill = |f: &Fill| match f {
        Fill::Solid { .. } => Paint::Solid,
        Fill::Gradient(_) => Paint::Gradient,
        Fill::Bitmap(b) => Paint::Bitmap(b.bitmap),
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < list.items.len() {
        // The outermost filtered group starting here is one layer.
        let group = list
            .groups
            .iter()
            .filter(|g| g.start == i && g.end > g.start && g.filters.len() <= MAX_FILTERS)
            .max_by_key(|g| g.end);
        if let Some(g) = group {
            out.push(Paint::Own(out.len()));
            i = g.end;
            continue;
        }
        let item = &list.items[i];
        i += 1;
        if !item.filters.is_empty() && item.filters.len() <= MAX_FILTERS {
            out.push(Paint::Own(out.len()));
            continue;
        }
        match item.content {
            RenderContent::Graphics { graphics, .. } => {
                out.extend(graphics.paths().iter().map(|p| match p {
                    PathItem::Fill(f) => fill(&f.fill),
                    PathItem::Stroke(s) => fill(&s.paint),
                }));
            }
            RenderContent::Bitmap(b) => out.push(Paint::Bitmap(b.id)),
            RenderContent::Text(_) => out.push(Paint::Own(out.len())),
        }
    }
    out
}

/// How many runs of one paint `paints` has: 1 + its paint changes (0 when empty).
fn runs(paints: &[Paint]) -> usize {
    paints.windows(2).filter(|w| w[0] != w[1]).count() + usize::from(!paints.is_empty())
}

#[test]
fn paint_runs_count_changes_only() {
    use Paint::*;
    assert_eq!(runs(&[]), 0);
    assert_eq!(runs(&[Solid, Solid, Gradient, Gradient, Solid]), 3);
    assert_eq!(runs(&[Own(0), Own(1)]), 2);
}

#[test]
fn every_demo_draws_at_most_one_call_per_paint_change() {
    let Some(mut gpu) = gpu_or_skip("demo GPU batching") else { return };
    let mut total = (0, 0);
    for g in GOLDENS {
        let mut demo = find(g.id).expect("golden id in the catalog").create(g.seed).unwrap();
        let script = InputScript::parse(g.script).expect("golden script parses");
        demo.run_script(&script, g.frames);
        let list = demo.render_list();
        let most = runs(&paints(&list));
        let draws = gpu.prepare(&list, &Matrix::IDENTITY);
        assert!(draws <= most, "{}: {draws} draw calls for {most} runs of one paint", g.id);
        assert_eq!(gpu.last_frame_stats().draw_calls, draws, "{}", g.id);
        total = (total.0 + draws, total.1 + most);
    }
    eprintln!("{} draw calls over all demo goldens, {} paint runs", total.0, total.1);
}
