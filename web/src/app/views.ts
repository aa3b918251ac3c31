// The views the shell can show, each built on first use inside its own section, from code loaded
// then (a chunk of its own: a link to one view does not parse the others). The 2D playground makes
// its own element and is loaded and built by main.ts (it owns the Delete key of its selected point).

import { loadScalingView } from '../scaling';
import { loadSpaceApp } from '../space';
import type { ViewName } from '../state/state';
import type { ViewFactory } from '../state/view';

export { VIEW_LABELS } from '../state/state';
export type { MountedView, ViewContext, ViewFactory } from '../state/view';

const LOADERS: Partial<Record<ViewName, () => Promise<ViewFactory>>> = {
  '3d': async () => {
    const { mountSpaceApp } = await loadSpaceApp();
    return (el, { store, actions }) => mountSpaceApp(el, store, actions);
  },
  scaling: async () => (await loadScalingView()).mountScalingView,
};

/** Loads the code of the view `name` and gives what builds it (undefined: no such view here). */
export function viewLoader(name: ViewName): (() => Promise<ViewFactory>) | undefined {
  return LOADERS[name];
}
