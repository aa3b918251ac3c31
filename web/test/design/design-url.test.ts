import { describe, expect, it } from 'vitest';
import { encode, parse } from '../../src/app/url-state';
import { DEFAULT_STATE, maskParameter, paramValueProblem } from '../../src/state/state';

const TENSION = 'um=-w,0,1/2%2Bw,1,1/2%2Bw,0,-w&ua=2&uf=-3';

describe('src and pv in the link', () => {
  it('draws the mask with src=mask and keeps the exact parameter value', () => {
    const p = parse(`?${TENSION}&src=mask&pv=1/16`);
    expect(p.ignored).toEqual([]);
    expect(p.state.source).toBe('mask');
    expect(p.state.paramValue).toBe('1/16');
    expect(p.state.userMask?.coefficients).toEqual(['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w']);
    const q = encode(p.state);
    expect(q).toContain('src=mask');
    expect(q).toContain('pv=1/16');
    expect(q).toContain('um=-w,0,1/2%2Bw');
    expect(parse(q).state).toEqual(p.state);
  });
  it('reads a hand-written + (a space after form decoding) as +', () => {
    const p = parse('?um=-w,0,1/2+w,1,1/2+w,0,-w&ua=2&src=mask&pv=0.0625');
    expect(p.ignored).toEqual([]);
    expect(p.state.userMask?.coefficients[2]).toBe('1/2+w');
  });
  it('draws the family without src, and by default', () => {
    expect(parse(`?${TENSION}&pv=1/16`).state.source).toBe('family');
    expect(encode(DEFAULT_STATE)).not.toMatch(/src=|pv=/);
  });
  it('refuses src and pv that cannot apply, saying why, and keeps the rest', () => {
    const noMask = parse('?src=mask&pv=1/2');
    expect(noMask.state.source).toBe('family');
    expect(noMask.state.paramValue).toBeNull();
    expect(noMask.ignored.join('\n')).toMatch(/src: no mask.*\n.*pv: no mask/);
    const bad = parse(`?${TENSION}&src=<b>&pv=1/0`);
    expect(bad.state.source).toBe('family');
    expect(bad.state.paramValue).toBeNull();
    expect(bad.ignored.join('\n')).toMatch(/src: "<b>" is not one of family, mask/);
    expect(bad.ignored.join('\n')).toMatch(/pv: "1\/0": the value divides by zero/);
    const noParam = parse('?um=1,1&ua=2&src=mask&pv=3');
    expect(noParam.state.source).toBe('mask');
    expect(noParam.ignored).toEqual(['pv: the mask has no parameter']);
  });
  it('counts the point budget of the levels with the arity of the scheme drawn', () => {
    // A triangle at lv=16: the binary mask makes 3 * 2^16 points; the family's a = 3 would make
    // 3 * 3^16, over the 10M budget (13 is its most). With src=mask the link's lv stands.
    const triangle = 'p=0,0;1,0;0,1&closed=1';
    const mask = parse(`?${TENSION}&src=mask&pv=1/16&pts=3&a=3&lv=16&${triangle}`);
    expect(mask.ignored).toEqual([]);
    expect(mask.state.levels).toBe(16);
    expect(parse(encode(mask.state)).state).toEqual(mask.state);
    const family = parse(`?${TENSION}&pts=3&a=3&lv=16&${triangle}`);
    expect(family.state.levels).toBe(13);
    expect(family.ignored[0]).toMatch(/^lv: level 16 would make more than/);
  });
  it('names the character of a value that is not a number', () => {
    expect(paramValueProblem('1/16')).toBeNull();
    expect(paramValueProblem('-3e-2')).toBeNull();
    expect(paramValueProblem('1/1x')).toMatch(/character 4 \("x"\)/);
    expect(paramValueProblem('')).toMatch(/empty/);
    expect(paramValueProblem('1'.repeat(101))).toMatch(/longer than 100/);
    expect(paramValueProblem('Infinity')).toMatch(/character 1/);
    expect(paramValueProblem('NaN')).not.toBeNull();
  });
  it('refuses hostile parameter values in the link without throwing', () => {
    for (const pv of ['1e999999', '\u0000', '<script>alert(1)</script>', '9'.repeat(100_001), '1/', '--1', '0x10']) {
      const p = parse(`?${TENSION}&src=mask&pv=${encodeURIComponent(pv)}`);
      expect(p.state.source).toBe('mask');
      expect(p.state.paramValue).toBeNull();
      expect(p.ignored.length).toBe(1);
    }
  });
});

describe('pr, the range of the parameter, in the link', () => {
  it('round-trips exact ends', () => {
    const p = parse(`?${TENSION}&src=mask&pv=1/16&pr=0,1/8`);
    expect(p.ignored).toEqual([]);
    expect(p.state.paramRange).toEqual({ lo: '0', hi: '1/8' });
    expect(encode(p.state)).toContain('pr=0,1/8');
    expect(parse(encode(p.state)).state).toEqual(p.state);
    // Decimals and e-notation are exact texts too; a hand-written + (a space) is dropped.
    const q = parse(`?${TENSION}&pv=0.05&pr=-1e-2,+0.25`);
    expect(q.ignored).toEqual([]);
    expect(q.state.paramRange).toEqual({ lo: '-1e-2', hi: '0.25' });
    expect(encode(DEFAULT_STATE)).not.toContain('pr=');
  });
  it('falls back to the default range, saying why, for a hostile or meaningless range', () => {
    const cases: [string, RegExp][] = [
      ['pr=1/4,0', /^pr: "1\/4,0": 1\/4 is not below 0; using the default range$/],
      ['pr=1,1.0', /1 is not below 1\.0/],
      ['pr=0', /write the two ends of the range as lo,hi/],
      ['pr=0,1,2', /write the two ends/],
      ['pr=0,1/0', /its second end "1\/0": the value divides by zero/],
      ['pr=%3Cb%3E,1', /its first end "<b>": character 1/],
      [`pr=0,${'9'.repeat(200)}`, /longer than 100 characters/],
      ['pr=%00,1', /^pr: "\uFFFD,1"/],
    ];
    for (const [q, why] of cases) {
      const p = parse(`?${TENSION}&src=mask&pv=1/16&${q}`);
      expect(p.state.paramRange).toBeNull();
      expect(p.state.paramValue).toBe('1/16');
      expect(p.ignored).toEqual([expect.stringMatching(why)]);
    }
    expect(parse('?pr=0,1').ignored).toEqual(['pr: no mask (um) to go with it']);
    expect(parse('?um=1,1&ua=2&pr=0,1').ignored).toEqual(['pr: the mask has no parameter']);
  });
});

describe('the parameter of a typed mask', () => {
  it('is the one name used', () => {
    expect(maskParameter(['-w', '0', '1/2+w'])).toEqual({ ok: true, value: 'w' });
    expect(maskParameter(['mu*(3*mu-1)', '1e-3', '2E+5'])).toEqual({ ok: true, value: 'mu' });
    expect(maskParameter(['1/4', '3/4'])).toEqual({ ok: true, value: null });
  });
  it('refuses a second name, naming the coefficient', () => {
    expect(maskParameter(['w', '1', 't+1'])).toEqual({
      ok: false,
      why: 'coefficient 3 uses a second parameter t (the mask has w)',
    });
  });
});
