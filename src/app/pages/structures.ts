/**
 * Every structure of the lecture, in the lecture's order. A structure whose
 * page is built has `load`; the others are listed as coming (never a broken link).
 * Each page is its own chunk: `load` imports it (its widgets, and three.js
 * where they draw in 3D) only when the page is opened.
 */
import type { Page } from './page';

export type PageFactory = (params: URLSearchParams, notes: (text: string) => void) => Page | Promise<Page>;

export interface StructureEntry {
  id: string;
  section: string;
  title: { en: string; ru: string };
  blurb: { en: string; ru: string };
  /** Imports the page's chunk; absent for a page not built yet. */
  load?: () => Promise<PageFactory>;
}

export const STRUCTURES: StructureEntry[] = [
  {
    id: 'bsp', section: '02-bsp',
    title: { en: 'Classic BSP', ru: 'Классическое BSP' },
    blurb: { en: 'Split by the scene\'s own polygons; draw far to near without a Z-buffer.', ru: 'Разбиение плоскостями полигонов сцены; рисование от дальнего к ближнему без Z-буфера.' },
    load: () => import('./bsp').then((m) => m.bspPage),
  },
  {
    id: 'kdtree', section: '03-kdtree',
    title: { en: 'kd-tree', ru: 'kd-дерево' },
    blurb: { en: 'Centre, median and SAH builds; the three traversal cases with the stack drawn beside the tree.', ru: 'Построение по центру, медиане и SAH; три случая обхода со стеком рядом с деревом.' },
    load: () => import('./kdtree').then((m) => m.kdtreePage),
  },
  {
    id: 'bvh', section: '04-bvh',
    title: { en: 'BVH', ru: 'BVH' },
    blurb: { en: 'AABB and sphere trees; stackless traversal by skip links; frustum culling.', ru: 'Деревья AABB и сфер; обход без стека по skip-ссылкам; отсечение пирамидой видимости.' },
    load: () => import('./bvh').then((m) => m.bvhPage),
  },
  {
    id: 'bih', section: '05-bih',
    title: { en: 'BIH', ru: 'BIH' },
    blurb: { en: 'Two planes a node: the kd-tree\'s compactness with the BVH\'s quick build.', ru: 'Две плоскости в узле: компактность kd-дерева и быстрое построение BVH.' },
    load: () => import('./bih').then((m) => m.bihPage),
  },
  {
    id: 'grid', section: '06-grid',
    title: { en: 'Regular grid', ru: 'Регулярная сетка' },
    blurb: { en: '3D DDA cell by cell; the precision problem; the teapot in a stadium.', ru: 'Трёхмерный DDA от ячейки к ячейке; проблема точности; чайник на стадионе.' },
    load: () => import('./grid').then((m) => m.gridPage),
  },
  {
    id: 'octree', section: '07-octree',
    title: { en: 'Octree', ru: 'Октодерево' },
    blurb: { en: 'The parametric traversal and its exit table; the hierarchical Z-buffer.', ru: 'Параметрический обход и таблица выхода; иерархический Z-буфер.' },
    load: () => import('./octree').then((m) => m.octreePage),
  },
  {
    id: 'zorder', section: '08-zorder',
    title: { en: 'Z-order', ru: 'Z-порядок' },
    blurb: { en: 'The riddle 2 op 3 == 13, bit by bit; Z-regions, BIGMIN range queries, Hilbert curves.', ru: 'Загадка 2 op 3 == 13 бит за битом; Z-регионы, запросы BIGMIN, кривые Гильберта.' },
    load: () => import('./zorder').then((m) => m.zorderPage),
  },
  {
    id: 'layouts', section: '09-layouts',
    title: { en: 'Cache-friendly layouts', ru: 'Раскладка для кэша' },
    blurb: { en: 'Offsets instead of pointers, right = left + 1, breadth-first order: the cache lines a walk reads, and its misses.', ru: 'Смещения вместо указателей, right = left + 1, порядок в ширину: какие строки кэша читает обход и где он промахивается.' },
    load: () => import('./layouts').then((m) => m.layoutsPage),
  },
];
