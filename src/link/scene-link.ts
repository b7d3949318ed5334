import type { Scene } from '../model/types';
import { sceneToCompactDocument } from '../scene/document';
import { formatSceneError, parseSceneText } from '../scene/parse';
import { decodeText, encodeText } from './link';

export type SceneLinkResult = { ok: true; scene: Scene } | { ok: false; message: string };

/** The link payload of a scene: its compact document, deflated and base64url-encoded. */
export function sceneToPayload(scene: Scene): Promise<string> {
  return encodeText(JSON.stringify(sceneToCompactDocument(scene)));
}

export async function sceneFromPayload(payload: string): Promise<SceneLinkResult> {
  const decoded = await decodeText(payload);
  if (!decoded.ok) return decoded;
  const parsed = parseSceneText(decoded.text);
  if (parsed.ok) return parsed;
  const [first, ...rest] = parsed.errors.map(formatSceneError);
  const more = rest.length ? ` (and ${rest.length} more: ${rest.join('; ')})` : '';
  return { ok: false, message: `The link's scene cannot be opened: ${first}${more}` };
}
