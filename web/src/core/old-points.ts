// Which refined points are "old" (kept from the level before), so that the views mark only those
// that really are. Exact, on the core's coefficient texts: a mask that misses interpolation by a
// rounding is not interpolatory, and a rounded test would mark points that moved.

/** A mask as the core holds it after trimming: `coefficients[i]` is `p_{first + i}`, exact text. */
export interface ExactMask {
  readonly arity: number;
  readonly first: number;
  readonly coefficients: readonly string[];
}

/** The exact value of the core's "-7/243", "3", "0" as numerator and denominator; null for other text. */
function rationalOf(text: string): { num: bigint; den: bigint } | null {
  const m = /^(-?\d+)(?:\/(\d+))?$/.exec(text.trim());
  if (!m) return null;
  const den = BigInt(m[2] ?? '1');
  return den === 0n ? null : { num: BigInt(m[1]), den };
}

/**
 * Interpolatory: `p_{a i} = δ_{i0}` in the mask's own indexing (the core's `Mask::is_interpolatory`),
 * so that `P^{L}_{a j} = P^{L-1}_j` and every level keeps the points of the one before.
 */
export function isInterpolatory(m: ExactMask): boolean {
  const a = m.arity;
  if (!Number.isInteger(a) || a < 2) return false;
  const last = m.first + m.coefficients.length - 1;
  if (m.first > 0 || last < 0) return false; // p_0 = 0
  for (let k = Math.ceil(m.first / a) * a; k <= last; k += a) {
    const r = rationalOf(m.coefficients[k - m.first]);
    if (!r) return false;
    if (k === 0 ? r.num !== r.den : r.num !== 0n) return false;
  }
  return true;
}

/**
 * The residue modulo the arity of the old points' indices in level `level` (>= 1) as the core
 * returns it, or null when the mask keeps no points (it is not interpolatory).
 *
 * Closed polygons start at the bi-infinite index 0, where the kept points sit at `a j`. An open
 * polyline refined by a mask keeps the window from `ceil(s_L)`, `2 s_L = (k_min + k_max)(a^L - 1)/(a - 1)`
 * (core-rs/src/refine/phantom.rs), so its old points are the indices `i` with `i + ceil(s_L) ≡ 0`:
 * a mask that is not centred at 0 shifts them.
 */
export function oldPointResidue(m: ExactMask, level: number, closed: boolean): number | null {
  if (!isInterpolatory(m)) return null;
  if (closed || level < 1) return 0;
  const a = BigInt(m.arity);
  const last = m.first + m.coefficients.length - 1;
  const twice = BigInt(m.first + last) * ((a ** BigInt(level) - 1n) / (a - 1n));
  // BigInt division truncates towards zero: that is the ceiling for a negative half.
  const start = twice / 2n + (twice > 0n && twice % 2n !== 0n ? 1n : 0n);
  return Number(((-start % a) + a) % a);
}

/** Whether refined point `index` of level `level` is old, for the residue of {@link oldPointResidue}. */
export function isOldPoint(index: number, arity: number, residue: number | null): boolean {
  return residue !== null && index % arity === residue;
}
