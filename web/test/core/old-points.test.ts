// Which refined points are old, checked against the core's own refinement: a point is old when it
// is, to the last bit, a point of the level before (the polygon is generic, and the masks' ends
// extrapolate by lines at least, so no new point lands on an old one by chance).

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync, UserMask } from '../../../core-rs/pkg/asub.js';
import { isInterpolatory, isOldPoint, oldPointResidue } from '../../src/core/old-points';
import { drawnOldPoints } from '../../src/core/schemes';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

const POLYGON = new Float64Array([0, 0, 3.1, 0.2, 3.3, 3.7, -0.4, 2.9, 1.3, 5.2, 7.1, 2.3]);
const DLG = ['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16'];
const CHAIKIN = ['1/4', '3/4', '3/4', '1/4'];
/** Interpolatory, not centred: p_{-3}..p_1, so that open polylines shift their old points. */
const SKEWED = ['1/8', '0', '3/4', '1', '1/8'];
const TERNARY_HAT = ['1/3', '2/3', '1', '2/3', '1/3'];

/** Indices of level `level` that are points of level `level - 1`, as the core refines them. */
function keptIndices(m: UserMask, level: number, closed: boolean): number[] {
  const before = m.refine(POLYGON, 2, level - 1, closed);
  const after = m.refine(POLYGON, 2, level, closed);
  const seen = new Set<string>();
  for (let i = 0; i < before.length; i += 2) seen.add(`${before[i]},${before[i + 1]}`);
  const kept: number[] = [];
  for (let i = 0; i < after.length >> 1; i++) if (seen.has(`${after[2 * i]},${after[2 * i + 1]}`)) kept.push(i);
  return kept;
}

describe('interpolatory masks, exactly', () => {
  it('p_{a i} = δ_{i0} in the mask’s own indexing', () => {
    expect(isInterpolatory({ arity: 2, first: -3, coefficients: DLG })).toBe(true);
    expect(isInterpolatory({ arity: 2, first: -1, coefficients: CHAIKIN })).toBe(false);
    expect(isInterpolatory({ arity: 3, first: -2, coefficients: TERNARY_HAT })).toBe(true);
    // The same hat one place over keeps no point at index 0.
    expect(isInterpolatory({ arity: 3, first: -1, coefficients: TERNARY_HAT })).toBe(false);
    // p_0 outside the support.
    expect(isInterpolatory({ arity: 2, first: 1, coefficients: ['1', '1'] })).toBe(false);
  });

  it('reads the exact texts: a value next to 0 or 1 is not either', () => {
    const near = (p0: string, p2: string) => ({ arity: 2, first: -3, coefficients: ['-1/16', p2, '9/16', p0] });
    expect(isInterpolatory(near('1', '0'))).toBe(true);
    expect(isInterpolatory(near('2/2', '0/7'))).toBe(true);
    expect(isInterpolatory(near('99999999999999999999/100000000000000000000', '0'))).toBe(false);
    expect(isInterpolatory(near('1', '1/100000000000000000000'))).toBe(false);
    expect(isInterpolatory(near('1', 'x'))).toBe(false);
  });
});

describe('the old points of a level are where the core puts them', () => {
  const cases: [string, number, string[], number][] = [
    ['DLG', 2, DLG, -3],
    ['skewed', 2, SKEWED, -3],
    ['ternary hat', 3, TERNARY_HAT, -2],
  ];
  for (const [name, arity, coefficients, first] of cases) {
    for (const closed of [true, false]) {
      it(`${name}, ${closed ? 'closed' : 'open'}, levels 1 to 3`, () => {
        const m = new UserMask(arity, coefficients, first);
        // A level a pass: an old point is then 1 · itself + 0 · the others, the same bits.
        m.setCompositeLevels(false);
        try {
          for (let level = 1; level <= 3; level++) {
            const residue = oldPointResidue({ arity, first, coefficients }, level, closed);
            const n = m.refine(POLYGON, 2, level, closed).length >> 1;
            const predicted = [...Array(n).keys()].filter((i) => isOldPoint(i, arity, residue));
            expect(predicted, `level ${level}`).toEqual(keptIndices(m, level, closed));
          }
        } finally {
          m.free();
        }
      });
    }
  }

  it('a mask centred at a half-integer shifts its open old points from level to level', () => {
    // p_{-3}..p_0: the window starts at ceil(s_L) = -1, -4, -10 for L = 1, 2, 3.
    const hat = { arity: 2, first: -3, coefficients: ['1/2', '0', '1/2', '1'] };
    expect([1, 2, 3].map((l) => oldPointResidue(hat, l, false))).toEqual([1, 0, 0]);
    const m = new UserMask(2, hat.coefficients, hat.first);
    m.setCompositeLevels(false);
    try {
      for (let level = 1; level <= 3; level++) {
        const kept = new Set(keptIndices(m, level, false));
        const n = m.refine(POLYGON, 2, level, false).length >> 1;
        const residue = oldPointResidue(hat, level, false);
        // Its linear phantom ends make a few new points land on old ones: every old one is kept.
        for (let i = 0; i < n; i++) if (isOldPoint(i, 2, residue)) expect(kept.has(i), `${level}: ${i}`).toBe(true);
      }
    } finally {
      m.free();
    }
  });

  it('Chaikin’s mask keeps none: no residue, and the core agrees', () => {
    expect(oldPointResidue({ arity: 2, first: -1, coefficients: CHAIKIN }, 1, true)).toBeNull();
    const m = new UserMask(2, CHAIKIN, undefined);
    try {
      expect(keptIndices(m, 1, true)).toEqual([]);
    } finally {
      m.free();
    }
  });

  it('the drawn scheme: the family is 0, a typed mask is read from the core (snapped, trimmed)', () => {
    expect(drawnOldPoints(null, 2, false)).toBe(0);
    const mask = (coefficients: string[], first: number | null, value: string | null = null) => ({
      arity: 2,
      coefficients,
      first,
      value,
    });
    expect(drawnOldPoints(mask(['0.25', '0.75', '0.75', '0.25'], null), 2, true)).toBeNull();
    // Trailing zeros trimmed: the core's first and last index are those of the skewed mask.
    expect(drawnOldPoints(mask([...SKEWED, '0', '0'], -3), 1, false)).toBe(1);
    // The tension mask is interpolatory at every value of w.
    const tension = ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'];
    expect(drawnOldPoints(mask(tension, null, '1/16'), 3, false)).toBe(0);
    // A mask the core refuses draws nothing: no old points.
    expect(drawnOldPoints(mask(['1', '1', '1'], null), 1, true)).toBeNull();
  });
});
