/**
 * The grid's options, declared once (see options.ts): the constructor checks
 * them with resolveOptions('grid', GRID_SCHEMA, options), and the UI's pickers
 * and docs/options.md are made from the same table.
 */
import { MAX_BYTES_SPEC, TRIANGLE_TEST_SPEC, type OptionSchema } from '../options';

/** The largest resolution along one axis: cell indices stay small integers, walks stay short. */
export const MAX_GRID_AXIS = 1 << 24;

const axis = (name: 'x' | 'y' | 'z') => ({
  type: 'integer', min: 1, max: MAX_GRID_AXIS, default: undefined,
  defaultText: 'from lambda',
  defaultTextRu: 'по lambda',
  doc: `cells along ${name}; given, it replaces the lambda rule on that axis`,
  docRu: `ячеек вдоль ${name}; если задано, заменяет правило lambda по этой оси`,
}) as const;

export const GRID_SCHEMA = {
  lambda: {
    type: 'number', min: 0, minExclusive: true, max: 1e6, default: 4,
    doc: 'cells per triangle: the grid gets about lambda * N cells, split between the axes so that cells are close to cubes',
    docRu: 'ячеек на треугольник: сетка получает около lambda * N ячеек, распределённых по осям так, чтобы ячейки были близки к кубам',
  },
  resolution: {
    type: 'integer', min: 1, max: MAX_GRID_AXIS, default: undefined,
    defaultText: 'from lambda',
    defaultTextRu: 'по lambda',
    docRu: 'ячеек вдоль каждой оси (сетка resolution x resolution x resolution) вместо правила lambda; nx, ny, nz по-прежнему задают отдельные оси',
    doc: 'cells along every axis (a resolution x resolution x resolution grid) instead of the lambda rule; nx, ny, nz still set single axes',
  },
  nx: axis('x'),
  ny: axis('y'),
  nz: axis('z'),
  maxBytes: MAX_BYTES_SPEC,
  triangleTest: TRIANGLE_TEST_SPEC,
} as const satisfies OptionSchema;
