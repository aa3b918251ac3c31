// The core's objects, owned in one place. A `Scheme` or `UserMask` holds wasm memory until it is
// freed; rather than each caller making and freeing its own, callers ask this cache, which keeps
// the few most recently used and frees the oldest. Callers never free what they get: an object
// stays valid until at least `LIMIT` other keys have been asked for after it.

import { Scheme, UserMask } from '@asub/wasm';
import { type ExactMask, oldPointResidue } from './old-points';

export type { Scheme, UserMask };

/** A mask typed by the user: arity, coefficient texts (checked by the core), first index (null: centred). */
export interface MaskSpec {
  readonly arity: number;
  readonly coefficients: readonly string[];
  readonly first: number | null;
}

/** A typed mask with its parameter's value (exact text; null when it has none). */
export interface MaskAt extends MaskSpec {
  readonly value: string | null;
}

/**
 * What drawing needs of a scheme. The family's `Scheme` and a `UserMask` have the same drawing
 * calls (the same refinement kernels), so the views draw either through this.
 */
export type DrawingScheme = Pick<
  Scheme,
  | 'refine'
  | 'refineInWorkspace'
  | 'refineCurve'
  | 'workspacePtr'
  | 'outputCount'
  | 'setBudget'
  | 'stencilIndices'
  | 'stencilWeights'
  | 'weights'
  | 'scalingFunction'
  | 'arity'
>;

/** Objects kept alive per kind: dragging reuses one, comparing and switching back reuse a few more. */
const LIMIT = 6;

/** A least-recently-used map of wasm objects that frees what it drops. */
class Owned<T extends { free(): void }> {
  private readonly items = new Map<string, T>();

  get(key: string, make: () => T): T {
    const hit = this.items.get(key);
    if (hit) {
      this.items.delete(key);
      this.items.set(key, hit); // most recently used last
      return hit;
    }
    const made = make();
    this.items.set(key, made);
    while (this.items.size > LIMIT) {
      const [oldKey, old] = this.items.entries().next().value as [string, T];
      this.items.delete(oldKey);
      old.free();
    }
    return made;
  }
}

const schemes = new Owned<Scheme>();
const masks = new Owned<UserMask>();

const messageOf = (e: unknown): string => (e instanceof Error ? e.message : String(e));

/** The N-point a-ary scheme of the family. Throws the core's Error on an invalid pair. */
export function schemeOf(points: number, arity: number): Scheme {
  return schemes.get(`${points},${arity}`, () => new Scheme(points, arity));
}

/**
 * Makes the scheme (points, arity) in the cache a small part at a time, and resolves when it is
 * made. The core makes a scheme's exact mask and its drawing rules at their first use (60 ms in
 * one call for 12 points at a = 1000 on a page); asked for with `prepareStep` after each
 * `between` (the page's next task), they take a few milliseconds a task. Then, in a task of its
 * own, a square is refined to `levels` (fewer where that is over 4,096 points). An invalid pair
 * resolves at once (its readouts say why).
 */
export async function prepareScheme(
  points: number,
  arity: number,
  between: () => Promise<void>,
  levels = 0,
): Promise<void> {
  try {
    schemeOf(points, arity);
  } catch {
    return;
  }
  // Asked for by key each time: the cache may have dropped it meanwhile (and makes it again).
  do await between();
  while (!schemeOf(points, arity).prepareStep());
  // A square refined to the view's level (at most WARM_UP_POINTS points) in a task of its own makes
  // the scheme's composite rules and has the browser compile the kernels' code, both at their first
  // use: 10-15 ms of the first frame's task for a 3-point polygon at level 5.
  let warmLevels = 0;
  while (warmLevels < levels && 4 * arity ** (warmLevels + 1) <= WARM_UP_POINTS) warmLevels++;
  if (warmLevels < 2) return;
  await between();
  try {
    schemeOf(points, arity).refine(WARM_UP_SQUARE, 2, warmLevels, true);
  } catch {
    // Refused: the first picture says why.
  }
}

/** The polygon the kernels are first run on, at the start, and the most points it is refined to. */
const WARM_UP_SQUARE = new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);
const WARM_UP_POINTS = 4096;

/** A typed mask as the core holds it. Throws the core's Error on an invalid mask. */
export function userMaskOf(m: MaskSpec): UserMask {
  return userMaskAt(m, null);
}

/**
 * A typed mask with its parameter set to `value` (exact text; null: a mask without a parameter, or
 * one whose missing value the core should name). Throws the core's Error on an invalid mask/value.
 */
export function userMaskAt(m: MaskSpec, value: string | null): UserMask {
  const key = `${m.arity}|${m.first ?? ''}|${value ?? ''}|${m.coefficients.join(',')}`;
  return masks.get(key, () => makeUserMask(m, value));
}

function makeUserMask(m: MaskSpec, value: string | null): UserMask {
  return new UserMask(m.arity, [...m.coefficients], m.first ?? undefined, value ?? undefined);
}

/** The core's analysis JSON of a typed mask at a parameter value; throws the core's Error when invalid. */
export function analysisAt(m: MaskSpec, value: string | null): string {
  return userMaskAt(m, value).analyze();
}

/**
 * The core's smoothness of a parametric mask at `value` (JSON: holder_lower, holder_upper, sobolev,
 * continuity, class, error): what a sweep needs of each value, without the rest of the analysis.
 * Throws the core's Error when the mask itself is invalid (a value it refuses is in `error`).
 */
export function smoothnessAt(m: MaskSpec, value: string, anyValue: string): string {
  return userMaskAt(m, anyValue).smoothnessAt(value);
}

/** The core's message for a mask at a value, or null when the core takes it. */
export function maskErrorAt(m: MaskSpec, value: string | null): string | null {
  try {
    userMaskAt(m, value);
    return null;
  } catch (e) {
    return messageOf(e);
  }
}

/** A polygon as the refusal of its refinement depends on it: its point count and largest |coordinate|. */
export interface RefineProbe {
  readonly count: number;
  readonly largest: number;
}

/**
 * The core's message when it would refuse to refine polygons like `probes` `levels` times with the
 * mask at `value`, or null. Before it refines, the core refuses coordinates that could overflow: the
 * largest |x| times each level's growth, the mask's largest absolute row sum (a tension of 1e308 makes
 * it infinite). That depends only on the count and the largest coordinate, so a polygon of `count`
 * numbers of which one is `largest` gets the same answer as the picture; one probe of each count, at
 * its largest, checked by the core without refining it (a slider's every step asks).
 */
export function maskRefineErrorAt(
  m: MaskSpec,
  value: string | null,
  probes: readonly RefineProbe[],
  levels: number,
  closed: boolean,
): string | null {
  const largest = new Map<number, number>();
  for (const p of probes) largest.set(p.count, Math.max(largest.get(p.count) ?? 0, Math.abs(p.largest)));
  try {
    const mask = userMaskAt(m, value);
    for (const [count, x] of largest) {
      if (x === 0 || levels === 0) continue;
      const coords = new Float64Array(count);
      coords[0] = x;
      mask.checkRefine(coords, 1, levels, closed);
    }
    return null;
  } catch (e) {
    return messageOf(e);
  }
}

/** The scheme the views draw: the mask when there is one, else the family (points, arity). Throws the core's Error. */
export function drawingSchemeOf(points: number, arity: number, mask: MaskAt | null): DrawingScheme {
  return mask ? userMaskAt(mask, mask.value) : schemeOf(points, arity);
}

/** Per mask object, its exact coefficients (read once: a drag asks each frame). */
const exactMasks = new WeakMap<UserMask, ExactMask>();

function exactMaskOf(m: UserMask): ExactMask {
  let e = exactMasks.get(m);
  if (!e) {
    e = { arity: m.arity(), first: m.firstIndex(), coefficients: m.coefficients() };
    exactMasks.set(m, e);
  }
  return e;
}

/**
 * The residue modulo the arity of the old points of level `level` of what the views draw, or null
 * when it keeps none (an approximating mask, or one the core refuses: nothing is drawn then). The
 * family's schemes interpolate and their one-sided ends keep the end points: residue 0.
 */
export function drawnOldPoints(mask: MaskAt | null, level: number, closed: boolean): number | null {
  if (!mask) return 0;
  try {
    return oldPointResidue(exactMaskOf(userMaskAt(mask, mask.value)), level, closed);
  } catch {
    return null;
  }
}

/** A cache key for what `drawingSchemeOf` returns. */
export function drawingKey(points: number, arity: number, mask: MaskAt | null): string {
  return mask
    ? `mask:${mask.arity}|${mask.first ?? ''}|${mask.value ?? ''}|${mask.coefficients.join(',')}`
    : `${points},${arity}`;
}

/** The core's message for an invalid pair, or null when it is a scheme. */
export function schemeError(points: number, arity: number): string | null {
  try {
    schemeOf(points, arity);
    return null;
  } catch (e) {
    return messageOf(e);
  }
}

/** The core's message for an invalid mask, or null when the core takes it. */
export function maskError(m: MaskSpec): string | null {
  try {
    userMaskOf(m);
    return null;
  } catch (e) {
    return messageOf(e);
  }
}

export interface SchemeInfo {
  readonly name: string;
  readonly points: number;
  readonly arity: number;
  readonly reproductionDegree: number;
  readonly support: readonly string[];
  readonly firstIndex: number;
  readonly coefficientCount: number;
  /** The exact coefficients as text, or null when there are more than MAX_LISTED_COEFFICIENTS. */
  readonly coefficients: readonly string[] | null;
}

/**
 * The most coefficients a readout lists: beyond, it gives their count (the text of the 12,000
 * coefficients of the 12-point scheme at a = 1000 took 40 ms to make and would not be read).
 */
export const MAX_LISTED_COEFFICIENTS = 60;

/**
 * The last SchemeInfo made, kept: the side panel asks on every change of the state (a drag asks
 * each frame).
 */
let lastInfo: SchemeInfo | null = null;

/** What the readouts show of a scheme. Throws the core's Error on an invalid pair. */
export function schemeInfo(points: number, arity: number): SchemeInfo {
  if (lastInfo?.points === points && lastInfo.arity === arity) return lastInfo;
  const s = schemeOf(points, arity);
  lastInfo = Object.freeze({
    name: s.name(),
    points: s.points(),
    arity: s.arity(),
    reproductionDegree: s.reproductionDegree(),
    support: Object.freeze(s.support()),
    firstIndex: s.firstIndex(),
    coefficientCount: s.coefficientCount(),
    coefficients: s.coefficientCount() > MAX_LISTED_COEFFICIENTS ? null : Object.freeze(s.coefficients()),
  });
  return lastInfo;
}

/** The exact rule (3) behind refined point `index` of one level made from n coarse points. */
export function stencil(
  points: number,
  arity: number,
  n: number,
  index: number,
  closed: boolean,
  mask: MaskAt | null = null,
): { indices: number[]; weights: string[] } {
  const s = drawingSchemeOf(points, arity, mask);
  return { indices: Array.from(s.stencilIndices(n, index, closed)), weights: s.stencilWeights(n, index, closed) };
}

/** The core's analysis JSON of a scheme or a typed mask; throws the core's Error when invalid. */
export function analysisJson(
  job: { kind: 'scheme'; points: number; arity: number } | ({ kind: 'mask' } & MaskSpec),
): string {
  return job.kind === 'scheme' ? schemeOf(job.points, job.arity).analyze() : userMaskOf(job).analyze();
}
