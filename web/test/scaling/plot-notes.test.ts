// A mask with no sum rule has no scaling function: its curve is the cascade at its level, named so,
// and the notes say what it is (they once called it "an approximation of φ"). Overlaid arities a
// drawn mask leaves out are said, not dropped without a word.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { maskCurve, schemeCurve } from '../../src/core/scaling-curves';
import { hasSumRule } from '../../src/core/scaling-data';
import { analysisAt } from '../../src/core/schemes';
import { cascadeNotes, kinkNote, overlayNote } from '../../src/scaling/plot-notes';

const root = fileURLToPath(new URL('../../../', import.meta.url));
beforeAll(() => {
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

describe('the sum rule of a mask, exactly', () => {
  it('holds when each phase sums to 1', () => {
    expect(hasSumRule(-1, ['1/4', '3/4', '3/4', '1/4'], 2)).toBe(true);
    expect(hasSumRule(-3, ['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16'], 2)).toBe(true);
    expect(hasSumRule(-2, ['1/3', '2/3', '1', '2/3', '1/3'], 3)).toBe(true);
  });
  it('fails when the sum is a but the phases are not 1 each, or for text that is not exact', () => {
    // 3/4, 1/2, 3/4 sums to 2 = a: normalised, but phase 0 has 1/2 and phase 1 has 3/2.
    expect(hasSumRule(-1, ['3/4', '1/2', '3/4'], 2)).toBe(false);
    expect(hasSumRule(0, ['1', '1', '1'], 2)).toBe(false);
    expect(hasSumRule(0, ['w', '1'], 2)).toBe(false);
    expect(hasSumRule(0, ['1/0', '1'], 2)).toBe(false);
  });
  it('counts phases of negative indices mod a', () => {
    // p_{-1} = 1 is phase 1 (mod 2), p_0 = 1 phase 0.
    expect(hasSumRule(-1, ['1', '1'], 2)).toBe(true);
    expect(hasSumRule(-5, ['1', '0', '1'], 2)).toBe(false);
  });
});

describe('the curve of a mask without a sum rule', () => {
  it('is marked as such by the core door, and the family always has one', () => {
    const c = maskCurve(2, ['3/4', '1/2', '3/4'], null, 4, 0, 'your mask (a = 2)');
    expect(c.sumRule).toBe(false);
    expect(c.level).toBe(4);
    expect(maskCurve(2, ['1/4', '3/4', '3/4', '1/4'], -1, 4, 0).sumRule).toBe(true);
    expect(schemeCurve(3, 3, 4, 0).sumRule).toBe(true);
  });
  it('gets a note that says what the curve is, not "an approximation of φ"', () => {
    const c = maskCurve(2, ['3/4', '1/2', '3/4'], null, 4, 2, 'cascade of your mask (a = 2), no sum rule');
    const notes = cascadeNotes([c]);
    expect(notes).toHaveLength(1);
    expect(notes[0]).toMatch(/^No scaling function: the mask satisfies no sum rule/);
    expect(notes[0]).toContain('its cascade does not converge');
    expect(notes[0]).toContain('The curve is the cascade at level 4, the delta sequence refined 4 times');
    expect(notes[0]).not.toContain('an approximation of φ');
    expect(notes[0]).not.toContain('gives φ exactly');
    // No kink evidence about a φ′ that does not exist.
    expect(c.secondJump).not.toBeNull();
    expect(kinkNote(c)).toBe('');
    // Beside the family, dashed: the family's note stays, and the mask's names the dashed curve.
    const both = cascadeNotes([schemeCurve(3, 3, 4, 0), { ...c, dashed: true }]);
    expect(both[0]).toMatch(/^The cascade: the delta sequence refined L times/);
    expect(both[1]).toContain('The dashed curve is the cascade at level 4');
  });
  it('keeps the approximation note for a converging mask whose φ at the integers was not found', () => {
    const c = schemeCurve(3, 3, 4, 0);
    expect(cascadeNotes([{ ...c, exact: false, label: 'X' }])[0]).toContain('For X φ at the integers was not found');
  });
});

describe('the curve of a typed mask with a sum rule whose cascade does not converge', () => {
  // The binary 4-point scheme (Dyn, Levin, Gregory) with tension w; at w = 1 it has the sum rule
  // and is interpolatory, so the core calls its values exact, yet it has no continuous limit.
  const tension = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
  const curveAt = (w: string) =>
    maskCurve(tension.arity, tension.coefficients, tension.first, 4, 0, `your mask (a = 2, w = ${w})`, w);

  it('is the example the note gives: the analysis proves it is not C^0', () => {
    const a = JSON.parse(analysisAt(tension, '1'));
    expect(a.sum_rules).toBeGreaterThan(0);
    expect(a.not_continuity).toBe(0);
    expect(a.class).toBe('not continuous');
    const c = curveAt('1');
    expect([c.sumRule, c.exact]).toEqual([true, true]); // what the plot alone knows
  });

  it('gets a note that does not call the cascade φ unless the scheme converges', () => {
    const c = curveAt('1');
    const [note] = cascadeNotes([c], c);
    expect(note).not.toMatch(/gives φ exactly at the points of an a-adic grid; x is in coarse units/);
    expect(note).toContain(
      'Where the scheme converges (a class of C^0 or better in the analysis panel), ' + 'this gives φ',
    );
    expect(note).toContain('where the analysis proves there is no continuous limit (class “not continuous”');
    expect(note).toContain('there is no φ to give, and the curve is level 4 of the cascade');
    // Beside the family, dashed: one note, which names the dashed curve.
    const both = cascadeNotes([schemeCurve(3, 3, 4, 0), { ...c, dashed: true }], { ...c, dashed: true });
    expect(both).toHaveLength(1);
    expect(both[0]).toContain('the dashed curve is level 4 of the cascade');
  });

  it('reads its second differences as evidence about φ′ only where the scheme converges', () => {
    const c = maskCurve(tension.arity, tension.coefficients, tension.first, 5, 2, 'your mask (a = 2, w = 1)', '1');
    expect(c.secondJump).not.toBeNull();
    const note = kinkNote(c, true);
    expect(note).toMatch(/^your mask \(a = 2, w = 1\): max \|second divided difference\|·h of the cascade = /);
    expect(note).toContain(': where the scheme converges (a class of C^0 or better in the analysis panel), ');
    expect(note).toContain('where the analysis proves no continuous limit, there is no φ and no φ′ to speak of.');
    expect(note).not.toContain('max |φ″|');
    // The family's curves are the paper's convergent schemes: their note speaks of φ′ plainly.
    const family = kinkNote(schemeCurve(3, 3, 5, 2));
    expect(family).toMatch(/^a = 3: max \|φ″\|·h = [\d.]+ at level 4, [\d.]+ at level 5; it (grows|stays put|shrinks)/);
    expect(family).not.toContain('where the scheme converges');
  });

  it('leaves the family alone, whose curves are the paper’s schemes', () => {
    expect(cascadeNotes([schemeCurve(3, 3, 4, 0)])[0]).toBe(
      'The cascade: the delta sequence refined L times, convolved with φ at the integers where the mask is not ' +
        'interpolatory, gives φ exactly at the points of an a-adic grid; x is in coarse units.',
    );
  });
});

describe('overlaid arities with a mask drawn', () => {
  it('are named, with what to do to see them', () => {
    expect(overlayNote([], 3, 'your mask (a = 2)')).toBeNull();
    const t = overlayNote([5, 7], 3, 'your mask (a = 2, w = 1/16)');
    expect(t).toContain("Overlay a = 5, 7 not drawn: the overlaid arities are the 3-point family's");
    expect(t).toContain('every view draws your mask (a = 2, w = 1/16)');
    expect(t).toContain('untick “Draw the mask of the editor in every view”');
  });
});
