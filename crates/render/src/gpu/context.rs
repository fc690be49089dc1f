//! Finding an adapter and making a device, and watching it for loss and errors.

use super::error::GpuError;
use kinetica_core::stage::StageQuality;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// A device and queue with what the renderer learned about them.
pub(crate) struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// The adapter's description, when this renderer chose the adapter.
    pub adapter: Option<wgpu::AdapterInfo>,
    /// MSAA sample counts the target format supports (always 1 and 4 without an adapter,
    /// the counts WebGPU guarantees).
    pub sample_counts: Vec<u32>,
    lost: Arc<AtomicBool>,
    errors: Arc<Mutex<Vec<String>>>,
}

impl Gpu {
    /// Wraps a device. On a device of our own (`watch`) the loss callback and an error
    /// handler are installed (wgpu's default handler panics; this one records the message);
    /// a host's device keeps the host's handlers, and frames catch their own errors in
    /// error scopes either way.
    pub(crate) fn wrap(
        device: wgpu::Device,
        queue: wgpu::Queue,
        adapter: Option<wgpu::AdapterInfo>,
        sample_counts: Vec<u32>,
        watch: bool,
    ) -> Gpu {
        let lost = Arc::new(AtomicBool::new(false));
        let errors = Arc::new(Mutex::new(Vec::new()));
        if watch {
            let flag = lost.clone();
            device.set_device_lost_callback(move |_, _| flag.store(true, Ordering::SeqCst));
            let sink = errors.clone();
            device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
                if let Ok(mut v) = sink.lock() {
                    v.push(e.to_string());
                }
            }));
        }
        Gpu { device, queue, adapter, sample_counts, lost, errors }
    }

    /// Runs `f` inside validation and out-of-memory error scopes, returning what they caught
    /// along with the result.
    pub(crate) fn scoped<T>(&self, f: impl FnOnce() -> T) -> (T, Option<String>) {
        let oom = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let out = f();
        let v = pollster::block_on(validation.pop());
        let o = pollster::block_on(oom.pop());
        (out, v.or(o).map(|e| e.to_string()))
    }

    /// Finds an adapter (the backends in `WGPU_BACKEND` if set, else all; a high-performance
    /// one first, then a fallback/software one) and opens a device on it.
    pub(crate) fn headless(format: wgpu::TextureFormat) -> Result<Gpu, GpuError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        if let Some(b) = wgpu::Backends::from_env() {
            desc.backends = b;
        }
        let backends = desc.backends;
        let instance = wgpu::Instance::new(desc);
        let request = |fallback| {
            pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: fallback,
                compatible_surface: None,
                apply_limit_buckets: false,
            }))
        };
        let adapter = request(false)
            .or_else(|_| request(true))
            .map_err(|e| GpuError::NoAdapter(format!("backends {backends:?}: {e}")))?;
        let info = adapter.get_info();
        let limits = wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits());
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("kinetica"),
            required_features: wgpu::Features::empty(),
            required_limits: limits,
            ..Default::default()
        }))
        .map_err(|e| GpuError::RequestDevice(e.to_string()))?;
        let flags = adapter.get_texture_format_features(format).flags;
        let counts =
            [1, 2, 4, 8].into_iter().filter(|&n| flags.sample_count_supported(n)).collect();
        Ok(Gpu::wrap(device, queue, Some(info), counts, true))
    }

    /// Whether the device has been lost.
    pub(crate) fn is_lost(&self) -> bool {
        self.lost.load(Ordering::SeqCst)
    }

    /// Errors wgpu reported since the last call.
    pub(crate) fn take_errors(&self) -> Vec<String> {
        self.errors.lock().map(|mut v| std::mem::take(&mut *v)).unwrap_or_default()
    }

    /// MSAA samples for `quality` on this device; see [`pick_samples`].
    pub(crate) fn samples_for(&self, quality: StageQuality) -> u32 {
        pick_samples(&self.sample_counts, quality)
    }
}

/// MSAA samples for `quality` given the counts a format supports: Low 1, Medium 2, High 4,
/// Best 8; a count the format lacks becomes the next supported one up (at most 8), else the
/// largest supported, else 1.
pub(crate) fn pick_samples(supported: &[u32], quality: StageQuality) -> u32 {
    let wanted = match quality {
        StageQuality::Low => return 1,
        StageQuality::Medium => 2,
        StageQuality::High => 4,
        StageQuality::Best => 8,
    };
    let usable = || supported.iter().copied().filter(|&n| (1..=8).contains(&n));
    usable().filter(|&n| n >= wanted).min().or_else(|| usable().max()).unwrap_or(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_follow_quality_within_what_the_format_supports() {
        let all = [1, 2, 4, 8, 16];
        let q = [StageQuality::Low, StageQuality::Medium, StageQuality::High, StageQuality::Best];
        assert_eq!(q.map(|q| pick_samples(&all, q)), [1, 2, 4, 8]);
        // Without the adapter only WebGPU's guaranteed 1 and 4: Medium and Best get 4.
        assert_eq!(q.map(|q| pick_samples(&[1, 4], q)), [1, 4, 4, 4]);
        assert_eq!(q.map(|q| pick_samples(&[1], q)), [1, 1, 1, 1]);
        assert_eq!(q.map(|q| pick_samples(&[], q)), [1, 1, 1, 1]);
    }
}
