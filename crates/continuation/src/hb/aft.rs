//! The time grid of alternating frequency-time: synthesis of samples from Fourier
//! coefficients and projection of samples back onto them.

use std::f64::consts::PI;

/// Synthesis `E` (samples x block) and projection `P` (block x samples) matrices
/// on `samples` equidistant phases of one period.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Number of time samples.
    pub samples: usize,
    /// Coefficients per degree of freedom, `2n + 1`.
    pub block: usize,
    /// Harmonics `0..=2n` of the wide projection, `4n + 1` coefficients.
    pub wide: usize,
    /// `E[h * samples + j]`: basis function `h` (1, cos t, sin t, cos 2t, ...)
    /// at phase `j`, a function's samples contiguous (a synthesis runs over the
    /// functions, adding each to every sample).
    pub synthesis: Vec<f64>,
    /// `P[j * wide + h]`: the quadrature weight projecting sample j on basis
    /// function `h` of the harmonics `0..=2n`, a sample's weights contiguous (a
    /// projection runs over the samples, adding each to every coefficient).
    /// The first `block` of a sample's weights project onto the retained
    /// harmonics; all `wide` are exact for the Jacobian samples `dN/du`, whose
    /// harmonics, with those up to `2n` they are multiplied by, stay below the
    /// aliasing limit.
    pub projection: Vec<f64>,
}

impl Grid {
    /// The grid that makes AFT exact for polynomial terms of total degree `degree`
    /// with `harmonics` harmonics: products hold harmonics up to `degree * n`, and
    /// none of them aliases onto a retained one when `samples > (degree + 1) n`.
    pub fn new(harmonics: usize, degree: usize) -> Self {
        let samples = (degree.max(1) + 1) * harmonics + 1;
        let block = 2 * harmonics + 1;
        let wide = 4 * harmonics + 1;
        let mut synthesis = vec![0.0; samples * block];
        let mut projection = vec![0.0; samples * wide];
        let inv = 1.0 / samples as f64;
        for j in 0..samples {
            let tau = 2.0 * PI * j as f64 * inv;
            synthesis[j] = 1.0;
            let weights = &mut projection[j * wide..(j + 1) * wide];
            weights[0] = inv;
            for k in 1..=2 * harmonics {
                let (s, c) = (k as f64 * tau).sin_cos();
                weights[2 * k - 1] = 2.0 * c * inv;
                weights[2 * k] = 2.0 * s * inv;
                if k <= harmonics {
                    synthesis[(2 * k - 1) * samples + j] = c;
                    synthesis[2 * k * samples + j] = s;
                }
            }
        }
        Self {
            samples,
            block,
            wide,
            synthesis,
            projection,
        }
    }

    /// `out[j] = scale * sum_h E[h][j] coefficients[h]`: the samples of a
    /// series, its terms added in order (from `-0.0`, as `Iterator::sum`).
    pub fn synthesize(&self, coefficients: &[f64], scale: f64, out: &mut [f64]) {
        out.fill(-0.0);
        for (&c, basis) in coefficients
            .iter()
            .zip(self.synthesis.chunks_exact(self.samples))
        {
            for (o, &e) in out.iter_mut().zip(basis) {
                *o += e * c;
            }
        }
        for o in out.iter_mut() {
            *o *= scale;
        }
    }

    /// `out[h] = sum_j P[h][j] values(j)` for the first `out.len()` basis
    /// functions, the samples added in order (from `-0.0`, as `Iterator::sum`).
    pub fn project(&self, values: impl Fn(usize) -> f64, out: &mut [f64]) {
        out.fill(-0.0);
        for j in 0..self.samples {
            let v = values(j);
            let weights = &self.projection[j * self.wide..j * self.wide + out.len()];
            for (o, &w) in out.iter_mut().zip(weights) {
                *o += w * v;
            }
        }
    }
}
