/**
 * The layouts page: the lecture's section 9 (trees laid out for the cache),
 * and the "time to work" of section 8 (an image and a matrix in Z-order)
 * measured with the same cache simulator.
 */
import '../../views/layout';
import { structurePage } from './structure-page';

export const layoutsPage = structurePage({
  id: 'layouts',
  title: { en: 'Trees laid out for the cache', ru: 'Деревья, уложенные для кэша' },
  lesson: '09-layouts',
  parts: [
    { id: 'memory', widget: 'layout-memory', en: 'kd-tree in memory', ru: 'kd-дерево в памяти' },
    { id: 'bvh', widget: 'layout-memory', en: 'BVH in memory', ru: 'BVH в памяти', defaults: 'tree=bvh&layout=depth-first&count=20' },
    { id: 'search', widget: 'layout-memory', en: 'A search tree', ru: 'Дерево поиска', defaults: 'tree=bst&layout=pointer&count=32&lines=2' },
    { id: 'image', widget: 'layout-zorder', en: 'Z-ordered image', ru: 'Изображение в Z-порядке' },
    { id: 'matrix', widget: 'layout-zorder', en: 'Z-ordered matrix', ru: 'Матрица в Z-порядке', defaults: 'task=matrix' },
  ],
});
