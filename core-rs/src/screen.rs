//! Maps from world coordinates to screen pixels, for [`reduce`](crate::reduce): a 2D affine
//! view and the 3D view's turntable camera (orthographic or perspective).
//!
//! Screen coordinates are CSS pixels with `y` down, as canvas and SVG want them. A map also gives
//! each point a *layer*: the 3D view draws its segments in depth slices (nearer slices wider and
//! more opaque), and a reduced segment must not join points of two slices.

use crate::error::{number_text, Error, Result};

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

/// A neighbourhood of a point `e` (three coordinates) as linear forms: the points `p` with
/// `(a . d)^2 + (b . d)^2 <= radius2` and `|depth . d| <= reach`, for `d = p - e` and `[a, b]` =
/// `across`. What [`ScreenMap::neighbourhood`] gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Neighbourhood {
    /// The rows `a` and `b`, across the line of sight.
    pub across: [[f64; 3]; 2],
    /// The bound on `(a . d)^2 + (b . d)^2`.
    pub radius2: f64,
    /// The row along the line of sight.
    pub depth: [f64; 3],
    /// The bound on `|depth . d|`.
    pub reach: f64,
}

/// A map from points of `DIM` coordinates to the screen.
pub trait ScreenMap {
    /// Coordinates per point.
    const DIM: usize;

    /// Where `point` (`DIM` coordinates) lands; NaN coordinates when it cannot be drawn (at or
    /// behind the eye of a perspective camera). Non-finite input gives a non-finite position.
    fn map(&self, point: &[f64]) -> ScreenPoint;

    /// Why the map cannot place points, if it cannot: a NaN or infinite coefficient puts every
    /// point at NaN, and a reduction for it would keep a few points of its choosing.
    fn check(&self) -> Result<()> {
        Ok(())
    }

    /// A bound `L` with `|map(p) - map(q)| <= L |p - q|` for all points, if the map is linear
    /// (it lets [`reduce`](crate::reduce) pass over most points without mapping them).
    fn lipschitz(&self) -> Option<f64> {
        None
    }

    /// A world distance from `point` within which every point is in its layer.
    fn layer_reach(&self, _point: &[f64]) -> f64 {
        f64::INFINITY
    }

    /// The size of the terms the map sums to place `point` at `at` (a linear map, Lipschitz
    /// constant `lipschitz`): its rounding is a few units in the last place of that, which a
    /// world-space shortcut of [`reduce`](crate::reduce) keeps out of its pixels. By default
    /// `|x| + |y| + 2 L |point|_1`, which bounds the terms of `a x + b y + e`, say, as
    /// `e = x - a x - b y`.
    fn magnitude(&self, point: &[f64], at: ScreenPoint, lipschitz: f64) -> f64 {
        at.x.abs() + at.y.abs() + 2.0 * lipschitz * abs_sum(point)
    }

    /// For a map of three coordinates: a neighbourhood of `point` whose points all land within
    /// `pixels` of it on screen, and in its layer (in real arithmetic), if the map can give one. It
    /// lets [`reduce`](crate::reduce) pass over the points in it without mapping them; a camera's
    /// is long in depth, where a ball of the Lipschitz bound's radius is no longer than wide.
    fn neighbourhood(&self, _point: &[f64], _pixels: f64) -> Option<Neighbourhood> {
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

    fn check(&self) -> Result<()> {
        if self.0.iter().all(|v| v.is_finite()) {
            return Ok(());
        }
        Err(Error::OutOfRange { what: "view", detail: "every number of the affine map must be finite".into() })
    }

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
    /// The longest row of the rotation and the depth row's length, when the rotation is far from
    /// singular with rows of about one length (what [`ScreenMap::neighbourhood`] needs; made once).
    rows: Option<(f64, f64)>,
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
                detail: format!(
                    "needs a positive radius and at least one depth slice, got {} and {layers}",
                    number_text(radius)
                ),
            });
        }
        Ok(Camera { rotation, center, scale, origin, eye, radius, layers, rows: conditioned_rows(&rotation) })
    }
}

/// The longest row of `m` and the length of its last one, if `|det m| >= |r0| |r1| |r2| / 2` and
/// no row is under half the longest (false for NaN).
fn conditioned_rows(m: &[f64; 9]) -> Option<(f64, f64)> {
    let norm = |r: &[f64]| r.iter().map(|c| c * c).sum::<f64>().sqrt();
    let (n0, n1, n2) = (norm(&m[0..3]), norm(&m[3..6]), norm(&m[6..9]));
    let det =
        m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
    let row_max = n0.max(n1).max(n2);
    let conditioned = det.abs() >= 0.5 * n0 * n1 * n2 && n0.min(n1).min(n2) >= 0.5 * row_max;
    conditioned.then_some((row_max, n2))
}

/// `|v|_1`.
fn abs_sum(v: &[f64]) -> f64 {
    v.iter().map(|c| c.abs()).sum()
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

    /// The default's terms with the scene centre's too (`p - c` is rounded before the rotation).
    fn magnitude(&self, p: &[f64], at: ScreenPoint, lipschitz: f64) -> f64 {
        at.x.abs() + at.y.abs() + 2.0 * lipschitz * (abs_sum(p) + abs_sum(&self.center))
    }

    /// With `(u, v, w) = R (p - c)` and `d = p - e`, the offsets `du = r0 . d`, `dv = r1 . d` and
    /// `dw = r2 . d` are linear in `d` (rows `r0`, `r1`, `r2` of `R`).
    ///
    /// - Orthographic: the pixel moves `|s| |(du, dv)|`, so `a = r0`, `b = r1` and
    ///   `radius = pixels / |s|`.
    /// - Perspective (`g = E - w`, `g0` that of `e`, at least `E / 8`):
    ///   `E u / g - E u0 / g0 = (E / g) (du + (u0 / g0) dw)`, so `a = r0 + (u0 / g0) r2` and
    ///   `b = r1 + (v0 / g0) r2`; with `|dw| <= reach <= g0 / 2`, `g >= g0 - reach`, which gives
    ///   `radius = pixels (g0 - reach) / (|s| E)`.
    ///
    /// `reach` is at most the depth to the nearest slice boundary and `1e4` times the radius, and
    /// the rotation must be far from singular (`|det R| >= |r0| |r1| |r2| / 2`, no row under half
    /// the longest): the rounding of the forms then stays a tiny fraction of the radius. The
    /// view's rotations are orthonormal. A margin for the map's own rounding, relative to its
    /// terms, comes off `pixels` first.
    fn neighbourhood(&self, p: &[f64], pixels: f64) -> Option<Neighbourhood> {
        let m = &self.rotation;
        let (r0, r1, r2) = ([m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]);
        let dot = |r: &[f64; 3], q: [f64; 3]| r[0] * q[0] + r[1] * q[1] + r[2] * q[2];
        let (row_max, n2) = self.rows?;
        if !(pixels > 0.0 && pixels.is_finite()) {
            return None;
        }
        let q = [p[0] - self.center[0], p[1] - self.center[1], p[2] - self.center[2]];
        let (u, v, w) = (dot(&r0, q), dot(&r1, q), dot(&r2, q));
        let slab = self.slab(w);
        let scale = self.scale.abs();
        // The largest magnification `f` in the neighbourhood, how far it reaches in depth, and
        // the rows across the line of sight.
        let (f_max, reach, across) = match self.eye {
            None => (1.0, slab.min(1e4 * pixels / scale), [r0, r1]),
            Some(eye) => {
                let g0 = eye - w;
                // Well in front of the eye (`f <= 16`), so that every point of it is drawn (the
                // map's cut-off is `g > 1e-9`) and the divide is well conditioned.
                if !(g0 >= eye / 8.0 && g0 > 4e-9) {
                    return None;
                }
                let reach = slab.min(g0 / 2.0);
                let f_max = eye / (g0 - reach);
                let (alpha, beta) = (u / g0, v / g0);
                let a = [r0[0] + alpha * r2[0], r0[1] + alpha * r2[1], r0[2] + alpha * r2[2]];
                let b = [r1[0] + beta * r2[0], r1[1] + beta * r2[1], r1[2] + beta * r2[2]];
                (f_max, reach.min(1e4 * pixels / (scale * f_max)), [a, b])
            }
        };
        // The map's rounding is a few units in the last place of its terms, the origin and
        // `|s| f (R (p - c))` for the points of the neighbourhood: kept out of the pixels.
        // (`reach / |r2|` is how far the neighbourhood reaches in the world along the depth row.)
        let extent = abs_sum(p) + abs_sum(&self.center) + 3.0 * reach / n2;
        let terms = self.origin[0].abs() + self.origin[1].abs() + scale * f_max * row_max * extent;
        let radius = (pixels - 1e-12 * terms) / (scale * f_max);
        (radius > 0.0 && radius.is_finite() && reach > 0.0).then_some(Neighbourhood {
            across,
            radius2: radius * radius,
            depth: r2,
            reach,
        })
    }

    /// The distance from the point's depth `w` to the nearest slice boundary
    /// `w = r (2 k / S - 1)`, `0 < k < S`, over the length of the depth row (which bounds how
    /// fast `w` changes), less a margin for the rounding of the slice computation.
    fn layer_reach(&self, p: &[f64]) -> f64 {
        let m = &self.rotation;
        let w = m[6] * (p[0] - self.center[0]) + m[7] * (p[1] - self.center[1]) + m[8] * (p[2] - self.center[2]);
        let row = (m[6] * m[6] + m[7] * m[7] + m[8] * m[8]).sqrt();
        (self.slab(w) / row).max(0.0)
    }
}

impl Camera {
    /// How far the depth `w` may move and stay in its slice: the distance to the nearest slice
    /// boundary `w = r (2 k / S - 1)`, `0 < k < S`, less a margin for the rounding of the slice
    /// computation (never negative; infinite for one slice).
    fn slab(&self, w: f64) -> f64 {
        if self.layers == 1 {
            return f64::INFINITY;
        }
        let slices = f64::from(self.layers);
        let position = (w / self.radius + 1.0) / 2.0 * slices;
        let k = position.round().clamp(1.0, slices - 1.0);
        ((position - k).abs() * 2.0 * self.radius / slices - 1e-9 * self.radius).max(0.0)
    }
}

/// The solution `x` of `rows x = rhs` by Cramer's rule (tests only).
#[cfg(test)]
pub(crate) fn solve3(rows: [[f64; 3]; 3], rhs: [f64; 3]) -> [f64; 3] {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let whole = det(rows);
    std::array::from_fn(|j| {
        let mut m = rows;
        for (r, row) in m.iter_mut().enumerate() {
            row[j] = rhs[r];
        }
        det(m) / whole
    })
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

    /// Every point of a camera's neighbourhood lands within the pixels asked for and in the
    /// point's slice: points on its boundary and corners, turned views, both projections.
    #[test]
    fn a_camera_neighbourhood_holds_what_it_says() {
        let (yaw, pitch) = (0.7f64, -0.4f64);
        let (cy, sy, cp, sp) = (yaw.cos(), yaw.sin(), pitch.cos(), pitch.sin());
        let rotation = [cy, sy, 0.0, -sp * -sy, -sp * cy, cp, cp * -sy, cp * cy, sp];
        for eye in [None, Some(3.5)] {
            let camera = Camera::new(rotation, [0.1, 0.0, -0.2], 1.0, 150.0, [160.0, 120.0], eye, 20).unwrap();
            for e in [[0.3, -0.2, 0.5], [-0.6, 0.1, 0.05], [0.0, 0.0, 0.0]] {
                let at = camera.map(&e);
                let hood = camera.neighbourhood(&e, 0.25).expect("a neighbourhood");
                assert!(hood.reach > 0.0 && hood.radius2 > 0.0);
                // Offsets with a . d and b . d on the radius and w . d at +-reach.
                let rows = [hood.across[0], hood.across[1], hood.depth];
                let radius = hood.radius2.sqrt();
                for k in 0..16 {
                    let angle = std::f64::consts::TAU * f64::from(k) / 16.0;
                    for depth in [-hood.reach, 0.0, hood.reach] {
                        let t = [radius * angle.cos(), radius * angle.sin(), depth];
                        let d = solve3(rows, t);
                        let p = camera.map(&[e[0] + d[0], e[1] + d[1], e[2] + d[2]]);
                        let moved = (p.x - at.x).hypot(p.y - at.y);
                        assert!(moved <= 0.25 * (1.0 + 1e-6), "{eye:?} {e:?}: moved {moved}");
                        assert_eq!(p.layer, at.layer, "{eye:?} {e:?}");
                    }
                }
            }
        }
    }
}
