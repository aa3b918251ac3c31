// The 3D view's accuracy readout, computed a slice at a time: tens of thousands of nearest-point
// searches would otherwise freeze the page for seconds. The previous table stays, marked busy,
// until the new one is complete; a newer geometry abandons the run.

import { setAttr } from '../ui/dom';
import type { AccuracyReadout } from './accuracy';
import { renderErrorPlot, renderErrorTable } from './error-readout';

/** Longest stretch of accuracy work before the page gets a turn. */
const ACCURACY_SLICE_MS = 12;

/** How long a run waits while a control point is dragged (the readout follows a pause). */
const DRAG_PAUSE_MS = 200;

export class AccuracyRun {
  /** The geometry the readout shows ('' before the first). */
  private doneFor = '';
  /** The geometry whose readout is being computed ('' when none). */
  private runningFor = '';
  private timer = 0;

  /** `currentKey`: the geometry the view shows now (a run for another one is abandoned). */
  constructor(
    private readonly table: HTMLTableElement,
    private readonly plot: SVGSVGElement,
    private readonly currentKey: () => string,
  ) {}

  /**
   * Shows the readout of geometry `key`, from the steps `start` makes when the run begins (in a
   * task of its own: the render that asks is long enough). A run already going for `key` goes on:
   * a second render in one task must not restart it. `pause`: wait out a drag first.
   */
  show(key: string, start: () => Generator<void, AccuracyReadout, void>, pause: boolean): void {
    if (this.doneFor === key || this.runningFor === key) return;
    this.stop();
    this.runningFor = key;
    setAttr(this.table, 'aria-busy', 'true');
    const run = (): void => {
      const steps = start();
      const slice = (): void => {
        this.timer = 0;
        if (this.currentKey() !== key) {
          this.runningFor = '';
          return;
        }
        const until = performance.now() + ACCURACY_SLICE_MS;
        let r = steps.next();
        while (!r.done && performance.now() < until) r = steps.next();
        if (!r.done) {
          this.timer = window.setTimeout(slice, 0);
          return;
        }
        this.doneFor = key;
        this.runningFor = '';
        const { rows, size, unmeasured } = r.value;
        renderErrorTable(this.table, rows, size, unmeasured);
        renderErrorPlot(this.plot, rows, { size });
        this.table.removeAttribute('aria-busy');
      };
      slice();
    };
    this.timer = window.setTimeout(run, pause ? DRAG_PAUSE_MS : 0);
  }

  /** Abandons the run in progress (the next show starts afresh, without a pause). */
  stop(): void {
    window.clearTimeout(this.timer);
    this.timer = 0;
    this.runningFor = '';
  }
}
