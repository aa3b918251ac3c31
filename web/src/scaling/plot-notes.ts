// The notes under the scaling plot: how its values were made (the cascade, exact or not), what a
// curve without a sum rule is (no φ: the cascade at its level, which converges to nothing), the
// second differences' evidence of a kink, and what of the link the plot does not draw.

import type { ScalingCurve } from '../core/scaling-curves';

/** A plotted curve, dashed when it is the editor's mask beside the family. */
export type NotedCurve = ScalingCurve & { readonly dashed?: boolean };

/**
 * How the plotted values were made. For an interpolatory mask the delta sequence refined L times is
 * φ at the points (i_min + j)/a^L; for another (Chaikin, B-splines) the cascade alone is not φ
 * (at L = 1 it is the mask), and the core convolves it with φ at the integers to make it exact. A
 * mask with no sum rule has no φ at all (its cascade does not converge), and is said apart.
 *
 * Both hold only where there is a φ: a sum rule is necessary for convergence, not sufficient (the
 * binary 4-point scheme at w = 1 has it, and its analysis proves it is not even C^0). The plot
 * cannot tell (the class is the analysis panel's, worked out in its worker), so with a typed mask
 * (`typed`, the one curve of the editor's mask) the note says when the values are φ's and what the
 * curve is when the analysis proves there is no continuous limit; the family's curves keep the
 * plain note.
 */
export function cascadeNotes(curves: readonly NotedCurve[], typed: NotedCurve | null = null): string[] {
  const converging = curves.filter((c) => c.sumRule);
  const approximate = converging.filter((c) => !c.exact).map((c) => c.label);
  const notes: string[] = [];
  if (converging.length > 0) {
    const how =
      typed?.sumRule === true
        ? typedCascadeNote(typed)
        : 'The cascade: the delta sequence refined L times, convolved with φ at the integers where the mask is ' +
          'not interpolatory, gives φ exactly at the points of an a-adic grid; x is in coarse units.';
    notes.push(
      approximate.length === 0
        ? how
        : `${how} For ${approximate.join(', ')} φ at the integers was not found (no single solution, or too wide a ` +
            'support): the curve is the cascade alone, an approximation of φ.',
    );
  }
  for (const c of curves.filter((k) => !k.sumRule)) notes.push(noSumRuleNote(c));
  return notes;
}

/**
 * The cascade of a typed mask with a sum rule: φ exactly where the scheme converges, and where the
 * analysis proves it does not (a class below C^0), level L of the cascade and nothing more.
 */
export function typedCascadeNote(c: NotedCurve): string {
  const which = c.dashed ? 'the dashed curve' : 'the curve';
  return (
    'The cascade: the delta sequence refined L times, convolved with φ at the integers where the mask is not ' +
    'interpolatory. Where the scheme converges (a class of C^0 or better in the analysis panel), this gives φ ' +
    'exactly at the points of an a-adic grid. A sum rule does not make a scheme converge: where the analysis ' +
    'proves there is no continuous limit (class “not continuous”, as for the binary 4-point scheme at w = 1), ' +
    `there is no φ to give, and ${which} is level ${c.level} of the cascade, the delta sequence refined ` +
    `${c.level} times, as it stands at that level; more levels change it. x is in coarse units.`
  );
}

/** What the curve of a mask without a sum rule is: the cascade at its level, and no approximation of anything. */
export function noSumRuleNote(c: NotedCurve): string {
  const which = c.dashed ? 'The dashed curve' : 'The curve';
  return (
    'No scaling function: the mask satisfies no sum rule (the coefficients of some phase r do not sum to 1, ' +
    'sum_j p_{r+aj} ≠ 1), so its cascade does not converge and there is no φ to approximate. ' +
    `${which} is the cascade at level ${c.level}, the delta sequence refined ${c.level} times, as it stands at ` +
    'that level; more levels change it without end. x is in coarse units.'
  );
}

/**
 * What φ″'s largest jump does from one level to the next, and what that says of φ′ (numerical
 * evidence). For a typed mask (`typed`) the plot does not know whether there is a φ at all (a sum
 * rule does not make a scheme converge; the class is the analysis panel's), so the note measures the
 * cascade's second divided differences and says what they mean only where the scheme converges.
 */
export function kinkNote(c: ScalingCurve, typed = false): string {
  const j = c.secondJump;
  if (!j || !c.sumRule) return '';
  const ratio = j.before > 0 ? j.here / j.before : 1;
  const [trend, consequence] =
    ratio > 1.1
      ? [`it grows (× ${ratio.toFixed(2)} per level)`, 'φ′ is not even bounded there, so φ is not C¹']
      : ratio > 0.9
        ? ['it stays put', 'φ′ jumps (a kink), so φ is not C¹']
        : [`it shrinks (× ${ratio.toFixed(2)} per level)`, 'no jump of φ′ shows'];
  const measured = typed ? 'max |second divided difference|·h of the cascade' : 'max |φ″|·h';
  const before = `${j.before.toFixed(4)} at level ${c.level - 1}`;
  const figures = `${measured} = ${before}, ${j.here.toFixed(4)} at level ${c.level}`;
  const meaning = typed
    ? `${trend}: where the scheme converges (a class of C^0 or better in the analysis panel), ${consequence}; ` +
      'where the analysis proves no continuous limit, there is no φ and no φ′ to speak of'
    : `${trend}: ${consequence}`;
  return `${c.label}: ${figures}; ${meaning}. (Numerical evidence; the class in the analysis panel is the proof.)`;
}

/**
 * The overlay arities of the link (`sa`) are the family's N-point schemes: with a mask drawn the
 * plot shows the mask alone, and says so rather than dropping them without a word.
 */
export function overlayNote(arities: readonly number[], points: number, name: string): string | null {
  if (arities.length === 0) return null;
  return (
    `Overlay a = ${arities.join(', ')} not drawn: the overlaid arities are the ${points}-point family's, and every ` +
    `view draws ${name}. They are kept: untick “Draw the mask of the editor in every view” to see them.`
  );
}
