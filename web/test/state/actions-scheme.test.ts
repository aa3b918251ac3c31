// Actions.setScheme's refusals say what stays drawn: the family's scheme, or the mask drawn instead.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { Actions } from '../../src/state/actions';
import { DEFAULT_STATE } from '../../src/state/state';
import { Store } from '../../src/state/store';

const root = fileURLToPath(new URL('../../../', import.meta.url));
beforeAll(() => {
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

const TENSION = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };

describe('a scheme the family has not', () => {
  it('names the family scheme the picture still shows', () => {
    const store = new Store({ ...DEFAULT_STATE, points: 4, arity: 4 }, () => 0);
    const why = new Actions(store).setScheme(3, 4);
    expect(why).toMatch(/^No such scheme: .*\. The picture still shows the 4-point scheme with a = 4\.$/);
    expect(store.get().points).toBe(4);
  });
  it('with a mask drawn, says the views draw the mask, not that the picture shows the family', () => {
    const store = new Store({
      ...DEFAULT_STATE,
      points: 4,
      arity: 4,
      userMask: TENSION,
      paramValue: '1/16',
      source: 'mask',
    });
    const why = new Actions(store).setScheme(3, 4);
    expect(why).toContain(
      'The family stays the 4-point scheme with a = 4; every view draws your mask (a = 2, w = 1/16).',
    );
    expect(why).not.toContain('The picture still shows');
  });
});

describe("a scheme the 2D picture's level cannot take", () => {
  // DEFAULT_STATE's polygons at level 4: a = 101 makes over 2e9 points, a = 31 about 18e6.
  const at = (over: Partial<typeof DEFAULT_STATE> = {}) => new Store({ ...DEFAULT_STATE, ...over }, () => 0);
  const count = (s: typeof DEFAULT_STATE, arity: number, level: number) =>
    s.shapes.reduce((n, shape) => n + shape.length * arity ** level, 0);

  it('is refused where the level is shown, and nothing changes', () => {
    const store = at();
    const before = store.get();
    const change = new Actions(store).changeScheme(before.points, 101, false);
    expect(change.refusal).toMatch(/^Level 4 would make .* points, over the budget/);
    expect(change.lowered).toBeNull();
    expect(store.get()).toBe(before);
  });
  it('elsewhere lowers the level to the highest that fits, in one undo step', () => {
    const store = at();
    const before = store.get();
    const change = new Actions(store).changeScheme(before.points, 101, true);
    expect(change).toEqual({ refusal: null, lowered: { from: 4, to: 2 } });
    expect(store.get()).toMatchObject({ arity: 101, levels: 2 });
    expect(count(store.get(), 101, 2)).toBeLessThanOrEqual(10_000_000);
    expect(count(store.get(), 101, 3)).toBeGreaterThan(10_000_000);
    store.undo();
    expect(store.get()).toMatchObject({ arity: before.arity, levels: 4 });
  });
  it('keeps a locked level, and refuses', () => {
    const store = at({ lock: ['levels'] });
    const change = new Actions(store).changeScheme(3, 101, true);
    expect(change.refusal).toMatch(/^Level 4 would make/);
    expect(store.get().arity).toBe(DEFAULT_STATE.arity);
  });
  it('counts the family with a typed mask drawn: drawing the family again would draw it', () => {
    const store = at({ userMask: TENSION, paramValue: '1/16', source: 'mask' });
    const actions = new Actions(store);
    expect(actions.changeScheme(3, 101, false).refusal).toMatch(/^Level 4 would make/);
    expect(actions.changeScheme(3, 101, true)).toEqual({ refusal: null, lowered: { from: 4, to: 2 } });
  });
  it('does not clear a drawn mask into a family over the budget', () => {
    // The default's 20 points at level 12: 81,920 with the mask (a = 2), 10,628,820 with the family (a = 3).
    const store = at({ userMask: TENSION, paramValue: '1/16', source: 'mask', levels: 12 });
    const before = store.get();
    expect(new Actions(store).setMask(null, null)).toMatch(
      /^Clearing the mask draws the 3-point scheme with a = 3 again: /,
    );
    expect(store.get()).toBe(before);
  });
});
