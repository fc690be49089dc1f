//! The display list: an arena of display objects addressed by `Copy` ids, with Flash's tree,
//! properties, transforms, bounds and hit tests.
//!
//! ```text
//!  DisplayList ── SlotMap<ObjectId, DisplayObject>
//!    root (Stage) ─┬─ Sprite ─┬─ Shape        children in render order, bottom first;
//!                  │          └─ Sprite …     a container's graphics draw beneath them
//!                  └─ Bitmap
//! ```
//!
//! - Objects are created detached ([`DisplayList::create_sprite`] …) and shown by adding them
//!   under the stage root. Removing does not destroy; [`DisplayList::dispose`] does, and then
//!   every use of the old id is [`DisplayError::StaleId`].
//! - Properties live on [`DisplayObject`] (`list.get(id)?.x()`, `list.get_mut(id)?.set_x(5.0)`);
//!   the few that need the whole tree (`width`, `height`, bounds, coordinates) are methods of
//!   [`DisplayList`].
//! - Every traversal uses an explicit stack, so a tree 100,000 levels deep is fine.
//! - Tree changes record Flash's ADDED / REMOVED / ADDED_TO_STAGE / REMOVED_FROM_STAGE events
//!   for the [`Stage`](crate::stage::Stage) to deliver (only for types someone listens to).

mod hit_index;
mod list;
mod object;
mod spatial;

pub use crate::bitmap::BitmapId;
pub use crate::graphics::Graphics;
pub use list::{DisplayError, DisplayList};
pub use object::{
    BitmapRef, DisplayObject, MAX_COORDINATE, MAX_SCALE, ObjectKind, PixelSnap, PixelSnapping,
    normalize_degrees,
};

slotmap::new_key_type! {
    /// A `Copy` handle to a display object. It stays valid until the object is disposed;
    /// after that every call taking it returns [`DisplayError::StaleId`].
    pub struct ObjectId;
}
