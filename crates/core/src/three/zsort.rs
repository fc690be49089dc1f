//! Depth sorting for the painter's algorithm: farthest first, ties kept in their original
//! order so every run draws the same picture (Flash's own sort is not stable).

use std::cmp::Ordering;

fn key(z: f64) -> f64 {
    // NaN sorts after every number, i.e. is drawn last; it cannot be ordered otherwise.
    if z.is_nan() { f64::NEG_INFINITY } else { z }
}

fn descending(a: f64, b: f64) -> Ordering {
    key(b).total_cmp(&key(a))
}

/// Indices of `depths` from the largest depth to the smallest (`sortOn(…, DESCENDING |
/// NUMERIC)`); equal depths keep their order and NaN comes last. Drawing in this order (index 0
/// at the bottom) puts the nearest object on top.
pub fn depth_order(depths: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..depths.len()).collect();
    order.sort_by(|&i, &j| descending(depths[i], depths[j]));
    order
}

/// Sorts `items` in place, farthest (largest `depth`) first, stably; NaN depths go last.
pub fn sort_by_depth<T>(items: &mut [T], mut depth: impl FnMut(&T) -> f64) {
    items.sort_by(|a, b| descending(depth(a), depth(b)));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn book_example() {
        // Ch15 fact 23: {a:10, b:−50, c:30, d:0} → [c, a, d, b]; c at display index 0.
        let z = [10.0, -50.0, 30.0, 0.0];
        assert_eq!(depth_order(&z), vec![2, 0, 3, 1]);
        let mut named = [('a', 10.0), ('b', -50.0), ('c', 30.0), ('d', 0.0)];
        sort_by_depth(&mut named, |n| n.1);
        assert_eq!(named.map(|n| n.0), ['c', 'a', 'd', 'b']);
    }

    #[test]
    fn stable_and_nan_last() {
        let z = [1.0, f64::NAN, 5.0, 1.0, f64::NEG_INFINITY, 1.0];
        assert_eq!(depth_order(&z), vec![2, 0, 3, 5, 1, 4]);
        assert!(depth_order(&[]).is_empty());
    }
}
