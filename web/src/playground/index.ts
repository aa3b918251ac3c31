// The 2D playground: the editor, its side panel and its part of the URL.

export { bounds } from './editor';
export { Panel } from './panel/panel';
export { PlaneActions } from './plane-actions';
export { planeCodec } from './plane-url';

/**
 * The playground view (the stage, its layers and the editing session), a chunk of its own: loaded
 * the first time the 2D view is shown. The side panel and the actions above are the page's at once.
 */
export const loadPlayground = () => import('./playground-view');
export type { Playground } from './playground-view';
