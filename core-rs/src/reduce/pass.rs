//! One pass of the screen reduction (see the parent module for the method and its guarantee):
//! radial sub-sampling, the sleeve of each kept segment, and runs beyond the viewport.

use super::{Reduced, Screen};
use crate::screen::{Neighbourhood, ScreenMap, ScreenPoint};

/// The first point from `from` on that is farther than `sqrt(radius2)` from `end`, or the count
/// of points: four at a time, with one branch per four.
fn skip_near<const D: usize>(coords: &[f64], from: usize, end: &[f64; D], radius2: f64) -> usize {
    let far = |p: &[f64]| {
        let mut d2 = 0.0;
        for k in 0..D {
            let t = p[k] - end[k];
            d2 += t * t;
        }
        // A point with a NaN coordinate is far: the exact path keeps it with its neighbours.
        d2 > radius2 || d2.is_nan()
    };
    let n = coords.len() / D;
    let mut i = from;
    while i + 4 <= n {
        let block = &coords[i * D..(i + 4) * D];
        if far(&block[..D]) | far(&block[D..2 * D]) | far(&block[2 * D..3 * D]) | far(&block[3 * D..]) {
            break;
        }
        i += 4;
    }
    while i < n && !far(&coords[i * D..(i + 1) * D]) {
        i += 1;
    }
    i
}

/// The first point from `from` on (points of three coordinates) that is not in the neighbourhood
/// `hood` of `end`, or the count of points.
fn skip_within(coords: &[f64], from: usize, end: &[f64; 3], hood: &Neighbourhood) -> usize {
    let [a, b] = &hood.across;
    let w = &hood.depth;
    let n = coords.len() / 3;
    let mut i = from;
    while i < n {
        let p = &coords[3 * i..3 * i + 3];
        let d = [p[0] - end[0], p[1] - end[1], p[2] - end[2]];
        let da = a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
        let db = b[0] * d[0] + b[1] * d[1] + b[2] * d[2];
        let dw = w[0] * d[0] + w[1] * d[1] + w[2] * d[2];
        // Negated, so that NaN leaves the neighbourhood.
        if !(dw.abs() <= hood.reach && da * da + db * db <= hood.radius2) {
            break;
        }
        i += 1;
    }
    i
}

/// The first point from `from` on that is farther than `sqrt(radius2)` from `center` (or not
/// finite), or the count of points; the points before it enter the box `lo`, `hi`.
fn skip_beyond<const D: usize>(
    coords: &[f64],
    from: usize,
    center: &[f64; D],
    radius2: f64,
    (lo, hi): &mut ([f64; MAX_MAP_DIM], [f64; MAX_MAP_DIM]),
) -> usize {
    let n = coords.len() / D;
    let (mut least, mut most) = (*lo, *hi);
    let mut i = from;
    while i < n {
        let p = &coords[i * D..(i + 1) * D];
        let mut d2 = 0.0;
        for k in 0..D {
            let t = p[k] - center[k];
            d2 += t * t;
        }
        if d2 > radius2 || d2.is_nan() {
            break;
        }
        // Finite here (d2 is): plain comparisons, not `f64::min`'s NaN handling (slow in wasm).
        for k in 0..D {
            if p[k] < least[k] {
                least[k] = p[k];
            }
            if p[k] > most[k] {
                most[k] = p[k];
            }
        }
        i += 1;
    }
    (*lo, *hi) = (least, most);
    i
}

/// Outcode bits: beyond the left, right, top and bottom edge of the grown viewport (none for a
/// point that cannot be drawn).
fn outcode(p: ScreenPoint, lo: f64, right: f64, bottom: f64) -> u8 {
    u8::from(p.x < lo) | u8::from(p.x > right) << 1 | u8::from(p.y < lo) << 2 | u8::from(p.y > bottom) << 3
}

fn drawable(p: ScreenPoint) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

const ORIGIN: ScreenPoint = ScreenPoint { x: 0.0, y: 0.0, layer: 0 };

/// The most coordinates a point of a [`ScreenMap`] may have.
pub(super) const MAX_MAP_DIM: usize = 4;

/// A margin against rounding for bounds that are exact in real arithmetic.
const SAFETY: f64 = 1.0 - 1e-9;

/// The state of one reduction pass.
pub(super) struct Pass<'a, M: ScreenMap> {
    coords: &'a [f64],
    map: &'a M,
    out: &'a mut Reduced,
    /// `M::lipschitz()`, when the map is linear.
    lipschitz: Option<f64>,
    /// Sub-sampling radius `e` and its square, the sleeve half-width `t - e` and its square.
    sub: f64,
    sub2: f64,
    sleeve: f64,
    sleeve2: f64,
    length_error: f64,
    /// The grown viewport: `lo = -margin`, `right = width + margin`, `bottom = height + margin`.
    lo: f64,
    right: f64,
    bottom: f64,
    /// Common outcode bits of the run of points ending at the previous one, and its length.
    run_bits: u8,
    run_len: usize,
    /// The last kept point, `A`.
    anchor: ScreenPoint,
    /// The last sub-sample, always a valid candidate end (index and position): kept when the
    /// next sub-sample is not valid, or when a point after it must be kept.
    end: usize,
    end_at: ScreenPoint,
    /// Its world coordinates, and the squared world radius around them within which every point
    /// is near it, on screen and in its layer (negative: none).
    end_world: [f64; MAX_MAP_DIM],
    world_radius2: f64,
    /// `M::neighbourhood` of the last sub-sample (maps of three coordinates): every point in it is
    /// near that sub-sample, on screen and in its layer.
    hood: Option<Neighbourhood>,
    /// Whether the cone has a constraint yet; its clockwise and counter-clockwise edges (in the
    /// mathematical orientation).
    narrowed: bool,
    cw: (f64, f64),
    ccw: (f64, f64),
    /// Largest squared distance from `A` of the sub-samples since `A` that narrowed the cone.
    reach2: f64,
    /// Arc length of the sub-sampled polyline from `A` to the candidate end.
    arc: f64,
}

impl<'a, M: ScreenMap> Pass<'a, M> {
    pub(super) fn new(coords: &'a [f64], map: &'a M, screen: &Screen, out: &'a mut Reduced) -> Pass<'a, M> {
        let sub = screen.tolerance / 4.0;
        let sleeve = screen.tolerance - sub;
        let lipschitz = map.lipschitz().filter(|l| l.is_finite() && *l > 0.0);
        Pass {
            coords,
            map,
            out,
            lipschitz,
            sub,
            sub2: sub * sub,
            sleeve,
            sleeve2: sleeve * sleeve,
            length_error: screen.length_error,
            lo: -screen.margin,
            right: screen.width + screen.margin,
            bottom: screen.height + screen.margin,
            run_bits: 0,
            run_len: 0,
            anchor: ORIGIN,
            end: 0,
            end_at: ORIGIN,
            end_world: [0.0; MAX_MAP_DIM],
            world_radius2: -1.0,
            hood: None,
            narrowed: false,
            cw: (0.0, 0.0),
            ccw: (0.0, 0.0),
            reach2: 0.0,
            arc: 0.0,
        }
    }

    /// The pass over every point, `D = M::DIM`.
    pub(super) fn run<const D: usize>(&mut self) {
        let coords = self.coords;
        let n = coords.len() / D;
        let map = self.map;
        let at = |i: usize| map.map(&coords[i * D..(i + 1) * D]);
        self.start(at(0));
        let mut i = 1;
        while i < n {
            // The common cases first, each implying that `visit` would find nothing to do. In
            // world coordinates, within the radius that keeps a point near the last sub-sample,
            // on screen and in its layer (linear maps only: no map needed) ...
            if self.run_bits == 0 && (self.world_radius2 >= 0.0 || self.hood.is_some()) {
                if self.world_radius2 >= 0.0 {
                    let end: &[f64; D] = self.end_world[..D].try_into().expect("D <= MAX_MAP_DIM");
                    i = skip_near::<D>(coords, i, end, self.world_radius2);
                }
                // ... or in the map's neighbourhood of it (a camera's: long in depth) ...
                if let (Some(hood), 3) = (&self.hood, D) {
                    if i < n {
                        let end: &[f64; 3] = self.end_world[..3].try_into().expect("D = 3");
                        i = skip_within(coords, i, end, hood);
                    }
                }
                if i == n {
                    break;
                }
            }
            let p = at(i);
            // ... then the same on screen ...
            let near = self.run_bits == 0 && p.layer == self.end_at.layer && self.on_screen(p) && self.near(p);
            // ... and a point that goes on with a run beyond an edge of the viewport.
            let code = outcode(p, self.lo, self.right, self.bottom);
            if self.run_len >= 2 && self.run_bits & code != 0 {
                self.run_bits &= code;
                self.run_len += 1;
                self.left_out::<D>(i);
                // The points after it within the world radius that keeps them beyond the same
                // edges go on with the run too (linear maps): into the box, not mapped.
                let after = self.skip_run::<D>(i, p);
                self.run_len = self.run_len.saturating_add(after - (i + 1));
                i = after;
                continue;
            } else if !near {
                self.visit(i, at(i - 1), p);
            }
            i += 1;
        }
        self.finish(n - 1, at(n - 1));
    }

    /// Point `i` goes on with a run outside the viewport: it may be left out, so it enters the
    /// box of those (the run's last point, kept, then enters too: harmless).
    fn left_out<const D: usize>(&mut self, i: usize) {
        let p = self.point(i);
        let (lo, hi) = self.out.outside.get_or_insert(([f64::INFINITY; MAX_MAP_DIM], [f64::NEG_INFINITY; MAX_MAP_DIM]));
        for (k, &c) in p.iter().enumerate().take(D.min(M::DIM)) {
            lo[k] = lo[k].min(c);
            hi[k] = hi[k].max(c);
        }
    }

    /// After point `i` (at `p`) went on with a run beyond the edges `run_bits`: the first point
    /// after it that may not go on with the run (or the count of points), the points between
    /// entered into the box of those left out. For a linear map (Lipschitz constant `L`), every
    /// point within `depth / L` of `p` in the world, `depth` the least distance of `p` beyond one
    /// of those edges, is beyond them too, less a margin for the rounding of the map.
    fn skip_run<const D: usize>(&mut self, i: usize, p: ScreenPoint) -> usize {
        let Some(lipschitz) = self.lipschitz else { return i + 1 };
        let bits = self.run_bits;
        let mut depth = f64::INFINITY;
        for (bit, beyond) in [(1, self.lo - p.x), (2, p.x - self.right), (4, self.lo - p.y), (8, p.y - self.bottom)] {
            if bits & bit != 0 {
                depth = depth.min(beyond);
            }
        }
        let world = self.point(i);
        let radius = (depth * SAFETY - 1e-12 * self.map.magnitude(world, p, lipschitz)) / lipschitz;
        if !(radius > 0.0 && radius.is_finite()) {
            return i + 1;
        }
        let center: &[f64; D] = world.try_into().expect("D = M::DIM");
        let outside = self.out.outside.get_or_insert(([f64::INFINITY; MAX_MAP_DIM], [f64::NEG_INFINITY; MAX_MAP_DIM]));
        skip_beyond::<D>(self.coords, i + 1, center, radius * radius, outside)
    }

    fn point(&self, i: usize) -> &'a [f64] {
        &self.coords[i * M::DIM..(i + 1) * M::DIM]
    }

    fn start(&mut self, first: ScreenPoint) {
        self.keep(0, first);
        self.run_bits = outcode(first, self.lo, self.right, self.bottom);
        self.run_len = 1;
    }

    fn emit(&mut self, i: usize) {
        if self.out.indices.last() != Some(&(i as u32)) {
            self.out.indices.push(i as u32);
            self.out.coords.extend_from_slice(self.point(i));
        }
    }

    /// Keeps point `i` (at `p`) and starts a new segment there; the candidate end before it is
    /// kept first, which covers the points between the two (all within `e` of that end).
    #[cold]
    fn keep(&mut self, i: usize, p: ScreenPoint) {
        self.emit(self.end);
        self.emit(i);
        self.restart(i, p);
    }

    fn restart(&mut self, i: usize, p: ScreenPoint) {
        self.anchor = p;
        self.set_end(i, p);
        self.narrowed = false;
        self.reach2 = 0.0;
        self.arc = 0.0;
    }

    /// Makes point `i` (at `p`) the last sub-sample.
    fn set_end(&mut self, i: usize, p: ScreenPoint) {
        self.end = i;
        self.end_at = p;
        self.world_radius2 = -1.0;
        self.hood = None;
        if !self.on_screen(p) {
            return;
        }
        // A point within r on screen of the end is near it, with r the sub-sampling radius or
        // less; with r at most the end's distance to the edges of the grown viewport, on screen.
        let inside = (p.x - self.lo).min(self.right - p.x).min(p.y - self.lo).min(self.bottom - p.y);
        let pixels = self.sub.min(inside);
        let world = self.point(i);
        if let Some(lipschitz) = self.lipschitz {
            // Within r / L in the world, within r on screen (less the map's rounding).
            let pixels = pixels - 1e-12 * self.map.magnitude(world, p, lipschitz);
            let radius = (pixels / lipschitz).min(self.map.layer_reach(world)) * SAFETY;
            if radius > 0.0 {
                self.world_radius2 = radius * radius;
            }
        }
        if M::DIM == 3 {
            self.hood = self.map.neighbourhood(world, pixels * SAFETY);
        }
        if self.world_radius2 >= 0.0 || self.hood.is_some() {
            self.end_world[..M::DIM].copy_from_slice(world);
        }
    }

    /// Inside the grown viewport (and so finite).
    #[inline(always)]
    fn on_screen(&self, p: ScreenPoint) -> bool {
        p.x >= self.lo && p.x <= self.right && p.y >= self.lo && p.y <= self.bottom
    }

    /// Within the sub-sampling radius of the last sub-sample (never for a point not drawn).
    #[inline(always)]
    fn near(&self, p: ScreenPoint) -> bool {
        let (dx, dy) = (p.x - self.end_at.x, p.y - self.end_at.y);
        dx * dx + dy * dy <= self.sub2
    }

    /// Point `i` at `p`, after the point before it at `previous`.
    fn visit(&mut self, i: usize, previous: ScreenPoint, p: ScreenPoint) {
        let code = outcode(p, self.lo, self.right, self.bottom);
        if self.run_bits & code != 0 {
            // Outside, beyond an edge that the run so far is beyond too.
            if self.run_len == 1 {
                self.keep(i - 1, previous);
            }
            self.run_bits &= code;
            self.run_len += 1;
            self.left_out::<MAX_MAP_DIM>(i);
            return;
        }
        if self.run_len >= 2 {
            self.keep(i - 1, previous);
        }
        self.run_bits = code;
        self.run_len = 1;
        // A segment with an end that cannot be drawn (the page skips it) or between two layers:
        // both ends kept, so that it is drawn as it was.
        if !drawable(p) || !drawable(previous) || p.layer != previous.layer {
            self.keep(i - 1, previous);
            return self.keep(i, p);
        }
        if !self.near(p) {
            self.step(i, p);
        }
    }

    /// The sleeve step for the sub-sample `i` at `q`.
    fn step(&mut self, i: usize, q: ScreenPoint) {
        let measure = self.length_error.is_finite();
        if measure {
            self.arc += (q.x - self.end_at.x).hypot(q.y - self.end_at.y);
        }
        let (mut vx, mut vy) = (q.x - self.anchor.x, q.y - self.anchor.y);
        let mut d2 = vx * vx + vy * vy;
        if !self.valid(vx, vy, d2) {
            // Keep the last valid end and measure from there; `q` is valid from it.
            self.emit(self.end);
            let end = self.end_at;
            self.restart(self.end, end);
            (vx, vy) = (q.x - end.x, q.y - end.y);
            d2 = vx * vx + vy * vy;
            if measure {
                self.arc = d2.sqrt();
            }
        }
        self.set_end(i, q);
        if d2 > self.sleeve2 {
            self.narrow(vx, vy, d2);
        }
    }

    /// Whether a segment from the anchor along `(vx, vy)` (squared length `d2`) to the current
    /// sub-sample passes within the sleeve of every sub-sample before it, and keeps the arc.
    #[inline(always)]
    fn valid(&self, vx: f64, vy: f64, d2: f64) -> bool {
        let in_cone = !self.narrowed
            || (d2 >= self.reach2 && cross(self.cw, (vx, vy)) >= 0.0 && cross((vx, vy), self.ccw) >= 0.0);
        in_cone && (!self.length_error.is_finite() || self.arc - d2.sqrt() <= self.length_error * d2.sqrt())
    }

    /// Narrows the cone to the directions within the sleeve of the sub-sample at `(vx, vy)` from
    /// the anchor (`d2 > (t - e)^2`): its direction turned by `+-asin((t - e) / d)`.
    fn narrow(&mut self, vx: f64, vy: f64, d2: f64) {
        let s = self.sleeve;
        let h = (d2 - self.sleeve2).sqrt();
        // d times the unit vectors at angles -delta and +delta from v (sin delta = s / d).
        let cw = (vx * h + vy * s, vy * h - vx * s);
        let ccw = (vx * h - vy * s, vy * h + vx * s);
        if self.narrowed {
            // v lies in the cone (it was valid), so the two cones overlap and each is narrower than
            // a half turn: the intersection is between the more counter-clockwise cw edge and the
            // more clockwise ccw edge.
            if cross(self.cw, cw) > 0.0 {
                self.cw = cw;
            }
            if cross(ccw, self.ccw) > 0.0 {
                self.ccw = ccw;
            }
        } else {
            self.narrowed = true;
            self.cw = cw;
            self.ccw = ccw;
        }
        self.reach2 = self.reach2.max(d2);
    }

    /// Keeps the last point (and the candidate end before it).
    fn finish(&mut self, last: usize, p: ScreenPoint) {
        self.keep(last, p);
    }
}

/// `u x v`: positive when `v` is counter-clockwise from `u` (in `y`-down pixels, clockwise on screen).
#[inline(always)]
fn cross(u: (f64, f64), v: (f64, f64)) -> f64 {
    u.0 * v.1 - u.1 * v.0
}
