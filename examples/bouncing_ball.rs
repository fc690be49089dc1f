//! How a game uses Kinetica: a display list, an ENTER_FRAME listener with the book's
//! gravity and bounce, and frames rendered headlessly to PNG.
//! Run: `cargo run --example bouncing_ball` (writes bouncing_ball.png).
use kinetica::motion::bounds::Bounds;
use kinetica::render::CpuRenderer;
use kinetica::{Point, Stage, events::EventType};

struct Game {
    vel: Point,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut stage: Stage<Game> = Stage::new(550.0, 400.0);
    let ball = stage.create_sprite();
    stage.graphics(ball)?.begin_fill(0xFF0000, 1.0);
    stage.graphics(ball)?.draw_circle(0.0, 0.0, 40.0);
    stage.get_mut(ball)?.set_position(100.0, 100.0);
    stage.add_child(stage.root(), ball)?;
    let walls = Bounds::stage(550.0, 400.0);
    stage.add_event_listener(ball, EventType::EnterFrame, move |game: &mut Game, stage, _| {
        game.vel.y += 0.5; // gravity
        let b = stage.get_mut(ball)?;
        let mut pos = b.position() + game.vel;
        walls.bounce(&mut pos, &mut game.vel, Point::new(40.0, 40.0), -0.7);
        b.set_position(pos.x, pos.y);
        Ok(())
    });
    let mut game = Game { vel: Point::new(5.0, 0.0) };
    for _ in 0..60 {
        stage.advance_frame(&mut game);
    }
    CpuRenderer::new().render_png(&stage.render_list(), "bouncing_ball.png")?;
    println!("ball at ({:.1}, {:.1}) after 60 frames", stage.get(ball)?.x(), stage.get(ball)?.y());
    Ok(())
}
