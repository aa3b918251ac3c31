// The 2D playground view: the stage (canvas of refined curves under an SVG layer of control points,
// hover stencil and Fig. 3 construction), its toolbar and readout. Mouse, touch and keyboard
// editing; pan and zoom. This class holds the session (selection, hover, pending polygon) and
// decides what to draw; the parts draw themselves.

import { drawnBounds, fitBox } from '../draw/fit';
import { toWorld } from '../draw/plane';
import { historyOutlook } from '../state/doc-parts';
import type { AppState } from '../state/state';
import type { Store } from '../state/store';
import { h, NoticeSlot, setAttr, setProp } from '../ui/dom';
import { roundTo } from '../ui/format';
import { pictureRefusal } from './compare-problem';
import { drawCurvesOn } from './curves-layer';
import {
  addPoint,
  deletePoint,
  insertPoint,
  movePoint,
  nearestEdge,
  type PointRef,
  selectionAfterDelete,
} from './editor';
import { drawnOf, showFig3 } from './fig3-layer';
import { type HandleHost, HandleLayer, handlesKeyOf } from './handles';
import { findHover, type Hover, nearReduced, reducedTargets, sameHover } from './hover';
import { HoverSearch } from './hover-search';
import { globalKeyAction, pointKeyAction } from './keys';
import type { PlaneActions } from './plane-actions';
import { type Level, Refiner, refinePicture } from './refiner';
import { Stage } from './stage';
import { hoveredStencil, renderStencil } from './stencil-overlay';
import { StoryBar } from './story-bar';
import { showStory } from './story-layer';
import { type Toolbar, toolbar, updateToolbar } from './toolbar';

const HIT_EDGE_PX = 7;
const HINT =
  'Click to add a point, click an edge to insert one, drag to move, double-click or Delete to remove. ' +
  'Tab to a point and use the arrow keys (Shift: ×10). Scroll to zoom, drag the background to pan. ' +
  'Hover the refined curve to see which coarse points made a point.';

export class Playground {
  readonly el: HTMLElement;
  private readonly stage: Stage;
  private readonly bar: Toolbar;
  private readonly readout: HTMLElement;
  private readonly editNotice: NoticeSlot;
  private readonly story: StoryBar;
  // Large refinements run in a worker: when one is done, draw again; if it crashes, say so.
  private readonly refiner = new Refiner({ onUpdate: () => this.schedule(), onNotice: (m) => this.showEdit(m) });
  private readonly refining = h('p', {
    class: 'refining',
    'data-testid': 'refining',
    role: 'status',
    text: 'Refining…',
    hidden: true,
  });
  private selected: PointRef | null = null;
  private pendingNewShape = false;
  private hover: Hover | null = null;
  private frame = 0;
  private dragging = false;
  private lastPointer = 'mouse';
  private active = true;
  /** Last state drawn, to know what changed. */
  private drawn: AppState | null = null;
  private levelData: (readonly Level[])[] = [];
  /** Hover and stencil lookups in the levels the worker holds. */
  private readonly search = new HoverSearch(() => this.refiner.worker);
  /** What the control points' handlers see: the last render's (the drag is made once, for all). */
  private host: HandleHost | null = null;
  private readonly handles: HandleLayer;
  /** What the handles were last drawn for. */
  private handlesDrawn: { shapes: AppState['shapes'] | null; key: string } = { shapes: null, key: '' };

  constructor(
    private readonly store: Store,
    private readonly actions: PlaneActions,
  ) {
    this.el = h('section', { id: 'view-2d', class: 'view', 'aria-label': '2D playground' });
    this.bar = toolbar({
      undo: () => this.actions.undo(),
      redo: () => this.actions.redo(),
      toggleClosed: () => this.showEdit(this.actions.setClosed(!this.store.get().closed)),
      toggleNewShape: () => {
        this.pendingNewShape = !this.pendingNewShape;
        this.selected = null;
        this.schedule();
      },
      deleteSelected: () => this.deleteSelected(),
      clear: () => {
        this.selected = null;
        this.showEdit(this.actions.setShapes([]));
      },
      fit: () => this.fit(),
    });
    this.stage = new Stage(
      (viewBox) => this.store.set({ ...this.store.get(), viewBox }, { record: false }),
      () => this.schedule(),
    );
    this.stage.el.append(this.refining);
    this.editNotice = new NoticeSlot(this.el);
    this.readout = h('div', { class: 'hover-readout', 'data-testid': 'stencil-readout', 'aria-live': 'polite' });
    this.story = new StoryBar(() => this.store.get(), actions);
    this.el.append(this.bar.el, this.stage.el, this.story.el, this.readout, h('p', { class: 'hint', text: HINT }));
    this.el.insertBefore(this.editNotice.el, this.stage.el);
    this.listen();
    this.handles = new HandleLayer(this.stage.gHandles, () => this.host as HandleHost);
    store.subscribe((s, prev) => {
      // A preset, an import or a cleared canvas starts over: drop the selection and the hover.
      if ((s.viewBox === null || s.shapes.length !== prev.shapes.length) && s.shapes !== prev.shapes) {
        this.selected = null;
        this.hover = null;
        this.pendingNewShape = false;
      }
      this.schedule();
    });
  }

  /** Pointer events on the stage: clicks edit, moves hover (at most once a frame). */
  private listen(): void {
    const svg = this.stage.svg;
    svg.on('pointerdown.kind', (e: PointerEvent) => {
      this.lastPointer = e.pointerType;
    });
    svg.on('click', (e: MouseEvent) => this.onClick(e));
    let hoverEvent: PointerEvent | null = null;
    svg.on('pointermove', (e: PointerEvent) => {
      if (e.pointerType === 'touch' || this.dragging) return;
      if (hoverEvent === null) {
        requestAnimationFrame(() => {
          const ev = hoverEvent;
          hoverEvent = null;
          if (ev && !this.dragging) this.onHover(ev, false);
        });
      }
      hoverEvent = e;
    });
    svg.on('pointerleave', () => {
      if (this.hover && !this.hover.pinned) {
        this.hover = null;
        this.schedule();
      }
    });
    new ResizeObserver(() => this.resize()).observe(this.stage.el);
  }

  /** Shown or hidden by the view switcher. The hidden view gives up the refined-curve test id. */
  setActive(active: boolean): void {
    this.active = active;
    this.el.hidden = !active;
    if (active) this.stage.canvas.setAttribute('data-testid', 'refined-curve');
    else this.stage.canvas.removeAttribute('data-testid');
    // Nor may a hidden view keep a notice: it would duplicate the shown view's `notice` id.
    if (!active) this.editNotice.set(null);
    if (active) this.resize();
  }

  private showEdit(r: string | null): void {
    this.editNotice.set(r);
  }

  fit(): void {
    this.store.set({ ...this.store.get(), viewBox: null }, { record: false });
  }

  private resize(): void {
    if (!this.stage.resize()) return;
    this.drawn = null; // the view must be recomputed from the view box
    this.schedule();
  }

  // ---- editing ------------------------------------------------------------------------------------

  private activeShape(s: AppState): number {
    if (this.pendingNewShape || s.shapes.length === 0) return s.shapes.length;
    if (this.selected && this.selected.shape < s.shapes.length) return this.selected.shape;
    return s.shapes.length - 1;
  }

  private onClick(e: MouseEvent): void {
    if (e.defaultPrevented) return;
    if ((e.target as Element).closest('[data-testid="control-point"]')) return;
    const s = this.store.get();
    const p = this.stage.world(e);
    if (this.lastPointer === 'touch' && this.onHover(e, true)) return;
    if (this.hover?.pinned) {
      this.hover = null;
      this.schedule();
    }
    const tol = HIT_EDGE_PX / this.stage.view.k;
    const edge = this.pendingNewShape ? null : nearestEdge(s.shapes, p, tol, s.closed);
    if (edge) {
      const r = this.actions.setShapes(insertPoint(s.shapes, edge.shape, edge.after, p));
      this.showEdit(r);
      if (!r) this.select({ shape: edge.shape, index: edge.after + 1 });
      return;
    }
    const shape = this.activeShape(s);
    const next = addPoint(s.shapes, shape, p);
    if (next.length === s.shapes.length && next[shape]?.length === s.shapes[shape]?.length) {
      this.showEdit('No more points can be added (at most 2000 in all, 64 polygons).');
      return;
    }
    const r = this.actions.setShapes(next);
    this.showEdit(r);
    if (!r) {
      this.pendingNewShape = false;
      this.select({ shape, index: next[shape].length - 1 });
    }
  }

  private select(ref: PointRef | null, focus = false): void {
    this.selected = ref;
    this.schedule();
    if (focus && ref) {
      this.renderNow();
      const key = `${ref.shape}:${ref.index}`;
      this.stage.gHandles.select<SVGCircleElement>(`[data-key="${key}"]`).node()?.focus();
    }
  }

  private deleteSelected(): void {
    const ref = this.selected;
    if (!ref) {
      this.showEdit('Select a point first (click it or Tab to it).');
      return;
    }
    const s = this.store.get();
    const r = this.actions.setShapes(deletePoint(s.shapes, ref));
    this.showEdit(r);
    if (!r) this.select(selectionAfterDelete(s.shapes, ref), true);
  }

  /** Keys on a focused control point: arrows move it, Delete removes it, Escape lets it go. */
  private onPointKey(e: KeyboardEvent, ref: PointRef): void {
    const s = this.store.get();
    const k = pointKeyAction(e, s.shapes[ref.shape]?.[ref.index], this.stage.view.k);
    if (k.kind === 'none') return;
    e.preventDefault();
    if (k.kind === 'move') {
      const key = `move:${ref.shape}:${ref.index}`;
      this.showEdit(this.actions.setShapes(movePoint(s.shapes, ref, k.to), { key }));
    } else if (k.kind === 'delete') {
      this.selected = ref;
      this.deleteSelected();
    } else {
      this.select(null);
      (e.target as SVGElement).blur();
    }
  }

  /** Document-wide keys: Delete for a selected point (undo and redo are the page's: app/history-keys.ts). */
  onGlobalKey(e: KeyboardEvent): void {
    if (!this.active || globalKeyAction(e, this.selected !== null) === 'none') return;
    e.preventDefault();
    this.deleteSelected();
  }

  /** Finds the refined vertex under the pointer (in the worker's levels: when it answers); whether found. */
  private onHover(e: MouseEvent, pin: boolean): boolean {
    const s = this.store.get();
    const [sx, sy] = this.stage.screenPoint(e);
    const view = this.stage.view;
    const targets = reducedTargets(this.levelData, s.levels, s.hide.levels);
    const best = findHover(this.levelData, s.levels, s.hide.levels, view, sx, sy, pin);
    if (targets.length > 0 && this.refiner.worker) {
      this.search.find(this.levelData, s, view, sx, sy, pin, targets, (found) => this.setHover(found, pin));
      return best !== null || nearReduced(this.levelData, targets, view, sx, sy);
    }
    return this.setHover(best, pin);
  }

  private setHover(best: Hover | null, pin: boolean): boolean {
    const prev = this.hover;
    if (!best && prev?.pinned && !pin) return false;
    this.hover = best;
    if (!sameHover(prev, best)) this.schedule();
    return best !== null;
  }

  // ---- rendering ----------------------------------------------------------------------------------

  schedule(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.renderNow();
    });
  }

  /** Makes the stage show the state's view box; false when the box had to be fitted first. */
  private followViewBox(s: AppState): boolean {
    const stage = this.stage;
    if (s.viewBox === null) {
      const box = fitBox(drawnBounds(drawnOf(s, refinePicture(this.refiner, s))));
      stage.applyView(stage.viewFor(box));
      this.store.set({ ...s, viewBox: box }, { record: false });
      return false; // the store change schedules the next frame
    }
    if (!this.drawn || this.drawn.viewBox !== s.viewBox) {
      const fromUser = this.drawn !== null && stage.sameBox(stage.viewBoxOf(stage.view), s.viewBox);
      if (!fromUser) stage.applyView(stage.viewFor(s.viewBox));
    }
    return true;
  }

  renderNow(): void {
    if (this.frame) {
      cancelAnimationFrame(this.frame);
      this.frame = 0;
    }
    if (!this.active) return;
    const t0 = performance.now();
    const s = this.store.get();
    if (this.selected && !s.shapes[this.selected.shape]?.[this.selected.index]) this.selected = null;
    if (!this.followViewBox(s)) return;
    this.drawn = s;
    this.drawCurves(s);
    this.drawOverlay(s);
    this.updateControls(s);
    this.stage.canvas.dataset.renderMs = (performance.now() - t0).toFixed(1);
  }

  /** Refines what the state asks for and draws it on the canvas. */
  private drawCurves(s: AppState): void {
    const { view, width, height } = this.stage;
    const picture = refinePicture(this.refiner, s, { ...view, width, height });
    this.levelData = picture.levelData;
    drawCurvesOn(this.stage, s, picture, this.dragging);
    this.editNotice.follow(pictureRefusal(picture));
  }

  /** The SVG layer: control points, the hovered stencil, the Fig. 3 construction. */
  private drawOverlay(s: AppState): void {
    const stage = this.stage;
    const st = hoveredStencil(s, this.hover, this.levelData, this.search.fetched);
    if (this.hover && !st) this.search.fetchStencil(s, this.hover, this.levelData, () => this.schedule());
    const inStencil = new Set<string>();
    if (this.hover && this.hover.level === 1)
      for (const i of st?.indices ?? []) inStencil.add(`${this.hover.shape}:${i}`);
    this.host = {
      view: stage.view,
      selected: this.selected,
      inStencil,
      activeShape: this.pendingNewShape ? -1 : this.activeShape(s),
      editable: !s.lock.includes('edit'),
      svg: stage.svgNode,
      select: (ref) => this.select(ref),
      remove: (ref) => {
        this.selected = ref;
        this.deleteSelected();
      },
      key: (e, ref) => this.onPointKey(e, ref),
      dragStart: (ref) => {
        this.dragging = true;
        this.hover = null;
        this.store.checkpoint();
        this.select(ref);
      },
      dragTo: (ref, sx, sy) => {
        const [x, y] = toWorld(stage.view, sx, sy);
        const res = 0.5 / stage.view.k;
        const moved = movePoint(this.store.get().shapes, ref, [roundTo(x, res), roundTo(y, res)]);
        this.actions.setShapes(moved, { record: false });
      },
      dragEnd: () => {
        this.dragging = false;
        this.store.dropCheckpointIfUnchanged();
        this.schedule();
      },
    };
    const handlesKey = handlesKeyOf(this.host, s.lock);
    if (s.shapes !== this.handlesDrawn.shapes || handlesKey !== this.handlesDrawn.key) {
      this.handles.draw(s, this.host);
      this.handlesDrawn = { shapes: s.shapes, key: handlesKey };
    }
    renderStencil(stage.gStencil, this.readout, s, this.hover, st, stage.view);
    showFig3(stage.gFig3.node() as SVGGElement, s, stage.view);
    showStory(stage.gStory.node() as SVGGElement, s, this.levelData, stage.view);
  }

  private updateControls(s: AppState): void {
    updateToolbar(this.bar, s, historyOutlook(this.store, '2d'), this.pendingNewShape);
    this.story.update(s);
    this.stage.el.classList.toggle('locked', s.lock.includes('edit'));
    // While the worker makes the new levels, the previous ones stay on screen.
    const pending = this.refiner.pending;
    const canvas = this.stage.canvas;
    setProp(this.refining, 'hidden', !pending);
    setAttr(canvas, 'data-refining', String(pending));
    setAttr(canvas, 'data-pictures', String(this.refiner.pictures));
    setAttr(canvas, 'data-worker-jobs', String(this.refiner.workerJobs));
  }
}
