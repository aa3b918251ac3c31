// A link's whole numbers: a value out of range is refused as out of range however it is written.
import { describe, expect, it } from 'vitest';
import { intIn } from '../../src/state/url-values';

describe('intIn', () => {
  it('reads whole numbers in range, also written as decimals', () => {
    expect(intIn('3', 2, 1001)).toEqual({ ok: true, value: 3 });
    expect(intIn('1e1', 2, 1001)).toEqual({ ok: true, value: 10 });
    expect(intIn('-0', -5, 5)).toEqual({ ok: true, value: 0 });
    expect(intIn('3.0', 2, 1001)).toEqual({ ok: true, value: 3 });
    expect(intIn('120e-1', 2, 1001)).toEqual({ ok: true, value: 12 });
    expect(intIn('-3e2', -1000, 0)).toEqual({ ok: true, value: -300 });
  });
  it('says a whole number out of range is out of range ("1e9" was "not a whole number")', () => {
    expect(intIn('1e9', 2, 1001)).toMatchObject({ ok: false, why: '"1e9" is outside 2..1001' });
    expect(intIn('1e400', 2, 1001)).toMatchObject({ ok: false, why: '"1e400" is outside 2..1001' });
    expect(intIn('12345678901', 2, 1001)).toMatchObject({ ok: false, why: '"12345678901" is outside 2..1001' });
    expect(intIn('1002', 2, 1001)).toMatchObject({ ok: false, why: '1002 is outside 2..1001' });
  });
  it('says what is not a whole number', () => {
    // Decided from the digits: a double rounds these two to 0 and 2.
    for (const t of ['2.5', 'abc', '', '0x10', 'Infinity', '3 ', '1e-400', '2.0000000000000001', '.', '-']) {
      expect(intIn(t, 2, 1001)).toMatchObject({ ok: false, why: `${JSON.stringify(t)} is not a whole number` });
    }
  });
});
