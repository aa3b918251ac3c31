// The 3D view: panels like Figs. 5 and 6 (a)-(d) — the control polygon, then each shown level over
// it — all seen through one turntable camera, with the controls, the control-point table and the
// accuracy readout. State in, state out: the view never touches the URL; it calls onChange with the
// next state and the page decides where to keep it.
//
// Call after loadCore() when using the default scheme factory.

import './space.css';
import { sharedClient } from '../core/refine-pool';
import { setAttr, setProp, setText } from '../ui/dom';
import { AccuracyRun } from './accuracy-run';
import { type Controls, createControls } from './controls';
import { controlEdit, type Edit, pointEdit } from './edits';
import {
  accuracyReadoutSteps,
  computeGeometry,
  controlPointsOf,
  geometryKey,
  type SchemeFactory,
  type SpaceGeometry,
} from './geometry';
import { attachGestures, type GestureHost } from './gestures';
import { errorNoteText, type SpaceLayout, spaceLayout } from './layout';
import {
  drawPanels,
  ensurePanels,
  type Panel,
  type PanelData,
  type PanelPoints,
  PanelSizes,
  pageData,
  panelLabel,
  projectorFor,
  viewportOf,
} from './panels';
import { createPointTable, type PointTable } from './point-table';
import { cameraMap, type Projector, tidyCamera } from './projection';
import { contextWireframes, type Polyline } from './scene';
import { cameraOf, curveSpec, type SpaceViewState, sanitizeState, withCamera } from './state';
import { type SpaceViewHandle, type SpaceViewOptions, wasmSchemeFactory } from './view-handle';
import { panelDisplay, WorkerLevels } from './worker-levels';

export type { SpaceViewState } from './state';

export type { SpaceViewHandle, SpaceViewOptions } from './view-handle';

class SpaceView implements SpaceViewHandle {
  private state: SpaceViewState;
  private editProblems: string[];
  private geometry: SpaceGeometry | null = null;
  private geometryFor = '';
  private frame = 0;
  /** Whether the canvases were drawn once (see scheduleDraw). */
  private drawn = false;
  /** The panels of the first picture drawn so far (it is drawn a panel a frame, see drawFirst). */
  private firstDrawn = 0;
  /** Whether something changed while the first picture was being drawn (its panels then go again). */
  private changedInFirst = false;
  /** True while a control point is dragged: the accuracy readout waits for a pause. */
  private draggingPoint = false;
  private active: boolean;
  /** The context wireframes, made once per curve and radius. */
  private context: { key: string; lines: Polyline[] } = { key: '', lines: [] };
  private panels: Panel[] = [];
  private readonly controls: Controls;
  private readonly pointTable: PointTable;
  private readonly layout: SpaceLayout;
  private readonly accuracy: AccuracyRun;
  private readonly resizer: ResizeObserver | null;
  private readonly gestures: GestureHost;
  /** The panels too large for the page, made by the worker; the count of its pictures taken. */
  private readonly workerLevels: WorkerLevels;
  private workerPictures = 0;
  /** Whether a panel for the worker waits for its canvas's size (read by the next draw) to be asked for. */
  private waitingForSizes = false;
  /** The task right after a frame that draws a panel of the first picture (drawFirst), while it is due. */
  private afterFrame: ReturnType<typeof setTimeout> | null = null;
  private readonly sizes = new PanelSizes();
  private readonly onPointDrag: ((dragging: boolean) => void) | undefined;

  constructor(
    container: HTMLElement,
    initial: SpaceViewState,
    private readonly onChange: (next: SpaceViewState) => void,
    private readonly makeScheme: SchemeFactory,
    options: SpaceViewOptions,
  ) {
    const first = sanitizeState(initial);
    this.state = first.state;
    this.editProblems = [...(options.notices ?? []), ...first.problems];
    this.active = options.active ?? true;
    this.onPointDrag = options.onPointDrag;
    this.controls = createControls((e) => this.apply(controlEdit(this.state, e)), options.tools);
    this.pointTable = createPointTable((index, axis, text) =>
      this.apply(pointEdit(this.state, this.currentGeometry().control, index, axis, text)),
    );
    this.layout = spaceLayout(this.controls.element, this.pointTable.element);
    this.accuracy = new AccuracyRun(this.layout.errorTable, this.layout.errorPlot, () => this.geometryFor);
    this.workerLevels = new WorkerLevels(options.client === undefined ? sharedClient() : options.client, () => {
      this.workerPictures++;
      this.refreshPanels();
      this.scheduleDraw();
    });
    this.layout.dismiss.addEventListener('click', () => {
      this.editProblems = [];
      this.showNotice();
    });
    container.append(this.layout.root);
    this.gestures = {
      state: () => this.state,
      control: () => this.currentGeometry().control,
      projector: (canvas) => this.projector(canvas),
      commit: (next) => this.commit(next),
      commitCamera: (next) => this.commitCamera(next),
      dragging: (on) => this.setDragging(on),
    };
    this.resizer = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(() => this.scheduleDraw());
    this.resizer?.observe(this.layout.panelsHost);
    this.render();
  }

  // ---- state changes

  private apply(edit: Edit): void {
    if ('next' in edit) this.commit(edit.next);
    else this.reject(edit.refused);
  }

  private commit(next: SpaceViewState): void {
    const checked = sanitizeState(next, this.state);
    this.editProblems = checked.problems;
    this.state = checked.state;
    this.render();
    this.onChange(this.state);
  }

  private commitCamera(next: SpaceViewState): void {
    this.state = withCamera(next, tidyCamera(cameraOf(next)));
    this.updateCameraAttributes();
    // The kept camera, not `next`: a drag back to a preset matches it only once rounded (0.4 - 1.2 + 0.8 ≠ 0).
    this.controls.updateCamera(this.state);
    this.scheduleDraw();
    this.onChange(this.state);
  }

  private reject(message: string): void {
    this.editProblems = [message];
    this.render();
  }

  private setDragging(on: boolean): void {
    if (on) {
      this.draggingPoint = true;
      this.onPointDrag?.(true);
    } else if (this.draggingPoint) {
      this.draggingPoint = false;
      this.onPointDrag?.(false);
      this.pointTable.update(this.currentGeometry().control);
      // The run waiting out the drag's pause starts now.
      this.accuracy.stop();
      this.refreshAccuracy();
    }
  }

  // ---- drawing

  private currentGeometry(): SpaceGeometry {
    const key = geometryKey(this.state);
    if (this.geometry === null || key !== this.geometryFor) {
      this.geometry = computeGeometry(this.state, this.makeScheme);
      this.geometryFor = key;
    }
    return this.geometry;
  }

  private showNotice(): void {
    const { notice, noticeText } = this.layout;
    const messages = [...this.editProblems];
    const g = this.currentGeometry();
    if (g.schemeError !== null) messages.push(`No refinement: ${g.schemeError}`);
    // Written only when it changes, as every attribute below: this runs on every frame of a drag.
    const lines = [...noticeText.children].map((line) => line.textContent);
    if (lines.length !== messages.length || lines.some((line, i) => line !== messages[i]))
      noticeText.replaceChildren(
        ...messages.map((m) => {
          const line = document.createElement('div');
          line.textContent = m;
          return line;
        }),
      );
    setProp(notice, 'hidden', messages.length === 0);
    // Only a notice that shows carries the id: the app's other notices use it too.
    if (this.active && !notice.hidden) setAttr(notice, 'data-testid', 'notice');
    else notice.removeAttribute('data-testid');
  }

  private updateCameraAttributes(): void {
    const host = this.layout.panelsHost;
    setAttr(host, 'data-yaw', String(this.state.yaw));
    setAttr(host, 'data-pitch', String(this.state.pitch));
    setAttr(host, 'data-zoom', String(this.state.zoom));
    setAttr(host, 'data-projection', this.state.projection);
  }

  /** Everything but the canvases, synchronously; then the canvases. */
  private render(): void {
    const g = this.currentGeometry();
    const state = this.state;
    const host = this.layout.panelsHost;
    this.controls.update(state);
    this.showNotice();
    this.panels = ensurePanels(this.panels, state.levels, host, (canvas) => attachGestures(canvas, this.gestures));
    setAttr(host, 'data-curve', state.curve);
    setAttr(host, 'data-samples', String(state.samples));
    this.updateCameraAttributes();
    this.refreshPanels();
    const what = state.mask ? g.schemeName : `${g.schemeName} scheme`; // not "your mask (a = 2) scheme"
    const scheme = g.schemeError === null ? `${what}, closed, ${state.samples} control points` : '';
    setText(this.layout.schemeLine, scheme);
    setText(this.layout.errorNote, errorNoteText(g.interpolatory));
    this.refreshAccuracy();
    // Written as it moves only a few times a second during a drag (point-table.ts), then at its end.
    this.pointTable.update(g.control, this.draggingPoint);
    this.scheduleDraw();
  }

  /** The panels' labels and data attributes (counts, which one is the finest refined curve). */
  private refreshPanels(): void {
    const g = this.currentGeometry();
    const data = this.panelData();
    const finest = Math.max(...this.panels.map((p) => (data(p.level) ? p.level : 0)));
    this.panels.forEach((p, i) => {
      setAttr(p.canvas, 'data-point-count', String(data(p.level)?.count ?? 0));
      if (this.active && p.level === finest && finest > 0) setAttr(p.canvas, 'data-testid', 'refined-curve');
      else p.canvas.removeAttribute('data-testid');
      setAttr(p.canvas, 'aria-label', `${panelLabel(i, p, g, data)}; drag to turn`);
    });
    const host = this.layout.panelsHost;
    setAttr(host, 'data-refining', String(this.workerLevels.pending || this.waitingForSizes));
    setAttr(host, 'data-pictures', String(this.workerPictures));
    // What reached the page of the finest level: every point, or the screen's share from the worker.
    setAttr(host, 'data-drawn-points', String((data(finest)?.coords.length ?? 0) / 3));
  }

  /**
   * The panels' refined polygons: the page's, and the worker's for the large levels (asked for
   * each panel's camera and size; the latest answer is drawn until the one for this view comes).
   */
  private panelData(): PanelData {
    const g = this.currentGeometry();
    const page = pageData(g);
    const camera = cameraOf(this.state);
    const curve = curveSpec(this.state);
    const large = new Map<number, PanelPoints | undefined>();
    this.workerLevels.keepOnly(g.large);
    let waiting = false;
    for (const p of this.panels) {
      if (!g.large.includes(p.level)) continue;
      // A canvas never measured waits for the next draw, which measures first: measured here, before
      // the browser had laid a new view out, it forced that layout into the view's first task (40 ms).
      const size = this.sizes.known(p.canvas);
      if (!size) {
        waiting = true;
        continue;
      }
      const viewport = viewportOf(size, curve);
      const display = panelDisplay(cameraMap(camera, viewport), viewport.width, viewport.height);
      const job = {
        points: this.state.points,
        arity: this.state.arity,
        coords: g.control,
        mask: this.state.mask ?? null,
      };
      large.set(p.level, this.workerLevels.show(p.level, this.geometryFor, job, display).data ?? undefined);
    }
    this.waitingForSizes = waiting;
    return (level) => (large.has(level) ? large.get(level) : page(level));
  }

  /** The accuracy readout of the current geometry (space/accuracy-run.ts). */
  private refreshAccuracy(): void {
    const key = this.geometryFor;
    // The steps are made when the run starts, for the state of that moment (the key still holds).
    const steps = () => accuracyReadoutSteps(this.state, this.currentGeometry(), this.makeScheme);
    this.accuracy.show(key, steps, this.draggingPoint);
  }

  private projector(canvas: HTMLCanvasElement): Projector {
    return projectorFor(this.sizes.of(canvas), cameraOf(this.state), curveSpec(this.state));
  }

  private contextLines(): Polyline[] {
    const key = `${this.state.curve}:${this.state.r}`;
    if (this.context.key !== key) this.context = { key, lines: contextWireframes(curveSpec(this.state)) };
    return this.context.lines;
  }

  /**
   * Draws the panels `only` (default all), reading their sizes first (nothing is written before)
   * unless `measured` (read in this frame already).
   */
  private draw(only: readonly Panel[] = this.panels, measured = false): void {
    this.frame = 0;
    if (!measured) this.sizes.measure(this.panels.map((p) => p.canvas));
    const options = { context: this.state.context ? this.contextLines() : null, exact: this.state.exact };
    const waited = this.waitingForSizes;
    const data = this.panelData();
    // The panels that waited for their sizes are asked for now: their labels and counts say so.
    if (waited) this.refreshPanels();
    const g = this.currentGeometry();
    drawPanels(this.panels, g, options, (canvas) => this.projector(canvas), this.sizes, data, only);
  }

  /**
   * Draws on the next frame. The first picture waits one frame more (the view was just built, and
   * measuring it before the browser has laid it out would force that layout into the same task),
   * then comes a panel a frame (drawFirst).
   */
  private scheduleDraw(): void {
    if (!this.drawn && this.firstDrawn > 0) this.changedInFirst = true;
    if (this.frame !== 0) return;
    this.frame = requestAnimationFrame(() => {
      if (this.drawn) this.draw();
      else this.frame = requestAnimationFrame(() => this.drawFirst());
    });
  }

  /**
   * The first picture, a panel a frame, the control polygon first: drawing the four panels in one
   * frame, while the page's first layout and paint are still being made, was a task of 100 ms. The
   * sizes are read in the frame, and the panel is drawn in a task right after it: in the frame's
   * own task, the drawing (20-40 ms for a = 1001) came on top of the style, layout and paint of
   * the page still being built (25-80 ms). The panels drawn before a change are drawn again once
   * the last one is.
   */
  private drawFirst(): void {
    this.sizes.measure(this.panels.map((p) => p.canvas));
    this.afterFrame = setTimeout(() => {
      this.afterFrame = null;
      this.drawFirstPanel();
    }, 0);
  }

  private drawFirstPanel(): void {
    const next = this.panels[this.firstDrawn];
    if (next) this.draw([next], true);
    else this.frame = 0;
    this.firstDrawn++;
    if (this.firstDrawn < this.panels.length) {
      this.frame = requestAnimationFrame(() => this.drawFirst());
      return;
    }
    this.drawn = true;
    if (this.changedInFirst) this.scheduleDraw();
  }

  // ---- the handle

  update(next: SpaceViewState): void {
    if (next === this.state) return;
    const checked = sanitizeState(next, this.state);
    this.state = checked.state;
    if (checked.problems.length > 0) this.editProblems = checked.problems;
    this.render();
  }

  notify(messages: readonly string[]): void {
    this.editProblems = [...messages];
    this.render();
  }

  setActive(on: boolean): void {
    if (on === this.active) return;
    this.active = on;
    this.render();
  }

  destroy(): void {
    if (this.frame !== 0) cancelAnimationFrame(this.frame);
    if (this.afterFrame !== null) clearTimeout(this.afterFrame);
    this.accuracy.stop();
    this.resizer?.disconnect();
    this.layout.root.remove();
  }
}

export function mountSpaceView(
  container: HTMLElement,
  initial: SpaceViewState,
  onChange: (next: SpaceViewState) => void,
  options: SpaceViewOptions = {},
): SpaceViewHandle {
  return new SpaceView(container, initial, onChange, options.makeScheme ?? wasmSchemeFactory, options);
}

/** The control points a state draws (sampled or edited), for pages that show them elsewhere. */
export { controlPointsOf };
