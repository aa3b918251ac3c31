// The checks that the examples of core-rs/README.md state in their comments, as globals that the
// instrumented examples call (see readme-blocks.ts): plain JavaScript, so that the same file runs
// in Node, in a page, and through Vite. Each check records a failure instead of throwing, so one
// run reports every wrong line; `__done` hands the record over (Node: printed on stdout after a
// marker; a page: `globalThis.__readmeResult`).

const record = { checks: 0, failures: [] };

function isTyped(value) {
  return ArrayBuffer.isView(value) && !(value instanceof DataView);
}

/** Deep equality as the README means it: same kind (Array, Float64Array, plain object), same values. */
function same(a, b) {
  if (Object.is(a, b)) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Object.getPrototypeOf(a) !== Object.getPrototypeOf(b)) return false;
  if (Array.isArray(a) || isTyped(a)) {
    return a.length === b.length && Array.prototype.every.call(a, (x, i) => same(x, b[i]));
  }
  const keys = Object.keys(a);
  return keys.length === Object.keys(b).length && keys.every((k) => Object.hasOwn(b, k) && same(a[k], b[k]));
}

function show(value) {
  const plain = (_key, v) => (isTyped(v) ? `${v.constructor.name} [${Array.from(v).join(', ')}]` : v);
  if (value === undefined) return 'undefined';
  try {
    return JSON.stringify(value, plain);
  } catch {
    return String(value);
  }
}

function fail(line, message) {
  record.failures.push(`README line ${line}: ${message}`);
}

globalThis.__check = (actual, expected, line) => {
  record.checks++;
  if (!same(actual, expected)) fail(line, `got ${show(actual)}, the README says ${show(expected)}`);
};

/** `// ≈ 0.5500`: equal to the digits shown (within half a unit of the last one). */
globalThis.__near = (actual, text, line) => {
  record.checks++;
  const decimals = (text.split('.')[1] ?? '').length;
  const ok = typeof actual === 'number' && Math.abs(actual - Number(text)) <= 0.5 * 10 ** -decimals * (1 + 1e-9);
  if (!ok) fail(line, `got ${show(actual)}, the README says about ${text}`);
};

/** `// throws: text`: an Error whose message contains the text. */
globalThis.__throws = (run, text, line) => {
  record.checks++;
  try {
    run();
  } catch (e) {
    if (!(e instanceof Error)) fail(line, `threw ${show(e)}, not an Error`);
    else if (!e.message.includes(text)) fail(line, `threw "${e.message}", the README says it contains "${text}"`);
    return;
  }
  fail(line, `did not throw (the README says it throws "${text}")`);
};

globalThis.__done = () => {
  globalThis.__readmeResult = record;
  if (typeof process !== 'undefined' && process.stdout) process.stdout.write(`\n__README__${JSON.stringify(record)}\n`);
};
