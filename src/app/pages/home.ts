/** The home page: every structure of the lecture and the lesson deck. */
import { el } from '../../views/base/dom';
import { lang, t } from '../../views/base/i18n';
import { formatHash } from '../router';
import { hasLesson } from '../lessons/available';
import { STRUCTURES } from './structures';
import type { Page } from './page';

export function homePage(): Page {
  const cards = STRUCTURES.map((s) => {
    const l = lang();
    const title = s.title[l], blurb = s.blurb[l];
    const lessonThere = hasLesson(l, s.section);
    if (s.load) {
      return el('li', { class: 'card ready' },
        el('a', { href: formatHash([s.id]), class: 'card-link', 'data-testid': `card-${s.id}` }, el('h3', {}, title), el('p', {}, blurb)),
        lessonThere ? el('a', { href: formatHash(['lessons', l, s.section, '1']), class: 'card-lesson' }, t('Lesson', 'Урок')) : null);
    }
    return el('li', { class: 'card coming', 'data-testid': `card-${s.id}` },
      el('h3', {}, title, el('span', { class: 'badge' }, t('coming', 'скоро'))), el('p', {}, blurb));
  });
  const element = el('section', { class: 'page home' },
    el('div', { class: 'hero' },
      el('h1', {}, t('Spatial Partitioning Lab', 'Лаборатория пространственного разбиения')),
      el('p', { class: 'lead' }, t(
        'The data structures that make ray tracing and rasterization fast, implemented in TypeScript and steppable forward and back, in 2D and 3D. The code you read beside each picture is the code that runs.',
        'Структуры данных, которые делают трассировку лучей и растеризацию быстрыми: реализованы на TypeScript, их можно проходить по шагам вперёд и назад, в 2D и 3D. Код рядом с картинкой — тот самый, что исполняется.')),
      el('a', { class: 'button primary', href: formatHash(['lessons']), 'data-testid': 'open-deck' }, t('Open the lessons', 'Открыть лекцию'))),
    el('h2', {}, t('Structures', 'Структуры')),
    el('ul', { class: 'cards' }, ...cards));
  return { element, dispose() {} };
}
