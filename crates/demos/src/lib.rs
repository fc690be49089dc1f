//! The demos of *Foundation ActionScript 3.0 Animation: Making Things Move!*, ported to
//! Kinetica, and the registry the sandbox and the CLI run them through.
//!
//! - [`registry`]: how a demo is written ([`BookDemo`], [`Variant`], [`DemoInfo`]), the
//!   catalog ([`catalog`], [`find`], [`closest_ids`]) and a running demo behind the
//!   object-safe [`RunningDemo`] trait.
//! - [`params`](mod@params): typed parameters bound to a demo's fields ([`params!`], [`ParamSpec`]).
//! - [`helpers`]: the book's helper classes (Ball, Arrow, …); [`slider`]: its on-stage
//!   `SimpleSlider`.
//! - [`chapters`]: the demos, one module per chapter, one type per demo.
//!
//! Every demo runs on a stage with [`PixelSnap::Exact`](kinetica_core::display::PixelSnap)
//! positions, so its numbers match the spec's testable facts exactly.

pub mod chapters;
pub mod helpers;
pub mod params;
pub mod registry;
pub mod slider;

pub use kinetica_core as core;
pub use params::{Param, ParamSpec, ParamValue, Params};
pub use registry::{
    BookDemo, DemoEntry, DemoError, DemoInfo, DemoResult, InputKind, Overlay, Run, RunningDemo,
    Variant, catalog, closest_ids, find, lookup, start, start_variant,
};

use chapters::*;

/// The catalog, in book order.
static CATALOG: &[DemoEntry] = &[
    DemoEntry::of::<ch02::Reparenting>(),
    DemoEntry::of::<ch02::KeyCodes>(),
    DemoEntry::of::<ch03::RotateToMouse>(),
    DemoEntry::variant::<ch03::RotateToMouseAtan>(),
    DemoEntry::of::<ch03::Bobbing>(),
    DemoEntry::variant::<ch03::BobbingParams>(),
    DemoEntry::of::<ch03::Wave1>(),
    DemoEntry::of::<ch03::Pulse>(),
    DemoEntry::variant::<ch03::PulseOtherProps>(),
    DemoEntry::of::<ch03::Random>(),
    DemoEntry::variant::<ch03::RandomOtherProps>(),
    DemoEntry::of::<ch03::Wave2>(),
    DemoEntry::of::<ch03::Circle>(),
    DemoEntry::variant::<ch03::CircleSummary>(),
    DemoEntry::of::<ch03::Oval>(),
    DemoEntry::variant::<ch03::OvalSummary>(),
    DemoEntry::of::<ch03::Distance>(),
    DemoEntry::of::<ch03::MouseDistance>(),
    DemoEntry::of::<ch04::DrawingCurves>(),
    DemoEntry::of::<ch04::GradientFillRadial>(),
    DemoEntry::of::<ch04::TransformColor>(),
    DemoEntry::of::<ch04::Filters>(),
    DemoEntry::of::<ch04::AnimatedFilters>(),
    DemoEntry::of::<ch04::BitmapRedSquare>(),
    DemoEntry::of::<ch04::SprayPaint>(),
    DemoEntry::variant::<ch04::SprayPaintBlur>(),
    DemoEntry::of::<ch04::LoadAsset>(),
    DemoEntry::of::<ch04::EmbedAsset>(),
    DemoEntry::of::<ch05::Velocity1>(),
    DemoEntry::variant::<ch05::Velocity2>(),
    DemoEntry::of::<ch05::VelocityAngle>(),
    DemoEntry::of::<ch05::FollowMouse>(),
    DemoEntry::of::<ch05::RotationalVelocity>(),
    DemoEntry::of::<ch05::Acceleration1>(),
    DemoEntry::of::<ch05::Acceleration2>(),
    DemoEntry::variant::<ch05::Acceleration3>(),
    DemoEntry::variant::<ch05::Gravity>(),
    DemoEntry::variant::<ch05::GravityLiftWind>(),
    DemoEntry::variant::<ch05::FollowMouse2>(),
    DemoEntry::of::<ch05::ShipSim>(),
    DemoEntry::of::<ch06::Removal>(),
    DemoEntry::of::<ch06::Fountain>(),
    DemoEntry::variant::<ch06::FountainWind>(),
    DemoEntry::variant::<ch06::ShipSim2>(),
    DemoEntry::of::<ch06::Bouncing>(),
    DemoEntry::variant::<ch06::BouncingDamped>(),
    DemoEntry::variant::<ch06::Bouncing2>(),
    DemoEntry::of::<ch06::Friction1>(),
    DemoEntry::variant::<ch06::Friction2>(),
    DemoEntry::variant::<ch06::ShipSimFriction>(),
    DemoEntry::variant::<ch06::RotationalVelocityFriction>(),
    DemoEntry::of::<ch07::Throwing>(),
    DemoEntry::of::<ch08::Chain>(),
    DemoEntry::of::<ch09::ObjectHitTest>(),
    DemoEntry::of::<ch09::Boxes>(),
    DemoEntry::of::<ch09::PointHitTest>(),
    DemoEntry::variant::<ch09::PointHitTestShape>(),
    DemoEntry::of::<ch09::Distance>(),
    DemoEntry::of::<ch09::Distance2>(),
    DemoEntry::of::<ch09::Bubbles>(),
    DemoEntry::of::<ch09::Bubbles2>(),
    DemoEntry::of::<ch10::Rotate1>(),
    DemoEntry::of::<ch10::Rotate2>(),
    DemoEntry::of::<ch10::Rotate3>(),
    DemoEntry::variant::<ch10::AngleBounce>(),
    DemoEntry::variant::<ch10::AngleBounceOpt>(),
    DemoEntry::variant::<ch10::AngleBounceRotate>(),
    DemoEntry::variant::<ch10::AngleBounceHitTest>(),
    DemoEntry::variant::<ch10::AngleBounceBounds>(),
    DemoEntry::of::<ch10::AngleBounceFinal>(),
    DemoEntry::of::<ch10::MultiAngleBounce>(),
    DemoEntry::of::<ch11::MultiBilliard2>(),
    DemoEntry::of::<ch12::NodeGardenLines>(),
    DemoEntry::of::<ch13::RealWalk>(),
    DemoEntry::of::<ch14::PlayBall>(),
    DemoEntry::of::<ch15::Trees2>(),
    DemoEntry::of::<ch16::CubeMoveCenter>(),
    DemoEntry::of::<ch17::ExtrudedALighting>(),
    DemoEntry::of::<ch18::SkewXY>(),
    DemoEntry::of::<ch19::Timer2>(),
    DemoEntry::variant::<ch19::Timer2UpdateAfterEvent>(),
    DemoEntry::of::<ch19::TimeBased>(),
];
