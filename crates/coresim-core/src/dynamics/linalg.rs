//! Dense linear algebra in fixed-capacity arrays: Cholesky for the `nv × nv` system and the smaller
//! symmetric positive-definite systems of the controller and the IK. Each routine works on the leading
//! `n × n` block of an `N × N` array (`n ≤ N`, the model's size within the capacity): no allocation.

use super::tree::MAX_NV;

/// A generalised vector; the first `Tree::nv()` entries are valid, the rest zero.
pub type Vector = [f64; MAX_NV];
/// A generalised square matrix, row-major; its leading `nv × nv` block is valid, the rest zero.
pub type Mat = [[f64; MAX_NV]; MAX_NV];

/// Solves `a·x = b` for symmetric positive-definite `a` by Cholesky factorisation, in place: `a` is
/// overwritten by its factor and `b` by the solution. Returns false if `a` is not positive definite.
pub fn cholesky_solve<const N: usize>(a: &mut [[f64; N]; N], b: &mut [f64; N], n: usize) -> bool {
    if !cholesky_factor(a, n) {
        return false;
    }
    cholesky_substitute(a, b, n);
    true
}

/// Overwrites the lower triangle of the leading `n × n` block of symmetric `a` with its Cholesky factor
/// `L` (`a = L·Lᵀ`). Returns false if that block is not positive definite.
pub fn cholesky_factor<const N: usize>(a: &mut [[f64; N]; N], n: usize) -> bool {
    for j in 0..n {
        let (row_j, below) = a[j..n].split_first_mut().expect("j < n");
        let (done, diagonal) = row_j.split_at_mut(j);
        let d = done.iter().fold(diagonal[0], |d, x| d - x * x);
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        diagonal[0] = d;
        let done = &*done;
        for row_i in below {
            let s = row_i[..j]
                .iter()
                .zip(done)
                .fold(row_i[j], |s, (x, y)| s - x * y);
            row_i[j] = s / d;
        }
    }
    true
}

/// Solves `L·Lᵀ·x = b` over the leading `n` entries in place, `L` the factor [`cholesky_factor`] left in
/// `l`'s lower triangle.
pub fn cholesky_substitute<const N: usize>(l: &[[f64; N]; N], b: &mut [f64; N], n: usize) {
    for i in 0..n {
        let (done, rest) = b.split_at_mut(i);
        let s = l[i][..i]
            .iter()
            .zip(&*done)
            .fold(rest[0], |s, (x, y)| s - x * y);
        rest[0] = s / l[i][i];
    }
    for i in (0..n).rev() {
        let (head, done) = b.split_at_mut(i + 1);
        let s = l[i + 1..n]
            .iter()
            .zip(&done[..n - i - 1])
            .fold(head[i], |s, (row, y)| s - row[i] * y);
        head[i] = s / l[i][i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A diagonally dominant SPD block of size `n` in a capacity-size array, garbage outside it.
    fn spd(n: usize) -> Mat {
        let mut a = [[f64::NAN; MAX_NV]; MAX_NV];
        for i in 0..n {
            for j in 0..n {
                a[i][j] =
                    1.0 / (1.0 + (i as f64 - j as f64).abs()) + if i == j { n as f64 } else { 0.0 };
            }
        }
        a
    }

    #[test]
    fn solves_a_known_spd_system_of_any_size_within_the_capacity() {
        for n in [1, 3, 14, MAX_NV] {
            let a = spd(n);
            let x: Vector = std::array::from_fn(|i| (i as f64 * 0.7).sin());
            let mut b = [f64::NAN; MAX_NV];
            for i in 0..n {
                b[i] = (0..n).map(|j| a[i][j] * x[j]).sum();
            }
            let mut f = a;
            assert!(cholesky_solve(&mut f, &mut b, n), "n = {n}");
            for i in 0..n {
                assert!(
                    (b[i] - x[i]).abs() < 1e-12,
                    "n = {n}: x[{i}] = {} vs {}",
                    b[i],
                    x[i]
                );
            }
        }
    }

    #[test]
    fn rejects_an_indefinite_matrix() {
        let mut a = spd(8);
        a[3][3] = -1.0;
        let mut b = [1.0; MAX_NV];
        assert!(!cholesky_solve(&mut a, &mut b, 8));
    }
}
