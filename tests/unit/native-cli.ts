// The native CLI and the loaded wasm module for the tests that compare the two: one place for the
// paths, the CSV conversions and the loading.

import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { initSync } from '../../core-rs/pkg/asub.js';

const root = fileURLToPath(new URL('../../', import.meta.url));
const cli = `${root}target/release/asub`;

/** Runs the native `asub` with `args`, `input` on stdin; returns stdout. */
export function native(args: string[], input = ''): string {
  return execFileSync(cli, args, { input, encoding: 'utf8' });
}

/** Points (dim numbers each) as the CLI's CSV input. */
export function toCsv(coords: ArrayLike<number>, dim: number): string {
  const lines: string[] = [];
  for (let i = 0; i < coords.length; i += dim) {
    lines.push(Array.from({ length: dim }, (_, d) => coords[i + d]).join(','));
  }
  return `${lines.join('\n')}\n`;
}

/** The CLI's CSV output as one flat list of numbers. */
export function fromCsv(text: string): number[] {
  return text
    .trim()
    .split('\n')
    .flatMap((l) => l.split(',').map(Number));
}

/** Loads the wasm build (once per test file) after checking that the native CLI is there too. */
export function loadWasm(): WebAssembly.Memory {
  if (!existsSync(cli)) throw new Error(`native CLI missing at ${cli}: run cargo build --release -p asub`);
  return initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) }).memory;
}
