//! The demos, one module per book chapter.

pub mod ch02;
pub mod ch05;
pub mod ch06;
