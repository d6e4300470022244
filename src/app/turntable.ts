/**
 * The turntable: a button that turns the cube about its vertical axis, a steady 15° a second,
 * until pressed again. Seen from afar, a highlight on a bumpy map flickers as the cube turns
 * (each pixel's few texels change from frame to frame); Toksvig or geometric anti-aliasing
 * should make it steady. It only moves the camera's yaw through the store: the frames it asks
 * for are the ones any drag would, and a hidden page asks for none (the browser stops the
 * animation frames, and the turn resumes from where it was, not with a jump).
 */
import { clampView } from '../scene/scene';
import { byId } from '../ui/dom';
import type { Store } from './store';

/** Degrees per second. */
export const TURN_SPEED = 15;

export interface Turntable {
  start(): void;
  stop(): void;
}

/** Binds the button; `start` and `stop` for whoever else turns it (the distant-highlight section) or needs it still. */
export function bindTurntable(store: Store): Turntable {
  const button = byId('turntable', HTMLButtonElement);
  let frame = 0;
  let last: number | null = null;
  const step = (now: number) => {
    if (!frame) return; // stopped meanwhile (by whoever the store's change reached)
    // A frame after a long gap (a hidden tab) turns by at most a tenth of a second.
    const seconds = last === null ? 0 : Math.min(0.1, (now - last) / 1000);
    last = now;
    if (seconds > 0)
      store.update((scene) => ({ ...scene, view: clampView({ ...scene.view, yaw: scene.view.yaw + TURN_SPEED * seconds }) }));
    if (!frame) return;
    frame = requestAnimationFrame(step);
  };
  const stop = () => {
    cancelAnimationFrame(frame);
    frame = 0;
    last = null;
    button.setAttribute('aria-pressed', 'false');
  };
  const start = () => {
    if (frame) return;
    button.setAttribute('aria-pressed', 'true');
    frame = requestAnimationFrame(step);
  };
  button.addEventListener('click', () => (frame ? stop() : start()));
  return { start, stop };
}
