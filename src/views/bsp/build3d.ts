/**
 * The BSP build's 3D picture: the room's polygons coloured by the step (the widget
 * chooses the colours, as in 2D) and the splitter's plane. Its own module, imported
 * only for the 3D view (base/lazy-3d.ts), because it needs three.js.
 */
import * as THREE from 'three';
import type { BspTree } from '../../core/bsp';
import { ThreeView } from '../base/three-view';
import { fragmentMesh, grownBox, planeQuad } from './three-parts';

/** A fragment to draw: its index in the tree, its colour and opacity. */
export interface Fragment3d { f: number; colour: string; opacity: number }

export class BuildRoom3d {
  readonly view: ThreeView;
  private readonly group = new THREE.Group();

  constructor(label: string, height: number) {
    this.view = new ThreeView(label, height);
    this.view.scene.add(this.group);
  }

  /** Frames the room of a new tree. */
  frame(tree: BspTree): void {
    this.view.frameBox(...grownBox(tree));
  }

  /** The step: its fragments, and the splitter's plane when a node has taken one (splitter >= 0). */
  draw(tree: BspTree, fragments: Fragment3d[], splitter: number, splitterColour: string): void {
    this.view.clearGroup(this.group);
    for (const { f, colour, opacity } of fragments) this.group.add(fragmentMesh(tree, f, colour, opacity));
    if (splitter >= 0) this.group.add(planeQuad(tree, splitter, splitterColour));
    this.view.requestRender();
  }

  dispose(): void {
    this.view.dispose();
  }
}
