/** The BVH widgets; importing this module registers them. */
export { bvhTraversalWidget } from './traversal';
export { bvhSpheresWidget } from './spheres';
export { bvhWideWidget } from './wide-node';
// Loaded on its own when shown, since it needs three.js (OWN_CHUNKS in ../widget.ts): frustum.ts, fps.ts.
