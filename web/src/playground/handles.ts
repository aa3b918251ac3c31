// The control points on the stage: live SVG circles that can be focused, clicked, dragged, moved
// with the arrow keys and deleted. Their look matches the exports' (draw/handles.ts). Many new
// points get their circles over several tasks (handle-batch.ts), so that no task is long.

import { type D3DragEvent, drag } from 'd3-drag';
import { toScreen, type View } from '../draw/plane';
import { HANDLE_RADIUS } from '../draw/styles';
import type { AppState, Pt } from '../state/state';
import { setAttr } from '../ui/dom';
import { formatCoordinate } from '../ui/format';
import { afterNextFrame } from '../ui/tasks';
import type { PointRef } from './editor';
import { handleBatch, NEW_HANDLES_PER_TASK } from './handle-batch';
import type { GSel } from './stage';

export interface Datum {
  readonly shape: number;
  readonly index: number;
  readonly p: Pt;
  readonly n: number;
}

/** What the handles ask of the playground. */
export interface HandleHost {
  readonly view: View;
  readonly selected: PointRef | null;
  /** Control points in the hovered stencil ("shape:index"). */
  readonly inStencil: ReadonlySet<string>;
  /** The shape new points go to, or -1 while a new polygon is pending. */
  readonly activeShape: number;
  /** Whether the points may be dragged (not locked). */
  readonly editable: boolean;
  readonly svg: SVGSVGElement;
  select(ref: PointRef): void;
  remove(ref: PointRef): void;
  key(e: KeyboardEvent, ref: PointRef): void;
  dragStart(ref: PointRef): void;
  dragTo(ref: PointRef, sx: number, sy: number): void;
  dragEnd(): void;
}

const keyOf = (d: { shape: number; index: number }): string => `${d.shape}:${d.index}`;
const refOf = (d: Datum): PointRef => ({ shape: d.shape, index: d.index });

function label(d: Datum): string {
  const at = `(${formatCoordinate(d.p[0])}, ${formatCoordinate(d.p[1])})`;
  return `Point ${d.index + 1} of ${d.n}, polygon ${d.shape + 1}, at ${at}. Arrow keys move it, Delete removes it.`;
}

/** The control point an event happened on (its datum, which d3 keeps on the circle), if any. */
function datumOf(e: Event | null | undefined): Datum | undefined {
  const target = e?.target as Element | null | undefined;
  const circle = target?.closest?.('circle[data-testid="control-point"]') as (Element & { __data__?: Datum }) | null;
  return circle?.__data__;
}

/**
 * The control points' events, listened to once on their group (one set of listeners, not six per
 * circle: creating 2,000 circles with their own cost tens of milliseconds), always asking the
 * current host.
 */
export function listenToHandles(g: GSel, host: () => HandleHost): void {
  // Chromium puts an SVG group that listens to keys into the tab order: the points are the stops.
  g.attr('tabindex', -1);
  g.on('keydown', (e: KeyboardEvent) => {
    const d = datumOf(e);
    if (d) host().key(e, refOf(d));
  });
  g.on('focusin', (e: FocusEvent) => {
    const d = datumOf(e);
    const sel = host().selected;
    if (d && (sel?.shape !== d.shape || sel?.index !== d.index)) host().select(refOf(d));
  });
  g.on('click', (e: MouseEvent) => {
    const d = datumOf(e);
    if (!d) return;
    e.stopPropagation();
    host().select(refOf(d));
  });
  g.on('dblclick', (e: MouseEvent) => {
    const d = datumOf(e);
    if (!d) return;
    e.stopPropagation();
    e.preventDefault();
    host().remove(refOf(d));
  });
  const dragger = drag<SVGGElement, unknown, Datum>()
    .container(() => host().svg)
    // No control point under the press: no subject, so no drag (d3-drag ignores the gesture).
    .subject((e: D3DragEvent<SVGGElement, unknown, Datum>) => datumOf(e.sourceEvent as Event) as Datum)
    .filter((e: MouseEvent) => host().editable && !e.button && !e.ctrlKey)
    .on('start', (e: D3DragEvent<SVGGElement, unknown, Datum>) => host().dragStart(refOf(e.subject)))
    .on('drag', (e: D3DragEvent<SVGGElement, unknown, Datum>) => host().dragTo(refOf(e.subject), e.x, e.y))
    .on('end', () => host().dragEnd());
  g.call(dragger);
}

/** What a circle shows, as attribute values in APPLIED order, and the datum its label was made for. */
interface Drawn {
  d: Datum;
  label: string;
  values: string[];
}

type HandleElement = SVGCircleElement & { __drawn?: Drawn };

/** The attributes a render may change, in the order of Drawn.values. */
const APPLIED = ['data-key', 'data-shape', 'data-index', 'data-x', 'data-y', 'aria-label', 'aria-pressed', 'cx', 'cy'];
const CLASS = APPLIED.length;

/** What changes between renders is set, nothing else: 2,000 circles times ten attributes add up. */
function apply(el: HandleElement, d: Datum, host: HandleHost, selected: boolean): void {
  const prev = el.__drawn;
  const sameLabel = prev && prev.d.p[0] === d.p[0] && prev.d.p[1] === d.p[1] && prev.d.n === d.n;
  const labelText = sameLabel && prev.d.shape === d.shape && prev.d.index === d.index ? prev.label : label(d);
  const [cx, cy] = toScreen(host.view, d.p[0], d.p[1]);
  const cls = [
    selected ? 'selected' : '',
    host.inStencil.has(keyOf(d)) ? 'in-stencil' : '',
    d.shape === host.activeShape ? 'active-shape' : '',
  ]
    .filter(Boolean)
    .join(' ');
  const values = [keyOf(d), String(d.shape), String(d.index), String(d.p[0]), String(d.p[1])];
  values.push(labelText, String(selected), String(cx), String(cy), cls);
  for (let i = 0; i < values.length; i++) {
    if (prev?.values[i] === values[i]) continue;
    el.setAttribute(i === CLASS ? 'class' : APPLIED[i], values[i]);
  }
  el.__drawn = { d, label: labelText, values };
}

/**
 * Draws the control points of `s`, making at most `budget` new circles (the selected point's is
 * always made); returns whether every point has its circle. `onlyNew`: the circles that exist show
 * this state and host already (a later batch of the same drawing), so only new ones are set.
 */
export function renderHandles(
  g: GSel,
  s: AppState,
  host: HandleHost,
  budget = NEW_HANDLES_PER_TASK,
  onlyNew = false,
): boolean {
  const sel = host.selected;
  const data: Datum[] = s.shapes.flatMap((shape, si) =>
    shape.map((p, i) => ({ shape: si, index: i, p, n: shape.length })),
  );
  const existing = new Set(g.selectAll<SVGCircleElement, Datum>('circle').data().map(keyOf));
  const batch = handleBatch(data, keyOf, existing, budget, sel ? keyOf(sel) : null);
  g.selectAll<SVGCircleElement, Datum>('circle')
    .data(batch.shown, keyOf)
    .join((enter) =>
      enter
        .append('circle')
        .attr('r', HANDLE_RADIUS)
        .attr('data-testid', 'control-point')
        .attr('role', 'button')
        .attr('tabindex', 0),
    )
    .each(function (d) {
      const el = this as HandleElement;
      if (onlyNew && el.__drawn) return;
      apply(el, d, host, sel?.shape === d.shape && sel?.index === d.index);
    });
  return batch.complete;
}

/**
 * The control points' layer: draws what it is given, and when a large set of points leaves
 * circles to make, makes them a batch per display frame, each in a task of its own right after
 * the frame (the frame's own task draws the curves; and batches that ran between two frames would
 * leave their style and layout to one). The newest state and host win.
 */
export class HandleLayer {
  /** Cancels the batch waiting for the next frame. */
  private cancelNext: () => void = () => undefined;
  private todo: { s: AppState; host: HandleHost } | null = null;
  /** The drawing the existing circles show. */
  private applied: { s: AppState; host: HandleHost } | null = null;

  constructor(
    private readonly g: GSel,
    host: () => HandleHost,
  ) {
    listenToHandles(g, host);
  }

  /** Whether circles are still to be made (tests and tools read it from the group's data-pending). */
  get pending(): boolean {
    return this.todo !== null;
  }

  draw(s: AppState, host: HandleHost): void {
    this.todo = { s, host };
    // More circles to make than a batch: none in this task, the frame's own, which draws the curves
    // and lays out the page (the first 250 circles of a 2,000-point link added 10-15 ms to it).
    const points = s.shapes.reduce((n, shape) => n + shape.length, 0);
    if (points - this.g.selectAll('circle').size() > NEW_HANDLES_PER_TASK) {
      this.cancelNext();
      this.cancelNext = afterNextFrame(this.step);
      setAttr(this.g.node() as SVGGElement, 'data-pending', String(this.pending));
    } else this.step();
  }

  private readonly step = (): void => {
    this.cancelNext();
    this.cancelNext = () => undefined;
    const todo = this.todo;
    if (!todo) return;
    const later = this.applied === todo;
    this.applied = todo;
    if (renderHandles(this.g, todo.s, todo.host, NEW_HANDLES_PER_TASK, later)) this.todo = null;
    else this.cancelNext = afterNextFrame(this.step);
    setAttr(this.g.node() as SVGGElement, 'data-pending', String(this.pending));
  };
}

/**
 * What the handles show, as a key: they change only with the points, the view, the selection, the
 * stencil and the locks, not when the worker's levels arrive (2,000 circles cost tens of
 * milliseconds to update), so the view redraws them only when this key (or the points) changes.
 */
export function handlesKeyOf(host: HandleHost, lock: readonly string[]): string {
  const { view: v, selected: sel } = host;
  return [v.k, v.x, v.y, sel?.shape, sel?.index, [...host.inStencil].join(), host.activeShape].concat(lock).join('|');
}
