// The camera panel: Reset view (to the camera the scene was opened with), Frame selection, and
// Key the camera (for an animation's camera moves).

import { localized } from '../i18n/dom';
import { frame } from '../scene/camera';
import { selectionPlace } from '../scene/place';
import { h } from '../ui/dom';
import type { Session } from './session';

const MIN_FRAMED_SIZE = 0.1;
/** Frame selection looks at the node from this many times its size. */
const FRAMING_DISTANCE = 3;

/** `keyCamera` keys the camera as it is on screen at the timeline's time. */
export function buildCameraPanel(container: HTMLElement, session: Session, keyCamera: () => void): void {
  const reset = localized(h('button', { type: 'button' }), { text: 'camera.reset' });
  reset.addEventListener('click', () => {
    const camera = session.openedCamera;
    if (camera)
      session.edit((s) => {
        s.camera = structuredClone(camera);
      });
  });
  const frameSelection = localized(h('button', { type: 'button' }), { text: 'camera.frameSelection' });
  frameSelection.addEventListener('click', () => {
    const { point, size } = selectionPlace(session.scene.root, session.selection);
    session.edit((s) => {
      s.camera = frame(s.camera, point, Math.max(size, MIN_FRAMED_SIZE) * FRAMING_DISTANCE);
    });
  });
  const key = localized(h('button', { type: 'button' }), {
    text: 'key.camera',
    attributes: { title: 'key.cameraTitle' },
  });
  key.addEventListener('click', keyCamera);
  container.replaceChildren(
    h('div', { class: 'control-row' }, reset, frameSelection, key),
    localized(h('p', { class: 'hint' }), { text: 'camera.help' }),
  );
}
