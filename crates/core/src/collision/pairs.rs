//! Finding the overlapping pairs among many circles (chapter 9, and beyond the book).
//!
//! The book tests every unordered pair once (`for i { for j in i+1.. }`): n(n−1)/2 tests,
//! 15 for 6 objects instead of the naive 36. That is quadratic; [`Grid`] buckets the circles
//! into a uniform grid first and tests only neighbours, and returns **exactly** the pairs
//! [`AllPairs`] returns, in the same sorted order, because both use the one
//! [`circles_hit`] test.
//!
//! Both keep their buffers between calls, so a steady scene allocates nothing per frame.

use super::hit::circles_hit;
use crate::geom::Point;

/// The number of unordered pairs among `n` objects: `n(n−1)/2` (0 for fewer than two).
///
/// ```
/// use kinetica_core::collision::pairs::pair_count;
/// assert_eq!(pair_count(6), 15);
/// assert_eq!(pair_count(20), 190);
/// ```
pub fn pair_count(n: usize) -> usize {
    n * n.saturating_sub(1) / 2
}

/// Every unordered index pair `(i, j)` with `i < j < n`, in the book's loop order
/// `(0,1), (0,2), …, (n−2, n−1)`.
///
/// ```
/// use kinetica_core::collision::pairs::index_pairs;
/// let v: Vec<_> = index_pairs(3).collect();
/// assert_eq!(v, [(0, 1), (0, 2), (1, 2)]);
/// ```
pub fn index_pairs(n: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..n).flat_map(move |i| (i + 1..n).map(move |j| (i, j)))
}

/// Something that finds which circles overlap.
///
/// `circles` yields each circle's centre and radius; the result holds index pairs `(i, j)`,
/// `i < j`, sorted, for which [`circles_hit`] is true. The slice stays valid until the next call.
pub trait BroadPhase {
    /// Finds every overlapping pair.
    fn find_pairs<I: IntoIterator<Item = (Point, f64)>>(&mut self, circles: I)
    -> &[(usize, usize)];
}

#[derive(Debug, Clone, Copy)]
struct Circle {
    x: f64,
    y: f64,
    r: f64,
}

impl Circle {
    #[inline]
    fn hits(&self, o: &Circle) -> bool {
        circles_hit(Point::new(self.x, self.y), self.r, Point::new(o.x, o.y), o.r)
    }
}

fn load<I: IntoIterator<Item = (Point, f64)>>(buf: &mut Vec<Circle>, circles: I) {
    buf.clear();
    buf.extend(circles.into_iter().map(|(p, r)| Circle { x: p.x, y: p.y, r }));
}

/// The book's all-pairs loop as a [`BroadPhase`]: n(n−1)/2 tests, the baseline.
///
/// ```
/// use kinetica_core::{geom::Point, collision::pairs::{AllPairs, BroadPhase}};
/// let mut all = AllPairs::default();
/// let circles = [(Point::new(0.0, 0.0), 10.0), (Point::new(15.0, 0.0), 10.0), (Point::new(90.0, 0.0), 10.0)];
/// assert_eq!(all.find_pairs(circles), &[(0, 1)]);
/// ```
#[derive(Debug, Default, Clone)]
pub struct AllPairs {
    circles: Vec<Circle>,
    pairs: Vec<(usize, usize)>,
}

impl BroadPhase for AllPairs {
    fn find_pairs<I: IntoIterator<Item = (Point, f64)>>(
        &mut self,
        circles: I,
    ) -> &[(usize, usize)] {
        load(&mut self.circles, circles);
        self.pairs.clear();
        let c = &self.circles;
        for i in 0..c.len() {
            for j in i + 1..c.len() {
                if c[i].hits(&c[j]) {
                    self.pairs.push((i, j));
                }
            }
        }
        &self.pairs
    }
}

/// A uniform-grid broad phase that finds exactly the pairs [`AllPairs`] finds.
///
/// Each call picks a cell size from the radii (the largest radius, or 16× the mean if a few
/// circles are much bigger), buckets the centres with a counting sort, and tests each
/// circle only against the circles in its own and the neighbouring cells. Circles larger than half a cell are
/// tested against everything. Indices are held as `u32` internally (scenes up to 2³²
/// circles). Circles that can never hit anything under [`circles_hit`]
/// (non-finite centre, NaN or −∞ radius) are skipped.
///
/// Exactness: two circles that hit are less than two cells apart on each axis, and the cell
/// size carries a relative margin of 1e-4 and is kept at least 2⁻³² of the largest
/// coordinate, so floating-point rounding in the bucketing cannot push such a pair three
/// cells apart. The grid is also capped at 4 cells per circle (it grows the cells instead), so
/// memory stays linear however sparse the scene.
///
/// ```
/// use kinetica_core::{geom::Point, collision::pairs::{AllPairs, BroadPhase, Grid}};
/// let circles: Vec<(Point, f64)> = (0..100)
///     .map(|i| (Point::new((i * 37 % 200) as f64, (i * 91 % 150) as f64), 2.0 + (i % 9) as f64))
///     .collect();
/// let mut grid = Grid::default();
/// let mut all = AllPairs::default();
/// let found = grid.find_pairs(circles.iter().copied()).to_vec();
/// assert_eq!(found, all.find_pairs(circles.iter().copied()));
/// ```
#[derive(Debug, Default, Clone)]
pub struct Grid {
    circles: Vec<Circle>,
    normal: Vec<u32>,
    oversize: Vec<u32>,
    cell_of: Vec<u32>,
    cell_start: Vec<u32>,
    cursor: Vec<u32>,
    sorted: Vec<Slot>,
    raw: Vec<(u32, u32)>,
    by_second: Vec<(u32, u32)>,
    counts: Vec<usize>,
    pairs: Vec<(usize, usize)>,
    last_cell: f64,
}

/// A circle copied into cell order, so neighbouring cells are contiguous in memory.
#[derive(Debug, Clone, Copy)]
struct Slot {
    x: f64,
    y: f64,
    r: f64,
    index: u32,
}

const MARGIN: f64 = 1e-4;
/// How many cells a hitting pair can be apart on one axis. Cells of one radius (reach 2)
/// search a 5×5 block, about 30% less area than 3×3 cells of one diameter.
const REACH: usize = 2;

impl Grid {
    /// The side length of the cells used by the last call (0 before any call, or when no
    /// grid was needed).
    pub fn cell_size(&self) -> f64 {
        self.last_cell
    }

    /// Buckets `self.normal` and tests neighbouring cells. Returns `false` (doing nothing)
    /// when the scene's extent is not finite, so the caller falls back to testing all.
    fn grid_pass(&mut self, half: f64) -> bool {
        let c = &self.circles;
        let (mut minx, mut miny) = (f64::INFINITY, f64::INFINITY);
        let (mut maxx, mut maxy) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        let mut max_abs: f64 = 0.0;
        for &i in &self.normal {
            let k = &c[i as usize];
            minx = minx.min(k.x);
            maxx = maxx.max(k.x);
            miny = miny.min(k.y);
            maxy = maxy.max(k.y);
            max_abs = max_abs.max(k.x.abs()).max(k.y.abs());
        }
        let (spanx, spany) = (maxx - minx, maxy - miny);
        if !(spanx.is_finite() && spany.is_finite()) {
            return false;
        }
        // A hit needs |dx| < r0 + r1 ≤ 2·half = REACH cells (plus the margin's slack).
        let mut cell = (2.0 * half / REACH as f64 * (1.0 + MARGIN)).max(max_abs * 2f64.powi(-32));
        let cap = (4 * self.normal.len()).max(16) as f64;
        while (spanx / cell + 1.0) * (spany / cell + 1.0) > cap {
            cell *= 2.0;
        }
        self.last_cell = cell;
        let nx = (spanx / cell + 1.0) as usize;
        let ny = (spany / cell + 1.0) as usize;
        let ncells = nx * ny;

        // Counting sort of the ordinary circles by cell.
        self.cell_of.clear();
        self.cell_start.clear();
        self.cell_start.resize(ncells + 1, 0);
        for &i in &self.normal {
            let k = &c[i as usize];
            // Clamping is monotone and moves an index by at most the rounding slop, so
            // neighbours stay neighbours.
            // x − min ≥ 0, so the truncating cast is the floor (and avoids a libm call).
            let cx = (((k.x - minx) / cell) as usize).min(nx - 1);
            let cy = (((k.y - miny) / cell) as usize).min(ny - 1);
            let id = (cx + cy * nx) as u32;
            self.cell_of.push(id);
            self.cell_start[id as usize + 1] += 1;
        }
        for k in 0..ncells {
            self.cell_start[k + 1] += self.cell_start[k];
        }
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.cell_start[..ncells]);
        self.sorted.clear();
        self.sorted.resize(self.normal.len(), Slot { x: 0.0, y: 0.0, r: 0.0, index: 0 });
        for (n, &id) in self.cell_of.iter().enumerate() {
            let slot = &mut self.cursor[id as usize];
            let i = self.normal[n];
            let k = &c[i as usize];
            self.sorted[*slot as usize] = Slot { x: k.x, y: k.y, r: k.r, index: i };
            *slot += 1;
        }

        // Each cell against itself and its forward neighbours (east in its row, then the rows
        // below; runs of cells in a row are contiguous in cell order). Every pair of nearby
        // cells is visited once. The inner loop is branch-free: each candidate is written, and kept only if it
        // hits.
        let starts = &self.cell_start;
        let sorted = &self.sorted;
        let raw = &mut self.raw;
        let mut len = 0usize;
        let mut test = |sa: &Slot, range: std::ops::Range<usize>| {
            if raw.len() < len + range.len() {
                raw.resize((len + range.len()).max(2 * raw.len()).max(64), (0, 0));
            }
            let pa = Point::new(sa.x, sa.y);
            for sb in &sorted[range] {
                let hit = circles_hit(pa, sa.r, Point::new(sb.x, sb.y), sb.r);
                raw[len] = (sa.index, sb.index);
                len += hit as usize;
            }
        };
        let cell = |id: usize| starts[id] as usize..starts[id + 1] as usize;
        for cy in 0..ny {
            for cx in 0..nx {
                let id = cx + cy * nx;
                let here = cell(id);
                if here.is_empty() {
                    continue;
                }
                // REACH cells to the east in this row, then REACH rows below, each the
                // contiguous run of cells cx − REACH ..= cx + REACH.
                let east =
                    starts[id + 1] as usize..starts[cy * nx + (cx + 1 + REACH).min(nx)] as usize;
                let below = |dy: usize| {
                    if cy + dy < ny {
                        let row = (cy + dy) * nx;
                        starts[row + cx.saturating_sub(REACH)] as usize
                            ..starts[row + (cx + 1 + REACH).min(nx)] as usize
                    } else {
                        0..0
                    }
                };
                let (below1, below2) = (below(1), below(2));
                for a in here.clone() {
                    let sa = &sorted[a];
                    test(sa, a + 1..here.end);
                    test(sa, east.clone());
                    test(sa, below1.clone());
                    test(sa, below2.clone());
                }
            }
        }

        // Two stable counting sorts (by second index, then by first) put the pairs in the
        // all-pairs order in linear time.
        let n = self.circles.len();
        for p in &mut self.raw[..len] {
            *p = (p.0.min(p.1), p.0.max(p.1));
        }
        let raw = &self.raw[..len];
        let counts = &mut self.counts;
        let by_second = &mut self.by_second;
        counts.clear();
        counts.resize(n + 1, 0);
        for &(_, j) in raw {
            counts[j as usize + 1] += 1;
        }
        for k in 0..n {
            counts[k + 1] += counts[k];
        }
        by_second.clear();
        by_second.resize(len, (0, 0));
        for &p in raw {
            let slot = &mut counts[p.1 as usize];
            by_second[*slot] = p;
            *slot += 1;
        }
        counts.clear();
        counts.resize(n + 1, 0);
        for &(i, _) in by_second.iter() {
            counts[i as usize + 1] += 1;
        }
        for k in 0..n {
            counts[k + 1] += counts[k];
        }
        let base = self.pairs.len();
        self.pairs.resize(base + len, (0, 0));
        for &(i, j) in by_second.iter() {
            let slot = &mut counts[i as usize];
            self.pairs[base + *slot] = (i as usize, j as usize);
            *slot += 1;
        }
        true
    }
}

impl BroadPhase for Grid {
    fn find_pairs<I: IntoIterator<Item = (Point, f64)>>(
        &mut self,
        circles: I,
    ) -> &[(usize, usize)] {
        load(&mut self.circles, circles);
        self.pairs.clear();
        self.normal.clear();
        self.oversize.clear();
        self.last_cell = 0.0;

        // Which circles can hit anything, and how big the ordinary ones are.
        let usable = |k: &Circle| {
            k.x.is_finite() && k.y.is_finite() && !k.r.is_nan() && k.r != f64::NEG_INFINITY
        };
        let (mut rmax, mut rsum, mut rcount) = (f64::NEG_INFINITY, 0.0, 0usize);
        for k in self.circles.iter().filter(|k| usable(k) && k.r.is_finite()) {
            rmax = rmax.max(k.r);
            if k.r > 0.0 {
                rsum += k.r;
                rcount += 1;
            }
        }
        let half = if rcount > 0 { rmax.min(16.0 * rsum / rcount as f64) } else { rmax };
        for (i, k) in self.circles.iter().enumerate() {
            if !usable(k) {
                continue;
            }
            if k.r > half || !k.r.is_finite() {
                self.oversize.push(i as u32);
            } else {
                self.normal.push(i as u32);
            }
        }

        // Two ordinary circles can only hit if their radii (each ≤ half) sum to more than 0.
        if half > 0.0 && self.normal.len() > 1 && !self.grid_pass(half) {
            self.oversize.append(&mut self.normal);
        }

        // Oversize circles against every usable circle, each unordered pair once.
        let c = &self.circles;
        for (a, &o) in self.oversize.iter().enumerate() {
            let co = &c[o as usize];
            for &j in self.normal.iter().chain(&self.oversize[a + 1..]) {
                if co.hits(&c[j as usize]) {
                    self.pairs.push(ordered(o, j));
                }
            }
        }

        // Grid pairs are already in order; oversize ones have to be merged in.
        if !self.oversize.is_empty() {
            self.pairs.sort_unstable();
        }
        &self.pairs
    }
}

#[inline]
fn ordered(i: u32, j: u32) -> (usize, usize) {
    let (i, j) = (i as usize, j as usize);
    if i < j { (i, j) } else { (j, i) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    type PairList = Vec<(usize, usize)>;

    fn both(circles: &[(Point, f64)]) -> (PairList, PairList) {
        let mut g = Grid::default();
        let mut a = AllPairs::default();
        (
            g.find_pairs(circles.iter().copied()).to_vec(),
            a.find_pairs(circles.iter().copied()).to_vec(),
        )
    }

    #[test]
    fn pair_counts() {
        // 5.6 / 5.11: 1, 3, 6, 10, 15, 190 unique tests; naive 36 and 380
        for (n, expect) in [(0, 0), (1, 0), (2, 1), (3, 3), (4, 6), (5, 10), (6, 15), (20, 190)] {
            assert_eq!(pair_count(n), expect);
            assert_eq!(index_pairs(n).count(), expect);
        }
        assert_eq!(6 * 6, 36);
        assert_eq!(20 * 19, 380);
        let v: Vec<_> = index_pairs(4).collect();
        assert_eq!(v, [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
    }

    #[test]
    fn grid_handles_awkward_scenes() {
        let p = Point::new;
        let scenes: Vec<Vec<(Point, f64)>> = vec![
            vec![],
            vec![(p(0.0, 0.0), 10.0)],
            // NaN / infinite centres and radii, coincident circles, a giant
            vec![
                (p(0.0, 0.0), 10.0),
                (p(0.0, 0.0), 10.0),
                (p(f64::NAN, 0.0), 10.0),
                (p(5.0, 5.0), f64::NAN),
                (p(f64::INFINITY, 0.0), 10.0),
                (p(3.0, 0.0), f64::INFINITY),
                (p(1e6, 1e6), 5.0),
                (p(8.0, 0.0), -2.0),
                (p(50.0, 50.0), 1e4),
                (p(1.0, 1.0), f64::NEG_INFINITY),
            ],
            // all radii zero or negative: nothing can touch
            vec![(p(0.0, 0.0), 0.0), (p(0.0, 0.0), -1.0), (p(1.0, 0.0), 0.0)],
            // huge coordinates and an extent that overflows
            vec![(p(-1.7e308, 0.0), 1.0), (p(1.7e308, 0.0), 1.0), (p(1.7e308, 1.0), 1.0)],
            vec![(p(1e15, 1e15), 3.0), (p(1e15 + 4.0, 1e15), 3.0), (p(1e15 + 7.0, 1e15), 0.5)],
        ];
        for s in scenes {
            let (g, a) = both(&s);
            assert_eq!(g, a, "{s:?}");
        }
        // a scene with far-apart clusters keeps the grid small
        let mut g = Grid::default();
        let far = [(p(0.0, 0.0), 1.0), (p(1e9, 1e9), 1.0), (p(1.5, 0.0), 1.0)];
        assert_eq!(g.find_pairs(far), &[(0, 2)]);
        assert!(g.cell_size() > 2.0);
    }

    #[test]
    fn buffers_are_reused() {
        let mut g = Grid::default();
        let circles: Vec<(Point, f64)> = (0..500)
            .map(|i| (Point::new((i % 50) as f64 * 7.0, (i / 50) as f64 * 7.0), 4.0))
            .collect();
        let first = g.find_pairs(circles.iter().copied()).to_vec();
        let cap = g.pairs.capacity();
        let second = g.find_pairs(circles.iter().copied()).to_vec();
        assert_eq!(first, second);
        assert_eq!(g.pairs.capacity(), cap);
    }

    #[test]
    fn grid_and_all_pairs_steps_give_identical_bodies() {
        use crate::collision::billiard::{Response, collide_pairs};
        use crate::motion::Body;
        let mut r = crate::motion::random::tests::rng(42);
        let start: Vec<Body> = (0..3000)
            .map(|_| {
                let rad = 2.0 + 8.0 * r();
                Body::new(r() * 800.0, r() * 600.0, rad)
                    .with_velocity(r() * 10.0 - 5.0, r() * 10.0 - 5.0)
                    .with_mass(rad)
            })
            .collect();
        let (mut a, mut g) = (start.clone(), start);
        let (mut all, mut grid) = (AllPairs::default(), Grid::default());
        for _ in 0..5 {
            for b in a.iter_mut().chain(g.iter_mut()) {
                b.advance();
            }
            let pa = all.find_pairs(a.iter().map(|b| (b.pos, b.radius)));
            let na = collide_pairs(&mut a, pa, Response::default());
            let pg = grid.find_pairs(g.iter().map(|b| (b.pos, b.radius)));
            let ng = collide_pairs(&mut g, pg, Response::default());
            assert!(na > 0);
            assert_eq!(na, ng);
            assert_eq!(a, g);
        }
    }

    fn scene(max_n: usize) -> impl Strategy<Value = Vec<(Point, f64)>> {
        (1..=max_n, 10.0..1000.0f64).prop_flat_map(|(n, size)| {
            prop::collection::vec(((0.0..size), (0.0..size * 0.75), 2.0..10.0f64), n)
                .prop_map(|v| v.into_iter().map(|(x, y, r)| (Point::new(x, y), r)).collect())
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn grid_finds_exactly_the_all_pairs_set(circles in scene(400)) {
            let (g, a) = both(&circles);
            prop_assert_eq!(g, a);
        }

        #[test]
        fn grid_matches_on_mixed_radii(circles in prop::collection::vec(((-50.0..50.0f64), (-50.0..50.0f64), prop_oneof![0.0..3.0f64, 0.0..60.0f64]), 1..120)) {
            let circles: Vec<_> = circles.into_iter().map(|(x, y, r)| (Point::new(x, y), r)).collect();
            let (g, a) = both(&circles);
            prop_assert_eq!(g, a);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(6))]

        #[test]
        fn grid_matches_on_large_scenes(circles in scene(5000)) {
            let (g, a) = both(&circles);
            prop_assert_eq!(g, a);
        }
    }
}
