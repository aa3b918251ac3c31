// Fitting the 2D view to what it draws: the box must be one a link can hold.
import { describe, expect, it } from 'vitest';
import { fitBox } from '../../src/draw/fit';
import { viewBoxProblem } from '../../src/state/state';

describe('fitBox', () => {
  it('pads a box by 12% of its larger side and rounds to a thousandth of it', () => {
    expect(fitBox([0, 0, 10, 5])).toEqual([-1.2, -1.2, 11.2, 6.2]);
  });

  it('keeps a curve a scheme blew up to 1e300 within the box a link can hold', () => {
    // The tension scheme at w = 1e300: level 1 reaches 4e300 while the control points stay near 0.
    for (const bounds of [
      [-7.4e300, -7.4e300, 7.4e300, 7.4e300],
      [-3, -3, 4e300, 3],
      [2e13, 2e13, 3e13, 3e13],
    ] as const) {
      const box = fitBox(bounds);
      expect(viewBoxProblem(box)).toBeNull();
    }
  });
});
