//! Chapter 12, particle attraction and gravity.

use crate::helpers::{ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::motion::Body;
use kinetica_core::motion::attraction::NodeSpring;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// NodeGardenLines' constants.
    pub struct NodeGardenParams {
        /// Number of nodes.
        pub count: usize = 30 => restart("Nodes", 2.0, 200.0, 1.0);
        /// Pairs closer than this spring together.
        pub min_dist: f64 = 100.0 => live("Range", 10.0, 300.0, 5.0);
        /// The pair spring constant.
        pub spring: f64 = 0.001 => live("Spring", 0.0, 0.01, 0.0001);
    }
}

/// NodeGardenLines: `count` = 30 white nodes (r = 5) on black at random positions with
/// v ∈ [−3, 3)², wrapping at the edges by their centre. Each frame they move and wrap, then
/// every pair closer than `min_dist` = 100 springs together (`spring` 0.001, no rest length)
/// and is joined by a white line of alpha `1 − dist/min_dist`, drawn on the document under
/// the nodes.
#[derive(Debug)]
pub struct NodeGardenLines {
    /// The nodes' physics.
    pub nodes: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// This frame's lines: (i, j, alpha).
    pub lines: Vec<(usize, usize, f64)>,
    /// The constants.
    pub p: NodeGardenParams,
}

impl BookDemo for NodeGardenLines {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-node-garden-lines",
        "NodeGardenLines",
        12,
        "Connecting lines fade with distance (alpha)",
    )
    .background(0x000000);
    type Params = NodeGardenParams;

    fn new(stage: &mut Stage<Self>, p: NodeGardenParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut nodes = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let (x, y) = (stage.random() * w, stage.random() * h);
            let (vx, vy) = (stage.random() * 6.0 - 3.0, stage.random() * 6.0 - 3.0);
            nodes.push(Body::new(x, y, 5.0).with_velocity(vx, vy));
        }
        let ids = ball_sprites(stage, &nodes, |_| 0xFFFFFF)?;
        Ok(NodeGardenLines { nodes, ids, lines: Vec::new(), p })
    }

    fn params_mut(&mut self) -> Option<&mut NodeGardenParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let bounds = Bounds::stage(stage.stage_width(), stage.stage_height());
        let spring = NodeSpring {
            min_dist: self.p.min_dist,
            spring: self.p.spring,
            ..NodeSpring::default()
        };
        spring.step_garden(&mut self.nodes, &bounds, &mut self.lines);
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

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.nodes)
    }
}
