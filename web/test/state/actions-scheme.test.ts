// Actions.setScheme's refusals say what stays drawn: the family's scheme, or the mask drawn instead.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { Actions } from '../../src/state/actions';
import { DEFAULT_STATE } from '../../src/state/state';
import { Store } from '../../src/state/store';

const root = fileURLToPath(new URL('../../../', import.meta.url));
beforeAll(() => {
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

const TENSION = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };

describe('a scheme the family has not', () => {
  it('names the family scheme the picture still shows', () => {
    const store = new Store({ ...DEFAULT_STATE, points: 4, arity: 4 }, () => 0);
    const why = new Actions(store).setScheme(3, 4);
    expect(why).toMatch(/^No such scheme: .*\. The picture still shows the 4-point scheme with a = 4\.$/);
    expect(store.get().points).toBe(4);
  });
  it('with a mask drawn, says the views draw the mask, not that the picture shows the family', () => {
    const store = new Store({
      ...DEFAULT_STATE,
      points: 4,
      arity: 4,
      userMask: TENSION,
      paramValue: '1/16',
      source: 'mask',
    });
    const why = new Actions(store).setScheme(3, 4);
    expect(why).toContain(
      'The family stays the 4-point scheme with a = 4; every view draws your mask (a = 2, w = 1/16).',
    );
    expect(why).not.toContain('The picture still shows');
  });
});
