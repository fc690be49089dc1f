//! A GPU renderer for a suite that needs one: a machine without drivers fails loudly
//! instead of passing silently, unless the skip is asked for.

use kinetica_render::GpuRenderer;

/// The environment variable that turns "no adapter" from a failure into a skip.
pub const SKIP_GPU_VAR: &str = "KINETICA_SKIP_GPU";

/// A headless GPU renderer for the suite `what`: `None` (with a line on stderr saying `what`
/// is skipped) only when there is no adapter and `KINETICA_SKIP_GPU` is set.
///
/// # Panics
/// When no renderer can be made and `KINETICA_SKIP_GPU` is not set: a test suite that needs
/// a GPU must not pass on a machine without one.
pub fn gpu_or_skip(what: &str) -> Option<GpuRenderer> {
    match GpuRenderer::new_headless() {
        Ok(r) => Some(r),
        Err(e) if std::env::var_os(SKIP_GPU_VAR).is_some() => {
            eprintln!("SKIPPING {what} ({SKIP_GPU_VAR} set): {e}");
            None
        }
        Err(e) => panic!(
            "{what} needs a GPU adapter and found none: {e}\n\
             install mesa-vulkan-drivers (lavapipe) or set {SKIP_GPU_VAR}=1 to skip"
        ),
    }
}
