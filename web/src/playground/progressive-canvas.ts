// A heavy picture drawn on the stage's canvas over several display frames. Without a GPU, Chromium
// rasterises a canvas's strokes when the frame is committed, in the main thread's task, at about a
// microsecond a segment for the levels' 1.2-2 px lines: the 64 polygons of 31 points at level 5
// (32,000-73,000 segments after the worker's reduction, with the view) took 33-57 ms a frame, on
// top of the frame's own script. So a picture's drawing calls stop for the frame once
// SEGMENTS_PER_FRAME segments are drawn, and the others follow, in order and on the same bitmap,
// in the next frames' callbacks. A new drawing replaces the rest of an old one. Smaller pictures
// (most) are drawn in one frame. The levels drawn are the page's own arrays (copies from the core
// or the worker), so a call made a frame later draws what it would have drawn at once.

import { canvasSurface } from '../draw/canvas-surface';
import { recordingSurface } from '../draw/recording-surface';
import type { PathSink, Surface } from '../draw/surface';
import { setAttr } from '../ui/dom';

/** Segments (lines and curves) a frame draws before the rest of a picture waits for the next frame. */
export const SEGMENTS_PER_FRAME = 10_000;

/** `surface`, counting the segments traced through it into `count.segments`. */
function counting(surface: Surface, count: { segments: number }): Surface {
  const sinkOf = (p: PathSink): PathSink => ({
    moveTo: (x, y) => p.moveTo(x, y),
    lineTo(x, y) {
      count.segments++;
      p.lineTo(x, y);
    },
    bezierCurveTo(x1, y1, x2, y2, x, y) {
      count.segments++;
      p.bezierCurveTo(x1, y1, x2, y2, x, y);
    },
    closePath() {
      count.segments++;
      p.closePath();
    },
    arc(x, y, r, a0, a1) {
      count.segments++;
      p.arc(x, y, r, a0, a1);
    },
    rect(x, y, w, h) {
      count.segments++;
      p.rect(x, y, w, h);
    },
  });
  return { ...surface, path: (paint, trace, tag) => surface.path(paint, (p) => trace(sinkOf(p)), tag) };
}

export class ProgressiveCanvas {
  private frame = 0;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly segmentsPerFrame = SEGMENTS_PER_FRAME,
  ) {}

  /**
   * Draws `picture` on the canvas's context (already cleared and transformed): its drawing calls
   * are recorded, and as many as fit in the frame's segments are made now (at least one), the others
   * in the next frames. `data-drawing` says "partial" until the last call is made, then "complete".
   */
  draw(ctx: CanvasRenderingContext2D, picture: (surface: Surface) => void): void {
    this.cancel();
    const recorded = recordingSurface(canvasSurface(ctx).minStep);
    picture(recorded.surface);
    const calls = recorded.calls;
    let next = 0;
    const step = (): void => {
      this.frame = 0;
      const count = { segments: 0 };
      const target = counting(canvasSurface(ctx), count);
      do {
        calls[next++](target);
      } while (next < calls.length && count.segments < this.segmentsPerFrame);
      const done = next >= calls.length;
      setAttr(this.canvas, 'data-drawing', done ? 'complete' : 'partial');
      if (!done) this.frame = requestAnimationFrame(step);
    };
    if (calls.length === 0) setAttr(this.canvas, 'data-drawing', 'complete');
    else step();
  }

  /** Drops the calls still waiting (the canvas is about to be drawn some other way). */
  cancel(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
    setAttr(this.canvas, 'data-drawing', 'complete');
  }
}
