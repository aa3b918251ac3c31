// What the core did to typed decimals that hold the normalisation or sum rules only to rounding
// (the analysis JSON's `snapped`), in words: what was imposed, and how much a coefficient moved.
// The notice once said "the decimals miss the exact normalisation" for every snapped mask, also for
// one whose decimals summed to a exactly and missed only a sum rule (its JSON had `normalised: false`).

import type { Analysis } from '../core/analysis-report';

export type Snapped = NonNullable<Analysis['snapped']>;

const count = (n: number): string => (n === 1 ? '1 sum rule' : `${n} sum rules`);

/** "sum rule 2", "sum rules 1 and 2", "sum rules 2 to 4": the orders from `lo` to `hi`. */
function orders(lo: number, hi: number): string {
  if (lo === hi) return `sum rule ${lo}`;
  return `sum rules ${lo}${hi === lo + 1 ? ' and ' : ' to '}${hi}`;
}

/** What the typed decimals missed only by rounding, and so what was imposed. */
function imposed(sn: Snapped): string {
  const lo = sn.sum_rules_as_typed + 1;
  const rules = sn.sum_rules >= lo ? orders(lo, sn.sum_rules) : null;
  if (sn.normalised) {
    return rules === null
      ? 'The decimals miss the sum a only by rounding (no sum rule holds, even to rounding), so the sum a was imposed'
      : `The decimals miss the sum a and ${rules} only by rounding, so both were imposed`;
  }
  if (rules === null) return 'The decimals were snapped to the nearest exact mask';
  const typed = sn.sum_rules_as_typed > 0 ? ` and satisfy ${orders(1, sn.sum_rules_as_typed)} as typed` : '';
  const one = lo === sn.sum_rules;
  return (
    `The decimals sum to a exactly${typed}; ${rules} ${one ? 'holds' : 'hold'} only to rounding, so ` +
    `${one ? 'it was' : 'they were'} imposed`
  );
}

/** The notice of a snapped mask: what was imposed, the mask analysed and drawn, the largest change. */
export function snapText(sn: Snapped): string {
  const typed = sn.sum_rules_as_typed !== sn.sum_rules ? ` (${sn.sum_rules_as_typed} as typed)` : '';
  const zeros =
    sn.kept_typed_zeros === false ? ' (every coefficient moved: the typed zeros could not all be kept)' : '';
  // A snap changes something; a change under the least double (1e-400 typed) arrives as 0.
  const change = sn.largest_change > 0 ? sn.largest_change.toExponential(2) : 'below 1e-323, too small for a double';
  return (
    `${imposed(sn)}. Analysed and drawn is the nearest exact mask summing to a with ${count(sn.sum_rules)}${typed}; ` +
    `the largest change of a coefficient is ${change}${zeros}.`
  );
}
