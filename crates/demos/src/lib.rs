//! The demos of *Foundation ActionScript 3.0 Animation: Making Things Move!*, ported to
//! Kinetica. The registry and the demos arrive with the sandbox issue.

pub use kinetica_core as core;
