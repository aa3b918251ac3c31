// The 3D view's whole state as one plain object: what the URL carries and what the view draws.
// Angles are in degrees (readable in a URL); the curve module works in radians.

import type { MaskAt } from '../core/schemes';
import { POINT_BUDGET } from '../state/plane';
import { curveCamera } from '../state/space';
import { formatCount } from '../ui/format';
import { type CurveKind, type CurveSpec, DEFAULT_SAMPLES, DEFAULT_SEAM_B } from './curves';
import { type Camera, clampPitch, clampZoom, DEFAULT_CAMERA, type ProjectionKind, wrapYaw } from './projection';

export interface SpaceViewState {
  readonly curve: CurveKind;
  /** Control points sampled from the curve, n. */
  readonly samples: number;
  /** Added to every t_i = 2 pi i / n, degrees. */
  readonly phase: number;
  readonly r: number;
  /** The seam's constant (25). */
  readonly b: number;
  /** Scheme: points N and arity a. */
  readonly points: number;
  readonly arity: number;
  /** Refinement levels shown, one panel each after the control polygon, ascending. */
  readonly levels: readonly number[];
  readonly yaw: number;
  readonly pitch: number;
  readonly zoom: number;
  readonly projection: ProjectionKind;
  /** Sphere and cylinder (Viviani) or ball (seam) wireframes. */
  readonly context: boolean;
  /** The exact curve drawn under the refined one. */
  readonly exact: boolean;
  /** Edited control points, flat [x0, y0, z0, ...] with 3 * samples entries; null: sampled. */
  readonly controlPoints: readonly number[] | null;
  /** A typed mask refining instead of the scheme (points, arity); absent or null: the scheme. */
  readonly mask?: MaskAt | null;
}

export const MIN_SAMPLES = 3;
export const MAX_SAMPLES = 256;
export const MAX_LEVEL = 7;
/** As the app's URL state allows (web/src/state/scheme.ts). */
export const MAX_ARITY = 1001;
/** Most vertices the view refines to in one panel: the app's point budget. */
export const MAX_REFINED_POINTS = POINT_BUDGET;
/**
 * Panels up to this many vertices are refined and drawn on the page; larger ones in the worker,
 * which sends them reduced to the panel's screen. On the page a level is refined, projected and
 * sliced in every frame of a drag: a 40,000-point panel added 2.5 ms to the frame's script, and
 * panels of 40,000 and 200,000 points held a drag at 19 frames a second with long tasks (the
 * threshold was 200,000 until the twelfth session).
 */
export const PAGE_REFINED_POINTS = 20_000;
/** Levels up to this many vertices get the accuracy readout (refined for it when it runs). */
export const ACCURACY_POINTS = 200_000;

/** The schemes the paper uses for each figure. */
export const PRESET_SCHEMES: Record<CurveKind, { points: number; arity: number }> = {
  viviani: { points: 3, arity: 3 },
  baseball: { points: 5, arity: 3 },
};

export const DEFAULT_LEVELS: readonly number[] = [1, 2, 4];

export function presetState(
  curve: CurveKind,
  camera: Camera = { ...DEFAULT_CAMERA, ...curveCamera(curve) },
): SpaceViewState {
  return {
    curve,
    samples: DEFAULT_SAMPLES[curve],
    phase: 0,
    r: 1,
    b: DEFAULT_SEAM_B,
    ...PRESET_SCHEMES[curve],
    levels: DEFAULT_LEVELS,
    yaw: camera.yaw,
    pitch: camera.pitch,
    zoom: camera.zoom,
    projection: camera.projection,
    context: true,
    exact: true,
    controlPoints: null,
  };
}

export const DEFAULT_SPACE_STATE: SpaceViewState = presetState('viviani');

export function curveSpec(state: SpaceViewState): CurveSpec {
  return { kind: state.curve, r: state.r, b: state.b };
}

export function cameraOf(state: SpaceViewState): Camera {
  return { yaw: state.yaw, pitch: state.pitch, zoom: state.zoom, projection: state.projection };
}

export function withCamera(state: SpaceViewState, camera: Camera): SpaceViewState {
  return { ...state, yaw: camera.yaw, pitch: camera.pitch, zoom: camera.zoom, projection: camera.projection };
}

/** Keeps `value` when `ok`, else records `message` and keeps `old`. */
type Pick = <T>(ok: boolean, value: T, old: T, message: string) => T;

/** The curve, its sampling and the scheme. */
function checkCurve(c: SpaceViewState, f: SpaceViewState, pick: Pick) {
  const got = (x: unknown): string => `got ${String(x)}.`;
  return {
    curve: pick(
      c.curve === 'viviani' || c.curve === 'baseball',
      c.curve,
      f.curve,
      `Unknown curve “${String(c.curve)}”.`,
    ),
    samples: pick(
      Number.isInteger(c.samples) && c.samples >= MIN_SAMPLES && c.samples <= MAX_SAMPLES,
      c.samples,
      f.samples,
      `Samples must be a whole number from ${MIN_SAMPLES} to ${MAX_SAMPLES}; ${got(c.samples)}`,
    ),
    phase: pick(
      Number.isFinite(c.phase) && Math.abs(c.phase) <= 3600,
      c.phase,
      f.phase,
      `Phase must be a number of degrees; ${got(c.phase)}`,
    ),
    r: pick(
      Number.isFinite(c.r) && c.r > 0 && c.r <= 1e6,
      c.r,
      f.r,
      `The radius r must be a positive number; ${got(c.r)}`,
    ),
    b: pick(
      Number.isFinite(c.b) && Math.abs(c.b) <= 10,
      c.b,
      f.b,
      `The seam constant b must be a number between -10 and 10; ${got(c.b)}`,
    ),
    points: pick(
      Number.isInteger(c.points) && c.points >= 2 && c.points <= 32,
      c.points,
      f.points,
      `Points N must be a whole number from 2 to 32; ${got(c.points)}`,
    ),
    arity: pick(
      Number.isInteger(c.arity) && c.arity >= 2 && c.arity <= MAX_ARITY,
      c.arity,
      f.arity,
      `Arity a must be a whole number from 2 to ${MAX_ARITY}; ${got(c.arity)}`,
    ),
  };
}

/** The camera: angles wrapped or clamped, zoom clamped. */
function checkCamera(c: SpaceViewState, f: SpaceViewState, pick: Pick) {
  return {
    yaw: pick(Number.isFinite(c.yaw), wrapYaw(c.yaw), f.yaw, 'Yaw must be a number of degrees.'),
    pitch: pick(Number.isFinite(c.pitch), clampPitch(c.pitch), f.pitch, 'Pitch must be a number of degrees.'),
    zoom: pick(Number.isFinite(c.zoom) && c.zoom > 0, clampZoom(c.zoom), f.zoom, 'Zoom must be a positive number.'),
    projection: pick(
      c.projection === 'ortho' || c.projection === 'persp',
      c.projection,
      f.projection,
      'Projection must be ortho or persp.',
    ),
  };
}

/** The levels shown, valid and then within the point budget of the finest panel. */
function checkLevels(
  c: SpaceViewState,
  f: SpaceViewState,
  samples: number,
  arity: number,
  pick: Pick,
  problems: string[],
) {
  const levelsOk =
    Array.isArray(c.levels) &&
    c.levels.length >= 1 &&
    c.levels.length <= MAX_LEVEL &&
    c.levels.every((l) => Number.isInteger(l) && l >= 1 && l <= MAX_LEVEL);
  const levels = pick(
    levelsOk,
    levelsOk ? [...new Set(c.levels)].sort((x, y) => x - y) : c.levels,
    f.levels,
    `Levels must be whole numbers from 1 to ${MAX_LEVEL}.`,
  );
  const over = (l: number): boolean => samples * arity ** l > MAX_REFINED_POINTS;
  if (!levels.some(over)) return levels;
  problems.push(
    `${samples} points refined ${Math.max(...levels)} times with a = ${arity} is more than ` +
      `${formatCount(MAX_REFINED_POINTS)} points; those levels are left out.`,
  );
  const safe = levels.filter((l) => !over(l));
  return safe.length === 0 ? [1] : safe;
}

/**
 * Checks a candidate state field by field. Anything invalid falls back to `fallback`'s value and
 * is named in `problems`, so the caller can say what was ignored; the result is always drawable
 * (apart from the scheme pair, which only the core can judge).
 */
export function sanitizeState(
  candidate: SpaceViewState,
  fallback: SpaceViewState = DEFAULT_SPACE_STATE,
): {
  state: SpaceViewState;
  problems: string[];
} {
  const problems: string[] = [];
  const pick: Pick = (ok, value, old, message) => {
    if (ok) return value;
    problems.push(message);
    return old;
  };
  const c = candidate;
  const curve = checkCurve(c, fallback, pick);
  // The budget is the drawn scheme's: a mask's own arity, not the family's it replaces.
  const levels = checkLevels(c, fallback, curve.samples, c.mask?.arity ?? curve.arity, pick, problems);
  const camera = checkCamera(c, fallback, pick);
  const cpOk =
    c.controlPoints === null ||
    (Array.isArray(c.controlPoints) &&
      c.controlPoints.length === 3 * curve.samples &&
      c.controlPoints.every((x) => Number.isFinite(x) && Math.abs(x) <= 1e6));
  const controlPoints = pick(
    cpOk,
    c.controlPoints,
    null,
    `Edited control points must be ${curve.samples} finite x, y, z triples; using the sampled ones.`,
  );
  const flags = { context: c.context === true, exact: c.exact === true };
  // No -0 anywhere: a link writes it as 0, so a state holding it would not read back the same.
  const z = (x: number): number => (x === 0 ? 0 : x);
  const numbers = { phase: z(curve.phase), r: z(curve.r), b: z(curve.b), yaw: z(camera.yaw), pitch: z(camera.pitch) };
  const points = controlPoints === null ? null : controlPoints.map(z);
  // The mask comes checked by the core (the app's state); it is carried as it is, when there is one.
  const mask = c.mask ? { mask: c.mask } : {};
  return { state: { ...curve, levels, ...camera, ...flags, ...numbers, controlPoints: points, ...mask }, problems };
}
