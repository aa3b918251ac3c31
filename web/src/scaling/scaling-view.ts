// The scaling-function view (?view=scaling): three tabs over the current scheme.
//   plot    ^aφ_N by the cascade, several arities overlaid (sa), derivatives (deriv), the typed mask
//   mask    Tables I/II for any a, the factored symbol, copy as LaTeX/CSV
//   smooth  the smoothness table and its plot against a
// Each tab re-renders only when the state it shows changes, and only while the view is visible.

import { maskCurve, schemeCurve } from '../core/scaling-curves';
import { curveArities } from '../core/scaling-data';
import { maskErrorAt } from '../core/schemes';
import { CURVE_COLORS, MASK_COLOR, type PlotCurve, scalingPlotSvg } from '../draw/scaling-plot';
import { historyOutlook } from '../state/doc-parts';
import { maskName } from '../state/mask-name';
import {
  type AppState,
  drawnMask,
  MAX_LEVELS,
  type ScalingTab,
  schemeProblem,
  type UserMaskSpec,
} from '../state/state';
import type { MountedView, ViewContext } from '../state/view';
import { h, NoticeSlot, setText } from '../ui/dom';
import { noNumber } from '../ui/number-field';
import { nextTask } from '../ui/tasks';
import { undoButtons } from '../ui/undo-buttons';
import { maskTabContent } from './mask-tab';
import { cascadeNotes, kinkNote, overlayNote } from './plot-notes';
import { readScalingArities } from './scaling-url';
import { drawnSmoothnessNote, smoothnessSection } from './smoothness-view';
import './scaling.css';

const TAB_LABELS: Record<ScalingTab, string> = {
  plot: 'Scaling functions',
  mask: 'Tables I and II',
  smooth: 'Smoothness table',
};
/** With a mask drawn, the table tab leads with the mask's table (the paper's tables follow it). */
const DRAWN_MASK_TAB = 'Mask table';
const PLOT_WIDTH = 780;
const PLOT_HEIGHT = 330;
function keyOf(...parts: unknown[]): string {
  return JSON.stringify(parts);
}

class ScalingView implements MountedView {
  private active = false;
  private tabs = new Map<ScalingTab, HTMLButtonElement>();
  private panes: Record<ScalingTab, HTMLElement>;
  private keys: Record<ScalingTab, string> = { plot: '', mask: '', smooth: '' };
  private plotHost = h('div', { class: 'plot-host' });
  private plotNotes = h('div', { class: 'scaling-notes' });
  /** Tables I/II's contents, under the tab's own "Show decimals" control. */
  private maskContent = h('div');
  private decimalsBox = h('input', { type: 'checkbox', 'data-testid': 'mask-decimals' });
  private aritiesIn: HTMLInputElement;
  private derivSel: HTMLSelectElement;
  private levelIn: HTMLInputElement;
  private notice: NoticeSlot;
  /** Counts the plot's renders: a render in steps stops when a newer one has begun. */
  private plotRun = 0;

  constructor(
    private el: HTMLElement,
    private ctx: ViewContext,
  ) {
    el.classList.add('scaling-view');
    const bar = h('div', { class: 'scaling-tabs', role: 'tablist' });
    for (const t of ['plot', 'mask', 'smooth'] as const) {
      const b = h('button', { type: 'button', role: 'tab', 'data-testid': `scaling-tab-${t}`, text: TAB_LABELS[t] });
      b.addEventListener('click', () => this.ctx.actions.setScaling({ tab: t }));
      b.addEventListener('keydown', (e) => this.onTabKey(e, t));
      this.tabs.set(t, b);
      bar.append(b);
    }
    this.aritiesIn = h('input', {
      type: 'text',
      'data-testid': 'scaling-arities',
      'aria-label': 'Arities overlaid',
      placeholder: 'e.g. 3,5',
    });
    this.aritiesIn.addEventListener('change', () => this.setArities());
    this.derivSel = h(
      'select',
      { 'data-testid': 'scaling-deriv', 'aria-label': 'Derivatives' },
      h('option', { value: '0', text: 'none' }),
      h('option', { value: '1', text: 'φ′' }),
      h('option', { value: '2', text: 'φ′ and φ″' }),
    );
    this.derivSel.addEventListener('change', () =>
      this.ctx.actions.setScaling({ deriv: Number(this.derivSel.value) as 0 | 1 | 2 }),
    );
    this.levelIn = h('input', {
      type: 'number',
      min: 0,
      max: MAX_LEVELS,
      step: 1,
      'data-testid': 'scaling-level',
      'aria-label': 'Cascade level',
    });
    this.levelIn.addEventListener('change', () => {
      const kept = this.ctx.store.get().levels;
      const refusal =
        noNumber(this.levelIn, 'Cascade level L', kept) ?? this.ctx.actions.setLevels(Number(this.levelIn.value));
      this.notice.set(refusal);
      if (refusal) this.levelIn.value = String(this.ctx.store.get().levels);
    });
    const controls = h(
      'div',
      { class: 'scaling-controls' },
      h('label', {}, 'Cascade level L', this.levelIn),
      h('label', {}, 'Overlay arities', this.aritiesIn),
      h('label', {}, 'Derivatives (divided differences)', this.derivSel),
    );
    this.notice = new NoticeSlot(controls, 'error');
    this.decimalsBox.addEventListener('change', () =>
      this.ctx.actions.setScaling({ decimals: this.decimalsBox.checked }),
    );
    this.panes = {
      plot: h('div', { class: 'scaling-pane', 'data-pane': 'plot' }, controls, this.plotHost, this.plotNotes),
      mask: h(
        'div',
        { class: 'scaling-pane mask-section', 'data-pane': 'mask' },
        h('label', { class: 'mask-decimals' }, this.decimalsBox, ' Show decimals'),
        this.maskContent,
      ),
      smooth: h('div', { class: 'scaling-pane', 'data-pane': 'smooth' }),
    };
    el.append(bar, this.historyTools(), this.panes.plot, this.panes.mask, this.panes.smooth);
    ctx.store.subscribe((s) => this.update(s));
  }

  /**
   * Undo and Redo beside the tabs: the level here, and the scheme, mask and parameter of the side
   * panel, are edits made while looking at this view. Kept enabled from the store, shown or not.
   */
  private historyTools(): HTMLElement {
    const { store, actions } = this.ctx;
    const buttons = undoButtons({ undo: 'scaling-undo', redo: 'scaling-redo' }, actions);
    const show = (): void => buttons.show(historyOutlook(store, 'scaling'));
    show();
    store.subscribe(show);
    return h('span', { class: 'scaling-history', role: 'group', 'aria-label': 'History' }, buttons.undo, buttons.redo);
  }

  setActive(active: boolean): void {
    this.active = active;
    this.el.hidden = !active;
    if (active) this.update(this.ctx.store.get());
  }

  /** The tab list's keys (WAI-ARIA tabs): arrows move to the previous or next tab, Home and End to the ends. */
  private onTabKey(e: KeyboardEvent, from: ScalingTab): void {
    const order: ScalingTab[] = ['plot', 'mask', 'smooth'];
    const i = order.indexOf(from);
    const to = { ArrowLeft: i - 1, ArrowRight: i + 1, Home: 0, End: order.length - 1 }[e.key];
    if (to === undefined) return;
    e.preventDefault();
    const tab = order[(to + order.length) % order.length];
    this.ctx.actions.setScaling({ tab });
    this.tabs.get(tab)?.focus();
  }

  private setArities(): void {
    const s = this.ctx.store.get();
    // Typed, arities may be separated by spaces or semicolons too ("5 7" was read as 57).
    const typed = this.aritiesIn.value
      .trim()
      .split(/\s*[\s,;]\s*/)
      .join(',');
    const r = readScalingArities(typed, s.points);
    if (!r.ok) {
      this.notice.set(`Overlay not changed: ${r.why}.`);
      return;
    }
    this.notice.set(null);
    this.ctx.actions.setScaling({ scalingArities: r.value.filter((a) => a !== s.arity) });
  }

  private update(s: AppState): void {
    if (!this.active) return;
    const maskTab = this.tabs.get('mask');
    if (maskTab) setText(maskTab, drawnMask(s) ? DRAWN_MASK_TAB : TAB_LABELS.mask);
    for (const [t, b] of this.tabs) {
      b.setAttribute('aria-selected', String(t === s.tab));
      // One tab stop for the tab list; the arrow keys move between the tabs.
      b.tabIndex = t === s.tab ? 0 : -1;
      this.panes[t].hidden = t !== s.tab;
    }
    if (s.tab === 'plot') this.renderPlot(s);
    else if (s.tab === 'mask') this.renderMask(s);
    else this.renderSmooth(s);
  }

  // ---- plot ------------------------------------------------------------------------------------

  private renderPlot(s: AppState): void {
    const key = keyOf(s.points, s.arity, s.scalingArities, s.deriv, s.levels, s.userMask, s.source, s.paramValue);
    if (key === this.keys.plot) return;
    this.keys.plot = key;
    if (document.activeElement !== this.aritiesIn)
      this.aritiesIn.value = s.scalingArities.filter((a) => a !== s.arity).join(',');
    this.derivSel.value = String(s.deriv);
    this.levelIn.value = String(s.levels);
    const run = ++this.plotRun;
    // Until the new plot replaces it, the one shown is another state's: not to be exported as this one's.
    this.plotHost.setAttribute('aria-busy', 'true');
    void this.drawPlot(s, run);
  }

  /**
   * The plot's curves a task each, then the plot itself: on a page just opened, one arity's
   * cascade or the SVG of its 6,000 points took 10-40 ms, and a link to this view made all of it
   * one task of 30-140 ms. A newer render (another state) makes this one stop at its next step.
   */
  private async drawPlot(s: AppState, run: number): Promise<void> {
    const valid = (a: number): boolean => schemeProblem(s.points, a) === null;
    // With src=mask the mask is the scheme: its scaling function alone, solid.
    const drawn = drawnMask(s);
    const arities = drawn ? [] : curveArities(s.arity, s.scalingArities, valid);
    const dropped = drawn ? [] : s.scalingArities.filter((a) => !valid(a));
    const curves: PlotCurve[] = [];
    const notes: string[] = [];
    const stale = async (): Promise<boolean> => {
      await nextTask();
      return run !== this.plotRun;
    };
    for (const [i, a] of arities.entries()) {
      if (await stale()) return;
      try {
        curves.push({ ...schemeCurve(s.points, a, s.levels, s.deriv), color: CURVE_COLORS[i % CURVE_COLORS.length] });
      } catch (e) {
        notes.push(`a = ${a}: ${e instanceof Error ? e.message : String(e)}`);
      }
    }
    if (dropped.length)
      notes.push(`Not drawn: a = ${dropped.join(', ')} (the ${s.points}-point scheme needs an odd arity).`);
    const mask = s.userMask && maskErrorAt(s.userMask, s.paramValue) === null ? s.userMask : null;
    let typed: PlotCurve | null = null;
    if (mask) {
      if (await stale()) return;
      const made = this.maskPlotCurve(s, mask, drawn !== null);
      if ('note' in made) notes.push(made.note);
      else {
        typed = made.curve;
        curves.push(typed);
      }
    }
    if (await stale()) return;
    this.showPlot(s, curves, arities);
    if (s.deriv === 2) notes.push(...curves.map((c) => kinkNote(c, c === typed)).filter((t) => t !== ''));
    notes.push(...cascadeNotes(curves, typed), 'Dashed verticals: the support, with its exact ends.');
    const ignored = drawn ? overlayNote(s.scalingArities, s.points, maskName(drawn)) : null;
    this.plotNotes.replaceChildren(
      ...(ignored ? [h('p', { class: 'scaling-note', 'data-testid': 'overlay-ignored', text: ignored })] : []),
      ...notes.map((t) => h('p', { class: 'scaling-note', text: t })),
    );
  }

  /**
   * The typed mask's curve: solid when it is drawn, dashed beside the family otherwise. A mask with
   * no sum rule has no φ: its curve is named the cascade it is (it does not converge).
   */
  private maskPlotCurve(s: AppState, m: UserMaskSpec, drawn: boolean): { curve: PlotCurve } | { note: string } {
    const name = maskName({ ...m, value: s.paramValue });
    try {
      const c = maskCurve(m.arity, m.coefficients, m.first, s.levels, s.deriv, name, s.paramValue);
      const label = c.sumRule ? name : `cascade of ${name}, no sum rule`;
      return { curve: { ...c, label, color: drawn ? CURVE_COLORS[0] : MASK_COLOR, dashed: !drawn } };
    } catch (e) {
      return { note: `Your mask: ${e instanceof Error ? e.message : String(e)}` };
    }
  }

  /** The plot of `curves`, with the attributes the tests and assistive technology read. */
  private showPlot(s: AppState, curves: readonly PlotCurve[], arities: readonly number[]): void {
    const drawn = drawnMask(s);
    // A drawn mask is no N-point scheme: its φ is written without the family's N.
    const points = drawn ? null : s.points;
    const svg = scalingPlotSvg(curves, { width: PLOT_WIDTH, height: PLOT_HEIGHT, points, deriv: s.deriv });
    svg.setAttribute('data-testid', 'scaling-plot');
    svg.setAttribute('data-curves', String(curves.length));
    svg.setAttribute('data-source', drawn ? 'mask' : 'family');
    const solid = curves.filter((c) => !c.dashed);
    svg.setAttribute('data-arities', solid.map((c) => c.arity).join(','));
    svg.setAttribute('data-deriv', String(s.deriv));
    svg.setAttribute('data-support', curves.map((c) => c.support.join(',')).join(';'));
    const family = `Scaling functions of the ${s.points}-point scheme for a = ${arities.join(', ')}`;
    const name = drawn ? maskName(drawn) : '';
    const lone = drawn ? solid[0] : undefined;
    const label =
      lone && !lone.sumRule
        ? `The cascade at level ${lone.level} of ${name}, which satisfies no sum rule: it does not converge, ` +
          'so there is no scaling function'
        : `Scaling function of ${name}`;
    svg.setAttribute('aria-label', drawn ? label : family);
    this.plotHost.replaceChildren(svg);
    this.plotHost.removeAttribute('aria-busy');
  }

  // ---- Tables I/II ------------------------------------------------------------------------------

  private renderMask(s: AppState): void {
    const key = keyOf(s.points, s.arity, s.userMask, s.paramValue, s.source);
    this.decimalsBox.checked = s.decimals;
    this.panes.mask.classList.toggle('show-decimals', s.decimals);
    if (key === this.keys.mask) return;
    this.keys.mask = key;
    this.maskContent.replaceChildren(...maskTabContent(s));
  }

  // ---- smoothness --------------------------------------------------------------------------------

  private renderSmooth(s: AppState): void {
    const drawn = drawnMask(s);
    const key = keyOf(s.points, s.arity, drawn);
    if (key === this.keys.smooth) return;
    this.keys.smooth = key;
    const section = smoothnessSection({ points: s.points, arity: s.arity }, drawn !== null);
    this.panes.smooth.replaceChildren(...(drawn ? [drawnSmoothnessNote(drawn)] : []), section);
  }
}

/** Mounts the scaling-function view in its section. */
export function mountScalingView(el: HTMLElement, ctx: ViewContext): MountedView {
  return new ScalingView(el, ctx);
}
