// The TypeScript side of the wasm package's README (core-rs/README.md): its TypeScript example and
// its JSON interfaces compile under the tsconfig it recommends, against the package's asub.d.ts;
// what its TypeScript notes say about the `lib` setting holds; and the interfaces are the
// contract: the JSON the module returns, for masks chosen to reach every field and every null,
// is assigned to them and compiles (so no field is missing, extra or of another type), and every
// field they declare occurs in that output. ASUB_PKG=<dir> checks another build.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import ts from 'typescript';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Block, pkgDir, readmeBlocks, root, runnable } from './readme-blocks';
import { nodeProject } from './readme-node';

type Wasm = typeof import('../../core-rs/pkg/asub.js');

const blocks = readmeBlocks();
const only = (lang: string, tag: string): Block => {
  const found = blocks.filter((b) => b.lang === lang && b.tag === tag);
  if (found.length !== 1) throw new Error(`the README has ${found.length} \`${lang} ${tag}\` blocks, not one`);
  return found[0];
};
const interfaces = only('ts', 'types');
/** The compilerOptions of the README's tsconfig snippet. */
const recommended = JSON.parse(only('json', '').code).compilerOptions as { lib: string[] };
const project = nodeProject();

afterAll(() => project.remove());

/** The checks' globals, declared on the first line of a compiled example (so lines map back). */
const DECLARED_CHECKS =
  'declare function __check(actual: unknown, expected: unknown, line: number): void; ' +
  'declare function __near(actual: unknown, text: string, line: number): void; ' +
  'declare function __throws(run: () => unknown, text: string, line: number): void; ' +
  'declare function __done(): void;';

/** Parsed declaration files (the standard libraries, asub.d.ts), shared by the compilations. */
const parsed = new Map<string, ts.SourceFile>();

/** A compiler host that parses each declaration file once (lib.dom.d.ts alone takes a second). */
function cachedHost(options: ts.CompilerOptions): ts.CompilerHost {
  const host = ts.createCompilerHost(options);
  const read = host.getSourceFile.bind(host);
  host.getSourceFile = (name, version, onError) => {
    if (!name.endsWith('.d.ts')) return read(name, version, onError);
    const key = `${name}:${JSON.stringify(version)}`;
    const hit = parsed.get(key) ?? read(name, version, onError);
    if (hit) parsed.set(key, hit);
    return hit;
  };
  return host;
}

/** The errors of compiling `files` (written into the project) with the README's options and `options`. */
function compile(files: Record<string, string>, options: Record<string, unknown>): string[] {
  const base = { target: 'ES2022', module: 'ESNext', moduleResolution: 'Bundler', strict: true, noEmit: true };
  // skipDefaultLibCheck: TypeScript's own lib files are not what is tested (checking lib.dom.d.ts
  // took seconds per compilation); asub.d.ts and the README's code still are.
  const json = { ...base, types: [], skipLibCheck: false, skipDefaultLibCheck: true, ...options };
  const converted = ts.convertCompilerOptionsFromJson(json, project.dir);
  expect(converted.errors.map((e) => ts.flattenDiagnosticMessageText(e.messageText, '\n'))).toEqual([]);
  const paths = Object.entries(files).map(([name, code]) => project.write(name, code));
  const program = ts.createProgram(paths, converted.options, cachedHost(converted.options));
  return ts.getPreEmitDiagnostics(program).map((d) => {
    const where = d.file ? `${d.file.fileName}:${d.file.getLineAndCharacterOfPosition(d.start ?? 0).line + 1}` : '';
    return `${where} TS${d.code}: ${ts.flattenDiagnosticMessageText(d.messageText, '\n')}`;
  });
}

describe('the package README in TypeScript', () => {
  it('its TypeScript example and JSON interfaces compile under the tsconfig it recommends', () => {
    const files: Record<string, string> = { 'interfaces.ts': interfaces.code };
    for (const block of blocks.filter((b) => b.lang === 'ts' && b.tag === '')) {
      files[`example-${block.line}.ts`] = runnable(block, DECLARED_CHECKS).code;
    }
    expect(compile(files, { lib: recommended.lib })).toEqual([]);
  }, 60_000);

  it('asub.d.ts needs Symbol.dispose, as its notes say, and each fix they give compiles it', () => {
    const use = [
      "import init, { Scheme } from 'asub';",
      'export const ready = init();',
      'export const make = () => new Scheme(3, 3);',
    ].join('\n');
    const stopped = compile({ 'lib-check.ts': use }, { lib: ['ES2022', 'DOM'] });
    expect(stopped.length).toBeGreaterThan(0);
    expect(stopped.every((e) => /asub\.d\.ts:\d+ TS2550: Property 'dispose' does not exist/.test(e))).toBe(true);
    const fixes = [
      { lib: recommended.lib },
      { lib: ['ESNext', 'DOM'] },
      { lib: ['ES2022', 'DOM'], types: ['node'], typeRoots: [`${root}node_modules/@types`] },
      { lib: ['ES2022', 'DOM'], skipLibCheck: true },
      { lib: ['ES2022', 'WebWorker', 'esnext.disposable'] },
    ];
    for (const fix of fixes) expect(compile({ 'lib-check.ts': use }, fix), JSON.stringify(fix)).toEqual([]);
    const using = [
      "import { Scheme } from 'asub';",
      'export function name() {',
      '  using s = new Scheme(3, 3);',
      '  return s.name();',
      '}',
    ].join('\n');
    const skipOnly = compile({ 'using-check.ts': using }, { lib: ['ES2022', 'DOM'], skipLibCheck: true });
    expect(skipOnly.length, '`using` without the library').toBeGreaterThan(0);
    expect(compile({ 'using-check.ts': using }, { lib: recommended.lib })).toEqual([]);
  }, 120_000);
});

describe('the JSON interfaces of the package README', () => {
  let samples: [type: string, json: string][] = [];

  beforeAll(async () => {
    const w = (await import(/* @vite-ignore */ `${pathToFileURL(pkgDir).href}/asub.js`)) as Wasm;
    w.initSync({ module: readFileSync(join(pkgDir, 'asub_bg.wasm')) });
    const tension = ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'];
    const d4 = ['0.68301270189221932', '1.1830127018922193', '0.31698729810778068', '-0.18301270189221932'];
    const analysis = (make: () => { analyze(): string; free(): void }) => {
      const made = make();
      const json = made.analyze();
      made.free();
      return json;
    };
    const at = (value: string) => new w.UserMask(2, tension, undefined, value);
    const sweep = at('1/16');
    const broken = new w.UserMask(2, ['w', '1', '1'], 0, '0');
    const snapped = new w.UserMask(2, d4, 0);
    samples = [
      ['AnalysisReport', analysis(() => new w.Scheme(3, 3))],
      ['AnalysisReport', analysis(() => new w.Scheme(4, 2))],
      ['AnalysisReport', analysis(() => new w.UserMask(2, ['1/4', '3/4', '3/4', '1/4']))],
      ['AnalysisReport', analysis(() => at('1/16'))],
      // Bounds that overflow (null), and a value beyond the range of a number.
      ['AnalysisReport', analysis(() => at('1e308'))],
      ['AnalysisReport', analysis(() => at('1e400'))],
      ['AnalysisReport', analysis(() => new w.UserMask(2, d4, 0))],
      // No sum rule: no smoothness at all; then a window too wide for the analysis.
      ['AnalysisReport', analysis(() => new w.UserMask(2, ['1', '1/2', '1/2'], 0))],
      [
        'AnalysisReport',
        analysis(
          () =>
            new w.UserMask(
              2,
              Array.from({ length: 40 }, () => '0.05'),
            ),
        ),
      ],
      ['Snapped', snapped.snapped() ?? 'undefined'],
      ['Preset[]', w.presets()],
      ['Preset', w.bSplinePreset(3, 2)],
      ['MaskCheck', w.checkMask(2, ['1', '2*', '3'])],
      ['MaskCheck', w.checkMask(2, ['1/2', '1', '1/2'])],
      ['MaskCheck', w.checkMask(2, ['w', '2-2*w', 'w'])],
      ['MaskCheck', w.checkMask(2, ['w', 'v', '1'])],
      ['MaskCheck', w.checkMask(2, [])],
      ['SweepRow', sweep.smoothnessAt('1/16')],
      ['SweepRow', sweep.smoothnessAt('1e400')],
      ['SweepRow', broken.smoothnessAt('1')],
      ['Boundary | null', sweep.boundaryBetween('1/8', '1/4')],
      ['Boundary | null', sweep.boundaryBetween('1/32', '1/16')],
    ];
    for (const made of [sweep, broken, snapped]) made.free();
  }, 120_000);

  it('the output of the module is assignable to them, with no field missing, extra or of another type', () => {
    const types = [...new Set(samples.map(([t]) => t.replace(/\[\]| \| null/g, '')))];
    const lines = [
      `import type { ${types.join(', ')} } from './interfaces';`,
      ...samples.map(([type, json], i) => `export const sample${i}: ${type} = ${json};`),
    ];
    expect(
      compile({ 'interfaces.ts': interfaces.code, 'samples.ts': `${lines.join('\n')}\n` }, { lib: recommended.lib }),
    ).toEqual([]);
  }, 60_000);

  it('a number that is not finite is null, as the README says (the 4-point scheme at w = 1e308)', () => {
    const blown = JSON.parse(samples[4][1]);
    expect(blown.parameter.value_f64).toBe(1e308);
    expect(blown.holder.lower).toBeNull();
    expect(JSON.parse(samples[5][1]).parameter.value_f64, 'w = 1e400 is beyond a number').toBeNull();
  });

  it('every field they declare occurs in that output', () => {
    const declared = new Set<string>();
    const visit = (node: ts.Node) => {
      if (ts.isPropertySignature(node)) declared.add(node.name.getText());
      ts.forEachChild(node, visit);
    };
    visit(ts.createSourceFile('interfaces.ts', interfaces.code, ts.ScriptTarget.ES2022, true));
    const seen = new Set<string>();
    const keys = (value: unknown) => {
      if (Array.isArray(value)) value.forEach(keys);
      else if (value !== null && typeof value === 'object') {
        for (const [k, v] of Object.entries(value)) {
          seen.add(k);
          keys(v);
        }
      }
    };
    for (const [, json] of samples) keys(JSON.parse(json));
    expect(declared.size).toBeGreaterThan(50);
    expect([...declared].filter((name) => !seen.has(name))).toEqual([]);
    expect([...seen].filter((name) => !declared.has(name))).toEqual([]);
  });
});
