/**
 * The lab's measuring code, DOM-free: shared by the page (in Web Workers) and
 * `npm run bench -- lab`. See docs/lab.md.
 */
export * from './stats';
export * from './rays';
export * from './exact';
export * from './reference';
export * from './closed';
export * from './accuracy';
export * from './scenes';
export * from './measure';
export * from './pareto';
export * from './recommend';
export * from './table';
export * from './frame';
export * from './configs';
export * from './workloads';
export * from './shared';
export * from './tile-worker';
