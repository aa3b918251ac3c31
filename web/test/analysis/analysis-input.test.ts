import { describe, expect, it } from 'vitest';
import { jobKey } from '../../src/analysis/analysis-protocol';
import { checkCoefficient, readArity, readCoefficients, readFirst } from '../../src/analysis/mask-input';
import { maskCodec, readUserMask } from '../../src/analysis/mask-url';
import { encode, parse } from '../../src/app/url-state';
import { type Analysis, analysisFacts, bound, classText, estimate, holderText } from '../../src/core/analysis-report';
import { readDeriv, readScalingArities, readTab, scalingCodec } from '../../src/scaling/scaling-url';
import { DEFAULT_STATE } from '../../src/state/state';

describe('typing a mask', () => {
  it('reads fractions, integers and decimals, comma or space separated', () => {
    expect(readCoefficients('-1/16, 0, 9/16,1  9/16;0 -1/16')).toEqual({
      ok: true,
      value: ['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16'],
    });
    expect(readCoefficients('+0.5 .5 1e-3')).toEqual({ ok: true, value: ['0.5', '.5', '1e-3'] });
  });
  it('reads expressions in one parameter, with white space around operators', () => {
    expect(readCoefficients('-w, 0, 1/2 + w, 1, 1/2+w, 0, -w')).toEqual({
      ok: true,
      value: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'],
    });
    expect(readCoefficients('mu*(3*mu - 1) (1-2*t)^2/4')).toEqual({ ok: true, value: ['mu*(3*mu-1)', '(1-2*t)^2/4'] });
    expect(readCoefficients('1/2 -w')).toEqual({ ok: true, value: ['1/2', '-w'] });
  });
  it('explains what is not a number, and refuses empty or huge input', () => {
    const r = readCoefficients('1, x#, 2');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.why).toMatch(/coefficient 2: "x#": character 2 \("#"\)/);
    expect(readCoefficients('1, (1-w, 2')).toMatchObject({
      ok: false,
      why: expect.stringMatching(/coefficient 2.*not closed/),
    });
    expect(readCoefficients('1, 1-w), 2')).toMatchObject({
      ok: false,
      why: expect.stringMatching(/character 4 closes/),
    });
    expect(readCoefficients('  ').ok).toBe(false);
    // Nothing between two commas is a coefficient left out, not a separator twice.
    expect(readCoefficients('-1/16, 0, 9/16,, 1')).toEqual({
      ok: false,
      why: 'coefficient 4 is empty: write 0 for a zero coefficient',
    });
    expect(readCoefficients(', 1, 1').ok).toBe(false);
    expect(readCoefficients('1; ;1').ok).toBe(false);
    expect(readCoefficients('1/4, 3/4, 3/4, 1/4,')).toEqual({ ok: true, value: ['1/4', '3/4', '3/4', '1/4'] });
    expect(readCoefficients(Array(401).fill('1').join(',')).ok).toBe(false);
    expect(checkCoefficient('1/0')).toMatch(/divides by zero/);
    expect(checkCoefficient('1/ 0.0')).toMatch(/divides by zero/);
    // Names are parameters: the core reads `0x10` and `Infinity` and says what is wrong with them.
    expect(checkCoefficient('1;2')).toMatch(/character 2/);
    expect(checkCoefficient('<script>')).not.toBeNull();
  });
  it('reads the arity and the first index', () => {
    expect(readArity(' 3 ')).toEqual({ ok: true, value: 3 });
    expect(readArity('1').ok).toBe(false);
    expect(readArity('2.5').ok).toBe(false);
    expect(readFirst('')).toEqual({ ok: true, value: null });
    expect(readFirst('-3')).toEqual({ ok: true, value: -3 });
    expect(readFirst('-0')).toEqual({ ok: true, value: 0 });
    expect(readFirst('1e3').ok).toBe(false);
  });
  it('refuses a whole number out of range as out of range, not as "not a whole number"', () => {
    expect(readFirst('99999999999')).toEqual({
      ok: false,
      why: 'the first index 99999999999 is outside the range allowed, -100000 to 100000',
    });
    expect(readFirst('-100001')).toMatchObject({ ok: false, why: expect.stringContaining('outside the range') });
    expect(readFirst('-100000')).toEqual({ ok: true, value: -100000 });
    expect(readFirst('0000000000003')).toEqual({ ok: true, value: 3 });
    expect(readFirst('1.5')).toMatchObject({ why: 'the first index "1.5" is not a whole number' });
    expect(readArity('99999999')).toEqual({ ok: false, why: 'the arity must be from 2 to 1001, not 99999999' });
    expect(readArity('9'.repeat(40))).toMatchObject({ why: expect.stringMatching(/not 9{24}…$/) });
    // What a double prints for no number is no parameter's name.
    expect(checkCoefficient('-Infinity')).toBe('"-Infinity": "Infinity" is not a number: a coefficient is exact');
    expect(checkCoefficient('NaN')).toContain('"NaN" is not a number');
    expect(checkCoefficient('1/2 + inf')).toContain('"inf" is not a number');
    expect(checkCoefficient('info + 1')).toBeNull();
    expect(checkCoefficient('w_inf')).toBeNull();
    // In e-notation too: "1e9" was "not a whole number".
    expect(readArity('1e9')).toEqual({ ok: false, why: 'the arity must be from 2 to 1001, not "1e9"' });
    expect(readArity('1e400')).toMatchObject({ why: expect.stringContaining('must be from 2 to 1001') });
    expect(readArity('1e1')).toEqual({ ok: true, value: 10 });
    expect(readArity('2.5e0').ok).toBe(false);
    expect(readArity('3.0')).toEqual({ ok: true, value: 3 });
    expect(readArity('1.00000000000000001e1')).toMatchObject({
      why: 'the arity "1.00000000000000001e1" is not a whole number',
    });
  });
});

describe('URL fields of the scaling view', () => {
  it('reads tab, deriv and the overlay, refusing what makes no scheme', () => {
    expect(readTab('mask')).toEqual({ ok: true, value: 'mask' });
    expect(readTab('x').ok).toBe(false);
    expect(readDeriv('2')).toEqual({ ok: true, value: 2 });
    expect(readDeriv('3').ok).toBe(false);
    expect(readScalingArities('5,3,5', 3)).toEqual({ ok: true, value: [3, 5] });
    expect(readScalingArities('4', 3).ok).toBe(false);
    expect(readScalingArities('4', 4)).toEqual({ ok: true, value: [4] });
    expect(readScalingArities('3,5,7,9,11,13,15', 3).ok).toBe(false);
    expect(readScalingArities('1', 4).ok).toBe(false);
  });
  it('reads the mask editor fields', () => {
    expect(readUserMask('-1/16,0,9/16,1,9/16,0,-1/16', '2', undefined, 3)).toEqual({
      ok: true,
      value: { arity: 2, coefficients: ['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16'], first: null },
    });
    expect(readUserMask('1,1', undefined, '-1', 2)).toEqual({
      ok: true,
      value: { arity: 2, coefficients: ['1', '1'], first: -1 },
    });
    expect(readUserMask('1,,1', '2', undefined, 2).ok).toBe(false);
    expect(readUserMask('1,1', 'x', undefined, 2).ok).toBe(false);
    expect(readUserMask('1,1', '2', '1.5', 2).ok).toBe(false);
  });
  it('keeps the coefficients of a link whose ua or uf is bad, using the default for that field only', () => {
    const big = parse('?view=3d&um=1/4,3/4,3/4,1/4&ua=2&uf=99999999999&src=mask');
    expect(big.state.userMask).toEqual({ arity: 2, coefficients: ['1/4', '3/4', '3/4', '1/4'], first: null });
    expect(big.state.source).toBe('mask');
    expect(big.ignored).toEqual([
      'uf: the first index 99999999999 is outside the range allowed, -100000 to 100000; using the default (centred)',
    ]);
    const arity = parse('?pts=3&a=5&um=1/4,3/4,3/4,1/4&ua=99999999&uf=-1');
    expect(arity.state.userMask).toEqual({ arity: 5, coefficients: ['1/4', '3/4', '3/4', '1/4'], first: -1 });
    expect(arity.ignored).toEqual(['ua: the arity must be from 2 to 1001, not 99999999; using a = 5']);
    const both = parse('?um=1,1&ua=x&uf=<b>');
    expect(both.state.userMask?.coefficients).toEqual(['1', '1']);
    expect(both.ignored.map((l) => l.split(':')[0])).toEqual(['ua', 'uf']);
    // Coefficients that cannot be read drop the mask, whatever ua and uf hold.
    const bad = parse('?um=1,<b>&ua=x&uf=2');
    expect(bad.state.userMask).toBeNull();
    expect(bad.ignored).toEqual([expect.stringMatching(/^um: coefficient 2: .*; using the default$/)]);
    // The kept mask writes a link that reloads with no notice.
    expect(parse(encode(big.state)).ignored).toEqual([]);
  });
  it('parses the gallery links and round-trips through the codec', () => {
    const fig1 = parse('?view=scaling&pts=3&a=3&sa=3,5');
    expect(fig1.ignored).toEqual([]);
    expect(fig1.state.scalingArities).toEqual([3, 5]);
    expect(parse('?view=scaling&pts=3&a=3&tab=smooth').state.tab).toBe('smooth');
    const s = {
      ...DEFAULT_STATE,
      view: 'scaling' as const,
      tab: 'mask' as const,
      deriv: 1 as const,
      scalingArities: [5, 7],
      userMask: { arity: 2, coefficients: ['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16'], first: -3 },
    };
    const q = encode(s);
    expect(q).toContain('um=-1/16,0,9/16,1,9/16,0,-1/16&ua=2&uf=-3');
    const back = parse(q);
    expect(back.ignored).toEqual([]);
    expect(back.state).toEqual(s);
    expect([...scalingCodec.write(DEFAULT_STATE), ...maskCodec.write(DEFAULT_STATE)]).toEqual([]);
  });
  it('drops hostile values with a reason', () => {
    const r = parse('?view=scaling&pts=3&a=3&sa=4&deriv=9&tab=<b>&um=<img>&uf=2');
    expect(r.state.scalingArities).toEqual([]);
    expect(r.state.deriv).toBe(0);
    expect(r.state.tab).toBe('plot');
    expect(r.state.userMask).toBeNull();
    expect(r.ignored.map((l) => l.split(':')[0]).sort()).toEqual(['deriv', 'sa', 'tab', 'um']);
    expect(parse('?ua=2').ignored).toEqual(['ua: no mask (um) to go with it']);
  });
});

const BINARY_4: Analysis = {
  points: 4,
  name: 'binary 4-point',
  arity: 2,
  first: -3,
  last: 3,
  coefficients: [],
  interpolatory: true,
  sum_rules: 4,
  generation: 3,
  reproduction: 3,
  support: ['-3', '3'],
  support_values: [-3, 3],
  symmetric: true,
  centre: '0',
  holder: { lower: 1.9999999998547295, upper: 2, tightness: 1.4527024028154756e-10, upper_exact: '2' },
  sobolev: 2.440765445070351,
  continuity: 1,
  not_continuity: 2,
  class: 'C^1, not C^2',
  upper_assumes_stability: false,
  method: { name: 'jsr', certificate: 'exact' },
  smoothness_error: null,
};

describe('the analysis as facts', () => {
  it('rounds bounds outwards so the printed interval holds the true value', () => {
    expect(bound(1.9999999998547295, 'down')).toBe('1.9999');
    expect(bound(0.7909380448788326, 'up')).toBe('0.7910');
    expect(bound(2.83, 'down')).toBe('2.8300');
    expect(bound(-0.00001, 'up')).toBe('0');
    expect(bound(2, 'up')).toBe('2');
    expect(bound(1.5764, 'down')).toBe('1.5764');
    // Sobolev values are estimates, not bounds: to nearest, like `asub table`.
    expect(estimate(1.40868)).toBe('1.4087');
    expect(estimate(2.440765445070351)).toBe('2.4408');
  });
  it('writes the Hölder interval, exact when the bounds meet', () => {
    expect(holderText(BINARY_4.holder!)).toBe('[1.9999, 2]');
    expect(holderText({ lower: 1, upper: 1, tightness: 0, upper_exact: '1' })).toBe('1 (exact)');
  });
  it('writes a bound that is not finite (null in the JSON) as missing, never as "null"', () => {
    // The tension scheme at w = 1e300: the core finds only the upper bound; a mask with no sum rule
    // generates no polynomial at all.
    const wild: Analysis = {
      ...BINARY_4,
      holder: { lower: null, upper: 2, tightness: null, upper_exact: null },
      generation: null,
      reproduction: null,
    };
    const facts = Object.fromEntries(analysisFacts(wild).map((f) => [f.key, f]));
    expect(facts.holder.value).toBe('≤ 2 (no finite lower bound)');
    expect(facts.holder.title).toMatch(/^lower −∞, upper 2;/);
    expect(facts.tightness.value).toBe('a bound is not finite (the computation overflowed)');
    expect(facts.generation.value).toBe('none (not even constants)');
    expect(facts.reproduction.value).toBe('none (not even constants)');
    expect(JSON.stringify(analysisFacts(wild))).not.toMatch(/null|NaN|undefined/);
  });
  it('gives phi at the integers of a mask that does not interpolate, exactly, and none of one that does', () => {
    const cubic: Analysis = {
      ...BINARY_4,
      interpolatory: false,
      phi_at_integers: { first: -1, values: ['1/6', '2/3', '1/6'] },
    };
    const fact = analysisFacts(cubic).find((f) => f.key === 'phi-at-integers');
    expect(fact?.value).toBe('φ(−1), φ(0), φ(1) = 1/6, 2/3, 1/6');
    const wide: Analysis = {
      ...cubic,
      phi_at_integers: { first: 1, values: ['1/120', '13/60', '11/20', '13/60', '1/120'] },
    };
    expect(analysisFacts(wide).find((f) => f.key === 'phi-at-integers')?.value).toBe(
      'φ(1) … φ(5) = 1/120, 13/60, 11/20, 13/60, 1/120',
    );
    const interpolating: Analysis = { ...BINARY_4, phi_at_integers: { first: 0, values: ['1'] } };
    expect(analysisFacts(interpolating).some((f) => f.key === 'phi-at-integers')).toBe(false);
    expect(analysisFacts({ ...cubic, phi_at_integers: null }).some((f) => f.key === 'phi-at-integers')).toBe(false);
  });
  it('lists the facts in order with the class first', () => {
    const f = analysisFacts(BINARY_4);
    expect(f.map((x) => x.key)).toEqual([
      'class',
      'holder',
      'tightness',
      'sobolev',
      'interpolatory',
      'sum-rules',
      'generation',
      'reproduction',
      'support',
      'symmetric',
    ]);
    expect(f[0].value).toBe('C^1, not C^2');
    expect(f.find((x) => x.key === 'support')!.value).toBe('[-3, 3]');
    expect(classText('C^1, not C^12')).toBe('C¹, not C¹²');
  });
  it('says when the bounds are not tight because the analysis ran out of time', () => {
    const tight = analysisFacts({ ...BINARY_4, budget_ms: 5000, stopped_early: false });
    expect(tight.find((x) => x.key === 'tightness')!.value).not.toMatch(/stopped/);
    const stopped = analysisFacts({ ...BINARY_4, budget_ms: 5000, stopped_early: true });
    expect(stopped.find((x) => x.key === 'tightness')!.value).toMatch(/not tight: the analysis stopped after its 5 s/);
    // In time, but with all its work used (the 4-point scheme at w = 0.063: [1.3465, 1.9930]).
    const limited = analysisFacts({ ...BINARY_4, stopped_early: false, work_limited: true });
    expect(limited.find((x) => x.key === 'tightness')!.value).toMatch(
      /used all its fixed work .* more time would not help$/,
    );
  });
  it('keys analysis jobs by what they analyse', () => {
    expect(jobKey({ kind: 'scheme', points: 4, arity: 2 })).toBe('scheme:4,2');
    expect(jobKey({ kind: 'mask', arity: 2, coefficients: ['1', '1'], first: null })).not.toBe(
      jobKey({ kind: 'mask', arity: 2, coefficients: ['1', '1'], first: 0 }),
    );
  });
});
