/** The scene's meshes, built on first ask (three.js is fetched only for the sphere and the knot). */
import { meshItems, type DrawItem, type MeshName } from './meshes';

export class MeshLibrary {
  private readonly ready = new Map<MeshName, DrawItem[]>();
  private readonly pending = new Set<MeshName>();

  constructor(private readonly onReady: (name: MeshName, error: Error | null) => void) {}

  items(name: MeshName): readonly DrawItem[] | null {
    const items = this.ready.get(name);
    if (items) return items;
    if (!this.pending.has(name)) {
      this.pending.add(name);
      meshItems(name).then(
        (built) => {
          this.ready.set(name, built);
          this.pending.delete(name);
          this.onReady(name, null);
        },
        (error: unknown) => {
          this.pending.delete(name);
          this.onReady(name, error instanceof Error ? error : new Error(String(error)));
        },
      );
    }
    return null;
  }
}
