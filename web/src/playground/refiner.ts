// Refinement for the 2D view: every level of every shape, through the wasm core, with a cache so that
// dragging one point of one shape recomputes only that shape. Large requests run in a Web Worker
// (core/refine-client.ts, core/refine.worker.ts) so that the page never freezes; the worker keeps
// their points and sends each large level reduced to the view's screen (a few thousand points that
// draw the same picture to within half a pixel), again for each new view, without refining again.

import { flatten, pushLevels } from '../core/levels';
import type { RefineService } from '../core/refine-client';
import { sharedClient } from '../core/refine-pool';
import type { Display2d, LevelData } from '../core/refine-protocol';
import { drawingKey, drawingSchemeOf, type MaskAt } from '../core/schemes';
import { comparisonProblem } from '../state/budget';
import { type AppState, drawnArity, drawnMask, refinable, refinedCount, type Shape } from '../state/state';
import { displayFor, displayKey, type ViewDisplay } from './view-display';

/** A level as the 2D view holds it: all its points, or (from the worker) the ones its screen shows. */
export type Level = LevelData;

/** A level of which the page has every point. */
export const fullLevel = (coords: Float64Array): Level => ({ count: coords.length >> 1, coords, indices: null });

/** One shape at levels 0..L: levels[0] is the control polygon (flat x,y). Empty when not refinable. */
export interface ShapeLevels {
  readonly levels: readonly Level[];
  readonly error: string | null;
  /** The worker is still making these levels: `levels` are the previous ones, kept meanwhile. */
  readonly pending?: boolean;
}

/**
 * Output points at or above which an edit is refined in the worker, not on the main thread: the
 * worker sends each level reduced to the screen, and stroking the whole level costs more than the
 * round trip from here on. Dragging a point of a 100,000-point curve (`BENCH_ONLY=100k npm run
 * bench:ui`, three runs of each build in turns, 2 vCPUs without a GPU): refined on the page and
 * stroked whole (the former threshold was 200,000), 53-54 curves/s with p95 frames of 33.3 ms;
 * through the worker, its level reduced to 58-59 points, 60 curves/s and p95 frames of 16.7-16.8.
 */
export const WORKER_THRESHOLD = 50_000;
/**
 * The same for the view's first picture, which no drag waits for: while a link opens, the core's
 * code on the page is still cold, and a 2,000-point polygon at level 3 (54,000 points) refined
 * here took 10-15 ms of the first frame's task.
 */
export const FIRST_PICTURE_THRESHOLD = 20_000;

export interface RefinerOptions {
  /** Called when a result from the worker arrived: draw again. */
  readonly onUpdate?: () => void;
  /** Called with a message for the user (the worker stopped and was restarted). */
  readonly onNotice?: (message: string) => void;
  /** Output points per polygon at or above which the worker refines (default WORKER_THRESHOLD). */
  readonly threshold?: number;
  /**
   * The worker client; by default one over refine.worker.ts where the page can start workers.
   * null: always synchronous.
   */
  readonly client?: RefineService | null;
}

/** What one slot (one polygon of one layer) shows: the levels of `shape` under `key`. */
interface Slot {
  shape: Shape | null;
  key: string;
  levels: Level[];
  error: string | null;
  /** Sequence number of what is shown: an older result never replaces a newer one. */
  seq: number;
  /** The newest request sent to the worker for this slot, until its answer comes. */
  want: { shape: Shape; key: string; levels: number; seq: number } | null;
  /** Whether levels 1.. came from the worker, which keeps them in full; for which display. */
  inWorker: boolean;
  displayed: string;
  /** The display of the reduction asked for and not yet answered. */
  reducing: string | null;
}

let sequence = 0;

/** What a slot's levels were made with: the scheme and the topology. */
const slotKey = (points: number, arity: number, closed: boolean, mask: MaskAt | null = null): string =>
  `${drawingKey(points, arity, mask)},${closed ? 1 : 0}`;

/** Refines on this thread from the levels in `base` up to `levels`; stops at the core's first refusal. */
function refineHere(
  base: readonly Level[],
  points: number,
  arity: number,
  levels: number,
  closed: boolean,
  mask: MaskAt | null,
): { levels: Level[]; error: string | null } {
  const made = base.map((l) => l.coords);
  let error: string | null = null;
  try {
    const scheme = drawingSchemeOf(points, arity, mask);
    pushLevels(scheme, made, 2, levels, closed);
  } catch (e) {
    error = e instanceof Error ? e.message : String(e);
  }
  return { levels: made.map((c, l) => base[l] ?? fullLevel(c)), error };
}

/**
 * Refines polygons level by level, remembering per slot (the i-th polygon of a layer) what it made,
 * so that dragging one point of one polygon recomputes only that polygon. Small requests are
 * computed at once (smooth dragging); large ones go to the worker, and until their answer comes the
 * slot keeps showing its previous levels (with the current control polygon) and says `pending`.
 * The worker's levels come reduced to the display given with the request; when the display changes
 * (zoom, pan, resize) the slot asks the worker for them again, without refining again.
 * Memory stays bounded: a slot holds one picture, whatever the undo history holds.
 */
export class Refiner {
  private slots = new Map<string, Slot>();
  private readonly threshold: number;
  private readonly client: RefineService | null;

  constructor(private readonly opts: RefinerOptions = {}) {
    this.threshold = opts.threshold ?? WORKER_THRESHOLD;
    this.client = opts.client !== undefined ? opts.client : sharedClient((m) => opts.onNotice?.(m));
  }

  /** Whether any slot waits for the worker. */
  get pending(): boolean {
    for (const s of this.slots.values()) if (s.want || s.reducing !== null) return true;
    return false;
  }

  /** The worker, for the full points of the levels it keeps (null: every level is whole on the page). */
  get worker(): RefineService | null {
    return this.client;
  }

  /** Whether a slot must refine to show `shape` at `levels` (it has not got those levels yet). */
  private needsWork(slotId: string, shape: Shape, key: string, levels: number, closed: boolean): boolean {
    const slot = this.slots.get(slotId);
    if (!refinable(shape.length, closed)) return false;
    const same = slot !== undefined && slot.shape === shape && slot.key === key;
    return !(same && (slot.error !== null || slot.levels.length > levels));
  }

  /**
   * One polygon in a slot, by the family's (points, arity) or by `mask` (then `arity` is the
   * mask's). Refined here when small, in the worker when it makes WORKER_THRESHOLD points or more,
   * or when `offload` says the whole request does (many polygons at once); the worker's levels are
   * reduced for `view` (without a view they come whole).
   */
  shape(
    shape: Shape,
    points: number,
    arity: number,
    levels: number,
    closed: boolean,
    slotId = 'main:0',
    offload = false,
    view: ViewDisplay | null = null,
    mask: MaskAt | null = null,
  ): ShapeLevels {
    const key = slotKey(points, arity, closed, mask);
    let slot = this.slots.get(slotId);
    if (!slot) {
      slot = {
        shape: null,
        key: '',
        levels: [],
        error: null,
        seq: 0,
        want: null,
        inWorker: false,
        displayed: '',
        reducing: null,
      };
      this.slots.set(slotId, slot);
    }
    const same = slot.shape === shape && slot.key === key;
    if (!refinable(shape.length, closed)) {
      const base = same ? slot.levels.slice(0, 1) : [fullLevel(flatten(shape))];
      this.show(slotId, slot, shape, key, base, null, ++sequence, false);
      return { levels: slot.levels, error: null };
    }
    const display = view ? displayFor(view, levels) : undefined;
    if (same && (slot.error !== null || slot.levels.length > levels)) {
      if (display && slot.inWorker && slot.want === null) this.reduceAgain(slotId, slot, display);
      return { levels: slot.levels.slice(0, levels + 1), error: slot.error };
    }
    // The worker's levels can only be made again from the start: it holds them, the page does not.
    const base = same && !slot.inWorker ? slot.levels : [fullLevel(flatten(shape))];

    const small = !offload && refinedCount(shape.length, arity, levels, closed) < this.threshold;
    if (!this.client?.available || small) {
      const made = refineHere(base, points, arity, levels, closed, mask);
      this.show(slotId, slot, shape, key, made.levels, made.error, ++sequence, false);
      return { levels: made.levels.slice(0, levels + 1), error: made.error };
    }
    this.ask(slotId, slot, { shape, key, points, arity, levels, closed, mask, base: base.slice(0, 1), display });
    // Meanwhile: the current control polygon over the levels last made in this slot.
    const shown = slot.levels.length > 0 ? slot.levels.slice(1, levels + 1) : [];
    return { levels: [base[0], ...shown], error: null, pending: true };
  }

  /** Sends a refinement to the worker, unless the same one is on its way. */
  private ask(slotId: string, slot: Slot, r: Ask): void {
    const w = slot.want;
    if (w && w.shape === r.shape && w.key === r.key && w.levels >= r.levels) return;
    const want = { shape: r.shape, key: r.key, levels: r.levels, seq: ++sequence };
    slot.want = want;
    slot.reducing = null;
    this.workerJobs++;
    const { points, arity, levels, closed, mask, base, display } = r;
    const job = { points, arity, dim: 2, levels, closed, coords: base[0].coords, display, mask };
    this.client?.request(slotId, job, (o) => {
      const current = this.slots.get(slotId);
      if (!current) return;
      if (current.want === want) current.want = null;
      if (o.ok) {
        const made = [...base, ...(o.levels ?? [])];
        this.show(slotId, current, r.shape, r.key, made, null, want.seq, true, display ? displayKey(display) : '');
      } else if (o.unavailable) {
        // No worker (it could not be fetched): a pause on the main thread beats no picture.
        const made = refineHere(base, points, arity, levels, closed, mask);
        this.show(slotId, current, r.shape, r.key, made.levels, made.error, want.seq, false);
      } else this.show(slotId, current, r.shape, r.key, base.slice(), o.message, want.seq, false);
      this.opts.onUpdate?.();
    });
  }

  /** Asks the worker for the slot's levels reduced for a new display (once per display). */
  private reduceAgain(slotId: string, slot: Slot, display: Display2d): void {
    const k = displayKey(display);
    if (k === slot.displayed || k === slot.reducing) return;
    slot.reducing = k;
    const seq = slot.seq;
    this.client?.request(slotId, { type: 'reduce', slot: slotId, display }, (o) => {
      const current = this.slots.get(slotId);
      if (!current || current.reducing !== k) return;
      current.reducing = null;
      if (current.seq !== seq || !current.shape) return; // a newer picture came meanwhile
      if (o.ok && o.levels) {
        this.show(slotId, current, current.shape, current.key, [current.levels[0], ...o.levels], null, seq, true, k);
      } else if (!o.ok && (o.lost || o.unavailable)) {
        // The worker was restarted (or is gone): the next frame refines this slot again.
        current.shape = null;
      }
      this.opts.onUpdate?.();
    });
  }

  /** Every polygon of a layer ('main', or 'compare' for the second scheme). */
  all(
    shapes: readonly Shape[],
    points: number,
    arity: number,
    levels: number,
    closed: boolean,
    layer = 'main',
    view: ViewDisplay | null = null,
    mask: MaskAt | null = null,
  ): ShapeLevels[] {
    // The work this request makes, over the polygons that need it: from WORKER_THRESHOLD points on,
    // all of it goes to the worker (64 polygons at level 5 took 160 ms here), while a drag that
    // changes one small polygon stays on the page and follows the pointer.
    const key = slotKey(points, arity, closed, mask);
    let work = 0;
    shapes.forEach((s, i) => {
      if (this.needsWork(`${layer}:${i}`, s, key, levels, closed))
        work += refinedCount(s.length, arity, levels, closed);
    });
    const offload = work >= (this.shown === 0 ? Math.min(this.threshold, FIRST_PICTURE_THRESHOLD) : this.threshold);
    const out = shapes.map((s, i) =>
      this.shape(s, points, arity, levels, closed, `${layer}:${i}`, offload, view, mask),
    );
    // Polygons that are gone free their slots (and what the worker keeps for them).
    for (const id of [...this.slots.keys()]) {
      const [l, i] = id.split(':');
      if (l === layer && Number(i) >= shapes.length) {
        if (this.slots.get(id)?.inWorker) this.client?.release(id);
        else this.client?.cancel(id);
        this.slots.delete(id);
      }
    }
    return out;
  }

  /** How many polygons were sent to the worker so far (tools and tests see where the work went). */
  workerJobs = 0;

  /** How many refined pictures have been taken for display so far (tools count it to see progress). */
  get pictures(): number {
    return this.shown;
  }

  private shown = 0;

  private show(
    slotId: string,
    slot: Slot,
    shape: Shape,
    key: string,
    levels: Level[],
    error: string | null,
    seq: number,
    inWorker: boolean,
    displayed = '',
  ): void {
    if (seq < slot.seq) return;
    if (slot.levels !== levels && seq > slot.seq) this.shown++;
    if (slot.inWorker && !inWorker) this.client?.release(slotId);
    slot.shape = shape;
    slot.key = key;
    slot.levels = levels;
    slot.error = error;
    slot.seq = seq;
    slot.inWorker = inWorker;
    slot.displayed = displayed;
    // A newer picture made here makes a waiting request moot.
    if (slot.want && slot.want.seq < seq) {
      slot.want = null;
      this.client?.cancel(slotId);
    }
  }
}

/** A refinement for the worker: the slot's new shape and what it makes. */
interface Ask {
  readonly shape: Shape;
  readonly key: string;
  readonly points: number;
  readonly arity: number;
  readonly levels: number;
  readonly closed: boolean;
  readonly mask: MaskAt | null;
  /** Level 0 (the control polygon), whole. */
  readonly base: readonly Level[];
  readonly display: Display2d | undefined;
}

/** Points per level 0..L summed over the shapes (what the readout and data-point-count show). */
export function countsPerLevel(shapes: readonly Shape[], arity: number, levels: number, closed: boolean): number[] {
  const out: number[] = [];
  for (let l = 0; l <= levels; l++) {
    let t = 0;
    for (const s of shapes)
      t += refinable(s.length, closed) ? refinedCount(s.length, arity, l, closed) : l === 0 ? s.length : 0;
    out.push(t);
  }
  return out;
}

/**
 * Points per level as drawn. A mask's open polylines keep the points its parameter window holds
 * (one fewer for half-integer centres such as Chaikin's), so its counts are read off the levels made.
 */
export function drawnCounts(s: AppState, levelData: readonly (readonly Level[])[]): number[] {
  if (!drawnMask(s)) return countsPerLevel(s.shapes, s.arity, s.levels, s.closed);
  return Array.from({ length: s.levels + 1 }, (_, l) => levelData.reduce((t, x) => t + (x[l]?.count ?? 0), 0));
}

/** What the 2D view draws: every level of every shape, and the comparison scheme's last level. */
export interface Picture {
  readonly levelData: (readonly Level[])[];
  readonly compare: Level[] | null;
  /** The core's first refusal, if any. */
  readonly error: string | undefined;
  /** The core's first refusal of the comparison's refinement, if any (nothing of it is drawn then). */
  readonly compareError?: string | undefined;
}

export function refinePicture(refiner: Refiner, s: AppState, view: ViewDisplay | null = null): Picture {
  const levels = s.levels;
  const all = refiner.all(s.shapes, s.points, drawnArity(s), levels, s.closed, 'main', view, drawnMask(s));
  const error = firstError(all);
  const fits = comparisonProblem(s) === null;
  const c = s.compare;
  const m = s.userMask;
  const other =
    c.kind === 'scheme' && fits
      ? refiner.all(s.shapes, c.points, c.arity, levels, s.closed, 'compare', view)
      : c.kind === 'mask' && m && fits
        ? refiner.all(s.shapes, s.points, m.arity, levels, s.closed, 'compare', view, { ...m, value: s.paramValue })
        : null;
  const compare = other?.map((x) => x.levels[levels]).filter((x): x is Level => !!x && x.coords.length > 0) ?? null;
  return { levelData: all.map((x) => x.levels), compare, error, compareError: other ? firstError(other) : undefined };
}

const firstError = (all: readonly { readonly error: string | null }[]): string | undefined =>
  all.map((x) => x.error).find((x) => x !== null) ?? undefined;
