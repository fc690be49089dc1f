//! How the GPU benches report a frame's draw calls and uploads: a line on stderr, and a
//! tab-separated row appended to the file `BENCH_GPU_STATS` names (read by
//! `scripts/bench-report`). Shared by `kinetica-render`'s GPU bench and the Bunnymark bench.

use kinetica_render::FrameStats;

/// Reports `stats` under the bench id `id`.
pub fn note_stats(id: &str, stats: &FrameStats) {
    eprintln!(
        "{id}: {} draw calls, {} uploads ({} bytes), {} records",
        stats.draw_calls, stats.uploads, stats.upload_bytes, stats.records
    );
    if let Ok(path) = std::env::var("BENCH_GPU_STATS") {
        use std::io::Write;
        let file = std::fs::OpenOptions::new().create(true).append(true).open(&path);
        if let Ok(mut f) = file {
            let FrameStats { draw_calls, uploads, upload_bytes, records } = *stats;
            let _ = writeln!(f, "{id}\t{draw_calls}\t{uploads}\t{upload_bytes}\t{records}");
        }
    }
}
