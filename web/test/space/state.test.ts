import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decodeSpaceParams, encodeSpaceParams } from '../../src/space/space-url';
import { DEFAULT_SPACE_STATE, presetState, type SpaceViewState, sanitizeState } from '../../src/space/state';

/** URL values are decimals people read: no -0, no denormals (yaw is wrapped with % 360). */
const tidy = (x: number): number => (Math.abs(x) < 1e-6 ? 0 : x);

const stateArb: fc.Arbitrary<SpaceViewState> = fc
  .record({
    curve: fc.constantFrom<'viviani' | 'baseball'>('viviani', 'baseball'),
    samples: fc.integer({ min: 3, max: 40 }),
    phase: fc.double({ min: -360, max: 360, noNaN: true }).map((x) => Number(x.toPrecision(8))),
    r: fc.double({ min: 0.1, max: 10, noNaN: true }).map((x) => Number(x.toPrecision(8))),
    b: fc.double({ min: -1, max: 1, noNaN: true }).map((x) => Number(x.toPrecision(8))),
    points: fc.constantFrom(3, 4, 5, 6),
    arity: fc.constantFrom(2, 3, 5),
    levels: fc
      .uniqueArray(fc.integer({ min: 1, max: 3 }), { minLength: 1, maxLength: 3 })
      .map((l) => [...l].sort((x, y) => x - y)),
    yaw: fc.double({ min: -179, max: 180, noNaN: true }).map((x) => Number(x.toPrecision(8))),
    pitch: fc.double({ min: -90, max: 90, noNaN: true }).map((x) => Number(x.toPrecision(8))),
    zoom: fc.double({ min: 0.2, max: 20, noNaN: true }).map((x) => Number(x.toPrecision(8))),
    projection: fc.constantFrom<'ortho' | 'persp'>('ortho', 'persp'),
    context: fc.boolean(),
    exact: fc.boolean(),
    controlPoints: fc.constant(null),
  })
  .map((s) => ({ ...s, phase: tidy(s.phase), yaw: tidy(s.yaw), pitch: tidy(s.pitch), b: tidy(s.b) }));

describe('the 3D view state in the URL', () => {
  it('round-trips any valid state', () => {
    fc.assert(
      fc.property(stateArb, fc.boolean(), (state, edited) => {
        const s = edited
          ? {
              ...state,
              controlPoints: Array.from({ length: 3 * state.samples }, (_, i) =>
                Number((Math.sin(i) * 2).toPrecision(8)),
              ),
            }
          : state;
        const { state: back, problems } = decodeSpaceParams(encodeSpaceParams(s));
        expect(problems).toEqual([]);
        expect(back).toEqual(s);
      }),
    );
  });

  it('fills a preset from the curve alone', () => {
    expect(decodeSpaceParams(new URLSearchParams('curve=baseball')).state).toEqual(presetState('baseball'));
    expect(decodeSpaceParams(new URLSearchParams('')).state).toEqual(DEFAULT_SPACE_STATE);
  });

  it('ignores hostile values, says so, and keeps the rest', () => {
    const { state, problems } = decodeSpaceParams(
      new URLSearchParams('curve=baseball&n=abc&yaw=1e400&pitch=45&L=0,9&zoom=-1&proj=x&cp=1,2&ctx=yes&a=0'),
    );
    expect(state).toEqual({ ...presetState('baseball'), pitch: 45 });
    expect(problems.length).toBeGreaterThanOrEqual(7);
  });

  it('leaves other parameters alone', () => {
    const params = encodeSpaceParams(DEFAULT_SPACE_STATE, new URLSearchParams('view=3d&hide=poly'));
    expect(params.get('view')).toBe('3d');
    expect(params.get('hide')).toBe('poly');
  });

  it('drops levels that would refine past the point budget', () => {
    // 200 * 9^7 is about 10^9 points; levels 1 and 2 make 1,800 and 16,200.
    const { state, problems } = sanitizeState({ ...DEFAULT_SPACE_STATE, samples: 200, arity: 9, levels: [1, 2, 7] });
    expect(state.levels).toEqual([1, 2]);
    expect(problems[0]).toMatch(/more than/);
  });

  it("counts a drawn mask's points with the mask's arity, not the family's", () => {
    // 8 * 10^7 = 80M points with the a = 10 mask, where the family's a = 3 would make 17,496.
    const hat = { arity: 10, coefficients: ['1'], first: 0, value: null };
    const candidate = { ...DEFAULT_SPACE_STATE, samples: 8, arity: 3, levels: [1, 2, 7], mask: hat };
    const { state, problems } = sanitizeState(candidate);
    expect(state.levels).toEqual([1, 2]);
    expect(problems[0]).toContain('8 points refined 7 times with a = 10 is more than 10,000,000 points');
    expect(sanitizeState({ ...candidate, mask: null }).state.levels).toEqual([1, 2, 7]);
  });
});
