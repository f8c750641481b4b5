/** The regular-grid widgets; importing this module registers them. */
export { gridDdaWidget } from './dda';
export { gridPrecisionWidget } from './precision';
// Loaded on its own when shown, since it needs three.js (OWN_CHUNKS in ../widget.ts): stadium.ts.
