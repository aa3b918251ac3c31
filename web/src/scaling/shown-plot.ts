// The picture the scaling view shows, for the export panel: the plot of the scaling functions (tab
// plot) or of the smoothness exponents (tab smooth), with what a file of it should say. Read from the
// page, so that a file is the picture as drawn: the plot's curves are computed a task each, at levels
// that depend on the point budget, and computing them again for the file could draw other levels.

import type { AppState } from '../state/state';

/** A plot on the page and the words for its file. */
export interface ShownPlot {
  readonly svg: SVGSVGElement;
  /** What the plot shows: its accessible name. */
  readonly title: string;
  /** The curves, their supports and levels; or the table plotted. */
  readonly desc: string;
  readonly kind: 'phi' | 'smoothness';
  /** The arities of the solid curves (the plot of φ), or []. */
  readonly arities: readonly number[];
}

/**
 * The plot of the shown tab, or null when the tab has none (Tables I/II) or it is not drawn yet: while
 * its host is busy the plot shown is the previous state's, and a file named after this state would
 * hold it (a φ plot in "-d2.svg").
 */
export function shownPlot(s: AppState, root: ParentNode = document): ShownPlot | null {
  if (s.view !== 'scaling' || s.tab === 'mask') return null;
  const testid = s.tab === 'plot' ? 'scaling-plot' : 'smoothness-plot';
  const svg = root.querySelector<SVGSVGElement>(`#view-scaling svg[data-testid="${testid}"]`);
  if (!svg || svg.closest('[aria-busy="true"]')) return null;
  const title = svg.getAttribute('aria-label') ?? '';
  if (s.tab === 'smooth') {
    const desc = 'Made with asub. The Hölder exponents (bounds) and L² Sobolev exponents of the N-point a-ary schemes.';
    return { svg, title, desc, kind: 'smoothness', arities: [] };
  }
  const curves = [...svg.querySelectorAll('g.panel-0 path.curve')].map((p) => {
    const [lo, hi] = (p.getAttribute('data-support') ?? '').split(',');
    return `${p.getAttribute('data-label')}: support [${lo}, ${hi}], level ${p.getAttribute('data-level')}`;
  });
  const arities = (svg.getAttribute('data-arities') ?? '').split(',').filter(Boolean).map(Number);
  const deriv = Number(svg.getAttribute('data-deriv') ?? 0);
  const panels = deriv === 0 ? '' : ` With ${deriv === 1 ? 'φ′' : 'φ′ and φ″'} (divided differences) below.`;
  return { svg, title, desc: `Made with asub. ${curves.join('; ')}.${panels}`, kind: 'phi', arities };
}
