/** The BIH widgets; importing this module registers them. */
export { bihTraversalWidget } from './traversal';
// Loaded on its own when shown, since it needs three.js (OWN_CHUNKS in ../widget.ts): bart.ts.
