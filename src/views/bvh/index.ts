/** The BVH widgets; importing this module registers them. */
export { bvhTraversalWidget } from './traversal';
export { bvhSpheresWidget } from './spheres';
export { bvhFrustumWidget } from './frustum';
export { bvhFpsWidget } from './fps';
export { bvhWideWidget } from './wide-node';
