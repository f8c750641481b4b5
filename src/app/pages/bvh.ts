/** The BVH page: the lecture's section 4. */
import '../../views/bvh';
import { structurePage } from './structure-page';

export const bvhPage = structurePage({
  id: 'bvh',
  title: { en: 'BVH (bounding volume hierarchy)', ru: 'BVH (иерархия ограничивающих объёмов)' },
  lesson: '04-bvh',
  related: [{ page: 'layouts', en: 'In memory: layouts and the cache →', ru: 'В памяти: раскладки и кэш →' }],
  parts: [
    { id: 'traversal', widget: 'bvh-traversal', en: 'Stack or skip links', ru: 'Стек или skip-ссылки' },
    { id: 'spheres', widget: 'bvh-spheres', en: 'Spheres vs boxes', ru: 'Сферы и боксы' },
    { id: 'frustum', widget: 'bvh-frustum', en: 'Frustum culling', ru: 'Отсечение пирамидой' },
    { id: 'fps', widget: 'bvh-fps', en: '20 fps then, and now', ru: '20 кадров/с тогда и сейчас' },
  ],
});
