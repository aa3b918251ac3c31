// The core's analysis (Scheme.analyze() / UserMask.analyze(), a JSON string) as typed data, and the
// facts the panel shows, as plain label/value rows.

export interface Analysis {
  readonly points?: number;
  readonly name?: string;
  readonly arity: number;
  readonly first: number;
  readonly last: number;
  readonly coefficients: readonly string[];
  readonly interpolatory: boolean;
  readonly sum_rules: number;
  /** Null without a sum rule (not even constants are generated). */
  readonly generation: number | null;
  /** Null when not even constants are reproduced. */
  readonly reproduction: number | null;
  readonly support: readonly [string, string];
  readonly support_values: readonly [number, number];
  readonly symmetric: boolean;
  readonly centre: string | null;
  /** φ(first + i) = values[i], exact; null unless continuity is proven (cores before it: absent). */
  readonly phi_at_integers?: { readonly first: number; readonly values: readonly string[] } | null;
  // The core writes a bound that is not finite (a joint spectral radius bound that overflowed, as
  // for the tension scheme at w = 1e300) as null, and then `tightness` too.
  readonly holder: {
    readonly lower: number | null;
    readonly upper: number | null;
    readonly tightness: number | null;
    readonly upper_exact: string | null;
  } | null;
  readonly sobolev: number | null;
  readonly continuity: number | null;
  readonly not_continuity: number | null;
  readonly class: string | null;
  readonly upper_assumes_stability: boolean;
  readonly method: { readonly name: string; readonly certificate?: string; readonly differences?: number } | null;
  readonly smoothness_error: string | null;
  /** Milliseconds the smoothness analysis was given (absent from cores before the time budget). */
  readonly budget_ms?: number;
  /** Whether it ran out of them: the bounds hold but more time may narrow them. */
  readonly stopped_early?: boolean;
  /** Whether the search used its whole fixed work in time, the bounds left apart (more time would not help). */
  readonly work_limited?: boolean;
  /** Present when typed decimals were snapped to the nearest exact mask with the sum rules they hold to rounding. */
  readonly snapped?: {
    /** Sum rules the snapped mask satisfies exactly. */
    readonly sum_rules: number;
    /** Sum rules of the mask exactly as typed. */
    readonly sum_rules_as_typed: number;
    /** Whether the typed coefficients did not sum to the arity (the sum a was imposed). */
    readonly normalised?: boolean;
    readonly largest_change: number;
    /** Whether typed zeros and interpolatory taps were kept (false: every coefficient moved). */
    readonly kept_typed_zeros?: boolean;
  } | null;
}

/** Parses the core's JSON; throws on text that is not an analysis (a core bug, not user input). */
export function readAnalysis(json: string): Analysis {
  const a = JSON.parse(json) as Analysis;
  if (typeof a !== 'object' || a === null || typeof a.arity !== 'number' || !Array.isArray(a.support)) {
    throw new Error('the core returned an analysis without arity or support');
  }
  return a;
}

export interface Fact {
  readonly key: string;
  readonly label: string;
  readonly value: string;
  /** A longer explanation (the title attribute). */
  readonly title?: string;
}

/**
 * Four decimals for a bound: enough to tell schemes apart, honest about rounding. An integer is
 * written alone ("2"); any other bound keeps its four decimals ("0.7910", as the CLI and the
 * README's tables print it, not "0.791" beside "0.7909").
 */
export function bound(x: number, direction: 'down' | 'up'): string {
  if (!Number.isFinite(x)) return String(x);
  const f = 1e4;
  // Round outwards so the printed interval still contains the true value.
  const r = direction === 'down' ? Math.floor(x * f + 1e-9) / f : Math.ceil(x * f - 1e-9) / f;
  return Number.isInteger(r) ? String(r === 0 ? 0 : r) : r.toFixed(4);
}

/** A floating-point estimate (the Sobolev exponent) to 4 decimals, rounded to nearest as the CLI does. */
export function estimate(x: number): string {
  return Number.isFinite(x) ? x.toFixed(4) : String(x);
}

export function holderText(h: NonNullable<Analysis['holder']>): string {
  const upper = h.upper_exact ?? (h.upper === null ? null : bound(h.upper, 'up'));
  const lower =
    h.upper_exact !== null && h.tightness === 0 ? h.upper_exact : h.lower === null ? null : bound(h.lower, 'down');
  if (upper === null) return lower === null ? 'no finite bounds' : `≥ ${lower} (no finite upper bound)`;
  if (lower === null) return `≤ ${upper} (no finite lower bound)`;
  return lower === upper ? `${upper} (exact)` : `[${lower}, ${upper}]`;
}

export function tightnessText(
  h: NonNullable<Analysis['holder']>,
  stoppedAfterMs?: number,
  workLimited = false,
): string {
  if (h.tightness === 0) return 'exact: the bounds meet';
  const stopped =
    stoppedAfterMs !== undefined
      ? `; not tight: the analysis stopped after its ${stoppedAfterMs / 1000} s budget (the bounds still hold)`
      : workLimited
        ? '; not tight: the search used all its fixed work (its longest products), more time would not help'
        : '';
  if (h.tightness === null) return `a bound is not finite (the computation overflowed)${stopped}`;
  return (
    `upper − lower = ` +
    `${h.tightness.toExponential(1)}${h.upper_exact ? `; the upper bound ${h.upper_exact} is exact` : ''}${stopped}`
  );
}

/** The budget the analysis ran out of, in milliseconds, or undefined when it finished. */
function stoppedAfter(a: Analysis): number | undefined {
  return a.stopped_early ? (a.budget_ms ?? 0) : undefined;
}

/** The facts of one analysis, in the panel's order. */
export function analysisFacts(a: Analysis): Fact[] {
  const facts: Fact[] = [];
  facts.push({ key: 'class', label: 'Smoothness class', value: a.class ?? 'not determined', title: classTitle(a) });
  if (a.holder) {
    const tightness = tightnessText(a.holder, stoppedAfter(a), a.work_limited === true);
    facts.push({
      key: 'holder',
      label: 'Hölder exponent',
      value: holderText(a.holder),
      title: `lower ${a.holder.lower ?? '−∞'}, upper ${a.holder.upper ?? '∞'}; ${tightness}`,
    });
    facts.push({ key: 'tightness', label: 'Bounds', value: tightness });
  }
  if (a.sobolev !== null)
    facts.push({
      key: 'sobolev',
      label: 'Sobolev exponent (L²)',
      value: estimate(a.sobolev),
      title: String(a.sobolev),
    });
  facts.push({ key: 'interpolatory', label: 'Interpolatory', value: a.interpolatory ? 'yes' : 'no' });
  facts.push({
    key: 'sum-rules',
    label: 'Sum rules',
    value: String(a.sum_rules),
    title: `the symbol has the factor ((1 - z^a)/(1 - z))^${a.sum_rules}`,
  });
  const degree = (d: number | null): string => (d === null ? 'none (not even constants)' : `≤ ${d}`);
  facts.push({ key: 'generation', label: 'Generates polynomials of degree', value: degree(a.generation) });
  facts.push({ key: 'reproduction', label: 'Reproduces polynomials of degree', value: degree(a.reproduction) });
  facts.push({ key: 'support', label: 'Support of φ', value: `[${a.support[0]}, ${a.support[1]}]` });
  const atIntegers = integerValuesText(a);
  if (atIntegers) facts.push(atIntegers);
  facts.push({
    key: 'symmetric',
    label: 'Symmetric',
    value: a.symmetric ? (a.centre !== null ? `yes, about ${a.centre}` : 'yes') : 'no',
  });
  return facts;
}

/**
 * φ at the integers, for a mask that does not interpolate (an interpolating one has φ(j) = δ_j0):
 * "φ(−1), φ(0), φ(1) = 1/6, 2/3, 1/6", where a control point's limit lies as a stencil.
 */
function integerValuesText(a: Analysis): Fact | null {
  const phi = a.phi_at_integers;
  if (a.interpolatory || !phi || phi.values.length === 0) return null;
  const at = (i: number): string => `φ(${String(phi.first + i).replace('-', '−')})`;
  const args =
    phi.values.length <= 3 ? phi.values.map((_, i) => at(i)).join(', ') : `${at(0)} … ${at(phi.values.length - 1)}`;
  return {
    key: 'phi-at-integers',
    label: 'φ at the integers',
    value: `${args} = ${phi.values.join(', ')}`,
    title: 'exact; the limit curve at control point k is the sum over j of φ(j) p_(k−j)',
  };
}

function classTitle(a: Analysis): string {
  if (a.smoothness_error) return `the smoothness could not be computed: ${a.smoothness_error}`;
  const parts: string[] = [];
  if (a.continuity !== null && a.continuity >= 0) parts.push(`C^${a.continuity} is proven by the lower Hölder bound`);
  if (a.not_continuity !== null) parts.push(`not C^${a.not_continuity} is proven by the upper bound`);
  else parts.push('no upper bound proves a limit');
  if (a.upper_assumes_stability) parts.push('the upper bound assumes the integer shifts of φ are stable');
  return parts.join('; ');
}

/** How the numbers were obtained, with references (the "how computed" note). */
export function methodNote(a: Analysis): string {
  const lines = [
    'Hölder exponent: bounds on the joint spectral radius of the a restricted matrices of the difference scheme ' +
      '(Rioul 1992; Daubechies and Lagarias 1992): the lower bound from spectral radii of products, the upper ' +
      'bound from norms of long products ' +
      'or an invariant polytope (Gripenberg 1996; Guglielmi and Protasov). Convergence and C^k from Dyn’s ' +
      'difference-scheme criterion.',
    'Sobolev exponent: the spectral radius of the transition operator on the mask’s autocorrelation (Villemoes 1994).',
    'Sum rules, reproduction and generation: exact rational arithmetic on the symbol.',
  ];
  if (a.method?.certificate) lines.push(`Certificate of the upper bound: ${a.method.certificate}.`);
  if (a.upper_assumes_stability)
    lines.push('For a non-interpolatory mask the upper bound assumes stable integer shifts of φ.');
  return lines.join(' ');
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** "C^1, not C^2" -> "C¹, not C²" for display (the raw text stays in data attributes). */
export function classText(s: string): string {
  return s.replace(/\^(\d+)/g, (_m, d: string) => [...d].map((c) => SUPERSCRIPT[Number(c)]).join(''));
}
