//! Chapters 11 and 12 (billiard balls, gravity, orbits, node gardens) against the book's
//! numbers, through each
//! demo's concrete state, plus conservation of momentum (and of kinetic energy where the
//! collisions are elastic) over each golden case's frames. Frame n is the n-th ENTER_FRAME,
//! read after the handler; frame 0 is the state the constructor left.

use kinetica_core::geom::Point;
use kinetica_core::graphics::{PathItem, PathSegment};
use kinetica_core::motion::Body;
use kinetica_core::motion::trig::distance;
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::{ch11, ch12};
use kinetica_demos::{BookDemo, Run, Variant, start, start_variant};

fn demo<D: BookDemo>(seed: u64) -> Run<D> {
    start::<D>(seed).expect("demo starts")
}

fn variant<V: Variant>(seed: u64) -> Run<V::Base> {
    start_variant::<V>(seed).expect("variant starts")
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn near_pt(a: Point, b: Point, tol: f64) -> bool {
    near(a.x, b.x, tol) && near(a.y, b.y, tol)
}

fn sprite_pos<S>(stage: &Stage<S>, id: ObjectId) -> Point {
    let o = stage.get(id).unwrap();
    o.position()
}

fn momentum(bodies: &[Body]) -> Point {
    bodies.iter().fold(Point::ZERO, |p, b| p + b.momentum())
}

fn energy(bodies: &[Body]) -> f64 {
    bodies.iter().map(Body::kinetic_energy).sum()
}

/// A tolerance for sums of `m·v` that grows with their size.
fn scale(bodies: &[Body]) -> f64 {
    1e-12 * (1.0 + bodies.iter().map(|b| (b.mass * b.vel.length()).abs()).sum::<f64>())
}

/// Whether a ball is clamped on a wall of a `w × h` stage (a wall check just bounced it).
fn on_wall(b: &Body, w: f64, h: f64) -> bool {
    b.pos.x == b.radius || b.pos.x == w - b.radius || b.pos.y == b.radius || b.pos.y == h - b.radius
}

/// Whether a ball moved by its velocity would reach a wall of a `w × h` stage.
fn will_hit_wall(b: &Body, w: f64, h: f64) -> bool {
    let p = b.pos + b.vel;
    p.x + b.radius > w || p.x - b.radius < 0.0 || p.y + b.radius > h || p.y - b.radius < 0.0
}

/// Whether the pair moved by its velocities overlaps, i.e. `checkCollision` fires this frame.
fn will_collide(a: &Body, b: &Body) -> bool {
    distance(a.pos + a.vel, b.pos + b.vel) < a.radius + b.radius
}

// ---------------------------------------------------------------- chapter 11: 1-D

#[test]
fn billiard1_meets_on_frame_93_and_leaves_at_minus_a_third_and_five_thirds() {
    // Billiard1 timeline
    let mut p = demo::<ch11::Billiard1>(1);
    let [b0, b1] = p.demo.balls;
    assert_eq!(
        (b0.pos, b0.radius, b0.mass, b0.vel),
        (Point::new(50.0, 200.0), 40.0, 2.0, Point::new(1.0, 0.0))
    );
    assert_eq!(
        (b1.pos, b1.radius, b1.mass, b1.vel),
        (Point::new(300.0, 200.0), 25.0, 1.0, Point::new(-1.0, 0.0))
    );
    p.run_frames(92);
    let [b0, b1] = p.demo.balls;
    assert_eq!((b0.pos.x, b1.pos.x), (142.0, 208.0), "frame 92: 66 apart, no collision");
    assert_eq!((b0.vel.x, b1.vel.x), (1.0, -1.0));
    p.advance_frame();
    let [b0, b1] = p.demo.balls;
    // Moved to 143 and 207 (64 < 65 apart), then the exchange and the move apart.
    assert_eq!((b0.vel.x, b1.vel.x), (-0.3333333333333333, 1.6666666666666667));
    assert!(near(b0.pos.x, 142.6667, 1e-4) && near(b1.pos.x, 208.6667, 1e-4));
    assert!(near(b1.pos.x - b0.pos.x, 66.0, 1e-12));
    assert_eq!(sprite_pos(&p.stage, p.demo.ids[1]), b1.pos, "sprites follow");
    p.run_frames(300);
    assert_eq!(p.demo.balls[0].vel.x, -0.3333333333333333, "no further collision");
    assert_eq!(p.demo.balls[1].vel.x, 1.6666666666666667);
    assert_eq!((p.demo.balls[0].pos.y, p.demo.balls[1].pos.y), (200.0, 200.0));
}

#[test]
fn billiard1_conserves_momentum_and_energy() {
    // p 1 → 1, KE 1.5 → 1.5, over the golden case's 120 frames (the collision is 93).
    let mut p = demo::<ch11::Billiard1>(1);
    for _ in 0..120 {
        p.advance_frame();
        let b = &p.demo.balls;
        assert!(near(momentum(b).x, 1.0, 1e-12) && momentum(b).y == 0.0);
        assert!(near(energy(b), 1.5, 1e-12));
    }
}

#[test]
fn billiard2_shortcut_gives_billiard1_frame_for_frame() {
    // "Billiard2 gives identical results"; 5/3 comes out of 2 + (−1/3) bit for bit.
    let mut a = demo::<ch11::Billiard1>(1);
    let mut b = variant::<ch11::Billiard2>(1);
    assert!(b.demo.p.shortcut && !a.demo.p.shortcut);
    for _ in 0..200 {
        a.advance_frame();
        b.advance_frame();
        assert_eq!(a.demo.balls, b.demo.balls);
    }
}

// ---------------------------------------------------------------- chapter 11: 2-D

#[test]
fn billiard3_starts_as_the_listing_says() {
    let p = demo::<ch11::Billiard3>(3);
    assert_eq!((p.stage.stage_width(), p.stage.stage_height()), (800.0, 600.0));
    let [b0, b1] = p.demo.balls;
    assert_eq!((b0.pos, b0.radius, b0.mass), (Point::new(600.0, 400.0), 150.0, 2.0));
    assert_eq!((b1.pos, b1.radius, b1.mass), (Point::new(100.0, 100.0), 90.0, 1.0));
    for v in [b0.vel, b1.vel] {
        assert!((-5.0..5.0).contains(&v.x) && (-5.0..5.0).contains(&v.y));
    }
    assert_ne!(b0.vel, b1.vel);
}

#[test]
fn billiard3_oblique_unequal_collision_on_frame_16() {
    // oblique case, moved 200 px in from the walls; Billiard3's masses are 2 and 1.
    let mut p = demo::<ch11::Billiard3>(1);
    p.demo.balls = [
        Body::new(200.0, 200.0, 20.0).with_velocity(2.0, 0.0).with_mass(2.0),
        Body::new(300.0, 210.0, 20.0).with_velocity(-2.0, 0.0).with_mass(1.0),
    ];
    p.run_frames(15);
    let [b0, b1] = p.demo.balls;
    assert!(near(distance(b0.pos, b1.pos), 41.23, 0.01));
    assert_eq!((b0.vel, b1.vel), (Point::new(2.0, 0.0), Point::new(-2.0, 0.0)), "no hit yet");
    p.advance_frame();
    let [b0, b1] = p.demo.balls;
    assert!(near_pt(b0.vel, Point::new(-166.0 / 349.0, -240.0 / 349.0), 1e-12));
    assert!(near_pt(b1.vel, Point::new(1030.0 / 349.0, 480.0 / 349.0), 1e-12));
    // Billiard3 moves the pair apart by the new velocities: no overlap fix.
    assert!(near_pt(b0.pos, Point::new(231.3810888252, 199.8280802292), 1e-9));
    assert!(near_pt(b1.pos, Point::new(271.0945558739, 210.8595988539), 1e-9));
    assert!(near(distance(b0.pos, b1.pos), 41.2172, 1e-4));
    assert!(near_pt(momentum(&p.demo.balls), Point::new(2.0, 0.0), 1e-12));
    assert!(near(energy(&p.demo.balls), 6.0, 1e-12));
}

#[test]
fn billiard4_equal_masses_swap_along_the_line_of_centres() {
    // equal masses, head-on and at 45°: each starts one step back, so it is where the
    // spec's case begins after the frame's move.
    let mut p = variant::<ch11::Billiard4>(1);
    (p.demo.p.mass0, p.demo.p.mass1) = (1.0, 1.0);
    p.demo.balls =
        [Body::new(98.0, 300.0, 40.0).with_velocity(2.0, 0.0), Body::new(160.0, 300.0, 40.0)];
    p.advance_frame();
    let [b0, b1] = p.demo.balls;
    assert!(
        near_pt(b0.vel, Point::ZERO, 1e-12) && near_pt(b0.pos, Point::new(100.0, 300.0), 1e-12)
    );
    assert!(near_pt(b1.vel, Point::new(2.0, 0.0), 1e-12));
    assert!(near_pt(b1.pos, Point::new(162.0, 300.0), 1e-12));

    p.demo.balls =
        [Body::new(199.0, 199.0, 25.0).with_velocity(1.0, 1.0), Body::new(230.0, 230.0, 25.0)];
    p.advance_frame();
    let [b0, b1] = p.demo.balls;
    assert!(near_pt(b0.vel, Point::ZERO, 1e-9) && near_pt(b0.pos, Point::new(200.0, 200.0), 1e-9));
    assert!(near_pt(b1.vel, Point::new(1.0, 1.0), 1e-9));
    assert!(near_pt(b1.pos, Point::new(231.0, 231.0), 1e-9));
}

/// 5's overlapping pair: b0 m2 r30 at `at` with v(3, 1), b1 m1 r30 40 right of and 30
/// below it with v(−1, 0.5), 50 apart.
fn overlapping_pair(at: Point) -> [Body; 2] {
    [
        Body::new(at.x, at.y, 30.0).with_velocity(3.0, 1.0).with_mass(2.0),
        Body::new(at.x + 40.0, at.y + 30.0, 30.0).with_velocity(-1.0, 0.5).with_mass(1.0),
    ]
}

/// The pair placed one step back, so that after a frame's move it is where it was.
fn step_back(mut pair: [Body; 2]) -> [Body; 2] {
    for b in &mut pair {
        b.pos -= b.vel;
    }
    pair
}

#[test]
fn billiard3_leaves_an_overlapping_pair_overlapping_and_it_sticks() {
    // overlap-fix limitation, without the fix: one collision leaves them 53.5 apart.
    let mut p = demo::<ch11::Billiard3>(1);
    p.demo.balls = step_back(overlapping_pair(Point::new(300.0, 300.0)));
    p.advance_frame();
    let [b0, b1] = p.demo.balls;
    assert!(near_pt(b0.pos, Point::new(300.5333, 300.4), 1e-4));
    assert!(near_pt(b0.vel, Point::new(1.1333, -0.4), 1e-4));
    assert!(near_pt(b1.pos, Point::new(343.3333, 332.5), 1e-4));
    assert!(near_pt(b1.vel, Point::new(2.7333, 3.3), 1e-4));
    assert!(near(distance(b0.pos, b1.pos), 53.5, 1e-12));
    assert!(near_pt(momentum(&p.demo.balls), Point::new(5.0, 2.5), 1e-12));
    assert!(near(energy(&p.demo.balls), 10.625, 1e-12));

    // sticking reproduction: from the same start, move then check, 12 frames.
    let mut p = demo::<ch11::Billiard3>(1);
    p.demo.balls = overlapping_pair(Point::new(300.0, 300.0));
    let mut hits = Vec::new();
    for frame in 1..=12 {
        if will_collide(&p.demo.balls[0], &p.demo.balls[1]) {
            hits.push(frame);
        }
        p.advance_frame();
    }
    assert_eq!(hits, (1..=12).collect::<Vec<_>>(), "stuck: a collision every frame");
    assert!(near(distance(p.demo.balls[0].pos, p.demo.balls[1].pos), 49.47, 0.01));
}

#[test]
fn billiard3_and_4_conserve_energy_and_momentum_between_walls() {
    // Elastic collisions and walls (bounce −1): KE constant; momentum changes only on
    // frames where a wall bounced a ball. Over the golden cases' 90 frames, and 600 more.
    for mut p in [demo::<ch11::Billiard3>(1), variant::<ch11::Billiard4>(2)] {
        let (w, h) = (p.stage.stage_width(), p.stage.stage_height());
        let e0 = energy(&p.demo.balls);
        let mut collisions = 0;
        for _ in 0..690 {
            let before = momentum(&p.demo.balls);
            collisions += usize::from(will_collide(&p.demo.balls[0], &p.demo.balls[1]));
            p.advance_frame();
            let b = &p.demo.balls;
            assert!(near(energy(b), e0, 1e-9 * e0));
            if !b.iter().any(|b| on_wall(b, w, h)) {
                let d = momentum(b) - before;
                assert!(d.length() < scale(b), "{d:?}");
            }
        }
        assert!(collisions > 3, "the balls do meet ({collisions})");
    }
}

#[test]
fn billiard3_and_4_behave_the_same() {
    let mut a = demo::<ch11::Billiard3>(5);
    let mut b = variant::<ch11::Billiard4>(5);
    for _ in 0..300 {
        a.advance_frame();
        b.advance_frame();
        assert_eq!(a.demo.balls, b.demo.balls);
    }
}

#[test]
fn multi_billiard_lays_eight_balls_out_on_a_diagonal() {
    // Catalog row: 8 balls, r ∈ [20, 40), mass = radius, ball i at (i·100, i·50).
    let p = variant::<ch11::MultiBilliard>(1);
    assert_eq!((p.stage.stage_width(), p.stage.stage_height()), (800.0, 600.0));
    assert_eq!(p.demo.balls.len(), 8);
    for (i, b) in p.demo.balls.iter().enumerate() {
        assert_eq!(b.pos, Point::new(i as f64 * 100.0, i as f64 * 50.0));
        assert!((20.0..40.0).contains(&b.radius) && b.mass == b.radius);
        assert!((-5.0..5.0).contains(&b.vel.x) && (-5.0..5.0).contains(&b.vel.y));
    }
}

#[test]
fn multi_billiard_conserves_energy_and_momentum_between_walls() {
    // Walls first, then the pairs: momentum is conserved on frames where no ball reaches a
    // wall; KE always (elastic). Over the golden case's 60 frames.
    let mut p = variant::<ch11::MultiBilliard>(1);
    let (w, h) = (p.stage.stage_width(), p.stage.stage_height());
    let e0 = energy(&p.demo.balls);
    let mut checked = 0;
    for _ in 0..60 {
        let walls = p.demo.balls.iter().any(|b| will_hit_wall(b, w, h));
        let before = momentum(&p.demo.balls);
        p.advance_frame();
        let b = &p.demo.balls;
        assert!(near(energy(b), e0, 1e-9 * e0));
        if !walls {
            assert!((momentum(b) - before).length() < scale(b));
            checked += 1;
        }
    }
    assert!(checked > 10, "{checked} frames without a wall");
}

#[test]
fn multi_billiard_balls_do_not_stay_stuck_on_its_stage() {
    // On 800 × 600 the layout starts every ball on the stage; no pair overlaps for more
    // than a couple of frames in the golden run (on 550 × 400 balls 6 and 7 stick).
    let mut p = variant::<ch11::MultiBilliard>(1);
    let n = p.demo.balls.len();
    let mut run = vec![0u32; n * n];
    for _ in 0..300 {
        p.advance_frame();
        let b = &p.demo.balls;
        for i in 0..n {
            for j in i + 1..n {
                let overlap = distance(b[i].pos, b[j].pos) < b[i].radius + b[j].radius;
                run[i * n + j] = if overlap { run[i * n + j] + 1 } else { 0 };
                assert!(run[i * n + j] <= 3, "balls {i} and {j} stuck");
            }
        }
    }
}

#[test]
fn multi_billiard2_overlap_fix_unsticks_the_pair() {
    // with the overlap fix the same pair ends 50 + 210/29 apart after one collision
    // (not touching: both rotated velocities point the same way) …
    let mut p = demo::<ch11::MultiBilliard2>(4);
    p.demo.balls = step_back(overlapping_pair(Point::new(200.0, 150.0))).to_vec();
    p.advance_frame();
    assert!(near(distance(p.demo.balls[0].pos, p.demo.balls[1].pos), 50.0 + 210.0 / 29.0, 1e-9));
    // … and in the sticking reproduction collides on frames 1–3 only, 91.60 apart at 12.
    p.demo.balls = overlapping_pair(Point::new(200.0, 150.0)).to_vec();
    let mut hits = Vec::new();
    for frame in 1..=12 {
        if will_collide(&p.demo.balls[0], &p.demo.balls[1]) {
            hits.push(frame);
        }
        p.advance_frame();
    }
    assert_eq!(hits, [1, 2, 3]);
    assert!(near(distance(p.demo.balls[0].pos, p.demo.balls[1].pos), 91.60, 0.01));
}

#[test]
fn multi_billiard2_conserves_energy() {
    // The overlap fix moves positions only: KE stays put over the golden case's 40 frames.
    let mut p = demo::<ch11::MultiBilliard2>(4);
    let e0 = energy(&p.demo.balls);
    for _ in 0..40 {
        p.advance_frame();
        assert!(near(energy(&p.demo.balls), e0, 1e-9 * e0));
    }
}

// ---------------------------------------------------------------- chapter 12: gravity

#[test]
fn particle_template_sprinkles_thirty_particles_that_never_move() {
    let mut p = variant::<ch12::ParticleTemplate>(1);
    let start = p.demo.particles.clone();
    assert_eq!(start.len(), 30);
    for b in &start {
        assert_eq!((b.radius, b.mass, b.vel), (5.0, 1.0, Point::ZERO));
        assert!((0.0..550.0).contains(&b.pos.x) && (0.0..400.0).contains(&b.pos.y));
    }
    let sprites: Vec<Point> = p.demo.ids.iter().map(|&id| sprite_pos(&p.stage, id)).collect();
    p.run_frames(100);
    assert_eq!(p.demo.particles, start, "the empty frame handler moves nothing");
    let after: Vec<Point> = p.demo.ids.iter().map(|&id| sprite_pos(&p.stage, id)).collect();
    assert_eq!(after, sprites);
}

#[test]
fn gravity_pulls_with_m_a_m_b_over_d_squared() {
    // two m1 particles 100 apart → Δv = ±1e-4.
    let mut p = demo::<ch12::Gravity>(1);
    p.demo.particles = vec![Body::new(100.0, 200.0, 5.0), Body::new(200.0, 200.0, 5.0)];
    p.advance_frame();
    let [a, b] = [p.demo.particles[0], p.demo.particles[1]];
    assert!(near(a.vel.x, 1e-4, 1e-18) && near(b.vel.x, -1e-4, 1e-18));
    assert_eq!((a.vel.y, b.vel.y), (0.0, 0.0));
    // m 2 and m 5, 50 apart at (30, 40): force 0.004, split by mass.
    p.demo.particles = vec![
        Body::new(100.0, 100.0, 5.0).with_mass(2.0),
        Body::new(130.0, 140.0, 5.0).with_mass(5.0),
    ];
    p.advance_frame();
    let [a, b] = [p.demo.particles[0], p.demo.particles[1]];
    assert!(near_pt(a.vel, Point::new(0.0012, 0.0016), 1e-15));
    assert!(near_pt(b.vel, Point::new(-0.00048, -0.00064), 1e-15));
    // negative masses repel.
    p.demo.particles = vec![
        Body::new(100.0, 100.0, 5.0).with_mass(-1.0),
        Body::new(110.0, 100.0, 5.0).with_mass(-1.0),
    ];
    p.advance_frame();
    assert!(p.demo.particles[0].vel.x < 0.0 && p.demo.particles[1].vel.x > 0.0);
    // Coincident particles would divide by zero: the pair is skipped, nothing turns NaN.
    p.demo.particles = vec![Body::new(50.0, 50.0, 5.0), Body::new(50.0, 50.0, 5.0)];
    p.advance_frame();
    assert!(p.demo.particles.iter().all(|b| b.vel == Point::ZERO && b.pos.is_finite()));
}

#[test]
fn gravity_slingshots_and_conserves_momentum() {
    // The 30 particles start at rest (momentum 0) and attract; by the golden case's frame
    // 120 close passes have flung some off the stage at high speed (the book's listing has no minimum distance), while the total
    // momentum stays 0.
    let mut p = demo::<ch12::Gravity>(1);
    assert!(p.demo.particles.iter().all(|b| b.vel == Point::ZERO && b.mass == 1.0));
    for _ in 0..120 {
        p.advance_frame();
        let b = &p.demo.particles;
        assert!(momentum(b).length() < scale(b), "{:?}", momentum(b));
    }
    let b = &p.demo.particles;
    assert!(b.iter().any(|b| b.vel.length() > 50.0), "a slingshot");
    let off =
        b.iter().filter(|b| !(0.0..550.0).contains(&b.pos.x) || !(0.0..400.0).contains(&b.pos.y));
    assert!(off.count() >= 2, "no walls: flung particles leave");
}

#[test]
fn gravity_bounce_collides_each_pair_before_its_gravity() {
    // Two particles 8 px apart (r 5, overlapping) at rest: the collision moves each out by
    // half the overlap (both rotated velocities are 0) to 10 apart, then gravity at d = 10
    // gives ±0.01. Gravity alone would pull at d = 8: ±1/64.
    let pair = || vec![Body::new(100.0, 100.0, 5.0), Body::new(108.0, 100.0, 5.0)];
    let mut p = variant::<ch12::GravityBounce>(1);
    p.demo.particles = pair();
    p.advance_frame();
    let [a, b] = [p.demo.particles[0], p.demo.particles[1]];
    assert_eq!((a.pos.x, b.pos.x), (99.0, 109.0));
    assert!(near(a.vel.x, 0.01, 1e-15) && near(b.vel.x, -0.01, 1e-15));
    let mut g = demo::<ch12::Gravity>(1);
    g.demo.particles = pair();
    g.advance_frame();
    assert_eq!(g.demo.particles[0].pos.x, 100.0);
    assert!(near(g.demo.particles[0].vel.x, 1.0 / 64.0, 1e-15));
}

#[test]
fn gravity_bounce_and_random_conserve_momentum_without_slingshots() {
    // Collisions and gravity both conserve momentum (0 from rest); with the collisions no
    // pair passes close enough to slingshot. Over the golden cases' 300 frames.
    // GravityBounce: r 5, mass 1; GravityRandom: size ∈ [5, 30), mass = size.
    fn same(b: &Body) -> bool {
        b.radius == 5.0 && b.mass == 1.0
    }
    fn random(b: &Body) -> bool {
        (5.0..30.0).contains(&b.radius) && b.mass == b.radius
    }
    let runs = [
        (variant::<ch12::GravityBounce>(1), same as fn(&Body) -> bool),
        (variant::<ch12::GravityRandom>(1), random),
    ];
    for (mut p, setup) in runs {
        assert!(p.demo.particles.iter().all(setup));
        for _ in 0..300 {
            p.advance_frame();
            let b = &p.demo.particles;
            assert!(momentum(b).length() < scale(b), "{:?}", momentum(b));
            assert!(b.iter().all(|b| b.vel.length() < 10.0));
        }
    }
}

// ---------------------------------------------------------------- chapter 12: orbit

#[test]
fn orbit_first_frame() {
    // moved first, so the first pull is at planet (475, 207): force 0.2496941247.
    let mut p = demo::<ch12::Orbit>(1);
    let [sun, planet] = p.demo.bodies;
    assert_eq!((sun.pos, sun.radius, sun.mass), (Point::new(275.0, 200.0), 100.0, 10000.0));
    assert_eq!((planet.pos, planet.radius, planet.mass), (Point::new(475.0, 200.0), 10.0, 1.0));
    assert_eq!(planet.vel, Point::new(0.0, 7.0));
    p.advance_frame();
    let [sun, planet] = p.demo.bodies;
    assert_eq!(planet.pos, Point::new(475.0, 207.0));
    assert!(near_pt(planet.vel, Point::new(-0.2495413274, 6.9912660535), 1e-9));
    assert!(near((planet.vel - Point::new(0.0, 7.0)).length(), 0.2496941247, 1e-9));
    assert!(near(sun.vel.x, 2.4954e-5, 1e-9) && near(sun.vel.y, 8.7339e-7, 1e-10));
}

#[test]
fn orbit_stays_between_191_and_201_and_goes_round_in_173_frames() {
    // over 2000 frames: the distance stays in [191.00, 201.36], the first revolution
    // ends on frame 173, momentum stays (0, 7), the sun drifts to about (275.037, 201.409),
    // and the bodies never come within 110 px, so the collision never fires.
    let mut p = demo::<ch12::Orbit>(1);
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    let (mut prev, mut turned, mut revolution) = (0.0f64, 0.0, None);
    for frame in 1..=2000 {
        p.advance_frame();
        let [sun, planet] = p.demo.bodies;
        let d = distance(sun.pos, planet.pos);
        (lo, hi) = (lo.min(d), hi.max(d));
        let rel = planet.pos - sun.pos;
        let angle = rel.y.atan2(rel.x);
        let mut step = angle - prev;
        if step < -std::f64::consts::PI {
            step += 2.0 * std::f64::consts::PI;
        }
        turned += step;
        prev = angle;
        if turned >= 2.0 * std::f64::consts::PI && revolution.is_none() {
            revolution = Some(frame);
        }
        let m = momentum(&p.demo.bodies);
        assert!(m.x.abs() < 1e-12 && near(m.y, 7.0, 1e-12));
    }
    assert!(near(lo, 191.00, 0.005) && near(hi, 201.36, 0.005), "{lo} {hi}");
    assert!(lo > 110.0);
    assert_eq!(revolution, Some(173));
    let sun = p.demo.bodies[0].pos;
    assert!(near(sun.x, 275.037, 1e-3) && near(sun.y, 201.409, 1e-3), "{sun:?}");
    assert_eq!(sprite_pos(&p.stage, p.demo.ids[0]), sun);
}

#[test]
fn orbit_draw_traces_the_planet_and_moves_like_orbit() {
    // No code printed: the port draws a 1-px black line from the planet's start through its
    // position after every frame, never cleared, under the bodies.
    let mut p = variant::<ch12::OrbitDraw>(1);
    let mut plain = demo::<ch12::Orbit>(1);
    let mut path = Vec::new();
    for _ in 0..200 {
        p.advance_frame();
        plain.advance_frame();
        assert_eq!(p.demo.bodies, plain.demo.bodies);
        path.push(p.demo.bodies[1].pos);
    }
    let items = p.stage.get(p.stage.root()).unwrap().graphics().paths();
    let [PathItem::Stroke(s)] = items else { panic!("one stroke, got {} items", items.len()) };
    assert_eq!((s.style.thickness, s.style.color), (1.0, 0x000000));
    let [c] = &s.contours[..] else { panic!("one contour") };
    assert_eq!(c.start, Point::new(475.0, 200.0));
    let drawn: Vec<Point> = c
        .segments
        .iter()
        .map(|seg| match *seg {
            PathSegment::Line { to } => to,
            ref other => panic!("a straight line, got {other:?}"),
        })
        .collect();
    assert_eq!(drawn, path);
    assert!(plain.stage.get(plain.stage.root()).unwrap().graphics().paths().is_empty());
}

// ---------------------------------------------------------------- chapter 12: node gardens

fn lines_drawn<S>(stage: &Stage<S>) -> Vec<f64> {
    let g = stage.get(stage.root()).unwrap().graphics();
    g.paths()
        .iter()
        .map(|item| match item {
            PathItem::Stroke(s) => s.style.alpha,
            PathItem::Fill(_) => panic!("a fill on the document"),
        })
        .collect()
}

#[test]
fn node_garden_springs_without_lines() {
    // A (100,100), B (150,100) → A.vx += 0.05, B.vx −= 0.05; none at 100 apart.
    let mut p = variant::<ch12::NodeGarden>(5);
    assert_eq!(p.stage.background_color(), 0x000000);
    assert_eq!(p.demo.nodes.len(), 30);
    for b in &p.demo.nodes {
        assert_eq!((b.radius, b.mass), (5.0, 1.0));
        assert!((-3.0..3.0).contains(&b.vel.x) && (-3.0..3.0).contains(&b.vel.y));
    }
    p.demo.nodes = vec![Body::new(100.0, 100.0, 5.0), Body::new(150.0, 100.0, 5.0)];
    p.advance_frame();
    assert!(near(p.demo.nodes[0].vel.x, 0.05, 1e-15) && near(p.demo.nodes[1].vel.x, -0.05, 1e-15));
    assert!(lines_drawn(&p.stage).is_empty(), "NodeGarden draws no lines");
    p.demo.nodes = vec![Body::new(100.0, 100.0, 5.0), Body::new(200.0, 100.0, 5.0)];
    p.advance_frame();
    assert_eq!(p.demo.nodes[0].vel, Point::ZERO, "100 apart: out of range");
    // Centre-based wrap, before the springs: x > W → 0.
    p.demo.nodes = vec![Body::new(549.5, 300.0, 5.0).with_velocity(1.0, 0.0)];
    p.advance_frame();
    assert_eq!(p.demo.nodes[0].pos, Point::new(0.0, 300.0));
}

#[test]
fn node_garden_connections_draws_opaque_lines() {
    // The same pair gets a 1-px white line at full alpha (the faded version gives 0.5).
    let mut p = variant::<ch12::NodeGardenConnections>(5);
    p.demo.nodes = vec![Body::new(100.0, 100.0, 5.0), Body::new(150.0, 100.0, 5.0)];
    p.advance_frame();
    assert_eq!(lines_drawn(&p.stage), [1.0]);
    p.demo.nodes = vec![Body::new(100.0, 100.0, 5.0), Body::new(200.0, 100.0, 5.0)];
    p.advance_frame();
    assert!(lines_drawn(&p.stage).is_empty(), "cleared every frame");
}

#[test]
fn nodes_mass_divides_the_pull_by_each_mass() {
    // NodesMass: masses 2 and 4, spring 0.0025 → ax = 0.125, A.vx += 0.0625,
    // B.vx −= 0.03125; the line still fades (alpha 0.5).
    let mut p = variant::<ch12::NodesMass>(5);
    assert_eq!(p.demo.p.spring, 0.0025);
    for b in &p.demo.nodes {
        assert!((2.0..12.0).contains(&b.radius) && b.mass == b.radius);
    }
    p.demo.nodes = vec![
        Body::new(100.0, 100.0, 2.0).with_mass(2.0),
        Body::new(150.0, 100.0, 4.0).with_mass(4.0),
    ];
    p.advance_frame();
    assert!(near(p.demo.nodes[0].vel.x, 0.0625, 1e-15));
    assert!(near(p.demo.nodes[1].vel.x, -0.03125, 1e-15));
    assert_eq!(lines_drawn(&p.stage), [0.5]);
}

#[test]
fn node_gardens_conserve_momentum() {
    // Equal and opposite pulls (divided by mass in NodesMass, so m·Δv still cancels); the
    // wrap moves positions only. Over each golden case's frames.
    let gardens = [
        (variant::<ch12::NodeGarden>(5), 30),
        (variant::<ch12::NodeGardenConnections>(5), 30),
        (demo::<ch12::NodeGardenLines>(5), 30),
        (variant::<ch12::NodesMass>(5), 60),
    ];
    for (mut p, frames) in gardens {
        let p0 = momentum(&p.demo.nodes);
        for _ in 0..frames {
            p.advance_frame();
            let b = &p.demo.nodes;
            assert!((momentum(b) - p0).length() < scale(b), "{:?}", momentum(b) - p0);
        }
        assert!(!p.demo.lines.is_empty(), "some pairs interact");
    }
}
