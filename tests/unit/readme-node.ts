// A throwaway Node project in which the package README's examples run as a user's code would:
// `import ... from 'asub'` resolves through node_modules/asub (a link to the built package), the
// `js node` block is the module load.mjs that every other example imports first, and each example
// is a file of its own run by a fresh `node`.

import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { type Block, checksPath, pkgDir, type RunRecord, recordOf } from './readme-blocks';

export interface NodeProject {
  readonly dir: string;
  /** Writes `name` (code as given) into the project; returns its path. */
  write(name: string, code: string): string;
  /** Runs `node file`; its exit status, output and the record its checks printed. */
  run(file: string): { status: number | null; stdout: string; stderr: string; record: RunRecord | null };
  remove(): void;
}

/** A project with the package linked as `asub` and the checks' module beside the examples. */
export function nodeProject(): NodeProject {
  const dir = mkdtempSync(join(tmpdir(), 'asub-readme-'));
  mkdirSync(join(dir, 'node_modules'));
  symlinkSync(pkgDir, join(dir, 'node_modules', 'asub'), 'dir');
  copyFileSync(checksPath, join(dir, 'readme-checks.js'));
  const write = (name: string, code: string) => {
    const path = join(dir, name);
    writeFileSync(path, code);
    return path;
  };
  return {
    dir,
    write,
    run(file) {
      const r = spawnSync(process.execPath, [file], { cwd: dir, encoding: 'utf8', timeout: 180_000 });
      return { status: r.status, stdout: r.stdout, stderr: r.stderr, record: recordOf(r.stdout) };
    },
    remove: () => rmSync(dir, { recursive: true, force: true }),
  };
}

/** The first line of an example after the loader: the checks, then the loaded module's memory. */
export const AFTER_LOADER = "import './readme-checks.js'; import { memory } from './load.mjs';";
/** The same for TypeScript, whose compiler would drop an import of `memory` that is not used. */
export const AFTER_LOADER_TS = "import './readme-checks.js'; import './load.mjs';";

/** The loader block as load.mjs, exporting the `memory` it defines to the examples after it. */
export function writeLoader(project: NodeProject, loader: Block): void {
  project.write('load.mjs', `${loader.code}\nexport { memory };\n`);
}
