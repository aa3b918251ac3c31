// The 3D view names a drawn mask as every other view does: with its parameter's value, which its
// state carries (it once said "your mask (a = 2)" for every value).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { computeGeometry, type SchemeFactory } from '../../src/space/geometry';
import { presetState } from '../../src/space/state';
import { wasmSchemeFactory } from '../../src/space/view-handle';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

const TENSION = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: null };

describe('the 3D view names the drawn mask', () => {
  it('with its parameter and value, from the wasm core’s factory', () => {
    const g = computeGeometry({ ...presetState('viviani'), mask: { ...TENSION, value: '1/16' } }, wasmSchemeFactory);
    expect(g.schemeError).toBeNull();
    expect(g.schemeName).toBe('your mask (a = 2, w = 1/16)');
  });
  it('with the same name when the scheme cannot be made (the error says why)', () => {
    const refusing: SchemeFactory = () => {
      throw new Error('refused');
    };
    const g = computeGeometry({ ...presetState('viviani'), mask: { ...TENSION, value: '-0.05' } }, refusing);
    expect(g.schemeError).toBe('refused');
    expect(g.schemeName).toBe('your mask (a = 2, w = -0.05)');
  });
});
