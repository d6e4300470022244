/**
 * The turntable: a button that turns the cube about its vertical axis, a steady 15° a second,
 * until pressed again. Seen from afar, a highlight on a bumpy map flickers as the cube turns
 * (each pixel's few texels change from frame to frame); Toksvig or geometric anti-aliasing
 * should make it steady. It only moves the camera's yaw through the store: the frames it asks
 * for are the ones any drag would, and a hidden page asks for none (the browser stops the
 * animation frames, and the turn resumes from where it was, not with a jump).
 */
import { byId } from '../ui/dom';
import type { Store } from './store';

/** Degrees per second. */
export const TURN_SPEED = 15;

/** Binds the button; returns a stop for whoever needs the cube still (a test, a step that opens elsewhere). */
export function bindTurntable(store: Store): () => void {
  const button = byId('turntable', HTMLButtonElement);
  let frame = 0;
  let last: number | null = null;
  const step = (now: number) => {
    // A frame after a long gap (a hidden tab) turns by at most a tenth of a second.
    const seconds = last === null ? 0 : Math.min(0.1, (now - last) / 1000);
    last = now;
    if (seconds > 0)
      store.update((scene) => ({ ...scene, view: { ...scene.view, yaw: ((scene.view.yaw + TURN_SPEED * seconds + 180) % 360) - 180 } }));
    frame = requestAnimationFrame(step);
  };
  const stop = () => {
    cancelAnimationFrame(frame);
    frame = 0;
    last = null;
    button.setAttribute('aria-pressed', 'false');
  };
  button.addEventListener('click', () => {
    if (frame) return stop();
    button.setAttribute('aria-pressed', 'true');
    frame = requestAnimationFrame(step);
  });
  return stop;
}
