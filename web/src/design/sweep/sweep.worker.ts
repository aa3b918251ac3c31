// The sweep worker: the certified analysis at each value of the parameter, off the main thread, with
// a message after each value (the progress bar) and after each located class boundary.

import { smoothnessAt } from '../../core/schemes';
import { loadCore } from '../../core/wasm';
import { readRational } from '../../ui/rational';
import { pointOfSmoothness } from './sweep-point';
import type { FromSweepWorker, SweepRequest } from './sweep-protocol';
import { runSweep, sweepProblem } from './sweep-run';

const ready = loadCore();
const post = (m: FromSweepWorker): void => (self as unknown as Worker).postMessage(m);
ready.then(
  () => post({ type: 'ready' }),
  () => undefined,
);

function run(m: SweepRequest): void {
  const lo = readRational(m.lo);
  const hi = readRational(m.hi);
  const problem = sweepProblem(lo, hi, m.count);
  if (problem || !lo || !hi) {
    post({ type: 'error', id: m.id, message: problem ?? 'no range' });
    return;
  }
  const spec = { arity: m.arity, coefficients: m.coefficients, first: m.first };
  const start = performance.now();
  let valuesMs = 0;
  // One core object (at the first value) answers for every value.
  runSweep((value) => pointOfSmoothness(() => smoothnessAt(spec, value, m.lo)), lo, hi, m.count, {
    onPoint: (point, done, total) => {
      if (done === total) valuesMs = performance.now() - start;
      post({ type: 'point', id: m.id, point, done, total });
    },
    onBoundary: (boundary) => post({ type: 'boundary', id: m.id, boundary }),
  });
  post({ type: 'done', id: m.id, valuesMs, ms: performance.now() - start });
}

self.addEventListener('message', (e: MessageEvent<SweepRequest>) => {
  const m = e.data;
  if (m.type !== 'sweep') return;
  ready.then(
    () => {
      try {
        run(m);
      } catch (err) {
        post({ type: 'error', id: m.id, message: err instanceof Error ? err.message : String(err) });
      }
    },
    (err: unknown) =>
      post({
        type: 'error',
        id: m.id,
        message: `the WebAssembly core could not be loaded in the worker: ${String(err)}`,
      }),
  );
});
