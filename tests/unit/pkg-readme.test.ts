// The wasm package's README (core-rs/README.md, what npm shows) runs as written: every JavaScript
// example in Node against the built package, the TypeScript example compiled and run, each line's
// stated value checked (readme-blocks.ts says how). The page, worker and Vite examples run in
// Chromium (tests/e2e/pkg-readme.spec.ts); the TypeScript notes and the JSON interfaces are
// checked in pkg-readme-types.test.ts. Also here: what the README's prose promises that no
// example shows (Node's init(), the snapping limit) and that it is the package's README.
// ASUB_PKG=<dir> runs the examples against another build.

import { readFileSync } from 'node:fs';
import ts from 'typescript';
import { afterAll, describe, expect, it } from 'vitest';
import { type Block, readmeBlocks, readmePath, root, runnable } from './readme-blocks';
import { AFTER_LOADER, AFTER_LOADER_TS, nodeProject, writeLoader } from './readme-node';

const blocks = readmeBlocks();
const readme = readFileSync(readmePath, 'utf8');
const project = nodeProject();
const loader = blocks.find((b) => b.lang === 'js' && b.tag === 'node');
if (loader) writeLoader(project, loader);

afterAll(() => project.remove());

/** Runs `code` (a block's, made runnable) in Node; fails with what Node printed on an error. */
function runInNode(block: Block, code: string, checks: number, name: string): void {
  const r = project.run(project.write(name, code));
  if (r.status !== 0) throw new Error(`README line ${block.line}: node exited ${r.status}\n${r.stderr}`);
  expect(r.record, 'the example ran to its end').not.toBeNull();
  expect(r.record?.failures).toEqual([]);
  expect(r.record?.checks, 'every check the example states ran').toBe(checks);
}

describe('the package README', () => {
  it('has only blocks that a test runs, or shell commands', () => {
    const kinds = new Set(blocks.map((b) => `${b.lang} ${b.tag}`.trim()));
    const known = ['js', 'js node', 'js browser', 'js vite', 'js worker', 'ts', 'ts types', 'html', 'json', 'sh'];
    expect([...kinds].filter((k) => !known.includes(k))).toEqual([]);
    expect(blocks.filter((b) => b.lang === 'js' && b.tag === 'node')).toHaveLength(1);
  });

  it('links only to its own headings: no repository URL exists, and relative links break on npm', () => {
    const slug = (heading: string) =>
      heading
        .toLowerCase()
        .replace(/[^\p{L}\p{N}\s-]/gu, '')
        .trim()
        .replace(/\s/g, '-');
    const headings = new Set([...readme.matchAll(/^#{1,6} (.+)$/gm)].map((m) => slug(m[1])));
    const prose = readme.replace(/^```[\s\S]*?^```$/gm, '').replace(/`[^`\n]*`/g, '');
    const targets = [...prose.matchAll(/\]\(([^)]*)\)/g)].map((m) => m[1]);
    expect(targets.length).toBeGreaterThan(0);
    for (const target of targets) {
      expect(target.startsWith('#'), `link to ${target}`).toBe(true);
      expect(headings.has(target.slice(1)), `heading for ${target}`).toBe(true);
    }
  });

  it('is the package README, and the package names no made-up repository', () => {
    const manifest = readFileSync(`${root}core-rs/Cargo.toml`, 'utf8');
    const pkg = manifest.slice(manifest.indexOf('[package]'), manifest.indexOf('\n[', 1));
    expect(pkg).toMatch(/^readme = "README\.md"$/m);
    expect(pkg).not.toMatch(/^repository\s*=/m);
  });
});

describe('the README examples in Node', () => {
  for (const block of blocks.filter((b) => b.lang === 'js' && b.tag === '')) {
    it(`runs the example at line ${block.line}`, () => {
      const { code, checks } = runnable(block, AFTER_LOADER);
      expect(checks, 'an example states what it gives').toBeGreaterThan(0);
      runInNode(block, code, checks, `example-${block.line}.mjs`);
    }, 180_000);
  }

  for (const block of blocks.filter((b) => b.lang === 'ts' && b.tag === '')) {
    it(`compiles and runs the TypeScript example at line ${block.line}`, () => {
      const { code, checks } = runnable(block, AFTER_LOADER_TS);
      const options = { target: ts.ScriptTarget.ES2022, module: ts.ModuleKind.ESNext };
      const js = ts.transpileModule(code, { compilerOptions: options, reportDiagnostics: true });
      expect(js.diagnostics ?? []).toEqual([]);
      runInNode(block, js.outputText, checks, `example-${block.line}.mjs`);
    }, 60_000);
  }

  it('the Node loader instantiates the module and names its memory', () => {
    const check = `\n__check(memory instanceof WebAssembly.Memory, true, ${loader?.line});`;
    const { code } = runnable(
      { line: 1, lang: 'js', tag: '', code: `${loader?.code}${check}` },
      "import './readme-checks.js';",
    );
    runInNode(loader as Block, code, 1, 'loader.mjs');
  });

  it("init() without arguments fails in Node, as the README says (Node's fetch reads no file: URL)", () => {
    const file = project.write('init.mjs', "import init from 'asub';\nawait init();\n");
    const r = project.run(file);
    expect(r.status).not.toBe(0);
    expect(r.stderr).toMatch(/TypeError: fetch failed/);
  });

  it('snaps the decimals of masks of at most 256 coefficients, as "Budgets and limits" says', () => {
    // 2/255 and 2/257 to 22 digits: sums off the arity by rounding only; 0.005 sums to 2 exactly.
    const code = [
      "import { UserMask } from 'asub';",
      'const mask = (n, c) => new UserMask(2, Array.from({ length: n }, () => c));',
      "__check(JSON.parse(mask(255, '0.0078431372549019607843').snapped()).normalised, true, 0);",
      "__throws(() => mask(257, '0.0077821011673151750973'), 'too large to snap (at most 256)', 0);",
      "__check(mask(400, '0.005').snapped(), undefined, 0);",
    ].join('\n');
    const made = runnable({ line: 2, lang: 'js', tag: '', code }, AFTER_LOADER);
    runInNode(loader as Block, made.code, 3, 'snapping.mjs');
  });
});
