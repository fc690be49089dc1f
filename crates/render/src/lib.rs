//! Kinetica's renderers. The CPU (tiny-skia) and GPU (wgpu) backends arrive with their
//! issues; for now this crate re-exports the core types a renderer consumes.

pub use kinetica_core as core;
