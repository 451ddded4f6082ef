//! 2×2 complex matrices: the sampled loop's transfer matrices at one point of the unit
//! circle.

use num_complex::Complex64;

/// [[m00, m01], [m10, m11]].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mat2(pub [[Complex64; 2]; 2]);

impl Mat2 {
    pub fn identity() -> Self {
        let (o, z) = (Complex64::new(1.0, 0.0), Complex64::new(0.0, 0.0));
        Mat2([[o, z], [z, o]])
    }

    pub fn mul(&self, o: &Self) -> Self {
        let (a, b) = (self.0, o.0);
        Mat2(std::array::from_fn(|i| {
            std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j])
        }))
    }

    pub fn add(&self, o: &Self) -> Self {
        Mat2(std::array::from_fn(|i| {
            std::array::from_fn(|j| self.0[i][j] + o.0[i][j])
        }))
    }

    pub fn scale(&self, k: Complex64) -> Self {
        Mat2(self.0.map(|r| r.map(|x| x * k)))
    }

    pub fn det(&self) -> Complex64 {
        let m = self.0;
        m[0][0] * m[1][1] - m[0][1] * m[1][0]
    }

    pub fn inv(&self) -> Self {
        let m = self.0;
        let d = self.det();
        Mat2([[m[1][1] / d, -m[0][1] / d], [-m[1][0] / d, m[0][0] / d]])
    }

    /// The larger singular value, from M M^H = [[p, r], [r̄, q]]:
    /// σ² = (p + q + √((p − q)² + 4 |r|²))/2 (no cancellation when σ₁ ≈ σ₂).
    pub fn sigma_max(&self) -> f64 {
        let [[a, b], [c, d]] = self.0;
        let p = a.norm_sqr() + b.norm_sqr();
        let q = c.norm_sqr() + d.norm_sqr();
        let r = a * c.conj() + b * d.conj();
        (0.5 * (p + q + ((p - q).powi(2) + 4.0 * r.norm_sqr()).sqrt())).sqrt()
    }
}
