// The design actions: each refusal leaves the state (the picture) and the undo history as they were.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { encode, parse } from '../../src/app/url-state';
import { loadMask, setParamRange, setParamValue, setSource } from '../../src/design/design-actions';
import { shownRange } from '../../src/design/parameter-range';
import { Actions } from '../../src/state/actions';
import { pinLocked } from '../../src/state/locks';
import { type AppState, DEFAULT_STATE } from '../../src/state/state';
import { Store } from '../../src/state/store';

const root = fileURLToPath(new URL('../../../', import.meta.url));
beforeAll(() => {
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

const CHAIKIN = { arity: 2, coefficients: ['1/4', '3/4', '3/4', '1/4'], first: -1 };
const SQUARE = [
  [
    [0, 0],
    [3, 0],
    [3, 3],
    [0, 3],
  ],
] as AppState['shapes'];

function setup(patch: Partial<AppState> = {}): { store: Store; actions: Actions } {
  const store = new Store({ ...DEFAULT_STATE, shapes: SQUARE, closed: true, levels: 3, ...patch }, () => 0);
  store.setGuard(pinLocked);
  return { store, actions: new Actions(store) };
}

describe('drawing the mask', () => {
  it('draws the editor mask and is undone as one step', () => {
    const { store, actions } = setup({ userMask: CHAIKIN });
    expect(setSource(actions, 'mask')).toBeNull();
    expect(store.get().source).toBe('mask');
    expect(actions.undo()).toBe(true);
    expect(store.get().source).toBe('family');
  });
  it('refuses without a mask, with an invalid one, or over the point budget, changing nothing', () => {
    const none = setup();
    expect(setSource(none.actions, 'mask')).toMatch(/Type a mask/);
    expect(none.store.get().source).toBe('family');
    const invalid = setup({ userMask: { arity: 2, coefficients: ['1', '1', '1'], first: null } });
    expect(setSource(invalid.actions, 'mask')).toMatch(/cannot be drawn: .*sum/);
    const wide = setup({ userMask: { arity: 1000, coefficients: Array(1000).fill('1'), first: 0 }, levels: 3 });
    const before = wide.store.get();
    expect(setSource(wide.actions, 'mask')).toMatch(/over the budget/);
    expect(wide.store.get()).toBe(before);
    expect(wide.actions.undo()).toBe(false);
  });
  it('does not draw the family again at a level only the mask fits', () => {
    // The square at level 20: 4,194,304 points with Chaikin (a = 2), 13,947,137,604 with a = 3.
    const { store, actions } = setup({ userMask: CHAIKIN, source: 'mask', levels: 20 });
    const before = store.get();
    expect(setSource(actions, 'family')).toMatch(
      /^The 3-point scheme with a = 3: Level 20 would make .* over the budget/,
    );
    expect(store.get()).toBe(before);
  });
  it('is pinned by lock=mask', () => {
    const { store, actions } = setup({ userMask: CHAIKIN, lock: ['mask'] });
    setSource(actions, 'mask');
    expect(store.get().source).toBe('family');
  });
});

describe('the parameter value', () => {
  it('refuses text that is not a value, or a value without a mask, changing nothing', () => {
    const { store, actions } = setup({ userMask: CHAIKIN });
    const before = store.get();
    expect(setParamValue(actions, '1/0')).toMatch(/divides by zero/);
    expect(setParamValue(actions, 'w')).toMatch(/character 1/);
    expect(setParamValue(actions, '1'.repeat(200))).toMatch(/longer than/);
    expect(store.get()).toBe(before);
    expect(setParamValue(setup().actions, '1/2')).toMatch(/no mask/);
  });

  it('refuses a value at which the core would not refine the drawn picture: the picture and undo stay', () => {
    const tension = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
    const { store, actions } = setup({ userMask: tension, paramValue: '1/16', source: 'mask' });
    const before = store.get();
    for (const value of ['1e308', '1e400', '1e300']) {
      const why = setParamValue(actions, value);
      expect(why).toContain(`At w = ${value} the mask's weights are too large to refine this picture 3 levels`);
      expect(why).toContain('overflow');
      expect(why).toContain('It stays 1/16.');
    }
    expect(store.get()).toBe(before);
    expect(actions.undo()).toBe(false);
    // A value that fits is taken as before.
    expect(setParamValue(actions, '1/8')).toBeNull();
    expect(store.get().paramValue).toBe('1/8');
  });

  it('in the 3D view, refuses a value at which the 3D curve would overflow, though the 2D picture fits', () => {
    // DLG's tension mask: each level can grow the points by about 4w, so w = 1e60 overflows
    // after 6 levels of the unit-radius curve but not after the 2D picture's 3 levels of its square.
    const tension = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
    const drawn = { userMask: tension, paramValue: '1/16', source: 'mask', view: '3d' } as const;
    const { store, actions } = setup({ ...drawn, levels3d: [1, 2, 7] });
    const before = store.get();
    const why = setParamValue(actions, '1e60');
    expect(why).toContain("At w = 1e60 the mask's weights are too large to refine the 3D curve 7 levels");
    expect(why).toContain('It stays 1/16.');
    expect(store.get()).toBe(before);
    // Edited control points count with their own largest coordinate: near 1e-200 the curve has room.
    const tiny = Array.from({ length: 24 }, (_, i) => (i % 5) * 1e-200);
    const small = setup({ ...drawn, levels3d: [7], controlPoints3d: tiny });
    expect(setParamValue(small.actions, '1e60')).toBeNull();
    // With the 3D curve at the levels the 2D picture has, the value is taken.
    const low = setup({ ...drawn, levels3d: [1, 2] });
    expect(setParamValue(low.actions, '1e60')).toBeNull();
    expect(low.store.get().paramValue).toBe('1e60');
    // In the 2D view the curve nobody looks at holds nothing back (the 3D view says why, if opened).
    const plane = setup({ ...drawn, view: '2d', levels3d: [1, 2, 7] });
    expect(setParamValue(plane.actions, '1e60')).toBeNull();
  });

  it('takes a value the drawn picture cannot refine while the family is drawn (only the editor uses it)', () => {
    const tension = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
    const { store, actions } = setup({ userMask: tension, paramValue: '1/16' });
    expect(setParamValue(actions, '1e308')).toBeNull();
    expect(store.get().paramValue).toBe('1e308');
    // ...and drawing it then is refused, saying why.
    expect(setSource(actions, 'mask')).toMatch(/^At w = 1e308 the mask's weights are too large/);
    expect(store.get().source).toBe('family');
  });
});

describe('the parameter range', () => {
  const tension = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
  // A parametric mask that is not in the library: its default range holds its value.
  const own = { arity: 2, coefficients: ['-t', '0', '1/2+t', '1', '1/2+t', '0', '-t'], first: -3 };

  it('is the library scheme’s by default, and a range set is an edit that the link carries', () => {
    const { store, actions } = setup({ userMask: tension, paramValue: '1/16' });
    expect(shownRange(store.get())).toEqual({ lo: '-1/16', hi: '1/4' });
    expect(setParamRange(actions, { lo: ' 0 ', hi: '+1/8' })).toBeNull();
    expect(store.get().paramRange).toEqual({ lo: '0', hi: '1/8' });
    expect(shownRange(store.get())).toEqual({ lo: '0', hi: '1/8' });
    const back = parse(encode(store.get()));
    expect(encode(store.get())).toContain('pr=0,1/8');
    expect(back.ignored).toEqual([]);
    expect(back.state.paramRange).toEqual({ lo: '0', hi: '1/8' });
    expect(actions.undo()).toBe(true);
    expect(store.get().paramRange).toBeNull();
  });

  it('refuses what the link would refuse, changing nothing', () => {
    const { store, actions } = setup({ userMask: tension, paramValue: '1/16' });
    const before = store.get();
    expect(setParamRange(actions, { lo: '1/4', hi: '0' })).toMatch(/^Range not changed: 1\/4 is not below 0/);
    expect(setParamRange(actions, { lo: '1', hi: '1.0' })).toMatch(/1 is not below 1\.0/);
    expect(setParamRange(actions, { lo: 'x', hi: '1' })).toMatch(/its first end "x": character 1/);
    // readRational takes "2.5e3" as a denominator, the link's reader does not: refused alike.
    expect(setParamRange(actions, { lo: '0', hi: '1/2.5e3' })).toMatch(/its second end/);
    expect(setParamRange(setup({ userMask: CHAIKIN }).actions, { lo: '0', hi: '1' })).toMatch(/no parameter/);
    expect(store.get()).toBe(before);
  });

  it('keeps the range shown when a new value would move the default (no jump, and the link says it)', () => {
    const { store, actions } = setup({ userMask: own, paramValue: '5' });
    // The default for 5 holds it: [0, 10].
    expect(shownRange(store.get())).toEqual({ lo: '0', hi: '10' });
    expect(setParamValue(actions, '1/4')).toBeNull();
    expect(store.get().paramRange).toEqual({ lo: '0', hi: '10' });
    expect(parse(encode(store.get())).state.paramRange).toEqual({ lo: '0', hi: '10' });
    // A value whose default is the same pins nothing.
    const lib = setup({ userMask: tension, paramValue: '1/16' });
    expect(setParamValue(lib.actions, '1/8')).toBeNull();
    expect(lib.store.get().paramRange).toBeNull();
  });

  it('goes with a mask that has no parameter, and a library scheme brings its own', () => {
    const { store, actions } = setup({ userMask: tension, paramValue: '1/16', paramRange: { lo: '0', hi: '1' } });
    expect(actions.setMask(CHAIKIN, null)).toBeNull();
    expect(store.get().paramRange).toBeNull();
    const kept = setup({ userMask: tension, paramValue: '1/16', paramRange: { lo: '0', hi: '1' } });
    expect(kept.actions.setMask(own, '1/16')).toBeNull();
    expect(kept.store.get().paramRange).toEqual({ lo: '0', hi: '1' });
    expect(loadMask(kept.actions, tension, '1/16')).toBeNull();
    expect(kept.store.get().paramRange).toBeNull();
  });
});

describe('the parameter range under lock=mask', () => {
  it('is pinned with the mask and its value', () => {
    const tension = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
    const { store, actions } = setup({ userMask: tension, paramValue: '1/16', lock: ['mask'] });
    const before = store.get();
    setParamRange(actions, { lo: '0', hi: '1/8' });
    expect(store.get()).toBe(before);
  });
});
