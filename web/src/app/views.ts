// The views the shell can show, each built on first use inside its own section. The 2D playground
// makes its own element and is built by main.ts (it owns the keyboard shortcuts).

import { mountScalingView } from '../scaling';
import { mountSpaceApp } from '../space';
import type { ViewName } from '../state/state';
import type { ViewFactory } from '../state/view';

export { VIEW_LABELS } from '../state/state';
export type { MountedView, ViewContext, ViewFactory } from '../state/view';

const FACTORIES: Partial<Record<ViewName, ViewFactory>> = {
  '3d': (el, { store, actions }) => mountSpaceApp(el, store, actions),
  scaling: mountScalingView,
};

export function viewFactory(name: ViewName): ViewFactory | undefined {
  return FACTORIES[name];
}
