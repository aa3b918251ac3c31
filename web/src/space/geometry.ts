// From a state to the polygons the view draws and the accuracy rows it reports. The scheme is
// passed in (the wasm core in the page, the same core loaded by hand in tests), so this stays pure.

import { drawingKey, type MaskAt } from '../core/schemes';
import { maskName } from '../state/mask-name';
import {
  type AccuracyReadout,
  type AccuracyRow,
  accuracySteps,
  accuracyTable,
  type CurveLocator,
  makeCurveLocator,
  type RefinedLevel,
} from './accuracy';
import { curveFunction, sampleControlPoints, sampleDense } from './curves';
import { ACCURACY_POINTS, curveSpec, MAX_REFINED_POINTS, PAGE_REFINED_POINTS, type SpaceViewState } from './state';

/** Refines a closed 3D polygon `levels` times; throws with a message the user can read. */
export type Refine = (coords: Float64Array, levels: number) => Float64Array;

/** Makes a refiner for the scheme (points N, arity a); throws on an invalid pair. */
export type SchemeFactory = (
  points: number,
  arity: number,
  mask?: MaskAt | null,
) => {
  refine: Refine;
  name: string;
  dispose(): void;
  /** Whether it keeps every level's points in the next (absent: it does, as the family's schemes). */
  interpolatory?: boolean;
};

export interface SpaceGeometry {
  readonly control: Float64Array;
  /** Level -> refined polygon, for level 0 and the shown levels refined on the page. */
  readonly refined: ReadonlyMap<number, Float64Array>;
  /** Shown levels too large for the page but within the budget: the worker refines them. */
  readonly large: readonly number[];
  readonly exact: Float64Array;
  readonly schemeName: string;
  /** Why nothing was refined (an invalid N, a pair). */
  readonly schemeError: string | null;
  /** Whether the scheme drawn interpolates (what the accuracy note says of the vertices). */
  readonly interpolatory: boolean;
}

/** Points in the exact-curve overlay. */
export const EXACT_SAMPLES = 720;

export function controlPointsOf(state: SpaceViewState): Float64Array {
  if (state.controlPoints !== null) return Float64Array.from(state.controlPoints);
  return sampleControlPoints(curveSpec(state), state.samples, (state.phase * Math.PI) / 180);
}

/** A key that changes exactly when the geometry does (not when the camera moves). */
export function geometryKey(state: SpaceViewState): string {
  const { curve, samples, phase, r, b, points, arity, levels, controlPoints } = state;
  const mask = state.mask ? drawingKey(points, arity, state.mask) : null;
  return JSON.stringify([curve, samples, phase, r, b, points, arity, levels, controlPoints, mask]);
}

const locators = new Map<string, CurveLocator>();

function locatorFor(state: SpaceViewState): CurveLocator {
  const key = `${state.curve}:${state.r}:${state.curve === 'baseball' ? state.b : 0}`;
  let locator = locators.get(key);
  if (!locator) {
    if (locators.size > 8) locators.clear();
    locator = makeCurveLocator(curveFunction(curveSpec(state)));
    locators.set(key, locator);
  }
  return locator;
}

export function computeGeometry(state: SpaceViewState, makeScheme: SchemeFactory): SpaceGeometry {
  const control = controlPointsOf(state);
  const exact = sampleDense(curveSpec(state), EXACT_SAMPLES);
  const refined = new Map<number, Float64Array>([[0, control]]);
  let schemeName = state.mask ? maskName(state.mask) : `${state.points}-point, a = ${state.arity}`;
  let schemeError: string | null = null;
  let interpolatory = true;
  const count = levelCount(state, control);
  let large = state.levels.filter((l) => count(l) > PAGE_REFINED_POINTS && count(l) <= MAX_REFINED_POINTS);
  try {
    const scheme = makeScheme(state.points, state.arity, state.mask ?? null);
    schemeName = scheme.name;
    interpolatory = scheme.interpolatory ?? true;
    try {
      // Only small levels on the page, so that it stays quick; levels over the budget are not
      // refined at all (their panels say so).
      const top = Math.max(...state.levels.filter((l) => count(l) <= PAGE_REFINED_POINTS), 0);
      for (let level = 1; level <= top; level++) refined.set(level, scheme.refine(control, level));
    } finally {
      scheme.dispose();
    }
  } catch (e) {
    schemeError = e instanceof Error ? e.message : String(e);
    for (const level of [...refined.keys()]) if (level > 0) refined.delete(level);
    large = [];
  }
  return { control, refined, large, exact, schemeName, schemeError, interpolatory };
}

/** Points of level `l` of a closed curve: `n a^l`, with the mask's arity when a mask refines. */
function levelCount(state: SpaceViewState, control: Float64Array): (level: number) => number {
  const n = control.length / 3;
  const arity = state.mask?.arity ?? state.arity;
  return (level) => n * arity ** level;
}

/** The finest level the accuracy readout reports: the finest shown one of at most ACCURACY_POINTS. */
function accuracyTop(state: SpaceViewState, geometry: SpaceGeometry): number {
  const count = levelCount(state, geometry.control);
  return Math.max(...state.levels.filter((l) => count(l) <= ACCURACY_POINTS), 0);
}

/**
 * The polygons the accuracy readout reports: every level from 0 up to the finest shown one of at
 * most ACCURACY_POINTS points, the page's where it refined them, the others refined here (in one
 * go, so that the scheme is disposed of even when the readout is abandoned).
 */
export function accuracyLevels(
  state: SpaceViewState,
  geometry: SpaceGeometry,
  makeScheme: SchemeFactory,
): RefinedLevel[] {
  const top = accuracyTop(state, geometry);
  // The page's levels are 0 to the finest it refined, in order (only 0 after a scheme error).
  const levels = [...geometry.refined].filter(([l]) => l <= top).map(([level, coords]) => ({ level, coords }));
  if (levels.length > top || geometry.schemeError !== null) return levels;
  const scheme = makeScheme(state.points, state.arity, state.mask ?? null);
  try {
    for (let level = levels.length; level <= top; level++)
      levels.push({ level, coords: scheme.refine(geometry.control, level) });
  } finally {
    scheme.dispose();
  }
  return levels;
}

/**
 * The accuracy rows for a geometry: every reported level's distance to the exact curve. Kept
 * apart from computeGeometry because it costs more (tens of milliseconds at level 4): the view
 * defers it while a control point is being dragged.
 */
export function computeAccuracy(
  state: SpaceViewState,
  geometry: SpaceGeometry,
  makeScheme: SchemeFactory,
): AccuracyRow[] {
  return accuracyTable(locatorFor(state), accuracyLevels(state, geometry, makeScheme));
}

/**
 * computeAccuracy in steps (see accuracySteps): the view runs it a few milliseconds at a time,
 * the refinement of levels the page did not refine (if any) in a step of its own.
 */
export function* computeAccuracySteps(
  state: SpaceViewState,
  geometry: SpaceGeometry,
  makeScheme: SchemeFactory,
): Generator<void, AccuracyRow[], void> {
  if (geometry.schemeError === null && !geometry.refined.has(accuracyTop(state, geometry))) yield;
  return yield* accuracySteps(locatorFor(state), accuracyLevels(state, geometry, makeScheme));
}

/**
 * The shown levels the readout has no row for: those of more than ACCURACY_POINTS points, whose
 * hundreds of thousands of nearest-point searches would take the page many seconds.
 */
export function unmeasuredLevels(state: SpaceViewState, geometry: SpaceGeometry): AccuracyReadout['unmeasured'] {
  const count = levelCount(state, geometry.control);
  return state.levels.filter((l) => count(l) > ACCURACY_POINTS).map((level) => ({ level, pointCount: count(level) }));
}

/** computeAccuracySteps with what the table needs besides the rows (see AccuracyReadout). */
export function* accuracyReadoutSteps(
  state: SpaceViewState,
  geometry: SpaceGeometry,
  makeScheme: SchemeFactory,
): Generator<void, AccuracyReadout, void> {
  const rows = yield* computeAccuracySteps(state, geometry, makeScheme);
  return { rows, size: state.r, unmeasured: unmeasuredLevels(state, geometry) };
}
