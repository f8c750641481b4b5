/** The widgets of the lecture's section 9 (trees laid out for the cache); importing this module registers them. */
export { zgridWidget } from './zgrid';
// Loaded on its own when shown, since it needs three.js (OWN_CHUNKS in ../widget.ts): memory.ts.
