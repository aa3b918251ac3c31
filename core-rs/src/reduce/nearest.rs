//! The hover search of a view, done where the full polyline is (the page draws reduced ones).

use crate::error::{number_text, Error, Result};
use crate::screen::ScreenMap;

/// The point of `coords` whose screen position is nearest to `(x, y)`, if one is closer than
/// `tolerance` pixels: its index and squared distance. The first of equally near points wins.
///
/// This is the hover search of a view, done where the full polyline is (the page draws reduced
/// ones): `|map(p) - (x, y)|^2 < tolerance^2`, smallest first.
pub fn nearest<M: ScreenMap>(coords: &[f64], map: &M, x: f64, y: f64, tolerance: f64) -> Result<Option<(usize, f64)>> {
    if coords.len() % M::DIM != 0 {
        return Err(Error::RaggedBuffer { len: coords.len(), dim: M::DIM });
    }
    if !(x.is_finite() && y.is_finite() && tolerance.is_finite() && tolerance >= 0.0) {
        return Err(Error::OutOfRange {
            what: "screen position",
            detail: format!(
                "({}, {}) within {} px: every number must be finite, the tolerance >= 0",
                number_text(x),
                number_text(y),
                number_text(tolerance)
            ),
        });
    }
    let mut best = None;
    let mut best2 = tolerance * tolerance;
    for (i, point) in coords.chunks_exact(M::DIM).enumerate() {
        let p = map.map(point);
        let (dx, dy) = (p.x - x, p.y - y);
        let d2 = dx * dx + dy * dy;
        if d2 < best2 {
            best2 = d2;
            best = Some((i, d2));
        }
    }
    Ok(best)
}
