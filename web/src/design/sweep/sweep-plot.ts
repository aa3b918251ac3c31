// Draws the smoothness sweep as SVG with D3: the certified Hölder bounds against the parameter (a
// band where lower and upper differ), the Sobolev estimate (dashed), the parameter ranges of each
// settled class shaded (C⁰, C¹, C² and up) and those where the class is open hatched (an open
// region, "C⁰ proven, C¹ neither proven nor refuted", is not a C⁰ region), the located changes of
// the certified class (a proven class boundary dashed, one where only a proof ends dotted and grey),
// published reference values, and the current value. Rendering only: the points come in computed
// (sweep-run.ts).

import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { type Selection, select } from 'd3-selection';
import { area, line } from 'd3-shape';
import { SVG_NS } from '../../ui/svg';
import { type ClassKind, classKind } from './sweep-class';
import type { SweepBoundary, SweepPoint } from './sweep-run';
import { boundaryText, regionName } from './sweep-text';

/** A published value to show beside the computed boundaries. */
export interface SweepReference {
  readonly x: number;
  readonly label: string;
}

export interface SweepPlotData {
  readonly lo: number;
  readonly hi: number;
  readonly points: readonly SweepPoint[];
  readonly boundaries: readonly SweepBoundary[];
  readonly references: readonly SweepReference[];
  /** The current parameter value (a marker), or null. */
  readonly current: number | null;
  readonly name: string;
}

/** Shading of a settled class: not C⁰, C⁰, C¹, C² and up. */
const CLASS_FILL = ['#f3f4f6', '#fef3c7', '#dbeafe', '#dcfce7'];
const classIndex = (continuity: number): number => Math.max(0, Math.min(3, continuity + 1));
/** An open class is hatched grey on white, a value without analysis plain grey: neither is a class. */
const OPEN_FILL = 'url(#sweep-open-hatch)';
const NONE_FILL = '#e5e7eb';

const fillOf = (continuity: number, kind: ClassKind): string =>
  kind === 'settled' ? CLASS_FILL[classIndex(continuity)] : kind === 'open' ? OPEN_FILL : NONE_FILL;

const MARGIN = { top: 12, right: 10, bottom: 34, left: 36 };

/** A range of the parameter with one certified continuity and one kind (settled, open, no analysis). */
export interface ClassRegion {
  x0: number;
  x1: number;
  readonly continuity: number;
  readonly kind: ClassKind;
}

/**
 * The analysed values in order: the sweep's and the ends of each located boundary (a boundary's
 * ends tell where a region of one kind stops, as the open end near w = 0 of the 4-point scheme).
 */
function samples(d: SweepPlotData): SweepPoint[] {
  const all = [...d.points, ...d.boundaries.flatMap((b) => [b.atLow, b.atHigh])].sort((a, b) => a.x - b.x);
  return all.filter((p, i) => i === 0 || p.x !== all[i - 1].x);
}

/**
 * Where one region gives way to the next between neighbouring analysed values `a` < `b`: halfway
 * (at a located boundary, between its ends at most 1e-4 apart), except between a settled value and
 * an open one (or one without analysis) of the same certified continuity: nothing was analysed
 * between them, so what is settled ends at the settled value, and the rest is not claimed.
 */
function edge(a: SweepPoint, b: SweepPoint): number {
  const [ka, kb] = [classKind(a), classKind(b)];
  if (a.continuity === b.continuity && ka !== kb) {
    if (ka === 'settled') return a.x;
    if (kb === 'settled') return b.x;
  }
  return (a.x + b.x) / 2;
}

/** The x ranges of constant certified class and kind, split between neighbouring analysed values that differ. */
export function classRegions(d: SweepPlotData): ClassRegion[] {
  const out: ClassRegion[] = [];
  const pts = samples(d);
  for (let i = 0; i < pts.length; i++) {
    const p = pts[i];
    const [prev, next] = [pts[i - 1], pts[i + 1]];
    const x0 = prev ? edge(prev, p) : d.lo;
    const x1 = next ? edge(p, next) : d.hi;
    const kind = classKind(p);
    const last = out[out.length - 1];
    if (last && last.continuity === p.continuity && last.kind === kind) last.x1 = x1;
    else out.push({ x0, x1, continuity: p.continuity, kind });
  }
  return out;
}

/** The hatch of an open region, defined once in the plot. */
function defineHatch(svg: Svg): void {
  const pattern = svg
    .append('defs')
    .append('pattern')
    .attr('id', 'sweep-open-hatch')
    .attr('width', 6)
    .attr('height', 6)
    .attr('patternUnits', 'userSpaceOnUse')
    .attr('patternTransform', 'rotate(45)');
  pattern.append('rect').attr('width', 6).attr('height', 6).attr('fill', '#ffffff');
  pattern.append('line').attr('y2', 6).attr('stroke', '#d1d5db').attr('stroke-width', 3);
}

type Scale = ReturnType<typeof scaleLinear<number, number>>;
type Svg = Selection<SVGSVGElement, unknown, null, undefined>;

/** The scales and the plot's vertical extent, shared by the layers. */
interface Frame {
  readonly x: Scale;
  readonly y: Scale;
  readonly yHi: number;
  readonly top: number;
  readonly bottom: number;
}

function frameOf(d: SweepPlotData, width: number, height: number): Frame {
  const x = scaleLinear()
    .domain([d.lo, d.hi])
    .range([MARGIN.left, width - MARGIN.right]);
  const ys = d.points.flatMap((p) => [p.holderLower, p.holderUpper, p.sobolev]).filter((v): v is number => v !== null);
  const yHi = Math.min(8, Math.max(2.2, ...ys.map((v) => v + 0.2)));
  const y = scaleLinear()
    .domain([0, yHi])
    .range([height - MARGIN.bottom, MARGIN.top]);
  return { x, y, yHi, top: MARGIN.top, bottom: height - MARGIN.bottom };
}

/** A vertical line across the plot at parameter value `at`. */
function vertical<E extends SVGElement>(parent: Selection<E, unknown, null, undefined>, f: Frame, at: number) {
  return parent.append('line').attr('x1', f.x(at)).attr('x2', f.x(at)).attr('y1', f.top).attr('y2', f.bottom);
}

function drawRegions(svg: Svg, d: SweepPlotData, f: Frame): void {
  defineHatch(svg);
  const g = svg.append('g').attr('class', 'sweep-regions');
  for (const r of classRegions(d)) {
    g.append('rect')
      .attr('data-testid', 'sweep-region')
      .attr('data-continuity', r.continuity)
      .attr('data-kind', r.kind)
      .attr('data-from', r.x0)
      .attr('data-to', r.x1)
      .attr('x', f.x(r.x0))
      .attr('width', Math.max(0, f.x(r.x1) - f.x(r.x0)))
      .attr('y', f.top)
      .attr('height', f.bottom - f.top)
      .attr('fill', fillOf(r.continuity, r.kind))
      .append('title')
      .text(`${regionName(r.continuity, r.kind)} for ${d.name} in [${r.x0.toPrecision(6)}, ${r.x1.toPrecision(6)}]`);
  }
  // Integer exponents: the thresholds between the classes.
  for (const k of [1, 2, 3]) {
    if (k >= f.yHi) continue;
    svg
      .append('line')
      .attr('class', 'sweep-grid')
      .attr('x1', f.x(d.lo))
      .attr('x2', f.x(d.hi))
      .attr('y1', f.y(k))
      .attr('y2', f.y(k));
  }
}

const finite = (v: number | null): v is number => v !== null && Number.isFinite(v);

function drawCurves(svg: Svg, d: SweepPlotData, f: Frame): void {
  const pts = d.points as SweepPoint[];
  const at = (v: number | null): number => f.y(Math.min(f.yHi, v ?? 0));
  const band = area<SweepPoint>()
    .defined((p) => finite(p.holderLower) && finite(p.holderUpper))
    .x((p) => f.x(p.x))
    .y0((p) => at(p.holderLower))
    .y1((p) => at(p.holderUpper));
  svg.append('path').attr('class', 'sweep-holder-band').attr('data-testid', 'sweep-holder').attr('d', band(pts));
  const lower = line<SweepPoint>()
    .defined((p) => finite(p.holderLower))
    .x((p) => f.x(p.x))
    .y((p) => at(p.holderLower));
  svg.append('path').attr('class', 'sweep-holder-lower').attr('d', lower(pts));
  const sobolev = line<SweepPoint>()
    .defined((p) => finite(p.sobolev))
    .x((p) => f.x(p.x))
    .y((p) => at(p.sobolev));
  svg.append('path').attr('class', 'sweep-sobolev').attr('data-testid', 'sweep-sobolev').attr('d', sobolev(pts));
}

function drawMarks(svg: Svg, d: SweepPlotData, f: Frame): void {
  for (const b of d.boundaries) {
    vertical(svg, f, (b.lowX + b.highX) / 2)
      .attr('class', b.proven ? 'sweep-boundary' : 'sweep-boundary sweep-boundary-open')
      .attr('data-testid', 'sweep-boundary')
      .attr('data-low', b.low)
      .attr('data-high', b.high)
      .attr('data-proven', String(b.proven))
      .append('title')
      .text(boundaryText(b));
  }
  // Only the references in the range (one outside drew its line and label past the frame); a label
  // in the right half reads leftwards from its line, so that it is not cut at the plot's edge.
  const [left, right] = f.x.range();
  const shown = d.references.filter((r) => r.x >= d.lo && r.x <= d.hi);
  shown.forEach((r, i) => {
    const g = svg.append('g').attr('class', 'sweep-reference').attr('data-testid', 'sweep-reference');
    g.attr('data-x', r.x);
    vertical(g, f, r.x);
    const rightward = f.x(r.x) < (left + right) / 2;
    g.append('text')
      .attr('x', f.x(r.x) + (rightward ? 3 : -3))
      .attr('y', f.top + 10 + 11 * i)
      .attr('text-anchor', rightward ? 'start' : 'end')
      .text(r.label);
  });
  if (d.current !== null && d.current >= d.lo && d.current <= d.hi) {
    vertical(svg, f, d.current).attr('class', 'sweep-current').attr('data-testid', 'sweep-current');
  }
}

/** The plot; `onPick(x)` is called with the parameter value under a click. */
export function sweepPlotSvg(
  d: SweepPlotData,
  width: number,
  height: number,
  onPick: (x: number) => void,
): SVGSVGElement {
  const svg = select(document.createElementNS(SVG_NS, 'svg') as SVGSVGElement)
    .attr('width', width)
    .attr('height', height)
    .attr('viewBox', `0 0 ${width} ${height}`)
    .attr('class', 'sweep-plot')
    .attr('data-testid', 'sweep-plot')
    .attr('role', 'img');
  const f = frameOf(d, width, height);
  drawRegions(svg, d, f);
  drawCurves(svg, d, f);
  drawMarks(svg, d, f);
  svg.append('g').attr('transform', `translate(0,${f.bottom})`).call(axisBottom(f.x).ticks(5));
  svg.append('g').attr('transform', `translate(${MARGIN.left},0)`).call(axisLeft(f.y).ticks(4));
  svg
    .append('text')
    .attr('class', 'axis-label')
    .attr('x', width - MARGIN.right)
    .attr('y', height - 4)
    .attr('text-anchor', 'end')
    .text(d.name);
  svg
    .append('rect')
    .attr('class', 'sweep-hit')
    .attr('data-testid', 'sweep-hit')
    .attr('x', f.x(d.lo))
    .attr('width', f.x(d.hi) - f.x(d.lo))
    .attr('y', f.top)
    .attr('height', f.bottom - f.top)
    .attr('fill', 'transparent')
    .on('click', (e: MouseEvent) => {
      const box = (e.currentTarget as SVGRectElement).ownerSVGElement?.getBoundingClientRect();
      if (box) onPick(f.x.invert(((e.clientX - box.left) * width) / box.width));
    });
  return svg.node() as SVGSVGElement;
}
