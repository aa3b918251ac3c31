// The notice of snapped decimals says what was imposed: the sum a, sum rules, or both (it once said
// "the decimals miss the exact normalisation" of decimals that summed to a exactly).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { snapText } from '../../src/analysis/snap-text';
import { readAnalysis } from '../../src/core/analysis-report';
import { analysisAt } from '../../src/core/schemes';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

const snappedOf = (arity: number, coefficients: string[]) => {
  const a = readAnalysis(analysisAt({ arity, coefficients, first: null }, null));
  if (!a.snapped) throw new Error('not snapped');
  return a.snapped;
};

describe('the notice of snapped decimals', () => {
  it('says only the second sum rule was imposed when the decimals sum to a exactly', () => {
    // The mask: its sum is exactly 3 and sum rule 1 holds as typed; sum rule 2 only to rounding.
    const sn = snappedOf(3, ['0.333333333333', '0.666666666667', '1', '0.666666666667', '0.333333333333']);
    expect(sn.normalised).toBe(false);
    const text = snapText(sn);
    expect(text).toMatch(/^The decimals sum to a exactly and satisfy sum rule 1 as typed; sum rule 2 holds only/);
    expect(text).toContain('so it was imposed.');
    expect(text).toContain('with 2 sum rules (1 as typed); the largest change of a coefficient is 3.33e-13.');
    expect(text).not.toContain('normalisation');
    expect(text).not.toContain('miss the sum');
  });
  it('says the sum and the sum rules were imposed when the decimals miss both (Daubechies D4 as printed)', () => {
    const d4 = ['0.68301270189221932', '1.1830127018922193', '0.31698729810778068', '-0.18301270189221932'];
    const text = snapText(snappedOf(2, d4));
    expect(text).toMatch(/^The decimals miss the sum a and sum rules 1 and 2 only by rounding, so both were imposed\./);
    expect(text).toContain('with 2 sum rules (0 as typed)');
  });
  it('words every other case too', () => {
    const base = { largest_change: 1e-14, kept_typed_zeros: true };
    expect(snapText({ ...base, sum_rules: 0, sum_rules_as_typed: 0, normalised: true })).toMatch(
      /^The decimals miss the sum a only by rounding \(no sum rule holds, even to rounding\), so the sum a was imposed/,
    );
    expect(snapText({ ...base, sum_rules: 4, sum_rules_as_typed: 1, normalised: false })).toMatch(
      /^The decimals sum to a exactly and satisfy sum rule 1 as typed; sum rules 2 to 4 hold only to rounding, so they/,
    );
    expect(snapText({ ...base, sum_rules: 3, sum_rules_as_typed: 2, normalised: false })).toContain(
      'satisfy sum rules 1 and 2 as typed; sum rule 3 holds',
    );
    expect(
      snapText({ ...base, sum_rules: 1, sum_rules_as_typed: 0, normalised: false, kept_typed_zeros: false }),
    ).toMatch(
      /sum rule 1 holds only to rounding.*\(every coefficient moved: the typed zeros could not all be kept\)\.$/,
    );
    // 1e-400, 2 with a = 2: the change is exact in the core and 0 as a double ("0.00e+0" before).
    expect(snapText({ ...base, largest_change: 0, sum_rules: 0, sum_rules_as_typed: 0, normalised: true })).toContain(
      'the largest change of a coefficient is below 1e-323, too small for a double.',
    );
  });
});
