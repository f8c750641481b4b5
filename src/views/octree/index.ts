/** The octree widgets; importing this module registers them. */
export { octreeTraversalWidget } from './traversal';
export { quadtreeFiguresWidget } from './figures';
// Loaded on its own when shown, since it needs three.js (OWN_CHUNKS in ../widget.ts): hiz.ts, voxels.ts.
