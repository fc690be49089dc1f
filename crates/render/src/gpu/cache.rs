//! The tessellation cache: meshes per Graphics path, kept while the object's drawing
//! ([`GraphicsKey`] version) is unchanged.
//!
//! Fills and normal strokes are tessellated in local space and reused while the on-screen
//! scale stays within [`SCALE_BAND`] of the one they were flattened for, so moving, rotating
//! or fading an object costs no tessellation. Strokes whose width is set in device pixels
//! (hairlines and strokes thinner than a pixel, the `None`/`Vertical`/`Horizontal` scale
//! modes) are tessellated in device space: reused while the object only moves, re-made when
//! its rotation, scale or skew changes (and, with pixel hinting, when it moves).

use super::tessellate::Mesh;
use kinetica_core::display::ObjectId;
use kinetica_core::render_list::GraphicsKey;
use std::collections::HashMap;
use std::sync::Arc;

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
    mesh: Option<Arc<Mesh>>,
}

struct Entry {
    version: u64,
    frame: u64,
    paths: Vec<Option<Slot>>,
}

/// Meshes per (object, path index), with a count of the tessellations each frame needed.
#[derive(Default)]
pub(crate) struct TessellationCache {
    entries: HashMap<ObjectId, Entry>,
    frame: u64,
    this_frame: usize,
    last_frame: usize,
    /// When false every lookup tessellates afresh (the benchmark's baseline).
    pub disabled: bool,
}

impl TessellationCache {
    /// Starts a frame: resets the tessellation count.
    pub(crate) fn begin_frame(&mut self) {
        self.frame += 1;
        self.this_frame = 0;
    }

    /// Ends a frame: drops every object not drawn in it and publishes the count.
    pub(crate) fn end_frame(&mut self) {
        let frame = self.frame;
        self.entries.retain(|_, e| e.frame == frame);
        self.last_frame = self.this_frame;
    }

    /// Tessellations done by the last completed frame.
    pub(crate) fn last_frame(&self) -> usize {
        self.last_frame
    }

    /// The mesh of path `index` of the drawing `key` in `space`, from the cache or made by
    /// `tessellate` (and counted). `None` when there is nothing to draw.
    pub(crate) fn mesh(
        &mut self,
        key: GraphicsKey,
        index: usize,
        space: MeshSpace,
        tessellate: impl FnOnce() -> Option<Mesh>,
    ) -> Option<Arc<Mesh>> {
        let frame = self.frame;
        let entry = self.entries.entry(key.object).or_insert_with(|| Entry {
            version: key.version,
            frame,
            paths: Vec::new(),
        });
        if entry.version != key.version {
            entry.version = key.version;
            entry.paths.clear();
        }
        entry.frame = frame;
        if entry.paths.len() <= index {
            entry.paths.resize_with(index + 1, || None);
        }
        let slot = &mut entry.paths[index];
        if !self.disabled
            && let Some(s) = slot
            && s.space.serves(&space)
        {
            return s.mesh.clone();
        }
        self.this_frame += 1;
        let mesh = tessellate().filter(|m| !m.is_empty()).map(Arc::new);
        *slot = Some(Slot { space, mesh: mesh.clone() });
        mesh
    }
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
        let first = cache.mesh(k, 0, MeshSpace::Local { scale: 1.0 }, rect).unwrap();
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1);
        for scale in [0.5, 1.0, 1.9, 2.0] {
            cache.begin_frame();
            let again = cache.mesh(k, 0, MeshSpace::Local { scale }, rect).unwrap();
            cache.end_frame();
            assert_eq!((again.id, cache.last_frame()), (first.id, 0), "scale {scale}");
        }
        cache.begin_frame();
        let bigger = cache.mesh(k, 0, MeshSpace::Local { scale: 2.5 }, rect).unwrap();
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
        cache.mesh(k, 0, dev(1.0), rect);
        cache.mesh(k, 0, dev(1.0), rect);
        cache.mesh(k, 0, dev(2.0), rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 2);
        cache.begin_frame();
        cache.mesh(GraphicsKey { version: 2, ..k }, 0, dev(2.0), rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1, "a new version invalidates");
        cache.begin_frame();
        cache.end_frame();
        cache.begin_frame();
        cache.mesh(GraphicsKey { version: 2, ..k }, 0, dev(2.0), rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1, "an object missing from a frame is dropped");
        cache.disabled = true;
        cache.begin_frame();
        cache.mesh(GraphicsKey { version: 2, ..k }, 0, dev(2.0), rect);
        cache.end_frame();
        assert_eq!(cache.last_frame(), 1, "a disabled cache always tessellates");
    }
}
