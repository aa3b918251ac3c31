// The analysis panel beside every view: the current scheme's numbers (updated live, computed in the
// worker), and a mask editor whose mask gets the same analysis and its scaling function.
// Messages go in through textContent only; the core's error text is shown as it is.

import { type Analysis, analysisFacts, classText, methodNote, readAnalysis } from '../core/analysis-report';
import { maskCurve } from '../core/scaling-curves';
import { maskErrorAt } from '../core/schemes';
import { MASK_COLOR, scalingPlotSvg } from '../draw/scaling-plot';
import type { Actions } from '../state/actions';
import { maskName, maskTitle } from '../state/mask-name';
import { type AppState, drawnMask, type UserMaskSpec } from '../state/state';
import type { Store } from '../state/store';
import { h, NoticeSlot } from '../ui/dom';
import { shortenNumbers, subscript } from '../ui/format';
import { analysisClient } from './analysis-client';
import type { AnalysisJob } from './analysis-protocol';
import { jobKey } from './analysis-protocol';
import { readArity, readCoefficients, readFirst } from './mask-input';
import { snapText } from './snap-text';
import './analysis.css';
import { maskParameter } from '../state/state';

/** Levels of the small plot in the editor (at most: it is 300 px wide). */
const EDITOR_PLOT_LEVELS = 6;

function factsList(a: Analysis): HTMLElement {
  const dl = h('dl', { class: 'facts analysis-facts' });
  for (const f of analysisFacts(a)) {
    if (f.key === 'class') continue;
    // A typographic minus where a number begins ("[−3, 3]", as the readouts write it); the plain text in data-value.
    const shown = f.value.replace(/(^|[[(\s,])-(?=\d)/g, '$1\u2212');
    dl.append(
      h('dt', { text: f.label }),
      h('dd', { text: shown, title: f.title, 'data-fact': f.key, 'data-value': f.value }),
    );
  }
  return dl;
}

/** The mask editor's fields: the arity, the coefficients, the index of the first coefficient. */
function maskFields(): { arity: HTMLInputElement; coefficients: HTMLTextAreaElement; first: HTMLInputElement } {
  const arity = h('input', {
    type: 'text',
    inputmode: 'numeric',
    'data-testid': 'mask-arity',
    'aria-label': 'Arity a',
    value: '2',
    size: 4,
  });
  const coefficients = h('textarea', {
    rows: 3,
    'data-testid': 'mask-coefficients',
    'aria-label': 'Coefficients',
    spellcheck: 'false',
    placeholder: '-1/16, 0, 9/16, 1, 9/16, 0, -1/16',
  });
  const first = h('input', {
    type: 'text',
    inputmode: 'numeric',
    'data-testid': 'mask-first',
    'aria-label': 'Index of the first coefficient (empty: centred)',
    placeholder: 'centred',
    size: 6,
  });
  return { arity, coefficients, first };
}

/** The class headline, the facts and the "how computed" note of one analysis. */
function analysisBody(a: Analysis): HTMLElement[] {
  const cls = a.class ?? 'not determined';
  const head = h('p', {
    class: 'class-headline',
    'data-testid': 'smoothness-class',
    'data-class': cls,
    title: analysisFacts(a)[0].title,
    text: classText(cls),
  });
  const note = h('details', { class: 'how' }, h('summary', { text: 'How computed' }), h('p', { text: methodNote(a) }));
  if (a.smoothness_error)
    note.prepend(h('p', { class: 'notice info', text: `Smoothness not computed: ${a.smoothness_error}` }));
  const snapped = a.snapped
    ? [h('p', { class: 'notice info', 'data-testid': 'snap-notice', text: snapText(a.snapped) })]
    : [];
  return [head, ...snapped, factsList(a), note];
}

/**
 * The analysis and its rows, or a notice in their place: a result the panel cannot show (a core
 * whose JSON this page does not expect) must not leave the previous scheme's rows, or "Computing…",
 * under the new title.
 */
function shownAnalysis(
  json: string,
): { ok: true; a: Analysis; body: HTMLElement[] } | { ok: false; notice: HTMLElement } {
  try {
    const a = readAnalysis(json);
    return { ok: true, a, body: analysisBody(a) };
  } catch (e) {
    const why = e instanceof Error ? e.message : String(e);
    return { ok: false, notice: h('p', { class: 'notice error', text: `The analysis could not be shown: ${why}` }) };
  }
}

export class AnalysisPanel {
  readonly el: HTMLElement;
  private scheme: HTMLElement;
  private schemeBody: HTMLElement;
  private schemeTitle: HTMLElement;
  /** What a screen reader hears when an analysis is shown: one line, not the whole section. */
  private schemeStatus: HTMLElement;
  private wantedScheme = '';
  // The editor.
  private arityIn: HTMLInputElement;
  private coeffsIn: HTMLTextAreaElement;
  private firstIn: HTMLInputElement;
  private notice: NoticeSlot;
  private result: HTMLElement;
  private shownMask: UserMaskSpec | null = null;
  private shownValue: string | null = null;
  private wantedMask = '';
  /** The link's mask while the page's notice of the link already says why the core refused it. */
  private explainedMask: UserMaskSpec | null;

  constructor(
    private store: Store,
    private actions: Actions,
    opts: AnalysisPanelOptions = {},
  ) {
    this.explainedMask = opts.linkMaskExplained ? store.get().userMask : null;
    this.schemeTitle = h('p', { class: 'scheme-title' });
    this.schemeBody = h('div', { class: 'analysis-body' });
    // Only this line is live: the section's tables, rewritten on every analysis, would be read out whole.
    this.schemeStatus = h('p', { class: 'visually-hidden', role: 'status', 'data-testid': 'analysis-status' });
    this.scheme = h(
      'section',
      { class: 'panel-section analysis', 'data-testid': 'smoothness' },
      h('h2', { text: 'Analysis' }),
      this.schemeTitle,
      this.schemeStatus,
      this.schemeBody,
    );

    ({ arity: this.arityIn, coefficients: this.coeffsIn, first: this.firstIn } = maskFields());
    const analyse = h('button', { type: 'submit', 'data-testid': 'mask-analyse', text: 'Analyse' });
    const fromScheme = h('button', { type: 'button', 'data-testid': 'mask-from-scheme', text: 'Current scheme' });
    const clear = h('button', { type: 'button', 'data-testid': 'mask-clear', text: 'Clear' });
    const form = h(
      'form',
      { class: 'mask-form' },
      h('div', { class: 'mask-row' }, h('label', {}, 'a ', this.arityIn), h('label', {}, 'first index ', this.firstIn)),
      h(
        'label',
        { class: 'block' },
        h('span', {}, 'coefficients p', h('sub', { text: 'k' }), ' (summing to a; fractions or decimals)'),
        this.coeffsIn,
      ),
      h('div', { class: 'mask-row' }, analyse, fromScheme, clear),
    );
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      this.submit();
    });
    fromScheme.addEventListener('click', () => this.loadScheme());
    clear.addEventListener('click', () => {
      this.notice.set(null);
      this.actions.setMask(null, null);
    });
    const editor = h(
      'section',
      { class: 'panel-section mask-editor', 'data-testid': 'mask-editor' },
      h('h2', { text: 'Mask editor' }),
      h('p', {
        class: 'subtle',
        text: 'Type any mask: the same analysis, and its scaling function. The link carries it.',
      }),
      form,
    );
    this.notice = new NoticeSlot(editor, 'error');
    this.result = h('div', { class: 'mask-result', 'data-testid': 'mask-result', hidden: true });
    editor.append(this.result);
    this.el = h('div', { class: 'analysis-panel' }, this.scheme, editor);
    store.subscribe((s) => this.update(s));
    this.update(store.get());
  }

  update(s: AppState): void {
    this.updateScheme(s);
    this.updateMask(s);
  }

  // ---- the current scheme ----------------------------------------------------------------------

  private updateScheme(s: AppState): void {
    const mask = drawnMask(s);
    const job: AnalysisJob = mask ? { kind: 'mask', ...mask } : { kind: 'scheme', points: s.points, arity: s.arity };
    const key = jobKey(job);
    if (key === this.wantedScheme) return;
    this.wantedScheme = key;
    this.scheme.dataset.source = mask ? 'mask' : 'family';
    this.schemeTitle.textContent = mask ? maskTitle(mask) : `N = ${s.points}, a = ${s.arity}`;
    this.scheme.dataset.points = String(s.points);
    this.scheme.dataset.arity = String(s.arity);
    const cached = analysisClient.peek(job);
    if (cached) {
      this.showScheme(key, cached);
      return;
    }
    this.scheme.dataset.state = 'busy';
    this.schemeBody.classList.add('busy');
    if (!this.schemeBody.firstChild) this.schemeBody.append(h('p', { class: 'subtle', text: 'Computing…' }));
    void analysisClient.analyse(job).then((o) => this.showScheme(key, o));
  }

  private showScheme(key: string, o: { ok: true; json: string } | { ok: false; message: string }): void {
    if (key !== this.wantedScheme) return; // superseded
    this.schemeBody.classList.remove('busy');
    if (!o.ok) {
      this.scheme.dataset.state = 'error';
      this.schemeBody.replaceChildren(h('p', { class: 'notice error', text: `No analysis: ${o.message}` }));
      this.schemeStatus.textContent = `No analysis: ${o.message}`;
      return;
    }
    const shown = shownAnalysis(o.json);
    if (!shown.ok) {
      this.scheme.dataset.state = 'error';
      this.schemeBody.replaceChildren(shown.notice);
      this.schemeStatus.textContent = shown.notice.textContent ?? '';
      return;
    }
    const { a, body } = shown;
    this.scheme.dataset.state = 'ready';
    this.scheme.dataset.class = a.class ?? '';
    if (a.name && this.scheme.dataset.source !== 'mask')
      this.schemeTitle.textContent = `${a.name} scheme (N = ${a.points}, a = ${a.arity})`;
    this.schemeBody.replaceChildren(...body);
    const headline = classText(a.class ?? 'not determined');
    this.schemeStatus.textContent = `Analysis of ${this.schemeTitle.textContent}: ${headline}.`;
  }

  // ---- the editor ----------------------------------------------------------------------------------

  private loadScheme(): void {
    const s = this.store.get();
    const cached = analysisClient.peek({ kind: 'scheme', points: s.points, arity: s.arity });
    if (cached?.ok) {
      const a = readAnalysis(cached.json);
      this.fill({ arity: a.arity, coefficients: a.coefficients, first: a.first });
    }
  }

  private fill(m: UserMaskSpec): void {
    this.arityIn.value = String(m.arity);
    this.coeffsIn.value = m.coefficients.join(', ');
    this.firstIn.value = m.first === null ? '' : String(m.first);
  }

  /** Reads the form; a mask the core refuses is explained and changes nothing. */
  private submit(): void {
    const arity = readArity(this.arityIn.value);
    if (!arity.ok) {
      this.notice.set(`This mask was not analysed: ${arity.why}.`);
      return;
    }
    const coeffs = readCoefficients(this.coeffsIn.value);
    if (!coeffs.ok) {
      this.notice.set(`This mask was not analysed: ${coeffs.why}.`);
      return;
    }
    const first = readFirst(this.firstIn.value);
    if (!first.ok) {
      this.notice.set(`This mask was not analysed: ${first.why}.`);
      return;
    }
    const spec: UserMaskSpec = { arity: arity.value, coefficients: coeffs.value, first: first.value };
    const name = maskParameter(spec.coefficients);
    if (!name.ok) {
      this.notice.set(`This mask was not analysed: ${name.why}. The previous result is kept.`);
      return;
    }
    // A new parameter starts at 0 unless it already has a value.
    const value = name.value === null ? null : (this.store.get().paramValue ?? '0');
    const problem = maskErrorAt(spec, value);
    if (problem) {
      this.notice.set(shortenNumbers(`This mask was not analysed: ${problem}. The previous result is kept.`));
      return;
    }
    this.notice.set(this.actions.setMask(spec, value));
  }

  private updateMask(s: AppState): void {
    const m = s.userMask;
    if (m === this.shownMask && s.paramValue === this.shownValue) return;
    const had = this.shownMask !== null;
    this.shownMask = m;
    this.shownValue = s.paramValue;
    if (m === null) {
      // Cleared (or undone to no mask): the fields go too, so that they show what the link holds
      // (a reload would otherwise bring back an editor other than the one left on screen).
      if (had) this.coeffsIn.value = this.firstIn.value = '';
      this.wantedMask = '';
      this.result.hidden = true;
      this.result.replaceChildren();
      return;
    }
    this.fill(m);
    // A mask from the URL has not been checked by the core yet.
    const problem = maskErrorAt(m, s.paramValue);
    // Said once: by the link's notice while the editor holds the link's mask, else here.
    const explained = m === this.explainedMask;
    if (!explained) this.explainedMask = null;
    if (problem) {
      if (!explained) this.notice.set(shortenNumbers(`The mask in this link was not analysed: ${problem}.`));
      return;
    }
    const job: AnalysisJob = {
      kind: 'mask',
      arity: m.arity,
      coefficients: m.coefficients,
      first: m.first,
      value: s.paramValue,
    };
    const key = jobKey(job);
    this.wantedMask = key;
    this.result.dataset.state = 'busy';
    this.result.classList.add('busy');
    void analysisClient.analyse(job).then((o) => {
      if (key !== this.wantedMask) return;
      this.result.classList.remove('busy');
      if (!o.ok) {
        this.result.dataset.state = 'error';
        this.notice.set(shortenNumbers(`This mask was not analysed: ${o.message}.`));
        return;
      }
      const shown = shownAnalysis(o.json);
      this.result.hidden = false;
      if (!shown.ok) {
        this.result.dataset.state = 'error';
        this.result.replaceChildren(shown.notice);
        return;
      }
      const a = shown.a;
      this.result.dataset.state = 'ready';
      this.result.dataset.class = a.class ?? '';
      const plot = this.maskPlot(m, s.paramValue, s.levels);
      const indices = `p${subscript(a.first)} … p${subscript(a.last)}`;
      this.result.replaceChildren(
        h('h3', { text: `${maskTitle({ ...m, value: s.paramValue })}: ${indices}` }),
        ...shown.body,
        plot,
      );
    });
  }

  private maskPlot(m: UserMaskSpec, value: string | null, levels: number): Element {
    const name = maskName({ ...m, value });
    try {
      const c = maskCurve(m.arity, m.coefficients, m.first, Math.min(levels, EDITOR_PLOT_LEVELS), 0, name, value);
      const svg = scalingPlotSvg([{ ...c, color: MASK_COLOR }], {
        width: 300,
        height: 140,
        points: null,
        deriv: 0,
        compact: true,
      });
      svg.setAttribute('data-testid', 'mask-plot');
      // A mask with no sum rule has no scaling function: the plot is its cascade, which does not converge.
      const what = c.sumRule ? 'The scaling function' : `The cascade at level ${c.level} (no sum rule: no limit)`;
      svg.setAttribute('aria-label', `${what} of ${name}, support [${c.support.join(', ')}]`);
      return svg;
    } catch (e) {
      return h('p', { class: 'notice error', text: `No plot: ${e instanceof Error ? e.message : String(e)}` });
    }
  }
}

export interface AnalysisPanelOptions {
  /** The page's notice of the link says why the core refused the link's mask: the editor does not repeat it. */
  readonly linkMaskExplained?: boolean;
}

export function mountAnalysisPanel(
  el: HTMLElement,
  store: Store,
  actions: Actions,
  opts: AnalysisPanelOptions = {},
): AnalysisPanel {
  const p = new AnalysisPanel(store, actions, opts);
  el.append(p.el);
  return p;
}
