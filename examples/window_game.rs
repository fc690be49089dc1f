//! A game in a window: drag the red ball and throw it; every side wall it hits scores a
//! point (the throwing ball of the book's chapter 7). Run: `cargo run --example window_game`.
use kinetica::events::EventType;
use kinetica::motion::{bounds::Bounds, throw::VelocityTracker};
use kinetica::{ObjectId, Point, RunOptions, Stage};

struct Game {
    ball: ObjectId,
    score: ObjectId,
    vel: Point,
    tracker: Option<VelocityTracker>,
    hits: u32,
}

fn ball_pos(stage: &Stage<Game>, ball: ObjectId) -> Result<Point, kinetica::DisplayError> {
    let b = stage.get(ball)?;
    Ok(Point::new(b.x(), b.y()))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut stage: Stage<Game> = Stage::new(550.0, 400.0);
    let (root, ball, score) = (stage.root(), stage.create_sprite(), stage.create_text_field());
    stage.graphics(ball)?.begin_fill(0xFF0000, 1.0);
    stage.graphics(ball)?.draw_circle(0.0, 0.0, 40.0);
    stage.get_mut(ball)?.set_position(275.0, 360.0);
    stage.add_child(root, ball)?;
    stage.add_child(root, score)?;
    stage.add_event_listener(ball, EventType::MouseDown, |g: &mut Game, s, _| {
        g.tracker = Some(VelocityTracker::new(ball_pos(s, g.ball)?));
        Ok(s.start_drag(g.ball, false, None)?)
    });
    stage.add_event_listener(root, EventType::MouseUp, |g: &mut Game, s, _| {
        if g.tracker.take().is_some() {
            s.stop_drag();
        }
        Ok(())
    });
    stage.add_event_listener(root, EventType::EnterFrame, |g: &mut Game, s, _| {
        let mut pos = ball_pos(s, g.ball)?;
        if let Some(tracker) = &mut g.tracker {
            g.vel = tracker.track(pos); // while dragged, only measure the throw
            return Ok(());
        }
        g.vel.y += 0.5; // gravity
        pos += g.vel;
        let walls = Bounds::stage(550.0, 400.0);
        if walls.bounce(&mut pos, &mut g.vel, Point::new(40.0, 40.0), -0.7).x {
            g.hits += 1;
        }
        s.get_mut(g.ball)?.set_position(pos.x, pos.y);
        if let Some(field) = s.get_mut(g.score)?.text_field_mut() {
            field.set_text(format!("score {}", g.hits));
        }
        Ok(())
    });
    let game = Game { ball, score, vel: Point::default(), tracker: None, hits: 0 };
    kinetica::run(stage, game, RunOptions::default().with_title("Throw the ball"))?;
    Ok(())
}
