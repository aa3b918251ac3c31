//! Maps from world coordinates to screen pixels, for [`reduce`](crate::reduce): a 2D affine
//! view and the 3D view's turntable camera (orthographic or perspective).
//!
//! Screen coordinates are CSS pixels with `y` down, as canvas and SVG want them. A map also gives
//! each point a *layer*: the 3D view draws its segments in depth slices (nearer slices wider and
//! more opaque), and a reduced segment must not join points of two slices.

use crate::error::{Error, Result};

/// Where a point lands: pixel position and layer (depth slice; 0 for flat views). A point that
/// cannot be drawn has a non-finite position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenPoint {
    /// Pixels to the right.
    pub x: f64,
    /// Pixels down.
    pub y: f64,
    /// Drawing layer: segments whose ends share a layer are drawn in one style.
    pub layer: u32,
}

/// A map from points of `DIM` coordinates to the screen.
pub trait ScreenMap {
    /// Coordinates per point.
    const DIM: usize;

    /// Where `point` (`DIM` coordinates) lands; NaN coordinates when it cannot be drawn (at or
    /// behind the eye of a perspective camera). Non-finite input gives a non-finite position.
    fn map(&self, point: &[f64]) -> ScreenPoint;

    /// A bound `L` with `|map(p) - map(q)| <= L |p - q|` for all points, if the map is linear
    /// (it lets [`reduce`](crate::reduce) pass over most points without mapping them).
    fn lipschitz(&self) -> Option<f64> {
        None
    }

    /// A world distance from `point` within which every point is in its layer.
    fn layer_reach(&self, _point: &[f64]) -> f64 {
        f64::INFINITY
    }

    /// For a linear map of three coordinates to two, a unit vector `n` of its kernel: `map(p + s n)`
    /// lands on the pixel of `map(p)` for every `s` (the layer aside). The orthographic camera's
    /// view direction. It lets [`reduce`](crate::reduce) pass over points that move mostly in
    /// depth, which a ball around the last kept point would not (a ball is no wider in depth).
    fn view_axis(&self) -> Option<[f64; 3]> {
        None
    }
}

/// The operator norm of the 2 x `n` matrix with rows `r` and `s`, a little above it: the square
/// root of the larger eigenvalue of `[[r.r, r.s], [r.s, s.s]]`.
fn operator_norm(r: &[f64], s: &[f64]) -> f64 {
    let dot = |u: &[f64], v: &[f64]| u.iter().zip(v).map(|(a, b)| a * b).sum::<f64>();
    let (a, b, c) = (dot(r, r), dot(r, s), dot(s, s));
    let largest = (a + c) / 2.0 + (((a - c) / 2.0).powi(2) + b * b).sqrt();
    largest.sqrt() * (1.0 + 1e-12) + f64::MIN_POSITIVE
}

/// A 2D affine view `(x, y) -> (a x + c y + e, b x + d y + f)`, coefficients `[a, b, c, d, e, f]`
/// in the order of kurbo's `Affine` and of the canvas `setTransform(a, b, c, d, e, f)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine(pub [f64; 6]);

impl Affine {
    /// The playground's view: `x` scaled by `k` and shifted by `dx`, `y` flipped (world `y` up,
    /// screen `y` down): `(x, y) -> (dx + k x, dy - k y)`.
    pub fn flip_y(k: f64, dx: f64, dy: f64) -> Affine {
        Affine([k, 0.0, 0.0, -k, dx, dy])
    }
}

impl ScreenMap for Affine {
    const DIM: usize = 2;

    #[inline(always)]
    fn map(&self, p: &[f64]) -> ScreenPoint {
        let [a, b, c, d, e, f] = self.0;
        ScreenPoint { x: a * p[0] + c * p[1] + e, y: b * p[0] + d * p[1] + f, layer: 0 }
    }

    fn lipschitz(&self) -> Option<f64> {
        let [a, b, c, d, ..] = self.0;
        Some(operator_norm(&[a, c], &[b, d]))
    }
}

/// The 3D view's camera: world point `p` goes to view coordinates `(u, v, w) = R (p - c)`
/// (`u` right, `v` up, `w` toward the viewer), then to pixels
/// `(cx + s f u, cy - s f v)` with `f = 1` (orthographic) or `f = E / (E - w)` (perspective,
/// eye at `w = E`), and to depth slice `min(S - 1, floor(S clamp((w / r + 1) / 2, 0, 1)))`.
///
/// The operations and their order are those of the web view's own projector, so that a point's
/// slice here is the slice the page gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    rotation: [f64; 9],
    center: [f64; 3],
    scale: f64,
    origin: [f64; 2],
    eye: Option<f64>,
    radius: f64,
    layers: u32,
}

impl Camera {
    /// A camera from its world-to-view `rotation` (row-major), the scene `center` and `radius`
    /// (depth is `w / radius`), pixels per world unit `scale`, the pixel `origin` of the centre,
    /// the eye distance `eye` (world units) for perspective or `None`, and the number of depth
    /// slices `layers` (at least 1).
    pub fn new(
        rotation: [f64; 9],
        center: [f64; 3],
        radius: f64,
        scale: f64,
        origin: [f64; 2],
        eye: Option<f64>,
        layers: u32,
    ) -> Result<Camera> {
        let finite = rotation.iter().chain(&center).chain(&origin).chain([&radius, &scale]).all(|v| v.is_finite());
        if !finite || eye.is_some_and(|e| !e.is_finite()) {
            return Err(Error::OutOfRange { what: "camera", detail: "every number must be finite".into() });
        }
        if radius <= 0.0 || layers == 0 {
            return Err(Error::OutOfRange {
                what: "camera",
                detail: format!("needs a positive radius and at least one depth slice, got {radius} and {layers}"),
            });
        }
        Ok(Camera { rotation, center, scale, origin, eye, radius, layers })
    }
}

impl ScreenMap for Camera {
    const DIM: usize = 3;

    #[inline(always)]
    fn map(&self, p: &[f64]) -> ScreenPoint {
        let m = &self.rotation;
        let (a, b, c) = (p[0] - self.center[0], p[1] - self.center[1], p[2] - self.center[2]);
        let u = m[0] * a + m[1] * b + m[2] * c;
        let v = m[3] * a + m[4] * b + m[5] * c;
        let w = m[6] * a + m[7] * b + m[8] * c;
        let f = match self.eye {
            None => 1.0,
            Some(eye) => {
                let gap = eye - w;
                // The web view's own cut-off for points too near the eye.
                if gap > 1e-9 {
                    eye / gap
                } else {
                    f64::NAN
                }
            }
        };
        let x = self.origin[0] + self.scale * f * u;
        let y = self.origin[1] - self.scale * f * v;
        let nearness = ((w / self.radius + 1.0) / 2.0).clamp(0.0, 1.0);
        let slices = f64::from(self.layers);
        // `as` truncates, which is the page's floor for these non-negative values.
        let layer = ((nearness * slices) as u32).min(self.layers - 1);
        ScreenPoint { x, y, layer }
    }

    /// Orthographic only: the perspective divide is not linear.
    fn lipschitz(&self) -> Option<f64> {
        let m = &self.rotation;
        self.eye.is_none().then(|| operator_norm(&m[0..3], &m[3..6]) * self.scale.abs())
    }

    /// Orthographic only: `(r0 x r1) / |r0 x r1|` for the rotation's rows `r0` (`u`) and `r1` (`v`),
    /// orthogonal to both, so that the screen position `s (r0 . p, -r1 . p)` does not move along it.
    fn view_axis(&self) -> Option<[f64; 3]> {
        let m = &self.rotation;
        let n = [m[1] * m[5] - m[2] * m[4], m[2] * m[3] - m[0] * m[5], m[0] * m[4] - m[1] * m[3]];
        let length = n.iter().map(|c| c * c).sum::<f64>().sqrt();
        (self.eye.is_none() && length.is_normal()).then(|| n.map(|c| c / length))
    }

    /// The distance from the point's depth `w` to the nearest slice boundary
    /// `w = r (2 k / S - 1)`, `0 < k < S`, over the length of the depth row (which bounds how
    /// fast `w` changes), less a margin for the rounding of the slice computation.
    fn layer_reach(&self, p: &[f64]) -> f64 {
        if self.layers == 1 {
            return f64::INFINITY;
        }
        let m = &self.rotation;
        let w = m[6] * (p[0] - self.center[0]) + m[7] * (p[1] - self.center[1]) + m[8] * (p[2] - self.center[2]);
        let slices = f64::from(self.layers);
        let position = (w / self.radius + 1.0) / 2.0 * slices;
        let k = position.round().clamp(1.0, slices - 1.0);
        let gap = (position - k).abs() * 2.0 * self.radius / slices - 1e-9 * self.radius;
        let row = (m[6] * m[6] + m[7] * m[7] + m[8] * m[8]).sqrt();
        (gap / row).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn affine_flips_y() {
        let p = Affine::flip_y(10.0, 100.0, 50.0).map(&[1.0, 2.0]);
        assert_eq!((p.x, p.y, p.layer), (110.0, 30.0, 0));
        assert!(Affine::flip_y(1.0, 0.0, 0.0).map(&[f64::NAN, 0.0]).x.is_nan());
    }

    #[test]
    fn camera_slices_by_depth_and_hides_what_is_behind_the_eye() {
        // Front view: x -> u, z -> v, -y -> w.
        let front = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0];
        let ortho = Camera::new(front, [0.0; 3], 1.0, 100.0, [200.0, 150.0], None, 20).unwrap();
        let near = ortho.map(&[0.5, -1.0, 0.25]);
        assert_eq!((near.x, near.y, near.layer), (250.0, 125.0, 19));
        assert_eq!(ortho.map(&[0.0, 1.0, 0.0]).layer, 0);
        assert_eq!(ortho.map(&[0.0, 0.0, 0.0]).layer, 10);
        let persp = Camera::new(front, [0.0; 3], 1.0, 100.0, [0.0, 0.0], Some(3.5), 20).unwrap();
        assert!(persp.map(&[0.0, -3.5, 0.0]).x.is_nan(), "at the eye");
        assert!(persp.map(&[0.0, -5.0, 0.0]).y.is_nan(), "behind it");
        let p = persp.map(&[1.0, -1.75, 0.0]);
        assert!((p.x - 200.0).abs() < 1e-12, "twice as large halfway to the eye");
        assert!(Camera::new(front, [0.0; 3], 0.0, 1.0, [0.0; 2], None, 20).is_err());
        assert!(Camera::new(front, [f64::NAN, 0.0, 0.0], 1.0, 1.0, [0.0; 2], None, 20).is_err());
        assert!(Camera::new(front, [0.0; 3], 1.0, 1.0, [0.0; 2], Some(f64::INFINITY), 20).is_err());
        assert!(Camera::new(front, [0.0; 3], 1.0, 1.0, [0.0; 2], None, 0).is_err());
    }
}
