// The "Export" section of the side panel: one button per format, each saving a file named after the
// scheme. The buttons shown follow the view (SVG and PNG of the 2D picture or of the 3D panels, OBJ
// of the 3D curve, the points of either, the mask tables everywhere).

import './export.css';
import { familyMask, trimmedUserMask } from '../core/family-mask';
import { drawingSchemeOf, drawnOldPoints, schemeOf } from '../core/schemes';
import { familyLayout, layoutCsv, layoutLatex, shownPlot } from '../scaling';
import { loadSpacePicture, type PanelFrame } from '../space';
import { type AppState, drawnMask, type MaskAtValue, type ViewName } from '../state/state';
import { h, NoticeSlot, setProp } from '../ui/dom';
import { downloadBlob, downloadText } from './download';
import { curve3dFromState, type MaskSource, points2d, scene2dFromState } from './from-state';
import { maskFileName, plotFileStem } from './names';
import { objPolyline } from './obj';
import { plotSvgFile } from './plot-file';
import { PNG_SCALE, renderPng } from './png';
import { pointsCsv, pointsJson } from './points';
import { svgToPng } from './raster';
import { finestCount } from './scene2d';
import { buildSvg3d, renderPng3d } from './scene3d';
import { described, maskName, maskTableFile } from './subject';
import { buildSvg, svgRefusal, svgSizeNote } from './svg';

type Format = 'svg' | 'png' | 'csv' | 'json' | 'obj' | 'mask-tex' | 'mask-csv';

/** What the SVG and PNG buttons save in each view. */
const PICTURE = 'The picture (in 3D: the panels as shown; scaling: the plot shown)';

const BUTTONS: readonly { format: Format; label: string; title: string; views: readonly ViewName[] }[] = [
  {
    format: 'svg',
    label: 'SVG',
    title: `${PICTURE} as a standalone SVG, every point`,
    views: ['2d', '3d', 'scaling'],
  },
  {
    format: 'png',
    label: 'PNG 2×',
    title: `${PICTURE} as a PNG at twice the screen size`,
    views: ['2d', '3d', 'scaling'],
  },
  {
    format: 'csv',
    label: 'Points CSV',
    title: 'The refined points of the chosen level, one row per point',
    views: ['2d', '3d'],
  },
  {
    format: 'json',
    label: 'Points JSON',
    title: 'The refined points of the chosen level as JSON',
    views: ['2d', '3d'],
  },
  { format: 'obj', label: 'OBJ', title: 'The finest 3D curve as an OBJ polyline', views: ['3d'] },
  {
    format: 'mask-tex',
    label: 'Mask LaTeX',
    title: 'The weights as in Tables I and II, as a LaTeX table',
    views: ['2d', '3d', 'scaling'],
  },
  {
    format: 'mask-csv',
    label: 'Mask CSV',
    title: 'The weights as in Tables I and II, as CSV',
    views: ['2d', '3d', 'scaling'],
  },
];

/** Where the 2D picture is on screen (its size is the exported picture's size). */
function stageSize(): { width: number; height: number } {
  const r = document.querySelector('#view-2d .stage')?.getBoundingClientRect();
  return r && r.width > 0 && r.height > 0 ? { width: r.width, height: r.height } : { width: 900, height: 600 };
}

/**
 * Where the 3D view's panels are on screen: each canvas's place (from the first's corner) and CSS
 * size, by level; null when the view shows none (the export then lays them out itself).
 */
function panelFrames(): PanelFrame[] | null {
  const canvases = [...document.querySelectorAll<HTMLCanvasElement>('#view-3d canvas[data-level]')];
  const rects = canvases.map((c) => c.getBoundingClientRect());
  if (canvases.length === 0 || rects.some((r) => r.width === 0)) return null;
  const left = Math.min(...rects.map((r) => r.left));
  const top = Math.min(...rects.map((r) => r.top));
  return canvases.map((c, i) => ({
    level: Number(c.dataset.level),
    x: Math.round(rects[i].left - left),
    y: Math.round(rects[i].top - top),
    // The size the panel's projector fits the curve to (space/panels.ts PanelSizes).
    width: c.clientWidth || 320,
    height: c.clientHeight || c.clientWidth || 320,
  }));
}

/** The 3D view's panels as shown, as an SVG or a PNG at 2x; returns a note to show, or null. */
async function savePanels(format: 'svg' | 'png', s: AppState): Promise<string | null> {
  const space = await loadSpacePicture();
  const picture = space.spacePictureOf(s, panelFrames());
  const about = described(s, picture.schemeName, exactMask);
  const name = about.file(picture.levels, format);
  const refused = format === 'svg' ? svgRefusal(picture.points) : null;
  if (refused) throw new Error(refused);
  if (format === 'png') downloadBlob(await renderPng3d(picture, space.drawSpacePicture), name);
  else downloadText(buildSvg3d(picture, space.drawSpacePicture), name, 'image/svg+xml');
  const notes: string[] = [];
  if (picture.schemeError !== null) notes.push(`Only the control polygon: ${picture.schemeError}`);
  const large = format === 'svg' ? svgSizeNote(picture.points) : null;
  if (large) notes.push(large);
  return notes.length > 0 ? notes.join(' ') : null;
}

/** The drawn mask as the exports refine with it (the core's cache owns the object). */
const maskScheme: MaskSource = (m) => {
  const scheme = drawingSchemeOf(0, 0, m);
  return {
    refine: (c, dim, levels, closed) => scheme.refine(c, dim, levels, closed),
    name: () => maskName(m),
    oldPoints: (level, closed) => drawnOldPoints(m, level, closed),
  };
};

/** The drawn mask as the core refines it: trimmed, its parameter at the drawn value. */
const exactMask = (m: MaskAtValue) => trimmedUserMask(m, m.value);

/** The mask tables: the drawn mask's, as the copy buttons under its table give them, or the family's. */
function saveTables(format: 'mask-tex' | 'mask-csv', s: AppState): void {
  const ext = format === 'mask-tex' ? 'tex' : 'csv';
  const type = ext === 'tex' ? 'application/x-tex' : 'text/csv';
  const m = drawnMask(s);
  if (m) {
    const file = maskTableFile(m, exactMask(m), ext);
    downloadText(file.text, file.name, type);
    return;
  }
  const family = familyMask(s.points, s.arity);
  const table = familyLayout(s.points, family.mask);
  const text = ext === 'tex' ? layoutLatex(table, `Weights of the ${family.name} scheme`) : layoutCsv(table);
  downloadText(text, maskFileName(s.points, s.arity, ext), type);
}

/** The scaling view's plot as shown, as an SVG or a PNG (the only picture formats it offers). */
async function savePlot(format: Format, s: AppState): Promise<null> {
  if (format !== 'svg' && format !== 'png') throw new Error(`the scaling view has no ${format} export`);
  const plot = shownPlot(s);
  if (!plot) throw new Error('the plot is not drawn yet; try again when it is');
  const file = plotSvgFile({ markup: new XMLSerializer().serializeToString(plot.svg), ...plot });
  const stem = plotFileStem(plot, s.points, s.deriv, drawnMask(s));
  if (format === 'svg') downloadText(file, `${stem}.svg`, 'image/svg+xml');
  else downloadBlob(await svgToPng(file, PNG_SCALE), `${stem}.png`);
  return null;
}

export class ExportPanel {
  readonly el: HTMLElement;
  private buttons = new Map<Format, HTMLButtonElement>();
  private notice: NoticeSlot;

  constructor(private getState: () => AppState) {
    this.el = h(
      'section',
      { class: 'panel-section export-section', 'data-testid': 'export-panel' },
      h('h2', { text: 'Export' }),
    );
    const row = h('div', { class: 'export-buttons' });
    for (const b of BUTTONS) {
      const btn = h('button', { type: 'button', 'data-testid': `export-${b.format}`, title: b.title, text: b.label });
      btn.addEventListener('click', () => void this.run(b.format));
      this.buttons.set(b.format, btn);
      row.append(btn);
    }
    this.el.append(row);
    this.notice = new NoticeSlot(this.el, 'info');
  }

  update(s: AppState): void {
    for (const b of BUTTONS) {
      const button = this.buttons.get(b.format);
      // Tables I/II are no picture: their files are the mask buttons'.
      const noPicture = s.view === 'scaling' && s.tab === 'mask' && (b.format === 'svg' || b.format === 'png');
      if (button) setProp(button, 'hidden', !b.views.includes(s.view) || noPicture);
    }
  }

  private async run(format: Format): Promise<void> {
    const s = this.getState();
    this.notice.set(null);
    try {
      const note = await this.save(format, s);
      this.notice.set(note);
    } catch (e) {
      this.notice.set(`Nothing exported: ${e instanceof Error ? e.message : String(e)}`);
    }
  }

  /** Saves one file; returns a note to show (a warning) or null. */
  private async save(format: Format, s: AppState): Promise<string | null> {
    if (format === 'mask-tex' || format === 'mask-csv') {
      saveTables(format, s);
      return null;
    }
    if (s.view === 'scaling') return savePlot(format, s);
    if (s.view === '3d' && (format === 'svg' || format === 'png')) return savePanels(format, s);
    if (s.view === '3d') {
      const curve = curve3dFromState(s, schemeOf, maskScheme);
      const about = described(s, curve.schemeName, exactMask);
      const name = (ext: string): string => about.file(curve.level, ext);
      const set = { dim: 3 as const, shapes: [curve.coords] };
      if (format === 'obj') {
        const comments = [`asub: ${s.curve} curve, ${s.samples} control points, ${curve.phrase}, level ${curve.level}`];
        downloadText(objPolyline(curve.coords, true, `${s.curve}-L${curve.level}`, comments), name('obj'), 'model/obj');
      } else if (format === 'csv') downloadText(pointsCsv(set), name('csv'), 'text/csv');
      else if (format === 'json') {
        downloadText(pointsJson(about.meta(curve.level, true), set), name('json'), 'application/json');
      }
      return null;
    }
    const scene = scene2dFromState(s, stageSize(), schemeOf, maskScheme);
    const about = described(s, scene.schemeName, exactMask);
    const name = about.file(s.levels, format);
    const count = finestCount(scene);
    if (format === 'svg') {
      const refused = svgRefusal(count);
      if (refused) throw new Error(refused);
      downloadText(buildSvg(scene), name, 'image/svg+xml');
      return svgSizeNote(count);
    }
    if (format === 'png') downloadBlob(await renderPng(scene), name);
    else if (format === 'csv') downloadText(pointsCsv(points2d(scene)), name, 'text/csv');
    else if (format === 'json')
      downloadText(pointsJson(about.meta(s.levels, s.closed), points2d(scene)), name, 'application/json');
    return null;
  }
}
