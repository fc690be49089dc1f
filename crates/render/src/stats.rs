//! What one frame cost the GPU backend in commands: draw calls and uploads, for tests that
//! pin batching down and benchmarks that report it.

/// Counts of the last frame the GPU backend drew (or prepared with `GpuRenderer::prepare`),
/// from `GpuRenderer::last_frame_stats` or [`Renderer::last_frame_stats`](crate::Renderer::last_frame_stats).
///
/// A draw call is one `draw_indexed` in the stage pass: consecutive paths that share a
/// paint kind (solid, gradient) go out in one, and so do consecutive bitmaps or bitmap
/// fills of the same BitmapData; a draw is split only where the paint changes, where a
/// record page or ramp page ends, or where the run's vertices would pass the device's
/// largest buffer. A run whose items all use one mesh (sprites of one size, drawings with
/// equal commands) is one instanced draw, however long, and inside a longer run a stretch
/// of 256 or more items of one mesh is an instanced draw of its own. An upload is one
/// `write_buffer`/`write_texture` or one buffer or texture created with data (records,
/// gradient ramps, bitmaps, text and filter layers, vertex and index buffers of changed
/// batches, which for an instanced draw hold its one mesh, the frame's globals);
/// `upload_bytes` is their total size. Filter shader passes are counted by `GpuRenderer::blur_passes_last_frame`, not
/// here.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FrameStats {
    /// Draw calls in the stage pass.
    pub draw_calls: usize,
    /// Buffer and texture writes (including buffers and textures created with data).
    pub uploads: usize,
    /// Bytes those writes carried.
    pub upload_bytes: usize,
    /// Meshes drawn, one record each (a path, a bitmap, a text or filter layer).
    pub records: usize,
}

impl FrameStats {
    /// Counts one upload of `bytes` bytes.
    #[cfg(feature = "gpu")]
    pub(crate) fn upload(&mut self, bytes: usize) {
        self.uploads += 1;
        self.upload_bytes += bytes;
    }
}
