//! Depth sorting for the painter's algorithm: farthest first, ties kept in their original
//! order so every run draws the same picture (Flash's own sort is not stable).

use std::cmp::Reverse;

/// Maps a depth to an integer with the same order as `f64::total_cmp`, NaN replaced by −∞ so
/// it comes last; it cannot be ordered otherwise.
fn sort_key(z: f64) -> i64 {
    let z = if z.is_nan() { f64::NEG_INFINITY } else { z };
    let bits = z.to_bits() as i64;
    // Flip the magnitude bits of negatives so that integer order is numeric order.
    bits ^ (((bits >> 63) as u64) >> 1) as i64
}

/// Fills `keyed` with (key, index) pairs and sorts them farthest first, ties by index.
///
/// Every pair is distinct, so the fast unstable sort gives exactly the stable order.
pub(crate) fn sort_keyed(depths: impl Iterator<Item = f64>, keyed: &mut Vec<(i64, usize)>) {
    keyed.clear();
    keyed.extend(depths.map(sort_key).zip(0..));
    keyed.sort_unstable_by_key(|&(k, i)| (Reverse(k), i));
}

/// Indices of `depths` from the largest depth to the smallest (`sortOn(…, DESCENDING |
/// NUMERIC)`); equal depths keep their order and NaN counts as −∞, so it comes last.
/// Drawing in this order (index 0 at the bottom) puts the nearest object on top.
pub fn depth_order(depths: &[f64]) -> Vec<usize> {
    let mut keyed = Vec::with_capacity(depths.len());
    sort_keyed(depths.iter().copied(), &mut keyed);
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// Sorts `items` in place, farthest (largest `depth`) first, stably; NaN depths count as −∞
/// and go last.
pub fn sort_by_depth<T>(items: &mut [T], mut depth: impl FnMut(&T) -> f64) {
    // `sort_by_key` is stable.
    items.sort_by_key(|item| Reverse(sort_key(depth(item))));
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn book_example() {
        // {a:10, b:−50, c:30, d:0} → [c, a, d, b]; c at display index 0.
        let z = [10.0, -50.0, 30.0, 0.0];
        assert_eq!(depth_order(&z), vec![2, 0, 3, 1]);
        let mut named = [('a', 10.0), ('b', -50.0), ('c', 30.0), ('d', 0.0)];
        sort_by_depth(&mut named, |n| n.1);
        assert_eq!(named.map(|n| n.0), ['c', 'a', 'd', 'b']);
    }

    #[test]
    fn stable_and_nan_last() {
        let z = [1.0, f64::NAN, 5.0, 1.0, f64::NEG_INFINITY, 1.0, -0.0, 0.0];
        assert_eq!(depth_order(&z), vec![2, 0, 3, 5, 7, 6, 1, 4]);
        assert!(depth_order(&[]).is_empty());
        let mut items = [(0, 1.0), (1, f64::NAN), (2, 5.0), (3, 1.0)];
        sort_by_depth(&mut items, |i| i.1);
        assert_eq!(items.map(|i| i.0), [2, 0, 3, 1]);
    }

    proptest! {
        #[test]
        fn matches_a_stable_sort(z in proptest::collection::vec(-1e3..1e3f64, 0..200), dup in 0usize..5) {
            // Force ties by rounding some values.
            let z: Vec<f64> = z.iter().map(|v| if dup > 0 { (v / 100.0).round() } else { *v }).collect();
            let mut want: Vec<usize> = (0..z.len()).collect();
            want.sort_by(|&i, &j| z[j].total_cmp(&z[i]));
            prop_assert_eq!(depth_order(&z), want);
        }
    }
}
