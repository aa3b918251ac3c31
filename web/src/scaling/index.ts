// The scaling-function view: the plot of the cascade, Tables I/II and the smoothness table.
export { layoutCsv, layoutLatex, userMaskCaption } from './mask-export';
export { familyLayout, maskLayout } from './mask-layout';
export { scalingCodec } from './scaling-url';
export { type ShownPlot, shownPlot } from './shown-plot';

/** The view's code, a chunk of its own: loaded the first time the scaling view is shown. */
export const loadScalingView = () => import('./scaling-view');
