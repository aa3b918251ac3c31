// Smoothness against the parameter: the range and the number of values, Run and Cancel, a progress
// bar, the plot (click it to set the parameter) and the located class boundaries in words.
// The analysis runs in the sweep worker; nothing here waits for it.

import type { Actions } from '../../state/actions';
import type { AppState } from '../../state/state';
import { maskParameter } from '../../state/state';
import { h, NoticeSlot, setProp } from '../../ui/dom';
import { readRational, toNumber } from '../../ui/rational';
import { setParamValue } from '../design-actions';
import type { ParameterRange } from '../parameter-range';
import { createSweepClient, type SweepClient } from './sweep-client';
import { type SweepPlotData, type SweepReference, sweepPlotSvg } from './sweep-plot';
import { type SweepBoundary, type SweepPoint, sweepProblem } from './sweep-run';
import { boundaryCount, boundaryText } from './sweep-text';

const PLOT_WIDTH = 320;
const PLOT_HEIGHT = 220;

/** A value picked on the plot, as short exact text: 5 significant digits. */
export const pickedValue = (x: number): string => String(Number(x.toPrecision(5)));

/**
 * What the status line adds when values had no analysis: with every value refused the plot is
 * empty, and the reason (the core's message for the first) is what the reader needs.
 */
export function refusedNote(points: readonly SweepPoint[]): string {
  const refused = points.filter((p) => p.error !== null);
  if (refused.length === 0) return '';
  const all = refused.length === points.length ? 'every value' : `${refused.length} of ${points.length} values`;
  return ` No analysis at ${all}: at ${refused[0].value}, ${refused[0].error}`;
}

export class SweepSection {
  readonly el: HTMLElement;
  private readonly countIn = h('input', {
    type: 'text',
    size: 6,
    value: '101',
    'data-testid': 'sweep-count',
    'aria-label': 'Number of values',
  });
  private readonly run = h('button', { type: 'button', 'data-testid': 'sweep-run', text: 'Run' });
  private readonly cancel = h('button', {
    type: 'button',
    'data-testid': 'sweep-cancel',
    text: 'Cancel',
    disabled: true,
  });
  private readonly progress = h('progress', {
    max: 1,
    value: 0,
    'data-testid': 'sweep-progress',
    'aria-label': 'Sweep progress',
  });
  private readonly status = h('p', { class: 'subtle', 'data-testid': 'sweep-status', 'aria-live': 'polite' });
  private readonly plotBox = h('div', { class: 'sweep-plot-box' });
  private readonly list = h('ul', { class: 'sweep-boundaries', 'data-testid': 'sweep-boundaries' });
  private readonly notice: NoticeSlot;
  private readonly client: SweepClient | null = createSweepClient();
  private data: Omit<SweepPlotData, 'current'> | null = null;
  private points: SweepPoint[] = [];
  private boundaries: SweepBoundary[] = [];
  private current: number | null = null;
  /** The animation frame a draw is queued for, or 0. */
  private drawFrame = 0;
  private mask: AppState['userMask'] | undefined = undefined;

  constructor(
    private readonly actions: Actions,
    private readonly range: () => ParameterRange,
    private readonly references: () => readonly SweepReference[],
  ) {
    this.run.addEventListener('click', () => this.start());
    this.cancel.addEventListener('click', () => this.stop('Cancelled; the plot shows the values analysed so far.'));
    this.el = h(
      'div',
      { class: 'sweep', 'data-testid': 'sweep', hidden: true },
      h('h3', { text: 'Smoothness against the parameter' }),
      h('div', { class: 'param-row' }, h('label', {}, 'values ', this.countIn), ' ', this.run, ' ', this.cancel),
      this.progress,
      this.status,
      this.plotBox,
      this.list,
    );
    this.notice = new NoticeSlot(this.el);
  }

  update(s: AppState): void {
    if (s.userMask !== this.mask) {
      // Another mask: the plot of the old one would mislead.
      this.mask = s.userMask;
      // Dropped before the stop, which would draw the old mask's plot only to be thrown away.
      this.data = null;
      if (this.client?.running) this.stop('Stopped: the mask changed.');
      this.plotBox.replaceChildren();
      this.list.replaceChildren();
    }
    const name = s.userMask ? maskParameter(s.userMask.coefficients) : null;
    setProp(this.el, 'hidden', !(name?.ok && name.value !== null));
    const v = s.paramValue === null ? null : readRational(s.paramValue);
    const x = v ? toNumber(v) : null;
    if (x !== this.current) {
      this.current = x;
      this.queueDraw();
    }
  }

  private start(): void {
    const s = this.actions.store.get();
    const m = s.userMask;
    const r = this.range();
    const count = Number(this.countIn.value.trim());
    const lo = readRational(r.lo);
    const hi = readRational(r.hi);
    const problem = sweepProblem(lo, hi, count);
    if (!m || !lo || !hi || problem) {
      this.notice.set(`No sweep: ${problem ?? 'there is no mask'}.`);
      return;
    }
    if (!this.client) {
      this.notice.set('No sweep: this browser cannot start the worker it runs in.');
      return;
    }
    const name = maskParameter(m.coefficients);
    this.notice.set(null);
    this.points = [];
    this.boundaries = [];
    this.data = {
      lo: toNumber(lo),
      hi: toNumber(hi),
      points: this.points,
      boundaries: this.boundaries,
      references: this.references(),
      name: name.ok ? (name.value ?? '') : '',
    };
    this.progress.max = count;
    this.progress.value = 0;
    this.el.dataset.state = 'running';
    this.run.disabled = true;
    this.cancel.disabled = false;
    this.status.textContent = `Analysing ${count} values…`;
    this.client.start(
      { arity: m.arity, coefficients: m.coefficients, first: m.first, lo: r.lo, hi: r.hi, count },
      {
        onPoint: (p, done, total) => {
          this.points.push(p);
          this.progress.value = done;
          this.status.textContent =
            done < total ? `Analysed ${done} of ${total} values…` : 'Locating the class boundaries…';
          this.queueDraw();
        },
        onBoundary: (b) => {
          this.boundaries.push(b);
          this.queueDraw();
        },
        onDone: (valuesMs, ms) => {
          this.el.dataset.valuesMs = valuesMs.toFixed(1);
          this.el.dataset.totalMs = ms.toFixed(1);
          const secs = (x: number): string => (x / 1000).toFixed(2);
          this.finish(
            `${count} values in ${secs(valuesMs)} s; ${boundaryCount(this.boundaries)}, ${secs(ms)} s in all.` +
              refusedNote(this.points),
          );
        },
        onError: (message) => this.stop(`Stopped: ${message}.`),
      },
    );
  }

  private stop(message: string): void {
    this.client?.cancel();
    this.finish(message);
  }

  private finish(message: string): void {
    this.el.dataset.state = 'done';
    this.run.disabled = false;
    this.cancel.disabled = true;
    this.status.textContent = message;
    // Drawn now, not in a frame: whoever sees the state say "done" sees the final plot and
    // boundaries with it (a frame later, a reader of the finished sweep found them missing).
    if (this.drawFrame !== 0) cancelAnimationFrame(this.drawFrame);
    this.drawFrame = 0;
    this.draw();
  }

  /** Draws in the next frame: points come faster than frames, and a frame draws them all. */
  private queueDraw(): void {
    if (this.drawFrame !== 0 || !this.data) return;
    this.drawFrame = requestAnimationFrame(() => {
      this.drawFrame = 0;
      this.draw();
    });
  }

  private draw(): void {
    if (!this.data) return;
    const data = { ...this.data, current: this.current };
    const svg = sweepPlotSvg(data, PLOT_WIDTH, PLOT_HEIGHT, (x) => {
      this.notice.set(setParamValue(this.actions, pickedValue(x)));
    });
    svg.setAttribute('aria-label', `Hölder bounds and Sobolev estimate of the mask against ${data.name}`);
    this.plotBox.replaceChildren(svg);
    this.list.replaceChildren(
      ...this.boundaries.map((b) =>
        h('li', {
          'data-low': b.low,
          'data-high': b.high,
          'data-proven': String(b.proven),
          class: b.proven ? undefined : 'sweep-boundary-open',
          text: boundaryText(b),
        }),
      ),
    );
  }
}
