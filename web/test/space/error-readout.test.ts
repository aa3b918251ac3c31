// The accuracy readout's wording (the DOM tables are checked in tests/e2e/space.spec.ts).
import { describe, expect, it } from 'vitest';
import { formatDistance, ON_CURVE_FRACTION, onCurve } from '../../src/space/error-readout';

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
