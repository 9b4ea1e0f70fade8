//! Fixed-size dense linear algebra: Cholesky for the `NV × NV` system and the smaller symmetric
//! positive-definite systems of the controller and the IK (any size `N`, no allocation).

use super::tree::NV;

/// A generalised vector.
pub type Vector = [f64; NV];
/// A generalised square matrix, row-major.
pub type Mat = [[f64; NV]; NV];

/// Solves `a·x = b` for symmetric positive-definite `a` by Cholesky factorisation, in place: `a` is
/// overwritten by its factor and `b` by the solution. Returns false if `a` is not positive definite.
pub fn cholesky_solve<const N: usize>(a: &mut [[f64; N]; N], b: &mut [f64; N]) -> bool {
    if !cholesky_factor(a) {
        return false;
    }
    cholesky_substitute(a, b);
    true
}

/// Overwrites the lower triangle of symmetric `a` with its Cholesky factor `L` (`a = L·Lᵀ`). Returns
/// false if `a` is not positive definite.
pub fn cholesky_factor<const N: usize>(a: &mut [[f64; N]; N]) -> bool {
    for j in 0..N {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        a[j][j] = d;
        for i in j + 1..N {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s / d;
        }
    }
    true
}

/// Solves `L·Lᵀ·x = b` in place, `L` the factor [`cholesky_factor`] left in `l`'s lower triangle.
pub fn cholesky_substitute<const N: usize>(l: &[[f64; N]; N], b: &mut [f64; N]) {
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s / l[i][i];
    }
    for i in (0..N).rev() {
        let mut s = b[i];
        for k in i + 1..N {
            s -= l[k][i] * b[k];
        }
        b[i] = s / l[i][i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_known_spd_system() {
        // a = Lᵀ·L + I with a known solution x.
        let mut a = [[0.0; NV]; NV];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = 1.0 / (1.0 + (i as f64 - j as f64).abs())
                    + if i == j { NV as f64 } else { 0.0 };
            }
        }
        let x: Vector = std::array::from_fn(|i| (i as f64 * 0.7).sin());
        let mut b = [0.0; NV];
        for i in 0..NV {
            b[i] = (0..NV).map(|j| a[i][j] * x[j]).sum();
        }
        let mut f = a;
        assert!(cholesky_solve(&mut f, &mut b));
        for i in 0..NV {
            assert!((b[i] - x[i]).abs() < 1e-12, "x[{i}] = {} vs {}", b[i], x[i]);
        }
    }

    #[test]
    fn rejects_an_indefinite_matrix() {
        let mut a = [[0.0; NV]; NV];
        for (i, row) in a.iter_mut().enumerate() {
            row[i] = if i == 3 { -1.0 } else { 1.0 };
        }
        let mut b = [1.0; NV];
        assert!(!cholesky_solve(&mut a, &mut b));
    }
}
