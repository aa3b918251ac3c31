// The paper's Fig. 3: the geometric construction of the ternary 3-point scheme (22) at coarse vertex k.
//
//   λ_{3k-1} = 2/9 λ_{k-1} + 7/9 λ_k + 1/9 (λ_k − λ_{k+1})
//   λ_{3k+1} = 7/9 λ_k + 2/9 λ_{k+1} + 1/9 (λ_k − λ_{k-1})
//
// Each new point is a point on an edge at 2/9 of its length from λ_k, moved by a ninth of the other
// edge, parallel to it and away from it. The geometry first, then its drawing on any Surface.

import type { Pt, Shape } from '../state/plane';
import { subscript } from '../ui/format';
import { toScreen, type View } from './plane';
import { FIG3 } from './styles';
import type { Paint, PathSink, Surface } from './surface';

export interface Construction {
  readonly prev: Pt; // λ_{k-1}
  readonly at: Pt; // λ_k = λ_{3k}
  readonly next: Pt; // λ_{k+1}
  /** 2/9 λ_{k-1} + 7/9 λ_k, on the edge λ_k λ_{k-1}. */
  readonly footLeft: Pt;
  /** 7/9 λ_k + 2/9 λ_{k+1}, on the edge λ_k λ_{k+1}. */
  readonly footRight: Pt;
  /** λ_{3k-1} = footLeft + 1/9 (λ_k − λ_{k+1}). */
  readonly left: Pt;
  /** λ_{3k+1} = footRight + 1/9 (λ_k − λ_{k-1}). */
  readonly right: Pt;
  /** Indices of λ_{k-1}, λ_k, λ_{k+1} in the shape. */
  readonly indices: readonly [number, number, number];
}

/** The construction at vertex k, or null when k has no two neighbours (ends of an open polyline). */
export function construction(shape: Shape, k: number, closed: boolean): Construction | null {
  const n = shape.length;
  if (n < 3 || k < 0 || k >= n) return null;
  if (!closed && (k === 0 || k === n - 1)) return null;
  const ip = (k - 1 + n) % n;
  const inx = (k + 1) % n;
  const P = shape[ip];
  const K = shape[k];
  const N = shape[inx];
  const comb = (terms: [number, Pt][]): Pt => [
    terms.reduce((s, [w, p]) => s + w * p[0], 0),
    terms.reduce((s, [w, p]) => s + w * p[1], 0),
  ];
  const footLeft = comb([
    [2 / 9, P],
    [7 / 9, K],
  ]);
  const footRight = comb([
    [7 / 9, K],
    [2 / 9, N],
  ]);
  const left = comb([
    [1, footLeft],
    [1 / 9, K],
    [-1 / 9, N],
  ]);
  const right = comb([
    [1, footRight],
    [1 / 9, K],
    [-1 / 9, P],
  ]);
  return { prev: P, at: K, next: N, footLeft, footRight, left, right, indices: [ip, k, inx] };
}

/** The overlay at coarse vertex k of a shape of n points: the construction and how to label it. */
export interface Fig3Overlay {
  readonly construction: Construction;
  /** The coarse vertex k. */
  readonly k: number;
  /** Points of its shape (a closed polygon's new indices wrap around 3n). */
  readonly n: number;
  readonly closed: boolean;
}

/** The overlay the state asks for (ternary 3-point scheme only), or null. */
export function fig3Overlay(
  s: { readonly points: number; readonly arity: number; readonly closed: boolean; readonly source?: string },
  shapes: readonly Shape[],
  fig3: { readonly shape: number; readonly vertex: number } | null,
): Fig3Overlay | null {
  // The construction is the family's ternary 3-point rule: not drawn over a typed mask.
  if (!fig3 || s.points !== 3 || s.arity !== 3 || s.source === 'mask') return null;
  const shape = shapes[fig3.shape];
  const c = shape ? construction(shape, fig3.vertex, s.closed) : null;
  return c ? { construction: c, k: fig3.vertex, n: shape.length, closed: s.closed } : null;
}

/**
 * Why the construction asked for is not drawn, or null (drawn, or not asked for): the same
 * conditions as {@link fig3Overlay}, said, so that a ticked box never draws nothing in silence.
 */
export function fig3Problem(
  s: { readonly points: number; readonly arity: number; readonly closed: boolean; readonly source?: string },
  shapes: readonly Shape[],
  fig3: { readonly shape: number; readonly vertex: number } | null,
): string | null {
  if (!fig3 || fig3Overlay(s, shapes, fig3)) return null;
  const why = 'The construction is not drawn:';
  if (s.source === 'mask') {
    return (
      `${why} the views draw your mask, and the construction is the ternary 3-point scheme’s rule; untick ` +
      '“Draw the mask of the editor in every view” to see it.'
    );
  }
  if (s.points !== 3 || s.arity !== 3) return `${why} it is the ternary 3-point scheme’s (N = 3, a = 3).`;
  return `${why} polygon ${fig3.shape + 1} has no vertex k = ${fig3.vertex} with a neighbour on each side.`;
}

/** The points the construction draws (for fitting the view to it). */
export function fig3Points(o: Fig3Overlay): Pt[] {
  const c = o.construction;
  return [c.prev, c.at, c.next, c.footLeft, c.footRight, c.left, c.right];
}

/** λ with a subscript, primed for the refined polygon. */
const lambda = (prime: boolean, i: number): string => `λ${prime ? '′' : ''}${subscript(i)}`;

/** An arrowhead with its tip at (x, y), pointing away from (fx, fy). */
function arrowHead(p: PathSink, fx: number, fy: number, x: number, y: number): void {
  const len = Math.hypot(x - fx, y - fy) || 1;
  const ux = (x - fx) / len;
  const uy = (y - fy) / len;
  const back = 7;
  const half = 3.5;
  p.moveTo(x, y);
  p.lineTo(x - back * ux - half * uy, y - back * uy + half * ux);
  p.lineTo(x - back * ux + half * uy, y - back * uy - half * ux);
  p.closePath();
}

/**
 * Draws the construction: the two edges at λ_k, the ninth-steps (parallel to the other edge), the
 * feet at 2/9 and the two new points, each labelled as in the paper's Fig. 3.
 */
export function drawFig3(surface: Surface, o: Fig3Overlay, v: View): void {
  const c = o.construction;
  const P = (q: Pt): [number, number] => toScreen(v, q[0], q[1]);
  const wrap = (i: number): number => (o.closed ? (i + 3 * o.n) % (3 * o.n) : i);
  const segment = (a: Pt, b: Pt, paint: Paint, cls: string): void => {
    const [x1, y1] = P(a);
    const [x2, y2] = P(b);
    surface.path(
      paint,
      (p) => {
        p.moveTo(x1, y1);
        p.lineTo(x2, y2);
      },
      { class: cls },
    );
    if (cls === 'f3-step') surface.path(FIG3.arrow, (p) => arrowHead(p, x1, y1, x2, y2), { class: 'f3-arrow' });
  };
  const dot = (q: Pt, paint: Paint, cls: string, label: string, dx: number, dy: number): void => {
    const [x, y] = P(q);
    surface.circle(x, y, cls === 'f3-new' ? 5 : 3.5, paint, { class: cls });
    surface.text(x + dx, y + dy, label, FIG3.label, { class: 'f3-label' });
  };
  const ninth = (from: Pt, to: Pt): Pt => [from[0] + (from[0] - to[0]) / 9, from[1] + (from[1] - to[1]) / 9];
  const [ip, , inx] = c.indices;
  const k = o.k;
  surface.group({ class: 'fig3', data: { vertex: k } }, () => {
    segment(c.at, c.prev, FIG3.edge, 'f3-edge');
    segment(c.at, c.next, FIG3.edge, 'f3-edge');
    segment(c.at, ninth(c.at, c.next), FIG3.guide, 'f3-guide');
    segment(c.at, ninth(c.at, c.prev), FIG3.guide, 'f3-guide');
    segment(c.footLeft, c.left, FIG3.step, 'f3-step');
    segment(c.footRight, c.right, FIG3.step, 'f3-step');
    dot(c.prev, FIG3.old, 'f3-old', lambda(false, ip), 9, 18);
    dot(c.next, FIG3.old, 'f3-old', lambda(false, inx), 9, 18);
    dot(c.at, FIG3.old, 'f3-old', `${lambda(false, k)} = ${lambda(true, 3 * k)}`, 9, -12);
    dot(c.footLeft, FIG3.foot, 'f3-foot', '2/9', -8, 20);
    dot(c.footRight, FIG3.foot, 'f3-foot', '2/9', -8, 20);
    dot(c.left, FIG3.new, 'f3-new', lambda(true, wrap(3 * k - 1)), -12, -12);
    dot(c.right, FIG3.new, 'f3-new', lambda(true, wrap(3 * k + 1)), -12, -12);
  });
}
