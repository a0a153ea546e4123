//! Test fixtures of the plane: curves through given points, the unit window.

use super::boundary::{Boundary, BoundaryKind, BoundaryPoint, Crossing, CurveEnd, Measure};
use super::window::Window;

/// A curve through the given plane points, closed (both ends `Closed`).
pub fn curve(points: &[(f64, f64)]) -> Boundary {
    Boundary {
        id: 1,
        kind: BoundaryKind::Hopf,
        harmonics: None,
        points: points
            .iter()
            .map(|&(first, second)| BoundaryPoint {
                first,
                second,
                omega: 1.0,
                turning: [0.0; 2],
                measure: Measure::CycleFold {
                    amplitude: 1.0,
                    cusp: None,
                },
            })
            .collect(),
        crossings: Vec::new(),
        ends: [CurveEnd::Closed, CurveEnd::Closed],
        seed: (0.0, 0.0),
    }
}

/// The unit square.
pub const UNIT: Window = Window {
    first: [0.0, 1.0],
    second: [0.0, 1.0],
};

/// An open curve through the given plane points, leaving the window at both
/// ends, with its crossings of `lines` (located on its segments).
pub fn open_curve(points: &[(f64, f64)], lines: &[f64]) -> Boundary {
    let mut c = curve(points);
    let (first, last) = (points[0], points[points.len() - 1]);
    c.ends = [
        CurveEnd::Edge {
            first: first.0,
            second: first.1,
        },
        CurveEnd::Edge {
            first: last.0,
            second: last.1,
        },
    ];
    for &line in lines {
        for w in points.windows(2) {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            if (y0 - line) * (y1 - line) <= 0.0 && y0 != y1 {
                let t = (line - y0) / (y1 - y0);
                c.crossings.push(Crossing {
                    line,
                    first: x0 + t * (x1 - x0),
                });
                break;
            }
        }
    }
    c
}
