// The accuracy readout's wording (the DOM tables are checked in tests/e2e/space.spec.ts).
import { describe, expect, it } from 'vitest';
import { decades, formatDistance, ON_CURVE_FRACTION, onCurve, unmeasuredNote } from '../../src/space/error-readout';
import { ACCURACY_POINTS } from '../../src/space/state';
import { formatCount } from '../../src/ui/format';

describe('distances at rounding level read as on the curve', () => {
  it('level 0 of Viviani with 3 samples (1.85e-13 measured, r = 1) is on the curve', () => {
    expect(formatDistance(1.85e-13, 1)).toBe('0 (on the curve)');
    expect(formatDistance(1.85e-13)).toBe('0 (on the curve)'); // size 1 by default
  });

  it('the floor is relative to the curve: 1.85e-10 on a curve of radius 1000 is rounding too', () => {
    expect(formatDistance(1.85e-10, 1000)).toBe('0 (on the curve)');
    expect(onCurve(0.99 * ON_CURVE_FRACTION * 1000, 1000)).toBe(true);
    expect(onCurve(1.01 * ON_CURVE_FRACTION * 1000, 1000)).toBe(false);
  });

  it('a real distance on a small curve is not hidden by an absolute floor', () => {
    // r = 1e-6: a distance of 1e-14 is 1e-8 of the curve's size, far above rounding.
    expect(formatDistance(1e-14, 1e-6)).toBe('1.00e-14');
    expect(formatDistance(3.33e-1, 1)).toBe('3.33e-1');
  });
});

describe('shown levels beyond the readout are said, with its limit', () => {
  it('names each unmeasured level and the limit of ACCURACY_POINTS', () => {
    const note = unmeasuredNote([{ level: 6, pointCount: 250_000 }]);
    expect(note).toBe(`Levels over ${formatCount(ACCURACY_POINTS)} points are not measured: level 6 (250,000 points).`);
    expect(
      unmeasuredNote([
        { level: 6, pointCount: 250_000 },
        { level: 7, pointCount: 1_250_000 },
      ]),
    ).toMatch(/not measured: levels 6 \(250,000 points\), 7 \(1,250,000 points\)\.$/);
  });

  it('takes its limit from the constant, not from a string', () => {
    expect(unmeasuredNote([{ level: 3, pointCount: 1728 }], 1000)).toMatch(/^Levels over 1,000 points /);
  });

  it('says nothing when every shown level is measured', () => {
    expect(unmeasuredNote([])).toBeNull();
  });
});

describe('distances of a mask whose points leave the doubles', () => {
  it('read as what they are, not as Infinity or NaN', () => {
    expect(formatDistance(Infinity)).toBe('too large to measure');
    expect(formatDistance(Number.NaN)).toBe('not a number');
  });
  it('span hundreds of decades with a few grid lines (one per decade froze the tab at Infinity)', () => {
    const wide = decades([3e-2, 4e275]);
    expect([wide.lo, wide.hi]).toEqual([-2, 276]);
    expect(wide.lines.length).toBeLessThanOrEqual(9);
    expect(wide.lines[0]).toBe(-2);
    expect(wide.lines.every((e) => e >= wide.lo && e <= wide.hi)).toBe(true);
    // A narrow range keeps a line per decade, and a single power of ten is widened to a decade each side.
    expect(decades([2e-3, 5e-1]).lines).toEqual([-3, -2, -1, 0]);
    expect(decades([1e-3])).toEqual({ lo: -4, hi: -2, lines: [-4, -3, -2] });
  });
});
