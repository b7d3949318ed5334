// The camera panel: Reset view (to the camera the scene was opened with) and Frame selection.

import { frame } from '../scene/camera';
import { selectionPlace } from '../scene/place';
import { h } from '../ui/dom';
import type { Session } from './session';

const MIN_FRAMED_SIZE = 0.1;
/** Frame selection looks at the node from this many times its size. */
const FRAMING_DISTANCE = 3;

export function buildCameraPanel(container: HTMLElement, session: Session): void {
  const reset = h('button', { type: 'button' }, 'Reset view');
  reset.addEventListener('click', () => {
    const camera = session.openedCamera;
    if (camera)
      session.edit((s) => {
        s.camera = structuredClone(camera);
      });
  });
  const frameSelection = h('button', { type: 'button' }, 'Frame selection');
  frameSelection.addEventListener('click', () => {
    const { point, size } = selectionPlace(session.scene.root, session.selection);
    session.edit((s) => {
      s.camera = frame(s.camera, point, Math.max(size, MIN_FRAMED_SIZE) * FRAMING_DISTANCE);
    });
  });
  container.replaceChildren(
    h('div', { class: 'control-row' }, reset, frameSelection),
    h(
      'p',
      { class: 'hint' },
      'Drag the picture to orbit, wheel or pinch to zoom, right-drag, shift-drag or two fingers to pan. With the picture focused: arrows orbit, shift+arrows pan, + and − zoom.',
    ),
  );
}
