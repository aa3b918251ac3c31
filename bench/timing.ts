// Timing for the bench scripts: contenders taking turns round by round after a timed warm-up,
// medians, and ratios paired round by round (see timeTogether and pairedRatio).

export const RUNS = Number(process.env.BENCH_RUNS ?? 7);

export function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/** Median seconds of `runs` calls after the warm-up. */
export async function time(fn: () => unknown, runs = RUNS): Promise<number> {
  return median((await timeTogether({ fn }, runs)).fn);
}

/**
 * How many times faster `fast` ran than `slow`: the median of the rounds' ratios. The two ran back
 * to back in each round, so a round's ratio holds while the machine's speed drifts between rounds
 * (a ratio of the two medians mixes rounds run at different speeds).
 */
export function pairedRatio(fast: readonly number[], slow: readonly number[]): number {
  return median(fast.map((t, i) => slow[i] / t));
}

/** Warm-up: at least this long and two rounds (see timeTogether). */
export const WARM_UP_MS = Number(process.env.BENCH_WARM_UP_MS ?? 1500);

/**
 * Seconds of each contender in each of `runs` rounds, after the warm-up; every round times each
 * contender once, in turn. The machine's speed drifts (a shared VM runs twice as fast at some
 * minutes as at others), and taking turns lets the drift hit every contender alike, so that the
 * ratios hold even when the absolute figures move. A contender that returns a promise (the native
 * core, in a process of its own) times itself and resolves to its seconds.
 *
 * The warm-up lasts WARM_UP_MS, not a number of calls: V8 runs wasm first in its baseline compiler
 * and moves a function to the optimizing one in the background once it is hot, which for the large
 * kernels took 10 to 16 calls (50-80 ms) here. After two warm-up calls the timed runs were then
 * partly baseline code, about half as fast, and where the switch fell varied from run to run.
 */
export async function timeTogether<K extends string>(
  contenders: Record<K, () => unknown>,
  runs = RUNS,
): Promise<Record<K, number[]>> {
  const names = Object.keys(contenders) as K[];
  const times = Object.fromEntries(names.map((k) => [k, [] as number[]])) as Record<K, number[]>;
  const start = performance.now();
  let warm = 0;
  while (warm < 2 || performance.now() - start < WARM_UP_MS) {
    for (const k of names) await contenders[k]();
    warm++;
  }
  for (let round = 0; round < runs; round++) {
    for (const k of names) {
      const t0 = performance.now();
      const result = contenders[k]();
      const seconds = result instanceof Promise ? ((await result) as number) : (performance.now() - t0) / 1000;
      times[k].push(seconds);
    }
  }
  return times;
}
