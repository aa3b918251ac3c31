// The 3D view of space curves (Figs. 5 and 6): its state, codec and mounting in the app.
export { sampleControlPoints } from './curves';
export { spaceCodec } from './space-url';
export { PRESET_SCHEMES } from './state';

/**
 * The view's code (space-app.ts and all it draws with), a chunk of its own: the app loads it the
 * first time the 3D view is shown, and a link to another view never parses it.
 */
export const loadSpaceApp = () => import('./space-app');

export type { PanelFrame, SpacePicture } from './space-picture';
/**
 * The panels as one picture for the SVG and PNG exports (space-picture.ts and the drawing it
 * shares with the screen), loaded the first time the 3D view is exported.
 */
export const loadSpacePicture = () => import('./space-picture');
