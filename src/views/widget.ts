/**
 * Widgets: the live pictures shared by the structure pages and the lesson deck.
 * A slide embeds one by name (a fenced block ```widget zorder-riddle a=2 b=3```),
 * a page composes several; both get the same implementation.
 */
import { loadMeshes } from './base/meshes';
import { parseParams, type ParamSchema, type ParamValues } from './base/params';
import { refreshReady } from './base/ready';

export interface WidgetContext {
  /** 'global': arrow keys step this widget (a structure page); 'focus': only when focused (a slide). */
  keyboard: 'global' | 'focus';
  /** '2d' or '3d' where the widget has both. */
  view: '2d' | '3d';
  /** Called with the widget's parameters (and step) whenever they change, so a page can keep its link current. */
  onState?: (values: Record<string, string | number | boolean>) => void;
}

export interface Widget {
  element: HTMLElement;
  dispose(): void;
}

export interface WidgetDefinition<S extends ParamSchema = ParamSchema> {
  name: string;
  title: { en: string; ru: string };
  schema: S;
  /** Whether the widget has a 3D view; the page shows the 2D / 3D toggle only then. */
  has3d: boolean;
  /** A widget that only draws in 3D (its page shows the 3D toggle lit and 2D disabled). */
  only3d?: boolean;
  create(values: ParamValues<S>, ctx: WidgetContext): Widget;
}

const registry = new Map<string, WidgetDefinition>();

export function defineWidget<S extends ParamSchema>(definition: WidgetDefinition<S>): WidgetDefinition<S> {
  registry.set(definition.name, definition as unknown as WidgetDefinition);
  return definition;
}

export function widgetDefinition(name: string): WidgetDefinition | undefined {
  return registry.get(name);
}

export function widgetNames(): string[] {
  return [...registry.keys()];
}

/**
 * Where each widget is defined: one folder a structure, each its own chunk, so
 * a slide or a page loads only the widgets it shows. A widget's name starts
 * with its folder's prefix; the two older names without one are listed.
 */
const FOLDERS: Record<string, () => Promise<unknown>> = {
  bih: () => import('./bih'),
  bsp: () => import('./bsp'),
  bvh: () => import('./bvh'),
  grid: () => import('./grid'),
  kd: () => import('./kdtree'),
  layout: () => import('./layout'),
  octree: () => import('./octree'),
  zorder: () => import('./zorder'),
};
const UNPREFIXED: Record<string, string> = { hiz: 'octree', 'quadtree-figures': 'octree' };

/**
 * The widgets that need three.js whatever view they show (a three.js scene, or meshes made
 * with its geometry): each is its own chunk, left out of its folder's, so that the folder's
 * other widgets (and every 2D view) never download three.js. The others load their 3D half
 * only when it is shown (kit/stepped-widget.ts). Those that show the 3D meshes load them too.
 */
const OWN_CHUNKS: Record<string, () => Promise<unknown>> = {
  'bih-bart': () => import('./bih/bart'),
  'bsp-3d': () => import('./bsp/three-d'),
  'bvh-frustum': () => Promise.all([import('./bvh/frustum'), loadMeshes()]),
  'bvh-fps': () => import('./bvh/fps'),
  'grid-stadium': () => import('./grid/stadium'),
  hiz: () => import('./octree/hiz'),
  'octree-voxels': () => Promise.all([import('./octree/voxels'), loadMeshes()]),
  'zorder-curve': () => import('./zorder/curve'),
  'zorder-cube': () => import('./zorder/curve'),
  'layout-memory': () => Promise.all([import('./layout/memory'), loadMeshes()]),
};

/** Whether widget `name` is a chunk of its own (it needs three.js whatever it shows). */
export function hasOwnChunk(name: string): boolean {
  return name in OWN_CHUNKS;
}

/** The folder that defines widget `name`, or undefined for a name no folder has. */
export function widgetFolder(name: string): string | undefined {
  const folder = UNPREFIXED[name] ?? name.split('-')[0];
  return folder in FOLDERS ? folder : undefined;
}

/**
 * Loads the chunks that define these widgets, each once: a widget's own chunk if it
 * has one, else its folder's (a name no folder has is left for createWidget to
 * refuse with the list of known widgets).
 */
export async function loadWidgets(names: Iterable<string>): Promise<void> {
  const chunks = new Set<() => Promise<unknown>>();
  for (const name of names) {
    const folder = widgetFolder(name);
    if (registry.has(name) || !folder) continue;
    chunks.add(OWN_CHUNKS[name] ?? FOLDERS[folder]);
  }
  await Promise.all([...chunks].map((load) => load()));
}

/**
 * Creates a widget from its name and text parameters ("a=2 b=3" in a slide, or a
 * link's query). Bad parameters fall back to defaults; the notes say which.
 * The root gets its data-ready flag at once (base/ready.ts): true for a widget
 * that drew in its constructor, false while one of its pictures waits to draw.
 */
export function createWidget(name: string, raw: URLSearchParams, ctx: WidgetContext): { widget: Widget; notes: string[] } {
  const definition = registry.get(name);
  if (!definition) throw new RangeError(`Unknown widget "${name}". Known widgets: ${widgetNames().join(', ')}`);
  const { values, notes } = parseParams(definition.schema, raw);
  const widget = definition.create(values, ctx);
  refreshReady(widget.element);
  return { widget, notes };
}
