// The 3D view's part of the URL, one codec for the app (?view=3d) and the standalone page
// (space.html):
//
//   curve=viviani|baseball  n=8  phase=0 (deg)  r=1  b=0.4  L=1,2,4
//   yaw=70  pitch=20 (deg, each curve's own camera by default)  zoom=1  proj=ortho|persp  ctx=1|0  exact=1|0
//   cp=x,y,z;x,y,z;...   (only when control points were edited)
//
// The app writes only what differs from the defaults (n: from the curve's own sample count); the
// standalone page writes every parameter, pts and a included, so that its links are explicit.

import { MAX_ARITY, MAX_POINTS, MIN_ARITY, MIN_POINTS } from '../state/scheme';
import { CURVES, curveCamera, DEFAULT_SPACE, PROJECTIONS, type SpaceSlice } from '../state/space';
import {
  bad,
  bool,
  type Draft,
  intIn,
  numIn,
  ok,
  oneOf,
  type Read,
  readInt,
  readNumber,
  show,
  take,
  type UrlCodec,
} from '../state/url-values';
import { shortest } from '../ui/format';
import { DEFAULT_SAMPLES } from './curves';
import { sliceOf, viewStateOf } from './slice';
import { MAX_LEVEL, MAX_SAMPLES, MIN_SAMPLES, presetState, type SpaceViewState, sanitizeState } from './state';

/** Largest |coordinate| of an edited 3D control point. */
const MAX_CP = 1e6;

function parseLevels3d(s: string): Read<number[]> {
  const parts = s.split(',');
  if (parts.length < 1 || parts.length > MAX_LEVEL) return bad(`expected 1 to ${MAX_LEVEL} levels`);
  const set = new Set<number>();
  for (const t of parts) {
    const l = readInt(t);
    if (l === null || l < 1 || l > MAX_LEVEL) return bad(`${show(t)} is not a level 1..${MAX_LEVEL}`);
    set.add(l);
  }
  return ok([...set].sort((x, y) => x - y));
}

function parseTriples(s: string): Read<number[] | null> {
  if (s === '') return ok(null);
  const triples = s.split(';');
  if (triples.length > MAX_SAMPLES) return bad(`more than ${MAX_SAMPLES} points`);
  const out: number[] = [];
  for (let i = 0; i < triples.length; i++) {
    const xyz = triples[i].split(',').map(readNumber);
    if (xyz.length !== 3 || xyz.some((x) => x === null)) return bad(`point ${i + 1} is ${show(triples[i])}, not x,y,z`);
    if (xyz.some((x) => Math.abs(x as number) > MAX_CP)) return bad(`point ${i + 1} is beyond ±${MAX_CP}`);
    out.push(...(xyz as number[]));
  }
  return ok(out);
}

/** The radius as the view takes it (sanitizeState): positive, at most 1e6. */
function readRadius(v: string): Read<number> {
  const x = readNumber(v);
  if (x === null) return bad(`${show(v)} is not a number`);
  return x > 0 && x <= 1e6 ? ok(x) : bad(`${x} is not in (0, 1000000]`);
}

function readSpace(raw: ReadonlyMap<string, string>, s: Draft<SpaceSlice>, ignored: string[]): void {
  take(
    raw,
    ignored,
    'curve',
    (v) => oneOf(v, CURVES),
    (v) => (s.curve = v),
  );
  s.samples = DEFAULT_SAMPLES[s.curve]; // each curve's own default (the paper's); `n` overrides it
  const camera = curveCamera(s.curve); // and its own camera; `yaw` and `pitch` override it
  s.yaw = camera.yaw;
  s.pitch = camera.pitch;
  take(
    raw,
    ignored,
    'n',
    (v) => intIn(v, MIN_SAMPLES, MAX_SAMPLES),
    (v) => (s.samples = v),
  );
  take(
    raw,
    ignored,
    'phase',
    (v) => numIn(v, -3600, 3600),
    (v) => (s.phase = v),
  );
  take(raw, ignored, 'r', readRadius, (v) => (s.r = v));
  take(
    raw,
    ignored,
    'b',
    (v) => numIn(v, -10, 10),
    (v) => (s.b = v),
  );
  take(raw, ignored, 'L', parseLevels3d, (v) => (s.levels3d = v));
  take(
    raw,
    ignored,
    'yaw',
    (v) => numIn(v, -180, 180),
    (v) => (s.yaw = v),
  );
  take(
    raw,
    ignored,
    'pitch',
    (v) => numIn(v, -90, 90),
    (v) => (s.pitch = v),
  );
  take(
    raw,
    ignored,
    'zoom',
    (v) => numIn(v, 0.2, 20),
    (v) => (s.zoom = v),
  );
  take(
    raw,
    ignored,
    'proj',
    (v) => oneOf(v, PROJECTIONS),
    (v) => (s.projection = v),
  );
  take(raw, ignored, 'ctx', bool, (v) => (s.context = v));
  take(raw, ignored, 'exact', bool, (v) => (s.exact = v));
  take(raw, ignored, 'cp', parseTriples, (v) => (s.controlPoints3d = v));
  if (s.controlPoints3d && s.controlPoints3d.length !== 3 * s.samples) {
    const n = s.controlPoints3d.length / 3;
    ignored.push(`cp: ${n} points, but n = ${s.samples}; using the sampled points`);
    s.controlPoints3d = null;
  }
}

function triplesText(c: readonly number[]): string {
  const t: string[] = [];
  for (let i = 0; i < c.length; i += 3) t.push(`${shortest(c[i])},${shortest(c[i + 1])},${shortest(c[i + 2])}`);
  return t.join(';');
}

/** The 3D parameters of a state; with `explicit`, defaults too. */
function writeSpace(s: SpaceSlice, explicit = false): [string, string][] {
  const d = DEFAULT_SPACE;
  const out: [string, string][] = [];
  if (explicit || s.curve !== d.curve) out.push(['curve', s.curve]);
  if (explicit || s.samples !== DEFAULT_SAMPLES[s.curve]) out.push(['n', String(s.samples)]);
  for (const k of ['phase', 'r', 'b'] as const) if (explicit || s[k] !== d[k]) out.push([k, shortest(s[k])]);
  if (explicit || s.levels3d.join(',') !== d.levels3d.join(',')) out.push(['L', s.levels3d.join(',')]);
  const camera = { ...curveCamera(s.curve), zoom: d.zoom };
  for (const k of ['yaw', 'pitch', 'zoom'] as const) if (explicit || s[k] !== camera[k]) out.push([k, shortest(s[k])]);
  if (explicit || s.projection !== d.projection) out.push(['proj', s.projection]);
  if (explicit || s.context !== d.context) out.push(['ctx', s.context ? '1' : '0']);
  if (explicit || s.exact !== d.exact) out.push(['exact', s.exact ? '1' : '0']);
  if (s.controlPoints3d) out.push(['cp', triplesText(s.controlPoints3d)]);
  return out;
}

export { PRESET_SCHEMES } from './state';

export const spaceCodec: UrlCodec<SpaceSlice> = {
  params: ['curve', 'n', 'phase', 'r', 'b', 'L', 'yaw', 'pitch', 'zoom', 'proj', 'ctx', 'exact', 'cp'],
  read: readSpace,
  write: (s) => writeSpace(s),
};

// ---- the standalone page: the same codec over the view's own state --------------------------------

export const SPACE_PARAM_NAMES = [...spaceCodec.params, 'pts', 'a'] as const;

/** Writes the state's parameters into `params` (others untouched); defaults are written too. */
export function encodeSpaceParams(
  state: SpaceViewState,
  params: URLSearchParams = new URLSearchParams(),
): URLSearchParams {
  params.delete('cp');
  for (const [k, v] of writeSpace(sliceOf(state), true)) params.set(k, v);
  params.set('pts', String(state.points));
  params.set('a', String(state.arity));
  return params;
}

/**
 * Reads the parameters with the app's codec. The curve's preset fills anything absent (its scheme
 * too), so `?curve=baseball` alone gives Fig. 6's setup. The pair (pts, a) is left for the view to
 * judge (it says why it cannot refine). `problems` says what was ignored and why.
 */
export function decodeSpaceParams(params: URLSearchParams): { state: SpaceViewState; problems: string[] } {
  const raw = new Map<string, string>();
  for (const [k, v] of params) if (!raw.has(k)) raw.set(k, v);
  const problems: string[] = [];
  const slice: Draft<SpaceSlice> = { ...DEFAULT_SPACE };
  readSpace(raw, slice, problems);
  const base = presetState(slice.curve);
  let points = base.points;
  let arity = base.arity;
  take(
    raw,
    problems,
    'pts',
    (v) => intIn(v, MIN_POINTS, MAX_POINTS),
    (v) => (points = v),
  );
  take(
    raw,
    problems,
    'a',
    (v) => intIn(v, MIN_ARITY, MAX_ARITY),
    (v) => (arity = v),
  );
  const candidate = viewStateOf(slice, points, arity);
  const checked = sanitizeState(candidate, base);
  return { state: checked.state, problems: [...problems, ...checked.problems] };
}
