// The sweep's findings in words, for the list of boundaries, the plot's tooltips and the status
// line. A change of the certified class is worded as a class boundary only when it is proven on
// both sides (sweep-class.ts); where one side leaves the class open it says where the proof ends
// and what is left open there, with that side's Hölder bounds.

import { type ClassKind, classKind } from './sweep-class';
import { MAX_BISECTION_STEPS, type SweepBoundary, type SweepPoint } from './sweep-run';

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** "C¹", "C¹²"; "not C⁰" below 0 (the class word of a certified continuity). */
export const classWord = (c: number): string =>
  c < 0 ? 'not C⁰' : `C${[...String(c)].map((d) => SUPERSCRIPT[Number(d)]).join('')}`;

/** What a region of one kind and certified continuity is, in words. */
export function regionName(continuity: number, kind: ClassKind): string {
  if (kind === 'none') return 'no analysis';
  const next = classWord(continuity + 1);
  if (kind === 'settled') return continuity < 0 ? 'not C⁰' : `${classWord(continuity)}, not ${next}`;
  const proven = continuity < 0 ? 'nothing proven' : `${classWord(continuity)} proven`;
  return `${proven}, ${next} neither proven nor refuted`;
}

/** Hölder bounds as "[0.9927, 1.0028]": 4 decimals, or more when those would not tell them apart. */
function boundsText(lo: number | null, hi: number | null): string {
  if (lo === null || hi === null) return 'a bound not finite';
  const digits = Math.round(lo * 1e4) === Math.round(hi * 1e4) ? 12 : 4;
  return `[${lo.toFixed(digits)}, ${hi.toFixed(digits)}]`;
}

/** Why the bounds at `p` stay apart, when the analysis says. */
const whyOpen = (p: SweepPoint): string =>
  p.stoppedEarly ? '; the analysis ran out of time' : p.workLimited ? '; the search used its whole work' : '';

/** A side that leaves C^m open, in words: its bounds, or that it has no analysis. */
function openSide(p: SweepPoint, m: number): string {
  if (classKind(p) === 'none' && p.error !== null) return `there is no analysis (at ${p.value}: ${p.error})`;
  return (
    `${classWord(m)} is neither proven nor refuted ` +
    `(at ${p.value}: Hölder bounds ${boundsText(p.holderLower, p.holderUpper)}${whyOpen(p)})`
  );
}

/** A side of a proven change: its class, and what it leaves open if anything. */
function sideWord(p: SweepPoint): string {
  const kind = classKind(p);
  return kind === 'settled' ? classWord(p.continuity) : regionName(p.continuity, kind);
}

/** The bracket's ends as doubles, and the note when its bisection stopped before 1e-4. */
const bracket = (b: SweepBoundary): string =>
  `(${b.lowX.toFixed(5)}…${b.highX.toFixed(5)})` +
  (b.withinTolerance ? '' : ` (not narrowed to 1e-4: ${MAX_BISECTION_STEPS} values analysed)`);

/**
 * A located change of the certified class in words: "C¹ | C⁰ between 3157/16384 and 1579/8192
 * (…)" for a proven class boundary; else where the proof of C^m ends and what is open beyond it,
 * "C¹ proven from 3/5120; below it, C¹ is neither proven nor refuted (at 1/2048: Hölder bounds
 * [0.9927, 1.0028]; …): where the proof ends, not a class boundary, between 1/2048 and 3/5120 (…)"
 * (the 4-point scheme near 0, as an earlier core's bounds left it).
 */
export function boundaryText(b: SweepBoundary): string {
  if (b.proven) return `${sideWord(b.atLow)} | ${sideWord(b.atHigh)} between ${b.low} and ${b.high} ${bracket(b)}`;
  const m = Math.max(b.below, b.above);
  const up = b.above > b.below;
  const [where, beyond, other] = up ? [`from ${b.high}`, 'below', b.atLow] : [`up to ${b.low}`, 'above', b.atHigh];
  return (
    `${classWord(m)} proven ${where}; ${beyond} it, ${openSide(other, m)}: where the proof ends, ` +
    `not a class boundary, between ${b.low} and ${b.high} ${bracket(b)}`
  );
}

/** The status line's count: how many changes were found, and how many are proven class boundaries. */
export function boundaryCount(boundaries: readonly SweepBoundary[]): string {
  const open = boundaries.filter((b) => !b.proven).length;
  const n = boundaries.length;
  if (open === 0) return `${n} class boundaries located`;
  const proven = n - open;
  return (
    `${n} changes of the certified class located: ${proven} proven class ` +
    `${proven === 1 ? 'boundary' : 'boundaries'}, ${open} where only what the analysis proves changes`
  );
}
