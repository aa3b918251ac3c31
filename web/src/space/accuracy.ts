// How far refined polygons are from the exact curve. Distances are to the nearest point of the
// curve, found by a parameter search (a dense grid to bracket, Brent's golden-section/parabolic
// search on the squared distance to polish), never by pairing vertex i with t_i: refinement moves points along the
// curve.
//
// Two numbers per level, because they answer different questions:
//   vertexError  - the largest distance from a refined vertex to the curve. For an interpolatory
//                  scheme (the family's) every vertex of level L is still a vertex of level L + 1 and
//                  this can only grow with L; it settles at the distance between the scheme's limit
//                  curve and the exact one, which falls as the sampling gets denser (more control
//                  points), at the rate of the scheme's polynomial reproduction. An approximating
//                  mask moves every vertex each level: this then only tends to that distance.
//   polygonError - the largest distance from any point of the drawn polygon (vertices and points
//                  along its edges) to the curve. This is what the eye sees, and it falls with L
//                  toward the same limit: the chords' sag disappears.

import { TAU } from './curves';
import type { Vec3 } from './projection';

export interface NearestPoint {
  readonly t: number;
  readonly distance: number;
}

export interface CurveLocator {
  nearest(p: Vec3): NearestPoint;
}

export interface LocatorOptions {
  /** Grid points over one period for bracketing; fine enough to separate the curve's branches. */
  readonly gridSize?: number;
  readonly period?: number;
  /** How many of the grid's local minima get polished (two branches meet at Viviani's double point). */
  readonly candidates?: number;
}

const GOLDEN = (Math.sqrt(5) - 1) / 2;

/** Minimises f on [lo, hi] (f unimodal there) to a bracket below `tolerance`. Slow and sure. */
export function goldenSection(f: (t: number) => number, lo: number, hi: number, tolerance = 1e-13): number {
  let a = lo,
    b = hi;
  let c = b - GOLDEN * (b - a),
    d = a + GOLDEN * (b - a);
  let fc = f(c),
    fd = f(d);
  for (let i = 0; i < 200 && b - a > tolerance; i++) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - GOLDEN * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + GOLDEN * (b - a);
      fd = f(d);
    }
  }
  return fc < fd ? c : d;
}

/**
 * Brent's minimiser: golden-section steps made safe, parabolic steps where f is smooth, so a
 * squared distance (a parabola near its minimum) takes about ten evaluations instead of sixty.
 * The tolerance is absolute on t: squared distances have no cancellation, so t can be located far
 * below sqrt(machine epsilon) when the minimum is zero (a point on the curve).
 */
export function brentMinimize(f: (t: number) => number, lo: number, hi: number, tolerance = 1e-12): number {
  const C = 1 - GOLDEN;
  let a = lo,
    b = hi;
  let x = a + C * (b - a),
    w = x,
    v = x;
  let fx = f(x),
    fw = fx,
    fv = fx;
  let d = 0,
    e = 0;
  for (let i = 0; i < 100; i++) {
    const m = (a + b) / 2;
    const tol1 = tolerance + 1e-15 * Math.abs(x),
      tol2 = 2 * tol1;
    if (Math.abs(x - m) <= tol2 - (b - a) / 2) break;
    let golden = true;
    if (Math.abs(e) > tol1) {
      // Parabola through (v, fv), (w, fw), (x, fx).
      let r = (x - w) * (fx - fv),
        q = (x - v) * (fx - fw),
        p = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      else q = -q;
      const last = e;
      if (Math.abs(p) < Math.abs(0.5 * q * last) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < m ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = (x < m ? b : a) - x;
      d = C * e;
    }
    const u = Math.abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    const fu = f(u);
    if (fu <= fx) {
      if (u < x) b = x;
      else a = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      if (u < x) a = u;
      else b = u;
      if (fu <= fw || w === x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v === x || v === w) {
        v = u;
        fv = fu;
      }
    }
  }
  return x;
}

/** Nearest points on a closed curve given as a periodic function of t. */
export function makeCurveLocator(curve: (t: number) => Vec3, options: LocatorOptions = {}): CurveLocator {
  const size = options.gridSize ?? 512;
  const period = options.period ?? TAU;
  const candidates = options.candidates ?? 3;
  const step = period / size;
  const grid = new Float64Array(3 * size);
  for (let j = 0; j < size; j++) {
    const q = curve(j * step);
    grid[3 * j] = q[0];
    grid[3 * j + 1] = q[1];
    grid[3 * j + 2] = q[2];
  }
  const squared = new Float64Array(size);
  // Longest grid chord: polishing moves a grid distance by at most about this much, so a local
  // minimum farther than the best one plus this cannot win and is not polished.
  let chord = 0;
  for (let j = 0; j < size; j++) {
    const k = (j + 1) % size;
    chord = Math.max(
      chord,
      Math.hypot(grid[3 * k] - grid[3 * j], grid[3 * k + 1] - grid[3 * j + 1], grid[3 * k + 2] - grid[3 * j + 2]),
    );
  }

  return {
    nearest(p) {
      const [px, py, pz] = p;
      let bestSquared = Infinity;
      for (let j = 0; j < size; j++) {
        const dx = grid[3 * j] - px,
          dy = grid[3 * j + 1] - py,
          dz = grid[3 * j + 2] - pz;
        const d2 = dx * dx + dy * dy + dz * dz;
        squared[j] = d2;
        if (d2 < bestSquared) bestSquared = d2;
      }
      // Local minima of the grid distances (cyclically) that could still win after polishing;
      // the true nearest point lies within one grid step of one of them.
      const reach = Math.sqrt(bestSquared) + chord,
        reach2 = reach * reach;
      const minima: number[] = [];
      for (let j = 0; j < size; j++) {
        if (squared[j] > reach2) continue;
        const prev = squared[j === 0 ? size - 1 : j - 1],
          next = squared[j === size - 1 ? 0 : j + 1];
        if (squared[j] <= prev && squared[j] < next) minima.push(j);
      }
      if (minima.length === 0) minima.push(0); // constant distance (a circle about p): any t is nearest
      minima.sort((i, k) => squared[i] - squared[k]);
      const dist2 = (t: number): number => {
        const q = curve(t);
        const dx = q[0] - px,
          dy = q[1] - py,
          dz = q[2] - pz;
        return dx * dx + dy * dy + dz * dz;
      };
      let best: NearestPoint = { t: minima[0] * step, distance: Math.sqrt(squared[minima[0]]) };
      for (const j of minima.slice(0, candidates)) {
        const t = brentMinimize(dist2, (j - 1) * step, (j + 1) * step);
        const d = Math.sqrt(dist2(t));
        if (d < best.distance) best = { t: ((t % period) + period) % period, distance: d };
      }
      return best;
    },
  };
}

function pointAt(coords: ArrayLike<number>, i: number): Vec3 {
  return [coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]];
}

/** Largest distance from a vertex of the flat 3D polygon `coords` to the curve. */
export function maxVertexDistance(locator: CurveLocator, coords: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < coords.length / 3; i++) worst = Math.max(worst, locator.nearest(pointAt(coords, i)).distance);
  return worst;
}

/**
 * Largest distance from the polygon (vertices and `perEdge - 1` points inside each edge) to the
 * curve. A chord's farthest point from a smooth arc is at its middle, so the midpoint suffices.
 */
export function maxPolygonDistance(
  locator: CurveLocator,
  coords: ArrayLike<number>,
  closed: boolean,
  perEdge = 2,
): number {
  const n = coords.length / 3;
  const edges = closed ? n : n - 1;
  let worst = n > 0 ? locator.nearest(pointAt(coords, 0)).distance : 0;
  for (let i = 0; i < edges; i++) {
    const a = pointAt(coords, i),
      b = pointAt(coords, (i + 1) % n);
    for (let s = 1; s <= perEdge; s++) {
      const f = s / perEdge;
      const q: Vec3 = [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
      worst = Math.max(worst, locator.nearest(q).distance);
    }
  }
  return worst;
}

export interface AccuracyRow {
  readonly level: number;
  readonly pointCount: number;
  readonly vertexError: number;
  readonly polygonError: number;
}

/** A finished readout: its rows, and what the table needs to word them. */
export interface AccuracyReadout {
  readonly rows: readonly AccuracyRow[];
  /** The exact curve's size, the radius r of its sphere: distances are rounding relative to it. */
  readonly size: number;
  /** Shown levels with no row: too many points to measure (more than the readout's limit). */
  readonly unmeasured: readonly { readonly level: number; readonly pointCount: number }[];
}

export interface RefinedLevel {
  readonly level: number;
  /** Flat [x, y, z, ...]. */
  readonly coords: ArrayLike<number>;
}

/** One row per given level, in the order given. */
export function accuracyTable(locator: CurveLocator, levels: readonly RefinedLevel[], closed = true): AccuracyRow[] {
  const steps = accuracySteps(locator, levels, closed, Infinity);
  let r = steps.next();
  while (!r.done) r = steps.next();
  return r.value;
}

/**
 * Nearest-point searches between two yields of accuracySteps. Few: its caller checks the time only
 * between steps, and the first searches run before the code is optimised (64 of them took 40 ms
 * of a 12 ms slice when the 3D view opened).
 */
export const SEARCHES_PER_STEP = 16;

/**
 * accuracyTable in steps: yields after every `chunk` nearest-point searches, so that a caller can
 * spread tens of thousands of them over several frames instead of freezing the page (a 40k-point
 * level takes seconds). The polygon error reuses the vertex distances: with an edge's midpoint and
 * its ends, it is the larger of the vertex error and the midpoints' (as maxPolygonDistance, perEdge 2).
 */
export function* accuracySteps(
  locator: CurveLocator,
  levels: readonly RefinedLevel[],
  closed = true,
  chunk = SEARCHES_PER_STEP,
): Generator<void, AccuracyRow[], void> {
  const rows: AccuracyRow[] = [];
  let work = 0;
  for (const { level, coords } of levels) {
    const n = coords.length / 3;
    let vertexError = 0;
    let midpointError = 0;
    for (let i = 0; i < n; i++) {
      vertexError = Math.max(vertexError, locator.nearest(pointAt(coords, i)).distance);
      if (++work % chunk === 0) yield;
    }
    const edges = n === 0 ? 0 : closed ? n : n - 1;
    for (let i = 0; i < edges; i++) {
      const a = pointAt(coords, i),
        b = pointAt(coords, (i + 1) % n);
      const mid: Vec3 = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
      midpointError = Math.max(midpointError, locator.nearest(mid).distance);
      if (++work % chunk === 0) yield;
    }
    rows.push({ level, pointCount: n, vertexError, polygonError: Math.max(vertexError, midpointError) });
  }
  return rows;
}
