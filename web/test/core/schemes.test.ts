// The cache's scheme made in steps (prepareScheme), with the real wasm core: the core makes
// a scheme's mask and drawing rules at their first use, and what it answers does not depend on
// which part was asked for first.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it, vi } from 'vitest';
import { initSync, Scheme } from '../../../core-rs/pkg/asub.js';
import { prepareScheme, schemeOf } from '../../src/core/schemes';

beforeAll(() => {
  const root = fileURLToPath(new URL('../../../', import.meta.url));
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

const SQUARE = new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);

describe('a scheme made a part at a time', () => {
  it('prepareScheme makes the largest scheme in steps, a task each, each a slice of the work', async () => {
    let tasks = 0;
    await prepareScheme(12, 1000, async () => {
      tasks++;
    });
    // 1000 phases of the mask 200 a step, its 11,999 weights rounded 3,000 a step (the last with
    // the drawing rules): the 60 ms of one call in ten.
    expect(tasks).toBe(5 + 4);
    // The cache's object is the one made: 12 weights for each of the 1000 phases, less the zero at the end.
    const s = schemeOf(12, 1000);
    expect(s.coefficientCount()).toBe(12 * 1000 - 1);
    expect(s.outputCount(4, 1, true)).toBe(4000);
  });

  it('an invalid pair resolves at once: its readouts say why', async () => {
    const seen: string[] = [];
    await prepareScheme(3, 4, async () => {
      seen.push('task');
    });
    expect(seen).toEqual([]);
  });

  it('a small scheme takes two steps; a scheme asked for midway is whole', async () => {
    let tasks = 0;
    await prepareScheme(3, 3, async () => {
      tasks++;
    });
    expect(tasks).toBe(2); // the mask, then its rounding and the drawing rules
    const midway = new Scheme(12, 999);
    expect(midway.prepareStep()).toBe(false);
    expect(midway.prepareStep()).toBe(false);
    const whole = new Scheme(12, 999);
    expect(midway.coefficients()).toEqual(whole.coefficients());
    expect(Array.from(midway.refine(SQUARE, 2, 1, true))).toEqual(Array.from(whole.refine(SQUARE, 2, 1, true)));
    while (!midway.prepareStep());
    expect(midway.weights()).toEqual(whole.weights());
    midway.free();
    whole.free();
  });

  it("then refines a square at the view's level once, in a task of its own (at most 4,096 points)", async () => {
    const refine = vi.spyOn(Scheme.prototype, 'refine');
    try {
      const tasks: string[] = [];
      await prepareScheme(
        5,
        3,
        async () => {
          tasks.push(`task after ${refine.mock.calls.length} refinements`);
        },
        9,
      );
      // The mask, its rounding and drawing rules; then the square: 4 * 3^6 = 2,916 points (3^7: 8,748).
      expect(tasks).toEqual(['task after 0 refinements', 'task after 0 refinements', 'task after 0 refinements']);
      expect(refine.mock.calls).toHaveLength(1);
      const [coords, dim, levels, closed] = refine.mock.calls[0];
      expect([Array.from(coords), dim, levels, closed]).toEqual([[0, 0, 1, 0, 1, 1, 0, 1], 2, 6, true]);
      // Without levels, or where even two levels pass 4,096 points, nothing is refined.
      await prepareScheme(4, 2, async () => undefined);
      await prepareScheme(3, 101, async () => undefined, 4);
      expect(refine.mock.calls).toHaveLength(1);
    } finally {
      refine.mockRestore();
    }
  });

  it('the drawing calls before the mask give what they give after it (budget, refinement, mask)', () => {
    const drawingFirst = new Scheme(6, 5);
    drawingFirst.setBudget(1000);
    const early = drawingFirst.refine(SQUARE, 2, 2, true);
    const maskFirst = new Scheme(6, 5);
    const coefficients = maskFirst.coefficients();
    maskFirst.setBudget(1000);
    expect(Array.from(early)).toEqual(Array.from(maskFirst.refine(SQUARE, 2, 2, true)));
    expect(drawingFirst.coefficients()).toEqual(coefficients);
    expect(drawingFirst.support()).toEqual(maskFirst.support());
    expect(() => drawingFirst.refine(SQUARE, 2, 4, true)).toThrow(/budget|1000/);
    drawingFirst.free();
    maskFirst.free();
  });
});
