/**
 * The 3D base every structure's 3D view uses: a three.js renderer in a
 * container, a perspective camera with OrbitControls, resize with the container,
 * render on demand (only when something changed), and a dispose() that frees the
 * GPU objects and the WebGL context itself, so route changes leak no contexts.
 * Its element carries data-drawn (base/ready.ts): false while a render is pending.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { markDrawn } from './ready';

export class ThreeView {
  readonly element: HTMLElement;
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  private readonly resizeObserver: ResizeObserver;
  private frame = 0;
  private disposed = false;
  private framed: [THREE.Vector3, THREE.Vector3] | null = null;
  /** Laid out at least once: before that a render is at the default size and does not count as drawn. */
  private sized = false;
  /** Materials taken out of the scene by clearGroup, freed after the next render (see clearGroup). */
  private retired: THREE.Material[] = [];

  constructor(label: string, height = 420) {
    this.element = document.createElement('div');
    this.element.className = 'canvas-wrap three-wrap';
    this.element.style.height = `${height}px`;
    // preserveDrawingBuffer lets a test (or a teacher's screenshot) read the pixels back.
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x10141d);
    // Checking each shader's compile log waits for the GPU process: in the built app the
    // shaders are known good, so only the dev server pays for the check.
    this.renderer.debug.checkShaderErrors = import.meta.env.DEV;
    this.renderer.domElement.setAttribute('role', 'img');
    this.renderer.domElement.setAttribute('aria-label', label);
    this.renderer.domElement.className = 'view3d';
    this.element.append(this.renderer.domElement);
    markDrawn(this.element, false);
    this.camera = new THREE.PerspectiveCamera(45, 2, 0.01, 1000);
    this.camera.position.set(2.2, 1.8, 2.6);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 5, 4);
    this.scene.add(sun);
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(this.element);
  }

  /** Points the camera at a box from a fixed direction, far enough to see all of it. */
  frameBox(min: THREE.Vector3, max: THREE.Vector3): void {
    this.framed = [min.clone(), max.clone()];
    const centre = min.clone().add(max).multiplyScalar(0.5);
    const radius = Math.max(1e-6, max.clone().sub(min).length() / 2);
    // Fit the bounding sphere in the narrower of the two fields of view.
    const vertical = (this.camera.fov * Math.PI) / 360;
    const horizontal = Math.atan(Math.tan(vertical) * this.camera.aspect);
    const distance = (radius / Math.sin(Math.min(vertical, horizontal))) * 0.9;
    const direction = new THREE.Vector3(0.9, 0.7, 1.2).normalize();
    this.camera.position.copy(centre.clone().addScaledVector(direction, distance));
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
    this.requestRender();
  }

  /** The ray from the camera through the pixel under a mouse event (click to aim a ray). */
  rayThroughPixel(event: MouseEvent): { origin: [number, number, number]; direction: [number, number, number] } {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
    const caster = new THREE.Raycaster();
    caster.setFromCamera(ndc, this.camera);
    const { origin: o, direction: d } = caster.ray;
    return { origin: [o.x, o.y, o.z], direction: [d.x, d.y, d.z] };
  }

  requestRender(): void {
    if (this.disposed) return;
    markDrawn(this.element, false);
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  render(): void {
    if (this.disposed) return;
    this.renderer.render(this.scene, this.camera);
    // The new step's materials hold their shader programs now, so freeing the old ones
    // no longer drops a program to zero users (which would compile it again next step).
    for (const material of this.retired) material.dispose();
    this.retired = [];
    if (this.sized || (this.element.isConnected && this.element.getClientRects().length === 0)) markDrawn(this.element, true);
  }

  /**
   * Removes and frees every object of a group. Geometries and textures go at once;
   * materials after the next render: three.js frees a shader program when its last
   * material is disposed, and compiling it again costs hundreds of milliseconds a
   * step in software WebGL, while the next step draws with materials of the same kinds.
   */
  clearGroup(group: THREE.Object3D): void {
    for (const child of [...group.children]) {
      group.remove(child);
      child.traverse((object) => {
        const mesh = object as THREE.Mesh;
        mesh.geometry?.dispose();
        const material = mesh.material as THREE.Material | THREE.Material[] | undefined;
        for (const m of material === undefined ? [] : Array.isArray(material) ? material : [material]) {
          disposeTextures(m);
          this.retired.push(m);
        }
      });
    }
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    if (this.frame) cancelAnimationFrame(this.frame);
    this.resizeObserver.disconnect();
    this.controls.dispose();
    disposeObject(this.scene);
    for (const material of this.retired) material.dispose();
    this.retired = [];
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.element.remove();
  }

  private resize(): void {
    this.sized = true;
    const rect = this.element.getBoundingClientRect();
    const width = Math.max(1, rect.width), height = Math.max(1, rect.height);
    this.renderer.setSize(width, height, true);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    // The fit depends on the aspect ratio, so frame again now that it is known.
    if (this.framed) this.frameBox(this.framed[0], this.framed[1]);
    this.render();
  }
}

export function disposeObject(root: THREE.Object3D): void {
  root.traverse((object) => {
    const mesh = object as THREE.Mesh;
    mesh.geometry?.dispose();
    const material = mesh.material as THREE.Material | THREE.Material[] | undefined;
    for (const m of material === undefined ? [] : Array.isArray(material) ? material : [material]) {
      disposeTextures(m);
      m.dispose();
    }
  });
}

/** Frees the textures a material draws with (a label sprite's canvas, say): material.dispose() leaves them. */
function disposeTextures(material: THREE.Material): void {
  for (const value of Object.values(material)) {
    if (value instanceof THREE.Texture) value.dispose();
  }
}
