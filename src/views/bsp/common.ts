/**
 * What the BSP widgets share: the scenes a link names (floor, random, rooms,
 * room), fragment names the class can read aloud ("3", "3f" = the front piece
 * of 3), the 2D world box, and the drawing of segments, cells and labels.
 * Everything drawn is read from the core's tree arrays; nothing is rebuilt here.
 */
import { bspCells2, buildBsp, floorPlan, lectureFloorPlan, room, segmentScene, type BspBuildEvent, type BspScene, type BspTree } from '../../core/bsp';
import { record } from '../../core/trace';
import type { AABB } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { t } from '../base/i18n';
import type { DiagramNode } from '../panels/tree-diagram';

/** 'floor': the lecture's floor plan (eight walls, several cut by splitter=first); 'rooms': a seeded grid of rooms with doors; 'random': seeded crossing segments. */
export const BSP_2D_SCENES = ['floor', 'random', 'rooms'] as const;
export type Bsp2dScene = (typeof BSP_2D_SCENES)[number];
export const BSP_SPLITTERS = ['first', 'random', 'best'] as const;
export type BspSplitter = (typeof BSP_SPLITTERS)[number];

export function scene2d(name: string, seed: number, count: number): BspScene {
  if (name === 'random') return segmentScene(count, seed);
  if (name === 'rooms') return floorPlan(seed);
  return lectureFloorPlan();
}

export function scene3d(seed: number): BspScene {
  return room(seed);
}

/** The root region of the 2D pictures (every 2D scene lies in [0, 1]^2). */
export const BOX2: AABB = { min: [-0.05, -0.05, 0], max: [1.05, 1.05, 0] };
export const WORLD2 = { minX: -0.06, minY: -0.06, maxX: 1.06, maxY: 1.06 };

export interface BuiltBsp {
  scene: BspScene;
  tree: BspTree;
  events: BspBuildEvent[];
  names: string[];
  /** Per node, its parent (-1 for the root) and whether it is its parent's front child. */
  parent: Int32Array;
  isFront: Uint8Array;
  depth: Uint16Array;
  cells: ReturnType<typeof bspCells2> | null;
}

/** Builds with a recording tracer; the tree and the timeline come from the same run. */
export function buildRecorded(scene: BspScene, splitter: BspSplitter, seed: number): BuiltBsp {
  const { result: tree, events } = record<BspBuildEvent, BspTree>((trace) => buildBsp(scene, { splitter, seed }, trace));
  const names = fragmentNames(tree);
  const n = tree.nodeCount;
  const parent = new Int32Array(n).fill(-1), isFront = new Uint8Array(n), depth = new Uint16Array(n);
  for (let node = 0; node < n; node++) {
    const f = tree.frontIndex(node);
    if (f === -1) continue;
    parent[f] = parent[f + 1] = node;
    isFront[f] = 1;
    depth[f] = depth[f + 1] = depth[node] + 1;
  }
  return { scene, tree, events, names, parent, isFront, depth, cells: tree.dim === 2 ? bspCells2(tree, BOX2) : null };
}

/** Input polygon i is "i"; the pieces of a cut fragment x are "xf" (front) and "xb" (back). */
export function fragmentNames(tree: BspTree): string[] {
  const n = tree.polygonCount, names: string[] = [];
  for (let f = 0; f < tree.fragmentCount; f++) {
    names.push(f < n ? String(f) : names[tree.fragmentParent[f]] + ((f - n) % 2 === 0 ? 'f' : 'b'));
  }
  return names;
}

/** The path of a node from the root: F for front, B for back ('' for the root). */
export function nodePath(parent: Int32Array, isFront: Uint8Array, node: number): string {
  let path = '';
  for (let x = node; parent[x] !== -1; x = parent[x]) path = (isFront[x] ? 'F' : 'B') + path;
  return path;
}

/** The whole finished tree for the diagram: nodes labelled by their splitter's name, empty ones by ∅. */
export function diagramOfTree(tree: BspTree, names: string[], parent: Int32Array): DiagramNode[] {
  const out: DiagramNode[] = [];
  for (let node = 0; node < tree.nodeCount; node++) {
    out.push({ id: node, parent: parent[node], label: tree.isEmpty(node) ? '∅' : names[tree.polyIndex(node)], leaf: tree.isLeaf(node) });
  }
  return out;
}

export const SIDE_COLOURS = { front: '#5fb3ff', back: '#f07178', coplanar: '#9be37a', spanning: '#c792ea' } as const;
export const SPLITTER_COLOUR = '#ffb454';

/** A fragment of a 2D tree as a thick segment, with its name at its middle. */
export function drawSegment(g: CanvasRenderingContext2D, v: Canvas2D, tree: BspTree, f: number, colour: string, width: number, label?: string, labelColour = colour): void {
  const s = tree.fragmentStart[f], e = tree.fragmentStart[f + 1];
  if (e - s < 2) return;
  const w = tree.vertices;
  const [ax, ay] = v.toScreen(w[3 * s], w[3 * s + 1]), [bx, by] = v.toScreen(w[3 * (e - 1)], w[3 * (e - 1) + 1]);
  g.strokeStyle = colour;
  g.lineWidth = width;
  g.lineCap = 'round';
  g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  if (label) {
    // The label sits beside the middle, off the line along its normal (in screen space).
    const mx = (ax + bx) / 2, my = (ay + by) / 2, len = Math.hypot(bx - ax, by - ay) || 1;
    const nx = -(by - ay) / len, ny = (bx - ax) / len;
    textTag(g, label, mx + nx * 12, my + ny * 12, labelColour);
  }
}

/** A short text on a dark rounded tag, readable over any line. */
export function textTag(g: CanvasRenderingContext2D, text: string, x: number, y: number, colour: string, font = 'bold 14px ui-monospace, monospace'): void {
  g.font = font;
  const w = g.measureText(text).width + 8, h = 19;
  g.fillStyle = 'rgba(16, 20, 29, 0.85)';
  g.beginPath();
  g.roundRect(x - w / 2, y - h / 2, w, h, 4);
  g.fill();
  g.fillStyle = colour;
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText(text, x, y + 0.5);
  g.textAlign = 'left';
  g.textBaseline = 'alphabetic';
}

/** A convex cell (counter-clockwise [x, y] list) filled and optionally outlined. */
export function fillPolygon(g: CanvasRenderingContext2D, v: Canvas2D, points: [number, number][], fill: string, stroke?: string, width = 1.5): void {
  if (points.length < 3) return;
  g.beginPath();
  points.forEach(([x, y], i) => { const [sx, sy] = v.toScreen(x, y); if (i === 0) g.moveTo(sx, sy); else g.lineTo(sx, sy); });
  g.closePath();
  g.fillStyle = fill;
  g.fill();
  if (stroke) { g.strokeStyle = stroke; g.lineWidth = width; g.stroke(); }
}

/** A node's splitting line across its cell (the chord), dashed or solid. */
export function drawChord(g: CanvasRenderingContext2D, v: Canvas2D, chord: [number, number][], colour: string, width: number, dashed: boolean): void {
  if (chord.length < 2) return;
  const [ax, ay] = v.toScreen(chord[0][0], chord[0][1]), [bx, by] = v.toScreen(chord[1][0], chord[1][1]);
  g.save();
  g.strokeStyle = colour;
  g.lineWidth = width;
  if (dashed) g.setLineDash([8, 6]);
  g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  g.restore();
}

/** An arrow from the middle of a fragment along its plane's normal: the FRONT side. */
export function drawNormal(g: CanvasRenderingContext2D, v: Canvas2D, tree: BspTree, f: number, colour: string): void {
  const s = tree.fragmentStart[f], e = tree.fragmentStart[f + 1], w = tree.vertices;
  const p = 4 * tree.fragmentPolygon[f];
  const mx = (w[3 * s] + w[3 * (e - 1)]) / 2, my = (w[3 * s + 1] + w[3 * (e - 1) + 1]) / 2;
  const [ax, ay] = v.toScreen(mx, my), [bx, by] = v.toScreen(mx + tree.planes[p] * 0.07, my + tree.planes[p + 1] * 0.07);
  g.strokeStyle = colour; g.fillStyle = colour; g.lineWidth = 2;
  g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  const angle = Math.atan2(by - ay, bx - ax);
  g.beginPath();
  g.moveTo(bx, by);
  g.lineTo(bx - 9 * Math.cos(angle - 0.45), by - 9 * Math.sin(angle - 0.45));
  g.lineTo(bx - 9 * Math.cos(angle + 0.45), by - 9 * Math.sin(angle + 0.45));
  g.closePath(); g.fill();
  textTag(g, t('front', 'перед'), bx + 18 * Math.cos(angle), by + 18 * Math.sin(angle), colour, '14px ui-monospace, monospace');
}

/** The eye: a filled dot with a ring, the handle a teacher drags. */
export function drawEye(g: CanvasRenderingContext2D, v: Canvas2D, x: number, y: number, label: string): void {
  const [sx, sy] = v.toScreen(x, y);
  g.fillStyle = '#ff6b6b';
  g.beginPath(); g.arc(sx, sy, 8, 0, Math.PI * 2); g.fill();
  g.strokeStyle = '#ffffff'; g.lineWidth = 2;
  g.beginPath(); g.arc(sx, sy, 8, 0, Math.PI * 2); g.stroke();
  textTag(g, label, sx, sy - 20, '#ff6b6b', '14px ui-monospace, monospace');
}

/** A legend line under a canvas: coloured swatches and words. */
export function legend(items: [string, string][]): HTMLElement {
  const p = document.createElement('p');
  p.className = 'bsp-legend';
  for (const [colour, text] of items) {
    const item = document.createElement('span');
    const sw = document.createElement('i');
    sw.style.background = colour;
    item.append(sw, text);
    p.append(item);
  }
  return p;
}
