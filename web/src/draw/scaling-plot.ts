// Draws scaling functions as SVG with D3: ^aφ_N on an axis in coarse units, the support of each curve
// marked with its exact ends, and optionally φ′ and φ″ (divided differences) in panels below.
// Rendering only: the curves come in computed (scaling-curves.ts).

import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { type Selection, select } from 'd3-selection';
import { line } from 'd3-shape';
import type { ScalingCurve, Series } from '../core/scaling-curves';
import { minusSign } from '../ui/format';

import { SVG_NS, svgStyle } from '../ui/svg';
export const CURVE_COLORS = ['#1d3f8f', '#c2410c', '#15803d', '#7e22ce', '#b91c1c', '#0e7490'];
export const MASK_COLOR = '#222222';

export interface PlotCurve extends ScalingCurve {
  readonly color: string;
  readonly dashed?: boolean;
}

export interface PlotOptions {
  readonly width: number;
  /** Height of the φ panel; derivative panels are about half of it. */
  readonly height: number;
  /** Number of the scheme, for the legend's ^aφ_N (null for a typed mask). */
  readonly points: number | null;
  readonly deriv: 0 | 1 | 2;
  /** Small version for the side panel: no legend, fewer ticks. */
  readonly compact?: boolean;
}

const MARGIN = { top: 10, right: 14, bottom: 30, left: 46 };

/** The plot's look, inside the SVG (see svgStyle): the page's font, so the file looks as the screen does. */
const PLOT_CSS = [
  "svg.scaling-plot { font-family: system-ui, -apple-system, 'Segoe UI', sans-serif; font-size: 11px; }",
  'svg.scaling-plot { color: #1d2330; }',
  'svg.scaling-plot path.curve { fill: none; stroke-width: 1.8; }',
  'svg.scaling-plot.compact path.curve { stroke-width: 1.4; }',
  'svg.scaling-plot line.zero { stroke: #c9cdd8; }',
  'svg.scaling-plot line.support-mark { stroke-dasharray: 3 3; stroke-width: 1; opacity: 0.7; }',
  'svg.scaling-plot text.support-label { font-size: 12px; font-weight: 600; }',
  'svg.scaling-plot text.axis-label { font-size: 14px; font-style: italic; }',
  "svg.scaling-plot text.axis-label { font-family: 'DejaVu Serif', Georgia, serif; }",
  'svg.scaling-plot .legend text { font-size: 12px; }',
].join('\n');
const GAP = 26;

function extent(series: readonly Series[]): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  for (const s of series)
    for (let i = 0; i < s.ys.length; i++) {
      const y = s.ys[i];
      if (y < lo) lo = y;
      if (y > hi) hi = y;
    }
  if (!(hi > lo)) return [lo - 1, hi + 1];
  const pad = (hi - lo) * 0.06;
  return [lo - pad, hi + pad];
}

/** `^a φ_N` as tspans (superscript arity before, subscript N after). */
function phiLabel(text: SVGTextElement, arity: number, points: number | null, order: number): void {
  const t = select(text);
  t.append('tspan').attr('dy', '-0.45em').attr('font-size', '70%').text(String(arity));
  t.append('tspan')
    .attr('dy', '0.45em')
    .text(`φ${order === 1 ? '′' : order === 2 ? '″' : ''}`);
  if (points !== null) t.append('tspan').attr('dy', '0.3em').attr('font-size', '70%').text(String(points));
}

/**
 * The panel's name when no curve in it has a φ (a mask with no sum rule, whose cascade does not
 * converge): what is drawn is the cascade at its level and its divided differences, not φ, φ′, φ″.
 */
function cascadeLabel(text: SVGTextElement, order: number, level: number): void {
  const names = [`cascade, level ${level}`, 'its divided differences', 'its second divided differences'];
  select(text).text(names[order] ?? '');
}

type Scale = ReturnType<typeof scaleLinear<number, number>>;
type GroupSel = Selection<SVGGElement, unknown, null, undefined>;

/** One curve in one panel: its support marks (in φ's panel), the path, the exact support labels. */
function drawCurve(plot: GroupSel, g: GroupSel, c: PlotCurve, i: number, s: Series, frame: PanelFrame): void {
  const { x, y, p, top, h, opt } = frame;
  if (p === 0) {
    // The support: dashed verticals in the curve's colour.
    for (const v of new Set(c.supportValues)) {
      plot
        .append('line')
        .attr('class', 'support-mark')
        .attr('stroke', c.color)
        .attr('x1', x(v))
        .attr('x2', x(v))
        .attr('y1', top)
        .attr('y2', top + h);
    }
  }
  const idx = Array.from(s.xs, (_v, k) => k);
  // A cascade with a single value (a mask like [2], whose support is a point) is a stem from 0:
  // a path of one point draws nothing, and the plot looked empty.
  const stem = s.xs.length === 1 ? `M${x(s.xs[0])},${y(0)}L${x(s.xs[0])},${y(s.ys[0])}` : null;
  const path =
    stem ??
    line<number>()
      .x((k) => x(s.xs[k]))
      .y((k) => y(s.ys[k]))(idx) ??
    '';
  plot
    .append('path')
    .attr('class', 'curve')
    .attr('d', path)
    .attr('stroke', c.color)
    .attr('stroke-dasharray', c.dashed ? '6 4' : null)
    .attr('data-arity', c.arity)
    .attr('data-label', c.label)
    .attr('data-sum-rule', String(c.sumRule))
    .attr('data-point-count', s.xs.length)
    .attr('data-support', c.support.join(','))
    .attr('data-level', c.level)
    .append('title')
    .text(`${c.label}: ${s.xs.length} values at level ${c.level}`);
  if (p === 0 && !opt.compact) {
    // Exact support labels, one row per curve under the axis labels.
    // A support that is a point has one label, under it ("0 0" side by side before).
    const point = c.support[0] === c.support[1];
    c.support.slice(0, point ? 1 : 2).forEach((text, e) => {
      g.append('text')
        .attr('class', 'support-label')
        .attr('fill', c.color)
        .attr('x', x(c.supportValues[e]))
        .attr('y', top + h - 6 - 14 * i)
        .attr('text-anchor', point ? 'middle' : e === 0 ? 'start' : 'end')
        .attr('dx', point ? 0 : e === 0 ? 3 : -3)
        .attr('data-value', text)
        .attr('data-arity', c.arity)
        .text(minusSign(text));
    });
  }
}

/** Where one panel (φ, φ′ or φ″) is drawn. */
interface PanelFrame {
  readonly x: Scale;
  readonly y: Scale;
  /** 0 for φ, 1 and 2 for the derivatives. */
  readonly p: number;
  readonly top: number;
  readonly h: number;
  readonly opt: PlotOptions;
}

/** One panel: its axes, zero line, name and curves. */
function drawPanelOf(
  root: SvgSel,
  curves: readonly PlotCurve[],
  x: Scale,
  xTicks: number,
  frameOf: Omit<PanelFrame, 'y'>,
): void {
  const { p, top, h, opt } = frameOf;
  const series = curves
    .map((c) => (p === 0 ? c.phi : c.derivatives[p - 1]))
    .filter((s): s is Series => s !== undefined);
  const [y0, y1] =
    p === 0 ? extent([...series, { xs: new Float64Array(), ys: new Float64Array([0, 1]) }]) : extent(series);
  const y = scaleLinear()
    .domain([y0, y1])
    .range([top + h, top])
    .nice();
  const g = root.append('g').attr('class', `panel panel-${p}`).attr('data-order', p);
  g.append('g')
    .attr('class', 'axis x')
    .attr('transform', `translate(0,${top + h})`)
    .call(axisBottom(x).ticks(xTicks).tickSizeOuter(0));
  g.append('g')
    .attr('class', 'axis y')
    .attr('transform', `translate(${MARGIN.left},0)`)
    .call(
      axisLeft(y)
        .ticks(opt.compact ? 3 : p === 0 ? 6 : 4)
        .tickSizeOuter(0),
    );
  // The zero line, and for φ the value 1 at the origin.
  g.append('line')
    .attr('class', 'zero')
    .attr('x1', x.range()[0])
    .attr('x2', x.range()[1])
    .attr('y1', y(0))
    .attr('y2', y(0));
  // The panel's name at its top left, inside the frame (where φ and its derivatives are ~0).
  const axisLabel = g
    .append('text')
    .attr('class', 'axis-label')
    .attr('x', MARGIN.left + 8)
    .attr('y', top + 16)
    .node() as SVGTextElement;
  if (curves.length > 0 && curves.every((c) => !c.sumRule)) cascadeLabel(axisLabel, p, curves[0].level);
  else {
    phiLabel(axisLabel, curves[0]?.arity ?? 0, opt.points, p);
    // Several arities: no single a to write before φ.
    if (curves.length !== 1) select(axisLabel).select('tspan').text('');
  }

  const clipId = `clip-${Math.random().toString(36).slice(2)}-${p}`;
  g.append('clipPath')
    .attr('id', clipId)
    .append('rect')
    .attr('x', x.range()[0])
    .attr('y', top)
    .attr('width', x.range()[1] - x.range()[0])
    .attr('height', h);
  const plot = g.append('g').attr('clip-path', `url(#${clipId})`);
  curves.forEach((c, i) => {
    const s = p === 0 ? c.phi : c.derivatives[p - 1];
    if (s) drawCurve(plot, g, c, i, s, { ...frameOf, y });
  });
}

/** The legend under the panels: each curve's style, name, support and level. */
function drawLegend(root: SvgSel, curves: readonly PlotCurve[], opt: PlotOptions, top: number): void {
  let ly = top - GAP + MARGIN.bottom + 4;
  const legend = root.append('g').attr('class', 'legend');
  for (const c of curves) {
    legend
      .append('line')
      .attr('x1', MARGIN.left)
      .attr('x2', MARGIN.left + 26)
      .attr('y1', ly - 4)
      .attr('y2', ly - 4)
      .attr('stroke', c.color)
      .attr('stroke-width', 2.2)
      .attr('stroke-dasharray', c.dashed ? '6 4' : null);
    const t = legend
      .append('text')
      .attr('x', MARGIN.left + 34)
      .attr('y', ly);
    if (opt.points !== null && !c.dashed) {
      phiLabel(t.node() as SVGTextElement, c.arity, opt.points, 0);
      t.append('tspan').attr('dy', '-0.3em').text(`  `);
    }
    const lvl =
      c.level === c.wantedLevel ? `level ${c.level}` : `level ${c.level} (of ${c.wantedLevel}: fewer points to draw)`;
    t.append('tspan').text(`${c.label}, support [${minusSign(c.support[0])}, ${minusSign(c.support[1])}], ${lvl}`);
    ly += 22;
  }
}

type SvgSel = Selection<SVGSVGElement, unknown, null, undefined>;

export function scalingPlotSvg(curves: readonly PlotCurve[], opt: PlotOptions): SVGSVGElement {
  const panels = 1 + opt.deriv;
  const derivHeight = Math.round(opt.height * 0.55);
  const totalHeight =
    MARGIN.top + opt.height + opt.deriv * (GAP + derivHeight) + MARGIN.bottom + (opt.compact ? 0 : 22 * curves.length);
  const svg = document.createElementNS(SVG_NS, 'svg');
  const root = select(svg)
    .attr('viewBox', `0 0 ${opt.width} ${totalHeight}`)
    .attr('width', opt.width)
    .attr('height', totalHeight)
    .attr('class', `scaling-plot${opt.compact ? ' compact' : ''}`)
    .attr('role', 'img');
  svg.append(svgStyle(PLOT_CSS));
  const lo = Math.min(...curves.map((c) => c.supportValues[0]));
  const hi = Math.max(...curves.map((c) => c.supportValues[1]));
  const pad = Math.max(0.25, (hi - lo) * 0.04);
  const x = scaleLinear()
    .domain([lo - pad, hi + pad])
    .range([MARGIN.left, opt.width - MARGIN.right]);
  const xTicks = Math.min(Math.ceil(hi + pad) - Math.floor(lo - pad) + 1, opt.compact ? 7 : 16);
  let top = MARGIN.top;
  for (let p = 0; p < panels; p++) {
    const h = p === 0 ? opt.height : derivHeight;
    drawPanelOf(root, curves, x, xTicks, { x, p, top, h, opt });
    top += h + GAP;
  }
  if (!opt.compact) drawLegend(root, curves, opt, top);
  return svg;
}
