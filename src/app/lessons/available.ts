/**
 * Which lessons exist, without loading them: the file names Vite knows at
 * build time. The home page asks this; the deck's own chunk parses the lessons.
 */
const paths = new Set(Object.keys(import.meta.glob('/lessons/*/*.md', { query: '?raw', import: 'default' })));

export function hasLesson(lang: string, id: string): boolean {
  return paths.has(`/lessons/${lang}/${id}.md`);
}
