// The control points as a table of x, y, z fields. Text fields, not number fields, so that a typo
// reaches the view and is explained (a number field would silently turn it into "").

import { setProp, tableHead } from '../ui/dom';
import { formatCoordinate } from '../ui/format';

export { formatCoordinate };

export type PointEdit = (index: number, axis: 0 | 1 | 2, text: string) => void;

const AXIS_NAMES = ['x', 'y', 'z'] as const;

/**
 * Rows made in one task. A table of hundreds of points is hundreds of text fields to create and lay
 * out: made at once, they held up the view's first picture, so the rest follow a batch a task.
 */
export const ROWS_PER_TASK = 64;

/**
 * The shortest time between two writes of the fields while a point is dragged. A new value in a
 * text field makes the browser lay out the page and repaint the whole scrolling table, hundreds of
 * fields: 8-12 ms of a 16.7 ms frame on the page's main thread when written every frame of a 3D
 * drag (Chromium traces), which then missed frames. Four writes a second keep the numbers moving.
 */
export const LIVE_WRITE_MS = 250;

export interface PointTable {
  readonly element: HTMLTableElement;
  /**
   * Shows `coords`; rows are rebuilt only when the count changes, so focus survives edits. The
   * first ROWS_PER_TASK rows come at once (in the next task for an empty table), the others in
   * later tasks (with the latest values). `live`: called on every frame of a drag, so the values
   * are written at most every LIVE_WRITE_MS (the latest ones; a call without it writes at once).
   */
  update(coords: ArrayLike<number>, live?: boolean): void;
}

export function createPointTable(onEdit: PointEdit): PointTable {
  const element = document.createElement('table');
  element.className = 'space-point-table';
  element.dataset.testid = 'control-point-table';
  const [caption, head] = tableHead('Control points', ['#', 'x', 'y', 'z']);
  const body = document.createElement('tbody');
  element.append(caption, head, body);
  let inputs: HTMLInputElement[] = [];
  let latest: ArrayLike<number> = [];
  let timer = 0;

  function addRow(i: number): void {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = String(i);
    tr.append(th);
    for (const axis of [0, 1, 2] as const) {
      const td = document.createElement('td');
      const input = document.createElement('input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.size = 8;
      input.setAttribute('aria-label', `point ${i} ${AXIS_NAMES[axis]}`);
      input.dataset.point = String(i);
      input.dataset.axis = AXIS_NAMES[axis];
      input.addEventListener('change', () => onEdit(i, axis, input.value));
      td.append(input);
      tr.append(td);
      inputs.push(input);
    }
    body.append(tr);
  }

  /** Writes the latest values into the fields from index `from` on (see tableScale). */
  function fill(from: number): void {
    const size = tableScale(latest);
    for (let k = from; k < inputs.length; k++) setProp(inputs[k], 'value', formatCoordinate(latest[k], size));
  }

  const liveFill = new Throttle(() => fill(0), LIVE_WRITE_MS);

  /** Adds the next batch of missing rows, and schedules the one after. */
  function grow(): void {
    timer = 0;
    const made = inputs.length / 3;
    const wanted = latest.length / 3;
    for (let i = made; i < Math.min(wanted, made + ROWS_PER_TASK); i++) addRow(i);
    fill(made * 3);
    if (inputs.length < latest.length) timer = window.setTimeout(grow, 0);
  }

  return {
    element,
    update(coords, live = false) {
      const countChanged = coords.length !== latest.length;
      const first = latest.length === 0;
      latest = Array.from(coords);
      if (!countChanged && live) return liveFill.ask();
      liveFill.cancel();
      if (!countChanged) fill(0);
      else if (first) {
        // An empty table's first rows come in a task of their own too: made in the view's first
        // task, they lengthened it by a quarter (20 ms of 80). A later count change keeps its
        // first batch at once, so that the table is never drawn empty.
        window.clearTimeout(timer);
        timer = window.setTimeout(grow, 0);
      } else {
        window.clearTimeout(timer);
        body.replaceChildren();
        inputs = [];
        grow();
      }
    },
  };
}

/** Runs a job at most once every `ms` milliseconds: asked sooner, it runs once when the time comes. */
class Throttle {
  private last = Number.NEGATIVE_INFINITY;
  private timer = 0;

  constructor(
    private readonly job: () => void,
    private readonly ms: number,
  ) {}

  ask(): void {
    if (this.timer !== 0) return; // the run already waiting does it (the job reads the latest data)
    const wait = this.last + this.ms - performance.now();
    if (wait <= 0) this.run();
    else this.timer = window.setTimeout(() => this.run(), wait);
  }

  /** Forgets a waiting run (the caller does the job itself). */
  cancel(): void {
    window.clearTimeout(this.timer);
    this.timer = 0;
  }

  private run(): void {
    this.timer = 0;
    this.last = performance.now();
    this.job();
  }
}

/**
 * The size that rounding in the table's values is relative to: its largest coordinate, at least
 * 1. The samples of a curve of radius 1000 that lie on a plane of the axes have coordinates like
 * -2.58e-12 there, 0 to the curve's precision, and read 0 as they do at radius 1.
 */
function tableScale(values: ArrayLike<number>): number {
  let size = 1;
  for (let k = 0; k < values.length; k++) size = Math.max(size, Math.abs(values[k]));
  return size;
}
