//! Collision detection and response (chapters 9–11).
