/** The kd-tree page: the lecture's section 3. */
import '../../views/kdtree';
import { structurePage } from './structure-page';

export const kdtreePage = structurePage({
  id: 'kdtree',
  title: { en: 'kd-tree', ru: 'kd-дерево' },
  lesson: '03-kdtree',
  related: [{ page: 'layouts', en: 'In memory: layouts and the cache →', ru: 'В памяти: раскладки и кэш →' }],
  parts: [
    { id: 'traversal', widget: 'kd-traversal', en: 'Traversal and the stack', ru: 'Обход и стек' },
    { id: 'build', widget: 'kd-build', en: 'Building (SAH)', ru: 'Построение (SAH)' },
    { id: 'compare', widget: 'kd-compare', en: 'Centre vs median vs SAH', ru: 'Центр, медиана, SAH' },
    { id: 'node', widget: 'kd-node', en: 'The 8-byte node', ru: '8-байтовый узел' },
    { id: 'photons', widget: 'kd-photons', en: 'Photon maps (kNN, VVH)', ru: 'Фотонные карты (kNN, VVH)' },
  ],
});
