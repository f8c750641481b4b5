/**
 * The trade-offs lab, `#/lab`: not a structure of the lecture but a page of
 * its own beside them (in the navigation after the structures). The link holds
 * the scene, the configurations and the camera:
 * `#/lab?scene=torus-10k&preset=triangle-test&cam=...&size=128&run=1`.
 */
import { formatHash, replaceHash } from '../router';
import { LabView, readLink } from '../../views/lab/lab-view';
import type { Page } from './page';

export function labPage(params: URLSearchParams, notes: (text: string) => void): Page {
  const { state, notes: linkNotes, run } = readLink(params);
  linkNotes.forEach(notes);
  const view = new LabView(state, (query) => replaceHash(formatHash(['lab'], query)), run, params.get('preset'));
  return { element: view.element, dispose: () => view.dispose() };
}
