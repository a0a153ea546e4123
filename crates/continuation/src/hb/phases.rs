//! The harmonics `cos k tau`, `sin k tau` of a phase, and their table on the
//! equidistant phases of one period at which a cycle's extremes are sought.

use std::f64::consts::PI;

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

/// [`harmonics`] of the phases `tau_j = 2 pi j / resolution`, `j < resolution`:
/// the same numbers as from each phase's own `sin_cos`, computed once per
/// discretization instead of at every cycle point.
#[derive(Debug, Clone)]
pub(super) struct PhaseTable {
    resolution: usize,
    harmonics: usize,
    /// `(sin k tau_j, cos k tau_j)` at `j * harmonics + k - 1`.
    values: Vec<(f64, f64)>,
}

impl PhaseTable {
    /// The table of `harmonics` harmonics at `resolution` phases.
    pub(super) fn new(resolution: usize, harmonics: usize) -> Self {
        let step = Self::step(resolution);
        let mut values = Vec::with_capacity(resolution * harmonics);
        for j in 0..resolution {
            let (s1, c1) = (step * j as f64).sin_cos();
            values.extend(self::harmonics(s1, c1, harmonics));
        }
        Self {
            resolution,
            harmonics,
            values,
        }
    }

    /// The phase spacing `2 pi / resolution`.
    pub(super) fn step(resolution: usize) -> f64 {
        2.0 * PI / resolution as f64
    }

    /// The number of phases.
    pub(super) fn resolution(&self) -> usize {
        self.resolution
    }

    /// The harmonics of phase `j`.
    pub(super) fn at(&self, j: usize) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.values[j * self.harmonics..(j + 1) * self.harmonics]
            .iter()
            .copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_holds_every_harmonic_of_every_phase() {
        // Independent: each harmonic's own sin_cos of k tau_j.
        let table = PhaseTable::new(12, 5);
        for j in 0..12 {
            let tau = 2.0 * PI * j as f64 / 12.0;
            for (k, (s, c)) in (1..).zip(table.at(j)) {
                let (se, ce) = (k as f64 * tau).sin_cos();
                assert!((s - se).abs() < 1e-14 && (c - ce).abs() < 1e-14, "{j} {k}");
            }
            assert_eq!(table.at(j).count(), 5);
        }
    }
}
