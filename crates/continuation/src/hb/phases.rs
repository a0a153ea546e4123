//! The harmonics `cos k tau`, `sin k tau` of a phase, a series and its
//! derivatives there, and the table of the harmonics on the equidistant phases
//! of one period at which a cycle's extremes are sought.

use std::f64::consts::PI;

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};

/// `(sin k tau, cos k tau)` for `k = 1..=n`, by the angle-addition recurrence from
/// `(sin tau, cos tau) = (s1, c1)`: one `sin_cos` for all harmonics.
pub(super) fn harmonics(s1: f64, c1: f64, n: usize) -> impl Iterator<Item = (f64, f64)> {
    std::iter::successors(Some((s1, c1)), move |&(s, c)| {
        Some((s * c1 + c * s1, c * c1 - s * s1))
    })
    .take(n)
}

/// `d + sum_k (a_k cos k tau + b_k sin k tau)` of one coordinate's block
/// `[d, a_1, b_1, ...]` from the harmonics of `tau`, summed in harmonic order.
pub(super) fn displacement(block: &[f64], harmonics: impl Iterator<Item = (f64, f64)>) -> f64 {
    let mut u = block[0];
    for (ab, (s, c)) in block[1..].chunks_exact(2).zip(harmonics) {
        u += ab[0] * c + ab[1] * s;
    }
    u
}

/// `d + sum_k (a_k cos k tau + b_k sin k tau)` of one coordinate's block and its
/// first two derivatives in `tau`, from the harmonics of `tau`.
pub(super) fn with_derivatives(
    block: &[f64],
    harmonics: impl Iterator<Item = (f64, f64)>,
) -> [f64; 3] {
    let mut d = [block[0], 0.0, 0.0];
    for ((ab, (s, c)), k) in block[1..].chunks_exact(2).zip(harmonics).zip(1..) {
        let k = f64::from(k);
        let (along, across) = (ab[0] * c + ab[1] * s, ab[1] * c - ab[0] * s);
        d[0] += along;
        d[1] += k * across;
        d[2] -= k * k * along;
    }
    d
}

/// The basis `1, cos tau, sin tau, cos 2 tau, ...` up to `harmonics` at each
/// of `phases` (row `j` at the `j`-th, the layout of a block), the harmonics by
/// [`harmonics`] from one `sin_cos` a phase.
pub(crate) fn basis(phases: impl ExactSizeIterator<Item = f64>, harmonics: usize) -> Mat<f64> {
    let mut basis = Mat::zeros(phases.len(), 2 * harmonics + 1);
    for (j, tau) in phases.enumerate() {
        let (s1, c1) = tau.sin_cos();
        basis[(j, 0)] = 1.0;
        for (k, (s, c)) in (1..).zip(self::harmonics(s1, c1, harmonics)) {
            basis[(j, 2 * k - 1)] = c;
            basis[(j, 2 * k)] = s;
        }
    }
    basis
}

/// The basis `1, cos tau_j, sin tau_j, cos 2 tau_j, ...` of the phases
/// `tau_j = 2 pi j / resolution`, `j < resolution`: computed once per
/// discretization instead of at every cycle point, and applied to all the
/// coordinates' blocks at once by one matrix product.
#[derive(Debug, Clone)]
pub(super) struct PhaseTable {
    /// Row `j`: the basis at `tau_j` (the layout of a block).
    basis: Mat<f64>,
}

impl PhaseTable {
    /// The table of `harmonics` harmonics at `resolution` phases.
    pub(super) fn new(resolution: usize, harmonics: usize) -> Self {
        let step = Self::step(resolution);
        let phases = (0..resolution).map(|j| step * j as f64);
        Self {
            basis: basis(phases, harmonics),
        }
    }

    /// The phase spacing `2 pi / resolution`.
    pub(super) fn step(resolution: usize) -> f64 {
        2.0 * PI / resolution as f64
    }

    /// The number of phases.
    pub(super) fn resolution(&self) -> usize {
        self.basis.nrows()
    }

    /// `scale` times the series of the blocks `q` (one per coordinate, each of
    /// the table's length) at every phase: row `j`, column `i` is coordinate
    /// `i` at `tau_j`.
    pub(super) fn samples(&self, q: &[f64], scale: f64) -> Mat<f64> {
        let block = self.basis.ncols();
        let blocks = MatRef::from_column_major_slice(q, block, q.len() / block);
        let mut out = Mat::zeros(self.basis.nrows(), blocks.ncols());
        matmul(
            out.as_mut(),
            Accum::Replace,
            self.basis.as_ref(),
            blocks,
            scale,
            Par::Seq,
        );
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_holds_every_harmonic_of_every_phase() {
        // Independent: each harmonic's own sin_cos of k tau_j.
        let table = PhaseTable::new(12, 5);
        assert_eq!(table.resolution(), 12);
        for j in 0..12 {
            let tau = 2.0 * PI * j as f64 / 12.0;
            assert_eq!(table.basis[(j, 0)], 1.0);
            for k in 1..=5 {
                let (se, ce) = (k as f64 * tau).sin_cos();
                let (c, s) = (table.basis[(j, 2 * k - 1)], table.basis[(j, 2 * k)]);
                assert!((s - se).abs() < 1e-14 && (c - ce).abs() < 1e-14, "{j} {k}");
            }
        }
        // Two coordinates' series at once, against the sums term by term.
        let q: Vec<f64> = (0..22).map(|k| (k as f64 * 0.7).cos()).collect();
        let samples = table.samples(&q, 2.0);
        for j in 0..12 {
            let (s1, c1) = (2.0 * PI * j as f64 / 12.0).sin_cos();
            for i in 0..2 {
                let u = 2.0 * displacement(&q[i * 11..(i + 1) * 11], harmonics(s1, c1, 5));
                assert!((samples[(j, i)] - u).abs() < 1e-13, "{j} {i}");
            }
        }
    }

    #[test]
    fn the_derivatives_are_those_of_the_series() {
        // Independent: central differences of the series itself.
        let block = [0.3, 1.0, -0.5, 0.2, 0.4, -0.1, 0.05];
        let at = |tau: f64| {
            let (s1, c1) = tau.sin_cos();
            with_derivatives(&block, harmonics(s1, c1, 3))
        };
        let (tau, h) = (0.9, 1e-5);
        let [u, du, ddu] = at(tau);
        let (plus, minus) = (at(tau + h), at(tau - h));
        assert!((u - displacement(&block, harmonics(tau.sin(), tau.cos(), 3))).abs() < 1e-15);
        assert!((du - (plus[0] - minus[0]) / (2.0 * h)).abs() < 1e-9, "{du}");
        assert!(
            (ddu - (plus[1] - minus[1]) / (2.0 * h)).abs() < 1e-9,
            "{ddu}"
        );
    }
}
