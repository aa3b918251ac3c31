import { describe, expect, it } from 'vitest';
import { formatCoordinate, formatCount, shortenNumbers } from '../../src/ui/format';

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

describe('formatCoordinate', () => {
  it('keeps six significant digits and reads rounding residue as 0, relative to the size around it', () => {
    expect(formatCoordinate(1 / 3)).toBe('0.333333');
    expect(formatCoordinate(Math.sin(Math.PI))).toBe('0');
    expect(formatCoordinate(-2.58e-12)).toBe('-2.58e-12');
    // On a curve of radius 1000 the zeros of its samples round to about 1e-12 of 1000.
    expect(formatCoordinate(-2.58e-12, 1000)).toBe('0');
    expect(formatCoordinate(-2.58e-9, 1000)).toBe('-2.58e-9');
    expect(formatCoordinate(1000 * Math.cos(Math.PI / 2), 1000)).toBe('0');
  });
});

describe('shortenNumbers', () => {
  it('writes a long integer in e-notation, with an ellipsis when digits that are not zeros are left out', () => {
    expect(shortenNumbers(`sum to 1${'0'.repeat(400)}, not 2`)).toBe('sum to 1e400, not 2');
    expect(shortenNumbers(`3${'3'.repeat(399)}/7`)).toBe('3.33333333333…e399/7');
    expect(shortenNumbers('-12345678901234567')).toBe('-1.23456789012…e16');
    expect(shortenNumbers(`1${'0'.repeat(399)}1`)).toBe('1.00000000000…e400');
  });

  it('cuts a long decimal part after 12 significant digits', () => {
    expect(shortenNumbers(`0.${'3'.repeat(30)}`)).toBe('0.333333333333…');
    expect(shortenNumbers(`0.000${'0'.repeat(20)}5`)).toBe(`0.000${'0'.repeat(20)}5`);
    expect(shortenNumbers('1.50000000000000000')).toBe('1.5');
  });

  it('leaves numbers of 12 digits or fewer and the words alone', () => {
    const text = 'coefficient 3 ("1/2+*w"): 123456789012 and 3.000e0 after 3 levels';
    expect(shortenNumbers(text)).toBe(text);
  });
});
