// Fitting the 2D view: the world box that shows a set of points with a margin, and the screen
// transform that shows a box centred in a picture. The playground and the exports both use these.

import { MAX_VIEW, type ViewBox } from '../state/plane';
import { roundTo } from '../ui/format';
import { toWorld, type View } from './plane';

/** A box around `bounds` ([x0, y0, x1, y1], or null for nothing) with a 12% margin, rounded. */
export function fitBox(bounds: ViewBox | null): ViewBox {
  // A box a link can hold (see viewBoxProblem): a scheme that blows the points up (a tension of
  // 1e300) is fitted to its middle, within half the limit so that the padding stays inside it.
  const limit = (x: number): number => Math.min(Math.max(x, -MAX_VIEW / 2), MAX_VIEW / 2);
  let [x0, y0, x1, y1] = (bounds ?? [-1, -1, 1, 1]).map(limit);
  // At least a millionth of the coordinates' size: a narrower box could not be told apart from its
  // edges in floating point (see viewBoxProblem).
  const size = Math.max(Math.abs(x0), Math.abs(y0), Math.abs(x1), Math.abs(y1));
  const span = Math.max(x1 - x0, y1 - y0, 1e-3, size * 1e-6);
  const pad = span * 0.12;
  const cx = (x0 + x1) / 2;
  const cy = (y0 + y1) / 2;
  const w = Math.max(x1 - x0, span * 0.2) / 2 + pad;
  const h = Math.max(y1 - y0, span * 0.2) / 2 + pad;
  [x0, x1, y0, y1] = [cx - w, cx + w, cy - h, cy + h];
  const res = span / 1000;
  return [roundTo(x0, res), roundTo(y0, res), roundTo(x1, res), roundTo(y1, res)];
}

/** The world box a view shows in a width x height picture, rounded to a pixel. */
export function viewBoxOfView(v: View, width: number, height: number): ViewBox {
  const [x0, y1] = toWorld(v, 0, 0);
  const [x1, y0] = toWorld(v, width, height);
  const res = 1 / v.k;
  return [roundTo(x0, res), roundTo(y0, res), roundTo(x1, res), roundTo(y1, res)];
}

/** World -> screen for a box in a width x height picture: the whole box fits, centred. */
export function viewForBox(width: number, height: number, box: ViewBox): View {
  const [x0, y0, x1, y1] = box;
  const k = Math.min(width / (x1 - x0), height / (y1 - y0));
  return { k, x: width / 2 - (k * (x0 + x1)) / 2, y: height / 2 + (k * (y0 + y1)) / 2 };
}

/** What a 2D picture draws, for fitting: every shape's levels, which of them show, and the rest. */
export interface Drawn {
  /** Per shape, levels 0..L (flat x,y); level 0 (the control points) always counts: its handles show. */
  readonly shapes: readonly (readonly Float64Array[])[];
  readonly levels: number;
  readonly hiddenLevels: readonly number[];
  /** The comparison's curves (flat x,y), if any. */
  readonly compare: readonly Float64Array[] | null;
  /** Points of overlays (the Fig. 3 construction). */
  readonly extra: readonly (readonly [number, number])[];
}

/**
 * The box around everything drawn: the control points, every shown level (a 3-point curve
 * overshoots its polygon), the comparison and the overlays; null when nothing is drawn.
 */
export function drawnBounds(d: Drawn): ViewBox | null {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  const add = (c: ArrayLike<number>): void => {
    for (let i = 0; i + 1 < c.length; i += 2) {
      x0 = Math.min(x0, c[i]);
      x1 = Math.max(x1, c[i]);
      y0 = Math.min(y0, c[i + 1]);
      y1 = Math.max(y1, c[i + 1]);
    }
  };
  for (const s of d.shapes) {
    for (let l = 0; l <= d.levels && l < s.length; l++) if (l === 0 || !d.hiddenLevels.includes(l)) add(s[l]);
  }
  for (const c of d.compare ?? []) add(c);
  for (const p of d.extra) add(p);
  return x0 === Infinity ? null : [x0, y0, x1, y1];
}
