// The smoothness table and its plot against a (one line per N: Hölder lower-upper band and line,
// Sobolev dashed). The current scheme's row is highlighted.

import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { type Selection, select } from 'd3-selection';
import { line } from 'd3-shape';
import { bound, classText, estimate } from '../core/analysis-report';
import { maskName } from '../state/mask-name';
import { type MaskAtValue, maskParameter } from '../state/state';
import { h } from '../ui/dom';
import { SVG_NS, svgStyle } from '../ui/svg';
import { SMOOTHNESS_ROWS, type SmoothnessRow, seriesByPoints } from './smoothness-data';

const COLORS: Record<number, string> = { 3: '#1d3f8f', 5: '#c2410c', 4: '#15803d', 6: '#7e22ce' };

function holderCell(r: SmoothnessRow): string {
  return r.holder.upper_exact ?? bound(r.holder.upper, 'up');
}

export function smoothnessTable(
  rows: readonly SmoothnessRow[],
  current: { points: number; arity: number },
): HTMLTableElement {
  const t = h('table', { class: 'smooth-table', 'data-testid': 'smoothness-table' });
  t.append(
    h('caption', {
      text:
        'Smoothness of the a-ary N-point schemes (asub analyze): the question Lian leaves to “the ' +
        'forthcoming paper”.',
    }),
  );
  t.append(
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        ...['N', 'a', 'Hölder lower', 'Hölder upper', 'Sobolev', 'class'].map((c) =>
          h('th', { scope: 'col', text: c }),
        ),
      ),
    ),
  );
  const body = h('tbody');
  for (const r of rows) {
    const here = r.points === current.points && r.arity === current.arity;
    body.append(
      h(
        'tr',
        {
          'data-points': r.points,
          'data-arity': r.arity,
          class: here ? 'current' : undefined,
          'aria-current': here ? 'true' : undefined,
        },
        h('td', { text: r.points }),
        h('td', { text: r.arity }),
        h('td', { text: bound(r.holder.lower, 'down'), title: String(r.holder.lower) }),
        h('td', { text: holderCell(r) + (r.holder.upper_exact ? ' (exact)' : ''), title: String(r.holder.upper) }),
        h('td', { text: estimate(r.sobolev), title: String(r.sobolev) }),
        h('td', { text: classText(r.class), 'data-class': r.class }),
      ),
    );
  }
  t.append(body);
  return t;
}

type Scale = ReturnType<typeof scaleLinear<number, number>>;
type Sel = Selection<SVGSVGElement, unknown, null, undefined>;
const MARGIN = { top: 14, right: 120, bottom: 36, left: 46 };

/** A legend entry at the right: a line (coloured, or styled by `cls`) and its text. */
function legendEntry(root: Sel, width: number, y: number, text: string, style: { color?: string; cls?: string }): void {
  const l = root
    .append('line')
    .attr('x1', width - MARGIN.right + 10)
    .attr('x2', width - MARGIN.right + 30)
    .attr('y1', y)
    .attr('y2', y);
  if (style.color) l.attr('stroke', style.color).attr('stroke-width', 2);
  if (style.cls) l.attr('class', style.cls);
  root
    .append('text')
    .attr('class', 'legend')
    .attr('x', width - MARGIN.right + 34)
    .attr('y', y + 4)
    .text(text);
}

/** One N: its Hölder and Sobolev lines, and per arity the bounds as a bar and a dot. */
function drawSeries(
  root: Sel,
  n: number,
  list: readonly SmoothnessRow[],
  scales: { x: Scale; y: Scale },
  current: { points: number; arity: number },
): string {
  const { x, y } = scales;
  const color = COLORS[n] ?? '#444';
  const g = root.append('g').attr('class', 'series').attr('data-points', n).attr('data-count', list.length);
  const holder = line<SmoothnessRow>()
    .x((r) => x(r.arity))
    .y((r) => y((r.holder.lower + r.holder.upper) / 2));
  const sobolev = line<SmoothnessRow>()
    .x((r) => x(r.arity))
    .y((r) => y(r.sobolev));
  g.append('path')
    .attr('class', 'holder')
    .attr('d', holder(list) ?? '')
    .attr('stroke', color);
  g.append('path')
    .attr('class', 'sobolev')
    .attr('d', sobolev(list) ?? '')
    .attr('stroke', color);
  for (const r of list) {
    const here = r.points === current.points && r.arity === current.arity;
    // The bounds as a bar: as tight as they are, usually thinner than the line.
    g.append('line')
      .attr('class', 'bound')
      .attr('stroke', color)
      .attr('x1', x(r.arity))
      .attr('x2', x(r.arity))
      .attr('y1', y(r.holder.lower))
      .attr('y2', y(r.holder.upper));
    g.append('circle')
      .attr('class', here ? 'dot current' : 'dot')
      .attr('cx', x(r.arity))
      .attr('cy', y(r.holder.lower))
      .attr('r', here ? 5 : 2.6)
      .attr('fill', color)
      .append('title')
      .text(
        `N = ${r.points}, a = ${r.arity}: Hölder [${bound(r.holder.lower, 'down')}, ${holderCell(r)}], ` +
          `Sobolev ${estimate(r.sobolev)}, ${r.class}`,
      );
  }
  return color;
}

/** The plot's look, inside the SVG (see svgStyle), so that an exported file looks as the screen does. */
const SMOOTH_CSS = [
  "svg.smooth-plot { font-family: system-ui, -apple-system, 'Segoe UI', sans-serif; font-size: 11px; }",
  'svg.smooth-plot { color: #1d2330; }',
  'svg.smooth-plot path { fill: none; stroke-width: 2; }',
  'svg.smooth-plot path.sobolev { stroke-dasharray: 5 4; stroke-width: 1.4; }',
  'svg.smooth-plot line.bound { stroke-width: 4; stroke-linecap: round; opacity: 0.6; }',
  'svg.smooth-plot line.grid { stroke: #e3e6ee; }',
  'svg.smooth-plot circle.current { stroke: #000; stroke-width: 1.5; }',
  'svg.smooth-plot .legend-holder { stroke: #333; stroke-width: 2; }',
  'svg.smooth-plot .legend-sobolev { stroke: #333; stroke-width: 1.4; stroke-dasharray: 5 4; }',
].join('\n');

export function smoothnessPlot(
  rows: readonly SmoothnessRow[],
  current: { points: number; arity: number },
  width = 640,
  height = 340,
): SVGSVGElement {
  const margin = MARGIN;
  const svg = document.createElementNS(SVG_NS, 'svg');
  const root = select(svg)
    .attr('viewBox', `0 0 ${width} ${height}`)
    .attr('width', width)
    .attr('height', height)
    .attr('class', 'smooth-plot')
    .attr('data-testid', 'smoothness-plot')
    .attr('role', 'img')
    .attr('aria-label', 'Hölder and Sobolev exponents against the arity a, one line per N');
  svg.append(svgStyle(SMOOTH_CSS));
  const x = scaleLinear()
    .domain([2, 25])
    .range([margin.left, width - margin.right]);
  const yMax = Math.max(...rows.map((r) => Math.max(r.sobolev, r.holder.upper)));
  const y = scaleLinear()
    .domain([0, Math.ceil(yMax * 2) / 2])
    .range([height - margin.bottom, margin.top])
    .nice();
  root
    .append('g')
    .attr('class', 'axis x')
    .attr('transform', `translate(0,${height - margin.bottom})`)
    .call(axisBottom(x).ticks(12));
  root.append('g').attr('class', 'axis y').attr('transform', `translate(${margin.left},0)`).call(axisLeft(y).ticks(6));
  root
    .append('text')
    .attr('class', 'axis-label')
    .attr('x', width - margin.right)
    .attr('y', height - 4)
    .attr('text-anchor', 'end')
    .text('arity a');
  // Integer levels: C^k needs Hölder > k.
  for (let k = 1; k <= y.domain()[1]; k++) {
    root
      .append('line')
      .attr('class', 'grid')
      .attr('x1', margin.left)
      .attr('x2', width - margin.right)
      .attr('y1', y(k))
      .attr('y2', y(k));
  }
  let ly = margin.top + 6;
  for (const [n, list] of seriesByPoints(rows)) {
    const color = drawSeries(root, n, list, { x, y }, current);
    legendEntry(root, width, ly, `N = ${n}`, { color });
    ly += 18;
  }
  legendEntry(root, width, ly + 6, 'Hölder', { cls: 'legend-holder' });
  legendEntry(root, width, ly + 24, 'Sobolev', { cls: 'legend-sobolev' });
  return svg;
}

/**
 * The smoothness tab's table and plot: the family's schemes against a. With a mask drawn
 * (`forComparison`), the heading says it is the paper's family, shown for comparison.
 */
export function smoothnessSection(current: { points: number; arity: number }, forComparison = false): HTMLElement {
  const title = forComparison
    ? "For comparison, the paper's family (not drawn): smoothness against the arity"
    : 'Smoothness against the arity';
  return h(
    'div',
    { class: 'smooth-section', 'data-testid': 'smooth-tab' },
    h('h2', { text: title }),
    h('p', {
      class: 'subtle',
      text:
        'Solid: Hölder exponent (lower and upper bounds, a bar where they differ visibly); dashed: L² ' +
        'Sobolev exponent. The grid lines at 1, 2, 3 are the thresholds of C¹, C², C³. Smoothness falls as a grows.',
    }),
    smoothnessPlot(SMOOTHNESS_ROWS, current),
    h('div', { class: 'table-scroll' }, smoothnessTable(SMOOTHNESS_ROWS, current)),
  );
}

/**
 * What the tab says first when every view draws a typed mask: the table below is the family's, and
 * the drawn mask's own smoothness is in the side panel (its analysis runs in the analysis panel's
 * worker, live; the sweep plots it against the parameter). The tab once showed the family's table
 * alone, as though it were the drawn scheme's.
 */
export function drawnSmoothnessNote(m: MaskAtValue): HTMLElement {
  const p = maskParameter(m.coefficients);
  const sweep =
    p.ok && p.value !== null
      ? `, and “Smoothness against the parameter” under Your scheme plots them against ${p.value}`
      : '';
  return h(
    'div',
    { class: 'drawn-note', 'data-testid': 'smooth-drawn-note' },
    h('h2', { text: `The smoothness of ${maskName(m)}` }),
    h('p', {
      text:
        `Every view draws ${maskName(m)}. Its analysis is in the side panel: the Analysis section gives its ` +
        `Hölder bounds, Sobolev exponent and class${sweep}. The table and the plot below are not the drawn ` +
        "mask's: they are the paper's family of a-ary N-point schemes, for comparison (the row marked is the " +
        'family scheme chosen in the Scheme panel).',
    }),
  );
}
