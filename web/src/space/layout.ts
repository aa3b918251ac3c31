// The 3D view's page structure: controls on top, a notice, the panels beside the readouts (the
// scheme, the accuracy table and plot, the control-point table), and a line of help.

import { svgEl } from '../ui/svg';

export interface SpaceLayout {
  readonly root: HTMLElement;
  readonly notice: HTMLElement;
  readonly noticeText: HTMLElement;
  readonly dismiss: HTMLButtonElement;
  readonly panelsHost: HTMLElement;
  readonly errorTable: HTMLTableElement;
  readonly errorPlot: SVGSVGElement;
  readonly schemeLine: HTMLElement;
  /** What the accuracy numbers mean, worded for the scheme drawn ({@link errorNoteText}). */
  readonly errorNote: HTMLElement;
}

const el = <K extends keyof HTMLElementTagNameMap>(tag: K, cls: string, text?: string): HTMLElementTagNameMap[K] => {
  const e = document.createElement(tag);
  e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
};

const HELP =
  'Drag to turn the view; drag a control point to move it in the view plane; wheel or pinch to zoom. ' +
  'With a panel focused: arrow keys turn, + and − zoom, 0 resets.';
const POLYGON = 'Polygon: the farthest point of the drawn polygon (vertices and edge midpoints)';

/**
 * The note under the accuracy table. Only an interpolatory scheme keeps its vertices from level to
 * level, so only for one is the vertex distance sure to settle at the limit curve's gap; an
 * approximating mask (Chaikin, a B-spline) moves every vertex, the control points included, and
 * its polygons need not come closer to the exact curve (Chaikin's, from 8 samples of Viviani's
 * curve, stay 0.16 from it at every level): only an interpolating one's distance surely falls.
 */
export function errorNoteText(interpolatory: boolean): string {
  const vertices = interpolatory
    ? 'The scheme drawn interpolates (each level keeps the vertices of the one before), so this only grows with ' +
      'the level and settles at the gap between the limit curve and the exact one; more samples shrink it.'
    : 'The mask drawn does not interpolate: each level moves every vertex, the control points on the curve ' +
      'included, so this tends to the gap between the limit curve and the exact one as the vertices close in on ' +
      'the limit curve; more samples shrink it.';
  const polygon = interpolatory
    ? `${POLYGON}; it falls with the level as the chords straighten onto the limit curve.`
    : `${POLYGON}; it tends to the same gap as the level rises, falling or not: the polygons close in on the ` +
      'limit curve, which is not the exact one.';
  return `Vertices: the farthest refined vertex from the exact curve. ${vertices} ${polygon}`;
}

/** Builds the layout around the given controls and point table. */
export function spaceLayout(controls: HTMLElement, pointTable: HTMLElement): SpaceLayout {
  const root = el('div', 'space-view-root');
  const notice = el('div', 'space-notice');
  notice.setAttribute('role', 'status');
  const noticeText = document.createElement('div');
  const dismiss = document.createElement('button');
  dismiss.type = 'button';
  dismiss.textContent = '×';
  dismiss.setAttribute('aria-label', 'Dismiss');
  notice.append(noticeText, dismiss);

  const panelsHost = el('div', 'space-panels');
  panelsHost.dataset.testid = 'space-view';
  const errorTable = el('table', 'space-error-table');
  errorTable.dataset.testid = 'error-table';
  const errorPlot = svgEl('svg', {
    'data-testid': 'error-plot',
    role: 'img',
    'aria-label': 'Largest distance to the exact curve per level, log scale',
  });
  const schemeLine = el('p', 'space-scheme');
  const pointsBox = el('div', 'space-point-box');
  pointsBox.append(pointTable);
  const side = el('div', 'space-side');
  const errorNote = el('p', 'space-error-note', errorNoteText(true));
  errorNote.dataset.testid = 'space-error-note';
  side.append(schemeLine, errorTable, errorPlot, errorNote, pointsBox);
  const body = el('div', 'space-body');
  body.append(panelsHost, side);
  root.append(controls, notice, body, el('p', 'space-help', HELP));
  return { root, notice, noticeText, dismiss, panelsHost, errorTable, errorPlot, schemeLine, errorNote };
}
