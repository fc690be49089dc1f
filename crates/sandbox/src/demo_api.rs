//! TEMPORARY stand-in for kinetica-demos' registry until it is merged.

use kinetica_core::RenderList;
use kinetica_core::stage::{RawInput, Stage};

/// How a demo is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputKind {
    /// Watch only.
    None,
    /// Mouse.
    Mouse,
    /// Keyboard.
    Keyboard,
}

/// One tweakable parameter.
#[derive(Debug, Clone, Copy)]
pub struct ParamSpec {
    /// Name.
    pub name: &'static str,
    /// Label.
    pub label: &'static str,
    /// Min.
    pub min: f64,
    /// Max.
    pub max: f64,
    /// Default.
    pub default: f64,
    /// Step.
    pub step: f64,
}

/// Static facts.
#[derive(Debug, Clone, Copy)]
pub struct DemoInfo {
    /// Id.
    pub id: &'static str,
    /// Name.
    pub name: &'static str,
    /// Chapter.
    pub chapter: u32,
    /// Description.
    pub description: &'static str,
    /// Input.
    pub input: InputKind,
    /// Hints.
    pub hints: &'static str,
    /// Params.
    pub params: &'static [ParamSpec],
}

/// An entry.
#[derive(Debug)]
pub struct DemoEntry {
    /// Info.
    pub info: DemoInfo,
}

impl DemoEntry {
    /// Starts it.
    pub fn start(&self, seed: u64) -> Box<dyn RunningDemo> {
        Box::new(Ball::new(seed))
    }
}

/// Overlay.
#[derive(Debug, Clone, Copy)]
pub enum Overlay {
    /// Velocity.
    Velocity {
        /// x
        x: f64,
        /// y
        y: f64,
        /// vx
        vx: f64,
        /// vy
        vy: f64,
    },
}

/// Running.
pub trait RunningDemo {
    /// Info.
    fn info(&self) -> &DemoInfo;
    /// Advance.
    fn advance_frame(&mut self);
    /// Frame.
    fn frame(&self) -> u64;
    /// List.
    fn render_list(&self) -> RenderList<'_>;
    /// Size.
    fn stage_size(&self) -> (f64, f64);
    /// fps.
    fn frame_rate(&self) -> f64;
    /// Input.
    fn queue_input(&mut self, input: RawInput);
    /// Param.
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), String>;
    /// Param.
    fn param(&self, name: &str) -> Option<f64>;
    /// Reset.
    fn reset(&mut self, seed: u64);
    /// Trace.
    fn take_trace(&mut self) -> Vec<String>;
    /// Overlays.
    fn overlays(&self) -> Vec<Overlay>;
}

static PARAMS: [ParamSpec; 1] =
    [ParamSpec { name: "gravity", label: "Gravity", min: 0.0, max: 2.0, default: 0.5, step: 0.1 }];

static CATALOG: [DemoEntry; 2] = [
    DemoEntry {
        info: DemoInfo {
            id: "ch06-bouncing",
            name: "Bouncing",
            chapter: 6,
            description: "A ball bounces.",
            input: InputKind::None,
            hints: "",
            params: &PARAMS,
        },
    },
    DemoEntry {
        info: DemoInfo {
            id: "ch07-throwing",
            name: "Throwing",
            chapter: 7,
            description: "Throw a ball.",
            input: InputKind::Mouse,
            hints: "drag",
            params: &PARAMS,
        },
    },
];

/// Catalog.
pub fn catalog() -> &'static [DemoEntry] {
    &CATALOG
}

/// Find.
pub fn find(id: &str) -> Option<&'static DemoEntry> {
    CATALOG.iter().find(|e| e.info.id == id)
}

/// Closest.
pub fn closest_ids(id: &str) -> Vec<&'static str> {
    CATALOG.iter().map(|e| e.info.id).filter(|i| i.contains(&id[..id.len().min(4)])).collect()
}

struct State {
    vx: f64,
    vy: f64,
    g: f64,
    trace: Vec<String>,
}

struct Ball {
    stage: Stage<State>,
    state: State,
    ball: kinetica_core::ObjectId,
}

impl Ball {
    fn new(seed: u64) -> Ball {
        let mut stage: Stage<State> = Stage::new(550.0, 400.0);
        stage.set_seed(seed);
        let ball = stage.create_sprite();
        let g = stage.get_mut(ball).unwrap().graphics_mut();
        g.begin_fill(0xFF0000, 1.0);
        g.draw_circle(0.0, 0.0, 40.0);
        g.end_fill();
        stage.get_mut(ball).unwrap().set_position(100.0, 100.0);
        stage.add_child(stage.root(), ball).unwrap();
        let vx = stage.random() * 10.0;
        Ball { stage, state: State { vx, vy: 0.0, g: 0.5, trace: vec![] }, ball }
    }
}

impl RunningDemo for Ball {
    fn info(&self) -> &DemoInfo {
        &CATALOG[0].info
    }
    fn advance_frame(&mut self) {
        let s = &mut self.state;
        s.vy += s.g;
        let b = self.stage.get_mut(self.ball).unwrap();
        let (mut x, mut y) = (b.x() + s.vx, b.y() + s.vy);
        if x > 510.0 || x < 40.0 {
            s.vx = -s.vx;
            x = x.clamp(40.0, 510.0);
            s.trace.push(format!("bounce x {x}"));
        }
        if y > 360.0 {
            s.vy = -s.vy * 0.9;
            y = 360.0;
        }
        b.set_position(x, y);
        self.stage.advance_frame(&mut self.state);
    }
    fn frame(&self) -> u64 {
        self.stage.frame()
    }
    fn render_list(&self) -> RenderList<'_> {
        self.stage.render_list()
    }
    fn stage_size(&self) -> (f64, f64) {
        (self.stage.stage_width(), self.stage.stage_height())
    }
    fn frame_rate(&self) -> f64 {
        self.stage.frame_rate()
    }
    fn queue_input(&mut self, input: RawInput) {
        if let RawInput::PointerDown { x, y } = input {
            self.stage.get_mut(self.ball).unwrap().set_position(x, y);
            self.state.vy = -10.0;
        }
        self.stage.queue_input(input);
    }
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), String> {
        if name == "gravity" {
            self.state.g = value;
            Ok(())
        } else {
            Err(format!("no parameter {name}"))
        }
    }
    fn param(&self, name: &str) -> Option<f64> {
        (name == "gravity").then_some(self.state.g)
    }
    fn reset(&mut self, seed: u64) {
        *self = Ball::new(seed);
    }
    fn take_trace(&mut self) -> Vec<String> {
        std::mem::take(&mut self.state.trace)
    }
    fn overlays(&self) -> Vec<Overlay> {
        let b = self.stage.get(self.ball).unwrap();
        vec![Overlay::Velocity { x: b.x(), y: b.y(), vx: self.state.vx, vy: self.state.vy }]
    }
}
