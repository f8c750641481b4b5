/** Shared by the layout traversals: a layout of the right kind of tree, or a clear TypeError. */
import type { TreeLayout } from './layout';

export function requireKind(layout: TreeLayout, kind: TreeLayout['kind'], fn: string): void {
  if (!layout || typeof layout !== 'object' || !('memory' in layout)) throw new TypeError(`${fn}: layout must be a TreeLayout from buildLayout()`);
  if (layout.kind !== kind) throw new TypeError(`${fn} walks a layout of a ${kind} tree, got a layout of a ${layout.kind} tree`);
}
