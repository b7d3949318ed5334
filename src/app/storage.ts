// The autosaved scene in localStorage. A value that is not a valid scene (corrupt, from
// another app, from a newer marchlab) is moved aside, never deleted, and reported.

import type { Scene } from '../model/types';
import { sceneToDocument } from '../scene/document';
import { formatSceneError, parseSceneText } from '../scene/parse';

export const AUTOSAVE_KEY = 'marchlab.autosave';
export const SET_ASIDE_KEY = 'marchlab.autosave.setAside';

export type AutosaveResult = { scene?: Scene; problem?: string };

function storage(): Storage | undefined {
  try {
    return window.localStorage;
  } catch {
    return undefined; // Storage can be disabled: the app still works, without autosave.
  }
}

export function loadAutosave(): AutosaveResult {
  const store = storage();
  const text = store?.getItem(AUTOSAVE_KEY);
  if (!store || text == null) return {};
  const parsed = parseSceneText(text);
  if (parsed.ok) return { scene: parsed.scene };
  store.setItem(SET_ASIDE_KEY, text);
  store.removeItem(AUTOSAVE_KEY);
  return {
    problem: `Your autosaved scene could not be opened (${formatSceneError(parsed.errors[0]!)}); it was kept under "${SET_ASIDE_KEY}" in this browser's storage, and a fresh scene is shown.`,
  };
}

export function saveAutosave(scene: Scene): string | undefined {
  try {
    storage()?.setItem(AUTOSAVE_KEY, JSON.stringify(sceneToDocument(scene)));
    return undefined;
  } catch {
    return 'Your scene could not be autosaved (the browser’s storage is full or disabled); export it to keep it.';
  }
}
