/**
 * The lab's table, one definition for the page and `npm run bench -- lab`:
 * the columns (English and Russian headers), how each cell is formatted, and
 * the raw values for CSV. The page and the bench print the same cells.
 */
import type { LabRow } from './measure';
import { maxRelT } from './measure';
import { fmt } from './recommend';

type Lang = 'en' | 'ru';

export interface LabColumn {
  key: string;
  en: string;
  ru: string;
  /** What the column means (a tooltip on the page, a note under the bench's table). */
  doc: { en: string; ru: string };
  /** The raw value (CSV, sorting): a number, a string, or null for "not measured". */
  value(row: LabRow): number | string | null;
  /** The cell as printed. */
  cell(row: LabRow, lang: Lang): string;
}

const num = (x: number | null | undefined, lang: Lang) => (x === null || x === undefined || !Number.isFinite(x) ? '—' : fmt(x, lang));
const exp = (x: number | null | undefined) => (x === null || x === undefined || !Number.isFinite(x) ? '—' : x === 0 ? '0' : x.toExponential(1));
const count = (x: number | null | undefined, of: number | null | undefined, lang: Lang) =>
  (x === null || x === undefined ? '—' : of ? `${fmt(x, lang)} / ${fmt(of, lang)}` : fmt(x, lang));

function column(key: string, en: string, ru: string, doc: { en: string; ru: string }, value: (r: LabRow) => number | string | null, cell?: (r: LabRow, lang: Lang) => string): LabColumn {
  return { key, en, ru, doc, value, cell: cell ?? ((r, lang) => { const v = value(r); return typeof v === 'string' ? v : num(v, lang); }) };
}

const rate = (kind: 'primary' | 'shadow' | 'random') => (r: LabRow) => r[kind]?.mrays.median ?? null;
const rateCell = (kind: 'primary' | 'shadow' | 'random') => (r: LabRow, lang: Lang) => {
  const x = r[kind];
  if (!x) return '—';
  return x.stride > 1 ? `${fmt(x.mrays.median, lang)} (1/${x.stride})` : fmt(x.mrays.median, lang);
};

export const LAB_COLUMNS: LabColumn[] = [
  column('config', 'configuration', 'конфигурация', { en: 'structure and the options that differ from its defaults', ru: 'структура и параметры, отличные от умолчаний' }, (r) => r.label),
  column('buildMs', 'build ms', 'построение, мс', { en: 'median of at least 3 builds (fastest–slowest)', ru: 'медиана не менее 3 построений (быстрейшее–медленнейшее)' },
    (r) => r.build?.median ?? null,
    (r, lang) => (r.build ? `${fmt(r.build.median, lang)} (${fmt(r.build.min, lang)}–${fmt(r.build.max, lang)})` : '—')),
  column('kib', 'KiB', 'КиБ', { en: "the structure's own memory, stats().bytes", ru: 'собственная память структуры, stats().bytes' }, (r) => (Number.isFinite(r.bytes) ? r.bytes / 1024 : null)),
  column('bytesPerTriangle', 'B/tri', 'Б/треуг.', { en: 'bytes a triangle', ru: 'байт на треугольник' }, (r) => (Number.isFinite(r.bytesPerTriangle) ? r.bytesPerTriangle : null)),
  column('memoryRatio', '× scene', '× сцены', { en: "bytes against the scene's own (positions and indices)", ru: 'память относительно самой сцены (вершины и индексы)' }, (r) => (Number.isFinite(r.memoryRatio) ? r.memoryRatio : null)),
  column('nodes', 'nodes', 'узлы', { en: 'nodes (or cells) of the structure', ru: 'узлы (или ячейки) структуры' }, (r) => (Number.isFinite(r.nodes) ? r.nodes : null)),
  column('depth', 'depth', 'глубина', { en: 'the deepest leaf', ru: 'глубина самого глубокого листа' }, (r) => (Number.isFinite(r.depth) ? r.depth : null)),
  column('primary', 'primary Mrays/s', 'первичные, Млуч/с', { en: 'million primary rays a second from the current camera (median of the passes; 1/k: every k-th ray)', ru: 'млн первичных лучей в секунду от текущей камеры (медиана проходов; 1/k: каждый k-й луч)' }, rate('primary'), rateCell('primary')),
  column('shadow', 'shadow Mrays/s', 'теневые, Млуч/с', { en: 'million shadow rays a second, from the hit points towards the light (any hit)', ru: 'млн теневых лучей в секунду от точек попадания к источнику (любое попадание)' }, rate('shadow'), rateCell('shadow')),
  column('random', 'random Mrays/s', 'случайные, Млуч/с', { en: "million random rays a second, starting inside the scene's box", ru: 'млн случайных лучей в секунду, начинающихся внутри коробки сцены' }, rate('random'), rateCell('random')),
  column('testsPerRay', 'tri tests/ray', 'тестов треуг./луч', { en: 'ray/triangle tests a primary ray (counted, not timed)', ru: 'тестов луч/треугольник на первичный луч (подсчёт, не время)' }, (r) => r.primary?.trianglesPerRay ?? null),
  column('missed', 'missed', 'пропущено', { en: 'rays the reference hits and the configuration misses (primary + random)', ru: 'лучи, которые эталон находит, а конфигурация пропускает (первичные + случайные)' },
    (r) => (r.accuracy ? r.accuracy.primary.missed + r.accuracy.random.missed : null)),
  column('extra', 'extra', 'лишние', { en: 'hits where the reference finds nothing', ru: 'попадания там, где эталон ничего не находит' },
    (r) => (r.accuracy ? r.accuracy.primary.extra + r.accuracy.random.extra : null)),
  column('wrongTriangle', 'wrong tri', 'не тот треуг.', { en: 'a hit on another triangle than the nearest', ru: 'попадание не в ближайший треугольник' },
    (r) => (r.accuracy ? r.accuracy.primary.wrongTriangle + r.accuracy.random.wrongTriangle : null)),
  column('maxRelT', 'max rel. t err', 'макс. отн. ошибка t', { en: 'the largest |t − t_exact| / t_exact', ru: 'наибольшая |t − t_точн| / t_точн' },
    (r) => (r.accuracy ? maxRelT(r) : null), (r) => (r.accuracy ? exp(maxRelT(r)) : '—')),
  column('medianRelT', 'median rel. t err', 'медиана отн. ошибки t', { en: 'the median relative error of t over rays both hit', ru: 'медиана относительной ошибки t по лучам, которые находят оба' },
    (r) => (r.accuracy ? Math.max(r.accuracy.primary.medianRelT, r.accuracy.random.medianRelT) : null),
    (r) => (r.accuracy ? exp(Math.max(r.accuracy.primary.medianRelT, r.accuracy.random.medianRelT)) : '—')),
  column('occlusion', 'occl. mismatch', 'ошибки тени', { en: 'shadow rays whose occluded() differs from the reference, of all shadow rays', ru: 'теневые лучи, где occluded() расходится с эталоном, из всех теневых' },
    (r) => r.accuracy?.occlusionMismatches ?? null, (r, lang) => (r.accuracy ? count(r.accuracy.occlusionMismatches, r.accuracy.shadowRays, lang) : '—')),
  column('holes', 'holes', 'дыры', { en: "closed meshes: rays aimed at shared edges and vertices that pass through, of those that must hit ('—': not closed)", ru: "замкнутые сетки: лучи в общие рёбра и вершины, прошедшие насквозь, из тех, что обязаны попасть ('—': не замкнута)" },
    (r) => r.accuracy?.holes ?? null, (r, lang) => (r.accuracy && r.accuracy.holes !== null ? count(r.accuracy.holes, r.accuracy.holeRays, lang) : '—')),
  column('onDemand', 'on demand: view / full nodes', 'по требованию: вид / всё дерево', { en: "a tree built on demand: nodes the current view's primary rays built, of the full tree's, and build ms of each", ru: 'дерево по требованию: узлы, построенные первичными лучами текущего вида, из узлов полного дерева, и время построения каждого' },
    (r) => (r.lazy ? r.lazy.viewNodes / r.lazy.fullNodes : null),
    (r, lang) => (r.lazy ? `${fmt(r.lazy.viewNodes, lang)} / ${fmt(r.lazy.fullNodes, lang)} (${fmt((100 * r.lazy.viewNodes) / r.lazy.fullNodes, lang)}%), ${fmt(r.lazy.viewBuildMs, lang)} / ${fmt(r.lazy.fullBuildMs, lang)} ms` : '')),
];

const ACCURACY_KEYS = ['missed', 'extra', 'wrongTriangle', 'maxRelT', 'medianRelT', 'occlusion', 'holes'];

/** Rays the accuracy was counted on: primary + random (nearest hit), shadow (occlusion), edge rays (holes). */
const CHECKED: LabColumn = column('checked', 'rays checked', 'лучей проверено',
  { en: 'primary + random rays (nearest hit) and shadow rays (occlusion) compared with the exact reference', ru: 'первичные + случайные лучи (ближайшее попадание) и теневые (заслонение), сверенные с точным эталоном' },
  (r) => (r.accuracy ? r.accuracy.primary.rays + r.accuracy.random.rays + r.accuracy.shadowRays : null));

/**
 * The page's two tables, and the bench's: what a configuration costs (time,
 * memory, speed) and what it gets wrong. Each starts with the configuration.
 */
export const LAB_TABLES: { id: 'cost' | 'accuracy'; title: { en: string; ru: string }; columns: LabColumn[] }[] = [
  { id: 'cost', title: { en: 'What it costs: build, memory, speed', ru: 'Цена: построение, память, скорость' }, columns: LAB_COLUMNS.filter((c) => !ACCURACY_KEYS.includes(c.key)) },
  { id: 'accuracy', title: { en: 'What it gets wrong, against the exact reference', ru: 'Ошибки относительно точного эталона' }, columns: [LAB_COLUMNS[0], CHECKED, ...LAB_COLUMNS.filter((c) => ACCURACY_KEYS.includes(c.key))] },
];

/** The header row in a language. */
export function labHeader(lang: Lang, columns: LabColumn[] = LAB_COLUMNS): string[] {
  return columns.map((c) => c[lang]);
}

/** The printed cells of a row (an error row: the label, then the error in the second cell). */
export function labCells(row: LabRow, lang: Lang, columns: LabColumn[] = LAB_COLUMNS): string[] {
  if (row.error !== null) return [row.label, (lang === 'ru' ? 'не измерено: ' : 'not measured: ') + row.error, ...columns.slice(2).map(() => '')];
  return columns.map((c) => c.cell(row, lang));
}

/** CSV of the raw values (a header of column keys, then one line a row; errors in an `error` column). */
export function labCsv(rows: readonly LabRow[]): string {
  const quote = (v: unknown) => {
    const s = v === null || v === undefined ? '' : String(v);
    return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
  };
  const lines = [[...LAB_COLUMNS.map((c) => c.key), 'error'].join(',')];
  for (const r of rows) lines.push([...LAB_COLUMNS.map((c) => quote(r.error === null || c.key === 'config' ? c.value(r) : null)), quote(r.error)].join(','));
  return lines.join('\n') + '\n';
}
