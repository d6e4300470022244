/**
 * Orbiting the camera by mouse, touch and keyboard. Each input changes the view and asks for
 * one frame through `onChange`; nothing runs between inputs.
 *
 * Keys on the focused canvas: arrows turn the camera, + and − move it closer and away,
 * Shift + arrows move the light, Home resets the view.
 */
import { clampView, DEFAULT_VIEW, type View } from '../scene/scene';

export interface OrbitOptions {
  element: HTMLElement;
  getView: () => View;
  onChange: (view: View) => void;
  /** Degrees per CSS pixel of drag. */
  dragSpeed?: number;
}

const KEY_STEP = 5;

export function attachOrbit(options: OrbitOptions): () => void {
  const { element, getView, onChange } = options;
  const speed = options.dragSpeed ?? 0.4;
  let dragging: { id: number; x: number; y: number } | null = null;

  const down = (event: PointerEvent) => {
    if (dragging) return;
    dragging = { id: event.pointerId, x: event.clientX, y: event.clientY };
    element.setPointerCapture(event.pointerId);
  };
  const move = (event: PointerEvent) => {
    if (!dragging || event.pointerId !== dragging.id) return;
    const dx = event.clientX - dragging.x;
    const dy = event.clientY - dragging.y;
    dragging.x = event.clientX;
    dragging.y = event.clientY;
    const view = getView();
    // Shift + drag moves the light, as Shift + the arrow keys do.
    if (event.shiftKey)
      onChange(clampView({ ...view, lightAzimuth: view.lightAzimuth + dx * speed, lightElevation: view.lightElevation - dy * speed }));
    else onChange(clampView({ ...view, yaw: view.yaw - dx * speed, pitch: view.pitch + dy * speed }));
  };
  const up = (event: PointerEvent) => {
    if (dragging && event.pointerId === dragging.id) dragging = null;
  };
  const wheel = (event: WheelEvent) => {
    event.preventDefault();
    const view = getView();
    onChange(clampView({ ...view, distance: view.distance * Math.exp(event.deltaY * 0.001) }));
  };
  const key = (event: KeyboardEvent) => {
    const view = getView();
    const light = event.shiftKey;
    let next: View | null = null;
    switch (event.key) {
      case 'ArrowLeft':
        next = light ? { ...view, lightAzimuth: view.lightAzimuth - KEY_STEP } : { ...view, yaw: view.yaw - KEY_STEP };
        break;
      case 'ArrowRight':
        next = light ? { ...view, lightAzimuth: view.lightAzimuth + KEY_STEP } : { ...view, yaw: view.yaw + KEY_STEP };
        break;
      case 'ArrowUp':
        next = light ? { ...view, lightElevation: view.lightElevation + KEY_STEP } : { ...view, pitch: view.pitch + KEY_STEP };
        break;
      case 'ArrowDown':
        next = light ? { ...view, lightElevation: view.lightElevation - KEY_STEP } : { ...view, pitch: view.pitch - KEY_STEP };
        break;
      case '+':
      case '=':
        next = { ...view, distance: view.distance / 1.1 };
        break;
      case '-':
        next = { ...view, distance: view.distance * 1.1 };
        break;
      case 'Home':
        next = { ...DEFAULT_VIEW };
        break;
    }
    if (next) {
      event.preventDefault();
      onChange(clampView(next));
    }
  };

  element.addEventListener('pointerdown', down);
  element.addEventListener('pointermove', move);
  element.addEventListener('pointerup', up);
  element.addEventListener('pointercancel', up);
  element.addEventListener('wheel', wheel, { passive: false });
  element.addEventListener('keydown', key);
  return () => {
    element.removeEventListener('pointerdown', down);
    element.removeEventListener('pointermove', move);
    element.removeEventListener('pointerup', up);
    element.removeEventListener('pointercancel', up);
    element.removeEventListener('wheel', wheel);
    element.removeEventListener('keydown', key);
  };
}
