/**
 * What the traversal widget shows of one recorded BVH walk at a position of
 * the timeline: the event there, the nodes entered and the boxes tested so
 * far, the stack, the closest hit, and the work counted from the events (box
 * tests, triangle tests). A read of the core's events only: every number here
 * is counted from what the traversal recorded, nothing is re-computed.
 */
import type { BvhSkipEvent, BvhStackEvent } from '../../core/bvh';
import { S } from './strings';

export type TrackKind = 'stack' | 'skip';
export type TraversalEvent = BvhStackEvent | BvhSkipEvent;

export interface TrackState {
  /** Events applied (0..length): the position min(step, length) of a lockstep timeline. */
  index: number;
  length: number;
  /** The event at this position, null before the first one. */
  event: TraversalEvent | null;
  /** The node the event is about, -1 for none. */
  current: number;
  /** Nodes gone into: inner nodes whose children were handled, leaves whose triangles were tested. */
  entered: Set<number>;
  /** Every box tested so far: node → did the ray meet it. */
  tested: Map<number, boolean>;
  /** Stack only: popped nodes dropped untested because they start beyond the closest hit. */
  culled: Set<number>;
  /** Stack only: the stack after this event (bottom first) and each entry's entry t. */
  stack: number[];
  stackT: Map<number, number>;
  /** Stack only: the node this event popped. */
  popped: number | null;
  boxTests: number;
  triangleTests: number;
  trianglesTested: Set<number>;
  best: { t: number; triangle: number } | null;
  done: boolean;
  /** Skip only: the node whose skip link this event follows. */
  followed: number | null;
}

export function trackState(events: TraversalEvent[], step: number): TrackState {
  const index = Math.max(0, Math.min(step, events.length));
  const s: TrackState = {
    index, length: events.length, event: index > 0 ? events[index - 1] : null, current: -1,
    entered: new Set(), tested: new Map(), culled: new Set(), stack: [], stackT: new Map(), popped: null,
    boxTests: 0, triangleTests: 0, trianglesTested: new Set(), best: null, done: false, followed: null,
  };
  for (let k = 0; k < index; k++) {
    const e = events[k];
    switch (e.step) {
      case 'root': s.boxTests++; s.tested.set(e.node, e.hit); break;
      case 'visit':
        s.boxTests += 2;
        s.entered.add(e.node);
        s.tested.set(e.left, Number.isFinite(e.tLeft));
        s.tested.set(e.right, Number.isFinite(e.tRight));
        break;
      case 'push': s.stackT.set(e.far, e.tEntry); break;
      case 'pop': if (e.culled) s.culled.add(e.node); break;
      case 'leaf-test': s.triangleTests++; s.entered.add(e.node); s.trianglesTested.add(e.triangle); break;
      case 'hit': s.best = { t: e.t, triangle: e.triangle }; break;
      case 'box-hit': s.boxTests++; s.entered.add(e.node); s.tested.set(e.node, true); break;
      case 'box-miss': s.boxTests++; s.tested.set(e.node, false); break;
      case 'done': s.done = true; break;
    }
    if ('stack' in e) s.stack = e.stack;
  }
  const e = s.event;
  s.current = e && 'node' in e ? e.node : -1;
  s.popped = e?.step === 'pop' ? e.node : null;
  s.followed = e && (e.step === 'box-miss' || (e.step === 'box-hit' && e.leaf)) ? e.node : null;
  return s;
}

export function fmt(x: number): string {
  return Number.isFinite(x) ? x.toFixed(3) : S.miss();
}

/** The primitive a triangle index names: a wall in 2D (two triangles each), a triangle in 3D. */
export function primitiveName(triangle: number, is3d: boolean): string {
  return S.primitive(triangle, is3d);
}

/** The sentence that says what event `e` does (nodeCount: the skip link's "end"). */
export function eventCaption(e: TraversalEvent | null, nodeCount: number, is3d: boolean): string {
  const c = S.caption;
  if (!e) return c.start();
  const wall = (tri: number) => primitiveName(tri, is3d);
  switch (e.step) {
    case 'root': return e.hit ? c.rootHit(fmt(e.tEntry)) : c.rootMiss();
    case 'visit': return c.visit(e.node, e.left, fmt(e.tLeft), e.right, fmt(e.tRight));
    case 'push': return c.push(e.near, e.far, fmt(e.tEntry));
    case 'pop': return e.culled ? c.popCulled(e.node) : c.pop(e.node);
    case 'leaf-test': return e.hit ? c.testHit(wall(e.triangle), fmt(e.t)) : c.testMiss(wall(e.triangle));
    case 'hit': return c.hit(wall(e.triangle), fmt(e.t));
    case 'box-hit': return e.leaf ? c.leafHit(e.node, e.next, e.next === nodeCount) : c.nodeHit(e.node, e.next);
    case 'box-miss': return c.boxMiss(e.node, e.next, e.next === nodeCount);
    case 'done': return e.triangle >= 0 ? c.doneHit(wall(e.triangle), fmt(e.t)) : c.doneMiss();
  }
}

/** "9 nodes visited, 17 box tests, 4 triangle tests" of one walk, counted from its events. */
export function workLine(s: TrackState): string {
  return S.compare.work(s.entered.size, s.boxTests, s.triangleTests);
}

/** The one line under the lockstep stepper: the work so far, and at the end the comparison and the hits. */
export function comparisonLine(skip: TrackState, stack: TrackState, is3d: boolean): string {
  const c = S.compare;
  const work = c.both(workLine(skip), workLine(stack));
  if (skip.index === 0 && stack.index === 0) return c.start();
  if (!skip.done || !stack.done) return c.soFar(work, skip.done ? c.skipDone() : stack.done ? c.stackDone() : '');
  const a = skip.best, b = stack.best;
  const same = (a === null && b === null) || (a !== null && b !== null && a.triangle === b.triangle && a.t === b.t);
  const hit = a ? c.hitAt(primitiveName(a.triangle, is3d), fmt(a.t)) : c.nothing();
  const verdict = same ? (a ? c.same(hit) : c.noneHit()) : c.differ(hit, b ? primitiveName(b.triangle, is3d) : null);
  return `${verdict} ${work}.`;
}
