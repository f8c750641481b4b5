/**
 * The lab's scenes: the bundled ones and the hard ones of tests/extremes, by
 * id (the `scene=` of a link). No DOM: the workers and `npm run bench -- lab`
 * make them from the same table.
 */
import type { AABB, TriangleMesh } from '../../core/types';
import { stanfordBunny, teapot, torusKnot } from '../../scenes/meshes';
import { teapotInStadium } from '../../scenes/stadium';
import { randomSoup } from '../../core/scenes/soup';
import { closedSphere, identicalTriangles, offsetMesh, scaledMesh, sliversThroughPoint } from '../../core/measure/scenes';

export interface LabSceneEntry {
  id: string;
  group: 'bundled' | 'hard';
  title: { en: string; ru: string };
  make(): TriangleMesh;
  /** What the fitted camera looks at, when not the whole scene. */
  view?(): AABB;
}

export const LAB_SCENES: LabSceneEntry[] = [
  { id: 'torus-1k', group: 'bundled', title: { en: 'Torus knot, 1k triangles', ru: 'Торический узел, 1 тыс. треугольников' }, make: () => torusKnot(1000) },
  { id: 'torus-10k', group: 'bundled', title: { en: 'Torus knot, 10k triangles', ru: 'Торический узел, 10 тыс. треугольников' }, make: () => torusKnot(10_000) },
  { id: 'torus-100k', group: 'bundled', title: { en: 'Torus knot, 100k triangles', ru: 'Торический узел, 100 тыс. треугольников' }, make: () => torusKnot(100_000) },
  { id: 'bunny', group: 'bundled', title: { en: 'Stanford bunny (3.7k)', ru: 'Стэнфордский кролик (3,7 тыс.)' }, make: stanfordBunny },
  { id: 'teapot', group: 'bundled', title: { en: 'Utah teapot (2.3k)', ru: 'Чайник Юта (2,3 тыс.)' }, make: () => teapot() },
  { id: 'stadium', group: 'bundled', title: { en: 'Teapot in a stadium', ru: 'Чайник на стадионе' }, make: () => teapotInStadium().mesh, view: () => teapotInStadium().teapotBounds },
  { id: 'soup', group: 'bundled', title: { en: 'Triangle soup, 10k random triangles', ru: 'Треугольный суп, 10 тыс. случайных' }, make: () => randomSoup(10_000, 1) },
  { id: 'sphere', group: 'bundled', title: { en: 'Closed sphere (5k, every edge shared)', ru: 'Замкнутая сфера (5 тыс., все рёбра общие)' }, make: () => closedSphere(4) },
  { id: 'slivers', group: 'hard', title: { en: 'Slivers through one point (500)', ru: 'Иглы через одну точку (500)' }, make: () => sliversThroughPoint(500) },
  { id: 'identical', group: 'hard', title: { en: 'Many identical triangles (2000)', ru: 'Много одинаковых треугольников (2000)' }, make: () => identicalTriangles(2000) },
  { id: 'huge', group: 'hard', title: { en: 'A sphere at 1e150', ru: 'Сфера в масштабе 1e150' }, make: () => scaledMesh(closedSphere(3), 1e150) },
  { id: 'tiny', group: 'hard', title: { en: 'A sphere at 1e-150', ru: 'Сфера в масштабе 1e-150' }, make: () => scaledMesh(closedSphere(3), 1e-150) },
  { id: 'far', group: 'hard', title: { en: 'The bunny moved by 1e7', ru: 'Кролик, сдвинутый на 1e7' }, make: () => offsetMesh(stanfordBunny(), 1e7) },
];

export function labScene(id: string): LabSceneEntry | undefined {
  return LAB_SCENES.find((s) => s.id === id);
}
