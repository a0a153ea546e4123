//! Floquet multipliers of a periodic solution and what they say: stability, the
//! accuracy norm of an autonomous cycle, and the kinds of unit-circle crossing.

use faer::c64 as Complex64;

/// Counts of non-trivial multipliers outside the unit circle, by where they left it.
/// A change between two branch points names the bifurcation between them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Signature {
    /// Real multipliers > 1 (a crossing at +1: fold or branch point).
    pub real_above_one: usize,
    /// Real multipliers < -1 (a crossing at -1: period doubling).
    pub real_below_minus_one: usize,
    /// Complex multipliers outside (a pair crossing: Neimark-Sacker / torus).
    pub complex_outside: usize,
}

impl Signature {
    /// The number of unstable directions.
    pub fn unstable(&self) -> usize {
        self.real_above_one + self.real_below_minus_one + self.complex_outside
    }
}

/// The multipliers of one periodic solution.
#[derive(Debug, Clone, PartialEq)]
pub struct Multipliers {
    /// All multipliers, sorted by decreasing modulus.
    pub values: Vec<Complex64>,
    /// Index in `values` of the trivial multiplier (an autonomous cycle's phase
    /// shift, exactly 1 for an exact solution); `None` for a forced response.
    pub trivial: Option<usize>,
    /// Near a fold the trivial multiplier and the one crossing +1 are both close
    /// to 1, and an approximate (HB) solution can turn them into a complex pair;
    /// then this is the index of the trivial one's conjugate, which is read as the
    /// real multiplier near +1 it stands for (not as a torus pair).
    pub partner: Option<usize>,
    /// Whether the trivial multiplier carries the HB error (monodromy). From Hill's
    /// method it is exactly 1 by construction and says nothing.
    pub measures_accuracy: bool,
}

/// Imaginary parts below this fraction of the modulus count as real.
const REAL_TOLERANCE: f64 = 1e-7;

impl Multipliers {
    /// Multipliers of an autonomous cycle: the one closest to 1 is trivial.
    /// `measures_accuracy`: whether its distance from 1 is the accuracy norm.
    pub fn autonomous(values: Vec<Complex64>, measures_accuracy: bool) -> Self {
        let mut m = Self::forced(values);
        m.measures_accuracy = measures_accuracy;
        m.trivial = m
            .values
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - 1.0).norm().total_cmp(&(b.1 - 1.0).norm()))
            .map(|(i, _)| i);
        if let Some(t) = m.trivial {
            let v = m.values[t];
            if !is_real(v) {
                m.partner = m
                    .values
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != t)
                    .min_by(|a, b| (a.1 - v.conj()).norm().total_cmp(&(b.1 - v.conj()).norm()))
                    .map(|(i, _)| i);
            }
        }
        m
    }

    /// Multipliers of a forced (non-autonomous) periodic response: none is trivial.
    pub fn forced(mut values: Vec<Complex64>) -> Self {
        values.sort_by(|a, b| b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im)));
        Self {
            values,
            trivial: None,
            partner: None,
            measures_accuracy: false,
        }
    }

    /// The non-trivial multipliers.
    pub fn nontrivial(&self) -> impl Iterator<Item = Complex64> + '_ {
        self.values
            .iter()
            .enumerate()
            .filter(move |(i, _)| Some(*i) != self.trivial)
            .map(|(_, v)| *v)
    }

    /// The accuracy norm `|rho_trivial - 1|` of an autonomous cycle from the
    /// monodromy matrix; `None` for a forced response or for Hill's multipliers.
    pub fn accuracy(&self) -> Option<f64> {
        self.trivial
            .filter(|_| self.measures_accuracy)
            .map(|i| (self.values[i] - 1.0).norm())
    }

    /// Stable when every non-trivial multiplier lies inside the unit circle.
    pub fn is_stable(&self) -> bool {
        self.nontrivial().all(|v| v.norm() < 1.0)
    }

    /// The non-trivial multipliers, each with whether it counts as real (a
    /// trivial multiplier's partner counts as real).
    fn classified(&self) -> impl Iterator<Item = (Complex64, bool)> + '_ {
        self.values
            .iter()
            .enumerate()
            .filter(move |(i, _)| Some(*i) != self.trivial)
            .map(move |(i, v)| (*v, Some(i) == self.partner || is_real(*v)))
    }

    /// Where the unstable non-trivial multipliers left the unit circle.
    pub fn signature(&self) -> Signature {
        let mut s = Signature::default();
        for (v, real) in self.classified().filter(|(v, _)| v.norm() > 1.0) {
            if !real {
                s.complex_outside += 1;
            } else if v.re > 0.0 {
                s.real_above_one += 1;
            } else {
                s.real_below_minus_one += 1;
            }
        }
        s
    }

    /// The test function of a crossing of the given kind: `|rho| - 1` for the
    /// non-trivial multiplier of that kind closest to the unit circle (`+1`: real
    /// positive, `-1`: real negative, complex: a pair), or `None` if there is none.
    ///
    /// A real multiplier that crosses `+-1` can still be one of a complex pair at
    /// the start of the step: the pair meets on the real axis inside the circle
    /// and one of the two it splits into passes `+-1` within the same step. With
    /// no real multiplier on that side, the complex ones there stand in: their
    /// modulus runs on continuously into the real pair's where they meet, so the
    /// test still changes sign at the crossing (and is located there).
    pub fn crossing_test(&self, kind: Crossing) -> Option<f64> {
        let nearest = |pick: &dyn Fn(Complex64, bool) -> bool| {
            self.classified()
                .filter(|&(v, real)| pick(v, real))
                .map(|(v, _)| v.norm() - 1.0)
                .min_by(|a, b| a.abs().total_cmp(&b.abs()))
        };
        let side = |v: Complex64| match kind {
            Crossing::PlusOne => v.re > 0.0,
            _ => v.re < 0.0,
        };
        match kind {
            Crossing::Complex => nearest(&|_, real| !real),
            Crossing::PlusOne | Crossing::MinusOne => {
                nearest(&|v, real| real && side(v)).or_else(|| nearest(&|v, _| side(v)))
            }
        }
    }
}

fn is_real(v: Complex64) -> bool {
    v.im.abs() <= REAL_TOLERANCE * v.norm().max(1e-300)
}

/// Where a multiplier crosses the unit circle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Crossing {
    /// At +1.
    PlusOne,
    /// At -1.
    MinusOne,
    /// As a complex pair.
    Complex,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn of(values: &[(f64, f64)]) -> Multipliers {
        Multipliers::forced(
            values
                .iter()
                .map(|&(re, im)| Complex64::new(re, im))
                .collect(),
        )
    }

    #[test]
    fn a_pair_that_splits_past_minus_one_within_a_step_changes_the_minus_one_test() {
        // Before the step a complex pair inside the circle; after it, the real
        // pair it split into, one of them past -1.
        let before = of(&[(-0.9, 0.1), (-0.9, -0.1), (0.3, 0.0)]);
        let after = of(&[(-1.2, 0.0), (-0.6, 0.0), (0.3, 0.0)]);
        assert_eq!(before.signature().real_below_minus_one, 0);
        assert_eq!(after.signature().real_below_minus_one, 1);
        let (b, a) = (
            before.crossing_test(Crossing::MinusOne).unwrap(),
            after.crossing_test(Crossing::MinusOne).unwrap(),
        );
        assert!((b - (0.82f64.sqrt() - 1.0)).abs() < 1e-15 && (a - 0.2).abs() < 1e-15);
        // The pair stands in on its own side only, and a real multiplier there
        // comes first.
        assert_eq!(before.crossing_test(Crossing::PlusOne), Some(0.3 - 1.0));
        let mixed = of(&[(-0.95, 0.2), (-0.95, -0.2), (-0.5, 0.0)]);
        assert_eq!(mixed.crossing_test(Crossing::MinusOne), Some(-0.5));
    }
}
