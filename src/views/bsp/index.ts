/** The classic BSP widgets; importing this module registers them. */
export { bspBuildWidget } from './build';
export { bspPainterWidget } from './painter';
export { bspCullWidget } from './cull';
// Loaded on its own when shown, since it needs three.js (OWN_CHUNKS in ../widget.ts): three-d.ts.
