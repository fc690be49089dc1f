//! How a program reads: the book's DragAndMove2/Throwing idea written as a `Demo`, with its
//! own state in one struct and ordinary listeners that reach that state and the stage
//! together — no `Rc<RefCell<…>>` anywhere.

use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::stage::{InputScript, ListenerResult, Stage};
use kinetica_core::{Demo, ObjectId, Player};

/// A ball that falls and bounces; drag it with the mouse, throw it, SPACE stops it.
struct Bouncer {
    ball: ObjectId,
    vx: f64,
    vy: f64,
    old: (f64, f64),
    dragging: bool,
    log: Vec<String>,
}

const GRAVITY: f64 = 0.5;
const BOUNCE: f64 = -0.7;
const RADIUS: f64 = 40.0;

impl Bouncer {
    /// The document class's constructor: builds the scene, then the state, in one step.
    fn new(stage: &mut Stage<Self>) -> Result<Self, Box<dyn std::error::Error>> {
        stage.set_pixel_snap(kinetica_core::display::PixelSnap::Exact);
        let ball = stage.create_sprite();
        let g = stage.get_mut(ball)?.graphics_mut();
        g.begin_fill(0xFF0000, 1.0);
        g.draw_circle(0.0, 0.0, RADIUS);
        g.end_fill();
        stage.get_mut(ball)?.set_position(275.0, 100.0);
        let root = stage.root();
        stage.add_child(root, ball)?;

        // An ordinary listener: `me` is this Bouncer, `stage` the stage, at the same time.
        stage.add_event_listener(ball, EventType::MouseDown, |me: &mut Bouncer, stage, _e| {
            stage.start_drag(me.ball, false, None)?;
            me.dragging = true;
            let o = stage.get(me.ball)?;
            me.old = (o.x(), o.y());
            me.log.push("press".into());
            Ok(())
        });
        Ok(Bouncer { ball, vx: 0.0, vy: 0.0, old: (0.0, 0.0), dragging: false, log: Vec::new() })
    }
}

impl Demo for Bouncer {
    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = self.ball;
        let bottom = stage.stage_height();
        let o = stage.get_mut(ball)?;
        if self.dragging {
            // Track the throw velocity while the stage moves the ball with the pointer.
            self.vx = o.x() - self.old.0;
            self.vy = o.y() - self.old.1;
            self.old = (o.x(), o.y());
            return Ok(());
        }
        self.vy += GRAVITY;
        o.set_position(o.x() + self.vx, o.y() + self.vy);
        if o.y() + RADIUS > bottom {
            o.set_y(bottom - RADIUS);
            self.vy *= BOUNCE;
        }
        Ok(())
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        match event.kind() {
            EventType::MouseUp if self.dragging => {
                stage.stop_drag();
                self.dragging = false;
                self.log.push(format!("throw vx={} vy={}", self.vx, self.vy));
            }
            EventType::KeyDown
                if event.key_data().is_some_and(|k| k.key_code == Keyboard::SPACE) =>
            {
                self.vx = 0.0;
                self.vy = 0.0;
                self.log.push("stop".into());
            }
            _ => {}
        }
        Ok(())
    }
}

#[test]
fn a_demo_reads_like_the_book() {
    let mut player = Player::new(Stage::new(550.0, 400.0), Bouncer::new).unwrap();
    let ball = player.demo.ball;

    // Falls: y_n = 100 + 0.5·n(n+1)/2 for the first frames.
    player.run_frames(4);
    assert_eq!(player.stage.get(ball).unwrap().y(), 105.0);
    assert_eq!(player.demo.vy, 2.0);

    let script = InputScript::parse(
        "5 move 275 105\n5 down 275 105\n\
         6 move 295 95\n\
         7 move 325 85\n\
         8 up 325 85\n\
         9 keydown 32 32\n",
    )
    .unwrap();
    player.run_script(&script, 7);
    assert_eq!(player.demo.log, ["press"]);
    assert_eq!((player.demo.vx, player.demo.vy), (30.0, -10.0), "frame 6 → 7 moved (30, −10)");
    player.run_script(&script, 8);
    assert_eq!(player.demo.log, ["press", "throw vx=30 vy=-10"]);
    assert_eq!(player.stage.get(ball).unwrap().x(), 355.0, "thrown: 325 + 30");
    player.run_script(&script, 9);
    assert_eq!(player.demo.log.last().unwrap(), "stop");
    // Bounces on the floor later on: y never passes H − r.
    player.run_frames(200);
    assert!(player.stage.get(ball).unwrap().y() <= 360.0);
    assert!(player.stage.listener_errors().is_empty());
}
