//! A hashable key for a filter list, so a filtered layer the renderer still holds can be
//! drawn again without filtering it again.

use kinetica_core::filters::{BitmapFilter, BitmapFilterType, FilterStop};

/// A filter list as plain words: every field of every filter in order (numbers by their bit
/// patterns, so `0.1` and `0.1 + 1e-17` differ), each filter tagged by its kind. Two lists
/// with equal keys filter alike.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Default)]
pub(crate) struct FilterKey(Vec<u64>);

impl FilterKey {
    /// The key of `filters`; `None` when one is a displacement map, whose map bitmap's
    /// pixels are not part of any key (such layers are filtered every frame).
    pub(crate) fn of(filters: &[BitmapFilter]) -> Option<FilterKey> {
        let mut k = FilterKey(Vec::with_capacity(filters.len() * 12));
        for f in filters {
            k.filter(f)?;
        }
        Some(k)
    }

    fn f(&mut self, v: f64) {
        self.0.push(v.to_bits());
    }

    fn u(&mut self, v: u32) {
        self.0.push(u64::from(v));
    }

    fn b(&mut self, v: bool) {
        self.0.push(u64::from(v));
    }

    fn kind(&mut self, t: BitmapFilterType) {
        self.0.push(match t {
            BitmapFilterType::Inner => 0,
            BitmapFilterType::Outer => 1,
            BitmapFilterType::Full => 2,
        });
    }

    fn gradient(
        &mut self,
        tag: u64,
        numbers: [f64; 5],
        stops: &[FilterStop],
        (quality, kind, knockout): (u32, BitmapFilterType, bool),
    ) {
        self.0.push(tag);
        for v in numbers {
            self.f(v);
        }
        self.stops(stops);
        self.u(quality);
        self.kind(kind);
        self.b(knockout);
    }

    fn stops(&mut self, stops: &[FilterStop]) {
        self.0.push(stops.len() as u64);
        for s in stops {
            self.u(s.color);
            self.f(s.alpha);
            self.f(s.ratio);
        }
    }

    fn filter(&mut self, filter: &BitmapFilter) -> Option<()> {
        match filter {
            BitmapFilter::Blur(b) => {
                self.0.push(1);
                self.f(b.blur_x);
                self.f(b.blur_y);
                self.u(b.quality);
            }
            BitmapFilter::DropShadow(d) => {
                self.0.push(2);
                for v in [d.distance, d.angle, d.alpha, d.blur_x, d.blur_y, d.strength] {
                    self.f(v);
                }
                self.u(d.color);
                self.u(d.quality);
                for v in [d.inner, d.knockout, d.hide_object] {
                    self.b(v);
                }
            }
            BitmapFilter::Glow(g) => {
                self.0.push(3);
                for v in [g.alpha, g.blur_x, g.blur_y, g.strength] {
                    self.f(v);
                }
                self.u(g.color);
                self.u(g.quality);
                self.b(g.inner);
                self.b(g.knockout);
            }
            BitmapFilter::Bevel(b) => {
                self.0.push(4);
                for v in
                    [b.distance, b.angle, b.highlight_alpha, b.shadow_alpha, b.blur_x, b.blur_y]
                {
                    self.f(v);
                }
                self.f(b.strength);
                self.u(b.highlight_color);
                self.u(b.shadow_color);
                self.u(b.quality);
                self.kind(b.kind);
                self.b(b.knockout);
            }
            // The two gradient filters have the same fields; the tag tells them apart.
            BitmapFilter::GradientGlow(g) => self.gradient(
                5,
                [g.distance, g.angle, g.blur_x, g.blur_y, g.strength],
                &g.stops,
                (g.quality, g.kind, g.knockout),
            ),
            BitmapFilter::GradientBevel(g) => self.gradient(
                6,
                [g.distance, g.angle, g.blur_x, g.blur_y, g.strength],
                &g.stops,
                (g.quality, g.kind, g.knockout),
            ),
            BitmapFilter::ColorMatrix(m) => {
                self.0.push(7);
                for &v in m.matrix.iter() {
                    self.f(v);
                }
            }
            BitmapFilter::Convolution(c) => {
                self.0.push(8);
                self.u(c.matrix_x);
                self.u(c.matrix_y);
                self.0.push(c.matrix.len() as u64);
                for &v in &c.matrix {
                    self.f(v);
                }
                for v in [c.divisor, c.bias, c.alpha] {
                    self.f(v);
                }
                self.b(c.preserve_alpha);
                self.b(c.clamp);
                self.u(c.color);
            }
            BitmapFilter::DisplacementMap(_) => return None,
        }
        Some(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::filters::{BlurFilter, DisplacementMapFilter, GlowFilter};

    #[test]
    fn equal_filters_share_a_key_and_any_field_changes_it() {
        let blur = BitmapFilter::Blur(BlurFilter::new(4.0, 4.0, 1));
        let glow = BitmapFilter::Glow(GlowFilter::default());
        let list = [blur.clone(), glow.clone()];
        assert_eq!(FilterKey::of(&list), FilterKey::of(&list.clone()));
        assert_ne!(FilterKey::of(&list), FilterKey::of(&[glow.clone(), blur.clone()]), "order");
        assert_ne!(FilterKey::of(std::slice::from_ref(&blur)), FilterKey::of(&list));
        let mut g = GlowFilter::default();
        g.knockout = !g.knockout;
        assert_ne!(FilterKey::of(&[glow]), FilterKey::of(&[BitmapFilter::Glow(g)]));
        let tiny = BitmapFilter::Blur(BlurFilter::new(4.0 + 1e-12, 4.0, 1));
        assert_ne!(FilterKey::of(&[blur]), FilterKey::of(&[tiny]));
        assert_eq!(FilterKey::of(&[]), Some(FilterKey::default()));
        let map = BitmapFilter::DisplacementMap(DisplacementMapFilter::default());
        assert_eq!(FilterKey::of(&[map]), None, "a map's pixels are not keyed");
    }
}
