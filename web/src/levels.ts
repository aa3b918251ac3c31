// The levels of a refinement as the pictures need them. Every level is drawn, but the top one
// holds most of the points (a - 1 of every a), so it is made straight from the lowest level in
// one call: the core then does its last levels in one composite pass, about twice as fast, and
// its points agree with one level at a time to rounding (the original points exactly).

/** What refines: the wasm `Scheme`, or a stand-in in tests. */
export interface LevelRefiner {
  refine(coords: Float64Array, dim: number, levels: number, closed: boolean): Float64Array;
}

/**
 * Extends `levels` (level 0 first, each a flat array of `dim`-coordinate points) up to level
 * `top`: the ones below `top` one level at a time, level `top` from the lowest given level.
 * Pushes as it goes, so when the core refuses a level (its point budget) the levels below stay.
 */
export function pushLevels(scheme: LevelRefiner, levels: Float64Array[], dim: number, top: number, closed: boolean): void {
  if (levels.length === 0) throw new Error('pushLevels needs level 0');
  const from = levels.length - 1;
  while (levels.length < top) levels.push(scheme.refine(levels[levels.length - 1], dim, 1, closed));
  if (levels.length === top) levels.push(scheme.refine(levels[from], dim, top - from, closed));
}
