//! Kinetica's shared test harness, kept out of the published crates: image comparison
//! ([`compare()`], [`parity()`]), the golden-image check with its bless and diff files
//! ([`golden`]), a parity run that collects failures and saves the images ([`ParityRun`]),
//! and the rule that a GPU suite fails loudly without an adapter unless told to skip
//! (`gpu_or_skip`, cargo feature `gpu`).

pub mod compare;
pub mod golden;
#[cfg(feature = "gpu")]
mod gpu;
pub mod parity_run;

pub use compare::{
    Comparison, PARITY_INTERIOR_CHANNEL, PARITY_SHAPE_CHANNEL, Parity, Tolerance, compare, parity,
};
pub use golden::{GoldenDir, GoldenOutcome};
#[cfg(feature = "gpu")]
pub use gpu::{SKIP_GPU_VAR, gpu_or_skip};
pub use parity_run::ParityRun;
