// The fenced code blocks of a README and the checks their comments state, so that tests run every
// example of the wasm package's README (core-rs/README.md) as it is written and the README cannot
// rot. Used by tests/unit/pkg-readme.test.ts (Node, TypeScript) and tests/e2e/pkg-readme.spec.ts
// (a page, a worker, Vite).
//
// A block's info string is a language and a tag: `js` (Node, after the `js node` block that loads
// the module), `js node`, `js browser`, `js vite`, `js worker`, `ts` (compiled and run like `js`),
// `ts types` (the JSON interfaces), `html`, `json`, `sh`. A comment at the end of a line states
// what the line gives:
//
//   expr; // => value          deep equality (`Float64Array [1, 2]` for a typed array)
//   const x = expr; // => value   the same, of x
//   expr; // ≈ 0.5500          equal to the digits shown
//   expr; // throws: text      throws an Error whose message contains the text

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export const root = fileURLToPath(new URL('../../', import.meta.url));
export const readmePath = `${root}core-rs/README.md`;
/** The built package the examples run against (ASUB_PKG=<dir> for another build). */
export const pkgDir = process.env.ASUB_PKG ?? `${root}core-rs/pkg`;
/** The checks' globals (`__check`, ...), a module each instrumented example imports first. */
export const checksPath = fileURLToPath(new URL('./readme-checks.js', import.meta.url));

export interface Block {
  /** `js`, `ts`, `html`, `json`, `sh`. */
  readonly lang: string;
  /** The rest of the info string: `node`, `browser`, `vite`, `worker`, `types`, or empty. */
  readonly tag: string;
  /** README line (1-based) of the block's first line of code. */
  readonly line: number;
  readonly code: string;
  /** The file a first-line comment names (`// refine.worker.js`), if any. */
  readonly file?: string;
}

/** Every fenced block of `markdown`, in order. */
export function codeBlocks(markdown: string): Block[] {
  const lines = markdown.split('\n');
  const blocks: Block[] = [];
  for (let i = 0; i < lines.length; i++) {
    const open = /^```(\S+)\s*(.*)$/.exec(lines[i]);
    if (!open) continue;
    const end = lines.findIndex((l, j) => j > i && /^```\s*$/.test(l));
    if (end < 0) throw new Error(`README line ${i + 1}: the block is not closed`);
    const code = lines.slice(i + 1, end).join('\n');
    const file = /^\/\/ ([\w.-]+\.js)$/.exec(lines[i + 1] ?? '')?.[1];
    blocks.push({ lang: open[1], tag: open[2].trim(), line: i + 2, code, file });
    i = end;
  }
  return blocks;
}

/** The blocks of the package README. */
export function readmeBlocks(): Block[] {
  return codeBlocks(readFileSync(readmePath, 'utf8'));
}

const CHECK = /^(\s*)(.*?);\s*\/\/ (=>|≈|throws:) (.+)$/;
const DECLARED = /^(?:const|let|var) ([A-Za-z_$][\w$]*) = /;
const TYPED = /^(Float64Array|Uint32Array) (\[.*\])$/;

/** The expected value of a `// =>` comment as a JavaScript expression. */
function expected(text: string): string {
  const typed = TYPED.exec(text);
  return typed ? `new ${typed[1]}(${typed[2]})` : `(${text})`;
}

/** One line with its stated check made a call of the checks' globals. */
function instrumentLine(text: string, line: number): string | null {
  const m = CHECK.exec(text);
  if (!m) return null;
  const [, indent, code, kind, stated] = m;
  const declared = DECLARED.exec(code)?.[1];
  if (kind === 'throws:') {
    if (declared) throw new Error(`README line ${line}: a declaration cannot throw as a check`);
    return `${indent}__throws(() => { ${code}; }, ${JSON.stringify(stated.trim())}, ${line});`;
  }
  const before = declared ? `${code}; ` : '';
  const actual = declared ?? `(${code})`;
  if (kind === '≈') return `${indent}${before}__near(${actual}, ${JSON.stringify(stated.trim())}, ${line});`;
  return `${indent}${before}__check(${actual}, ${expected(stated.trim())}, ${line});`;
}

export interface Instrumented {
  /** The block with every stated check made a call, line for line. */
  readonly code: string;
  /** How many checks it states: a run must make exactly that many. */
  readonly checks: number;
}

/** The block's code with its stated checks made calls (same line count, so lines map back). */
export function instrument(block: Block): Instrumented {
  let checks = 0;
  const lines = block.code.split('\n').map((text, i) => {
    const made = instrumentLine(text, block.line + i);
    if (made === null) return text;
    checks++;
    return made;
  });
  return { code: lines.join('\n'), checks };
}

/**
 * A runnable module: `header` (imports, on one line) on the first line, the block's code from its
 * README line on (so a stack trace's line is the README's), then `__done()`.
 */
export function runnable(block: Block, header: string): Instrumented {
  const { code, checks } = instrument(block);
  const padding = '\n'.repeat(Math.max(1, block.line - 1));
  return { code: `${header}${padding}${code}\n__done();\n`, checks };
}

/** What a run reported through `__done()`. */
export interface RunRecord {
  readonly checks: number;
  readonly failures: string[];
}

/** The record a Node run printed after its marker, or null when it printed none. */
export function recordOf(stdout: string): RunRecord | null {
  const at = stdout.lastIndexOf('__README__');
  return at < 0 ? null : (JSON.parse(stdout.slice(at + '__README__'.length).split('\n')[0]) as RunRecord);
}
