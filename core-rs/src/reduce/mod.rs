//! Screen reduction: the few points of a dense polyline that a screen can show.
//!
//! A refined curve has millions of points; its picture has a few thousand pixels along it.
//! [`reduce`] keeps a subsequence of the points (their indices too, so that a kept point can be
//! traced back to the full polyline) whose polyline draws the same picture to within a tolerance
//! `t` in pixels, in one pass, O(n), allocating nothing but the output:
//!
//! 1. **Radial sub-sampling** with radius `e = t / 4`: a point within `e` of the last sub-sample
//!    is passed over. Every point (and segment) of the full polyline is then within `e` of the
//!    sub-sampled one and vice versa. Most points of a dense curve end here, after one squared
//!    distance: for a linear map (Lipschitz constant `L`) in world coordinates, four points at a
//!    time, within a radius `r / L` that implies near, on screen and in the same layer, without
//!    being projected; then, for a camera (orthographic or perspective), within a neighbourhood
//!    long along the line of sight (as long as the depth slice allows) given by three linear
//!    forms ([`ScreenMap::neighbourhood`](crate::ScreenMap::neighbourhood)), where a curve running
//!    in depth stays near on screen long after it left the ball; otherwise on screen.
//! 2. **A sleeve of half-width `t - e`** around each kept segment (the cone method of Zhao and
//!    Saalfeld's sleeve fitting): from the last kept point `A`, every sub-sample `q` farther than
//!    `t - e` from `A` narrows the cone of directions in which a segment from `A` passes within
//!    `t - e` of `q`. A candidate end `C` is valid when its direction lies in the cone of the
//!    sub-samples before it and it is at least as far from `A` as each of them (so each projects
//!    inside the segment). When the next sub-sample is not valid, the last valid one is kept and
//!    becomes `A`. The sub-sampled polyline between `A` and `C` then lies in the sleeve of `AC`,
//!    and as it runs from one end of the sleeve to the other, every point of `AC` is within
//!    `t - e` of it: the Hausdorff distance of the two is at most `t - e`.
//! 3. **Runs outside the viewport**: consecutive points strictly beyond one edge of the viewport
//!    grown by a margin (a half-plane, convex) draw nothing in it; the run is replaced by its
//!    first and last points, whose segment lies in the same half-plane. For a linear map, the
//!    points within `depth / L` in the world of a point `depth` pixels beyond those edges go on
//!    with the run without being projected.
//!
//! By the triangle inequality for the Hausdorff distance, the reduced and the full polylines are
//! within `t` of each other, restricted to the grown viewport. The first and last points are
//! always kept (so a closed polygon's closing edge is unchanged), and so are both ends of every
//! segment that changes layer (the 3D view's depth slices) or touches a point that cannot be drawn
//! (behind the eye, or not finite): those segments are drawn exactly as before.
//!
//! Dashed lines also need the arc length: with a finite `length_error` a segment is kept only
//! while the sub-sampled arc it replaces is at most `1 + length_error` times its length, so dash
//! phases drift by at most that fraction of the length drawn so far.

mod nearest;
mod pass;
#[cfg(test)]
mod tests;

pub use nearest::nearest;

use crate::error::{number_text, Error, Result};
use crate::screen::ScreenMap;
use pass::{Pass, MAX_MAP_DIM};

/// The screen a polyline is reduced for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Screen {
    /// Viewport width in pixels: `x` from 0 to `width` shows.
    pub width: f64,
    /// Viewport height in pixels: `y` from 0 to `height` shows.
    pub height: f64,
    /// Pixels beyond each edge that still show (half the widest stroke, antialiasing, a halo).
    pub margin: f64,
    /// Largest distance in pixels between the reduced and the full polyline (Hausdorff).
    pub tolerance: f64,
    /// Largest relative excess of the replaced arc over the kept segment; infinite for solid lines.
    pub length_error: f64,
}

impl Screen {
    /// A viewport with the default tolerance of half a pixel, a margin of 8 pixels and no
    /// constraint on arc length.
    pub fn new(width: f64, height: f64) -> Screen {
        Screen { width, height, margin: 8.0, tolerance: 0.5, length_error: f64::INFINITY }
    }

    fn check(&self) -> Result<()> {
        let bad = |detail: String| Err(Error::OutOfRange { what: "screen", detail });
        if !(self.width.is_finite() && self.height.is_finite() && self.width >= 0.0 && self.height >= 0.0) {
            let (w, h) = (number_text(self.width), number_text(self.height));
            return bad(format!("width and height must be finite and >= 0, got {w} x {h}"));
        }
        if !(self.margin.is_finite() && self.margin >= 0.0) {
            return bad(format!("the margin must be finite and >= 0, got {}", number_text(self.margin)));
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            let tolerance = number_text(self.tolerance);
            return bad(format!("the tolerance must be a finite number of pixels > 0, got {tolerance}"));
        }
        if self.length_error.is_nan() || self.length_error < 0.0 {
            return bad(format!("the length error must be >= 0 (or infinite), got {}", number_text(self.length_error)));
        }
        Ok(())
    }
}

/// The kept points of a reduction: their indices in the full polyline and their coordinates.
///
/// Reused across calls: its buffers only grow.
#[derive(Clone, Debug, Default)]
pub struct Reduced {
    indices: Vec<u32>,
    coords: Vec<f64>,
    /// Coordinate-wise least and greatest of the points left out in runs outside the viewport.
    outside: Option<([f64; MAX_MAP_DIM], [f64; MAX_MAP_DIM])>,
}

impl Reduced {
    /// An empty reduction.
    pub fn new() -> Reduced {
        Reduced::default()
    }

    /// Indices of the kept points in the full polyline, increasing.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// Coordinates of the kept points (as given, not projected), one point after another.
    pub fn coords(&self) -> &[f64] {
        &self.coords
    }

    /// The box (least and greatest coordinates, `dim` of each) of the points left out in runs
    /// beyond the viewport, if any: with the kept points it bounds every point of the polyline,
    /// to within the tolerance on screen (the other points left out are that near the kept ones),
    /// as a view fitted around the whole curve needs.
    pub fn outside_bounds(&self, dim: usize) -> Option<(&[f64], &[f64])> {
        self.outside.as_ref().map(|(lo, hi)| (&lo[..dim.min(MAX_MAP_DIM)], &hi[..dim.min(MAX_MAP_DIM)]))
    }

    /// Number of kept points.
    pub fn len(&self) -> usize {
        self.indices.len()
    }

    /// Whether nothing was kept (an empty polyline).
    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }
}

/// Reduces the polyline `coords` (points of `M::DIM` coordinates) for `screen` as seen through
/// `map`, into `out` (see the module documentation for the guarantee).
pub fn reduce<M: ScreenMap>(coords: &[f64], map: &M, screen: &Screen, out: &mut Reduced) -> Result<()> {
    screen.check()?;
    map.check()?;
    let dim = M::DIM;
    if dim == 0 || dim > MAX_MAP_DIM {
        return Err(Error::OutOfRange {
            what: "map",
            detail: format!("points of {dim} coordinates; a map takes 1 to {MAX_MAP_DIM}"),
        });
    }
    if coords.len() % dim != 0 {
        return Err(Error::RaggedBuffer { len: coords.len(), dim });
    }
    let n = coords.len() / dim;
    if u32::try_from(n).is_err() {
        return Err(Error::OutOfRange {
            what: "points",
            detail: format!("{n} points, at most 2^32 - 1 can be reduced"),
        });
    }
    out.indices.clear();
    out.coords.clear();
    out.outside = None;
    if n == 0 {
        return Ok(());
    }
    let mut pass = Pass::new(coords, map, screen, out);
    match M::DIM {
        1 => pass.run::<1>(),
        2 => pass.run::<2>(),
        3 => pass.run::<3>(),
        _ => pass.run::<MAX_MAP_DIM>(),
    }
    Ok(())
}
