//! What a traced boundary is made of: its points in the plane with the curve's
//! own test quantities, its crossings of given lines, its codimension-two points
//! and how each of its two ends came about.

/// The kind of a boundary curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BoundaryKind {
    /// Hopf points of the fixed point (a pair of eigenvalues on the imaginary axis).
    Hopf,
    /// Folds (saddle-nodes) of harmonic-balance cycles.
    CycleFold,
    /// Torus (Neimark-Sacker) points of harmonic-balance cycles (a pair of
    /// multipliers on the unit circle).
    Torus,
    /// Period doublings (flips) of harmonic-balance cycles (a multiplier at -1).
    PeriodDoubling,
}

impl BoundaryKind {
    /// The name in tables and figures.
    pub fn name(self) -> &'static str {
        match self {
            BoundaryKind::Hopf => "hopf",
            BoundaryKind::CycleFold => "cycle_fold",
            BoundaryKind::Torus => "torus",
            BoundaryKind::PeriodDoubling => "period_doubling",
        }
    }
}

/// The curve's own test quantities at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Measure {
    /// A Hopf curve point.
    Hopf {
        /// The first Lyapunov coefficient (normalization `<q, q> = 1`); `None`
        /// where the normal form cannot be computed.
        l1: Option<f64>,
        /// `det K_t` of the rest point: vanishes at a zero-Hopf point (`None`
        /// with `l1`).
        zero_hopf: Option<f64>,
    },
    /// A fold-of-cycles curve point.
    CycleFold {
        /// The largest first-harmonic amplitude: goes to zero where the curve ends
        /// on a Hopf curve (at a Bautin point).
        amplitude: f64,
        /// The fold's quadratic normal-form coefficient
        /// ([`crate::codim2::CycleFoldTests::cusp`]): changes sign at a cusp;
        /// `None` where it cannot be computed.
        cusp: Option<f64>,
    },
    /// A torus curve point.
    Torus {
        /// The angle `theta` in `[0, pi]` of the critical multipliers
        /// `e^(+-i theta)`.
        angle: f64,
        /// `sin theta` of the unfolded angle `2 pi beta / w`: through zero at a
        /// strong resonance, 1:1 (`theta` -> 0) or 1:2 (`theta` -> `pi`), where
        /// the critical pair turns real and the torus curve ends.
        resonance: f64,
    },
    /// A period-doubling curve point (no quantity of its own).
    PeriodDoubling,
}

/// One point of a boundary curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryPoint {
    /// The first (tracked) parameter.
    pub first: f64,
    /// The second parameter.
    pub second: f64,
    /// The frequency: of the critical pair, or of the fold cycle.
    pub omega: f64,
    /// The unit tangent's components along `first` and `second` (each zero at a
    /// turning point of the curve in that parameter).
    pub turning: [f64; 2],
    /// The curve's test quantities.
    pub measure: Measure,
}

/// The kinds of codimension-two point met on a curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Codim2Kind {
    /// Generalized Hopf point: `l1` changes sign on a Hopf curve.
    Bautin,
    /// Bogdanov-Takens point: the Hopf frequency goes to zero.
    BogdanovTakens,
    /// Zero-Hopf point: a real eigenvalue through zero beside the pair.
    ZeroHopf,
    /// The curve turns in the first parameter (`d first / ds = 0`).
    TurnFirst,
    /// The curve turns in the second parameter (`d second / ds = 0`).
    TurnSecond,
    /// A fold-of-cycles curve shrinks onto a Hopf curve (its cycles reach zero
    /// amplitude): its end at a Bautin point.
    FoldMeetsHopf,
    /// Cusp of a fold-of-cycles curve: the fold's quadratic normal-form
    /// coefficient changes sign, where two fold branches of the curve meet
    /// (the projection on the plane turns back, both tangent components vanish).
    Cusp,
    /// Strong resonance 1:1 on a torus curve: the critical pair `e^(+-i theta)`
    /// meets at +1 (`theta` through 0; the curve ends there, on a fold curve).
    /// The torus system is singular there: the point is the curve's last one
    /// before it, within a step, or, where the curve comes at it tangentially
    /// and its steps stall, its first within 1e-3 of it in `sin theta` still
    /// coming nearer (its coefficient `sin theta` says how near).
    Resonance1To1,
    /// Strong resonance 1:2 on a torus curve: the pair meets at -1 (`theta`
    /// through `pi`; the curve ends there, on a period-doubling curve); the
    /// last point before it, as for 1:1.
    Resonance1To2,
}

impl Codim2Kind {
    /// The name in tables and figures.
    pub fn name(self) -> &'static str {
        match self {
            Codim2Kind::Bautin => "bautin",
            Codim2Kind::BogdanovTakens => "bogdanov_takens",
            Codim2Kind::ZeroHopf => "zero_hopf",
            Codim2Kind::TurnFirst => "turn_first",
            Codim2Kind::TurnSecond => "turn_second",
            Codim2Kind::FoldMeetsHopf => "fold_meets_hopf",
            Codim2Kind::Cusp => "cusp",
            Codim2Kind::Resonance1To1 => "resonance_1_1",
            Codim2Kind::Resonance1To2 => "resonance_1_2",
        }
    }
}

/// A located codimension-two point (or turning point) of a curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Codim2Point {
    /// What it is.
    pub kind: Codim2Kind,
    /// Where, with the curve's quantities there.
    pub point: BoundaryPoint,
    /// The defining coefficient there (the test function that vanishes: `l1`,
    /// `w`, `det K_t`, a tangent component, the cycle amplitude, or the
    /// fold's quadratic coefficient).
    pub coefficient: f64,
    /// The ids of the curves that meet there (the curve it was found on first).
    pub curves: Vec<usize>,
}

/// Where a curve crosses a line `second = line`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The line.
    pub line: f64,
    /// The first parameter at the crossing (located by bisection).
    pub first: f64,
}

/// How one end of a traced curve came about.
#[derive(Debug, Clone, PartialEq)]
pub enum CurveEnd {
    /// It left the window at this point (located on the edge).
    Edge { first: f64, second: f64 },
    /// It came back to its start: a closed curve (both ends are this).
    Closed,
    /// A fold-of-cycles curve ended on a Hopf curve (zero amplitude).
    OnHopfCurve { first: f64, second: f64 },
    /// A torus curve ended at a strong resonance (1:1 or 1:2) just past this
    /// point, its last.
    Resonance { first: f64, second: f64 },
    /// The point budget ran out.
    MaxPoints,
    /// The step failed (or a point could not be evaluated) here.
    Failed {
        first: f64,
        second: f64,
        reason: String,
    },
}

/// One traced boundary curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Boundary {
    /// 1-based id, in the order the curves were traced.
    pub id: usize,
    /// Its kind.
    pub kind: BoundaryKind,
    /// Harmonics of the cycles (curves of cycles only).
    pub harmonics: Option<usize>,
    /// Its points in order along the curve.
    pub points: Vec<BoundaryPoint>,
    /// Its crossings of the seed and check lines.
    pub crossings: Vec<Crossing>,
    /// Its two ends: that of the backward walk (the first point), then that of
    /// the forward walk (the last point).
    pub ends: [CurveEnd; 2],
    /// The seed it was started from: `(first, second)`.
    pub seed: (f64, f64),
}

impl Boundary {
    /// Whether the curve crosses the line `line` within `tolerance` of `first`.
    pub fn passes(&self, line: f64, first: f64, tolerance: f64) -> bool {
        self.crossings
            .iter()
            .any(|c| c.line == line && (c.first - first).abs() <= tolerance)
    }
}
