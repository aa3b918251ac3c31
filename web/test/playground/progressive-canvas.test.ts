import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import type { Surface } from '../../src/draw/surface';
import { ProgressiveCanvas } from '../../src/playground/progressive-canvas';

/** A 2D context that logs its paths' vertices and strokes, and a canvas with attributes. */
function fakeCanvas() {
  const log: string[] = [];
  const attrs = new Map<string, string>();
  const canvas = {
    getAttribute: (k: string) => attrs.get(k) ?? null,
    setAttribute: (k: string, v: string) => attrs.set(k, v),
  } as unknown as HTMLCanvasElement;
  const ctx = {
    beginPath: () => undefined,
    moveTo: (x: number) => log.push(`M${x}`),
    lineTo: (x: number) => log.push(`L${x}`),
    closePath: () => log.push('Z'),
    stroke: () => log.push('stroke'),
    fill: () => log.push('fill'),
    setLineDash: () => undefined,
  } as unknown as CanvasRenderingContext2D;
  return { canvas, ctx, log, drawing: () => attrs.get('data-drawing') };
}

/** `paths` polylines of `segments` segments each, path i at x = i. */
const picture =
  (paths: number, segments: number) =>
  (s: Surface): void => {
    for (let i = 0; i < paths; i++)
      s.path({ stroke: '#000', width: 1 }, (p) => {
        p.moveTo(i, 0);
        for (let k = 0; k < segments; k++) p.lineTo(i, k);
      });
  };

let frames: (() => void)[] = [];
beforeEach(() => {
  frames = [];
  globalThis.requestAnimationFrame = ((cb: () => void) => frames.push(cb)) as typeof requestAnimationFrame;
  globalThis.cancelAnimationFrame = ((id: number) => {
    frames[id - 1] = () => undefined;
  }) as typeof cancelAnimationFrame;
});
afterEach(() => {
  Reflect.deleteProperty(globalThis, 'requestAnimationFrame');
  Reflect.deleteProperty(globalThis, 'cancelAnimationFrame');
});

/** Runs the frame callbacks waiting now; returns how many there were. */
function nextFrame(): number {
  const now = frames.splice(0);
  for (const f of now) f();
  return now.length;
}

describe('ProgressiveCanvas', () => {
  it('draws a small picture at once, in one frame', () => {
    const { canvas, ctx, log, drawing } = fakeCanvas();
    new ProgressiveCanvas(canvas, 100).draw(ctx, picture(3, 10));
    expect(log.filter((e) => e === 'stroke')).toHaveLength(3);
    expect(drawing()).toBe('complete');
    expect(nextFrame()).toBe(0);
  });

  it("stops for the frame once its segments are drawn, and draws the rest in the next frames' callbacks", () => {
    const { canvas, ctx, log, drawing } = fakeCanvas();
    new ProgressiveCanvas(canvas, 100).draw(ctx, picture(10, 40));
    // 40 + 40 + 40 >= 100: three paths a frame, whole.
    const strokes = () => log.filter((e) => e === 'stroke').length;
    expect(strokes()).toBe(3);
    expect(drawing()).toBe('partial');
    expect(nextFrame()).toBe(1);
    expect(strokes()).toBe(6);
    nextFrame();
    nextFrame();
    expect(strokes()).toBe(10);
    expect(drawing()).toBe('complete');
    expect(nextFrame()).toBe(0);
    // In order, as if drawn at once.
    const direct = fakeCanvas();
    new ProgressiveCanvas(direct.canvas, Number.POSITIVE_INFINITY).draw(direct.ctx, picture(10, 40));
    expect(log).toEqual(direct.log);
  });

  it('makes at least one call a frame, however large', () => {
    const { canvas, ctx, log } = fakeCanvas();
    new ProgressiveCanvas(canvas, 5).draw(ctx, picture(2, 1000));
    expect(log.filter((e) => e === 'stroke')).toHaveLength(1);
    nextFrame();
    expect(log.filter((e) => e === 'stroke')).toHaveLength(2);
  });

  it('drops the rest of a picture when a new one is drawn, or when cancelled', () => {
    const { canvas, ctx, log, drawing } = fakeCanvas();
    const frames = new ProgressiveCanvas(canvas, 100);
    frames.draw(ctx, picture(10, 40));
    frames.draw(ctx, picture(1, 5));
    expect(drawing()).toBe('complete');
    nextFrame();
    expect(log.filter((e) => e === 'stroke')).toHaveLength(4);
    frames.draw(ctx, picture(10, 40));
    frames.cancel();
    expect(drawing()).toBe('complete');
    nextFrame();
    expect(log.filter((e) => e === 'stroke')).toHaveLength(7);
  });
});
