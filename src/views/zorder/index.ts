/** The Z-order widgets; importing this module registers them. */
export { riddleWidget } from './riddle';
export { rangeWidget } from './range';
export { regionsWidget } from './regions';
export { pitfallWidget } from './pitfall';
// Loaded on its own when shown, since it needs three.js (OWN_CHUNKS in ../widget.ts): curve.ts.
