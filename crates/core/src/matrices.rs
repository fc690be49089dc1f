//! Matrices (chapter 18): matrix addition and multiplication, 3 × 3 rotation and scale
//! matrices in the book's row-vector convention, and 2D scale, rotation and skew as
//! [`geom::Matrix`](crate::geom::Matrix) transforms.
//!
//! The book multiplies a point as a **row** vector on the left: `[x y z] · M`. So a product
//! `A * B` applied to a point rotates by `A` first, then by `B`. The 2D affine matrix is the
//! one from [`geom`](crate::geom), whose `x' = a·x + c·y + tx`, `y' = b·x + d·y + ty` is the same
//! row-vector product `[x y 1] · [[a b 0] [c d 0] [tx ty 1]]`.

use crate::geom::{Matrix, Point};
use crate::kinematics::normalize_degrees;
use crate::three::Vec3;
use std::fmt;
use std::ops::{Add, Mul};

/// A 3 × 3 matrix stored as rows, like the book's arrays of arrays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mat3 {
    /// `rows[r][c]`, zero-based.
    pub rows: [[f64; 3]; 3],
}

impl Default for Mat3 {
    fn default() -> Self {
        Mat3::IDENTITY
    }
}

impl Mat3 {
    /// The identity.
    pub const IDENTITY: Mat3 = Mat3 { rows: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] };

    /// A matrix from its rows.
    pub const fn new(rows: [[f64; 3]; 3]) -> Mat3 {
        Mat3 { rows }
    }

    /// Rotation about x by `angle` radians: `[[1,0,0],[0,cos,sin],[0,−sin,cos]]`, which gives
    /// the book's `y' = cos·y − sin·z`, `z' = cos·z + sin·y`.
    pub fn rotation_x(angle: f64) -> Mat3 {
        let (s, c) = angle.sin_cos();
        Mat3::new([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])
    }

    /// Rotation about y: `[[cos,0,sin],[0,1,0],[−sin,0,cos]]`.
    pub fn rotation_y(angle: f64) -> Mat3 {
        let (s, c) = angle.sin_cos();
        Mat3::new([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    }

    /// Rotation about z: `[[cos,sin,0],[−sin,cos,0],[0,0,1]]` (clockwise on a y-down screen).
    pub fn rotation_z(angle: f64) -> Mat3 {
        let (s, c) = angle.sin_cos();
        Mat3::new([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Scaling: `diag(sx, sy, sz)`.
    pub const fn scaling(sx: f64, sy: f64, sz: f64) -> Mat3 {
        Mat3::new([[sx, 0.0, 0.0], [0.0, sy, 0.0], [0.0, 0.0, sz]])
    }

    /// The book's one-based cell reference `M(row, col)`; `None` outside 1..=3.
    pub fn cell(&self, row: usize, col: usize) -> Option<f64> {
        let r = self.rows.get(row.checked_sub(1)?)?;
        r.get(col.checked_sub(1)?).copied()
    }

    /// Rows and columns swapped.
    #[must_use]
    pub fn transpose(&self) -> Mat3 {
        let m = &self.rows;
        Mat3::new([
            [m[0][0], m[1][0], m[2][0]],
            [m[0][1], m[1][1], m[2][1]],
            [m[0][2], m[1][2], m[2][2]],
        ])
    }

    /// The row vector `v` times this matrix (the book's `matrixMultiply`).
    pub fn transform(&self, v: Vec3) -> Vec3 {
        let [x, y, z] = row_times([v.x, v.y, v.z], self);
        Vec3::new(x, y, z)
    }
}

impl Add for Mat3 {
    type Output = Mat3;
    /// Cell by cell.
    fn add(self, o: Mat3) -> Mat3 {
        let mut r = self;
        for (row, orow) in r.rows.iter_mut().zip(o.rows) {
            for (v, ov) in row.iter_mut().zip(orow) {
                *v += ov;
            }
        }
        r
    }
}

impl Mul for Mat3 {
    type Output = Mat3;
    /// The usual row-by-column product; applied to a row vector, `self` acts first.
    fn mul(self, o: Mat3) -> Mat3 {
        let mut r = [[0.0; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = (0..3).map(|k| self.rows[i][k] * o.rows[k][j]).sum();
            }
        }
        Mat3::new(r)
    }
}

impl Mul<Mat3> for Vec3 {
    type Output = Vec3;
    /// `[x y z] · M`.
    fn mul(self, m: Mat3) -> Vec3 {
        m.transform(self)
    }
}

/// The book's `matrixMultiply`: a 1 × 3 row times a 3 × 3 matrix,
/// `result[j] = v[0]·m[0][j] + v[1]·m[1][j] + v[2]·m[2][j]`.
pub fn row_times(v: [f64; 3], m: &Mat3) -> [f64; 3] {
    let r = &m.rows;
    [
        v[0] * r[0][0] + v[1] * r[1][0] + v[2] * r[2][0],
        v[0] * r[0][1] + v[1] * r[1][1] + v[2] * r[2][1],
        v[0] * r[0][2] + v[1] * r[1][2] + v[2] * r[2][2],
    ]
}

/// Translation by matrix addition: `[x y z] + [dx dy dz]`.
pub fn add_rows(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// Chapter 18's `RotateXY`: rotation about x as a matrix product. Equal to
/// [`three::rotate_x`](crate::three::rotate_x).
pub fn rotate_x(p: Vec3, angle: f64) -> Vec3 {
    p * Mat3::rotation_x(angle)
}

/// Rotation about y as a matrix product.
pub fn rotate_y(p: Vec3, angle: f64) -> Vec3 {
    p * Mat3::rotation_y(angle)
}

/// Rotation about z as a matrix product (the book's exercise).
pub fn rotate_z(p: Vec3, angle: f64) -> Vec3 {
    p * Mat3::rotation_z(angle)
}

/// Why two matrices could not be combined, or a matrix built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum MatrixShapeError {
    /// Rows of different lengths.
    Ragged {
        /// The first row that differs.
        row: usize,
        /// Length of row 0.
        expected: usize,
        /// Length of that row.
        got: usize,
    },
    /// Addition needs equal shapes.
    AddMismatch {
        /// Left operand (rows, columns).
        left: (usize, usize),
        /// Right operand (rows, columns).
        right: (usize, usize),
    },
    /// The result would have more cells than `usize` can count.
    TooLarge,
    /// Multiplication needs the left's columns to equal the right's rows.
    MulMismatch {
        /// Columns of the left operand.
        left_cols: usize,
        /// Rows of the right operand.
        right_rows: usize,
    },
}

impl fmt::Display for MatrixShapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MatrixShapeError::Ragged { row, expected, got } => {
                write!(f, "row {row} has {got} values but row 0 has {expected}")
            }
            MatrixShapeError::AddMismatch { left, right } => write!(
                f,
                "cannot add a {}×{} matrix to a {}×{} matrix",
                left.0, left.1, right.0, right.1
            ),
            MatrixShapeError::TooLarge => write!(f, "the result has too many cells"),
            MatrixShapeError::MulMismatch { left_cols, right_rows } => write!(
                f,
                "cannot multiply: the left matrix has {left_cols} columns, the right {right_rows} rows"
            ),
        }
    }
}

impl std::error::Error for MatrixShapeError {}

/// A matrix of any size, row-major: the general version of the book's array matrices.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DMatrix {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl DMatrix {
    /// A `rows × cols` matrix of zeros, or `None` when `rows · cols` overflows `usize`.
    pub fn zeros(rows: usize, cols: usize) -> Option<DMatrix> {
        Some(DMatrix { rows, cols, data: vec![0.0; rows.checked_mul(cols)?] })
    }

    /// A matrix from its rows; no rows gives the 0 × 0 matrix.
    ///
    /// # Errors
    /// [`MatrixShapeError::Ragged`] when the rows differ in length.
    pub fn from_rows<R: AsRef<[f64]>>(rows: &[R]) -> Result<DMatrix, MatrixShapeError> {
        let cols = rows.first().map_or(0, |r| r.as_ref().len());
        let mut data = Vec::with_capacity(rows.len() * cols);
        for (i, r) in rows.iter().enumerate() {
            let r = r.as_ref();
            if r.len() != cols {
                return Err(MatrixShapeError::Ragged { row: i, expected: cols, got: r.len() });
            }
            data.extend_from_slice(r);
        }
        Ok(DMatrix { rows: rows.len(), cols, data })
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// The value at zero-based (row, col), or `None` outside the matrix.
    pub fn get(&self, row: usize, col: usize) -> Option<f64> {
        (row < self.rows && col < self.cols).then(|| self.data[row * self.cols + col])
    }

    /// The book's one-based cell reference `M(row, col)`.
    pub fn cell(&self, row: usize, col: usize) -> Option<f64> {
        self.get(row.checked_sub(1)?, col.checked_sub(1)?)
    }

    /// One zero-based row.
    pub fn row(&self, row: usize) -> Option<&[f64]> {
        (row < self.rows).then(|| &self.data[row * self.cols..(row + 1) * self.cols])
    }

    /// Cell-by-cell sum.
    ///
    /// # Errors
    /// [`MatrixShapeError::AddMismatch`] when the shapes differ.
    pub fn add(&self, o: &DMatrix) -> Result<DMatrix, MatrixShapeError> {
        if (self.rows, self.cols) != (o.rows, o.cols) {
            return Err(MatrixShapeError::AddMismatch {
                left: (self.rows, self.cols),
                right: (o.rows, o.cols),
            });
        }
        let data = self.data.iter().zip(&o.data).map(|(a, b)| a + b).collect();
        Ok(DMatrix { rows: self.rows, cols: self.cols, data })
    }

    /// The product `self · o`: each result cell is a row of `self` dotted with a column of `o`.
    ///
    /// # Errors
    /// [`MatrixShapeError::MulMismatch`] unless `self.cols() == o.rows()`;
    /// [`MatrixShapeError::TooLarge`] when the result's cell count overflows `usize`.
    pub fn mul(&self, o: &DMatrix) -> Result<DMatrix, MatrixShapeError> {
        if self.cols != o.rows {
            return Err(MatrixShapeError::MulMismatch { left_cols: self.cols, right_rows: o.rows });
        }
        let mut r = DMatrix::zeros(self.rows, o.cols).ok_or(MatrixShapeError::TooLarge)?;
        for i in 0..self.rows {
            for j in 0..o.cols {
                r.data[i * o.cols + j] = (0..self.cols)
                    .map(|k| self.data[i * self.cols + k] * o.data[k * o.cols + j])
                    .sum();
            }
        }
        Ok(r)
    }
}

impl From<Mat3> for DMatrix {
    fn from(m: Mat3) -> DMatrix {
        DMatrix { rows: 3, cols: 3, data: m.rows.iter().flatten().copied().collect() }
    }
}

/// A horizontal skew: `Matrix(1, 0, k, 1, 0, 0)`, so `x' = x + k·y` (`SkewX`).
pub const fn skew_x(k: f64) -> Matrix {
    Matrix::new(1.0, 0.0, k, 1.0, 0.0, 0.0)
}

/// A vertical skew: `Matrix(1, k, 0, 1, 0, 0)`, so `y' = y + k·x`.
pub const fn skew_y(k: f64) -> Matrix {
    Matrix::new(1.0, k, 0.0, 1.0, 0.0, 0.0)
}

/// Both skews at once (`SkewXY`): `Matrix(1, ky, kx, 1, 0, 0)`.
pub const fn skew(kx: f64, ky: f64) -> Matrix {
    Matrix::new(1.0, ky, kx, 1.0, 0.0, 0.0)
}

/// `m` with its translation set to (tx, ty), as the demos place a matrix at the stage centre.
pub const fn placed(m: Matrix, tx: f64, ty: f64) -> Matrix {
    Matrix::new(m.a, m.b, m.c, m.d, tx, ty)
}

/// Coordinate rotation (chapter 10) done with a rotation matrix:
/// `x' = cos·x − sin·y`, `y' = cos·y + sin·x`.
pub fn rotate_coordinates(p: Point, angle: f64) -> Point {
    Matrix::rotation(angle).transform_point(p)
}

/// The reverse coordinate rotation: `x' = cos·x + sin·y`, `y' = cos·y − sin·x`.
pub fn unrotate_coordinates(p: Point, angle: f64) -> Point {
    Matrix::rotation(-angle).transform_point(p)
}

/// What assigning a matrix to `transform.matrix` makes a display object read back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decomposed {
    /// `tx`.
    pub x: f64,
    /// `ty`.
    pub y: f64,
    /// `atan2(b, a)` in degrees, in (−180, 180].
    pub rotation: f64,
    /// `sqrt(a² + b²)`.
    pub scale_x: f64,
    /// `sqrt(c² + d²)`.
    pub scale_y: f64,
}

/// Flash's reading of a matrix as x, y, rotation and scale. Skew has no property of its own,
/// so it is not recoverable from the result.
pub fn decompose(m: &Matrix) -> Decomposed {
    Decomposed {
        x: m.tx,
        y: m.ty,
        rotation: normalize_degrees(m.b.atan2(m.a).to_degrees()),
        scale_x: m.a.hypot(m.b),
        scale_y: m.c.hypot(m.d),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::three;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, SQRT_2};

    fn near(p: Point, x: f64, y: f64, tol: f64) -> bool {
        (p.x - x).abs() < tol && (p.y - y).abs() < tol
    }

    fn near3(a: Vec3, b: Vec3, tol: f64) -> bool {
        (a - b).length() < tol
    }

    #[test]
    fn flash_matrix_mapping() {
        // 2D mapping.
        let t = placed(Matrix::IDENTITY, 275.0, 200.0);
        assert_eq!(t.transform_point(Point::new(-50.0, -50.0)), Point::new(225.0, 150.0));
        let r = Matrix::new(0.0, 1.0, -1.0, 0.0, 0.0, 0.0);
        assert_eq!(r.transform_point(Point::new(1.0, 0.0)), Point::new(0.0, 1.0));
        let q = Matrix::rotation(FRAC_PI_2).transform_point(Point::new(1.0, 0.0));
        assert!(near(q, 0.0, 1.0, 1e-15));
    }

    #[test]
    fn matrix_rotate_frame_1() {
        // MatrixRotate: angle 0.05 at the centre of 550×400.
        let m = placed(Matrix::rotation(0.05), 275.0, 200.0);
        assert!(near(m.transform_point(Point::new(50.0, 50.0)), 322.4385546, 252.4364715, 1e-7));
        let d = decompose(&m);
        assert_eq!((d.x, d.y), (275.0, 200.0));
        assert!((d.rotation - 0.05f64.to_degrees()).abs() < 1e-12);
        assert!((d.scale_x - 1.0).abs() < 1e-15 && (d.scale_y - 1.0).abs() < 1e-15);
        let d = decompose(&Matrix::rotation(3.0 * PI / 2.0));
        assert!((d.rotation + 90.0).abs() < 1e-9, "normalised: {}", d.rotation);
    }

    #[test]
    fn skews() {
        // SkewX: skewX = 1.
        let m = placed(skew_x(1.0), 275.0, 200.0);
        let cases = [
            ((50.0, 50.0), (375.0, 250.0)),
            ((-50.0, -50.0), (175.0, 150.0)),
            ((50.0, -50.0), (275.0, 150.0)),
            ((-50.0, 50.0), (275.0, 250.0)),
        ];
        for ((x, y), (ex, ey)) in cases {
            assert_eq!(m.transform_point(Point::new(x, y)), Point::new(ex, ey));
        }
        assert_eq!(placed(skew_x(0.0), 275.0, 200.0), Matrix::translation(275.0, 200.0));
        // SkewXY with mouse offset (+100, +50).
        let m = placed(skew(1.0, 0.5), 275.0, 200.0);
        assert_eq!(m, Matrix::new(1.0, 0.5, 1.0, 1.0, 275.0, 200.0));
        assert_eq!(m.transform_point(Point::new(50.0, 50.0)), Point::new(375.0, 275.0));
        assert_eq!(m.transform_point(Point::new(50.0, -50.0)), Point::new(275.0, 175.0));
        assert_eq!(m.transform_point(Point::new(-50.0, 50.0)), Point::new(275.0, 225.0));
        assert_eq!(skew_y(0.5).transform_point(Point::new(2.0, 0.0)), Point::new(2.0, 1.0));
    }

    #[test]
    fn flash_methods() {
        // methods, on geom::Matrix.
        let mut m = Matrix::IDENTITY;
        m.create_box(2.0, 3.0, FRAC_PI_4, 10.0, 20.0);
        // 1.4142136, 2.1213203, −1.4142136, 2.1213203.
        let want = [SQRT_2, 1.5 * SQRT_2, -SQRT_2, 1.5 * SQRT_2];
        for (got, w) in [m.a, m.b, m.c, m.d].into_iter().zip(want) {
            assert!((got - w).abs() < 1e-7);
        }
        assert_eq!((m.tx, m.ty), (10.0, 20.0));
        let mut m = Matrix::IDENTITY;
        m.translate(10.0, 0.0);
        m.scale(2.0, 2.0);
        assert_eq!(m.tx, 20.0);
        let mut m = Matrix::translation(10.0, 0.0);
        m.rotate(FRAC_PI_2);
        assert!(m.tx.abs() < 1e-12 && (m.ty - 10.0).abs() < 1e-12);
        let mut m = Matrix::new(2.0, 0.0, 0.0, 2.0, 10.0, 0.0);
        m.invert().unwrap();
        assert_eq!(m, Matrix::new(0.5, 0.0, 0.0, 0.5, -5.0, 0.0));
        let m = Matrix::new(1.0, 0.0, 0.0, 1.0, 99.0, 99.0);
        assert_eq!(m.delta_transform_point(Point::new(3.0, 4.0)), Point::new(3.0, 4.0));
    }

    #[test]
    fn row_vector_3d() {
        // 3D, 90°.
        let q = FRAC_PI_2;
        assert!(near3(
            Vec3::new(1.0, 0.0, 0.0) * Mat3::rotation_z(q),
            Vec3::new(0.0, 1.0, 0.0),
            1e-15
        ));
        assert!(near3(
            Vec3::new(0.0, 1.0, 0.0) * Mat3::rotation_x(q),
            Vec3::new(0.0, 0.0, 1.0),
            1e-15
        ));
        assert!(near3(
            Vec3::new(1.0, 0.0, 0.0) * Mat3::rotation_y(q),
            Vec3::new(0.0, 0.0, 1.0),
            1e-15
        ));
        let (w, h, d) = (3.0, 5.0, 7.0);
        assert_eq!(
            row_times([w, h, d], &Mat3::scaling(2.0, 3.0, 4.0)),
            [2.0 * w, 3.0 * h, 4.0 * d]
        );
    }

    #[test]
    fn sequential_assignment_bug() {
        // rotating (0,1,0) about x by 90° must give (0,0,1).
        let p = rotate_x(Vec3::new(0.0, 1.0, 0.0), FRAC_PI_2);
        assert!(near3(p, Vec3::new(0.0, 0.0, 1.0), 1e-15));
        // The book's "translates roughly to" snippet reuses the new y and loses the point.
        let (s, c) = FRAC_PI_2.sin_cos();
        let (mut y, mut z) = (1.0f64, 0.0f64);
        y = c * y - s * z;
        z = c * z + s * y;
        assert!(y.abs() < 1e-15 && z.abs() < 1e-15, "naive gives (0, 0, 0)");
    }

    #[test]
    fn addition_cells_and_products() {
        // helpers.
        assert_eq!(add_rows([100.0, 50.0, 75.0], [-10.0, 20.0, -35.0]), [90.0, 70.0, 40.0]);
        let m = Mat3::new([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
        assert_eq!(m.cell(2, 3), Some(6.0));
        assert_eq!((m.cell(0, 1), m.cell(4, 1), m.cell(1, 4)), (None, None, None));
        // [u v w] · M = [ua + vd + wg, ub + ve + wh, uc + vf + wi].
        let (u, v, w) = (2.0, -1.0, 0.5);
        assert_eq!(
            row_times([u, v, w], &m),
            [u + 4.0 * v + 7.0 * w, 2.0 * u + 5.0 * v + 8.0 * w, 3.0 * u + 6.0 * v + 9.0 * w]
        );
        assert_eq!(row_times([1.0, 2.0, 3.0], &Mat3::IDENTITY), [1.0, 2.0, 3.0]);
        assert_eq!((m + m).cell(3, 3), Some(18.0));
        assert_eq!(m * Mat3::IDENTITY, m);
        assert_eq!(m.transpose().cell(3, 2), Some(6.0));
        assert_eq!((m * m).rows[0], [30.0, 36.0, 42.0]);
        // Composition: v·(A·B) = (v·A)·B.
        let (a, b) = (Mat3::rotation_x(0.3), Mat3::rotation_y(-1.1));
        let p = Vec3::new(1.0, 2.0, 3.0);
        assert!(near3(p * (a * b), (p * a) * b, 1e-12));
        assert_eq!(Mat3::default(), Mat3::IDENTITY);
    }

    #[test]
    fn dynamic_matrices() {
        // Two rows times 3×3 gives two rows of three (the book's "3X2").
        let a = DMatrix::from_rows(&[[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]).unwrap();
        let m: DMatrix = Mat3::new([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]).into();
        let p = a.mul(&m).unwrap();
        assert_eq!((p.rows(), p.cols()), (2, 3));
        assert_eq!(p.row(0), Some(&[30.0, 36.0, 42.0][..]));
        assert_eq!(p.row(1), Some(&[66.0, 81.0, 96.0][..]));
        assert_eq!(p.row(2), None);
        assert_eq!(m.cell(2, 3), Some(6.0));
        assert_eq!(m.get(3, 0), None);
        assert_eq!(a.add(&a).unwrap().get(1, 2), Some(12.0));
        // Bad shapes are errors.
        let e = a.mul(&a).unwrap_err();
        assert_eq!(e, MatrixShapeError::MulMismatch { left_cols: 3, right_rows: 2 });
        assert!(e.to_string().contains("3 columns"));
        let e = a.add(&m).unwrap_err();
        assert_eq!(e, MatrixShapeError::AddMismatch { left: (2, 3), right: (3, 3) });
        assert!(e.to_string().contains("2×3"));
        let e = DMatrix::from_rows(&[vec![1.0, 2.0], vec![3.0]]).unwrap_err();
        assert_eq!(e, MatrixShapeError::Ragged { row: 1, expected: 2, got: 1 });
        assert!(!e.to_string().is_empty());
        let empty = DMatrix::from_rows::<[f64; 0]>(&[]).unwrap();
        assert_eq!((empty.rows(), empty.cols()), (0, 0));
        assert_eq!(empty.mul(&DMatrix::zeros(0, 4).unwrap()).unwrap().cols(), 4);
        assert_eq!(DMatrix::zeros(usize::MAX, 2), None);
        assert!(!MatrixShapeError::TooLarge.to_string().is_empty());
        assert_eq!(DMatrix::default(), empty);
    }

    #[test]
    fn coordinate_rotation() {
        let p = Point::new(3.0, 4.0);
        let r = rotate_coordinates(p, 0.7);
        let (s, c) = 0.7f64.sin_cos();
        assert!(near(r, c * 3.0 - s * 4.0, c * 4.0 + s * 3.0, 1e-12));
        assert!(near(unrotate_coordinates(r, 0.7), 3.0, 4.0, 1e-12));
    }

    fn v() -> impl Strategy<Value = Vec3> {
        (-1e3..1e3f64, -1e3..1e3f64, -1e3..1e3f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    proptest! {
        #[test]
        fn matrix_rotation_equals_chapter_15(p in v(), a in -10.0..10.0f64) {
            // property, 1e-12 relative to the point's size.
            let tol = 1e-12 * (1.0 + p.length());
            prop_assert!(near3(rotate_x(p, a), three::rotate_x(p, a), tol));
            prop_assert!(near3(rotate_y(p, a), three::rotate_y(p, a), tol));
            prop_assert!(near3(rotate_z(p, a), three::rotate_z(p, a), tol));
        }

        #[test]
        fn coordinate_rotation_round_trips(x in -1e3..1e3f64, y in -1e3..1e3f64, a in -10.0..10.0f64) {
            let back = unrotate_coordinates(rotate_coordinates(Point::new(x, y), a), a);
            prop_assert!(near(back, x, y, 1e-9));
        }
    }
}
