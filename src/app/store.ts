/**
 * The one store of the page's state: the scene and the passes planned from it (computed once per
 * change, here and nowhere else). Controls write to it; views subscribe to it.
 */
import { planPasses, type Pass, type Scene } from '../scene/scene';

export interface AppState {
  readonly scene: Scene;
  /** planPasses(scene), computed when the scene changes. */
  readonly passes: readonly Pass[];
}

export type Listener = (state: AppState, previous: AppState) => void;

export class Store {
  private current: AppState;
  private readonly events = new EventTarget();

  constructor(scene: Scene) {
    this.current = { scene, passes: planPasses(scene) };
  }

  get state(): AppState {
    return this.current;
  }

  get scene(): Scene {
    return this.current.scene;
  }

  /** Replaces the scene; every subscriber hears of it once. */
  setScene(scene: Scene): void {
    const previous = this.current;
    this.current = { scene, passes: planPasses(scene) };
    this.events.dispatchEvent(new CustomEvent('change', { detail: previous }));
  }

  /** Changes part of the scene. */
  update(change: (scene: Scene) => Scene): void {
    this.setScene(change(this.current.scene));
  }

  /** Calls `listener` after every change; returns the unsubscribe. */
  subscribe(listener: Listener): () => void {
    const handler = (event: Event) => listener(this.current, (event as CustomEvent<AppState>).detail);
    this.events.addEventListener('change', handler);
    return () => this.events.removeEventListener('change', handler);
  }
}
