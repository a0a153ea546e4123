//! The look of a region map, as tables: a stroke per kind of boundary curve, a
//! short label per kind of codimension-two point, a shade per kind of region.
//! Curves and points are keyed by the names the tables give their kinds
//! (`curves.csv` `kind`, `codim2_points.csv` `kind`), so a new kind of curve or
//! point needs only a row here; a kind without a row is drawn grey and dashed
//! under its own name (curves) or not marked (points, e.g. the turns).
//!
//! Regions are shaded by what an engineer placing the tool needs to know, the
//! danger of the state the joint can be in there, lighter for safer (so the
//! order survives greyscale); their names (I-VI, or a neutral label) are
//! written in place.

use joint_model::regions::Structure;
use plotters::style::RGBColor;
use serde::{Deserialize, Serialize};

use super::style::{Stroke, BLACK, BRANCH_WIDTH};

/// A kind of boundary curve: its `kind` in `curves.csv`, its legend label, its stroke.
const CURVES: [(&str, &str, Stroke); 4] = [
    (
        "hopf",
        "Hopf curve of the fixed point",
        Stroke {
            color: BLACK,
            width: BRANCH_WIDTH,
            dashed: false,
        },
    ),
    (
        "cycle_fold",
        "fold of cycles",
        Stroke {
            color: RGBColor(20, 60, 150),
            width: BRANCH_WIDTH,
            dashed: true,
        },
    ),
    (
        "torus",
        "torus (Neimark-Sacker) of cycles",
        Stroke {
            color: RGBColor(0, 115, 60),
            width: BRANCH_WIDTH,
            dashed: true,
        },
    ),
    (
        "period_doubling",
        "period doubling of cycles",
        Stroke {
            color: RGBColor(125, 35, 140),
            width: BRANCH_WIDTH,
            dashed: true,
        },
    ),
];

/// A curve of a kind without a row in [`CURVES`].
const OTHER_CURVE: Stroke = Stroke {
    color: RGBColor(110, 110, 110),
    width: 2,
    dashed: true,
};

/// The legend label and stroke of a curve of kind `kind`.
pub fn curve(kind: &str) -> (String, Stroke) {
    CURVES
        .iter()
        .find(|(k, _, _)| *k == kind)
        .map_or((kind.to_string(), OTHER_CURVE), |&(_, label, stroke)| {
            (label.to_string(), stroke)
        })
}

/// A kind of codimension-two point that is marked: its `kind` in
/// `codim2_points.csv`, its label on the map and its legend text.
const POINTS: [(&str, &str, &str); 6] = [
    ("bautin", "GH", "GH: Bautin point (l1 = 0)"),
    ("cusp", "CP", "CP: cusp of a fold curve"),
    ("bogdanov_takens", "BT", "BT: Bogdanov-Takens point"),
    ("zero_hopf", "ZH", "ZH: zero-Hopf point"),
    (
        "resonance_1_1",
        "R1",
        "R1: 1:1 resonance (a torus curve ends)",
    ),
    (
        "resonance_1_2",
        "R2",
        "R2: 1:2 resonance (a torus curve ends)",
    ),
];

/// The label on the map and the legend text of a point of kind `kind`, if
/// such points are marked.
pub fn point(kind: &str) -> Option<(&'static str, &'static str)> {
    POINTS
        .iter()
        .find(|(k, _, _)| *k == kind)
        .map(|&(_, label, legend)| (label, legend))
}

/// What a region of the plane is, for its shade: the danger of the states
/// that coexist there.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Shade {
    /// The fixed point is stable and no stable cycle exists (regions I, VI).
    Safe,
    /// The stable fixed point has a stable cycle beside it: a large enough
    /// disturbance sets the joint vibrating (hard excitation; regions II, V).
    HardExcitation,
    /// The fixed point is unstable and the joint settles on a stable cycle
    /// (self-excited vibration; regions III, IV).
    Vibrating,
    /// Neither the fixed point nor any cycle found is stable.
    NoStableState,
    /// No seed line crosses the region (or no fixed point was found there).
    Unknown,
}

impl Shade {
    /// The shade of a region with `structure`.
    pub fn of(structure: Option<Structure>) -> Self {
        let Some(s) = structure else {
            return Shade::Unknown;
        };
        match (s.fixed_point_stable, s.stable_cycles > 0) {
            (Some(true), false) => Shade::Safe,
            (Some(true), true) => Shade::HardExcitation,
            (Some(false), true) => Shade::Vibrating,
            (Some(false), false) => Shade::NoStableState,
            (None, _) => Shade::Unknown,
        }
    }

    /// The fill colour.
    pub fn color(self) -> RGBColor {
        match self {
            Shade::Safe => RGBColor(232, 244, 230),
            Shade::HardExcitation => RGBColor(250, 205, 140),
            Shade::Vibrating => RGBColor(232, 140, 110),
            Shade::NoStableState => RGBColor(170, 70, 70),
            Shade::Unknown => RGBColor(205, 205, 205),
        }
    }

    /// The legend text (followed by the names of the regions so shaded).
    pub fn label(self) -> &'static str {
        match self {
            Shade::Safe => "stable fixed point, no stable cycle",
            Shade::HardExcitation => "stable fixed point beside a stable cycle (hard excitation)",
            Shade::Vibrating => "unstable fixed point, stable cycle",
            Shade::NoStableState => "no stable state found",
            Shade::Unknown => "not crossed by a seed line",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::style::luma;
    use super::*;
    use joint_model::regions::PAPER;

    /// The paper's six regions get the shades of their danger, the danger
    /// darker in greyscale the worse it is, and every table row is found.
    #[test]
    fn the_paper_regions_shade_by_danger_and_darker_is_worse() {
        let shades: Vec<Shade> = PAPER.iter().map(|&s| Shade::of(Some(s))).collect();
        use Shade::*;
        assert_eq!(
            shades,
            [
                Safe,
                HardExcitation,
                Vibrating,
                Vibrating,
                HardExcitation,
                Safe
            ]
        );
        let order = [Safe, HardExcitation, Vibrating, NoStableState];
        assert!(order
            .windows(2)
            .all(|w| luma(w[0].color()) > luma(w[1].color()) + 20.0));
        assert_eq!(Shade::of(None), Unknown);
        for (kind, label, stroke) in CURVES {
            assert_eq!(curve(kind), (label.to_string(), stroke));
        }
        assert_eq!(curve("new_kind"), ("new_kind".to_string(), OTHER_CURVE));
        assert_eq!(point("bautin"), Some(("GH", POINTS[0].2)));
        assert_eq!(point("turn_first"), None);
    }
}
