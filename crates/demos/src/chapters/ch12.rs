//! Chapter 12, particle attraction and gravity.

use crate::helpers::{ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::collision::billiard::{Response, collide};
use kinetica_core::motion::Body;
use kinetica_core::motion::attraction::{NodeSpring, gravitate};
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// The gravity demos' frame: every particle moves, then each pair (j > i) first collides
/// when `bounce` (moved apart by the overlap, see GravityBounce), then pulls together by
/// gravity.
fn attract(bodies: &mut [Body], bounce: bool) {
    for b in bodies.iter_mut() {
        b.advance();
    }
    for i in 0..bodies.len() {
        let (head, tail) = bodies.split_at_mut(i + 1);
        for b in tail {
            if bounce {
                collide(&mut head[i], b, Response::BOOK);
            }
            gravitate(&mut head[i], b);
        }
    }
}

crate::params! {
    /// Gravity's constants, with the flags of its template and its collision variants.
    pub struct GravityParams {
        /// Number of particles.
        pub count: usize = 30 => restart("Particles", 2.0, 100.0, 1.0);
        /// Particle radius (GravityRandom: the smallest size).
        pub radius: f64 = 5.0 => restart("Radius (smallest in GravityRandom)", 1.0, 30.0, 1.0);
        /// Pull the pairs together (off: the template's empty frame handler).
        pub gravity: bool = true;
        /// Collide each pair before its gravity (GravityBounce).
        pub bounce: bool = false;
        /// Each size is `radius` plus a random amount up to this, and mass = size
        /// (GravityRandom: 25); 0 keeps every particle at `radius` with mass 1.
        pub size_range: f64 = 0.0;
    }
}

/// Gravity: `count` = 30 red particles (r = `radius` = 5, mass 1) at random positions, at
/// rest. Each frame all move, then every pair (j > i) attracts with `force = m_a·m_b / d²`
/// (G left out), each velocity changing by the force over its own mass. They drift together
/// and, passing almost through each other, slingshot apart; there are no walls.
///
/// Two particles exactly on the same spot would divide by zero in the book's `gravitate`;
/// here that pair is skipped for the frame.
#[derive(Debug)]
pub struct Gravity {
    /// The particles' physics.
    pub particles: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The constants.
    pub p: GravityParams,
}

impl BookDemo for Gravity {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-gravity",
        "Gravity",
        12,
        "30 particles attract by gravity, then slingshot apart",
    );
    type Params = GravityParams;

    fn new(stage: &mut Stage<Self>, p: GravityParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let random_size = p.size_range > 0.0;
        let mut particles = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let size =
                if random_size { stage.random() * p.size_range + p.radius } else { p.radius };
            let (x, y) = (stage.random() * w, stage.random() * h);
            let mass = if random_size { size } else { 1.0 };
            particles.push(Body::new(x, y, size).with_mass(mass));
        }
        let ids = ball_sprites(stage, &particles, |_| 0xFF0000)?;
        Ok(Gravity { particles, ids, p })
    }

    fn params_mut(&mut self) -> Option<&mut GravityParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if self.p.gravity {
            attract(&mut self.particles, self.p.bounce);
            sync(stage, &self.ids, &self.particles)?;
        }
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.particles)
    }
}

/// The chapter's particle template (the book's unnamed `ClassName`): Gravity's 30 red
/// particles (r = 5, mass 1) sprinkled at random and at rest, with an empty ENTER_FRAME
/// handler, so nothing ever moves.
pub struct ParticleTemplate;

impl Variant for ParticleTemplate {
    type Base = Gravity;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-particle-template",
        "ParticleTemplate",
        12,
        "30 particles at rest with an empty frame handler (smoke test)",
    );
    const PARAMS: GravityParams = GravityParams { gravity: false, ..GravityParams::BOOK };
}

/// GravityBounce: Gravity where each pair first goes through chapter 11's `checkCollision`
/// (momentum exchanged along the line of centres), then gravitates: the particles still
/// attract, but bounce off each other instead of slingshotting, and gather in touching
/// clumps.
///
/// The listing pastes in Billiard4's `checkCollision`, which moves a colliding pair apart
/// by its new velocities. Particles that start overlapping, or meet slowly while gravity
/// pulls them together, then stay stuck inside each other, where the pull grows without
/// bound (heavy GravityRandom particles can blow apart and fly off the stage). This port moves
/// each pair out of the overlap instead, the fix the book gives for sticking (MultiBilliard2),
/// so colliding particles end up touching.
pub struct GravityBounce;

impl Variant for GravityBounce {
    type Base = Gravity;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-gravity-bounce",
        "GravityBounce",
        12,
        "Gravity plus billiard collisions between particles",
    );
    const PARAMS: GravityParams = GravityParams { bounce: true, ..GravityParams::BOOK };
}

/// GravityRandom: GravityBounce with random sizes, size ∈ [5, 30) (`radius` plus up to 25)
/// and mass = size, drawn before each particle's position.
pub struct GravityRandom;

impl Variant for GravityRandom {
    type Base = Gravity;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-gravity-random",
        "GravityRandom",
        12,
        "GravityBounce with random sizes; mass equals size",
    );
    const PARAMS: GravityParams =
        GravityParams { bounce: true, size_range: 25.0, ..GravityParams::BOOK };
}

crate::params! {
    /// Orbit's constants.
    pub struct OrbitParams {
        /// The sun's mass.
        pub sun_mass: f64 = 10000.0 => live("Sun mass", 1000.0, 40000.0, 100.0);
        /// The planet's starting vy.
        pub planet_vy: f64 = 7.0 => restart("Planet start vy", 0.0, 12.0, 0.1);
        /// Trace the planet's path on the stage (OrbitDraw).
        pub trace: bool = false;
    }
}

/// Orbit: a yellow sun (r = 100, mass `sun_mass` = 10000) at the stage centre and a green
/// planet (r = 10, mass 1) 200 px to its right with vy = `planet_vy` = 7, at right angles to
/// the line between them. Each frame both move, then the pair collides and gravitates (the
/// book changes only the setup of the chapter's previous file, which collides; with the
/// book's values the two never come within 110 px, so the collision never fires).
/// The planet circles the sun once every 173 frames on a slightly elliptical orbit
/// (191 to 201.4 px); the sun drifts down at 7/10001 px per frame, carrying the system's
/// momentum (0, 7).
#[derive(Debug)]
pub struct Orbit {
    /// The sun and the planet.
    pub bodies: [Body; 2],
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The constants.
    pub p: OrbitParams,
}

impl BookDemo for Orbit {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch12-orbit", "Orbit", 12, "A planet orbits a massive sun");
    type Params = OrbitParams;

    fn new(stage: &mut Stage<Self>, p: OrbitParams) -> DemoResult<Self> {
        let (cx, cy) = (stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let bodies = [
            Body::new(cx, cy, 100.0).with_mass(p.sun_mass),
            Body::new(cx + 200.0, cy, 10.0).with_velocity(0.0, p.planet_vy),
        ];
        let ids = ball_sprites(stage, &bodies, |i| [0xFFFF00, 0x00FF00][i])?;
        if p.trace {
            let root = stage.root();
            let g = stage.graphics(root)?;
            g.line_style(1.0, 0x000000, 1.0);
            g.move_to(bodies[1].pos.x, bodies[1].pos.y);
        }
        Ok(Orbit { bodies, ids, p })
    }

    fn params_mut(&mut self) -> Option<&mut OrbitParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.bodies[0].mass = self.p.sun_mass;
        attract(&mut self.bodies, true);
        sync(stage, &self.ids, &self.bodies)?;
        if self.p.trace {
            let planet = self.bodies[1].pos;
            let root = stage.root();
            stage.graphics(root)?.line_to(planet.x, planet.y);
        }
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.bodies)
    }
}

/// OrbitDraw: Orbit tracing the planet's path. The book prints no code for it; this port
/// draws, on the document under the sun and planet, a 1-px black line from the planet's
/// start to its position after every frame, never cleared. With the book's values the orbit
/// is nearly round and the line retraces itself; other sun masses and speeds draw ellipses,
/// rosettes or an escape.
pub struct OrbitDraw;

impl Variant for OrbitDraw {
    type Base = Orbit;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-orbit-draw",
        "OrbitDraw",
        12,
        "Orbit that traces the planet's path (no code printed)",
    );
    const PARAMS: OrbitParams = OrbitParams { trace: true, ..OrbitParams::BOOK };
}

crate::params! {
    /// The node gardens' constants (NodeGardenLines' values) and their variants' flags.
    pub struct NodeGardenParams {
        /// Number of nodes.
        pub count: usize = 30 => restart("Nodes", 2.0, 200.0, 1.0);
        /// Pairs closer than this spring together.
        pub min_dist: f64 = 100.0 => live("Range", 10.0, 300.0, 5.0);
        /// The pair spring constant.
        pub spring: f64 = 0.001 => live("Spring", 0.0, 0.01, 0.0001);
        /// Join interacting pairs with lines (off in NodeGarden).
        pub lines: bool = true;
        /// Fade each line with distance (off in NodeGardenConnections: opaque lines).
        pub fade: bool = true;
        /// NodesMass: sizes ∈ [2, 12), mass = size, each pull divided by the node's mass.
        pub mass: bool = false;
    }
}

/// NodeGarden: 30 white nodes (r = 5) on black at random positions with v ∈ [−3, 3)²,
/// wrapping at the edges by their centre. Each frame they move and wrap, then every pair
/// closer than `min_dist` = 100 pulls together with `a = d·spring` (`spring` 0.001, no rest
/// length, no mass), so the nodes clump like flies, break up and join other clumps. Nothing
/// shows which pairs interact.
pub struct NodeGarden;

impl Variant for NodeGarden {
    type Base = NodeGardenLines;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-node-garden",
        "NodeGarden",
        12,
        "30 wrapping nodes attract within 100 px; black background",
    )
    .background(0x000000);
    const PARAMS: NodeGardenParams = NodeGardenParams { lines: false, ..NodeGardenParams::BOOK };
}

/// NodeGardenConnections (the book's unnamed "nodes with connections"): NodeGarden whose
/// document graphics are cleared every frame and get an opaque 1-px white line between each
/// pair that interacts, under the nodes. Lines snap on and off as pairs cross `min_dist`.
pub struct NodeGardenConnections;

impl Variant for NodeGardenConnections {
    type Base = NodeGardenLines;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-node-garden-connections",
        "NodeGardenConnections",
        12,
        "NodeGarden plus lines between the interacting nodes",
    )
    .background(0x000000);
    const PARAMS: NodeGardenParams = NodeGardenParams { fade: false, ..NodeGardenParams::BOOK };
}

/// NodeGardenLines: `count` = 30 white nodes (r = 5) on black at random positions with
/// v ∈ [−3, 3)², wrapping at the edges by their centre. Each frame they move and wrap, then
/// every pair closer than `min_dist` = 100 springs together (`spring` 0.001, no rest length)
/// and is joined by a white line of alpha `1 − dist/min_dist`, drawn on the document under
/// the nodes (cleared first). NodeGarden, NodeGardenConnections and NodesMass are this code
/// with `lines`, `fade` or `mass` changed.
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
            let size = if p.mass { stage.random() * 10.0 + 2.0 } else { 5.0 };
            let (x, y) = (stage.random() * w, stage.random() * h);
            let (vx, vy) = (stage.random() * 6.0 - 3.0, stage.random() * 6.0 - 3.0);
            let mass = if p.mass { size } else { 1.0 };
            nodes.push(Body::new(x, y, size).with_velocity(vx, vy).with_mass(mass));
        }
        let ids = ball_sprites(stage, &nodes, |_| 0xFFFFFF)?;
        Ok(NodeGardenLines { nodes, ids, lines: Vec::new(), p })
    }

    fn params_mut(&mut self) -> Option<&mut NodeGardenParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let bounds = Bounds::stage(stage.stage_width(), stage.stage_height());
        let spring =
            NodeSpring { min_dist: self.p.min_dist, spring: self.p.spring, use_mass: self.p.mass };
        spring.step_garden(&mut self.nodes, &bounds, &mut self.lines);
        sync(stage, &self.ids, &self.nodes)?;
        if !self.p.lines {
            return Ok(());
        }
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        for &(i, j, alpha) in &self.lines {
            let (a, b) = (self.nodes[i].pos, self.nodes[j].pos);
            g.line_style(1.0, 0xFFFFFF, if self.p.fade { alpha } else { 1.0 });
            g.move_to(a.x, a.y);
            g.line_to(b.x, b.y);
        }
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.nodes)
    }
}

/// NodesMass: NodeGardenLines with sizes ∈ [2, 12) (drawn before each node's position) and
/// mass = size; each pull is divided by the node's own mass, so big nodes have more inertia,
/// and `spring` is raised to 0.0025 to make up for it.
pub struct NodesMass;

impl Variant for NodesMass {
    type Base = NodeGardenLines;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch12-nodes-mass",
        "NodesMass",
        12,
        "Random-size nodes; mass scales the pull",
    )
    .background(0x000000);
    const PARAMS: NodeGardenParams =
        NodeGardenParams { spring: 0.0025, mass: true, ..NodeGardenParams::BOOK };
}
