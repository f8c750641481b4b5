/**
 * Where the BVH walks are, marked on the tree diagram and the node strip: one
 * walk's visited, culled, stacked and current nodes; or, side by side, the
 * skip walk's node lit and followed link, the stack walk's node and stack ringed.
 */
import type { NodeMark, TreeDiagram } from '../panels/tree-diagram';
import type { NodeStrip } from './strip';
import type { TrackState } from './tracks';

export function markSingle(diagram: TreeDiagram, strip: NodeStrip, s: TrackState): void {
  const visited = new Set([...s.entered, ...s.tested.keys()]);
  const marks = new Map<number, NodeMark>();
  for (const n of visited) marks.set(n, s.tested.get(n) === false || s.culled.has(n) ? 'culled' : 'visited');
  for (const n of s.stack) marks.set(n, 'stack');
  if (s.current >= 0) marks.set(s.current, s.event?.step === 'hit' ? 'hit' : 'current');
  diagram.mark(marks);
  strip.mark(s.current, visited, s.followed);
}

/** Dual marks: the skip walk's node lit orange, the stack walk's blue, the stack's entries ringed blue. */
export function markDual(diagram: TreeDiagram, strip: NodeStrip, skip: TrackState, stack: TrackState): void {
  const marks = new Map<number, NodeMark>();
  if (skip.current >= 0) marks.set(skip.current, 'current');
  diagram.mark(marks);
  const node = (n: number) => diagram.element.querySelector(`[data-node="${n}"]`);
  for (const n of stack.stack) node(n)?.classList.add('bvh-on-stack');
  if (stack.current >= 0) node(stack.current)?.classList.add('bvh-stack-at');
  for (const path of diagram.element.querySelectorAll('.tree-links path')) {
    path.classList.toggle('bvh-followed', Number(path.getAttribute('data-from')) === skip.followed);
  }
  strip.markDual(skip, stack, skip.followed);
}
