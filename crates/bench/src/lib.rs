//! Kinetica's cross-crate performance suite: the Bunnymark scene shared by the criterion
//! bench (`benches/bunnymark.rs`) and by `bench-report`, whose search for the largest count
//! that fits a 60 fps frame must time exactly the frame the bench times.

pub mod bunnymark;
pub mod estimates;
