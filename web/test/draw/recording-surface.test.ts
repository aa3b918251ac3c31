import { describe, expect, it } from 'vitest';
import { drawScene, type Scene } from '../../src/draw/plane';
import { recordingSurface } from '../../src/draw/recording-surface';
import { svgStringSurface } from '../../src/draw/svg-surface';

/** Two closed polygons at levels 0..2 and a comparison curve: paths of every kind, and the marks' group. */
function scene(): Scene {
  const ring = (n: number, r: number, cx: number) =>
    Float64Array.from({ length: 2 * n }, (_, i) =>
      i % 2 === 0 ? cx + r * Math.cos((Math.PI * i) / n) : r * Math.sin((Math.PI * (i - 1)) / n),
    );
  const shapes = [0, 3].map((cx) => [ring(4, 1, cx), ring(12, 1, cx), ring(36, 1, cx)]);
  return {
    width: 400,
    height: 300,
    view: { k: 50, x: 60, y: 150 },
    closed: true,
    arity: 3,
    levels: 2,
    hide: { poly: false, marks: false, levels: [] },
    shapes,
    compare: [ring(36, 1.1, 0)],
    catmullRom: [
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
    ],
  };
}

describe('recordingSurface', () => {
  it('makes again, on another surface, exactly the drawing made on it', () => {
    const direct = svgStringSurface();
    drawScene(direct, scene());
    const recorded = recordingSurface(direct.minStep);
    drawScene(recorded.surface, scene());
    const replayed = svgStringSurface();
    for (const call of recorded.calls) call(replayed);
    expect(direct.markup()).toContain('<g class="marks"');
    expect(replayed.markup()).toBe(direct.markup());
  });

  it('keeps a group as one call, and draws nothing itself', () => {
    const recorded = recordingSurface(0.5);
    recorded.surface.group({ class: 'g' }, () => {
      recorded.surface.circle(1, 2, 3, { fill: '#000' });
      recorded.surface.text(0, 0, 'x', { fill: '#000', size: 10, family: 'serif', italic: false });
    });
    recorded.surface.path({ stroke: '#000' }, (p) => p.rect(0, 0, 1, 1));
    expect(recorded.calls).toHaveLength(2);
    const target = svgStringSurface();
    for (const call of recorded.calls) call(target);
    expect(target.markup()).toMatch(/^<g class="g"><circle[^>]*\/><text[^>]*>x<\/text><\/g><path /);
  });

  it('has the minimum step of the surface the calls are meant for', () => {
    expect(recordingSurface(0.5).surface.minStep).toBe(0.5);
    expect(recordingSurface(0).surface.minStep).toBe(0);
  });
});
