import { describe, expect, it } from 'vitest';
import { formatCount } from '../../src/ui/format';

describe('formatCount', () => {
  it('writes an integer as en-US does, without the locale data', () => {
    const values = [0, -0, 1, 9, 10, 999, 1000, 1001, 12_345, 999_999, 1_000_000, 10_000_000, 2 ** 31, 2 ** 53];
    for (let x = 1; x < 1e20; x = x * 7 + 3) values.push(x, -x);
    for (const x of values) expect(formatCount(x), String(x)).toBe(x.toLocaleString('en-US'));
  });

  it('keeps three decimals of other numbers, and names the non-finite ones', () => {
    expect(formatCount(1234.5)).toBe('1,234.5');
    expect(formatCount(-0.25)).toBe('-0.25');
    expect(formatCount(1234.56789)).toBe('1,234.568');
    for (const x of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY])
      expect(formatCount(x)).toBe(x.toLocaleString('en-US'));
  });
});
