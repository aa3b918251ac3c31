//! Tests of the screen reduction: the picture kept to the tolerance (both Hausdorff directions,
//! by dense sampling), depth slices, arc length, degenerate input and off-screen runs.

use super::*;
use crate::screen::{solve3, Affine, Camera, Neighbourhood, ScreenPoint};
use proptest::prelude::*;

/// Distance from `p` to the segment `ab`.
fn to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 { (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
}

/// A polyline in pixels with a bucket grid of its segments over a rectangle, for distance
/// queries at points of the rectangle.
struct Indexed {
    segments: Vec<((f64, f64), (f64, f64))>,
    rect: (f64, f64, f64, f64),
    cell: f64,
    columns: usize,
    grid: Vec<Vec<usize>>,
}

impl Indexed {
    /// `reach`: distances up to this are answered exactly; farther ones may be "infinite".
    fn new(points: &[(f64, f64)], reach: f64, rect: (f64, f64, f64, f64)) -> Indexed {
        let segments: Vec<_> = points.windows(2).map(|w| (w[0], w[1])).collect();
        let cell = 4.0f64.max(reach);
        let columns = ((rect.2 - rect.0) / cell) as usize + 1;
        let rows = ((rect.3 - rect.1) / cell) as usize + 1;
        let mut grid = vec![Vec::new(); columns * rows];
        let grown = (rect.0 - reach, rect.1 - reach, rect.2 + reach, rect.3 + reach);
        for (s, &(a, b)) in segments.iter().enumerate() {
            // Only the part that can be within `reach` of the rectangle matters.
            let Some((t0, t1)) = clip(a, b, grown) else { continue };
            let at = |t: f64| (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
            let (p, q) = (at(t0), at(t1));
            let cells = |lo: f64, hi: f64, origin: f64, count: usize| {
                let first = ((lo - reach - origin) / cell).floor().max(0.0) as usize;
                let last = (((hi + reach - origin) / cell).floor().max(0.0) as usize).min(count - 1);
                first..=last
            };
            for cx in cells(p.0.min(q.0), p.0.max(q.0), rect.0, columns) {
                for cy in cells(p.1.min(q.1), p.1.max(q.1), rect.1, rows) {
                    grid[cy * columns + cx].push(s);
                }
            }
        }
        Indexed { segments, rect, cell, columns, grid }
    }

    fn distance(&self, p: (f64, f64)) -> f64 {
        let cx = (((p.0 - self.rect.0) / self.cell) as usize).min(self.columns - 1);
        let cy = (((p.1 - self.rect.1) / self.cell) as usize).min(self.grid.len() / self.columns - 1);
        self.grid[cy * self.columns + cx]
            .iter()
            .map(|&s| to_segment(p, self.segments[s].0, self.segments[s].1))
            .fold(f64::INFINITY, f64::min)
    }
}

/// The part of the segment `ab` inside `rect` (x0, y0, x1, y1), as parameters `t0 <= t1` of
/// `a + t (b - a)` (Liang-Barsky), or `None`.
fn clip(a: (f64, f64), b: (f64, f64), rect: (f64, f64, f64, f64)) -> Option<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - rect.0), (dx, rect.2 - a.0), (-dy, a.1 - rect.1), (dy, rect.3 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// The largest distance from a point of `from` inside `rect` to `to`, sampling every segment
/// at most `step` pixels apart (so the true figure is at most `step / 2` more).
fn directed(from: &[(f64, f64)], to: &Indexed, rect: (f64, f64, f64, f64), step: f64) -> f64 {
    let mut worst = 0.0f64;
    let segments: Vec<_> =
        if let [only] = from { vec![(*only, *only)] } else { from.windows(2).map(|w| (w[0], w[1])).collect() };
    for (a, b) in segments {
        let Some((t0, t1)) = clip(a, b, rect) else { continue };
        let length = (t1 - t0) * (a.0 - b.0).hypot(a.1 - b.1);
        let steps = (length / step).ceil().max(1.0) as usize;
        for s in 0..=steps {
            let t = t0 + (t1 - t0) * s as f64 / steps as f64;
            worst = worst.max(to.distance((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))));
        }
    }
    worst
}

fn pixels<M: ScreenMap>(coords: &[f64], map: &M) -> Vec<(f64, f64)> {
    coords.chunks_exact(M::DIM).map(|p| map.map(p)).map(|q| (q.x, q.y)).collect()
}

/// Checks the index map and the picture: both directions of the Hausdorff distance inside the
/// grown viewport within the tolerance (plus the sampling error).
fn check_picture<M: ScreenMap>(
    coords: &[f64],
    map: &M,
    screen: &Screen,
) -> std::result::Result<Reduced, TestCaseError> {
    let mut out = Reduced::new();
    reduce(coords, map, screen, &mut out).unwrap();
    let dim = M::DIM;
    let n = coords.len() / dim;
    prop_assert_eq!(out.coords().len(), out.len() * dim);
    prop_assert!(out.coords().iter().all(|c| c.is_finite()));
    prop_assert_eq!(out.indices().first().copied(), Some(0));
    prop_assert_eq!(out.indices().last().copied(), Some(n as u32 - 1));
    prop_assert!(out.indices().windows(2).all(|w| w[0] < w[1]));
    for (k, &i) in out.indices().iter().enumerate() {
        prop_assert_eq!(&out.coords()[k * dim..(k + 1) * dim], &coords[i as usize * dim..(i as usize + 1) * dim]);
    }
    let (full, kept) = (pixels(coords, map), pixels(out.coords(), map));
    let m = screen.margin;
    let rect = (-m, -m, screen.width + m, screen.height + m);
    let step = 0.02;
    let reach = 2.0 * screen.tolerance;
    let there = directed(&full, &Indexed::new(&kept, reach, rect), rect, step);
    let back = directed(&kept, &Indexed::new(&full, reach, rect), rect, step);
    prop_assert!(there <= screen.tolerance + step, "full to reduced {} > {}", there, screen.tolerance);
    prop_assert!(back <= screen.tolerance + step, "reduced to full {} > {}", back, screen.tolerance);
    Ok(out)
}

/// A random walk whose steps turn by at most `turn` radians: from jagged to smooth.
fn walk(n: usize, step: f64, turn: f64, seed: &[f64]) -> Vec<f64> {
    let (mut x, mut y, mut heading) = (0.0, 0.0, 0.0f64);
    let mut out = Vec::with_capacity(2 * n);
    for i in 0..n {
        out.extend([x, y]);
        heading += turn * seed[i % seed.len()];
        let length = step * (0.2 + seed[(7 * i + 3) % seed.len()].abs());
        x += length * heading.cos();
        y += length * heading.sin();
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The reduced polyline draws the full one's picture to within the tolerance, inside the
    /// viewport grown by its margin, for jagged and smooth curves, partly off screen or not.
    #[test]
    fn the_picture_is_kept_to_the_tolerance(
        n in 2usize..1500,
        step in 0.001f64..3.0,
        turn in prop::sample::select(vec![0.01, 0.1, 1.0, 3.0]),
        seed in prop::collection::vec(-1.0f64..1.0, 1..64),
        zoom in prop::sample::select(vec![0.5, 1.0, 4.0, 30.0]),
        (dx, dy) in (-200.0f64..200.0, -200.0f64..200.0),
        tolerance in prop::sample::select(vec![0.25, 0.5, 1.0]),
        margin in 0.0f64..10.0,
    ) {
        let coords = walk(n, step, turn, &seed);
        let map = Affine::flip_y(zoom, 150.0 + dx, 100.0 + dy);
        let screen = Screen { width: 300.0, height: 200.0, margin, tolerance, length_error: f64::INFINITY };
        check_picture(&coords, &map, &screen)?;
    }

    /// Depth slices: every reduced segment joins points of one slice (or is a segment of the
    /// full polyline), so the 3D view draws it in the style it had.
    #[test]
    fn segments_stay_in_their_depth_slice(
        n in 2usize..1200,
        seed in prop::collection::vec(-1.0f64..1.0, 3..48),
        yaw in -3.2f64..3.2,
        perspective in any::<bool>(),
    ) {
        let coords: Vec<f64> = (0..n)
            .flat_map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let wobble = 0.2 * seed[i % seed.len()] / n as f64;
                [t.cos() + wobble, t.sin(), (2.0 * t).sin() * 0.8]
            })
            .collect();
        let (c, s) = (yaw.cos(), yaw.sin());
        // Turned about z, then the front view (x -> u, z -> v, -y -> w).
        let rotation = [c, -s, 0.0, 0.0, 0.0, 1.0, -s, -c, 0.0];
        let eye = perspective.then_some(3.5 * 1.3);
        let camera = Camera::new(rotation, [0.0; 3], 1.3, 120.0, [160.0, 120.0], eye, 20).unwrap();
        let screen = Screen { width: 320.0, height: 240.0, margin: 4.0, tolerance: 0.5, length_error: f64::INFINITY };
        let out = check_picture(&coords, &camera, &screen)?;
        let layer = |i: usize| camera.map(&coords[3 * i..3 * i + 3]).layer;
        for w in out.indices().windows(2) {
            let (a, b) = (w[0] as usize, w[1] as usize);
            prop_assert!(b == a + 1 || (a..=b).all(|i| layer(i) == layer(a)), "segment {}..{} changes slice", a, b);
        }
    }

    /// With a length error, the reduced arc length of a smooth curve stays within it.
    #[test]
    fn arc_length_is_kept_for_dashes(
        radius in 20.0f64..2000.0,
        n in 1000usize..20000,
        length_error in prop::sample::select(vec![1e-2, 1e-3, 1e-4]),
    ) {
        let coords: Vec<f64> = (0..n)
            .flat_map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                [radius * t.cos(), radius * t.sin()]
            })
            .collect();
        let map = Affine::flip_y(1.0, 0.0, 0.0);
        let big = 2.0 * radius + 10.0;
        let screen = Screen { width: big, height: big, margin: big, tolerance: 0.5, length_error };
        let mut out = Reduced::new();
        reduce(&coords, &map, &screen, &mut out).unwrap();
        let length = |c: &[f64]| c.chunks_exact(2).zip(c.chunks_exact(2).skip(1))
            .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1])).sum::<f64>();
        let (full, kept) = (length(&coords), length(out.coords()));
        prop_assert!(kept <= full && full - kept <= length_error * full, "{} of {}", full - kept, full);
    }
}

/// A map that hides its linearity: every point goes through the exact path.
struct Plain<M>(M);

impl<M: ScreenMap> ScreenMap for Plain<M> {
    const DIM: usize = M::DIM;
    fn map(&self, point: &[f64]) -> ScreenPoint {
        self.0.map(point)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Passing over points in world coordinates (linear maps) keeps exactly the points that
    /// the exact path keeps: skewed affine views and orthographic cameras, near the edges
    /// and the depth slices, and in runs beyond the edges.
    #[test]
    fn the_world_space_shortcut_changes_nothing(
        n in 2usize..3000,
        step in 0.0001f64..0.05,
        seed in prop::collection::vec(-1.0f64..1.0, 1..64),
        matrix in prop::collection::vec(-300.0f64..300.0, 6),
        tolerance in prop::sample::select(vec![0.1, 0.5, 2.0]),
        layers in 1u32..40,
    ) {
        let flat = walk(n, step, 0.3, &seed);
        let screen = Screen { width: 200.0, height: 150.0, margin: 2.0, tolerance, length_error: 1e-3 };
        let affine = Affine([matrix[0], matrix[1], matrix[2], matrix[3], 100.0 + matrix[4] / 10.0, 75.0]);
        let (mut fast, mut exact) = (Reduced::new(), Reduced::new());
        reduce(&flat, &affine, &screen, &mut fast).unwrap();
        reduce(&flat, &Plain(affine), &screen, &mut exact).unwrap();
        prop_assert_eq!(fast.indices(), exact.indices());
        // The box of the points left out beyond the edges too (the world-space runs fill it).
        prop_assert_eq!(fast.outside_bounds(2), exact.outside_bounds(2));
        // The walk lifted into 3D, seen by an orthographic camera with many slices.
        let space: Vec<f64> =
            flat.chunks(2).enumerate().flat_map(|(i, p)| [p[0], p[1], (i as f64 * step * 3.0).sin()]).collect();
        let (c, s) = (matrix[5].cos(), matrix[5].sin());
        let rotation = [c, -s, 0.0, 0.0, 0.0, 1.0, -s, -c, 0.0];
        let scale = matrix[0].abs() + 1.0;
        let camera = Camera::new(rotation, [0.0; 3], 1.0, scale, [100.0, 75.0], None, layers).unwrap();
        reduce(&space, &camera, &screen, &mut fast).unwrap();
        reduce(&space, &Plain(camera), &screen, &mut exact).unwrap();
        prop_assert_eq!(fast.indices(), exact.indices());
        prop_assert_eq!(fast.outside_bounds(3), exact.outside_bounds(3));
    }
}

#[test]
fn a_dense_circle_becomes_a_few_hundred_points() {
    // Radius 200 px: a sleeve of 3/8 px allows chords of about sqrt(8 * 200 * 3/8) = 24 px.
    let n = 1_000_000;
    let coords: Vec<f64> = (0..n)
        .flat_map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    let mut out = Reduced::new();
    let screen = Screen::new(500.0, 500.0);
    reduce(&coords, &Affine::flip_y(200.0, 250.0, 250.0), &screen, &mut out).unwrap();
    assert!(out.len() < 100, "{} points kept", out.len());
    // Zoomed in 1000 times on one part of it: what is off screen collapses.
    reduce(&coords, &Affine::flip_y(200_000.0, 250.0, 250.0 + 200_000.0), &screen, &mut out).unwrap();
    assert!(out.len() < 100, "{} points kept", out.len());
    // Dashes: a length error of 1e-4 needs chords of about sqrt(24 * 1e-4) * 200 = 10 px.
    let dashed = Screen { length_error: 1e-4, ..screen };
    reduce(&coords, &Affine::flip_y(200.0, 250.0, 250.0), &dashed, &mut out).unwrap();
    assert!(out.len() < 250, "{} points kept", out.len());
}

#[test]
fn nearest_point_on_screen() {
    let map = Affine::flip_y(10.0, 0.0, 100.0);
    let coords = [0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 1.0, 0.0];
    // (10, 100) is point 1 (and point 3, later: the first wins).
    assert_eq!(nearest(&coords, &map, 11.0, 100.0, 8.0), Ok(Some((1, 1.0))));
    assert_eq!(nearest(&coords, &map, 50.0, 100.0, 8.0), Ok(None));
    assert_eq!(nearest(&coords, &map, 20.0, 100.0, 0.0), Ok(None), "strictly within the tolerance");
    assert!(nearest(&coords[..3], &map, 0.0, 0.0, 8.0).is_err());
    assert!(nearest(&coords, &map, f64::NAN, 0.0, 8.0).is_err());
}

#[test]
fn degenerate_polylines() {
    let map = Affine::flip_y(10.0, 50.0, 50.0);
    let screen = Screen::new(100.0, 100.0);
    let mut out = Reduced::new();
    reduce(&[], &map, &screen, &mut out).unwrap();
    assert!(out.is_empty());
    reduce(&[1.0, 2.0], &map, &screen, &mut out).unwrap();
    assert_eq!(out.indices(), [0]);
    reduce(&[1.0, 2.0, 1.0, 2.0], &map, &screen, &mut out).unwrap();
    assert_eq!(out.indices(), [0, 1]);
    reduce(&[1.0, 2.0].repeat(1000), &map, &screen, &mut out).unwrap();
    assert_eq!(out.indices(), [0, 999]);
    // Back and forth on a line: the turning points are kept.
    let zigzag: Vec<f64> = (0..3000).flat_map(|i| [f64::from((i % 1000).min(1000 - i % 1000)) * 0.01, 0.0]).collect();
    reduce(&zigzag, &map, &screen, &mut out).unwrap();
    let kept: Vec<f64> = out.coords().chunks(2).map(|p| p[0]).collect();
    assert!(kept.iter().filter(|&&x| x >= 4.99).count() >= 3 && kept.iter().filter(|&&x| x == 0.0).count() >= 3);
    // Not finite, or projected to infinity: kept, with their neighbours, and nothing made up.
    let wild = [0.0, 0.0, 1.0, 1.0, f64::NAN, 0.0, 2.0, 2.0, 1e308, 0.0, 3.0, 3.0, 3.0, 3.1];
    reduce(&wild, &map, &screen, &mut out).unwrap();
    assert_eq!(out.indices(), [0, 1, 2, 3, 4, 5, 6]);
    assert_eq!(reduce(&[1.0, 2.0, 3.0], &map, &screen, &mut out), Err(Error::RaggedBuffer { len: 3, dim: 2 }));
    for bad in [
        Screen { tolerance: 0.0, ..screen },
        Screen { tolerance: f64::NAN, ..screen },
        Screen { width: -1.0, ..screen },
        Screen { margin: f64::INFINITY, ..screen },
        Screen { length_error: -1.0, ..screen },
    ] {
        assert!(matches!(reduce(&[0.0, 0.0], &map, &bad, &mut out), Err(Error::OutOfRange { .. })), "{bad:?}");
    }
}

/// A map of five coordinates (more than a reduction takes).
struct Wide;

impl ScreenMap for Wide {
    const DIM: usize = 5;
    fn map(&self, point: &[f64]) -> ScreenPoint {
        ScreenPoint { x: point[0], y: point[1], layer: 0 }
    }
}

#[test]
fn a_map_of_too_many_coordinates_is_refused() {
    let mut out = Reduced::new();
    let result = reduce(&[0.0; 10], &Wide, &Screen::new(10.0, 10.0), &mut out);
    assert!(matches!(result, Err(Error::OutOfRange { what: "map", .. })), "{result:?}");
}

#[test]
fn a_view_that_is_not_finite_is_refused() {
    // It was accepted, every point landed at NaN, and four points were kept.
    let mut out = Reduced::default();
    let coords: Vec<f64> = (0..100).map(f64::from).collect();
    for bad in [f64::NAN, f64::INFINITY] {
        let view = Affine([bad, 0.0, 0.0, 1.0, 0.0, 0.0]);
        let e = reduce(&coords, &view, &Screen::new(100.0, 100.0), &mut out).unwrap_err();
        assert!(e.to_string().contains("must be finite"), "{e}");
    }
    assert!(reduce(&coords, &Affine::flip_y(1.0, 0.0, 100.0), &Screen::new(100.0, 100.0), &mut out).is_ok());
}

#[test]
fn off_screen_runs_keep_their_ends() {
    // Left of the viewport from point 1 to point 8, then back in.
    let xs = [50.0, -20.0, -30.0, -25.0, -40.0, -60.0, -10.0, -15.0, -20.0, 50.0];
    let coords: Vec<f64> = xs.iter().enumerate().flat_map(|(i, &x)| [x, 10.0 * i as f64]).collect();
    let mut out = Reduced::new();
    let screen = Screen { margin: 5.0, ..Screen::new(100.0, 100.0) };
    reduce(&coords, &Affine([1.0, 0.0, 0.0, 1.0, 0.0, 0.0]), &screen, &mut out).unwrap();
    assert_eq!(out.indices(), [0, 1, 8, 9]);
    // What was left out (points 2 to 7, down to x = -60) is in the box beyond the viewport.
    let (lo, hi) = out.outside_bounds(2).unwrap();
    assert!(lo[0] <= -60.0 && lo[1] <= 20.0 && hi[0] >= -25.0 && hi[1] >= 70.0, "{lo:?} {hi:?}");
    reduce(&coords[..4], &Affine([1.0, 0.0, 0.0, 1.0, 0.0, 0.0]), &screen, &mut out).unwrap();
    assert!(out.outside_bounds(2).is_none());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A camera's neighbourhood, long in depth, keeps exactly the points that the exact path
    /// keeps, for curves that run mostly along the line of sight (which it passes over), seen
    /// orthographically through turned, skewed and unevenly scaled rotations, with a negative
    /// scale, and in perspective (turned and skewed), with many slices, near the viewport's
    /// edges, and zoomed in 1e5 times far from the scene's centre (large terms, small steps).
    #[test]
    fn the_neighbourhood_along_the_line_of_sight_changes_nothing(
        n in 2usize..3000,
        depth_step in 0.00001f64..0.002,
        wobble in 0.0f64..0.002,
        seed in prop::collection::vec(-1.0f64..1.0, 1..64),
        yaw in -3.2f64..3.2,
        pitch in -1.5f64..1.5,
        skew in prop::collection::vec(-0.5f64..0.5, 9),
        kind in 0usize..6,
        zoom in prop::sample::select(vec![1.0, 1e5]),
        at in prop::collection::vec(-1.2f64..1.2, 2),
        layers in 1u32..40,
        tolerance in prop::sample::select(vec![0.1, 0.5, 2.0]),
    ) {
        let (cy, sy, cp, sp) = (yaw.cos(), yaw.sin(), pitch.cos(), pitch.sin());
        // tilt(pitch) * front * spin(-yaw), as the 3D view makes it; kinds 1 and 5 skew it, 3
        // scales its rows unevenly.
        let mut rotation = [cy, sy, 0.0, -sp * -sy, -sp * cy, cp, cp * -sy, cp * cy, sp];
        if kind == 1 || kind == 5 {
            for (r, s) in rotation.iter_mut().zip(&skew) {
                *r += s;
            }
        }
        if kind == 3 {
            for (k, r) in rotation.iter_mut().enumerate() {
                *r *= [2.0, 1.0, 1e-3][k / 3];
            }
        }
        let eye = (kind == 2 || kind == 5).then_some(3.5);
        let scale = 80.0 * zoom * if kind == 4 { -1.0 } else { 1.0 };
        let row = |k: usize| [rotation[3 * k], rotation[3 * k + 1], rotation[3 * k + 2]];
        let (r0, r1, r2) = (row(0), row(1), row(2));
        let dot = |r: [f64; 3], q: [f64; 3]| r[0] * q[0] + r[1] * q[1] + r[2] * q[2];
        // From a point seen at `at` (in the viewport's units of 80 px, within it or a little
        // beyond), along the line of sight (away from the eye in perspective), with a wobble
        // across it, the steps smaller by the zoom.
        let start = [0.3 + 0.1 * at[0], -0.2, 0.5 + 0.1 * at[1]];
        let f0 = eye.map_or(1.0, |e| e / (e - dot(r2, start)));
        let origin = [
            100.0 + 80.0 * at[0] - scale * f0 * dot(r0, start),
            75.0 - 80.0 * at[1] + scale * f0 * dot(r1, start),
        ];
        let camera = Camera::new(rotation, [0.0; 3], 1.0, scale, origin, eye, layers).unwrap();
        let sight = match eye {
            None => [r0[1] * r1[2] - r0[2] * r1[1], r0[2] * r1[0] - r0[0] * r1[2], r0[0] * r1[1] - r0[1] * r1[0]],
            Some(e) => {
                // The eye, where R x = (0, 0, E), to the start.
                let at_eye = solve3([r0, r1, r2], [0.0, 0.0, e]);
                [start[0] - at_eye[0], start[1] - at_eye[1], start[2] - at_eye[2]]
            }
        };
        let length = sight.iter().map(|c| c * c).sum::<f64>().sqrt();
        let space: Vec<f64> = (0..n)
            .flat_map(|i| {
                let t = i as f64 * depth_step / length;
                let w = wobble * seed[i % seed.len()] / zoom;
                let v = wobble * seed[(7 * i + 3) % seed.len()] / zoom;
                (0..3).map(move |k| start[k] + t * sight[k] + w * r0[k] + v * r1[k])
            })
            .collect();
        let screen = Screen { width: 200.0, height: 150.0, margin: 2.0, tolerance, length_error: f64::INFINITY };
        let (mut fast, mut exact) = (Reduced::new(), Reduced::new());
        reduce(&space, &camera, &screen, &mut fast).unwrap();
        reduce(&space, &Plain(camera), &screen, &mut exact).unwrap();
        prop_assert_eq!(fast.indices(), exact.indices());
        prop_assert_eq!(fast.outside_bounds(3), exact.outside_bounds(3));
    }
}

/// A map that counts how many points it placed.
struct Counting<M>(M, std::cell::Cell<usize>);

impl<M: ScreenMap> ScreenMap for Counting<M> {
    const DIM: usize = M::DIM;
    fn map(&self, point: &[f64]) -> ScreenPoint {
        self.1.set(self.1.get() + 1);
        self.0.map(point)
    }
    fn lipschitz(&self) -> Option<f64> {
        self.0.lipschitz()
    }
    fn layer_reach(&self, point: &[f64]) -> f64 {
        self.0.layer_reach(point)
    }
    fn magnitude(&self, point: &[f64], at: ScreenPoint, lipschitz: f64) -> f64 {
        self.0.magnitude(point, at, lipschitz)
    }
    fn neighbourhood(&self, point: &[f64], pixels: f64) -> Option<Neighbourhood> {
        self.0.neighbourhood(point, pixels)
    }
}

#[test]
fn the_shortcuts_pass_over_most_points() {
    let screen = Screen::new(200.0, 150.0);
    let front = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0];
    // 20,000 points an 800th of a pixel apart on screen, running mostly in depth (y), through ten
    // depth slices: a sub-sample every hundred points, a ball of 25 about it, the rest in depth.
    let depth: Vec<f64> =
        (0..20_000).flat_map(|i| [0.1 + f64::from(i) * 1.25e-5, -0.47 + f64::from(i) * 5e-5, 0.2]).collect();
    for eye in [None, Some(3.5)] {
        let camera = Counting(Camera::new(front, [0.0; 3], 1.0, 100.0, [100.0, 75.0], eye, 20).unwrap(), 0.into());
        let mut out = Reduced::new();
        reduce(&depth, &camera, &screen, &mut out).unwrap();
        assert!(camera.1.get() < 2_000, "{eye:?}: {} of 20,000 points placed", camera.1.get());
    }
    // Beyond the right edge, far: a run passed over in world coordinates.
    let beyond: Vec<f64> = (0..20_000).flat_map(|i| [10.0 + f64::from(i) * 1e-5, 0.3]).collect();
    let map = Counting(Affine::flip_y(100.0, 0.0, 75.0), 0.into());
    let mut out = Reduced::new();
    reduce(&beyond, &map, &screen, &mut out).unwrap();
    assert!(map.1.get() < 100, "{} of 20,000 points placed", map.1.get());
    assert_eq!(out.indices(), [0, 19_999]);
}

#[test]
fn a_point_not_finite_in_a_dense_stretch_is_kept_with_its_neighbours() {
    // Points a hundredth of a pixel apart, the world-space shortcuts' case, with one NaN.
    let mut flat: Vec<f64> = (0..400).flat_map(|i| [f64::from(i) * 1e-4, 0.5]).collect();
    flat[2 * 200] = f64::NAN;
    let map = Affine::flip_y(100.0, 10.0, 90.0);
    let screen = Screen::new(100.0, 100.0);
    let (mut fast, mut exact) = (Reduced::new(), Reduced::new());
    reduce(&flat, &map, &screen, &mut fast).unwrap();
    reduce(&flat, &Plain(map), &screen, &mut exact).unwrap();
    assert_eq!(fast.indices(), exact.indices());
    assert!(fast.indices().windows(3).any(|w| w == [199, 200, 201]), "{:?}", fast.indices());
    // The same in 3D, with the camera's neighbourhood, orthographic and in perspective.
    let space: Vec<f64> = (0..400).flat_map(|i| [0.2, f64::from(i) * 1e-5, 0.1]).collect();
    let mut space = space;
    space[3 * 200 + 1] = f64::NAN;
    let front = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0];
    for eye in [None, Some(3.5)] {
        let camera = Camera::new(front, [0.0; 3], 1.0, 100.0, [50.0, 50.0], eye, 20).unwrap();
        reduce(&space, &camera, &screen, &mut fast).unwrap();
        reduce(&space, &Plain(camera), &screen, &mut exact).unwrap();
        assert_eq!(fast.indices(), exact.indices());
        assert!(fast.indices().windows(3).any(|w| w == [199, 200, 201]), "{:?}", fast.indices());
    }
}
