//! Adaptive Dormand–Prince 8(5,3), after Hairer's `DOP853` (Hairer, Nørsett &
//! Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., Section II.10):
//! twelve stages of order 8, the solution advancing with the 8th-order weights,
//! and the local error estimated from the embedded 5th- and 3rd-order results
//! combined as `err5^2 / sqrt(err5^2 + 0.01 err3^2)`, which keeps the estimate
//! honest where the 5th-order one is accidentally small. FSAL: an accepted
//! step costs twelve evaluations (the last, at the new state, is the next
//! step's first), a rejected one eleven. No dense output. The same stages also
//! run in equal steps with no control, each step's error norm measured
//! ([`Dop853::integrate_equal`]).
//!
//! It integrates the monodromy matrix of a harmonic-balance orbit (the default
//! [`crate::periodic::FloquetMethod::Monodromy`], in equal steps): on the
//! traveling joint's branch, at the default rtol 3e-9 it takes about half the
//! evaluations of [`super::Dopri5`] at rtol 1e-8 for the same accuracy
//! (docs/floquet.md).

// The tableau's constants are Hairer's published digits, kept as printed.
#![allow(clippy::excessive_precision)]

use super::adaptive::{self, combine, Adaptive, Control, EmbeddedPair};
use super::{IntegrateError, Stats};
use crate::vector_field::VectorField;

/// Stage count.
const STAGES: usize = 12;

/// Nodes `c_i`.
const C: [f64; STAGES] = [
    0.0,
    0.526001519587677318785587544488e-1,
    0.789002279381515978178381316732e-1,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
];

/// The Butcher matrix, row `i` the weights of the stages before stage `i`.
const A: [[f64; STAGES]; STAGES] = {
    let mut a = [[0.0; STAGES]; STAGES];
    a[1][0] = 5.26001519587677318785587544488e-2;
    a[2][0] = 1.97250569845378994544595329183e-2;
    a[2][1] = 5.91751709536136983633785987549e-2;
    a[3][0] = 2.95875854768068491816892993775e-2;
    a[3][2] = 8.87627564304205475450678981324e-2;
    a[4][0] = 2.41365134159266685502369798665e-1;
    a[4][2] = -8.84549479328286085344864962717e-1;
    a[4][3] = 9.24834003261792003115737966543e-1;
    a[5][0] = 3.7037037037037037037037037037e-2;
    a[5][3] = 1.70828608729473871279604482173e-1;
    a[5][4] = 1.25467687566822425016691814123e-1;
    a[6][0] = 3.7109375e-2;
    a[6][3] = 1.70252211019544039314978060272e-1;
    a[6][4] = 6.02165389804559606850219397283e-2;
    a[6][5] = -1.7578125e-2;
    a[7][0] = 3.70920001185047927108779319836e-2;
    a[7][3] = 1.70383925712239993810214054705e-1;
    a[7][4] = 1.07262030446373284651809199168e-1;
    a[7][5] = -1.53194377486244017527936158236e-2;
    a[7][6] = 8.27378916381402288758473766002e-3;
    a[8][0] = 6.24110958716075717114429577812e-1;
    a[8][3] = -3.36089262944694129406857109825;
    a[8][4] = -8.68219346841726006818189891453e-1;
    a[8][5] = 2.75920996994467083049415600797e1;
    a[8][6] = 2.01540675504778934086186788979e1;
    a[8][7] = -4.34898841810699588477366255144e1;
    a[9][0] = 4.77662536438264365890433908527e-1;
    a[9][3] = -2.48811461997166764192642586468;
    a[9][4] = -5.90290826836842996371446475743e-1;
    a[9][5] = 2.12300514481811942347288949897e1;
    a[9][6] = 1.52792336328824235832596922938e1;
    a[9][7] = -3.32882109689848629194453265587e1;
    a[9][8] = -2.03312017085086261358222928593e-2;
    a[10][0] = -9.3714243008598732571704021658e-1;
    a[10][3] = 5.18637242884406370830023853209;
    a[10][4] = 1.09143734899672957818500254654;
    a[10][5] = -8.14978701074692612513997267357;
    a[10][6] = -1.85200656599969598641566180701e1;
    a[10][7] = 2.27394870993505042818970056734e1;
    a[10][8] = 2.49360555267965238987089396762;
    a[10][9] = -3.0467644718982195003823669022;
    a[11][0] = 2.27331014751653820792359768449;
    a[11][3] = -1.05344954667372501984066689879e1;
    a[11][4] = -2.00087205822486249909675718444;
    a[11][5] = -1.79589318631187989172765950534e1;
    a[11][6] = 2.79488845294199600508499808837e1;
    a[11][7] = -2.85899827713502369474065508674;
    a[11][8] = -8.87285693353062954433549289258;
    a[11][9] = 1.23605671757943030647266201528e1;
    a[11][10] = 6.43392746015763530355970484046e-1;
    a
};

/// The 8th-order weights (zero for stages 2 to 5).
const B: [f64; STAGES] = [
    5.42937341165687622380535766363e-2,
    0.0,
    0.0,
    0.0,
    0.0,
    4.45031289275240888144113950566,
    1.89151789931450038304281599044,
    -5.8012039600105847814672114227,
    3.1116436695781989440891606237e-1,
    -1.52160949662516078556178806805e-1,
    2.01365400804030348374776537501e-1,
    4.47106157277725905176885569043e-2,
];

/// The stages with nonzero weights in `B`, `E3` and `E5`.
const WEIGHTED: [usize; 8] = [0, 5, 6, 7, 8, 9, 10, 11];

/// `b - b3`: the 3rd-order estimate's weights `b3` are Hairer's `BHH1`,
/// `BHH2`, `BHH3` on stages 1, 9 and 12.
const E3: [f64; STAGES] = {
    let mut e = B;
    e[0] -= 0.244094488188976377952755905512;
    e[8] -= 0.733846688281611857341361741547;
    e[11] -= 0.220588235294117647058823529412e-1;
    e
};

/// `b - b5`, the 5th-order estimate's error weights (Hairer's `ER`).
const E5: [f64; STAGES] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
];

/// The time of the stage with node `c` of the step `(t, h)`; the new state's
/// evaluation is at the last node, `c = 1`.
fn stage_time(t: f64, h: f64, c: f64) -> f64 {
    t + c * h
}

/// The Dormand–Prince 8(5,3) pair, the marker of [`Dop853`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DormandPrince853;

/// Settings of the adaptive Dormand–Prince 8(5,3) integrator ([`Adaptive`]'s fields; the
/// default is `rtol = 1e-8`, `atol = 1e-10`, automatic first step, 100 000
/// steps, no minimum step).
pub type Dop853 = Adaptive<DormandPrince853>;

impl Adaptive<DormandPrince853> {
    /// Integrates `x' = field(t, x)` from `t0` to `t1` (backwards if `t1 < t0`),
    /// overwriting `x` with the state at `t1`.
    ///
    /// On error `x` holds the state at the time the error reports.
    ///
    /// # Panics
    ///
    /// If `x` or `work` do not have the field's dimension.
    pub fn integrate<F: VectorField + ?Sized>(
        &self,
        field: &F,
        t0: f64,
        x: &mut [f64],
        t1: f64,
        work: &mut Dop853Work,
    ) -> Result<Stats, IntegrateError> {
        adaptive::check_dimensions(field, x, work);
        self.check(t0, t1)?;
        adaptive::run(self, field, t0, x, t1, work, |_, _, _, _, _| {})
    }

    /// Integrates from `t0` to `t1` in `steps` equal steps, without step
    /// control, and returns the largest of the steps' scaled error norms (at
    /// most one when every step meets `rtol` and `atol`). A step whose norm
    /// exceeds one ends the integration there: the norm is returned and `x`
    /// holds the state where that step began. `h_init` and `h_min` are checked
    /// as for [`Dop853::integrate`] but play no part; no steps is
    /// [`IntegrateError::InvalidInput`], more than `max_steps`
    /// [`IntegrateError::TooManySteps`].
    ///
    /// This is for a field integrated many times over the same interval (the
    /// monodromy matrix along a branch), where the step count that worked at
    /// one point is the guess for the next, and the stage times repeat.
    pub fn integrate_equal<F: VectorField + ?Sized>(
        &self,
        field: &F,
        t0: f64,
        x: &mut [f64],
        t1: f64,
        steps: usize,
        work: &mut Dop853Work,
    ) -> Result<f64, IntegrateError> {
        adaptive::check_dimensions(field, x, work);
        self.check(t0, t1)?;
        adaptive::run_equal(self, field, t0, x, t1, steps, work)
    }

    /// The times at which [`Dop853::integrate_equal`] in `steps` steps from `t0`
    /// to `t1` evaluates the field, in the order it does: `t0`, then each
    /// step's stages 2 to 12 (the twelfth at the step's end, where the field at
    /// the new state is evaluated too, listed once). A field can so prepare
    /// what it needs at those times before the integration.
    pub fn equal_step_times(t0: f64, t1: f64, steps: usize) -> Vec<f64> {
        let mut times = Vec::with_capacity(1 + (STAGES - 1) * steps);
        times.push(t0);
        for j in 0..steps {
            let (t, h) = adaptive::equal_step(t0, t1, steps, j);
            times.extend(C[1..].iter().map(|c| stage_time(t, h, *c)));
        }
        times
    }
}

/// The stage and state buffers of [`Dop853`], allocated once so that stepping
/// never allocates.
#[derive(Debug, Clone)]
pub struct Dop853Work {
    /// The stages `k_1 .. k_12`, then `f(t + h, x_new)` (of an accepted step).
    k: [Vec<f64>; STAGES + 1],
    /// The 8th-order solution at the end of the attempted step.
    x_new: Vec<f64>,
    /// Stage arguments; the 5th-order error estimate after the stages.
    scratch: Vec<f64>,
    /// The 3rd-order error estimate.
    spare: Vec<f64>,
}

impl Dop853Work {
    /// Buffers for a field of dimension `dim`.
    pub fn new(dim: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| vec![0.0; dim]),
            x_new: vec![0.0; dim],
            scratch: vec![0.0; dim],
            spare: vec![0.0; dim],
        }
    }

    /// The dimension the buffers were made for.
    pub fn dim(&self) -> usize {
        self.x_new.len()
    }

    /// Stage `i` (`1 <= i < 12`) from the `N` nonzero weights of row `i` of `A`,
    /// at the stages `from`.
    fn stage<F: VectorField + ?Sized, const N: usize>(
        &mut self,
        field: &F,
        (t, x, h): (f64, &[f64], f64),
        i: usize,
        from: [usize; N],
    ) {
        let (done, rest) = self.k.split_at_mut(i);
        combine(
            &mut self.scratch,
            x,
            h,
            from.map(|j| (A[i][j], &done[j][..])),
        );
        field.eval(stage_time(t, h, C[i]), &self.scratch, &mut rest[0]);
    }

    /// The combined error norm of the step just computed; NaN if the new state
    /// is not finite.
    fn error_norm<M>(&mut self, tol: &Adaptive<M>, x: &[f64], h: f64) -> f64 {
        if !self.x_new.iter().all(|v| v.is_finite()) {
            return f64::NAN;
        }
        // The two estimates' increments, summed stage by stage over all the
        // components at once.
        let (e5, e3) = (&mut self.scratch, &mut self.spare);
        e5.fill(0.0);
        e3.fill(0.0);
        for j in WEIGHTED {
            for ((a, b), &k) in e5.iter_mut().zip(e3.iter_mut()).zip(&self.k[j]) {
                *a += E5[j] * k;
                *b += E3[j] * k;
            }
        }
        let (mut err5, mut err3) = (0.0, 0.0);
        for (((&x0, &x1), &a), &b) in x.iter().zip(&self.x_new).zip(e5.iter()).zip(e3.iter()) {
            let inverse = 1.0 / tol.scale(x0, x1);
            err5 += (a * inverse) * (a * inverse);
            err3 += (b * inverse) * (b * inverse);
        }
        let denominator = err5 + 0.01 * err3;
        let denominator = if denominator > 0.0 { denominator } else { 1.0 };
        h.abs() * err5 / (x.len().max(1) as f64 * denominator).sqrt()
    }
}

impl EmbeddedPair for Dop853Work {
    /// Hairer's `DOP853` defaults: no PI term (`beta = 0`), exponent 1/8, the
    /// step ratio within `[1/3, 6]`.
    const CONTROL: Control = Control {
        safety: 0.9,
        min_factor: 0.333,
        max_factor: 6.0,
        beta: 0.0,
        exponent: 0.125,
        start_exponent: 0.125,
    };

    fn dim(&self) -> usize {
        Dop853Work::dim(self)
    }

    fn start(&mut self) -> &mut [f64] {
        &mut self.k[0]
    }

    fn probe(&mut self) -> (&[f64], &mut [f64], &mut [f64]) {
        let (first, rest) = self.k.split_at_mut(1);
        (&first[0], &mut self.scratch, &mut rest[0])
    }

    fn attempt<M, F: VectorField + ?Sized>(
        &mut self,
        tol: &Adaptive<M>,
        field: &F,
        t: f64,
        x: &[f64],
        h: f64,
    ) -> (f64, usize) {
        let step = (t, x, h);
        self.stage(field, step, 1, [0]);
        self.stage(field, step, 2, [0, 1]);
        self.stage(field, step, 3, [0, 2]);
        self.stage(field, step, 4, [0, 2, 3]);
        self.stage(field, step, 5, [0, 3, 4]);
        self.stage(field, step, 6, [0, 3, 4, 5]);
        self.stage(field, step, 7, [0, 3, 4, 5, 6]);
        self.stage(field, step, 8, [0, 3, 4, 5, 6, 7]);
        self.stage(field, step, 9, [0, 3, 4, 5, 6, 7, 8]);
        self.stage(field, step, 10, [0, 3, 4, 5, 6, 7, 8, 9]);
        self.stage(field, step, 11, [0, 3, 4, 5, 6, 7, 8, 9, 10]);
        let k = &self.k;
        let weights = WEIGHTED.map(|j| (B[j], &k[j][..]));
        combine(&mut self.x_new, x, h, weights);
        let err = self.error_norm(tol, x, h);
        if err.is_nan() || err > 1.0 {
            // Rejected (or not finite): the field at the new state is not needed.
            return (err, STAGES - 1);
        }
        let (_, last) = self.k.split_at_mut(STAGES);
        field.eval(stage_time(t, h, C[STAGES - 1]), &self.x_new, &mut last[0]);
        if !last[0].iter().all(|v| v.is_finite()) {
            return (f64::NAN, STAGES);
        }
        (err, STAGES)
    }

    fn end(&self) -> &[f64] {
        &self.x_new
    }

    fn advance(&mut self) {
        self.k.swap(0, STAGES);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    use crate::integrate::test_fields::{
        oscillator_at_two_tolerances, DampedOscillator, Decay, Relaxation, VanDerPol,
        VAN_DER_POL_PERIOD_MU1,
    };

    /// `sum_i w_i c_i^(q - 1)` for `q = 1, 2, ..`.
    fn moments(w: &[f64; STAGES], count: i32) -> Vec<f64> {
        (1..=count)
            .map(|q| w.iter().zip(&C).map(|(wi, ci)| wi * ci.powi(q - 1)).sum())
            .collect()
    }

    fn dot(u: &[f64; STAGES], v: &[f64; STAGES]) -> f64 {
        u.iter().zip(v).map(|(x, y)| x * y).sum()
    }

    fn apply(v: &[f64; STAGES]) -> [f64; STAGES] {
        std::array::from_fn(|i| dot(&A[i], v))
    }

    fn power(q: i32) -> [f64; STAGES] {
        std::array::from_fn(|i| C[i].powi(q))
    }

    fn close(value: f64, expected: f64) {
        assert!((value - expected).abs() < 1e-12, "{value} != {expected}");
    }

    #[test]
    fn tableau_satisfies_the_order_conditions() {
        for (row, c) in A.iter().zip(&C) {
            close(row.iter().sum(), *c);
        }
        // Bushy trees of the 8th-order weights: sum b c^(q-1) = 1/q, q = 1..8.
        for (q, m) in moments(&B, 8).iter().enumerate() {
            close(*m, 1.0 / (q as f64 + 1.0));
        }
        // Trees with one inner node and tall trees, to order 8.
        for q in 1..=6 {
            // sum b_i a_ij c_j^q = 1 / ((q + 1)(q + 2))
            let qf = f64::from(q);
            close(dot(&B, &apply(&power(q))), 1.0 / ((qf + 1.0) * (qf + 2.0)));
        }
        let mut tall = power(1);
        let mut factorial = 2.0;
        for q in 3..=8 {
            // sum b (A^(q-2) c) = 1 / q!
            factorial *= f64::from(q);
            close(dot(&B, &apply(&tall)), 1.0 / factorial);
            tall = apply(&tall);
        }
        // The embedded results: b5 has order 5 and b3 order 3 on the bushy
        // trees, so their error weights annihilate the first moments.
        for m in moments(&E5, 5) {
            close(m, 0.0);
        }
        for m in moments(&E3, 3) {
            close(m, 0.0);
        }
        // The weights the steps use are the only nonzero ones.
        for j in (0..STAGES).filter(|j| !WEIGHTED.contains(j)) {
            assert_eq!((B[j], E3[j], E5[j]), (0.0, 0.0, 0.0), "stage {j}");
        }
        // And neither estimate is identically zero.
        assert!(moments(&E5, 6)[5].abs() > 1e-6);
        assert!(moments(&E3, 4)[3].abs() > 1e-6);
    }

    #[test]
    fn damped_oscillator_matches_closed_form_with_eighth_order_steps() {
        let calls = Cell::new(0);
        let (stats, loose) = oscillator_at_two_tolerances((1e-11, 1e-13), |osc, rtol, atol, x| {
            let solver = Dop853 {
                rtol,
                atol,
                ..Dop853::default()
            };
            let counted = Counted {
                field: osc,
                calls: &calls,
            };
            calls.set(0);
            let mut work = Dop853Work::new(2);
            let stats = solver.integrate(&counted, 0.0, x, 10.0, &mut work).unwrap();
            // The field's own count: the start, the starting-step probe, twelve
            // an accepted step and eleven a rejected one.
            assert_eq!(calls.get(), stats.evaluations);
            assert_eq!(
                stats.evaluations,
                2 + 12 * stats.steps + 11 * stats.rejected
            );
            stats
        });
        // Eighth-order local error: 1e6 times tighter tolerances need about
        // (1e6)^(1/8) = 5.6 times as many steps.
        let ratio = stats.steps as f64 / loose.steps as f64;
        assert!((4.0..7.5).contains(&ratio), "{stats:?} vs {loose:?}");
    }

    /// A field that counts its evaluations.
    struct Counted<'a, F> {
        field: &'a F,
        calls: &'a Cell<usize>,
    }

    impl<F: VectorField> VectorField for Counted<'_, F> {
        fn dim(&self) -> usize {
            self.field.dim()
        }

        fn eval(&self, t: f64, x: &[f64], dx: &mut [f64]) {
            self.calls.set(self.calls.get() + 1);
            self.field.eval(t, x, dx);
        }
    }

    #[test]
    fn a_forced_relaxation_matches_closed_form_at_the_stage_times() {
        // Non-autonomous: a stage evaluated at the wrong time shows here.
        let relax = Relaxation { k: 0.5 };
        let mut x = [2.0];
        let (t0, t1) = (0.3, 0.3 + 3.0 * std::f64::consts::TAU);
        Dop853 {
            rtol: 1e-11,
            atol: 1e-13,
            ..Dop853::default()
        }
        .integrate(&relax, t0, &mut x, t1, &mut Dop853Work::new(1))
        .unwrap();
        let error = (x[0] - relax.solution(2.0, t0, t1)).abs();
        assert!(error < 1e-10, "error {error:e}");
    }

    #[test]
    fn the_error_norm_is_hairers() {
        // One step of x' = -x from (1, -3) (the stages of a linear field
        // follow from the tableau alone): the norm built here term by term
        // from the stage values against the implementation's.
        let (h, x0) = (0.7, [1.0, -3.0]);
        let tol = Dop853 {
            rtol: 1e-6,
            atol: 1e-9,
            ..Dop853::default()
        };
        let mut work = Dop853Work::new(2);
        Decay.eval(0.0, &x0, work.start());
        let (err, _) = work.attempt(&tol, &Decay, 0.0, &x0, h);
        // The stages of a linear scalar field: k_i = -(x0 + h sum_j a_ij k_j).
        let mut k = [[0.0; 2]; STAGES];
        for i in 0..STAGES {
            for d in 0..2 {
                let arg: f64 = x0[d] + h * (0..i).map(|j| A[i][j] * k[j][d]).sum::<f64>();
                k[i][d] = -arg;
            }
        }
        let (mut s5, mut s3) = (0.0, 0.0);
        for d in 0..2 {
            let new = x0[d] + h * (0..STAGES).map(|j| B[j] * k[j][d]).sum::<f64>();
            let scale = 1e-9 + 1e-6 * x0[d].abs().max(new.abs());
            let e5: f64 = (0..STAGES).map(|j| E5[j] * k[j][d]).sum();
            let e3: f64 = (0..STAGES).map(|j| E3[j] * k[j][d]).sum();
            s5 += (e5 / scale).powi(2);
            s3 += (e3 / scale).powi(2);
        }
        let expected = h * s5 / (2.0 * (s5 + 0.01 * s3)).sqrt();
        // The estimates are small differences of order-one stages: their
        // rounding, summed in another order here, is about 1e-10 of them.
        assert!(
            (err - expected).abs() <= 1e-6 * expected,
            "{err:e} vs {expected:e}"
        );
    }

    #[test]
    fn van_der_pol_limit_cycle_returns_after_the_published_period() {
        // Started on the cycle's crossing of y = 0 (found by a tight DOPRI5 run
        // of the shared test field), one published period returns to it.
        let vdp = VanDerPol { mu: 1.0 };
        let (_, start) = vdp.section_crossings(1)[0];
        let mut x = start;
        Dop853 {
            rtol: 1e-12,
            atol: 1e-14,
            ..Dop853::default()
        }
        .integrate(
            &vdp,
            0.0,
            &mut x,
            VAN_DER_POL_PERIOD_MU1,
            &mut Dop853Work::new(2),
        )
        .unwrap();
        let gap = (x[0] - start[0]).hypot(x[1] - start[1]);
        assert!(gap < 1e-9, "return gap {gap:e}");
    }

    /// A field that records the times of its evaluations.
    struct Recorded<'a, F> {
        field: &'a F,
        times: &'a std::cell::RefCell<Vec<f64>>,
    }

    impl<F: VectorField> VectorField for Recorded<'_, F> {
        fn dim(&self) -> usize {
            self.field.dim()
        }

        fn eval(&self, t: f64, x: &[f64], dx: &mut [f64]) {
            self.times.borrow_mut().push(t);
            self.field.eval(t, x, dx);
        }
    }

    #[test]
    fn equal_steps_meet_the_closed_form_and_measure_their_error() {
        // The non-autonomous relaxation over three periods of its forcing: the
        // result against the closed form, and the worst step's error norm,
        // which falls as h^8 (2^8 = 256 for twice the steps).
        let relax = Relaxation { k: 0.5 };
        let (t0, t1) = (0.3, 0.3 + 3.0 * std::f64::consts::TAU);
        let tol = Dop853 {
            rtol: 1e-9,
            atol: 1e-11,
            ..Dop853::default()
        };
        let run = |steps: usize| {
            let mut x = [2.0];
            let worst = tol
                .integrate_equal(&relax, t0, &mut x, t1, steps, &mut Dop853Work::new(1))
                .unwrap();
            (worst, (x[0] - relax.solution(2.0, t0, t1)).abs())
        };
        let ((coarse, _), (fine, error)) = (run(40), run(80));
        assert!(fine <= 1.0 && error < 1e-8, "{fine:e}, error {error:e}");
        let ratio = coarse / fine;
        assert!((100.0..600.0).contains(&ratio), "{coarse:e} / {fine:e}");
        // Too few steps: the first step over the tolerance ends the run with
        // its norm.
        let (rough, _) = run(4);
        assert!(rough > 1.0, "{rough:e}");
    }

    #[test]
    fn equal_steps_evaluate_at_the_listed_times() {
        let relax = Relaxation { k: 0.5 };
        let times = std::cell::RefCell::new(Vec::new());
        let recorded = Recorded {
            field: &relax,
            times: &times,
        };
        let (t0, t1, steps) = (0.3, 2.9, 7);
        let mut x = [2.0];
        Dop853::default()
            .integrate_equal(&recorded, t0, &mut x, t1, steps, &mut Dop853Work::new(1))
            .unwrap();
        // Each step's end is evaluated twice (its last stage and the new
        // state); the list holds it once.
        let mut seen = times.into_inner();
        assert_eq!(seen.len(), 1 + 12 * steps);
        seen.dedup();
        let listed = Dop853::equal_step_times(t0, t1, steps);
        assert_eq!(listed.len(), 1 + 11 * steps);
        assert_eq!(seen, listed);
        assert_eq!(*listed.last().unwrap(), t1);
    }

    #[test]
    fn invalid_settings_are_rejected() {
        let osc = DampedOscillator {
            omega: 1.0,
            zeta: 0.1,
        };
        let mut x = [1.0, 0.0];
        let mut work = Dop853Work::new(2);
        for bad in [
            Dop853 {
                rtol: -1.0,
                ..Dop853::default()
            },
            Dop853 {
                h_init: Some(0.0),
                ..Dop853::default()
            },
        ] {
            assert!(matches!(
                bad.integrate(&osc, 0.0, &mut x, 1.0, &mut work),
                Err(IntegrateError::InvalidInput { .. })
            ));
        }
        let budget = Dop853 {
            max_steps: 3,
            ..Dop853::default()
        };
        assert!(matches!(
            budget.integrate(&osc, 0.0, &mut x, 100.0, &mut work),
            Err(IntegrateError::TooManySteps { .. })
        ));
        assert!(matches!(
            budget.integrate_equal(&osc, 0.0, &mut x, 1.0, 4, &mut work),
            Err(IntegrateError::TooManySteps { .. })
        ));
        assert!(matches!(
            budget.integrate_equal(&osc, 0.0, &mut x, 1.0, 0, &mut work),
            Err(IntegrateError::InvalidInput { .. })
        ));
    }
}
