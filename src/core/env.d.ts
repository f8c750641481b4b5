/**
 * What src/core may use of its environment, declared by hand: the core is
 * compiled without the DOM library and without Node's types (src/core/tsconfig.json),
 * so that it runs alike in Node, in the page and in Web Workers. Both have these.
 */
declare const performance: { now(): number };
