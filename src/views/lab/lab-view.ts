/**
 * The trade-offs lab: which structure, with which settings, for this scene,
 * and why, measured in this browser.
 *
 * The page only arranges and draws. The measuring (core/measure, shared with
 * `npm run bench -- lab`) runs in one worker, configuration after
 * configuration, so their timings do not compete; the pictures are traced in
 * tiles by the kit's tile pool (src/views/kit/tile-pool.ts: one worker a core,
 * the mesh and a BVH in shared memory where the page is cross-origin
 * isolated), after the measuring; a dropped file
 * is parsed in a worker of its own. The link holds the scene, the
 * configurations and the camera.
 */
import './lab.css';
import { el } from '../base/dom';
import { lang, t } from '../base/i18n';
import type { LabRow } from '../../core/measure/measure';
import { checkedRays, maxRelT, wrongAnswers } from '../../core/measure/measure';
import { configKey, configLabel, labPresets, parseConfigKey, LAB_STRUCTURES, type LabConfig } from '../../core/measure/configs';
import { recommend, type FrameShape } from '../../core/measure/recommend';
import { LAB_TABLES, labCells, labCsv, type LabColumn } from '../../core/measure/table';
import { checkCamera, orbitCamera, zoomCamera, type Camera } from '../../core/measure/rays';
import type { TriangleMesh } from '../../core/types';
import { LAB_SCENES, labScene } from './scenes';
import { LabWorker } from './client';
import { TilePool } from '../kit/tile-pool';
import type { SceneInfo, SceneSource } from './protocol';
import { ParetoPlot, type PlotPoint } from './plots';
import { Pictures } from './pictures';
import { ConfigEditor } from './config-editor';
import { DEFAULT_LOAD_LIMITS, type Words } from './loaders';

export const LAB_SIZES = [48, 64, 96, 128, 192, 256] as const;
export const DEFAULT_SCENE = 'torus-10k';
export const DEFAULT_PRESET = 'all';
type RaySet = 'primary' | 'shadow' | 'random';

export interface LabState {
  /** A bundled scene's id, or 'file' for the user's mesh (which a link cannot hold). */
  scene: string;
  configs: LabConfig[];
  camera: Camera | null;
  /** Width of the primary image (the height is three quarters of it). */
  size: number;
  pick: string | null;
  y: RaySet;
}

export interface LabLinkState {
  state: LabState;
  notes: string[];
  run: boolean;
}

/** The user's mesh and the last results, kept for the session: switching the language re-mounts the page, nothing is lost. */
const session: {
  userMesh: { name: string; mesh: TriangleMesh; triangles: number; notes: Words[] } | null;
  results: Map<string, { info: SceneInfo; rows: LabRow[] }>;
} = { userMesh: null, results: new Map() };

const fmtCamera = (c: Camera) => [...c.eye, ...c.target, c.fov].map((x) => String(x)).join('_');

/** Reads the link (`scene`, `preset`, `c` repeated, `cam`, `size`, `pick`, `y`, `run`); a bad part falls back with a note. */
export function readLink(params: URLSearchParams): LabLinkState {
  const notes: string[] = [];
  let scene = params.get('scene') ?? DEFAULT_SCENE;
  if (scene === 'file') {
    if (!session.userMesh) {
      notes.push(t('The link named your own mesh, which a link cannot hold: drop the file again. Showing the default scene.', 'Ссылка указывает на ваш файл, который в ссылке не хранится: перетащите его снова. Показываю сцену по умолчанию.'));
      scene = DEFAULT_SCENE;
    }
  } else if (!labScene(scene)) {
    notes.push(t(`scene="${scene}" is not a scene of the lab; using ${DEFAULT_SCENE}.`, `scene="${scene}" — такой сцены нет; беру ${DEFAULT_SCENE}.`));
    scene = DEFAULT_SCENE;
  }
  const configs: LabConfig[] = [];
  for (const text of params.getAll('c')) {
    try {
      const config = parseConfigKey(text);
      if (!configs.some((c) => configKey(c) === configKey(config))) configs.push(config);
    } catch (error) {
      notes.push(t(`c="${text}" left out: ${(error as Error).message}`, `c="${text}" пропущена: ${(error as Error).message}`));
    }
  }
  const presetId = params.get('preset');
  if (presetId !== null || configs.length === 0) {
    const preset = labPresets().find((p) => p.id === (presetId ?? DEFAULT_PRESET));
    if (!preset) notes.push(t(`preset="${presetId}" is not a preset of the lab; using "${DEFAULT_PRESET}".`, `preset="${presetId}" — такой заготовки нет; беру «${DEFAULT_PRESET}».`));
    for (const c of (preset ?? labPresets()[0]).configs) if (!configs.some((d) => configKey(d) === configKey(c))) configs.push(c);
  }
  let camera: Camera | null = null;
  const cam = params.get('cam');
  if (cam !== null) {
    const v = cam.split('_').map(Number);
    const candidate: Camera = { eye: [v[0], v[1], v[2]], target: [v[3], v[4], v[5]], up: [0, 1, 0], fov: v[6] };
    try {
      if (v.length !== 7) throw new RangeError('it needs seven numbers: eye x y z, target x y z, fov');
      checkCamera(candidate);
      camera = candidate;
    } catch (error) {
      notes.push(t(`cam="${cam}" ignored (${(error as Error).message}); the camera is fitted to the scene.`, `cam="${cam}" не принята (${(error as Error).message}); камера подбирается по сцене.`));
    }
  }
  let size = Number(params.get('size') ?? 128);
  if (!LAB_SIZES.includes(size as never)) {
    notes.push(t(`size="${params.get('size')}" is not one of ${LAB_SIZES.join(', ')}; using 128.`, `size="${params.get('size')}" — не из ${LAB_SIZES.join(', ')}; беру 128.`));
    size = 128;
  }
  const y = (['primary', 'shadow', 'random'] as const).find((s) => s === params.get('y')) ?? 'primary';
  return { state: { scene, configs, camera, size, pick: params.get('pick'), y }, notes, run: params.get('run') === '1' };
}

export function writeLink(state: LabState): string {
  const q = new URLSearchParams();
  q.set('scene', state.scene);
  for (const c of state.configs) q.append('c', configKey(c));
  if (state.camera) q.set('cam', fmtCamera(state.camera));
  if (state.size !== 128) q.set('size', String(state.size));
  if (state.pick) q.set('pick', state.pick);
  if (state.y !== 'primary') q.set('y', state.y);
  return q.toString();
}

const num = (x: number) => x.toLocaleString(lang() === 'ru' ? 'ru-RU' : 'en-US');

export class LabView {
  readonly element: HTMLElement;
  private readonly measurer = new LabWorker();
  private readonly pool = new TilePool();
  /** The mesh the tile pool traces, by scene key (from the measuring worker, or the user's own). */
  private poolMesh: { key: string; mesh: TriangleMesh } | null = null;
  private loader: LabWorker | null = null;
  private info: SceneInfo | null = null;
  private rows: LabRow[] = [];
  private running = false;
  private disposed = false;
  private measuredCamera: string | null = null;
  private pictureTimer = 0;

  // Scene
  private readonly sceneSelect: HTMLSelectElement;
  private readonly sceneInfo = el('p', { class: 'lab-scene-info', 'data-testid': 'lab-scene-info', 'aria-live': 'polite' });
  private readonly loadError = el('p', { class: 'field-error lab-load-error', role: 'alert', 'data-testid': 'lab-load-error' });
  private readonly loadProgress = el('progress', { max: 1, value: 0, class: 'lab-progress', 'data-testid': 'lab-load-progress', hidden: true });
  private readonly loadNotes = el('p', { class: 'muted', 'data-testid': 'lab-load-notes' });
  // Configurations and the run
  private readonly chips = el('ul', { class: 'lab-chips', 'data-testid': 'lab-configs' });
  private readonly runButton = el('button', { type: 'button', class: 'button primary', 'data-testid': 'lab-run' }, t('Run', 'Запуск'));
  private readonly cancelButton = el('button', { type: 'button', class: 'button', 'data-testid': 'lab-cancel', disabled: true }, t('Cancel', 'Отмена'));
  private readonly progress = el('progress', { max: 1, value: 0, class: 'lab-progress', 'data-testid': 'lab-progress' });
  private readonly status = el('p', { class: 'lab-status', 'data-testid': 'lab-status', 'aria-live': 'polite' });
  // Results
  private readonly tables = LAB_TABLES.map((spec) => ({ spec, table: el('table', { class: 'data-table lab-table', 'data-testid': `lab-table-${spec.id}` }) }));
  private readonly answer = el('ol', { class: 'lab-answer', 'data-testid': 'lab-answer' });
  private readonly plots: ParetoPlot[];
  private readonly pictures: Pictures;
  private readonly pictureStatus = el('p', { class: 'muted', 'data-testid': 'lab-pictures-status', 'aria-live': 'polite' });
  private readonly resizer: ResizeObserver | null;

  constructor(private state: LabState, private readonly onLink: (query: string) => void, autoRun: boolean, preset: string | null = null) {
    // --- Scene ---
    this.sceneSelect = el('select', { 'aria-label': t('scene', 'сцена'), 'data-testid': 'lab-scene' },
      ...(['bundled', 'hard'] as const).map((group) => {
        const g = el('optgroup', { label: group === 'bundled' ? t('Bundled scenes', 'Встроенные сцены') : t('Hard cases (tests/extremes)', 'Трудные случаи (tests/extremes)') });
        for (const s of LAB_SCENES.filter((x) => x.group === group)) g.append(el('option', { value: s.id, selected: s.id === state.scene }, t(s.title.en, s.title.ru)));
        return g;
      }),
      el('optgroup', { label: t('Your mesh', 'Ваша сетка') }, el('option', { value: 'file', selected: state.scene === 'file', disabled: !session.userMesh },
        session.userMesh ? session.userMesh.name : t('(drop or choose a file)', '(перетащите или выберите файл)'))));
    this.sceneSelect.addEventListener('change', () => this.setScene(this.sceneSelect.value));
    // The native file field speaks the browser's language; it is hidden behind a button that speaks the page's.
    const fileInput = el('input', { type: 'file', accept: '.obj,.stl,.ply', 'data-testid': 'lab-file', id: 'lab-file', class: 'lab-file-input' });
    const chooseFile = el('label', { for: 'lab-file', class: 'button', tabindex: 0, role: 'button' }, t('choose a file', 'выберите файл'));
    chooseFile.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); fileInput.click(); } });
    fileInput.addEventListener('change', () => { const f = fileInput.files?.[0]; if (f) void this.loadFile(f); fileInput.value = ''; });
    const drop = el('div', { class: 'lab-drop', 'data-testid': 'lab-drop' },
      el('strong', {}, t('Your own mesh: ', 'Своя сетка: ')),
      t('drop an OBJ, STL or PLY file here, or ', 'перетащите сюда файл OBJ, STL или PLY, или '), chooseFile, fileInput,
      el('span', { class: 'muted' }, t(` (up to ${num(DEFAULT_LOAD_LIMITS.maxTriangles)} triangles)`, ` (до ${num(DEFAULT_LOAD_LIMITS.maxTriangles)} треугольников)`)));
    for (const type of ['dragenter', 'dragover']) drop.addEventListener(type, (e) => { e.preventDefault(); drop.classList.add('over'); });
    drop.addEventListener('dragleave', () => drop.classList.remove('over'));
    drop.addEventListener('drop', (e) => {
      e.preventDefault();
      drop.classList.remove('over');
      const f = (e as DragEvent).dataTransfer?.files?.[0];
      if (f) void this.loadFile(f);
    });

    // --- Configurations ---
    const presets = labPresets();
    const presetSelect = el('select', { 'aria-label': t('preset', 'заготовка'), 'data-testid': 'lab-preset' },
      ...presets.map((p) => el('option', { value: p.id, selected: p.id === preset }, t(p.title.en, p.title.ru))));
    const usePreset = el('button', { type: 'button', class: 'button', 'data-testid': 'lab-use-preset' }, t('Use this preset', 'Взять заготовку'));
    usePreset.addEventListener('click', () => {
      const p = presets.find((x) => x.id === presetSelect.value)!;
      this.state.configs = [...p.configs];
      this.afterConfigsChanged();
    });
    const editor = new ConfigEditor((config) => {
      if (!this.state.configs.some((c) => configKey(c) === configKey(config))) this.state.configs.push(config);
      this.afterConfigsChanged();
    });
    const sizeSelect = el('select', { 'aria-label': t('image size', 'размер изображения'), 'data-testid': 'lab-size' },
      ...LAB_SIZES.map((s) => el('option', { value: s, selected: s === state.size }, `${s} × ${Math.round((s * 3) / 4)}`)));
    sizeSelect.addEventListener('change', () => { this.state.size = Number(sizeSelect.value); this.link(); this.staleNote(); });
    this.runButton.addEventListener('click', () => void this.run());
    this.cancelButton.addEventListener('click', () => this.cancel());

    // --- Plots ---
    const pick = (id: string) => this.pick(id);
    this.plots = [
      new ParetoPlot({ title: t('Build time against speed', 'Время построения против скорости'), xLabel: t('build, ms (log)', 'построение, мс (лог.)'), yLabel: 'Mrays/s', xScale: 'log', testId: 'lab-plot-build' }, pick),
      new ParetoPlot({ title: t('Memory against speed', 'Память против скорости'), xLabel: t('memory, KiB', 'память, КиБ'), yLabel: 'Mrays/s', xScale: 'asinh', testId: 'lab-plot-memory' }, pick),
      new ParetoPlot({ title: t('Error against speed', 'Ошибки против скорости'), xLabel: t('wrong answers per 10⁴ rays', 'неверных ответов на 10⁴ лучей'), yLabel: 'Mrays/s', xScale: 'asinh', testId: 'lab-plot-error' }, pick),
    ];
    const ySelect = el('select', { 'aria-label': t('ray set on the y axis', 'лучи по оси y'), 'data-testid': 'lab-y' },
      ...(['primary', 'shadow', 'random'] as const).map((s) => el('option', { value: s, selected: s === state.y },
        s === 'primary' ? t('primary rays', 'первичные лучи') : s === 'shadow' ? t('shadow rays', 'теневые лучи') : t('random rays', 'случайные лучи'))));
    ySelect.addEventListener('change', () => { this.state.y = ySelect.value as RaySet; this.link(); this.renderPlots(); });
    const plotBox = el('div', { class: 'lab-plots' }, ...this.plots.map((p) => p.element));

    // --- Pictures ---
    const camButton = (label: string, aria: string, testId: string, fn: (c: Camera) => Camera) => {
      const b = el('button', { type: 'button', 'aria-label': aria, title: aria, 'data-testid': testId }, label);
      b.addEventListener('click', () => { if (this.state.camera) this.moveCamera(fn(this.state.camera)); });
      return b;
    };
    const resetCamera = el('button', { type: 'button', 'data-testid': 'lab-camera-reset' }, t('Fit the camera', 'Подобрать камеру'));
    resetCamera.addEventListener('click', () => { this.state.camera = null; this.link(); this.staleNote(); void this.run(); });
    const controls = el('div', { class: 'lab-camera', role: 'group', 'aria-label': t('camera', 'камера') },
      camButton('◀', t('turn left', 'повернуть влево'), 'lab-orbit-left', (c) => orbitCamera(c, -20, 0)),
      camButton('▶', t('turn right', 'повернуть вправо'), 'lab-orbit-right', (c) => orbitCamera(c, 20, 0)),
      camButton('▲', t('look from above', 'взглянуть сверху'), 'lab-orbit-up', (c) => orbitCamera(c, 0, 15)),
      camButton('▼', t('look from below', 'взглянуть снизу'), 'lab-orbit-down', (c) => orbitCamera(c, 0, -15)),
      camButton('+', t('closer', 'ближе'), 'lab-zoom-in', (c) => zoomCamera(c, 0.8)),
      camButton('−', t('farther', 'дальше'), 'lab-zoom-out', (c) => zoomCamera(c, 1.25)),
      resetCamera, this.pictureStatus);
    this.pictures = new Pictures(controls);
    this.dragToOrbit(this.pictures.shaded);

    const exportJson = el('button', { type: 'button', class: 'button', 'data-testid': 'lab-export-json' }, t('Export JSON', 'Экспорт JSON'));
    const exportCsv = el('button', { type: 'button', class: 'button', 'data-testid': 'lab-export-csv' }, t('Export CSV', 'Экспорт CSV'));
    exportJson.addEventListener('click', () => this.download('lab-results.json', 'application/json', this.json()));
    exportCsv.addEventListener('click', () => this.download('lab-results.csv', 'text/csv', labCsv(this.rows)));

    const section = (title: string, testId: string, ...children: (HTMLElement | string)[]) =>
      el('section', { class: 'lab-section', 'data-testid': testId }, el('h2', {}, title), ...children);
    this.element = el('section', { class: 'page lab', 'data-testid': 'lab' },
      el('div', { class: 'page-head' },
        el('h1', {}, t('Trade-offs lab', 'Лаборатория компромиссов')),
        el('a', { class: 'lesson-link', href: `#/lessons/${lang()}/01-kinds/1` }, t('Lesson →', 'Урок →'))),
      el('p', { class: 'widget-lead' }, t(
        'Which structure, with which settings, for this scene, and why: each configuration is built at least three times and traced with three ray sets in this browser, and every answer is checked against an exact reference. Smaller is better on the x axes, larger on the y axes.',
        'Какая структура, с какими параметрами, для этой сцены и почему: каждая конфигурация строится не менее трёх раз и трассируется тремя наборами лучей в этом браузере, и каждый ответ сверяется с точным эталоном. По осям x лучше меньше, по осям y — больше.')),
      section(t('1. The scene', '1. Сцена'), 'lab-scene-section',
        el('div', { class: 'operand-row' }, el('label', { class: 'operand' }, el('span', {}, t('Scene', 'Сцена')), this.sceneSelect), this.loadProgress),
        drop, this.loadError, this.loadNotes, this.sceneInfo),
      section(t('2. Configurations', '2. Конфигурации'), 'lab-config-section',
        el('div', { class: 'operand-row' },
          el('label', { class: 'operand' }, el('span', {}, t('Preset', 'Заготовка')), presetSelect), usePreset),
        this.chips, editor.element,
        el('div', { class: 'operand-row lab-run-row' },
          el('label', { class: 'operand' }, el('span', {}, t('Primary image', 'Первичное изображение')), sizeSelect),
          this.runButton, this.cancelButton, this.progress),
        this.status),
      section(t('3. The measurements', '3. Измерения'), 'lab-results-section',
        ...this.tables.flatMap(({ spec, table }) => [el('h3', { class: 'lab-table-title' }, t(spec.title.en, spec.title.ru)), el('div', { class: 'lab-table-wrap' }, table)]),
        el('div', { class: 'operand-row' }, exportJson, exportCsv)),
      section(t('4. The answer', '4. Ответ'), 'lab-answer-section', this.answer),
      section(t('5. Pareto fronts', '5. Фронты Парето'), 'lab-plots-section',
        el('p', { class: 'muted' }, t('The green line joins the configurations no other one beats on both axes. Click a point to see its pictures.', 'Зелёная линия соединяет конфигурации, которые никакая другая не превосходит по обеим осям. Щёлкните точку, чтобы увидеть её изображения.')),
        el('label', { class: 'operand' }, el('span', {}, t('Speed of', 'Скорость')), ySelect), plotBox),
      section(t('6. Pictures', '6. Изображения'), 'lab-pictures-section', this.pictures.element));

    // Each plot as wide as the grid makes its cell.
    this.resizer = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver((entries) => {
      for (const entry of entries) this.plots.find((p) => p.element === entry.target)?.resize(entry.contentRect.width);
    });
    for (const p of this.plots) this.resizer?.observe(p.element);

    this.renderChips();
    const cached = session.results.get(this.cacheKey());
    if (cached) {
      this.info = cached.info;
      this.rows = cached.rows;
      this.measuredCamera = fmtCamera(cached.info.camera);
      this.state.camera ??= cached.info.camera;
    }
    this.renderResults();
    this.describeScene();
    if (cached) void this.tracePictures();
    else if (autoRun) void this.run();
    else this.status.textContent = t('Not measured yet: press Run.', 'Ещё не измерено: нажмите «Запуск».');
  }

  dispose(): void {
    this.disposed = true;
    this.measurer.terminate();
    this.loader?.terminate();
    this.pool.dispose();
    this.resizer?.disconnect();
    for (const p of this.plots) p.dispose();
    clearTimeout(this.pictureTimer);
    if (this.answerTimer !== null) clearTimeout(this.answerTimer);
  }

  // ---------------------------------------------------------------- scene

  private sceneSource(): { key: string; source: SceneSource } {
    if (this.state.scene === 'file' && session.userMesh) {
      return { key: `file:${session.userMesh.name}:${session.userMesh.triangles}`, source: { kind: 'mesh', name: session.userMesh.name, mesh: session.userMesh.mesh } };
    }
    return { key: `bundled:${this.state.scene}`, source: { kind: 'bundled', id: this.state.scene } };
  }

  private cacheKey(): string {
    return `${this.sceneSource().key}|${this.state.configs.map(configKey).join(',')}|${this.state.camera ? fmtCamera(this.state.camera) : 'fit'}|${this.state.size}`;
  }

  private setScene(id: string): void {
    if (this.running) this.cancel();
    this.state.scene = id;
    this.state.camera = null;
    this.state.pick = null;
    this.info = null;
    this.rows = [];
    this.pool.cancel();
    this.link();
    this.renderResults();
    this.describeScene();
    this.status.textContent = t('A new scene: press Run to measure it.', 'Новая сцена: нажмите «Запуск», чтобы измерить её.');
  }

  private describeScene(): void {
    const i = this.info;
    const entry = labScene(this.state.scene);
    const name = this.state.scene === 'file' ? session.userMesh?.name ?? '' : entry ? t(entry.title.en, entry.title.ru) : this.state.scene;
    if (!i) {
      this.sceneInfo.textContent = this.state.scene === 'file' && session.userMesh
        ? t(`${name}: ${num(session.userMesh.triangles)} triangles. The camera and the reference are made when you press Run.`, `${name}: ${num(session.userMesh.triangles)} треугольников. Камера и эталон готовятся по нажатию «Запуск».`)
        : t(`${name}. The camera and the reference are made when you press Run.`, `${name}. Камера и эталон готовятся по нажатию «Запуск».`);
      return;
    }
    const kib = (i.sceneBytes / 1024).toFixed(0);
    this.sceneInfo.textContent = t(
      `${name}: ${num(i.triangles)} triangles, ${kib} KiB of positions and indices, ${i.closed ? `closed (every edge shared by two triangles: ${num(i.edgeRays)} rays aimed at edges look for holes)` : 'not closed (holes are not counted)'}. `
        + `${(100 * i.hitFraction).toFixed(0)}% of the ${i.width}×${i.height} primary rays hit; ${num(i.shadowRays)} shadow rays, ${num(i.randomRays)} random rays. `
        + `The exact reference answered them in ${i.referenceMs.toFixed(0)} ms (${num(i.exactTests)} tests in BigInt, ${num(i.filteredTests)} decided in float64).`,
      `${name}: ${num(i.triangles)} треугольников, ${kib} КиБ вершин и индексов, ${i.closed ? `замкнута (каждое ребро общее для двух треугольников: ${num(i.edgeRays)} лучей в рёбра ищут дыры)` : 'не замкнута (дыры не считаются)'}. `
        + `Попадает ${(100 * i.hitFraction).toFixed(0)}% первичных лучей ${i.width}×${i.height}; теневых лучей ${num(i.shadowRays)}, случайных ${num(i.randomRays)}. `
        + `Точный эталон ответил на них за ${i.referenceMs.toFixed(0)} мс (${num(i.exactTests)} проверок в BigInt, ${num(i.filteredTests)} решены в float64).`);
  }

  private async loadFile(file: File): Promise<void> {
    this.loadError.textContent = '';
    this.loadNotes.textContent = '';
    this.loadProgress.hidden = false;
    this.loadProgress.value = 0;
    this.loader?.terminate();
    const loader = this.loader = new LabWorker();
    try {
      const m = await loader.request({ type: 'load', file, name: file.name }, (fraction) => { this.loadProgress.value = fraction; });
      if (m.type !== 'loaded' || this.disposed) return;
      session.userMesh = { name: m.name, mesh: m.mesh, triangles: m.triangles, notes: m.notes };
      const option = this.sceneSelect.querySelector('option[value="file"]') as HTMLOptionElement;
      option.textContent = m.name;
      option.disabled = false;
      this.sceneSelect.value = 'file';
      this.loadNotes.textContent = [
        t(`Loaded ${m.name}: ${num(m.triangles)} triangles on ${num(m.vertices)} vertices (${m.format.toUpperCase()}).`, `Загружен ${m.name}: ${num(m.triangles)} треугольников на ${num(m.vertices)} вершинах (${m.format.toUpperCase()}).`),
        ...m.notes.map((note) => t(note.en, note.ru))].join(' ');
      this.setScene('file');
    } catch (error) {
      if ((error as Error).message === 'cancelled' || this.disposed) return;
      // The previous scene stays: nothing was changed before the file was read and checked.
      // A file the loader refused says what is wrong in both languages (error.ru, from the worker).
      const { message, ru } = error as Error & { ru?: string };
      this.loadError.textContent = t(`Not loaded: ${message}. The previous scene is kept.`, `Не загружено: ${ru ?? message}. Прежняя сцена сохранена.`);
    } finally {
      this.loadProgress.hidden = true;
      loader.terminate();
      if (this.loader === loader) this.loader = null;
    }
  }

  // ---------------------------------------------------------------- configurations

  private afterConfigsChanged(): void {
    this.renderChips();
    this.link();
    this.staleNote();
  }

  private renderChips(): void {
    this.chips.replaceChildren(...this.state.configs.map((c) => {
      const remove = el('button', { type: 'button', 'aria-label': t(`remove ${configLabel(c)}`, `убрать ${configLabel(c)}`), class: 'lab-chip-remove' }, '×');
      remove.addEventListener('click', () => {
        this.state.configs = this.state.configs.filter((d) => configKey(d) !== configKey(c));
        this.afterConfigsChanged();
      });
      const title = LAB_STRUCTURES[c.structure]?.title;
      return el('li', { class: 'lab-chip', title: title ? t(title.en, title.ru) : '' }, el('code', {}, configLabel(c)), remove);
    }));
    this.runButton.disabled = this.state.configs.length === 0;
  }

  private staleNote(): void {
    if (this.running) return;
    if (this.rows.length > 0) this.status.textContent = t('The settings changed since these measurements: press Run to measure again.', 'Настройки изменились после измерения: нажмите «Запуск», чтобы измерить снова.');
  }

  // ---------------------------------------------------------------- the run

  private async run(): Promise<void> {
    if (this.running) return;
    this.running = true;
    this.runButton.disabled = true;
    this.cancelButton.disabled = false;
    delete this.element.dataset.done;
    this.pool.cancel();
    this.rows = [];
    this.info = null;
    this.renderResults();
    const configs = [...this.state.configs];
    const { key, source } = this.sceneSource();
    const height = Math.round((this.state.size * 3) / 4);
    try {
      this.status.textContent = t('Preparing the scene: the camera, the three ray sets and the exact reference…', 'Готовлю сцену: камера, три набора лучей и точный эталон…');
      await this.measurer.useScene(key, source);
      const prepared = await this.measurer.request({ type: 'prepare', camera: this.state.camera, width: this.state.size, height },
        (f) => { this.progress.value = 0.1 * f; });
      if (prepared.type !== 'prepared') return;
      this.info = prepared.info;
      this.state.camera = prepared.info.camera;
      this.measuredCamera = fmtCamera(prepared.info.camera);
      this.link();
      this.describeScene();
      for (const [i, config] of configs.entries()) {
        const label = configLabel(config);
        this.status.textContent = t(`Measuring ${label} (${i + 1} of ${configs.length}): build ×3, then the three ray sets, then the answers against the reference…`,
          `Измеряю ${label} (${i + 1} из ${configs.length}): построение ×3, затем три набора лучей, затем ответы против эталона…`);
        const m = await this.measurer.request({ type: 'measure', config, settings: {} },
          (f) => { this.progress.value = 0.1 + (0.9 * (i + f)) / configs.length; });
        if (m.type !== 'row' || this.disposed) return;
        this.rows.push(m.row);
        this.renderResults();
      }
      this.progress.value = 1;
      session.results.set(this.cacheKey(), { info: this.info, rows: [...this.rows] });
      this.status.textContent = t(`Done: ${configs.length} configuration(s) measured on ${num(this.info.triangles)} triangles.`, `Готово: измерено конфигураций — ${configs.length}, треугольников ${num(this.info.triangles)}.`);
      // The answer and the plots are drawn in tasks queued before this one: done means they are on the page.
      await nextTask();
      if (this.disposed) return;
      this.element.dataset.done = 'true';
      await nextTask();
      void this.tracePictures();
    } catch (error) {
      if (this.disposed) return;
      if ((error as Error).message === 'cancelled') {
        this.status.textContent = t(`Cancelled. The table shows the ${this.rows.length} configuration(s) measured so far.`, `Отменено. В таблице — измеренные конфигурации: ${this.rows.length}.`);
      } else {
        this.status.textContent = t(`Stopped: ${(error as Error).message}`, `Остановлено: ${(error as Error).message}`);
        this.status.classList.add('error');
      }
    } finally {
      this.running = false;
      if (!this.disposed) {
        this.runButton.disabled = this.state.configs.length === 0;
        this.cancelButton.disabled = true;
        this.runButton.textContent = t('Run again', 'Ещё раз');
      }
    }
  }

  private cancel(): void {
    this.measurer.terminate();
    this.pool.cancel();
  }

  // ---------------------------------------------------------------- results

  private shape(): FrameShape | null {
    return this.info ? { width: this.info.width, height: this.info.height, primaryRays: this.info.primaryRays, shadowRays: this.info.shadowRays } : null;
  }

  /**
   * The results, in pieces: the tables now, the answer in a task of its own,
   * the plots each in theirs (plots.ts), so a row arriving never holds the
   * page for long (the lab must stay responsive while it measures).
   */
  private renderResults(): void {
    this.renderTable();
    this.renderPlots();
    this.answerTimer ??= setTimeout(() => { this.answerTimer = null; this.renderAnswer(); }, 0);
  }

  private answerTimer: ReturnType<typeof setTimeout> | null = null;

  private renderTable(): void {
    for (const { spec, table } of this.tables) this.fillTable(table, spec.columns, spec.id);
  }

  /**
   * A table of the rows so far. A row is made once (a measured row does not
   * change) and kept, so the row that just arrived is the only one built: a
   * long table does not make each new row slower to show.
   */
  private fillTable(table: HTMLTableElement, columns: LabColumn[], id: string): void {
    const l = lang();
    if (!table.tHead) table.append(el('thead', {}, el('tr', {}, ...columns.map((c) => el('th', { scope: 'col', title: c.doc[l] }, c[l])))));
    const body = table.tBodies[0] ?? table.appendChild(el('tbody', {}));
    const rows = this.rows.map((row) => {
      let made = this.rowElements.get(row);
      if (!made) this.rowElements.set(row, made = new Map());
      let tr = made.get(id);
      if (!tr) made.set(id, tr = this.tableRow(row, columns, id));
      tr.className = row.id === this.state.pick ? 'picked' : '';
      return tr;
    });
    if (rows.length === 0) body.replaceChildren(el('tr', {}, el('td', { colspan: columns.length, class: 'muted lab-empty' }, t('No measurements yet.', 'Измерений пока нет.'))));
    else body.replaceChildren(...rows);
  }

  /** The rows made so far, by measured row and table. */
  private readonly rowElements = new WeakMap<LabRow, Map<string, HTMLTableRowElement>>();

  private tableRow(row: LabRow, columns: LabColumn[], id: string): HTMLTableRowElement {
    const l = lang();
    const tr = el('tr', { 'data-testid': `lab-row-${id}`, 'data-config': row.id, tabindex: 0 });
    if (row.error !== null) {
      tr.append(el('th', { scope: 'row' }, row.label), el('td', { colspan: columns.length - 1, class: 'bad lab-row-error' }, labCells(row, l, columns)[1]));
    } else {
      labCells(row, l, columns).forEach((cell, i) => {
        const key = columns[i].key;
        // A count of wrong answers above zero is marked (the part before " / " is the count).
        const bad = ['missed', 'extra', 'wrongTriangle', 'occlusion', 'holes'].includes(key) && /[1-9]/.test(cell.split(' / ')[0]);
        tr.append(i === 0 ? el('th', { scope: 'row' }, cell) : el('td', { class: bad ? 'bad' : '' }, cell));
      });
      tr.dataset.wrong = String(wrongAnswers(row));
    }
    tr.addEventListener('click', () => this.pick(row.id));
    tr.addEventListener('keydown', (e) => { if (e.key === 'Enter') this.pick(row.id); });
    return tr;
  }

  private renderAnswer(): void {
    const shape = this.shape();
    if (!shape || this.rows.length === 0) { this.answer.replaceChildren(el('li', { class: 'muted' }, t('The answer appears as the configurations are measured.', 'Ответ появится по мере измерения конфигураций.'))); return; }
    const l = lang();
    this.answer.replaceChildren(...recommend(this.rows, shape).map((r) => {
      const item = el('li', { 'data-question': r.question, 'data-pick': r.pick ?? '' }, el('strong', {}, `${r.title[l]}. `), r.text[l]);
      if (r.pick) {
        const open = el('button', { type: 'button', class: 'lab-open' }, t('pictures', 'изображения'));
        open.addEventListener('click', () => this.pick(r.pick!));
        item.append(' ', open);
      }
      return item;
    }));
  }

  private renderPlots(): void {
    const y = this.state.y;
    const ok = this.rows.filter((r) => r.error === null);
    const point = (r: LabRow, x: number): PlotPoint => ({ id: r.id, label: r.label, x, y: r[y]?.mrays.median ?? NaN });
    const xs = [
      (r: LabRow) => r.build?.median ?? NaN,
      (r: LabRow) => r.bytes / 1024,
      (r: LabRow) => (checkedRays(r) > 0 ? (1e4 * wrongAnswers(r)) / checkedRays(r) : NaN),
    ];
    const frontText = (labels: string[]) => t(`On the front: ${labels.join(', ')}.`, `На фронте: ${labels.join(', ')}.`);
    this.plots.forEach((p, i) => p.update(ok.map((r) => point(r, xs[i](r))), this.state.pick, frontText));
  }

  private pick(id: string): void {
    this.state.pick = id;
    this.link();
    this.renderTable();
    this.renderPlots();
    void this.tracePictures();
    this.pictures.element.scrollIntoView?.({ behavior: 'smooth', block: 'nearest' });
  }

  // ---------------------------------------------------------------- pictures

  private async tracePictures(): Promise<void> {
    if (!this.state.camera || this.disposed) return;
    const shape = this.shape();
    const fastest = shape ? recommend(this.rows, shape).find((r) => r.question === 'static')?.pick : null;
    const row = this.rows.find((r) => r.id === this.state.pick && r.error === null) ?? this.rows.find((r) => r.id === fastest) ?? this.rows.find((r) => r.error === null);
    if (!row) return;
    const config = parseConfigKey(row.id);
    const width = this.state.size, height = Math.round((width * 3) / 4);
    const { key, source } = this.sceneSource();
    const light = this.info?.light;
    if (!light) return;
    this.pictures.begin(row.label, width, height);
    const workers = this.pool.size;
    const memory = this.pool.shared
      ? t('shared memory', 'общая память')
      : t('copies: this page is not cross-origin isolated, so the workers cannot share memory', 'копии: страница не изолирована (cross-origin isolated), общей памяти у потоков нет');
    this.pictureStatus.dataset.shared = String(this.pool.shared);
    this.pictureStatus.textContent = t(`Tracing ${row.label} in ${workers} worker(s) (${memory})…`, `Трассирую ${row.label} в ${workers} потоках (${memory})…`);
    const started = performance.now();
    try {
      this.pool.useScene(key, await this.meshOf(key, source));
      const complete = await this.pool.traceLab(config, this.state.camera, width, height, light, (tile) => this.pictures.addTile(tile));
      if (!complete || this.disposed) return;
      this.pictures.finish();
      const ms = performance.now() - started;
      const stale = this.measuredCamera !== null && this.measuredCamera !== fmtCamera(this.state.camera);
      this.pictureStatus.textContent = t(`${width}×${height} in ${ms.toFixed(0)} ms on ${workers} worker(s) (${memory}).`, `${width}×${height} за ${ms.toFixed(0)} мс в ${workers} потоках (${memory}).`)
        + (stale ? t(' The table was measured from another camera: press Run to measure this view.', ' Таблица измерена с другой камеры: нажмите «Запуск», чтобы измерить этот вид.') : '');
    } catch (error) {
      if (!this.disposed && (error as Error).message !== 'cancelled') this.pictureStatus.textContent = t(`The pictures failed: ${(error as Error).message}`, `Изображения не получились: ${(error as Error).message}`);
    }
  }

  /** The scene's mesh for the tile pool: the user's own, or the one the measuring worker made (shared, or a copy of it). */
  private async meshOf(key: string, source: SceneSource): Promise<TriangleMesh> {
    if (this.poolMesh?.key === key) return this.poolMesh.mesh;
    let mesh: TriangleMesh;
    if (source.kind === 'mesh') mesh = source.mesh;
    else {
      await this.measurer.useScene(key, source);
      const m = await this.measurer.request({ type: 'mesh' });
      if (m.type !== 'mesh') throw new Error('the measuring worker did not send the mesh');
      mesh = m.mesh;
    }
    this.poolMesh = { key, mesh };
    return mesh;
  }

  private moveCamera(camera: Camera): void {
    this.state.camera = camera;
    this.link();
    clearTimeout(this.pictureTimer);
    // A burst of clicks traces once.
    this.pictureTimer = window.setTimeout(() => void this.tracePictures(), 120);
  }

  private dragToOrbit(canvas: HTMLCanvasElement): void {
    let start: { x: number; y: number; camera: Camera } | null = null;
    canvas.addEventListener('pointerdown', (e) => {
      if (!this.state.camera) return;
      start = { x: e.clientX, y: e.clientY, camera: this.state.camera };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointerup', (e) => {
      if (!start) return;
      const dx = e.clientX - start.x, dy = e.clientY - start.y;
      const from = start.camera;
      start = null;
      if (Math.hypot(dx, dy) < 3) return;
      this.moveCamera(orbitCamera(from, (dx / canvas.clientWidth) * 180, (dy / canvas.clientHeight) * 90));
    });
    canvas.addEventListener('wheel', (e) => {
      if (!this.state.camera) return;
      e.preventDefault();
      this.moveCamera(zoomCamera(this.state.camera, e.deltaY > 0 ? 1.15 : 1 / 1.15));
    }, { passive: false });
  }

  // ---------------------------------------------------------------- link and export

  private link(): void {
    this.onLink(writeLink(this.state));
  }

  private json(): string {
    const shape = this.shape();
    return JSON.stringify({
      date: new Date().toISOString(),
      userAgent: navigator.userAgent,
      cores: navigator.hardwareConcurrency,
      scene: this.info, link: writeLink(this.state),
      rows: this.rows,
      recommendations: shape ? recommend(this.rows, shape) : [],
      maxRelT: this.rows.map((r) => (r.error === null ? maxRelT(r) : null)),
    }, null, 2);
  }

  private download(name: string, type: string, text: string): void {
    const url = URL.createObjectURL(new Blob([text], { type }));
    const a = el('a', { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }
}

/** Lets the tasks queued so far run (a setTimeout 0: timers run in the order they were set). */
function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}
