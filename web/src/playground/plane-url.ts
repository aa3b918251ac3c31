// The 2D playground's part of the URL:
//
//   lv      levels
//   closed  1 (closed polygons) or 0 (open polylines)
//   p       shapes separated by "~", points by ";", coordinates by ","; empty = no points
//   hide    comma list of hidden layers: poly (control polygon), marks (old/new points), level numbers
//   cmp     cr (Catmull-Rom), N,a (a second scheme) or mask (the editor's); absent = no comparison
//   f3      shape,vertex of the Fig. 3 construction overlay; absent = off
//   vb      x0,y0,x1,y1: the world rectangle of the 2D view
//   story   level,shape,vertex,part,speed: the levels as a story (part s: a vertex's stencil, a: all)
//
// lv, closed and p are always written; the others when they differ from the default.

import { levelWithinBudget } from '../state/budget';
import { drawnArity, type MaskSchemeSlice } from '../state/mask-scheme';
import {
  type Compare,
  type Fig3,
  type Hidden,
  MAX_CONTROL_POINTS,
  MAX_COORD,
  MAX_LEVELS,
  MAX_SHAPES,
  NO_HIDDEN,
  type PlaneSlice,
  POINT_BUDGET,
  type Pt,
  type Shape,
  type Story,
  storyFits,
  type ViewBox,
  viewBoxProblem,
} from '../state/plane';
import type { ScalingSlice } from '../state/scaling';
import { type SchemeSlice, schemeProblem } from '../state/scheme';
import {
  bad,
  bool,
  type Draft,
  intIn,
  ok,
  type Read,
  readInt,
  readNumber,
  show,
  take,
  type UrlCodec,
} from '../state/url-values';
import { formatCount, shortest } from '../ui/format';

export function parseShapes(s: string): Read<Shape[]> {
  if (s === '') return ok([]);
  const parts = s.split('~');
  if (parts.length > MAX_SHAPES) return bad(`more than ${MAX_SHAPES} shapes`);
  const shapes: Shape[] = [];
  let total = 0;
  for (let si = 0; si < parts.length; si++) {
    const pts = parts[si].split(';');
    total += pts.length;
    if (total > MAX_CONTROL_POINTS) return bad(`more than ${MAX_CONTROL_POINTS} points`);
    const shape: Pt[] = [];
    for (let pi = 0; pi < pts.length; pi++) {
      const xy = pts[pi].split(',');
      const x = xy.length === 2 ? readNumber(xy[0]) : null;
      const y = xy.length === 2 ? readNumber(xy[1]) : null;
      const where = `point ${pi + 1} of shape ${si + 1}`;
      if (x === null || y === null) return bad(`${where} is ${show(pts[pi])}, not x,y`);
      if (Math.abs(x) > MAX_COORD || Math.abs(y) > MAX_COORD) return bad(`${where} is beyond ±${MAX_COORD}`);
      shape.push([x, y]);
    }
    shapes.push(shape);
  }
  return ok(shapes);
}

function parseHide(s: string): Read<Hidden> {
  if (s === '') return ok(NO_HIDDEN);
  let poly = false;
  let marks = false;
  const levels = new Set<number>();
  const tokens = s.split(',');
  if (tokens.length > 40) return bad('too many layers');
  for (const t of tokens) {
    if (t === 'poly') poly = true;
    else if (t === 'marks') marks = true;
    else {
      const l = readInt(t);
      if (l === null || l < 1 || l > MAX_LEVELS)
        return bad(`${show(t)} is not poly, marks or a level 1..${MAX_LEVELS}`);
      levels.add(l);
    }
  }
  return ok({ poly, marks, levels: [...levels].sort((x, y) => x - y) });
}

function parseCompare(s: string): Read<Compare> {
  if (s === 'none' || s === '') return ok({ kind: 'none' });
  if (s === 'cr') return ok({ kind: 'catmull-rom' });
  if (s === 'mask') return ok({ kind: 'mask' });
  const parts = s.split(',');
  if (parts.length === 2) {
    const n = readInt(parts[0]);
    const a = readInt(parts[1]);
    if (n !== null && a !== null) {
      const problem = schemeProblem(n, a);
      if (problem) return bad(problem);
      return ok({ kind: 'scheme', points: n, arity: a });
    }
  }
  return bad(`${show(s)} is not cr, mask or N,a`);
}

function parseFig3(s: string): Read<Fig3 | null> {
  if (s === '' || s === 'off') return ok(null);
  const parts = s.split(',');
  const shape = parts.length === 2 ? readInt(parts[0]) : null;
  const vertex = parts.length === 2 ? readInt(parts[1]) : null;
  if (shape === null || vertex === null || shape < 0 || vertex < 0) return bad(`${show(s)} is not shape,vertex`);
  return ok({ shape, vertex });
}

function parseViewBox(s: string): Read<ViewBox | null> {
  if (s === 'fit' || s === '') return ok(null);
  const parts = s.split(',').map(readNumber);
  if (parts.length !== 4 || parts.some((x) => x === null)) return bad(`${show(s)} is not x0,y0,x1,y1`);
  const [x0, y0, x1, y1] = parts as number[];
  const problem = viewBoxProblem([x0, y0, x1, y1]);
  return problem ? bad(problem) : ok([x0, y0, x1, y1]);
}

export function encodeShapes(shapes: readonly Shape[]): string {
  return shapes.map((sh) => sh.map(([x, y]) => `${shortest(x)},${shortest(y)}`).join(';')).join('~');
}

function encodeHide(h: Hidden): string {
  const t: string[] = [];
  if (h.poly) t.push('poly');
  if (h.marks) t.push('marks');
  for (const l of h.levels) t.push(String(l));
  return t.join(',');
}

function encodeCompare(c: Compare): string {
  if (c.kind === 'catmull-rom') return 'cr';
  if (c.kind === 'scheme') return `${c.points},${c.arity}`;
  if (c.kind === 'mask') return 'mask';
  return 'none';
}

// The budget counts the points of what is drawn: with `src=mask` the mask's arity, which the mask
// and design codecs (read before this one) have settled.
type PlaneUrlState = PlaneSlice & SchemeSlice & MaskSchemeSlice & Pick<ScalingSlice, 'userMask'>;

/** story=level,shape,vertex,part,speed: "2,0,1,s,1" (part s: the stencil, a: all of the level). */
function parseStory(v: string, s: PlaneUrlState): Read<Story | null> {
  if (v === '' || v === 'off') return ok(null);
  const parts = v.split(',');
  if (parts.length !== 5) return bad(`${show(v)} is not level,shape,vertex,part,speed`);
  const [level, shape, vertex] = parts.slice(0, 3).map(readInt);
  const part = parts[3] === 's' ? 'stencil' : parts[3] === 'a' ? 'all' : null;
  const speed = readNumber(parts[4]);
  if (level === null || shape === null || vertex === null || part === null || speed === null) {
    return bad(`${show(v)} is not level,shape,vertex,part,speed`);
  }
  if (!(speed >= 0.1 && speed <= 60)) return bad(`speed ${speed} is outside 0.1..60 seconds`);
  const story: Story = { level, shape, vertex, part, speed };
  return storyFits(s, story) ? ok(story) : bad(`no level ${level} or vertex ${vertex} of shape ${shape} here`);
}

/** Reads the 2D parameters; the scheme (already read) bounds the levels by the point budget. */
function readPlane(raw: ReadonlyMap<string, string>, s: Draft<PlaneUrlState>, ignored: string[]): void {
  take(raw, ignored, 'closed', bool, (v) => (s.closed = v));
  take(raw, ignored, 'p', parseShapes, (v) => (s.shapes = v));
  take(
    raw,
    ignored,
    'lv',
    (v) => intIn(v, 0, MAX_LEVELS),
    (v) => (s.levels = v),
  );
  const arity = drawnArity(s);
  const l = levelWithinBudget(s.shapes, arity, s.levels, s.closed);
  if (l !== s.levels) {
    const why = `level ${s.levels} would make more than ${formatCount(POINT_BUDGET)} points; using level ${l}`;
    // Only a level the link asked for is reported: without lv the default yields in silence.
    if (raw.has('lv')) ignored.push(`lv: ${why}`);
    s.levels = l;
  }
  take(raw, ignored, 'hide', parseHide, (v) => (s.hide = v));
  take(raw, ignored, 'cmp', parseCompare, (v) => (s.compare = v));
  take(raw, ignored, 'f3', parseFig3, (v) => (s.fig3 = v));
  if (s.fig3 && (s.fig3.shape >= s.shapes.length || s.fig3.vertex >= s.shapes[s.fig3.shape].length)) {
    ignored.push('f3: no such vertex; the construction is off');
    s.fig3 = null;
  }
  take(raw, ignored, 'vb', parseViewBox, (v) => (s.viewBox = v));
  take(
    raw,
    ignored,
    'story',
    (v) => parseStory(v, s),
    (v) => (s.story = v),
  );
}

function writePlane(s: PlaneUrlState): [string, string][] {
  const out: [string, string][] = [
    ['lv', String(s.levels)],
    ['closed', s.closed ? '1' : '0'],
    ['p', encodeShapes(s.shapes)],
  ];
  const hide = encodeHide(s.hide);
  if (hide !== '') out.push(['hide', hide]);
  if (s.compare.kind !== 'none') out.push(['cmp', encodeCompare(s.compare)]);
  if (s.fig3) out.push(['f3', `${s.fig3.shape},${s.fig3.vertex}`]);
  if (s.viewBox) out.push(['vb', s.viewBox.map(shortest).join(',')]);
  const t = s.story;
  if (t)
    out.push(['story', [t.level, t.shape, t.vertex, t.part === 'stencil' ? 's' : 'a', shortest(t.speed)].join(',')]);
  return out;
}

export const planeCodec: UrlCodec<PlaneUrlState> = {
  params: ['lv', 'closed', 'p', 'hide', 'cmp', 'f3', 'vb', 'story'],
  read: readPlane,
  write: writePlane,
};
