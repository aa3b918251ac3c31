// The accuracy readout: a table of the per-level distances to the exact curve and the same numbers
// on a log scale, drawn as a small hand-made SVG (the numbers span many decades).

import { tableHead } from '../ui/dom';
import { formatCount } from '../ui/format';
import { svgEl as svg } from '../ui/svg';
import type { AccuracyReadout, AccuracyRow } from './accuracy';
import { ACCURACY_POINTS } from './state';

/**
 * A distance below this fraction of the curve's size is rounding, not a gap: the point is on the
 * curve. Relative, because the curve scales with r: the control points of Viviani's curve at r = 1
 * measure up to 1.85e-13 (3 samples), and the same points at r = 1000 measure 1.85e-10.
 */
export const ON_CURVE_FRACTION = 1e-12;

/**
 * The former absolute floor (1e-13), kept with its value for importers of this name: the readout
 * now uses ON_CURVE_FRACTION of the curve's size (see onCurve).
 */
export const EXACT_FLOOR = 1e-13;

/** True when distance `d` is rounding on a curve of size `size` (the radius r of its sphere). */
export function onCurve(d: number, size = 1): boolean {
  return d < ON_CURVE_FRACTION * size;
}

export function formatDistance(d: number, size = 1): string {
  // A mask of huge weights takes the points so far out that their squared distances overflow.
  if (Number.isNaN(d)) return 'not a number';
  if (d === Infinity) return 'too large to measure';
  return onCurve(d, size) ? '0 (on the curve)' : d.toExponential(2);
}

/** One distance cell: the value as read, and for a rounding-level one what was measured. */
function distanceCell(d: number, size: number): HTMLTableCellElement {
  const td = document.createElement('td');
  td.textContent = formatDistance(d, size);
  if (onCurve(d, size))
    td.title = `measured ${d.toExponential(2)}, under ${ON_CURVE_FRACTION} × r (r = ${size}): rounding`;
  return td;
}

/**
 * The line under the table for shown levels it has no row for (null when there are none), naming
 * the limit `limit` (the readout's, ACCURACY_POINTS): without it, a table that stops at level 4
 * while level 6 is drawn reads as if the finer levels were left out by mistake.
 */
export function unmeasuredNote(
  unmeasured: AccuracyReadout['unmeasured'],
  limit: number = ACCURACY_POINTS,
): string | null {
  if (unmeasured.length === 0) return null;
  const which = unmeasured.map((u) => `${u.level} (${formatCount(u.pointCount)} points)`).join(', ');
  const levels = unmeasured.length > 1 ? 'levels' : 'level';
  return `Levels over ${formatCount(limit)} points are not measured: ${levels} ${which}.`;
}

/**
 * The table of rows; `size`: the exact curve's size, what a distance is rounding relative to;
 * `unmeasured`: the shown levels without a row, said in a last line (see unmeasuredNote).
 */
export function renderErrorTable(
  table: HTMLTableElement,
  rows: readonly AccuracyRow[],
  size = 1,
  unmeasured: AccuracyReadout['unmeasured'] = [],
): void {
  table.replaceChildren();
  const [caption, head] = tableHead('Largest distance to the exact curve', [
    'level',
    'points',
    'vertices → curve',
    'polygon → curve',
  ]);
  const body = document.createElement('tbody');
  for (const row of rows) {
    const tr = document.createElement('tr');
    tr.dataset.level = String(row.level);
    tr.dataset.vertexError = String(row.vertexError);
    tr.dataset.polygonError = String(row.polygonError);
    for (const text of [String(row.level), String(row.pointCount)]) {
      const td = document.createElement('td');
      td.textContent = text;
      tr.append(td);
    }
    tr.append(distanceCell(row.vertexError, size), distanceCell(row.polygonError, size));
    body.append(tr);
  }
  table.append(caption, head, body);
  const note = unmeasuredNote(unmeasured);
  if (note !== null) {
    const td = document.createElement('td');
    td.colSpan = 4;
    td.textContent = note;
    const tr = document.createElement('tr');
    tr.dataset.testid = 'error-table-unmeasured';
    tr.append(td);
    const foot = document.createElement('tfoot');
    foot.append(tr);
    table.append(foot);
  }
}

/** Whether a distance has a place on the plot's log scale: finite, positive, not on the curve (see onCurve). */
function plotted(d: number, size: number): boolean {
  return Number.isFinite(d) && d > 0 && !onCurve(d, size);
}

/** Most decades with a grid line of their own: distances of a huge mask span hundreds of them. */
const MAX_GRID_LINES = 8;

/**
 * The plot's range in decades, `10^lo .. 10^hi` around the (finite, positive) `values`, and the
 * decades that get a grid line: every one, or every second, third.. so that at most
 * `MAX_GRID_LINES + 1` are drawn.
 */
export function decades(values: readonly number[]): { lo: number; hi: number; lines: number[] } {
  let lo = Math.floor(Math.log10(Math.min(...values)));
  let hi = Math.ceil(Math.log10(Math.max(...values)));
  if (hi === lo) {
    lo -= 1;
    hi += 1;
  }
  const step = Math.ceil((hi - lo) / MAX_GRID_LINES);
  const lines: number[] = [];
  for (let e = lo; e <= hi; e += step) lines.push(e);
  return { lo, hi, lines };
}

/** Log-scale plot of both columns against the level; distances that are not `plotted` are left out. */
export function renderErrorPlot(
  host: SVGSVGElement,
  rows: readonly AccuracyRow[],
  { width = 280, height = 160, size = 1 }: { width?: number; height?: number; size?: number } = {},
): void {
  host.replaceChildren();
  host.setAttribute('viewBox', `0 0 ${width} ${height}`);
  host.setAttribute('width', String(width));
  host.setAttribute('height', String(height));
  const margin = { left: 44, right: 10, top: 10, bottom: 28 };
  const values = rows.flatMap((r) => [r.vertexError, r.polygonError]).filter((d) => plotted(d, size));
  if (rows.length === 0 || values.length === 0) return;
  const { lo, hi, lines } = decades(values);
  const maxLevel = Math.max(1, ...rows.map((r) => r.level));
  const x = (level: number): number => margin.left + (level / maxLevel) * (width - margin.left - margin.right);
  const y = (d: number): number =>
    margin.top + ((hi - Math.log10(d)) / (hi - lo)) * (height - margin.top - margin.bottom);

  const axes = svg('g', { class: 'error-axes', fill: '#556', 'font-size': 10 });
  for (const e of lines) {
    const yy = y(10 ** e);
    axes.append(
      svg('line', { x1: margin.left, x2: width - margin.right, y1: yy, y2: yy, stroke: '#dde', 'stroke-width': 1 }),
    );
    const label = svg('text', { x: margin.left - 4, y: yy + 3, 'text-anchor': 'end' });
    label.textContent = `1e${e}`;
    axes.append(label);
  }
  for (const row of rows) {
    const label = svg('text', { x: x(row.level), y: height - margin.bottom + 14, 'text-anchor': 'middle' });
    label.textContent = String(row.level);
    axes.append(label);
  }
  const title = svg('text', { x: (margin.left + width - margin.right) / 2, y: height - 3, 'text-anchor': 'middle' });
  title.textContent = 'level';
  axes.append(title);
  host.append(axes);

  const series: { key: 'vertexError' | 'polygonError'; color: string; dash: string; name: string }[] = [
    { key: 'polygonError', color: '#c8741e', dash: '4 3', name: 'polygon' },
    { key: 'vertexError', color: '#2a5bd7', dash: '', name: 'vertices' },
  ];
  for (const { key, color, dash, name } of series) {
    const shown = rows.filter((r) => plotted(r[key], size));
    const g = svg('g', { class: `error-series-${name}` });
    if (shown.length > 1) {
      const d = shown.map((r, i) => `${i === 0 ? 'M' : 'L'}${x(r.level).toFixed(1)},${y(r[key]).toFixed(1)}`).join('');
      g.append(svg('path', { d, fill: 'none', stroke: color, 'stroke-width': 1.5, 'stroke-dasharray': dash }));
    }
    for (const r of shown) g.append(svg('circle', { cx: x(r.level), cy: y(r[key]), r: 3, fill: color }));
    host.append(g);
  }
  const legend = svg('g', { 'font-size': 10 });
  series.forEach(({ color, name }, i) => {
    const yy = margin.top + 6 + 12 * i;
    legend.append(svg('circle', { cx: width - margin.right - 70, cy: yy, r: 3, fill: color }));
    const t = svg('text', { x: width - margin.right - 62, y: yy + 3, fill: '#334' });
    t.textContent = name;
    legend.append(t);
  });
  host.append(legend);
}
