//! `Matrix`: a 2D affine transform with exactly the formulas of `flash.geom.Matrix`.

use super::Point;
use std::fmt;

/// Why a matrix operation failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum MatrixError {
    /// The determinant is zero or not finite, so there is no inverse.
    NotInvertible,
}

impl fmt::Display for MatrixError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MatrixError::NotInvertible => {
                write!(f, "matrix is not invertible (its determinant is zero or not finite)")
            }
        }
    }
}

impl std::error::Error for MatrixError {}

/// A 2D affine transform, laid out as Flash's `Matrix`:
///
/// ```text
/// | a  c  tx |      x' = a·x + c·y + tx
/// | b  d  ty |      y' = b·x + d·y + ty
/// ```
///
/// Methods that Flash defines as in-place (`translate`, `scale`, `rotate`, `concat`, `invert`)
/// mutate `self` and apply *after* the current transform, as Flash does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Matrix {
    /// x scale / rotation component.
    pub a: f64,
    /// y skew / rotation component.
    pub b: f64,
    /// x skew / rotation component.
    pub c: f64,
    /// y scale / rotation component.
    pub d: f64,
    /// x translation.
    pub tx: f64,
    /// y translation.
    pub ty: f64,
}

impl Default for Matrix {
    fn default() -> Self {
        Matrix::IDENTITY
    }
}

/// Half the side of Flash's gradient square: gradients are defined on −819.2..819.2.
pub const GRADIENT_HALF_SIZE: f64 = 819.2;

impl Matrix {
    /// The identity transform.
    pub const IDENTITY: Matrix = Matrix { a: 1.0, b: 0.0, c: 0.0, d: 1.0, tx: 0.0, ty: 0.0 };

    /// A matrix from its six components.
    pub const fn new(a: f64, b: f64, c: f64, d: f64, tx: f64, ty: f64) -> Self {
        Matrix { a, b, c, d, tx, ty }
    }

    /// A pure translation.
    pub const fn translation(tx: f64, ty: f64) -> Self {
        Matrix::new(1.0, 0.0, 0.0, 1.0, tx, ty)
    }

    /// A pure rotation by `angle` radians (clockwise on screen, where y points down).
    pub fn rotation(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Matrix::new(c, s, -s, c, 0.0, 0.0)
    }

    /// A pure scale.
    pub const fn scaling(sx: f64, sy: f64) -> Self {
        Matrix::new(sx, 0.0, 0.0, sy, 0.0, 0.0)
    }

    /// Resets to the identity (Flash `identity()`).
    pub fn identity(&mut self) {
        *self = Matrix::IDENTITY;
    }

    /// Moves the result of the transform by (dx, dy).
    pub fn translate(&mut self, dx: f64, dy: f64) {
        self.tx += dx;
        self.ty += dy;
    }

    /// Scales the result of the transform, translation included.
    pub fn scale(&mut self, sx: f64, sy: f64) {
        self.a *= sx;
        self.b *= sy;
        self.c *= sx;
        self.d *= sy;
        self.tx *= sx;
        self.ty *= sy;
    }

    /// Rotates the result of the transform by `angle` radians about the origin.
    pub fn rotate(&mut self, angle: f64) {
        self.concat(&Matrix::rotation(angle));
    }

    /// Appends `m`: the result first applies `self`, then `m` (Flash `concat`).
    pub fn concat(&mut self, m: &Matrix) {
        *self = self.then(m);
    }

    /// The transform that applies `self` and then `m`, leaving both unchanged.
    #[must_use]
    #[inline]
    pub fn then(&self, m: &Matrix) -> Matrix {
        Matrix {
            a: self.a * m.a + self.b * m.c,
            b: self.a * m.b + self.b * m.d,
            c: self.c * m.a + self.d * m.c,
            d: self.c * m.b + self.d * m.d,
            tx: self.tx * m.a + self.ty * m.c + m.tx,
            ty: self.tx * m.b + self.ty * m.d + m.ty,
        }
    }

    /// The determinant `a·d − b·c`.
    pub fn determinant(&self) -> f64 {
        self.a * self.d - self.b * self.c
    }

    /// The inverse transform, or `None` when the determinant is zero or not finite.
    pub fn inverse(&self) -> Option<Matrix> {
        let det = self.determinant();
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inv = Matrix {
            a: self.d / det,
            b: -self.b / det,
            c: -self.c / det,
            d: self.a / det,
            tx: (self.c * self.ty - self.d * self.tx) / det,
            ty: (self.b * self.tx - self.a * self.ty) / det,
        };
        let finite = [inv.a, inv.b, inv.c, inv.d, inv.tx, inv.ty].iter().all(|v| v.is_finite());
        finite.then_some(inv)
    }

    /// Inverts in place (Flash `invert()`).
    ///
    /// # Errors
    /// [`MatrixError::NotInvertible`] when the matrix collapses space (determinant zero) or holds
    /// non-finite numbers; `self` is then left unchanged, so no NaN leaks out.
    pub fn invert(&mut self) -> Result<(), MatrixError> {
        *self = self.inverse().ok_or(MatrixError::NotInvertible)?;
        Ok(())
    }

    /// Applies the whole transform to a point.
    #[inline]
    pub fn transform_point(&self, p: Point) -> Point {
        Point::new(self.a * p.x + self.c * p.y + self.tx, self.b * p.x + self.d * p.y + self.ty)
    }

    /// Applies only the linear part (no translation), for vectors.
    #[inline]
    pub fn delta_transform_point(&self, p: Point) -> Point {
        Point::new(self.a * p.x + self.c * p.y, self.b * p.x + self.d * p.y)
    }

    /// Sets scale, rotation (radians) and translation at once, with Flash's formulas:
    /// `a = cos·sx, b = sin·sy, c = −sin·sx, d = cos·sy`.
    ///
    /// Flash pairs `b` with `sy` and `c` with `sx`, so a rotated box with `sx ≠ sy` is skewed;
    /// this is reproduced on purpose, since gradients drawn by Flash show it.
    pub fn create_box(&mut self, sx: f64, sy: f64, rotation: f64, tx: f64, ty: f64) {
        let (s, c) = rotation.sin_cos();
        *self = Matrix::new(c * sx, s * sy, -s * sx, c * sy, tx, ty);
    }

    /// Sets the matrix that maps Flash's gradient square (−819.2..819.2) onto a box of
    /// `width × height` with top-left (x, y), rotated by `rotation` radians about its centre.
    /// Equal to `create_box(w/1638.4, h/1638.4, rotation, x + w/2, y + h/2)`.
    pub fn create_gradient_box(&mut self, width: f64, height: f64, rotation: f64, x: f64, y: f64) {
        let side = 2.0 * GRADIENT_HALF_SIZE;
        self.create_box(width / side, height / side, rotation, x + width / 2.0, y + height / 2.0);
    }

    /// A new gradient-box matrix; see [`create_gradient_box`](Self::create_gradient_box).
    pub fn gradient_box(width: f64, height: f64, rotation: f64, x: f64, y: f64) -> Matrix {
        let mut m = Matrix::IDENTITY;
        m.create_gradient_box(width, height, rotation, x, y);
        m
    }

    /// Whether all six components are finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        [self.a, self.b, self.c, self.d, self.tx, self.ty].iter().all(|v| v.is_finite())
    }
}

impl std::ops::Mul for Matrix {
    type Output = Matrix;
    /// `p * q` applies `q` first, then `p`, as in linear algebra (`p * q == q.then(&p)`).
    fn mul(self, q: Matrix) -> Matrix {
        q.then(&self)
    }
}

impl From<glam::DAffine2> for Matrix {
    fn from(m: glam::DAffine2) -> Self {
        Matrix::new(
            m.matrix2.x_axis.x,
            m.matrix2.x_axis.y,
            m.matrix2.y_axis.x,
            m.matrix2.y_axis.y,
            m.translation.x,
            m.translation.y,
        )
    }
}

impl From<Matrix> for glam::DAffine2 {
    fn from(m: Matrix) -> Self {
        glam::DAffine2::from_cols(
            glam::DVec2::new(m.a, m.b),
            glam::DVec2::new(m.c, m.d),
            glam::DVec2::new(m.tx, m.ty),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::PI;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn gradient_box_book_values() {
        // Chapter 4: createGradientBox(100, 100, 0, 0, 0).
        let m = Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0);
        assert_eq!(m.a, 0.06103515625);
        assert_eq!(m.d, 0.06103515625);
        assert_eq!((m.b, m.c, m.tx, m.ty), (0.0, 0.0, 50.0, 50.0));
        // The gradient square's left edge lands on the box's left edge.
        let left = m.transform_point(Point::new(-GRADIENT_HALF_SIZE, 0.0));
        assert!(close(left.x, 0.0) && close(left.y, 50.0));
        // Chapter 4's fix: the gradient box moved to (100, 100).
        let moved = Matrix::gradient_box(100.0, 100.0, 0.0, 100.0, 100.0);
        assert_eq!((moved.tx, moved.ty), (150.0, 150.0));
    }

    #[test]
    fn create_box_pairs_b_with_sy_like_flash() {
        let mut m = Matrix::IDENTITY;
        m.create_box(2.0, 3.0, PI / 2.0, 5.0, 6.0);
        assert!(close(m.a, 0.0) && close(m.b, 3.0) && close(m.c, -2.0) && close(m.d, 0.0));
        assert_eq!((m.tx, m.ty), (5.0, 6.0));
    }

    #[test]
    fn in_place_ops_apply_after_current() {
        let mut m = Matrix::translation(10.0, 0.0);
        m.scale(2.0, 3.0);
        assert_eq!(m, Matrix::new(2.0, 0.0, 0.0, 3.0, 20.0, 0.0));
        let mut r = Matrix::translation(10.0, 0.0);
        r.rotate(PI / 2.0);
        let p = r.transform_point(Point::ZERO);
        assert!(close(p.x, 0.0) && close(p.y, 10.0));
        let d = r.delta_transform_point(Point::new(1.0, 0.0));
        assert!(close(d.x, 0.0) && close(d.y, 1.0));
        let mut c = Matrix::scaling(2.0, 2.0);
        c.concat(&Matrix::translation(1.0, 1.0));
        assert_eq!(c.transform_point(Point::new(1.0, 1.0)), Point::new(3.0, 3.0));
        assert_eq!(Matrix::translation(1.0, 1.0) * Matrix::scaling(2.0, 2.0), c);
        c.translate(-3.0, -3.0);
        assert_eq!(c.transform_point(Point::new(1.0, 1.0)), Point::ZERO);
        c.identity();
        assert_eq!(c, Matrix::default());
    }

    #[test]
    fn singular_and_non_finite_matrices_do_not_invert() {
        let mut m = Matrix::new(1.0, 2.0, 2.0, 4.0, 3.0, 3.0);
        assert_eq!(m.invert(), Err(MatrixError::NotInvertible));
        assert_eq!(m, Matrix::new(1.0, 2.0, 2.0, 4.0, 3.0, 3.0));
        assert!(Matrix::scaling(0.0, 1.0).inverse().is_none());
        assert!(Matrix::new(f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0).inverse().is_none());
        assert!(Matrix::new(1e300, 0.0, 0.0, 1e300, 0.0, 0.0).inverse().is_none());
        assert!(!MatrixError::NotInvertible.to_string().is_empty());
    }

    #[test]
    fn glam_round_trip() {
        let m = Matrix::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        let g: glam::DAffine2 = m.into();
        let p = glam::DVec2::new(7.0, -2.0);
        assert_eq!(Point::from(g.transform_point2(p)), m.transform_point(p.into()));
        assert_eq!(Matrix::from(g), m);
    }

    fn matrix() -> impl Strategy<Value = Matrix> {
        (0.2..5.0f64, -PI..PI, 0.2..5.0f64, -2.0..2.0f64, -100.0..100.0f64, -100.0..100.0f64)
            .prop_map(|(sx, r, sy, skew, tx, ty)| {
                let mut m = Matrix::new(1.0, 0.0, skew, 1.0, 0.0, 0.0);
                m.scale(sx, sy);
                m.rotate(r);
                m.translate(tx, ty);
                m
            })
    }

    proptest! {
        #[test]
        fn invert_round_trips(m in matrix(), x in -100.0..100.0f64, y in -100.0..100.0f64) {
            let inv = m.inverse().unwrap();
            let p = Point::new(x, y);
            let back = inv.transform_point(m.transform_point(p));
            prop_assert!((back.x - x).abs() < 1e-6 && (back.y - y).abs() < 1e-6);
            let id = m.then(&inv);
            prop_assert!(close(id.a, 1.0) && close(id.b, 0.0) && close(id.c, 0.0) && close(id.d, 1.0));
            prop_assert!(id.tx.abs() < 1e-6 && id.ty.abs() < 1e-6);
        }

        #[test]
        fn concat_is_composition(m in matrix(), n in matrix(), x in -100.0..100.0f64, y in -100.0..100.0f64) {
            let p = Point::new(x, y);
            let a = m.then(&n).transform_point(p);
            let b = n.transform_point(m.transform_point(p));
            prop_assert!((a.x - b.x).abs() < 1e-6 && (a.y - b.y).abs() < 1e-6);
        }
    }
}
