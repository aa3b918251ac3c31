// The one name of a typed mask (state/mask-name.ts), which every view and export shows.
import { describe, expect, it } from 'vitest';
import { maskName, maskTitle } from '../../src/state/mask-name';

const CHAIKIN = ['1/4', '3/4', '3/4', '1/4'];
const TENSION = ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'];

describe('maskName', () => {
  it('a mask without a parameter: its arity alone', () => {
    expect(maskName({ arity: 2, coefficients: CHAIKIN, value: null })).toBe('your mask (a = 2)');
    expect(maskName({ arity: 3, coefficients: ['1/3', '2/3', '1', '2/3', '1/3'], value: null })).toBe(
      'your mask (a = 3)',
    );
  });
  it('a value given to a mask without a parameter is not named (nothing depends on it)', () => {
    expect(maskName({ arity: 2, coefficients: CHAIKIN, value: '1/16' })).toBe('your mask (a = 2)');
  });
  it('a parameter with its value: the name = the value, as typed', () => {
    expect(maskName({ arity: 2, coefficients: TENSION, value: '1/16' })).toBe('your mask (a = 2, w = 1/16)');
    expect(maskName({ arity: 2, coefficients: TENSION, value: '-0.05' })).toBe('your mask (a = 2, w = -0.05)');
    expect(maskName({ arity: 4, coefficients: ['mu_1', '1-mu_1'], value: '3e-2' })).toBe(
      'your mask (a = 4, mu_1 = 3e-2)',
    );
  });
  it('a parameter without a value: named, with a question mark for the value', () => {
    expect(maskName({ arity: 2, coefficients: TENSION, value: null })).toBe('your mask (a = 2, w = ?)');
  });
  it('a mask the core refuses (two parameters): the arity alone, no guess at which one', () => {
    expect(maskName({ arity: 2, coefficients: ['w', '1-w', 'v'], value: '1/2' })).toBe('your mask (a = 2)');
  });
});

describe('maskTitle', () => {
  it('the same words, capitalised for a heading', () => {
    expect(maskTitle({ arity: 2, coefficients: TENSION, value: '1/16' })).toBe('Your mask (a = 2, w = 1/16)');
    expect(maskTitle({ arity: 2, coefficients: CHAIKIN, value: null })).toBe('Your mask (a = 2)');
  });
});
