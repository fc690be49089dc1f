//! Flash's `Timer` on the stage's virtual clock, with its per-frame firing rules.

use super::{Stage, StageError};
use crate::events::{Dispatcher, Event, EventPhase, EventType};

/// Longest timer delay, in milliseconds: `i32::MAX` (about 24.8 days), the limit of Flash's
/// and the browsers' millisecond timers. A longer delay is clamped to it, so due times stay
/// finite and exact enough on the virtual clock; such a timer simply never ticks in a
/// normal run.
pub const MAX_TIMER_DELAY_MS: f64 = 2_147_483_647.0;

/// Most ticks one timer may deliver in a frame, the upper bound of
/// [`set_timer_tick_cap`](Stage::set_timer_tick_cap): a 0 ms timer fires its cap every
/// frame, so the cap is what bounds the frame's work.
pub const MAX_TIMER_TICK_CAP: u32 = 1000;

slotmap::new_key_type! {
    /// A `Copy` handle to a timer; listen on it with `stage.add_event_listener(timer, …)`.
    pub struct TimerId;
}

/// The state of one timer (Flash `flash.utils.Timer`).
///
/// Timers fire only at the end of a frame, after ENTER_FRAME, because that is when Flash
/// gets to them: every tick whose due time has passed fires then, up to the stage's per-frame
/// cap (10, so Timer(20) at 1 fps ticks 10 times per frame); ticks beyond the cap are lost.
/// The next interval starts after the handlers finish: `handler_cost_ms` models their run time
/// (a 20 ms timer with a 30 ms handler fires every 50 ms).
#[derive(Debug, Clone, PartialEq)]
pub struct Timer {
    delay: f64,
    repeat_count: u32,
    current_count: u32,
    running: bool,
    next_due: f64,
    handler_cost_ms: f64,
}

impl Timer {
    /// Milliseconds between ticks.
    pub fn delay(&self) -> f64 {
        self.delay
    }
    /// Ticks before it stops; 0 = forever.
    pub fn repeat_count(&self) -> u32 {
        self.repeat_count
    }
    /// Ticks so far (Flash `currentCount`).
    pub fn current_count(&self) -> u32 {
        self.current_count
    }
    /// Whether it is running.
    pub fn running(&self) -> bool {
        self.running
    }
    /// Modelled handler run time in ms, added to each interval.
    pub fn handler_cost_ms(&self) -> f64 {
        self.handler_cost_ms
    }
}

impl<S> Stage<S> {
    /// Flash `new Timer(delay, repeatCount)`: a stopped timer.
    ///
    /// A delay over [`MAX_TIMER_DELAY_MS`] is clamped to it.
    ///
    /// # Errors
    /// `BadDelay` for a negative or non-finite delay.
    pub fn create_timer(
        &mut self,
        delay_ms: f64,
        repeat_count: u32,
    ) -> Result<TimerId, StageError> {
        if !(delay_ms.is_finite() && delay_ms >= 0.0) {
            return Err(StageError::BadDelay);
        }
        let id = self.timers.insert(Timer {
            delay: delay_ms.min(MAX_TIMER_DELAY_MS),
            repeat_count,
            current_count: 0,
            running: false,
            next_due: 0.0,
            handler_cost_ms: 0.0,
        });
        self.timer_order.push(id);
        Ok(id)
    }

    /// Read access to a timer.
    ///
    /// # Errors
    /// `StaleTimer`.
    pub fn timer(&self, id: TimerId) -> Result<&Timer, StageError> {
        self.timers.get(id).ok_or(StageError::StaleTimer)
    }

    fn timer_mut(&mut self, id: TimerId) -> Result<&mut Timer, StageError> {
        self.timers.get_mut(id).ok_or(StageError::StaleTimer)
    }

    /// Starts the timer (no-op if running); the first tick is `delay` ms from now.
    ///
    /// # Errors
    /// `StaleTimer`.
    pub fn start_timer(&mut self, id: TimerId) -> Result<(), StageError> {
        let now = self.clock_ms();
        let t = self.timer_mut(id)?;
        if !t.running {
            t.running = true;
            t.next_due = now + t.delay;
        }
        Ok(())
    }

    /// Stops the timer, keeping its count; `start_timer` resumes with a full interval.
    ///
    /// # Errors
    /// `StaleTimer`.
    pub fn stop_timer(&mut self, id: TimerId) -> Result<(), StageError> {
        self.timer_mut(id)?.running = false;
        Ok(())
    }

    /// Flash `reset()`: stops and sets the count back to 0.
    ///
    /// # Errors
    /// `StaleTimer`.
    pub fn reset_timer(&mut self, id: TimerId) -> Result<(), StageError> {
        let t = self.timer_mut(id)?;
        t.running = false;
        t.current_count = 0;
        Ok(())
    }

    /// Changes the delay; a running timer's next tick is rescheduled from now. A delay over
    /// [`MAX_TIMER_DELAY_MS`] is clamped to it.
    ///
    /// # Errors
    /// `StaleTimer`, or `BadDelay` for a negative or non-finite delay.
    pub fn set_timer_delay(&mut self, id: TimerId, delay_ms: f64) -> Result<(), StageError> {
        if !(delay_ms.is_finite() && delay_ms >= 0.0) {
            return Err(StageError::BadDelay);
        }
        let delay_ms = delay_ms.min(MAX_TIMER_DELAY_MS);
        let now = self.clock_ms();
        let t = self.timer_mut(id)?;
        t.delay = delay_ms;
        if t.running {
            t.next_due = now + delay_ms;
        }
        Ok(())
    }

    /// Changes the repeat count (0 = forever).
    ///
    /// # Errors
    /// `StaleTimer`.
    pub fn set_timer_repeat_count(&mut self, id: TimerId, n: u32) -> Result<(), StageError> {
        self.timer_mut(id)?.repeat_count = n;
        Ok(())
    }

    /// Sets the modelled handler cost in ms (see [`Timer`]); negative or non-finite is 0.
    ///
    /// # Errors
    /// `StaleTimer`.
    pub fn set_timer_handler_cost(&mut self, id: TimerId, ms: f64) -> Result<(), StageError> {
        // Bounded like a delay, so a due time plus it stays finite.
        self.timer_mut(id)?.handler_cost_ms =
            if ms.is_finite() && ms > 0.0 { ms.min(MAX_TIMER_DELAY_MS) } else { 0.0 };
        Ok(())
    }

    /// The most ticks one timer delivers per frame (default 10, as Flash).
    pub fn timer_tick_cap(&self) -> u32 {
        self.timer_cap
    }
    /// Sets the per-frame tick cap, clamped to `1..=`[`MAX_TIMER_TICK_CAP`].
    pub fn set_timer_tick_cap(&mut self, cap: u32) {
        self.timer_cap = cap.clamp(1, MAX_TIMER_TICK_CAP);
    }

    /// Destroys a timer and its listener registrations.
    ///
    /// # Errors
    /// `StaleTimer`.
    pub fn dispose_timer(&mut self, id: TimerId) -> Result<(), StageError> {
        self.timers.remove(id).ok_or(StageError::StaleTimer)?;
        self.timer_order.retain(|&t| t != id);
        self.remove_all_for(|d| d == Dispatcher::Timer(id));
        Ok(())
    }

    pub(super) fn fire_timers(&mut self, state: &mut S, on_update: &mut dyn FnMut(&Stage<S>)) {
        let now = self.clock_ms() + 1e-9;
        let cap = self.timer_cap;
        for id in self.timer_order.clone() {
            let mut ticks = 0;
            while let Some(t) = self.timers.get_mut(id) {
                if !t.running || t.next_due > now {
                    break;
                }
                if ticks == cap {
                    // Flash drops the ticks it had no time for.
                    t.next_due = now + t.delay;
                    break;
                }
                ticks += 1;
                t.current_count += 1;
                t.next_due += t.delay + t.handler_cost_ms;
                let done = t.repeat_count > 0 && t.current_count >= t.repeat_count;
                if done {
                    t.running = false;
                }
                self.timer_event(state, id, EventType::Timer);
                self.deliver_update(on_update);
                if done {
                    self.timer_event(state, id, EventType::TimerComplete);
                    self.deliver_update(on_update);
                    break;
                }
            }
        }
    }

    fn timer_event(&mut self, state: &mut S, id: TimerId, kind: EventType) {
        let d = Dispatcher::Timer(id);
        let mut e = Event::of(kind);
        e.target = Some(d);
        e.phase = EventPhase::AtTarget;
        self.dispatch_at(state, d, &mut e, false);
        self.flush(state);
    }
}
