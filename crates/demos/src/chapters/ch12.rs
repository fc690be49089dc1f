//! Chapter 12, particle attraction and gravity.

use crate::helpers::{ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, Overlay, ParamSpec};
use kinetica_core::motion::Body;
use kinetica_core::motion::attraction::NodeSpring;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, ObjectId, Stage};

/// NodeGardenLines: `count` = 30 white nodes (r = 5) on black at random positions with
/// v ∈ [−3, 3)², wrapping at the edges by their centre. Each frame they move and wrap, then
/// every pair closer than `min_dist` = 100 springs together (`spring` 0.001, no rest length)
/// and is joined by a white line of alpha `1 − dist/min_dist`, drawn on the document under
/// the nodes.
#[derive(Debug, Default)]
pub struct NodeGardenLines {
    /// The nodes' physics.
    pub nodes: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// Number of nodes.
    pub count: usize,
    /// The pair spring.
    pub spring: NodeSpring,
    /// This frame's lines: (i, j, alpha).
    pub lines: Vec<(usize, usize, f64)>,
}

impl Demo for NodeGardenLines {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        for _ in 0..self.count {
            let (x, y) = (stage.random() * w, stage.random() * h);
            let (vx, vy) = (stage.random() * 6.0 - 3.0, stage.random() * 6.0 - 3.0);
            self.nodes.push(Body::new(x, y, 5.0).with_velocity(vx, vy));
        }
        self.ids = ball_sprites(stage, &self.nodes, |_| 0xFFFFFF)?;
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let bounds = Bounds::stage(stage.stage_width(), stage.stage_height());
        self.spring.step_garden(&mut self.nodes, &bounds, &mut self.lines);
        sync(stage, &self.ids, &self.nodes)?;
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        for &(i, j, alpha) in &self.lines {
            let (a, b) = (self.nodes[i].pos, self.nodes[j].pos);
            g.line_style(1.0, 0xFFFFFF, alpha);
            g.move_to(a.x, a.y);
            g.line_to(b.x, b.y);
        }
        Ok(())
    }
}

impl BookDemo for NodeGardenLines {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-node-garden-lines",
        "NodeGardenLines",
        12,
        "Connecting lines fade with distance (alpha)",
    )
    .background(0x000000)
    .params(&[
        ParamSpec::new("count", "Nodes", 2.0, 200.0, 30.0, 1.0).restarting(),
        ParamSpec::new("min_dist", "Range", 10.0, 300.0, 100.0, 5.0),
        ParamSpec::new("spring", "Spring", 0.0, 0.01, 0.001, 0.0001),
    ]);

    fn set_param(&mut self, name: &str, value: f64) {
        match name {
            "count" => self.count = value as usize,
            "min_dist" => self.spring.min_dist = value,
            "spring" => self.spring.spring = value,
            _ => {}
        }
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.nodes)
    }
}
