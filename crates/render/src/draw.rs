//! Flash's `BitmapData.draw`: any display object rendered into a BitmapData by the CPU
//! backend.
//!
//! It lives here rather than on `BitmapData` because core must not depend on a renderer:
//! core builds the render list of the source ([`RenderList::of_object`]) and this module
//! draws it over the bitmap's pixels. [`draw_into`] is the stage-level call, which handles
//! the borrow of the stage's own bitmap library (the source may show bitmaps from it).

use crate::cpu::CpuRenderer;
use crate::error::RenderError;
use crate::raster::{demultiply, premultiply};
use kinetica_core::bitmap::{BitmapData, BitmapId, BitmapLibrary};
use kinetica_core::display::DisplayList;
use kinetica_core::render_list::RenderList;
use kinetica_core::stage::Stage;
use kinetica_core::{ColorTransform, Matrix, ObjectId};
use tiny_skia::Pixmap;

/// Draws `source` (with its children, in its own coordinates mapped by `matrix`, ignoring
/// its own transform, as Flash) over the pixels of `target`, tinted by `color_transform`.
///
/// # Errors
/// [`RenderError::StaleObject`] when `source` is not in `display`.
pub fn draw_object(
    display: &DisplayList,
    bitmaps: &BitmapLibrary,
    source: ObjectId,
    matrix: Option<Matrix>,
    color_transform: Option<ColorTransform>,
    target: &mut BitmapData,
) -> Result<(), RenderError> {
    if display.get(source).is_err() {
        return Err(RenderError::StaleObject);
    }
    let (w, h) = (target.width(), target.height());
    let list = RenderList::of_object(
        display,
        bitmaps,
        source,
        matrix.unwrap_or(Matrix::IDENTITY),
        color_transform.unwrap_or(ColorTransform::IDENTITY),
        f64::from(w),
        f64::from(h),
    );
    let mut pm = Pixmap::new(w, h)
        .ok_or(RenderError::InvalidSize { width: f64::from(w), height: f64::from(h) })?;
    for (dst, &src) in pm.pixels_mut().iter_mut().zip(target.pixels()) {
        *dst = premultiply(src);
    }
    CpuRenderer::new().draw_over(&list, &mut pm, &Matrix::IDENTITY);
    let pixels: Vec<u32> = pm.pixels().iter().map(|&p| demultiply(p)).collect();
    target.set_vector(target.rect(), &pixels).map_err(RenderError::Bitmap)?;
    Ok(())
}

/// [`draw_object`] into the stage's own bitmap under `target_key`, as
/// `stage_bitmap.draw(source, matrix, color_transform)`.
///
/// # Errors
/// [`RenderError::MissingBitmap`] when no bitmap has that key, and
/// [`RenderError::StaleObject`] when `source` is not on the stage.
pub fn draw_into<S>(
    stage: &mut Stage<S>,
    target_key: BitmapId,
    source: ObjectId,
    matrix: Option<Matrix>,
    color_transform: Option<ColorTransform>,
) -> Result<(), RenderError> {
    // The source may show the target itself, so it draws from a copy of the pixels.
    let mut target =
        stage.bitmaps().get(target_key).cloned().ok_or(RenderError::MissingBitmap(target_key))?;
    draw_object(stage.display(), stage.bitmaps(), source, matrix, color_transform, &mut target)?;
    let slot =
        stage.bitmaps_mut().get_mut(target_key).ok_or(RenderError::MissingBitmap(target_key))?;
    slot.set_vector(slot.rect(), target.pixels()).map_err(RenderError::Bitmap)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_a_sprite_in_its_own_space_over_existing_pixels() {
        let mut stage: Stage = Stage::new(100.0, 100.0);
        let root = stage.root();
        let s = stage.create_sprite();
        stage.add_child(root, s).unwrap();
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.begin_fill(0xFF0000, 1.0);
        g.draw_rect(0.0, 0.0, 10.0, 10.0);
        // Its own position is ignored by draw.
        stage.get_mut(s).unwrap().set_position(50.0, 50.0);
        let key = stage.bitmaps_mut().insert(BitmapData::new(20, 20, false, 0x0000FF).unwrap());
        draw_into(&mut stage, key, s, Some(Matrix::translation(5.0, 0.0)), None).unwrap();
        let b = stage.bitmaps().get(key).unwrap();
        assert_eq!(b.get_pixel32(7.0, 5.0), 0xFFFF0000);
        assert_eq!(b.get_pixel32(2.0, 5.0), 0xFF0000FF, "old pixels kept");
        assert_eq!(b.get_pixel32(7.0, 15.0), 0xFF0000FF);
        // A colour transform tints what is drawn.
        let mut ct = ColorTransform::IDENTITY;
        ct.set_color(0x00FF00);
        draw_into(&mut stage, key, s, None, Some(ct)).unwrap();
        assert_eq!(stage.bitmaps().get(key).unwrap().get_pixel32(1.0, 1.0), 0xFF00FF00);
    }

    #[test]
    fn transparent_targets_keep_alpha_and_bad_ids_are_errors() {
        let mut stage: Stage = Stage::new(10.0, 10.0);
        let s = stage.create_shape();
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.begin_fill(0xFFFFFF, 0.5);
        g.draw_rect(0.0, 0.0, 2.0, 2.0);
        let key = stage.bitmaps_mut().insert(BitmapData::new(4, 4, true, 0).unwrap());
        draw_into(&mut stage, key, s, None, None).unwrap();
        let b = stage.bitmaps().get(key).unwrap();
        assert_eq!(b.get_pixel32(0.0, 0.0) >> 24, 128);
        assert_eq!(b.get_pixel32(3.0, 3.0), 0);
        assert!(matches!(
            draw_into(&mut stage, BitmapId(99), s, None, None),
            Err(RenderError::MissingBitmap(BitmapId(99)))
        ));
        stage.dispose(s).ok();
        assert!(matches!(draw_into(&mut stage, key, s, None, None), Err(RenderError::StaleObject)));
    }
}
