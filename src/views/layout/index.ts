/** The widgets of the lecture's section 9 (trees laid out for the cache); importing this module registers them. */
export { memoryWidget } from './memory';
export { zgridWidget } from './zgrid';
