/**
 * The split view's divider: dragged by mouse or touch, moved by the arrow keys when focused
 * (Home/End to the ends). It reports a fraction of the canvas width; the page turns that into a
 * new scene and one frame.
 */
import { DIVIDER_LIMITS } from '../scene/scene';

export interface DividerOptions {
  divider: HTMLElement;
  /** The element the fraction is measured across (the canvas's box). */
  track: HTMLElement;
  onChange: (fraction: number) => void;
}

const clamp = (x: number) => Math.min(DIVIDER_LIMITS[1], Math.max(DIVIDER_LIMITS[0], x));

export function attachDivider(options: DividerOptions): { show(fraction: number | null): void } {
  const { divider, track, onChange } = options;
  let current = 0.5;
  let dragging: number | null = null;
  const fromPointer = (event: PointerEvent) => {
    const box = track.getBoundingClientRect();
    return clamp((event.clientX - box.left) / Math.max(1, box.width));
  };
  divider.addEventListener('pointerdown', (event) => {
    dragging = event.pointerId;
    divider.setPointerCapture(event.pointerId);
    event.stopPropagation();
  });
  divider.addEventListener('pointermove', (event) => {
    if (event.pointerId === dragging) onChange(fromPointer(event));
  });
  const end = (event: PointerEvent) => {
    if (event.pointerId === dragging) dragging = null;
  };
  divider.addEventListener('pointerup', end);
  divider.addEventListener('pointercancel', end);
  divider.addEventListener('keydown', (event) => {
    const step = event.shiftKey ? 0.1 : 0.02;
    const next = { ArrowLeft: current - step, ArrowRight: current + step, Home: 0, End: 1 }[event.key];
    if (next === undefined) return;
    event.preventDefault();
    onChange(clamp(next));
  });
  return {
    show(fraction) {
      divider.hidden = fraction === null;
      if (fraction === null) return;
      current = fraction;
      divider.style.left = `${fraction * 100}%`;
      const percent = Math.round(fraction * 100);
      divider.setAttribute('aria-valuenow', String(percent));
      divider.setAttribute('aria-valuetext', `${percent} %`);
    },
  };
}
