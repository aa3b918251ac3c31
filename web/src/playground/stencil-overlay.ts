// The stencil of the hovered refined point: the coarse points that made it, joined to it, with
// their exact weights, and the same as a formula in the readout under the stage.

import { isOldPoint } from '../core/old-points';
import { drawnOldPoints, stencil } from '../core/schemes';
import { toScreen, type View } from '../draw/plane';
import { type AppState, drawnArity, drawnMask } from '../state/state';
import { h } from '../ui/dom';
import { minusSign } from '../ui/format';
import { type Hover, sameHover } from './hover';
import type { Level } from './refiner';
import type { GSel } from './stage';

export interface Stencil {
  readonly indices: number[];
  readonly weights: string[];
  /** The coarse points at `indices`, flat x,y, in the same order. */
  readonly coarse: Float64Array;
  /** The hovered refined point. */
  readonly fine: readonly [number, number];
}

/** Points of reduced levels the page fetched from the worker for one hovered point. */
export interface FetchedStencil {
  readonly hover: Hover;
  readonly fine: readonly [number, number];
  readonly coarse: Float64Array;
}

/** The exact rule behind the hovered point (coarse indices and weights), or null. */
export function stencilRule(
  s: AppState,
  hover: Hover | null,
  levelData: readonly (readonly Level[])[],
): { indices: number[]; weights: string[] } | null {
  if (!hover) return null;
  const levels = levelData[hover.shape];
  const coarse = levels?.[hover.level - 1];
  const fine = levels?.[hover.level];
  if (!coarse || !fine || hover.index >= fine.count) return null;
  try {
    return stencil(s.points, s.arity, coarse.count, hover.index, s.closed, drawnMask(s));
  } catch {
    return null;
  }
}

/** Coordinates of points `indices` of a level the page holds in full. */
function pick(level: Level, indices: readonly number[]): Float64Array {
  const out = new Float64Array(2 * indices.length);
  indices.forEach((i, j) => {
    out[2 * j] = level.coords[2 * i];
    out[2 * j + 1] = level.coords[2 * i + 1];
  });
  return out;
}

/**
 * The exact rule behind the hovered point with its points, or null. Points of levels the page
 * holds reduced come from `fetched` (the worker's, for this hover); null until they are there.
 */
export function hoveredStencil(
  s: AppState,
  hover: Hover | null,
  levelData: readonly (readonly Level[])[],
  fetched: FetchedStencil | null = null,
): Stencil | null {
  const rule = stencilRule(s, hover, levelData);
  if (!hover || !rule) return null;
  const coarseLevel = levelData[hover.shape][hover.level - 1];
  const fineLevel = levelData[hover.shape][hover.level];
  const got = fetched && sameHover(fetched.hover, hover) ? fetched : null;
  const coarse = coarseLevel.indices ? got?.coarse : pick(coarseLevel, rule.indices);
  const fine = fineLevel.indices ? got?.fine : ([...pick(fineLevel, [hover.index])] as [number, number]);
  if (!coarse || !fine) return null;
  return { ...rule, coarse, fine };
}

const HINT =
  'Hover (or tap) a refined point to see its stencil: the coarse points that made it and their exact weights.';

/** Draws the stencil lines and weights into `g` and writes the formula into `readout`. */
export function renderStencil(
  g: GSel,
  readout: HTMLElement,
  s: AppState,
  hover: Hover | null,
  st: Stencil | null,
  view: View,
): void {
  if (!hover || !st) {
    // Nothing hovered, as in every frame of a drag: the hint stays, unless it is not shown yet.
    if (g.node()?.firstChild) g.selectAll('*').remove();
    const shown = readout.firstElementChild;
    if (readout.childElementCount !== 1 || shown?.textContent !== HINT || !shown.classList.contains('muted'))
      readout.replaceChildren(h('span', { class: 'muted', text: HINT }));
    return;
  }
  g.selectAll('*').remove();
  readout.replaceChildren();
  const [fx, fy] = toScreen(view, st.fine[0], st.fine[1]);
  st.indices.forEach((_, j) => {
    const [cx, cy] = toScreen(view, st.coarse[2 * j], st.coarse[2 * j + 1]);
    g.append('line').attr('x1', fx).attr('y1', fy).attr('x2', cx).attr('y2', cy).attr('class', 'stencil-line');
    g.append('circle')
      .attr('cx', cx)
      .attr('cy', cy)
      .attr('r', 8)
      .attr('class', 'stencil-coarse')
      .attr('data-testid', 'stencil-point');
    const w = st.weights[j];
    g.append('text')
      .attr('x', cx + 10)
      .attr('y', cy - 10)
      .attr('class', `stencil-weight${w.startsWith('-') ? ' negative' : ''}`)
      .text(minusSign(w));
  });
  g.append('circle').attr('cx', fx).attr('cy', fy).attr('r', 5).attr('class', 'stencil-fine');

  const old = isOldPoint(hover.index, drawnArity(s), drawnOldPoints(drawnMask(s), hover.level, s.closed));
  const lvlName = hover.level - 1 === 0 ? 'control point' : `level-${hover.level - 1} point`;
  const title = `Level ${hover.level}, point ${hover.index} (polygon ${hover.shape + 1}), `;
  const formula = st.indices
    .map((ci, j) => `${minusSign(st.weights[j])} · ${lvlName} ${ci}`)
    .join('  +  ')
    .replace(/\+ {2}−/g, '−  ');
  readout.append(
    h('strong', { text: `${title}${old ? 'an old point' : 'a new point'}: ` }),
    h('span', { 'data-testid': 'stencil-formula', text: formula }),
  );
  if (hover.pinned) readout.append(h('span', { class: 'muted', text: '  (tap elsewhere to clear)' }));
}
